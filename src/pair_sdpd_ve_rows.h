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

// The row functions of pair sdpd/ve: each sweeps the neighbours of one atom, in chunks of
// ROW_CHUNK, over contiguous scratch columns: gather-and-compute (vectorised: no branch and no
// store to another atom, so the compiler turns it into SIMD code, cloned for AVX2/FMA where the
// CPU has it, sdpd_ve_simd.h), then a scalar sweep that scatters to the neighbours. The physics
// of one pair is in scalar one-pair functions: SDPDVE::pair_interaction (sdpd_ve_pair.h) for the
// force row, SDPDVE::wall_sum_terms and wall_pair_force (sdpd_ve_wall.h) for the wall rows; these
// functions only lay them out over a row and pick the instantiation for the run-time flags (the
// way LAMMPS' OPENMP styles keep their eval<>). test_rows checks each row against them.

#ifndef LMP_PAIR_SDPD_VE_ROWS_H
#define LMP_PAIR_SDPD_VE_ROWS_H

#include "lmptype.h"

#include "sdpd_ve_kernel.h"

#include <cstdint>

namespace LAMMPS_NS {
namespace SDPDVERows {

  // a chunk's scratch columns have a fixed stride (addresses are immediate offsets) and stay in
  // the L1 cache
  constexpr int ROW_CHUNK = 128;

  // columns of the per-neighbour scratch of one chunk, each ROW_CHUNK long
  enum Column {
    COL_FX,
    COL_FY,
    COL_FZ,                  // force on i from j
    COL_VW,                  // 9: v_ij (x) omega_ij, added to kappa of i and j
    COL_DEJ = COL_VW + 9,    // dE_j/dt and its irreversible part over T_j (thermal)
    COL_DSJ,
    COL_DRAW,                  // 8: the pair's noise numbers: D(D+1)/2 for dW, then one for dV
    COL_REV = COL_DRAW + 8,    // 3: the reversible part of the force on i from j (virial)
    NCOL = COL_REV + 3,
    COL_W = COL_FX,    // density pass: W(r_ij) and r_ij^2
    COL_RSQ = COL_FY
  };

  // Stage 1 for one atom: W(r_ij) and r_ij^2 of the neighbours jlist[0..jnum) into w_out and
  // rsq_out (zero weight beyond the support), and the in-range bits of the force pass
  // (sdpd_ve_in_range.h: set where 0 < r_ij^2 < force_cutsq, so that coincident atoms, those
  // beyond the support and pairs of two solid particles, force_cutsq 0, are skipped) into
  // bits[0 .. in_range_words(jnum)); returns sum_j W(r_ij). Per type pair arrays (inv_h, w0,
  // force_cutsq) are indexed by the type of j; same_types: they are the same for every type of j
  // (SDPDVEMaterial::Rows::density_same), read once instead of per neighbour.
  using DensityRowFn = double (*)(const double *xi, const double *x, const int *jlist, int jnum,
                                  const int *type, const double *inv_h, const double *w0,
                                  const double *force_cutsq, double *w_out, double *rsq_out,
                                  std::uint64_t *bits);
  DensityRowFn density_row_for(SDPDVE::KernelType kernel, bool same_types);

  // Stage 3 for one atom: what the force row reads (SDPDVE::PairInput's sources). Arrays are
  // indexed by atom (x, v: 3 per atom, stress: 6) or, for the per type pair rows, by the type of
  // j: a, b the friction constants (SDPDVEMaterial::Rows::friction_a, friction_b), amp_a, amp_b
  // the noise amplitudes (noise_a, noise_b); d, d_all the densities d_i, d_j.
  struct ForceRowInput {
    double x[3], v[3], s[6], d, t, cv;
    tagint tag;
    const double *x_all, *v_all, *s_all, *d_all, *t_all, *cv_type;
    const int *type;
    const tagint *tag_all;
    const double *inv_h, *w0_over_h, *friction_a, *friction_b, *noise_a, *noise_b, *conductivity;
    int same_type;    // the type j whose constants a same-types row reads
    double kT, inv_dt;
  };

  struct ForceRowSums {
    double f[3], kappa[9], de, ds;
  };

  // Forces, velocity-gradient sums and thermal rates of one atom with its in-range neighbours
  // jc[0..n): per neighbour into the columns, summed for i. The momentum-noise numbers must be
  // in the COL_DRAW columns already.
  using ForceRowFn = void (*)(const ForceRowInput &in, const int *jc, int n, double *columns,
                              ForceRowSums &sums);
  // kappa: the velocity gradient is wanted (without it the stress is isotropic, one number per
  // neighbour); virial: the reversible part of each force is kept (COL_REV); same_types: the
  // constants (and the heat capacity of j) are the same for every type j of the row's pairs
  // (SDPDVEMaterial::Rows::force_same), read once from in.same_type
  ForceRowFn force_row_for(SDPDVE::KernelType kernel, int dimension, bool noise, bool thermal,
                           bool kappa, bool virial, bool same_types);

  // Adds a chunk's columns to the neighbours j < nlimit: force, velocity-gradient sums and
  // thermal rates
  using ScatterRowFn = void (*)(const int *jc, int n, int nlimit, const double *columns, double *f,
                                double *kappa, double *energy_rate, double *entropy_rate);
  ScatterRowFn scatter_row_for(bool kappa, bool thermal, int dimension);

  // Stage 2 for one solid atom w (compute_wall_extrapolation, sdpd_ve_wall.h): over its
  // fluid-solid candidate pairs (neighbour list, skin included) with the fluid atoms
  // fluid[0..n) and their type pair rows tp[0..n), the sums of the generalized wall boundary
  // condition over the pairs in range: SDPDVE::wall_sum_terms (sdpd_ve_wall.h) of each pair.
  struct WallRowCommon {
    double x[3], v[3], d;    // the solid atom
    double z_factor;         // 1 in 3D, 0 in 2D (A_fw has no z row)
    const double *x_all, *v_all, *d_all;
    const double *inv_h, *w0, *friction_a, *friction_b, *force_cutsq;    // per type pair
  };
  struct WallRowInput : WallRowCommon {
    double L[9];            // the body's rigid velocity gradient (zero: translation only)
    const double *p_all;    // P_f/d_f^2 (wall_polymer mirror) or Pi_f/d_f^2 (6 per atom)
    const int *type;
    const double *mass;    // per type, for the hydrostatic moment
  };
  struct WallRowSums {
    double w, p[6], moment[3], flux[3], gamma[6];    // (wall_sums' columns, in that order)
  };
  using WallRowFn = void (*)(const WallRowInput &in, const int *fluid, const int *tp, int n,
                             WallRowSums &sums);
  // stress6: Pi_f (wall_polymer extrapolate) instead of P_f alone; hydrostatic: the moment
  // sum W rho_f r_fw
  WallRowFn wall_row_for(SDPDVE::KernelType kernel, bool stress6, bool hydrostatic);

  // Stage 3 for one solid atom w (PairSDPDVE::apply_wall_pair_forces), over the same pairs: the
  // fluid-solid forces beyond compute_forces' friction and pressure, into the columns as the
  // force row leaves them for scatter_row (COL_FX..COL_FZ: minus the force on the fluid atom;
  // COL_VW: what kappa of the fluid atom adds; COL_REV: minus its reversible part, the mirrored
  // polymer's) and COL_IN (1 in range, else 0); returns in
  // on_wall the sum of the forces on w: SDPDVE::wall_pair_force (sdpd_ve_wall.h) of each pair.
  // noise: the mirror's noise force A_fw y_w; mirror: wall_polymer mirror's polymer force and
  // kappa.
  constexpr int COL_IN = COL_DRAW;
  struct WallForceInput : WallRowCommon {
    double slip[3], noise[3];       // of the solid atom: v - v_seen, y_w
    const double *s_all, *p_all;    // Pi_f/d_f^2 (6 per atom), P_f/d_f^2
  };
  using WallForceRowFn = void (*)(const WallForceInput &in, const int *fluid, const int *tp, int n,
                                  double *columns, double *on_wall);
  WallForceRowFn wall_force_row_for(SDPDVE::KernelType kernel, bool noise, bool mirror);

  // The momentum-noise numbers of a chunk into the COL_DRAW columns: for each pair its
  // counter-based numbers keyed on both tags, so that i-j and j-i draw the same (uniform:
  // variance-matched 32-bit uniforms in SIMD lanes; gaussian: normals, with `extra` numbers
  // after the D(D+1)/2 of the momentum noise)
  void uniform_noise_row(std::uint64_t seed, std::uint64_t step, tagint tag_i, const tagint *tag,
                         const int *jc, int n, double *columns);
  void gaussian_noise_row(std::uint64_t seed, std::uint64_t step, tagint tag_i, const tagint *tag,
                          const int *jc, int n, int count, double *columns);

}    // namespace SDPDVERows
}    // namespace LAMMPS_NS

#endif
