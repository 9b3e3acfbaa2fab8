/* -*- c++ -*- ----------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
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
