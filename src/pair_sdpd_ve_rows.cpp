/* ----------------------------------------------------------------------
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

// The row functions of pair sdpd/ve and their dispatch (pair_sdpd_ve_rows.h). The physics of a
// pair is SDPDVE::pair_interaction (sdpd_ve_pair.h) and, for the solid atoms' rows,
// SDPDVE::wall_sum_terms and wall_pair_force (sdpd_ve_wall.h); here it is laid out over a row:
// gather, the one-pair function, store to the chunk's columns.

#include "pair_sdpd_ve_rows.h"

#include "neigh_list.h"

#include "sdpd_ve_in_range.h"
#include "sdpd_ve_noise_simd.h"
#include "sdpd_ve_pair.h"
#include "sdpd_ve_scatter.h"
#include "sdpd_ve_simd.h"
#include "sdpd_ve_wall.h"

#include <cmath>
#include <type_traits>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::SDPDVERows;

namespace {

// the helpers of the row functions: inlined into each row function's clones (a call out of
// the vectorised loop would not vectorise, and a helper compiled for the default target would
// run without the clone's AVX2/AVX-512)
#define SDPD_VE_ROW_INLINE inline __attribute__((always_inline))

// SAME_TYPES: the per type pair constants of the row are the same for every type of j (one
// fluid type, say), so they are read once instead of gathered by the type of each neighbour
template <SDPDVE::KernelType K, bool SAME_TYPES>
SDPD_VE_CLONES double density_row(const double *xi, const double *__restrict x,
                                  const int *__restrict jlist, int jnum, const int *__restrict type,
                                  const double *__restrict inv_h, const double *__restrict w0,
                                  const double *__restrict force_cutsq, double *__restrict w_out,
                                  double *__restrict rsq_out, std::uint64_t *__restrict bits)
{
  const double xt = xi[0], yt = xi[1], zt = xi[2];
  double sum = 0.0;
#pragma omp simd reduction(+ : sum)
  for (int jj = 0; jj < jnum; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    const double dx = xt - x[3 * j], dy = yt - x[3 * j + 1], dz = zt - x[3 * j + 2];
    const double rsq = dx * dx + dy * dy + dz * dz;
    const int jt = SAME_TYPES ? 1 : type[j];
    const double w = w0[jt] * SDPDVE::kernel_shape<K>(std::sqrt(rsq) * inv_h[jt]);
    w_out[jj] = w;
    rsq_out[jj] = rsq;
    sum += w;
  }
  for (int first = 0; first < jnum; first += 64) {
    const int n = jnum - first < 64 ? jnum - first : 64;
    if constexpr (SAME_TYPES) {
      bits[first >> 6] = SDPDVE::in_range_word(rsq_out + first, n, force_cutsq[1]);
    } else {
      std::uint64_t word = 0;
      for (int k = 0; k < n; k++) {
        const double cutsq = force_cutsq[type[jlist[first + k] & NEIGHMASK]];
        const double rsq = rsq_out[first + k];
        word |= static_cast<std::uint64_t>((rsq < cutsq) & (rsq > 0.0)) << k;
      }
      bits[first >> 6] = word;
    }
  }
  return sum;
}

// The pair input of row i and its neighbour j (of type jt, slot k of the chunk): the gather of
// force_row. The atom arrays are the row's (x, v, stress, density, temperature: `in`'s) and the
// noise numbers draw[c stride + k].
template <SDPDVE::KernelType K, int D, bool NOISE, bool THERMAL, bool KAPPA>
SDPD_VE_ROW_INLINE SDPDVE::PairInput
gather_pair(const ForceRowInput &in, const double *__restrict x, const double *__restrict s,
            const double *__restrict density, std::int64_t j, int jt, const double *__restrict draw,
            int k)
{
  constexpr int stride = ROW_CHUNK;
  constexpr int ndraws = SDPDVE::pair_noise_draws(D) + 1;    // with the heat noise
  SDPDVE::PairInput p;
  p.dx = in.x[0] - x[3 * j];
  p.dy = in.x[1] - x[3 * j + 1];
  p.dz = in.x[2] - x[3 * j + 2];
  p.r = std::sqrt(p.dx * p.dx + p.dy * p.dy + p.dz * p.dz);
  p.minus_dw = in.w0_over_h[jt] * SDPDVE::kernel_minus_slope<K>(p.r * in.inv_h[jt]);
  p.didj = in.d * density[j];
  // without the velocity gradient there is no polymer (a polymer always asks for kappa,
  // PairSDPDVE::init_style), so the stress is isotropic: one number of j is read
  p.s[0] = in.s[0] + s[6 * j];
  if constexpr (KAPPA) {
    p.s[1] = in.s[1] + s[6 * j + 1];
    p.s[2] = in.s[2] + s[6 * j + 2];
    p.s[3] = in.s[3] + s[6 * j + 3];
    p.s[4] = in.s[4] + s[6 * j + 4];
    p.s[5] = in.s[5] + s[6 * j + 5];
  }
  p.a = in.friction_a[jt];
  p.b = in.friction_b[jt];
  p.kT = in.kT;
  if constexpr (NOISE) {
    p.amp_a = in.noise_a[jt];
    p.amp_b = in.noise_b[jt];
    p.inv_dt = in.inv_dt;
    p.xi[0] = draw[k];
    p.xi[1] = draw[stride + k];
    p.xi[2] = draw[2 * stride + k];
    if constexpr (D == 3) {
      p.xi[3] = draw[3 * stride + k];
      p.xi[4] = draw[4 * stride + k];
      p.xi[5] = draw[5 * stride + k];
    }
    if constexpr (THERMAL) p.xi[ndraws - 1] = draw[(ndraws - 1) * stride + k];
  }
  if constexpr (THERMAL) {
    p.ti = in.t;
    p.tj = in.t_all[j];
    p.cvi = in.cv;
    p.cvj = in.cv_type[jt];
    p.conductivity = in.conductivity[jt];
    p.sign = in.tag < in.tag_all[j] ? 1.0 : -1.0;
  }
  return p;
}

// What force_row keeps of a pair in its columns (slot k): the force, its reversible part
// (VIRIAL), dE_j/dt and its irreversible part over T_j (THERMAL) and v_ij (x) omega_ij (KAPPA;
// in 2D only the in-plane components xx, xy, yx, yy are nonzero)
template <int D, bool THERMAL, bool KAPPA, bool VIRIAL>
SDPD_VE_ROW_INLINE void store_pair(const SDPDVE::PairOutput &o, double *__restrict columns, int k)
{
  constexpr int stride = ROW_CHUNK;
  columns[COL_FX * stride + k] = o.f[0];
  columns[COL_FY * stride + k] = o.f[1];
  columns[COL_FZ * stride + k] = o.f[2];
  if constexpr (VIRIAL) {
    columns[COL_REV * stride + k] = o.f_rev[0];
    columns[(COL_REV + 1) * stride + k] = o.f_rev[1];
    columns[(COL_REV + 2) * stride + k] = o.f_rev[2];
  }
  if constexpr (THERMAL) {
    columns[COL_DEJ * stride + k] = o.de_j;
    columns[COL_DSJ * stride + k] = o.ds_j;
  }
  if constexpr (KAPPA) {
    double *__restrict vw = columns + COL_VW * stride + k;
    vw[0] = o.vw[0];
    vw[stride] = o.vw[1];
    vw[3 * stride] = o.vw[3];
    vw[4 * stride] = o.vw[4];
    if constexpr (D == 3) {
      vw[2 * stride] = o.vw[2];
      vw[5 * stride] = o.vw[5];
      vw[6 * stride] = o.vw[6];
      vw[7 * stride] = o.vw[7];
      vw[8 * stride] = o.vw[8];
    }
  }
}

// The force on i and kappa_i: sums of a chunk's columns, in loops of their own (in the pair loop,
// twelve more accumulators would not fit the vector registers)
template <int D, bool KAPPA>
SDPD_VE_ROW_INLINE void sum_row_columns(const double *__restrict columns, int n, ForceRowSums &sums)
{
  constexpr int stride = ROW_CHUNK;
  const double *__restrict ofx = columns + COL_FX * stride;
  const double *__restrict ofy = columns + COL_FY * stride;
  const double *__restrict ofz = columns + COL_FZ * stride;
  const double *__restrict ovw = columns + COL_VW * stride;
  double fxi = 0.0, fyi = 0.0, fzi = 0.0;
#pragma omp simd reduction(+ : fxi, fyi, fzi)
  for (int k = 0; k < n; k++) {
    fxi += ofx[k];
    fyi += ofy[k];
    fzi += ofz[k];
  }
  double k0 = 0.0, k1 = 0.0, k2 = 0.0, k3 = 0.0, k4 = 0.0, k5 = 0.0, k6 = 0.0, k7 = 0.0, k8 = 0.0;
  if constexpr (KAPPA && D == 3) {
#pragma omp simd reduction(+ : k0, k1, k2, k3, k4, k5, k6, k7, k8)
    for (int k = 0; k < n; k++) {
      k0 += ovw[k];
      k1 += ovw[stride + k];
      k2 += ovw[2 * stride + k];
      k3 += ovw[3 * stride + k];
      k4 += ovw[4 * stride + k];
      k5 += ovw[5 * stride + k];
      k6 += ovw[6 * stride + k];
      k7 += ovw[7 * stride + k];
      k8 += ovw[8 * stride + k];
    }
  }
  if constexpr (KAPPA && D == 2) {
#pragma omp simd reduction(+ : k0, k1, k3, k4)
    for (int k = 0; k < n; k++) {
      k0 += ovw[k];
      k1 += ovw[stride + k];
      k3 += ovw[3 * stride + k];
      k4 += ovw[4 * stride + k];
    }
  }
  sums.f[0] = fxi;
  sums.f[1] = fyi;
  sums.f[2] = fzi;
  const double ks[9] = {k0, k1, k2, k3, k4, k5, k6, k7, k8};
  for (int c = 0; c < 9; c++) sums.kappa[c] = ks[c];
}

// The force row (ForceRowFn): SDPDVE::pair_interaction (sdpd_ve_pair.h) of each in-range
// neighbour, gathered by gather_pair and kept by store_pair. D: the dimension (in 2D the noise
// has 3 numbers and the velocity gradient 4 nonzero components). VIRIAL: the reversible part of
// each force is kept too. SAME_TYPES: as for density_row over the types j of the row's pairs
// (and their heat capacity), read at in.same_type.
template <SDPDVE::KernelType K, int D, bool NOISE, bool THERMAL, bool KAPPA, bool VIRIAL,
          bool SAME_TYPES>
SDPD_VE_CLONES void force_row(const ForceRowInput &in, const int *__restrict jc, int n,
                              double *__restrict columns, ForceRowSums &sums)
{
  const double *__restrict x = in.x_all;
  const double *__restrict v = in.v_all;
  const double *__restrict s = in.s_all;
  const double *__restrict density = in.d_all;
  const int *__restrict type = in.type;
  const double *__restrict draw = columns + COL_DRAW * ROW_CHUNK;    // drawn before the row
  const double vxi = in.v[0], vyi = in.v[1], vzi = in.v[2];
  const int jt_same = in.same_type;

  // the neighbours as 64-bit indices: a loop whose narrowest type is 32 bits gets eight lanes
  // with AVX2, two vectors for every double, and spills twice the registers
  std::int64_t jw[ROW_CHUNK];
  for (int k = 0; k < n; k++) jw[k] = jc[k];
  double dei = 0.0, dsi = 0.0;
#pragma omp simd reduction(+ : dei, dsi)
  for (int k = 0; k < n; k++) {
    const std::int64_t j = jw[k];
    const int jt = SAME_TYPES ? jt_same : type[j];
    const SDPDVE::PairInput p =
        gather_pair<K, D, NOISE, THERMAL, KAPPA>(in, x, s, density, j, jt, draw, k);
    const SDPDVE::PairOutput o = SDPDVE::pair_interaction<D, !KAPPA, NOISE, THERMAL>(
        p, vxi - v[3 * j], vyi - v[3 * j + 1], vzi - v[3 * j + 2]);
    store_pair<D, THERMAL, KAPPA, VIRIAL>(o, columns, k);
    if constexpr (THERMAL) {
      dei += o.de_i;
      dsi += o.ds_i;
    }
  }
  sum_row_columns<D, KAPPA>(columns, n, sums);
  sums.de = dei;
  sums.ds = dsi;
}

// force_row<K, D, NOISE, THERMAL, KAPPA, VIRIAL, SAME_TYPES> for the run-time flags, in that order:
// each flag picks one of two instantiations
template <SDPDVE::KernelType K, int D, bool... F> ForceRowFn select_force_row(const bool *flag)
{
  if constexpr (sizeof...(F) == 5)
    return force_row<K, D, F...>;
  else
    return *flag ? select_force_row<K, D, F..., true>(flag + 1)
                 : select_force_row<K, D, F..., false>(flag + 1);
}

template <bool KAPPA, bool THERMAL, int D>
void scatter_row(const int *__restrict jc, int n, int nlimit, const double *__restrict columns,
                 double *__restrict f, double *__restrict kappa, double *__restrict energy_rate,
                 double *__restrict entropy_rate)
{
  constexpr int stride = ROW_CHUNK;
  const double *fx = columns + COL_FX * stride, *fy = columns + COL_FY * stride;
  const double *fz = columns + COL_FZ * stride, *vw = columns + COL_VW * stride;
  const double *dej = columns + COL_DEJ * stride, *dsj = columns + COL_DSJ * stride;
  // 3D with kappa: force and velocity gradient four neighbours at a time (sdpd_ve_scatter.h)
  constexpr bool four_at_a_time = KAPPA && D == 3;
  if constexpr (four_at_a_time) {
    static_assert(COL_FY == COL_FX + 1 && COL_FZ == COL_FX + 2 && COL_VW == COL_FX + 3,
                  "the force columns, then the nine kappa columns");
    SDPDVE::scatter_force_kappa(jc, n, nlimit, columns + COL_FX * stride, stride, f, kappa);
    if constexpr (!THERMAL) return;
  }
  for (int k = 0; k < n; k++) {
    const int j = jc[k];
    if (j >= nlimit) continue;
    if constexpr (!four_at_a_time) {
      double *fj = f + 3 * j;
      fj[0] -= fx[k];
      fj[1] -= fy[k];
      fj[2] -= fz[k];
      if constexpr (KAPPA) {    // 2D: the in-plane components xx, xy, yx, yy
        double *kj = kappa + 9 * j;
        for (int c : {0, 1, 3, 4}) kj[c] += vw[c * stride + k];
      }
    }
    if constexpr (THERMAL) {
      energy_rate[j] += dej[k];
      entropy_rate[j] += dsj[k];
    }
  }
}

// the candidates' indices as 64-bit integers (as in force_row: eight 32-bit lanes would split
// every double over two vectors)
inline void widen_indices(const int *__restrict fluid, const int *__restrict tp, int n,
                          std::int64_t *__restrict fw, std::int64_t *__restrict tw)
{
  for (int k = 0; k < n; k++) {
    fw[k] = fluid[k];
    tw[k] = tp[k];
  }
}

// The wall row (WallRowFn): SDPDVE::wall_sum_terms (sdpd_ve_wall.h) of each candidate pair,
// summed; out-of-range candidates add nothing (W = F = 0).
template <SDPDVE::KernelType K, bool STRESS6, bool HYDROSTATIC>
SDPD_VE_CLONES void wall_row(const WallRowInput &in, const int *__restrict fluid,
                             const int *__restrict tp, int n, WallRowSums &sums)
{
  const double *__restrict x = in.x_all;
  const double *__restrict v = in.v_all;
  const double *__restrict density = in.d_all;
  const double *__restrict p = in.p_all;
  const double *__restrict inv_h = in.inv_h;
  const double *__restrict w0 = in.w0;
  const double *__restrict friction_a = in.friction_a;
  const double *__restrict friction_b = in.friction_b;
  const double *__restrict cutsq = in.force_cutsq;
  const int *__restrict type = in.type;
  const double *__restrict mass = in.mass;
  const double xw = in.x[0], yw = in.x[1], zw = in.x[2];
  const double *L = in.L;
  const SDPDVE::WallSolid solid = {{in.v[0], in.v[1], in.v[2]},
                                   1.0 / in.d,
                                   in.z_factor,
                                   {L[0], L[1], L[2], L[3], L[4], L[5], L[6], L[7], L[8]},
                                   {0.0, 0.0, 0.0},
                                   {0.0, 0.0, 0.0}};
  std::int64_t fw[ROW_CHUNK], tw[ROW_CHUNK];
  widen_indices(fluid, tp, n, fw, tw);
  double sw = 0.0, p0 = 0.0, p1 = 0.0, p2 = 0.0, p3 = 0.0, p4 = 0.0, p5 = 0.0;
  double m0 = 0.0, m1 = 0.0, m2 = 0.0, fl0 = 0.0, fl1 = 0.0, fl2 = 0.0;
  double g0 = 0.0, g1 = 0.0, g2 = 0.0, g3 = 0.0, g4 = 0.0, g5 = 0.0;
#pragma omp simd reduction(+ : sw, p0, p1, p2, p3, p4, p5, m0, m1, m2, fl0, fl1, fl2, g0, g1, g2, \
                               g3, g4, g5)
  for (int k = 0; k < n; k++) {
    const std::int64_t f = fw[k], t = tw[k];
    SDPDVE::WallFluid fl;
    fl.r[0] = x[3 * f] - xw, fl.r[1] = x[3 * f + 1] - yw, fl.r[2] = x[3 * f + 2] - zw;
    fl.v[0] = v[3 * f], fl.v[1] = v[3 * f + 1], fl.v[2] = v[3 * f + 2];
    fl.d = density[f];
    if constexpr (STRESS6) {
      fl.s[0] = p[6 * f], fl.s[1] = p[6 * f + 1], fl.s[2] = p[6 * f + 2];
      fl.s[3] = p[6 * f + 3], fl.s[4] = p[6 * f + 4], fl.s[5] = p[6 * f + 5];
    } else {
      fl.p = p[f];
    }
    if constexpr (HYDROSTATIC) fl.mass = mass[type[f]];
    fl.cutsq = cutsq[t], fl.inv_h = inv_h[t], fl.w0 = w0[t];
    fl.friction_a = friction_a[t], fl.friction_b = friction_b[t];
    const SDPDVE::WallSumTerms o = SDPDVE::wall_sum_terms<K, STRESS6, HYDROSTATIC>(solid, fl);
    sw += o.w;
    p0 += o.p[0];
    if constexpr (STRESS6) { p1 += o.p[1], p2 += o.p[2], p3 += o.p[3], p4 += o.p[4], p5 += o.p[5]; }
    if constexpr (HYDROSTATIC) m0 += o.moment[0], m1 += o.moment[1], m2 += o.moment[2];
    fl0 += o.flux[0], fl1 += o.flux[1], fl2 += o.flux[2];
    g0 += o.gamma[0], g1 += o.gamma[1], g2 += o.gamma[2];
    g3 += o.gamma[3], g4 += o.gamma[4], g5 += o.gamma[5];
  }
  sums.w = sw;
  sums.p[0] = p0, sums.p[1] = p1, sums.p[2] = p2, sums.p[3] = p3, sums.p[4] = p4, sums.p[5] = p5;
  sums.moment[0] = m0, sums.moment[1] = m1, sums.moment[2] = m2;
  sums.flux[0] = fl0, sums.flux[1] = fl1, sums.flux[2] = fl2;
  sums.gamma[0] = g0, sums.gamma[1] = g1, sums.gamma[2] = g2;
  sums.gamma[3] = g3, sums.gamma[4] = g4, sums.gamma[5] = g5;
}

// The wall force row (WallForceRowFn): SDPDVE::wall_pair_force (sdpd_ve_wall.h) of each
// candidate pair into the columns
template <SDPDVE::KernelType K, bool NOISE, bool MIRROR>
SDPD_VE_CLONES void wall_force_row(const WallForceInput &in, const int *__restrict fluid,
                                   const int *__restrict tp, int n, double *__restrict columns,
                                   double *on_wall)
{
  constexpr int stride = ROW_CHUNK;
  const double *__restrict x = in.x_all;
  const double *__restrict v = in.v_all;
  const double *__restrict density = in.d_all;
  const double *__restrict sd = in.s_all;
  const double *__restrict pd = in.p_all;
  const double *__restrict inv_h = in.inv_h;
  const double *__restrict w0 = in.w0;
  const double *__restrict friction_a = in.friction_a;
  const double *__restrict friction_b = in.friction_b;
  const double *__restrict cutsq = in.force_cutsq;
  double *__restrict fx = columns + COL_FX * stride;
  double *__restrict fy = columns + COL_FY * stride;
  double *__restrict fz = columns + COL_FZ * stride;
  double *__restrict vw = columns + COL_VW * stride;
  double *__restrict in_range = columns + COL_IN * stride;
  double *__restrict rev = columns + COL_REV * stride;    // the reversible part, for the virial
  const double xw = in.x[0], yw = in.x[1], zw = in.x[2];
  const SDPDVE::WallSolid solid = {{in.v[0], in.v[1], in.v[2]},
                                   1.0 / in.d,
                                   in.z_factor,
                                   {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
                                   {in.slip[0], in.slip[1], in.slip[2]},
                                   {in.noise[0], in.noise[1], in.noise[2]}};
  std::int64_t fw[ROW_CHUNK], tw[ROW_CHUNK];
  widen_indices(fluid, tp, n, fw, tw);
  double wx = 0.0, wy = 0.0, wz = 0.0;
#pragma omp simd reduction(+ : wx, wy, wz)
  for (int k = 0; k < n; k++) {
    const std::int64_t f = fw[k], t = tw[k];
    SDPDVE::WallFluid fl;
    fl.r[0] = x[3 * f] - xw, fl.r[1] = x[3 * f + 1] - yw, fl.r[2] = x[3 * f + 2] - zw;
    fl.d = density[f];
    fl.cutsq = cutsq[t], fl.inv_h = inv_h[t], fl.w0 = w0[t];
    if constexpr (NOISE) fl.friction_a = friction_a[t], fl.friction_b = friction_b[t];
    if constexpr (MIRROR) {
      fl.v[0] = v[3 * f], fl.v[1] = v[3 * f + 1], fl.v[2] = v[3 * f + 2];
      fl.s[0] = sd[6 * f], fl.s[1] = sd[6 * f + 1], fl.s[2] = sd[6 * f + 2];
      fl.s[3] = sd[6 * f + 3], fl.s[4] = sd[6 * f + 4], fl.s[5] = sd[6 * f + 5];
      fl.p = pd[f];
    }
    const SDPDVE::WallPairForce o = SDPDVE::wall_pair_force<K, NOISE, MIRROR>(solid, fl);
    if constexpr (MIRROR) {
      vw[k] = o.vw[0], vw[stride + k] = o.vw[1], vw[2 * stride + k] = o.vw[2];
      vw[3 * stride + k] = o.vw[3], vw[4 * stride + k] = o.vw[4], vw[5 * stride + k] = o.vw[5];
      vw[6 * stride + k] = o.vw[6], vw[7 * stride + k] = o.vw[7], vw[8 * stride + k] = o.vw[8];
    }
    fx[k] = -o.f[0];
    fy[k] = -o.f[1];
    fz[k] = -o.f[2];
    rev[k] = -o.f_rev[0];
    rev[stride + k] = -o.f_rev[1];
    rev[2 * stride + k] = -o.f_rev[2];
    in_range[k] = o.inside;
    wx += o.f[0];
    wy += o.f[1];
    wz += o.f[2];
  }
  on_wall[0] = -wx;
  on_wall[1] = -wy;
  on_wall[2] = -wz;
}

}    // namespace

/* ---------------------------------------------------------------------- */

DensityRowFn SDPDVERows::density_row_for(SDPDVE::KernelType kernel, bool same_types)
{
  using SDPDVE::KernelType;
  if (kernel == KernelType::QUINTIC)
    return same_types ? density_row<KernelType::QUINTIC, true>
                      : density_row<KernelType::QUINTIC, false>;
  return same_types ? density_row<KernelType::WENDLAND_C2, true>
                    : density_row<KernelType::WENDLAND_C2, false>;
}

ForceRowFn SDPDVERows::force_row_for(SDPDVE::KernelType kernel, int dimension, bool noise,
                                     bool thermal, bool kappa, bool virial, bool same_types)
{
  using SDPDVE::KernelType;
  const bool flags[5] = {noise, thermal, kappa, virial, same_types};
  if (kernel == KernelType::QUINTIC)
    return dimension == 3 ? select_force_row<KernelType::QUINTIC, 3>(flags)
                          : select_force_row<KernelType::QUINTIC, 2>(flags);
  return dimension == 3 ? select_force_row<KernelType::WENDLAND_C2, 3>(flags)
                        : select_force_row<KernelType::WENDLAND_C2, 2>(flags);
}

// pick(std::integral_constant<KernelType, K>()) for the run-time kernel K
template <typename Pick> static auto for_kernel(SDPDVE::KernelType kernel, Pick pick)
{
  using SDPDVE::KernelType;
  return kernel == KernelType::QUINTIC
      ? pick(std::integral_constant<KernelType, KernelType::QUINTIC>())
      : pick(std::integral_constant<KernelType, KernelType::WENDLAND_C2>());
}

WallRowFn SDPDVERows::wall_row_for(SDPDVE::KernelType kernel, bool stress6, bool hydrostatic)
{
  return for_kernel(kernel, [&](auto k) -> WallRowFn {
    constexpr SDPDVE::KernelType K = decltype(k)::value;
    if (stress6) return hydrostatic ? wall_row<K, true, true> : wall_row<K, true, false>;
    return hydrostatic ? wall_row<K, false, true> : wall_row<K, false, false>;
  });
}

WallForceRowFn SDPDVERows::wall_force_row_for(SDPDVE::KernelType kernel, bool noise, bool mirror)
{
  return for_kernel(kernel, [&](auto k) -> WallForceRowFn {
    constexpr SDPDVE::KernelType K = decltype(k)::value;
    if (noise) return mirror ? wall_force_row<K, true, true> : wall_force_row<K, true, false>;
    return mirror ? wall_force_row<K, false, true> : wall_force_row<K, false, false>;
  });
}

ScatterRowFn SDPDVERows::scatter_row_for(bool kappa, bool thermal, int dimension)
{
  auto pick = [&](auto dim) -> ScatterRowFn {
    constexpr int D = decltype(dim)::value;
    if (kappa) return thermal ? scatter_row<true, true, D> : scatter_row<true, false, D>;
    return thermal ? scatter_row<false, true, D> : scatter_row<false, false, D>;
  };
  return dimension == 3 ? pick(std::integral_constant<int, 3>())
                        : pick(std::integral_constant<int, 2>());
}

void SDPDVERows::uniform_noise_row(std::uint64_t seed, std::uint64_t step, tagint tag_i,
                                   const tagint *__restrict tag, const int *__restrict jc, int n,
                                   double *columns)
{
  std::uint32_t lo[ROW_CHUNK], hi[ROW_CHUNK];
  for (int k = 0; k < n; k++) {
    const tagint tag_j = tag[jc[k]];
    lo[k] = static_cast<std::uint32_t>(tag_i < tag_j ? tag_i : tag_j);
    hi[k] = static_cast<std::uint32_t>(tag_i < tag_j ? tag_j : tag_i);
  }
  SDPDVE::pair_uniform_rows(static_cast<std::uint32_t>(seed), step, lo, hi, n, ROW_CHUNK,
                            columns + COL_DRAW * ROW_CHUNK);
}

void SDPDVERows::gaussian_noise_row(std::uint64_t seed, std::uint64_t step, tagint tag_i,
                                    const tagint *tag, const int *jc, int n, int count,
                                    double *columns)
{
  double *draw = columns + COL_DRAW * ROW_CHUNK;
  for (int k = 0; k < n; k++) {
    auto rng = SDPDVE::CounterRandom::pair(seed, SDPDVE::NoiseStream::PAIR_MOMENTUM, step, tag_i,
                                           tag[jc[k]]);
    for (int c = 0; c < count; c++) draw[c * ROW_CHUNK + k] = rng.gaussian();
  }
}
