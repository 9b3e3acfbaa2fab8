/* ----------------------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

// The row functions of pair sdpd/ve and their dispatch (pair_sdpd_ve_rows.h). The physics of a
// pair is SDPDVE::pair_interaction (sdpd_ve_pair.h); here it is laid out over a row.

#include "pair_sdpd_ve_rows.h"

#include "neigh_list.h"

#include "sdpd_ve_in_range.h"
#include "sdpd_ve_noise_simd.h"
#include "sdpd_ve_pair.h"
#include "sdpd_ve_scatter.h"
#include "sdpd_ve_simd.h"

#include <cmath>
#include <type_traits>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::SDPDVERows;

namespace {

// UNIFORM: the per type pair constants of the row are the same for every type of j (one fluid
// type, say), so they are read once instead of gathered by the type of each neighbour
template <SDPDVE::KernelType K, bool UNIFORM>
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
    const int jt = UNIFORM ? 1 : type[j];
    const double w = w0[jt] * SDPDVE::kernel_shape<K>(std::sqrt(rsq) * inv_h[jt]);
    w_out[jj] = w;
    rsq_out[jj] = rsq;
    sum += w;
  }
  for (int first = 0; first < jnum; first += 64) {
    const int n = jnum - first < 64 ? jnum - first : 64;
    if constexpr (UNIFORM) {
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

// The force row (ForceRowFn). D: the dimension (in 2D the noise has 3 numbers and the velocity
// gradient 4 nonzero components). VIRIAL: the reversible part of each force is kept too.
// UNIFORM: as for density_row over the types j of the row's pairs (and their heat capacity),
// read at in.uniform_type.
template <SDPDVE::KernelType K, int D, bool NOISE, bool THERMAL, bool KAPPA, bool VIRIAL,
          bool UNIFORM>
SDPD_VE_CLONES void force_row(const ForceRowInput &in, const int *__restrict jc, int n,
                              double *__restrict columns, ForceRowSums &sums)
{
  const double *__restrict x = in.x_all;
  const double *__restrict v = in.v_all;
  const double *__restrict s = in.s_all;
  const double *__restrict d = in.d_all;
  const double *__restrict temp = in.t_all;
  const double *__restrict cv = in.cv_type;
  const int *__restrict type = in.type;
  const tagint *__restrict tag = in.tag_all;
  const double *__restrict inv_h = in.inv_h;
  const double *__restrict w0_over_h = in.w0_over_h;
  const double *__restrict fa = in.a;
  const double *__restrict fb = in.b;
  const double *__restrict amp_a = in.amp_a;
  const double *__restrict amp_b = in.amp_b;
  const double *__restrict conductivity = in.conductivity;
  constexpr int stride = ROW_CHUNK;
  double *__restrict ofx = columns + COL_FX * stride;
  double *__restrict ofy = columns + COL_FY * stride;
  double *__restrict ofz = columns + COL_FZ * stride;
  double *__restrict ovw = columns + COL_VW * stride;
  double *__restrict odej = columns + COL_DEJ * stride;
  double *__restrict odsj = columns + COL_DSJ * stride;
  double *__restrict orev = columns + COL_REV * stride;
  const double *__restrict draw = columns + COL_DRAW * stride;    // drawn before the row
  constexpr int ndraws = SDPDVE::pair_noise_draws(D) + 1;         // with the heat noise
  const double xt = in.x[0], yt = in.x[1], zt = in.x[2];
  const double vxi = in.v[0], vyi = in.v[1], vzi = in.v[2];
  const double si0 = in.s[0], si1 = in.s[1], si2 = in.s[2], si3 = in.s[3], si4 = in.s[4],
               si5 = in.s[5];
  const tagint tagi = in.tag;
  const int jt_uniform = in.uniform_type;

  // the neighbours as 64-bit indices: a loop whose narrowest type is 32 bits gets eight lanes
  // with AVX2, two vectors for every double, and spills twice the registers
  std::int64_t jw[ROW_CHUNK];
  for (int k = 0; k < n; k++) jw[k] = jc[k];
  double fxi = 0.0, fyi = 0.0, fzi = 0.0, dei = 0.0, dsi = 0.0;
#pragma omp simd reduction(+ : dei, dsi)
  for (int k = 0; k < n; k++) {
    const std::int64_t j = jw[k];
    const int jt = UNIFORM ? jt_uniform : type[j];
    SDPDVE::PairInput p;
    p.dx = xt - x[3 * j];
    p.dy = yt - x[3 * j + 1];
    p.dz = zt - x[3 * j + 2];
    p.r = std::sqrt(p.dx * p.dx + p.dy * p.dy + p.dz * p.dz);
    p.minus_dw = w0_over_h[jt] * SDPDVE::kernel_minus_slope<K>(p.r * inv_h[jt]);
    p.didj = in.d * d[j];
    // without the velocity gradient there is no polymer (a polymer always asks for kappa,
    // PairSDPDVE::init_style), so the stress is isotropic: one number of j is read
    p.s[0] = si0 + s[6 * j];
    if constexpr (KAPPA) {
      p.s[1] = si1 + s[6 * j + 1];
      p.s[2] = si2 + s[6 * j + 2];
      p.s[3] = si3 + s[6 * j + 3];
      p.s[4] = si4 + s[6 * j + 4];
      p.s[5] = si5 + s[6 * j + 5];
    }
    p.a = fa[jt];
    p.b = fb[jt];
    p.kT = in.kT;
    if constexpr (NOISE) {
      p.amp_a = amp_a[jt];
      p.amp_b = amp_b[jt];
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
      p.tj = temp[j];
      p.cvi = in.cv;
      p.cvj = cv[jt];
      p.conductivity = conductivity[jt];
      p.sign = tagi < tag[j] ? 1.0 : -1.0;
    }
    const SDPDVE::PairOutput o = SDPDVE::pair_interaction<D, !KAPPA, NOISE, THERMAL>(
        p, vxi - v[3 * j], vyi - v[3 * j + 1], vzi - v[3 * j + 2]);

    ofx[k] = o.f[0];
    ofy[k] = o.f[1];
    ofz[k] = o.f[2];
    if constexpr (VIRIAL) {
      orev[k] = o.f_rev[0];
      orev[stride + k] = o.f_rev[1];
      orev[2 * stride + k] = o.f_rev[2];
    }
    if constexpr (THERMAL) {
      dei += o.de_i;
      dsi += o.ds_i;
      odej[k] = o.de_j;
      odsj[k] = o.ds_j;
    }
    // velocity gradient sums: in 2D only the in-plane components xx, xy, yx, yy are nonzero
    if constexpr (KAPPA) {
      ovw[k] = o.vw[0];
      ovw[stride + k] = o.vw[1];
      ovw[3 * stride + k] = o.vw[3];
      ovw[4 * stride + k] = o.vw[4];
      if constexpr (D == 3) {
        ovw[2 * stride + k] = o.vw[2];
        ovw[5 * stride + k] = o.vw[5];
        ovw[6 * stride + k] = o.vw[6];
        ovw[7 * stride + k] = o.vw[7];
        ovw[8 * stride + k] = o.vw[8];
      }
    }
  }
  // the force on i and kappa_i: sums of the columns, in loops of their own (in the loop above,
  // twelve more accumulators would not fit the vector registers)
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
  sums.de = dei;
  sums.ds = dsi;
}

// force_row<K, D, NOISE, THERMAL, KAPPA, VIRIAL, UNIFORM> for the run-time flags, in that order:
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

// A fluid-solid candidate pair of the wall rows: r = x_f - x_w, its inverse length, s = r/h,
// 1 in range (as the in-range lists) or 0, and F_fw = -W'(r)/r (0 out of range). In range is a
// factor, not a branch (GCC's AVX2 clone does not vectorise a loop with conditional loads);
// the distance of coincident atoms is taken as 1, so that nothing divides by zero.
struct WallPairGeometry {
  double rx, ry, rz, inv_dist, s, inside, fr;
  // the pair's friction tensor A_fw = fa 1 + fb r r^T, from F_fw/(d_f d_w) and the type pair's
  // a, b (sdpd_ve_wall.h friction_tensor: fric (a 1 + b e e^T))
  void friction(double df, double inv_dw, double a, double b, double &fa, double &fb) const
  {
    const double fric = fr * inv_dw / df;
    fa = fric * a;
    fb = fric * b * inv_dist * inv_dist;
  }
};
template <SDPDVE::KernelType K>
inline WallPairGeometry wall_pair_geometry(const double *__restrict x, std::int64_t f,
                                           const double *xw, double cutsq, double inv_h,
                                           double w0)
{
  WallPairGeometry g;
  g.rx = x[3 * f] - xw[0];
  g.ry = x[3 * f + 1] - xw[1];
  g.rz = x[3 * f + 2] - xw[2];
  const double rsq = g.rx * g.rx + g.ry * g.ry + g.rz * g.rz;
  g.inside = (rsq < cutsq) & (rsq > 0.0) ? 1.0 : 0.0;
  const double dist = std::sqrt(rsq > 0.0 ? rsq : 1.0);
  g.inv_dist = 1.0 / dist;
  g.s = dist * inv_h;
  g.fr = g.inside * w0 * inv_h * SDPDVE::kernel_minus_slope<K>(g.s) * g.inv_dist;
  return g;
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

// The wall row (WallRowFn): out-of-range candidates add nothing (W = F = 0).
template <SDPDVE::KernelType K, bool STRESS6, bool HYDROSTATIC>
SDPD_VE_CLONES void wall_row(const WallRowInput &in, const int *__restrict fluid,
                             const int *__restrict tp, int n, WallRowSums &sums)
{
  const double *__restrict x = in.x_all;
  const double *__restrict v = in.v_all;
  const double *__restrict d = in.d_all;
  const double *__restrict p = in.p_all;
  const double *__restrict inv_h = in.inv_h;
  const double *__restrict w0 = in.w0;
  const double *__restrict ca = in.a;
  const double *__restrict cb = in.b;
  const double *__restrict cutsq = in.force_cutsq;
  const int *__restrict type = in.type;
  const double *__restrict mass = in.mass;
  const double xw[3] = {in.x[0], in.x[1], in.x[2]};
  const double vxw = in.v[0], vyw = in.v[1], vzw = in.v[2];
  const double inv_dw = 1.0 / in.d, zf = in.z_factor;
  const double L0 = in.L[0], L1 = in.L[1], L2 = in.L[2], L3 = in.L[3], L4 = in.L[4],
               L5 = in.L[5], L6 = in.L[6], L7 = in.L[7], L8 = in.L[8];
  std::int64_t fw[ROW_CHUNK], tw[ROW_CHUNK];
  widen_indices(fluid, tp, n, fw, tw);
  double sw = 0.0, p0 = 0.0, p1 = 0.0, p2 = 0.0, p3 = 0.0, p4 = 0.0, p5 = 0.0;
  double m0 = 0.0, m1 = 0.0, m2 = 0.0, fl0 = 0.0, fl1 = 0.0, fl2 = 0.0;
  double g0 = 0.0, g1 = 0.0, g2 = 0.0, g3 = 0.0, g4 = 0.0, g5 = 0.0;
#pragma omp simd reduction(+ : sw, p0, p1, p2, p3, p4, p5, m0, m1, m2, fl0, fl1, fl2, g0, g1, g2, \
                               g3, g4, g5)
  for (int k = 0; k < n; k++) {
    const std::int64_t f = fw[k], t = tw[k];
    const WallPairGeometry g = wall_pair_geometry<K>(x, f, xw, cutsq[t], inv_h[t], w0[t]);
    const double rx = g.rx, ry = g.ry, rz = g.rz;
    const double w = g.inside * w0[t] * SDPDVE::kernel_shape<K>(g.s);
    const double df = d[f];
    double fa, fb;
    g.friction(df, inv_dw, ca[t], cb[t], fa, fb);
    // Shepard sums of the fluid's stress (P or Pi) at the solid atom
    const double wd2 = w * df * df;
    if constexpr (STRESS6) {
      p0 += wd2 * p[6 * f];
      p1 += wd2 * p[6 * f + 1];
      p2 += wd2 * p[6 * f + 2];
      p3 += wd2 * p[6 * f + 3];
      p4 += wd2 * p[6 * f + 4];
      p5 += wd2 * p[6 * f + 5];
    } else {
      p0 += wd2 * p[f];
    }
    if constexpr (HYDROSTATIC) {
      const double rho_w = w * mass[type[f]] * df;
      m0 += rho_w * rx;
      m1 += rho_w * ry;
      m2 += rho_w * rz;
    }
    sw += w;
    // A_fw (v_f - v_w - L_w r_fw), A_fw = fa 1 + fb r r^T (no z row in 2D)
    const double ux = v[3 * f] - vxw - (L0 * rx + L1 * ry + L2 * rz);
    const double uy = v[3 * f + 1] - vyw - (L3 * rx + L4 * ry + L5 * rz);
    const double uz = v[3 * f + 2] - vzw - (L6 * rx + L7 * ry + L8 * rz);
    const double ru = fb * (rx * ux + ry * uy + rz * uz);
    fl0 += fa * ux + ru * rx;
    fl1 += fa * uy + ru * ry;
    fl2 += zf * fa * uz + ru * rz;
    g0 += fa + fb * rx * rx;
    g1 += fa + fb * ry * ry;
    g2 += zf * fa + fb * rz * rz;
    g3 += fb * rx * ry;
    g4 += fb * rx * rz;
    g5 += fb * ry * rz;
  }
  sums.w = sw;
  sums.p[0] = p0, sums.p[1] = p1, sums.p[2] = p2, sums.p[3] = p3, sums.p[4] = p4, sums.p[5] = p5;
  sums.moment[0] = m0, sums.moment[1] = m1, sums.moment[2] = m2;
  sums.flux[0] = fl0, sums.flux[1] = fl1, sums.flux[2] = fl2;
  sums.gamma[0] = g0, sums.gamma[1] = g1, sums.gamma[2] = g2;
  sums.gamma[3] = g3, sums.gamma[4] = g4, sums.gamma[5] = g5;
}

// The wall force row (WallForceRowFn)
template <SDPDVE::KernelType K, bool NOISE, bool MIRROR>
SDPD_VE_CLONES void wall_force_row(const WallForceInput &in, const int *__restrict fluid,
                                   const int *__restrict tp, int n, double *__restrict columns,
                                   double *on_wall)
{
  constexpr int stride = ROW_CHUNK;
  const double *__restrict x = in.x_all;
  const double *__restrict v = in.v_all;
  const double *__restrict d = in.d_all;
  const double *__restrict sd = in.s_all;
  const double *__restrict pd = in.p_all;
  const double *__restrict inv_h = in.inv_h;
  const double *__restrict w0 = in.w0;
  const double *__restrict ca = in.a;
  const double *__restrict cb = in.b;
  const double *__restrict cutsq = in.force_cutsq;
  double *__restrict fx = columns + COL_FX * stride;
  double *__restrict fy = columns + COL_FY * stride;
  double *__restrict fz = columns + COL_FZ * stride;
  double *__restrict vw = columns + COL_VW * stride;
  double *__restrict in_range = columns + COL_IN * stride;
  double *__restrict rev = columns + COL_REV * stride;    // the reversible part, for the virial
  const double xw[3] = {in.x[0], in.x[1], in.x[2]};
  const double vxw = in.v[0], vyw = in.v[1], vzw = in.v[2];
  const double sx = in.slip[0], sy = in.slip[1], sz = in.slip[2];
  const double yx = in.noise[0], yy = in.noise[1], yz = in.noise[2];
  const double inv_dw = 1.0 / in.d, zf = in.z_factor;
  std::int64_t fw[ROW_CHUNK], tw[ROW_CHUNK];
  widen_indices(fluid, tp, n, fw, tw);
  double wx = 0.0, wy = 0.0, wz = 0.0;
#pragma omp simd reduction(+ : wx, wy, wz)
  for (int k = 0; k < n; k++) {
    const std::int64_t f = fw[k], t = tw[k];
    const WallPairGeometry g = wall_pair_geometry<K>(x, f, xw, cutsq[t], inv_h[t], w0[t]);
    const double df = d[f];
    double ox = 0.0, oy = 0.0, oz = 0.0;    // the force on the fluid atom
    double rx = 0.0, ry = 0.0, rz = 0.0;    // its reversible part (the mirrored polymer)
    if constexpr (NOISE) {    // A_fw y_w
      double fa, fb;
      g.friction(df, inv_dw, ca[t], cb[t], fa, fb);
      const double ry = fb * (g.rx * yx + g.ry * yy + g.rz * yz);
      ox = fa * yx + ry * g.rx;
      oy = fa * yy + ry * g.ry;
      oz = zf * (fa * yz + ry * g.rz);
    }
    if constexpr (MIRROR) {
      // Pi^p_f / d_w^2 = (Pi_f/d_f^2 - P_f/d_f^2 1) d_f^2/d_w^2, on omega_fw = F_fw r
      const double omx = g.fr * g.rx, omy = g.fr * g.ry, omz = g.fr * g.rz;
      const double ratio = df * df * inv_dw * inv_dw;
      const double pf = pd[f];
      const double s0 = ratio * (sd[6 * f] - pf), s1 = ratio * (sd[6 * f + 1] - pf),
                   s2 = ratio * (sd[6 * f + 2] - pf), s3 = ratio * sd[6 * f + 3],
                   s4 = ratio * sd[6 * f + 4], s5 = ratio * sd[6 * f + 5];
      rx = s0 * omx + s3 * omy + s4 * omz;
      ry = s3 * omx + s1 * omy + s5 * omz;
      rz = s4 * omx + s5 * omy + s2 * omz;
      ox += rx;
      oy += ry;
      oz += rz;
      // kappa_f: (d_f^2/d_w^2)(v_f - v_w) + slip_w on omega_fw
      const double dvx = ratio * (v[3 * f] - vxw) + sx, dvy = ratio * (v[3 * f + 1] - vyw) + sy,
                   dvz = ratio * (v[3 * f + 2] - vzw) + sz;
      vw[0 * stride + k] = dvx * omx;
      vw[1 * stride + k] = dvx * omy;
      vw[2 * stride + k] = dvx * omz;
      vw[3 * stride + k] = dvy * omx;
      vw[4 * stride + k] = dvy * omy;
      vw[5 * stride + k] = dvy * omz;
      vw[6 * stride + k] = dvz * omx;
      vw[7 * stride + k] = dvz * omy;
      vw[8 * stride + k] = dvz * omz;
    }
    fx[k] = -ox;
    fy[k] = -oy;
    fz[k] = -oz;
    rev[k] = -rx;
    rev[stride + k] = -ry;
    rev[2 * stride + k] = -rz;
    in_range[k] = g.inside;
    wx += ox;
    wy += oy;
    wz += oz;
  }
  on_wall[0] = -wx;
  on_wall[1] = -wy;
  on_wall[2] = -wz;
}

}    // namespace

/* ---------------------------------------------------------------------- */

DensityRowFn SDPDVERows::density_row_for(SDPDVE::KernelType kernel, bool uniform)
{
  using SDPDVE::KernelType;
  if (kernel == KernelType::QUINTIC)
    return uniform ? density_row<KernelType::QUINTIC, true>
                   : density_row<KernelType::QUINTIC, false>;
  return uniform ? density_row<KernelType::WENDLAND_C2, true>
                 : density_row<KernelType::WENDLAND_C2, false>;
}

ForceRowFn SDPDVERows::force_row_for(SDPDVE::KernelType kernel, int dimension, bool noise,
                                     bool thermal, bool kappa, bool virial, bool uniform)
{
  using SDPDVE::KernelType;
  const bool flags[5] = {noise, thermal, kappa, virial, uniform};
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
