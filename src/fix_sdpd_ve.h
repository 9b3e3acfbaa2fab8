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

#include <vector>

namespace SDPDVE {
enum class ConformationNoise;    // sdpd_ve_conformation_noise.h
enum class StepStatus;           // sdpd_ve_conformation.h
}    // namespace SDPDVE

namespace LAMMPS_NS {

// Integrates positions, velocities (velocity Verlet) and the conformation tensor in its
// eigen-representation (sdpd_ve_conformation.h) of the atoms in the group, with the conformation
// noise of Howto_sdpd_ve §5 (sdpd_ve_conformation_noise.h) as a Strang-split sub-step.
class FixSDPDVE : public Fix {
 public:
  FixSDPDVE(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void post_run() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  enum class Rotation { JACOBI, CAYLEY };
  Rotation rotation;
  SDPDVE::ConformationNoise noise_model;
  int seed;
  double dtv, dtf;
  double nrepairs;    // cumulative count of eigenvalues reset to the floor (this rank)
  double nrepairs_reported;
  class PairSDPDVE *pair;
  class AtomVecSDPDVE *avec;

  void conformation_half_step(bool implicit);
  void conformation_noise_step();
  template <class Step> void for_polymer_atoms(Step step);
  void energy_half_step(double kick_share);
  void count_status(SDPDVE::StepStatus, int i);
  double total_repairs();    // nrepairs summed over the ranks
  void check_timestep_limits();
  std::vector<double> max_step;    // per type: the largest displacement per step allowed
};

}    // namespace LAMMPS_NS

#endif
#endif
