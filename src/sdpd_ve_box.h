/* -*- c++ -*- ----------------------------------------------------------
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

// Periodic images and the box under Lees-Edwards, shared by fix sdpd/ve and fix rigid/small/le:
// a box matrix in LAMMPS' order (xx yy zz yz xz xy, upper triangular) times an image vector n,
// image flags decoded, and the single fix deform with remap v whose box update both fixes bring
// forward to post_integrate. fix deform sets the box at the end of a step, after the forces, so
// without that the forces of step n would see the periodic images of step n - 1 while the atoms
// are at step n; it computes the box from the step number alone, so calling its end_of_step
// early is idempotent (its own call at the end of the step sets the same box again).

#ifndef SDPD_VE_BOX_H
#define SDPD_VE_BOX_H

#include "domain.h"
#include "fix.h"
#include "lmptype.h"
#include "modify.h"

#include <vector>

namespace SDPDVE {

// out = h n: the displacement (h = the box, domain_box) or the velocity shift (h =
// domain->h_rate) of the image n
inline void box_matrix_times(const double *h, const double *n, double *out)
{
  out[0] = h[0] * n[0] + h[5] * n[1] + h[4] * n[2];
  out[1] = h[1] * n[1] + h[3] * n[2];
  out[2] = h[2] * n[2];
}

// the image flags of a LAMMPS imageint as numbers
inline void image_flags(LAMMPS_NS::imageint image, double *n)
{
  using namespace LAMMPS_NS;
  n[0] = static_cast<double>((image & IMGMASK) - IMGMAX);
  n[1] = static_cast<double>((image >> IMGBITS & IMGMASK) - IMGMAX);
  n[2] = static_cast<double>((image >> IMG2BITS) - IMGMAX);
}

// the box matrix of the domain now, in the order of box_matrix_times
inline void domain_box(const LAMMPS_NS::Domain *domain, double *h)
{
  const double box[6] = {domain->xprd, domain->yprd, domain->zprd,
                         domain->yz,   domain->xz,   domain->xy};
  for (int k = 0; k < 6; k++) h[k] = box[k];
}

// the fix deform commands of a run with remap v (none without remap v); the box update is
// brought forward only where there is exactly one
inline std::vector<LAMMPS_NS::Fix *> remap_v_deforms(LAMMPS_NS::Domain *domain,
                                                     LAMMPS_NS::Modify *modify)
{
  if (!domain->deform_vremap) return {};
  return modify->get_fix_by_style("^deform");
}

// fix deform's box update of this step, brought forward (deform: the single fix deform or null),
// and a box flip made safe.
// When a tilt passes half the box, fix deform's end_of_step schedules a flip (next_reneighbor =
// step + 1) that its pre_exchange performs at the next reneighbouring. The flip remaps every
// atom with Domain::remap_all, which wraps an atom that has crossed a y or z boundary since the
// last reneighbouring without the velocity shift of remap v (Domain::pbc applies it): under
// Lees-Edwards such an atom gains or loses h_rate . n, the shear rate times the box height (a
// spike of viscous heating at a flip, a jump of the peculiar momentum). So when a flip is
// scheduled - by the call here or by the previous step's - this step reneighbours (forced through
// next_reneighbor, which fix deform's end_of_step would otherwise move to step + 1, postponing
// the flip to whatever reneighbouring the atoms' motion triggers), and the atoms are wrapped with
// Domain::pbc first (what Verlet does at a reneighbouring anyway, a few calls later; only at a
// step that reneighbours, where no neighbour list holds the old positions), leaving the flip
// only x to remap, where remap v shifts nothing.
inline void bring_box_update_forward(LAMMPS_NS::Fix *deform, LAMMPS_NS::bigint step,
                                     LAMMPS_NS::Domain *domain, int nlocal)
{
  if (!deform) return;
  const bool flip_was_due = deform->next_reneighbor == step;
  if (step % deform->nevery == 0) deform->end_of_step();
  if (!flip_was_due && deform->next_reneighbor != step + 1) return;
  deform->next_reneighbor = step;
  domain->x2lamda(nlocal);
  domain->pbc();
  domain->lamda2x(nlocal);
}

}    // namespace SDPDVE

#endif
