/* ----------------------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

// only where LAMMPS' RIGID package is installed
#if __has_include("fix_rigid_small.h")

#include "fix_rigid_small_le.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "fix_deform.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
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
  deform_fix = nullptr;
  if (domain->deform_vremap) {
    const auto deforms = modify->get_fix_by_style("^deform");
    if (deforms.size() == 1) deform_fix = deforms[0];
  }
}

/* the box of this step (a single fix deform's update brought forward), and the image atoms of
   the bodies placed in it; the ghosts follow at this step's communication */
void FixRigidSmallLE::post_integrate()
{
  if (deform_fix && update->ntimestep % deform_fix->nevery == 0) deform_fix->end_of_step();
  place_image_atoms_in_current_box(false);
}

/* ----------------------------------------------------------------------
   the velocity of the periodic image n = (nx, ny, nz) relative to the box at rest: n . h_rate
   (the offset Domain::pbc applies to an atom that crosses the boundaries under remap v)
------------------------------------------------------------------------- */

void FixRigidSmallLE::image_velocity(imageint image, double *dv) const
{
  const int nx = (image & IMGMASK) - IMGMAX;
  const int ny = (image >> IMGBITS & IMGMASK) - IMGMAX;
  const int nz = (image >> IMG2BITS) - IMGMAX;
  const double *rate = domain->h_rate;    // xx yy zz yz xz xy
  dv[0] = nx * rate[0] + ny * rate[5] + nz * rate[4];
  dv[1] = ny * rate[1] + nz * rate[3];
  dv[2] = nz * rate[2];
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
  const double box[6] = {domain->xprd, domain->yprd, domain->zprd,
                         domain->yz,   domain->xz,   domain->xy};
  std::copy(box, box + 6, placed_box);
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
  const double dh[6] = {domain->xprd - placed_box[0], domain->yprd - placed_box[1],
                        domain->zprd - placed_box[2], domain->yz - placed_box[3],
                        domain->xz - placed_box[4],   domain->xy - placed_box[5]};
  bool moved = false;
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom2body[i] < 0) continue;
    const int nx = (xcmimage[i] & IMGMASK) - IMGMAX;
    const int ny = (xcmimage[i] >> IMGBITS & IMGMASK) - IMGMAX;
    const int nz = (xcmimage[i] >> IMG2BITS) - IMGMAX;
    if (nx == 0 && ny == 0 && nz == 0) continue;
    x[i][0] -= nx * dh[0] + ny * dh[5] + nz * dh[4];
    x[i][1] -= ny * dh[1] + nz * dh[3];
    x[i][2] -= nz * dh[2];
    moved = true;
  }
  const double box[6] = {domain->xprd, domain->yprd, domain->zprd,
                         domain->yz,   domain->xz,   domain->xy};
  std::copy(box, box + 6, placed_box);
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
   a centre of mass remapped across a boundary moves to another image: its velocity changes by
   that image's velocity, as an atom's does in Domain::pbc
------------------------------------------------------------------------- */

void FixRigidSmallLE::pre_neighbor()
{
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
