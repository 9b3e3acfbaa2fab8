/* -*- c++ -*- ----------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sdpd/ve,PairSDPDVE);
// clang-format on
#else

#ifndef LMP_PAIR_SDPD_VE_H
#define LMP_PAIR_SDPD_VE_H

#include "pair.h"

#include "sdpd_ve_eos.h"
#include "sdpd_ve_friction.h"
#include "sdpd_ve_kernel.h"
#include "sdpd_ve_polymer.h"
#include "sdpd_ve_thermal.h"

#include <cstdint>
#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace SDPDVERows {
  struct WallRowCommon;    // pair_sdpd_ve_rows.h
}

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
// With solid types, stage 2 adds the wall extrapolation (sums over the fluid-solid pairs per
// solid atom -> reverse comm; slip and noise velocity -> forward comm) and stage 3 a pass over
// the same pairs for the mirror's noise and polymer (before kappa's reverse comm).
class PairSDPDVE : public Pair {
 public:
  using EOS = SDPDVE::EOS;
  using Solvent = SDPDVE::Solvent;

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

  // what the fix and the computes read
  const SDPDVE::PolymerParams &polymer(int type) const { return polymer_[type]; }
  double temperature() const { return kT; }
  bool noise() const { return noise_flag; }
  // non-isothermal model (sdpd_ve_thermal.h): energies evolve, T_i = E_i / C_v
  bool thermal() const { return thermal_flag; }
  double heat_capacity(int type) const { return heat_capacity_[type]; }
  double sound_speed(int type) const { return solvent[type].sound_speed; }
  double smoothing_length(int type) const { return h[type][type]; }
  double viscosity(int type) const { return eta[type][type]; }
  // dE_i/dt of the last force computation, and its irreversible part over T_i (owned atoms)
  const double *energy_rate() const { return energy_rate_; }
  const double *entropy_rate() const { return entropy_rate_; }
  // solvent pressure P(rho) of the equation of state of a type
  double pressure(int type, double rho) const;
  // a solid type (pair_coeff I I h solid): no conformation, moved only by LAMMPS
  bool solid(int type) const { return solid_[type] != 0; }

 protected:
  double kT;    // kB T, energy units (isothermal)
  SDPDVE::KernelType kernel_type;
  std::vector<Solvent> solvent;                   // per type
  std::vector<SDPDVE::PolymerParams> polymer_;    // per type
  std::vector<double> heat_capacity_;    // per type, C_v per particle (kB = 1), thermal model
  std::vector<int> solid_;               // per type: 1 for a solid type
  double **cut;                          // per type pair cutoff = kernel support
  double **h, **eta, **zeta;             // per type pair: smoothing length, shear, bulk viscosity
  double **conductivity;                 // per type pair: thermal conductivity kappa_T
  bool noise_flag;                       // momentum noise on
  bool gaussian_noise;                   // normal rather than variance-matched uniform numbers
  bool thermal_flag;                     // energies evolve (non-isothermal model)
  bool kappa_flag;                       // compute the velocity gradient (init_style decides)
  bool any_polymer;                      // a type has a polymer (init_style)
  bool central_friction;                 // friction central: b e (e . v_ij) only
  bool momentum_flux_virial;             // stress flux: tally sum r_b f_a (sdpd_ve_virial.h)
  int seed;                              // of the counter-based generator (sdpd_ve_noise.h)
  std::vector<std::vector<SDPDVE::Kernel>> kernel;    // per type pair
  // pair_style ... gravity: the fluid's body-force acceleration, for the wall pressure
  double gravity[3] = {0.0, 0.0, 0.0};
  // pair_style ... wall_acceleration yes: the solid atoms' own acceleration in that term, from
  // their velocities at successive force evaluations, kept by a fix STORE/ATOM
  bool wall_acceleration = false;
  class FixStoreAtom *wall_acceleration_store = nullptr;
  // pair_style ... wall_polymer mirror (default): the polymer stress of each fluid atom mirrored
  // onto its solid neighbours pair by pair, and kappa counting those pairs accordingly, so that
  // the reversible polymer coupling conserves energy (apply_wall_pair_forces); extrapolate:
  // Adami's Shepard average of the polymer stress on the solid atom, the mirror velocity in kappa
  bool wall_polymer_mirror = true;
  double *pressure_d2_ = nullptr;    // P_i / d_i^2 (wall_polymer mirror with solid types)
  bool hydrostatic_term() const
  {
    return wall_acceleration || gravity[0] != 0.0 || gravity[1] != 0.0 || gravity[2] != 0.0;
  }
  // the per-atom wall sums a step forms and communicates (the hydrostatic moment only with it)
  int wall_sum_count() const;

  int comm_stage;    // which array the comm calls pack
  int nmax;
  double **stress_d2;                      // Pi_i / d_i^2 (xx yy zz xy xz yz), owned and ghost
  double *temperature_;                    // T_i, owned and ghost (thermal yes; else null)
  double *energy_rate_, *entropy_rate_;    // dE_i/dt, irreversible dS_i/dt (thermal yes)
  // solid atoms (compute_wall_extrapolation, sdpd_ve_wall.h): the sums over fluid neighbours,
  // v - v_mirror, the noise velocity of the mirror, and the velocities the pair forces see (v,
  // plus v - v_mirror for solid atoms)
  double **wall_sums, **wall_slip, **wall_noise, **v_eff;
  // the fluid-solid pairs of the neighbour list (skin included), collected when it is built and
  // grouped by solid atom (a segment of each; compute_wall_extrapolation): the wall stage visits
  // these instead of every pair. Per pair: i and j as in the neighbour list, the fluid atom and
  // the type pair row (type of the solid atom, type of the fluid one)
  struct WallSegment {
    int wall, begin, end;
  };
  std::vector<WallSegment> wall_segments_;
  std::vector<int> wall_cand_i_, wall_cand_j_, wall_cand_fluid_, wall_cand_tp_;
  bool wall_candidates_valid_ = false;
  // solid atoms: the sums A = sum (v_s - v_w) (x) r_sw W, B = sum r_sw (x) r_sw W over solid
  // neighbours, and the rigid velocity gradient L = A B^-1 of the body at each solid atom
  double **rigid_sums, **rigid_gradient;
  bool any_solid;
  class AtomVecSDPDVE *avec;

  // per type pair constants of the pair loops, read by the type of j: row i (ntypes + 1
  // entries) of each, set by init_one. Kernel: 1/h, w0, w0/h; friction a, b (Howto_sdpd_ve §4);
  // noise amplitudes A, B without F/(di dj) (Howto_sdpd_ve §5.1); conductivity kappa_T; the
  // weight w = a/(a+b) of the dissipative virial (Howto_sdpd_ve §12, sdpd_ve_virial.h)
  struct TypeRows {
    int stride = 0;
    std::vector<double> inv_h, w0, w0_over_h, a, b, amp_a, amp_b, conductivity, virial_weight,
        force_cutsq;
    std::vector<double> cv;    // heat capacity per type (1 when isothermal)
    // per type i: its row is the same for every type j, so that the row functions read the
    // constants once (SDPDVERows, uniform): density_uniform over what the density pass reads
    // (inv_h, w0, force_cutsq); force_uniform over what the force pass reads (the other rows,
    // cv), among the types j that reach it (force_cutsq > 0: for a solid i the fluid types
    // only), which read the constants of force_type
    std::vector<char> density_uniform, force_uniform;
    std::vector<int> force_type;
    void find_uniform();
  } rows_;
  // the in-range neighbours of list entry ii, found by the density pass, as one bit per entry of
  // its neighbour list (bit k of word k / 64 from in_range_first[ii], sdpd_ve_in_range.h): 16
  // bytes per atom where a list of indices took 300; the force pass expands them into in_range_row
  std::vector<uint64_t> in_range_bits;
  std::vector<int> in_range_first;
  std::vector<int> in_range_row;
  std::vector<double> columns_;    // per-neighbour scratch of one chunk of a row

  void allocate();
  void coeff_from_file(int, char **);
  std::vector<std::string> read_fluid(const std::string &file, const std::string &name);
  static std::string fluid_file_path(const std::string &file);
  void compute_density();
  void grow_per_atom_arrays();
  void compute_stress_over_density(int first, int last, bool with_polymer);
  void compute_ghost_stress_over_density();
  // values per ghost of the density stage: the density, and S = Pi/d^2 of a polymer fluid
  int density_forward_size() const { return any_polymer ? 7 : 1; }
  void compute_rigid_gradient();
  double **solid_sums(int &ncol) const;
  void compute_wall_extrapolation();
  void collect_wall_candidates();
  void set_wall_row_common(SDPDVERows::WallRowCommon &in) const;
  void set_wall_row_atom(SDPDVERows::WallRowCommon &in, int wall) const;
  void apply_wall_pair_forces();
  void tally_wall_pair_virial(int i, int j, const double *fi, const double *fi_rev);
  void compute_forces();
  void finish_pair_sums();
  void check_noise_images();
  void check_unique_ids();
  void check_conformation_integrated();
  void tally_row_virial(int i, const int *jc, int n, const double *weight);
};

}    // namespace LAMMPS_NS

#endif
#endif
