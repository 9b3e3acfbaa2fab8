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

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(sdpd/ve/thermo,ComputeSDPDVEThermo);
// clang-format on
#else

#ifndef LMP_COMPUTE_SDPD_VE_THERMO_H
#define LMP_COMPUTE_SDPD_VE_THERMO_H

#include "compute.h"

namespace LAMMPS_NS {

// GENERIC diagnostics of the non-isothermal model (sdpd_ve_thermal.h), summed over the group:
// kinetic, internal and total energy, solvent, polymer and total entropy (kB = 1), and the
// entropy production rate of the last force computation.
class ComputeSDPDVEThermo : public Compute {
 public:
  ComputeSDPDVEThermo(class LAMMPS *, int, char **);
  ~ComputeSDPDVEThermo() override;
  void init() override;
  void compute_vector() override;

 private:
  class PairSDPDVE *pair;
  class AtomVecSDPDVE *avec;
};

}    // namespace LAMMPS_NS

#endif
#endif
