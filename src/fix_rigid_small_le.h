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

// only where LAMMPS' RIGID package is installed
#if __has_include("fix_rigid_small.h")
#ifdef FIX_CLASS
// clang-format off
FixStyle(rigid/small/le,FixRigidSmallLE);
// clang-format on
#else

#ifndef LMP_FIX_RIGID_SMALL_LE_H
#define LMP_FIX_RIGID_SMALL_LE_H

#include "fix_rigid_small.h"

namespace LAMMPS_NS {

// fix rigid/small made correct under Lees-Edwards (fix deform ... remap v). LAMMPS 4Feb2025's
// fix rigid/small remaps a body's centre of mass across the sheared boundary without shifting
// its velocity, and gives the atoms of a body that straddles that boundary vcm + omega x d
// without the velocity offset of their periodic image. Here: the velocity of an atom stored at
// the image n (relative to its body's centre, xcmimage) is v_body - n . h_rate, as Domain::pbc
// shifts atoms that cross; vcm is shifted when the centre of mass is remapped; and the bodies'
// velocities are formed, at setup, from the atoms' velocities taken back to the body's frame.
// The atoms of a body are placed (initial_integrate) in the box of that moment, which fix deform
// (or fix sdpd/ve, bringing its update forward) changes afterwards: an image atom then stands
// off by the box change times its image (the body is sheared by one step's box change where the
// forces see it, and with reinit yes the setup reads that offset into the body's shape, a little
// more at every run). post_integrate brings a single fix deform's box update forward (as fix
// sdpd/ve does; it is idempotent) and puts the image atoms where the body places them in that
// box; the setup of a run with reinit yes does the same first. A box flip (fix deform ... flip
// yes) relabels the periodic images: Domain::image_flip relabels the atoms' image flags, and
// pre_neighbor relabels the bodies' the same way (else xcmimage, the atom's image minus its
// body's, is off by a box length along x for a body whose centre lies in another y image, and
// set_xv puts its atoms a box length from where the neighbour lists hold them).
// Same syntax and options as fix rigid/small; without remap v it is fix rigid/small.
class FixRigidSmallLE : public FixRigidSmall {
 public:
  FixRigidSmallLE(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void post_integrate() override;
  void setup_pre_neighbor() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void pre_neighbor() override;

 protected:
  void shift_image_velocities(double sign);
  void image_velocity(imageint image, double *dv) const;
  void place_image_atoms_in_current_box(bool communicate);
  void flip_body_images();
  // the box (xprd yprd zprd yz xz xy) the atoms were placed in (initial_integrate, then
  // place_image_atoms_in_current_box)
  double placed_box[6] = {0, 0, 0, 0, 0, 0};
  bool placed = false;
  class Fix *deform_fix = nullptr;    // the single fix deform with remap v, if any
};

}    // namespace LAMMPS_NS

#endif
#endif
#endif
