/* -*- c++ -*- ----------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sdpd/ve,FixSDPDVE);
// clang-format on
#else

#ifndef LMP_FIX_SDPD_VE_H
#define LMP_FIX_SDPD_VE_H

#include "fix.h"

namespace LAMMPS_NS {

// Integrates positions, velocities (velocity Verlet) and the conformation tensor in its
// eigen-representation (sdpd_ve_conformation.h) of the atoms in the group.
class FixSDPDVE : public Fix {
 public:
  FixSDPDVE(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void post_run() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  enum class Rotation { JACOBI, CAYLEY };
  Rotation rotation;
  double dtv, dtf;
  double nrepairs;          // cumulative count of eigenvalues reset to the floor (this rank)
  double nrepairs_reported;
  class PairSDPDVE *pair;
  class AtomVecSDPDVE *avec;

  void conformation_half_step(bool implicit);
};

}    // namespace LAMMPS_NS

#endif
#endif
