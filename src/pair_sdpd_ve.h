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

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sdpd/ve,PairSDPDVE);
// clang-format on
#else

#ifndef LMP_PAIR_SDPD_VE_H
#define LMP_PAIR_SDPD_VE_H

#include "pair.h"
#include "pair_sdpd_ve_rows.h"

#include "sdpd_ve_kernel.h"
#include "sdpd_ve_material.h"
#include "sdpd_ve_virial.h"

#include <cstdint>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// Viscoelastic SDPD forces (Howto_sdpd_ve §1-§4): summation density, reversible stress
// Pi = P 1 - n kB T (f c - 1), dimension-general viscous friction, velocity gradient per particle.
// The computation runs in explicit stages, each followed by its communication:
//   1. number density d_i      -> reverse comm (newton on); Pi_i / d_i^2 of owned atoms;
//      forward comm to ghosts of d_i, and of Pi_i / d_i^2 with a polymer (the conformation is
//      not on the ghosts: the atom style does not send it)
//   2. ghosts: T_i and P_i / d_i^2 (a Newtonian fluid: Pi_i / d_i^2 = P_i / d_i^2 1)
//   3. pair forces (with the momentum noise, Howto_sdpd_ve §5.1, when on), the sum for kappa_i
//      and, for the thermal model, dE_i/dt and dS_i/dt -> reverse comm (newton on);
//      kappa_i /= d_i, then the reversible work -d_i (Pi_i/d_i^2) : kappa_i
// With solid types, the solid boundary (SDPDVESolidBoundary) adds its stages: in stage 2 the
// rigid velocity gradient of the bodies and the wall extrapolation (sums over the fluid-solid
// pairs per solid atom -> reverse comm; stress, slip and noise velocity -> forward comm), in
// stage 3 a pass over the same pairs for the mirror's noise and polymer (before kappa's reverse
// comm).
class PairSDPDVE : public Pair {
 public:
  PairSDPDVE(class LAMMPS *);
  ~PairSDPDVE() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  void setup() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  void *extract(const char *, int &) override;
  // Pi_i / d_i^2 of atom i (owned or ghost) from the last force computation
  const double *stress_over_density(int i) const { return stress_d2[i]; }
  double memory_usage() override;

  // the per-type material table (pair_coeff), what the fix and the computes read
  const SDPDVEMaterial &material() const { return *material_table; }
  double temperature() const { return kT; }
  bool noise() const { return noise_flag; }
  // non-isothermal model (sdpd_ve_thermal.h): energies evolve, T_i = E_i / C_v
  bool thermal() const { return thermal_flag; }
  // dE_i/dt of the last force computation, and its irreversible part over T_i (owned atoms)
  const double *energy_rate() const { return energy_rates; }
  const double *entropy_rate() const { return entropy_rates; }

 public:
  // what the solid boundary (sdpd_ve_solid_boundary.h) reads of the pair style's settings, and
  // the pair's communication and virial it uses
  SDPDVE::KernelType kernel() const { return kernel_type; }
  bool central_friction() const { return central_flag; }
  bool flux_stress() const { return momentum_flux_virial; }
  bool gaussian_noise() const { return gaussian_flag; }
  int noise_seed() const { return seed; }
  void communicate_forward(int solid_stage, int size);
  void communicate_reverse(int solid_stage, int size);
  void tally_virial(int i, int j, const SDPDVE::SymmetricMatrix &v);

 protected:
  double kT;    // kB T, energy units (isothermal)
  SDPDVE::KernelType kernel_type;
  class SDPDVEMaterial *material_table;         // per type and type pair: pair_coeff's values
  class SDPDVESolidBoundary *solid_boundary;    // walls and bodies (pair_coeff I I h solid)
  double **cut;                                 // per type pair cutoff = kernel support
  bool noise_flag;                              // momentum noise on
  bool gaussian_flag;           // normal rather than variance-matched uniform numbers
  bool thermal_flag;            // energies evolve (non-isothermal model)
  bool kappa_flag;              // compute the velocity gradient (init_style decides)
  bool any_polymer;             // a type has a polymer (init_style)
  bool any_solid;               // a type is solid (init_style)
  bool central_flag;            // friction central: b e (e . v_ij) only
  bool momentum_flux_virial;    // stress flux: tally sum r_b f_a (sdpd_ve_virial.h)
  int seed;                     // of the counter-based generator (sdpd_ve_noise.h)

  bool density_checked = false;    // the mass density against the equation of state's (setup)
  int comm_stage;    // which array the comm calls pack: STAGE_DENSITY, STAGE_FORCE or a solid one
  int nmax;
  double **stress_d2;                      // Pi_i / d_i^2 (xx yy zz xy xz yz), owned and ghost
  double *temperatures;                    // T_i, owned and ghost (thermal yes; else null)
  double *energy_rates, *entropy_rates;    // dE_i/dt, irreversible dS_i/dt (thermal yes)
  class AtomVecSDPDVE *avec;
  bool is_solid(int type) const { return material_table->solid(type); }
  const SDPDVEMaterial::Rows &rows() const { return material_table->rows(); }

  // the in-range neighbours of list entry ii, found by the density pass, as one bit per entry of
  // its neighbour list (bit k of word k / 64 from in_range_first[ii], sdpd_ve_in_range.h): 16
  // bytes per atom where a list of indices took 300; the force pass expands them into in_range_row
  std::vector<uint64_t> in_range_bits;
  std::vector<int> in_range_first;
  std::vector<int> in_range_row;
  std::vector<double> row_columns;    // per-neighbour scratch of one chunk of a row

  void allocate();
  void compute_density();
  void grow_per_atom_arrays();
  void compute_stress_over_density(int first, int last, bool with_polymer);
  void compute_ghost_stress_over_density();
  // values per ghost of the density stage: the density, and S = Pi/d^2 of a polymer fluid
  int density_forward_size() const { return any_polymer ? 7 : 1; }
  SDPDVERows::ForceRowInput force_row_common() const;
  void set_force_row_atom(SDPDVERows::ForceRowInput &in, int i) const;
  void compute_forces();
  void finish_pair_sums();
  void tally_row_virial(int i, const int *jc, int n, const double *weight);
};

}    // namespace LAMMPS_NS

#endif
#endif
