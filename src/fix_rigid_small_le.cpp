/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: the sdpd-ve developers (SDPD-VE package: viscoelastic
   smoothed dissipative particle dynamics)
------------------------------------------------------------------------- */

// only where LAMMPS' RIGID package is installed
#if __has_include("fix_rigid_small.h")

#include "fix_rigid_small_le.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "update.h"

#include "sdpd_ve_box.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

FixRigidSmallLE::FixRigidSmallLE(LAMMPS *lmp, int narg, char **arg) : FixRigidSmall(lmp, narg, arg)
{
}

int FixRigidSmallLE::setmask()
{
  return FixRigidSmall::setmask() | FixConst::POST_INTEGRATE;
}

void FixRigidSmallLE::init()
{
  FixRigidSmall::init();
  const auto deforms = SDPDVE::remap_v_deforms(domain, modify);
  deform_fix = deforms.size() == 1 ? deforms[0] : nullptr;
}

/* the box of this step (a single fix deform's update brought forward), and the image atoms of
   the bodies placed in it; the ghosts follow at this step's communication */
void FixRigidSmallLE::post_integrate()
{
  SDPDVE::bring_box_update_forward(deform_fix, update->ntimestep, domain, atom->nlocal);
  place_image_atoms_in_current_box(false);
}

/* ----------------------------------------------------------------------
   the velocity of the periodic image n = (nx, ny, nz) relative to the box at rest: n . h_rate
   (the offset Domain::pbc applies to an atom that crosses the boundaries under remap v)
------------------------------------------------------------------------- */

void FixRigidSmallLE::image_velocity(imageint image, double *dv) const
{
  double n[3];
  SDPDVE::image_flags(image, n);
  SDPDVE::box_matrix_times(domain->h_rate, n, dv);
}

// v <- v - sign (xcmimage . h_rate) for the owned atoms of rigid bodies: sign = 1 takes the
// velocities the base class set in the body's frame to the frame of each atom's image
void FixRigidSmallLE::shift_image_velocities(double sign)
{
  if (!domain->deform_vremap) return;
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom2body[i] < 0) continue;
    double dv[3];
    image_velocity(xcmimage[i], dv);
    for (int k = 0; k < 3; k++) v[i][k] -= sign * dv[k];
  }
}

/* ----------------------------------------------------------------------
   as FixRigidSmall::setup_pre_neighbor, with the bodies' vcm and angular momenta formed from
   the atoms' velocities in the body's frame
------------------------------------------------------------------------- */

void FixRigidSmallLE::setup_pre_neighbor()
{
  if (reinitflag && setupflag) place_image_atoms_in_current_box(true);
  if (reinitflag || !setupflag)
    setup_bodies_static();
  else
    pre_neighbor();
  if ((reinitflag || !setupflag) && !inpfile) {
    shift_image_velocities(-1.0);
    setup_bodies_dynamic();
    shift_image_velocities(1.0);
  }
  setupflag = 1;
}

void FixRigidSmallLE::setup(int vflag)
{
  FixRigidSmall::setup(vflag);
  shift_image_velocities(1.0);
}

void FixRigidSmallLE::initial_integrate(int vflag)
{
  FixRigidSmall::initial_integrate(vflag);
  shift_image_velocities(1.0);
  SDPDVE::domain_box(domain, placed_box);
  placed = true;
}

/* ----------------------------------------------------------------------
   FixRigidSmall::set_xv stores an atom of image n (xcmimage, relative to its body's centre) at
   x_unwrapped - n . h with the box h of that moment; the box has changed since by dh: the atom
   moves by -n . dh, to where the body places it in the current box (then the ghosts follow)
------------------------------------------------------------------------- */

void FixRigidSmallLE::place_image_atoms_in_current_box(bool communicate)
{
  if (!placed) return;
  double dh[6];
  SDPDVE::domain_box(domain, dh);
  for (int k = 0; k < 6; k++) dh[k] -= placed_box[k];
  bool moved = false;
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom2body[i] < 0) continue;
    double n[3], shift[3];
    SDPDVE::image_flags(xcmimage[i], n);
    if (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0) continue;
    SDPDVE::box_matrix_times(dh, n, shift);
    for (int d = 0; d < 3; d++) x[i][d] -= shift[d];
    moved = true;
  }
  SDPDVE::domain_box(domain, placed_box);
  if (!communicate) return;
  int any = 0, mine = moved ? 1 : 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) comm->forward_comm();
}

void FixRigidSmallLE::final_integrate()
{
  FixRigidSmall::final_integrate();
  shift_image_velocities(1.0);
}

/* ----------------------------------------------------------------------
   a box flip since the atoms were placed (placed_box: this step's box before fix deform's
   pre_exchange flipped it) changed xy by m xprd, xz by n xprd + p xy and yz by p yprd: the bodies'
   image flags are relabelled as Domain::image_flip(m, n, p) relabels the atoms'
------------------------------------------------------------------------- */

void FixRigidSmallLE::flip_body_images()
{
  if (!placed || !domain->triclinic) return;
  const int p = static_cast<int>(std::lround((domain->yz - placed_box[3]) / domain->yprd));
  const int n = static_cast<int>(
      std::lround((domain->xz - placed_box[4] - p * placed_box[5]) / domain->xprd));
  const int m = static_cast<int>(std::lround((domain->xy - placed_box[5]) / domain->xprd));
  if (m == 0 && n == 0 && p == 0) return;
  for (int ibody = 0; ibody < nlocal_body; ibody++) {
    imageint &image = body[ibody].image;
    imageint xbox = (image & IMGMASK) - IMGMAX;
    imageint ybox = (image >> IMGBITS & IMGMASK) - IMGMAX;
    const imageint zbox = (image >> IMG2BITS) - IMGMAX;
    ybox -= p * zbox;
    xbox -= m * ybox + n * zbox;
    image = ((imageint) (xbox + IMGMAX) & IMGMASK) |
        (((imageint) (ybox + IMGMAX) & IMGMASK) << IMGBITS) |
        (((imageint) (zbox + IMGMAX) & IMGMASK) << IMG2BITS);
  }
  SDPDVE::domain_box(domain, placed_box);
}

/* ----------------------------------------------------------------------
   a centre of mass remapped across a boundary moves to another image: its velocity changes by
   that image's velocity, as an atom's does in Domain::pbc
------------------------------------------------------------------------- */

void FixRigidSmallLE::pre_neighbor()
{
  flip_body_images();
  std::vector<imageint> before(nlocal_body);
  for (int ibody = 0; ibody < nlocal_body; ibody++) before[ibody] = body[ibody].image;
  FixRigidSmall::pre_neighbor();
  if (!domain->deform_vremap) return;
  for (int ibody = 0; ibody < nlocal_body; ibody++) {
    if (body[ibody].image == before[ibody]) continue;
    double dv_new[3], dv_old[3];
    image_velocity(body[ibody].image, dv_new);
    image_velocity(before[ibody], dv_old);
    // remapped from image n_old to n_new: the centre now stands in a frame moving at
    // -(n_new - n_old) . h_rate relative to the old one
    for (int k = 0; k < 3; k++) body[ibody].vcm[k] -= dv_new[k] - dv_old[k];
  }
}

#endif
