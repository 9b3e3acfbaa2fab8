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

// The velocity boundary condition at solid atoms and its thermal noise (Howto_sdpd_ve §14).
//
// The friction force on a fluid atom f from a solid atom w is -A_fw (v_f - v_w + s_w), A_fw =
// (F_fw / (d_f d_w)) (a 1 + b e e^T) the pair's friction tensor (sdpd_ve_friction.h) and
// s_w = Gamma_w^-1 sum_f A_fw (v_f - v_w - L_w r_fw) the fluid's mean velocity relative to the
// body's rigid motion, averaged with the friction tensors as weights, Gamma_w = sum_f A_fw: the
// solid atom is seen moving at v_w - s_w, the mirror image of the fluid (Adami, Hu & Adams 2012),
// so that the velocity vanishes on the surface.
//
// Fluctuation-dissipation. The mirror term makes the friction matrix of the velocities
// non-symmetric; the Maxwell-Boltzmann distribution stays stationary when the noise covariance is
// kB T times its symmetric part (Lyapunov). With the friction-tensor weights that symmetric part is,
// as a quadratic form in the velocities,
//     2 sum_pairs (v_f - v_w)^T A_fw (v_f - v_w) + 2 s_w^T Gamma_w s_w
// (exact for friction central, where A_fw L_w r_fw = 0, and for bodies that only translate),
// positive semi-definite: the pair noise provides the first term, and the second is a random
// velocity y_w of covariance (2 kB T / dt) Gamma_w^-1 added to what the fluid sees of w in the
// friction alone: the fluid atom f gets A_fw y_w and w gets -A_fw y_w (the momentum exchanged
// is exact, and w receives -Gamma_w y_w in all, of covariance 2 kB T Gamma_w / dt). Weighting
// the mirror by the kernel W instead, as Adami et al. do, leaves a rigid body in a thermal fluid
// at about 2/3 of kB T.

#ifndef SDPD_VE_WALL_H
#define SDPD_VE_WALL_H

#include "sdpd_ve_friction.h"
#include "sdpd_ve_kernel.h"
#include "sdpd_ve_lanes_linalg.h"

#include <cmath>

namespace SDPDVE {

// ---- one fluid-solid pair f-w (Howto_sdpd_ve §14) --------------------------------------------
// The wall rows of the pair style (pair_sdpd_ve_rows.cpp) call these for every candidate pair of
// a solid atom inside their vectorised loops: inline, branch-free, plain values in and out.

// The solid atom w of a row: its velocity, 1/d_w, z_factor 1 in 3D and 0 in 2D (A_fw has no z
// row there), the body's rigid velocity gradient L_w (row-major; zero: translation only), and
// from the extrapolation the slip v_w - v_seen and the mirror's noise velocity y_w.
struct WallSolid {
  double v[3], inv_d, z_factor;
  double L[9], slip[3], noise[3];
};

// The fluid atom f of a pair: r_fw = x_f - x_w, v_f, d_f, its mass (hydrostatic moment),
// P_f/d_f^2 and Pi_f/d_f^2 (xx yy zz xy xz yz), and the type pair's constants: the squared
// cutoff of the force, 1/h, w0 (W = w0 shape(r/h)) and the friction a, b.
struct WallFluid {
  double r[3], v[3], d, mass, p, s[6];
  double cutsq, inv_h, w0, friction_a, friction_b;
};

// The pair's geometry: its inverse length, s = r/h, 1 in range (0 < r^2 < cutsq, as the
// in-range lists) or 0, and F_fw = -W'(r)/r (0 out of range). In range is a factor, not a branch
// (GCC's AVX2 clone does not vectorise a loop with conditional loads); the distance of
// coincident atoms is taken as 1, so that nothing divides by zero.
struct WallPairGeometry {
  double inv_dist, s, inside, fr;
};
template <KernelType K> inline WallPairGeometry wall_pair_geometry(const WallFluid &f)
{
  WallPairGeometry g;
  const double rsq = f.r[0] * f.r[0] + f.r[1] * f.r[1] + f.r[2] * f.r[2];
  g.inside = (rsq < f.cutsq) & (rsq > 0.0) ? 1.0 : 0.0;
  const double dist = std::sqrt(rsq > 0.0 ? rsq : 1.0);
  g.inv_dist = 1.0 / dist;
  g.s = dist * f.inv_h;
  g.fr = g.inside * f.w0 * f.inv_h * kernel_minus_slope<K>(g.s) * g.inv_dist;
  return g;
}

// The pair's friction tensor A_fw = (F_fw/(d_f d_w)) (a 1 + b e e^T) = a_fw 1 + b_fw r r^T
// (sdpd_ve_friction.h), kept as a_fw, b_fw and a_fw z_factor, the zz diagonal's a (none in 2D)
struct WallFriction {
  double a, a_z, b;
};
inline WallFriction wall_friction(const WallSolid &w, const WallFluid &f, const WallPairGeometry &g)
{
  const double fric = g.fr * w.inv_d / f.d;
  const double a = fric * f.friction_a;
  return {a, w.z_factor * a, fric * f.friction_b * g.inv_dist * g.inv_dist};
}

// A_fw u
inline Vector3 friction_times(const WallFriction &t, double rx, double ry, double rz, double ux,
                              double uy, double uz)
{
  const double ru = t.b * (rx * ux + ry * uy + rz * uz);
  return {t.a * ux + ru * rx, t.a * uy + ru * ry, t.a_z * uz + ru * rz};
}

// One pair's terms of the solid atom's sums for the generalized wall boundary condition: the
// kernel weight W_fw, the Shepard sums' W d_f^2 (P_f/d_f^2) (STRESS6: W d_f^2 (Pi_f/d_f^2)),
// the hydrostatic moment W rho_f r_fw (HYDROSTATIC), the friction-weighted flux
// A_fw (v_f - v_w - L_w r_fw) and the friction tensor A_fw of Gamma_w (xx yy zz xy xz yz).
// Out of range every term is zero.
struct WallSumTerms {
  double w, p[6], moment[3], flux[3], gamma[6];
};
template <KernelType K, bool STRESS6, bool HYDROSTATIC>
inline WallSumTerms wall_sum_terms(const WallSolid &w, const WallFluid &f)
{
  WallSumTerms o;
  const WallPairGeometry g = wall_pair_geometry<K>(f);
  const double rx = f.r[0], ry = f.r[1], rz = f.r[2];
  o.w = g.inside * f.w0 * kernel_shape<K>(g.s);
  const WallFriction t = wall_friction(w, f, g);
  const double wd2 = o.w * f.d * f.d;
  if constexpr (STRESS6) {
    o.p[0] = wd2 * f.s[0], o.p[1] = wd2 * f.s[1], o.p[2] = wd2 * f.s[2];
    o.p[3] = wd2 * f.s[3], o.p[4] = wd2 * f.s[4], o.p[5] = wd2 * f.s[5];
  } else {
    o.p[0] = wd2 * f.p;
  }
  if constexpr (HYDROSTATIC) {
    const double rho_w = o.w * f.mass * f.d;
    o.moment[0] = rho_w * rx, o.moment[1] = rho_w * ry, o.moment[2] = rho_w * rz;
  }
  const Vector3 flux =
      friction_times(t, rx, ry, rz, f.v[0] - w.v[0] - (w.L[0] * rx + w.L[1] * ry + w.L[2] * rz),
                     f.v[1] - w.v[1] - (w.L[3] * rx + w.L[4] * ry + w.L[5] * rz),
                     f.v[2] - w.v[2] - (w.L[6] * rx + w.L[7] * ry + w.L[8] * rz));
  o.flux[0] = flux.x, o.flux[1] = flux.y, o.flux[2] = flux.z;
  o.gamma[0] = t.a + t.b * rx * rx;
  o.gamma[1] = t.a + t.b * ry * ry;
  o.gamma[2] = t.a_z + t.b * rz * rz;
  o.gamma[3] = t.b * rx * ry;
  o.gamma[4] = t.b * rx * rz;
  o.gamma[5] = t.b * ry * rz;
  return o;
}

// One pair's fluid-solid forces beyond compute_forces' friction and pressure: on the fluid atom
// the mirror's noise force A_fw y_w (NOISE) and, with wall_polymer mirror (MIRROR, "The polymer
// at walls"), the polymer stress carried to the solid, Pi^p_f/d_w^2 = (Pi_f/d_f^2 - P_f/d_f^2 1)
// d_f^2/d_w^2, on omega_fw = F_fw r_fw, and the fluid atom's velocity-gradient term
// ((d_f^2/d_w^2)(v_f - v_w) + slip_w) (x) omega_fw (row-major); f_rev: the polymer's part of
// the force, reversible (for the virial; 0 without MIRROR). The solid atom gets -force.
struct WallPairForce {
  double f[3], f_rev[3], vw[9], inside;
};
template <KernelType K, bool NOISE, bool MIRROR>
inline WallPairForce wall_pair_force(const WallSolid &w, const WallFluid &f)
{
  WallPairForce o;
  o.f_rev[0] = o.f_rev[1] = o.f_rev[2] = 0.0;
  const WallPairGeometry g = wall_pair_geometry<K>(f);
  const double rx = f.r[0], ry = f.r[1], rz = f.r[2];
  double ox = 0.0, oy = 0.0, oz = 0.0;
  if constexpr (NOISE) {
    const Vector3 y =
        friction_times(wall_friction(w, f, g), rx, ry, rz, w.noise[0], w.noise[1], w.noise[2]);
    ox = y.x, oy = y.y, oz = y.z;
  }
  if constexpr (MIRROR) {
    const double omx = g.fr * rx, omy = g.fr * ry, omz = g.fr * rz;
    const double ratio = f.d * f.d * w.inv_d * w.inv_d;
    const double s0 = ratio * (f.s[0] - f.p), s1 = ratio * (f.s[1] - f.p),
                 s2 = ratio * (f.s[2] - f.p), s3 = ratio * f.s[3], s4 = ratio * f.s[4],
                 s5 = ratio * f.s[5];
    o.f_rev[0] = s0 * omx + s3 * omy + s4 * omz;
    o.f_rev[1] = s3 * omx + s1 * omy + s5 * omz;
    o.f_rev[2] = s4 * omx + s5 * omy + s2 * omz;
    ox += o.f_rev[0];
    oy += o.f_rev[1];
    oz += o.f_rev[2];
    const double dvx = ratio * (f.v[0] - w.v[0]) + w.slip[0],
                 dvy = ratio * (f.v[1] - w.v[1]) + w.slip[1],
                 dvz = ratio * (f.v[2] - w.v[2]) + w.slip[2];
    o.vw[0] = dvx * omx, o.vw[1] = dvx * omy, o.vw[2] = dvx * omz;
    o.vw[3] = dvy * omx, o.vw[4] = dvy * omy, o.vw[5] = dvy * omz;
    o.vw[6] = dvz * omx, o.vw[7] = dvz * omy, o.vw[8] = dvz * omz;
  }
  o.f[0] = ox, o.f[1] = oy, o.f[2] = oz;
  o.inside = g.inside;
  return o;
}

// From Gamma_w (xx yy zz xy xz yz) and flux = sum_f A_fw (v_f - v_w - L_w r_fw): the slip
// v_w - v_seen = -s_w = -Gamma^+ flux, and, given three numbers xi of zero mean and unit variance,
// the noise velocity y = sqrt(2 kB T / dt) (Gamma^+)^(1/2) xi (covariance (2 kB T / dt) Gamma^+),
// with the symmetric square root sum_k q_k q_k^T / sqrt(lambda_k): it does not depend on the signs
// or the basis the eigensolver picks for the eigenvectors, which round-off can flip (Gamma is
// summed in a different order with newton on and off, or on other ranks), so that the noise is a
// function of the numbers xi alone. Gamma^+ is the pseudo-inverse: directions in which no fluid
// neighbour exerts friction (eigenvalues below 1e-12 of the largest, e.g. z in 2D, or a single
// central pair) get neither. Up to LANES solid atoms at once (atom l: gamma[l], flux[l], xi[l] or
// no xi at all, slip[l], noise[l]): the eigen-decompositions by the conformation step's cyclic
// Jacobi rotations in SIMD lanes (sdpd_ve_conformation.h; Eigen's solver, one atom at a time,
// cost five times as much); each atom gets the result it would get alone.
inline void wall_slip_and_noise(int count, const double *const *gamma, const double *const *flux,
                                double two_kT_over_dt, const double *const *xi, double *const *slip,
                                double *const *noise)
{
  LaneMatrices m, q;
  double fl[3][LANES], x[3][LANES];
  for (int l = 0; l < LANES; ++l) {
    // idle lanes are zero and give zero
    for (int k = 0; k < MATRIX_ELEMENTS; ++k) m.e[k][l] = 0.0;
    for (int c = 0; c < 3; ++c) fl[c][l] = x[c][l] = 0.0;
    if (l >= count) continue;
    const double *g = gamma[l];
    const double full[MATRIX_ELEMENTS] = {g[0], g[3], g[4], g[3], g[1], g[5], g[4], g[5], g[2]};
    for (int k = 0; k < MATRIX_ELEMENTS; ++k) m.e[k][l] = full[k];
    for (int c = 0; c < 3; ++c) {
      fl[c][l] = flux[l][c];
      x[c][l] = xi ? xi[l][c] : 0.0;
    }
  }
  jacobi_eigen(m, 3, q);    // m = q diag q^T: the eigenvalues on the diagonal of m
  double s[3][LANES] = {}, y[3][LANES] = {};
#pragma omp simd
  for (int l = 0; l < LANES; ++l) {
    const double l0 = m.e[diagonal_element(0)][l], l1 = m.e[diagonal_element(1)][l],
                 l2 = m.e[diagonal_element(2)][l];
    const double floor = 1e-12 * std::fmax(std::fmax(l0, l1), l2);
    for (int k = 0; k < 3; ++k) {
      const double lambda = m.e[diagonal_element(k)][l];
      const bool kept = lambda > floor;
      const double safe = kept ? lambda : 1.0;
      const double q0 = q.e[element(0, k)][l], q1 = q.e[element(1, k)][l],
                   q2 = q.e[element(2, k)][l];
      const double along = kept ? (q0 * fl[0][l] + q1 * fl[1][l] + q2 * fl[2][l]) / safe : 0.0;
      const double random = kept
          ? std::sqrt(two_kT_over_dt / safe) * (q0 * x[0][l] + q1 * x[1][l] + q2 * x[2][l])
          : 0.0;
      s[0][l] += q0 * along;
      s[1][l] += q1 * along;
      s[2][l] += q2 * along;
      y[0][l] += q0 * random;
      y[1][l] += q1 * random;
      y[2][l] += q2 * random;
    }
  }
  for (int l = 0; l < count; ++l)
    for (int c = 0; c < 3; ++c) {
      slip[l][c] = -s[c][l];
      noise[l][c] = y[c][l];
    }
}

// Adami, Hu & Adams' hydrostatic term of the wall pressure (Howto_sdpd_ve §14): a fluid particle f
// at r_fw = x_f - x_w from the solid particle w, of mass density rho_f, contributes
// p_f + rho_f (g - a_w) . (x_w - x_f) to the Shepard average of the pressure at w, the hydrostatic
// pressure carried from x_f to x_w in the frame of the solid; exact for a linear pressure field
// grad p = rho (g - a_w). g is the acceleration of the fluid by body forces (pair_style ...
// gravity gx gy gz), a_w the solid particle's (wall_acceleration yes). With r_fw the sum
// sum_f W_wf rho_f r_fw and rho_f = 1 this is the term of the whole sum.
inline double hydrostatic_offset(const double *g, const double *r_fw, double rho_f)
{
  return -rho_f * (g[0] * r_fw[0] + g[1] * r_fw[1] + g[2] * r_fw[2]);
}

// The acceleration a_w of a solid particle from its velocities at two successive force
// evaluations, (v_n - v_{n-1}) / dt: exact for a wall moved by fix move with a velocity of its
// own (the velocity at the time of the positions), one step late for a rigid body (its atoms
// carry the half-step velocities of velocity Verlet). state holds v (3), a (3), the step and the
// atom ID of the last evaluation: a second evaluation in the same step (the setup of the next
// run) keeps a, and a particle without the previous step's velocity (the first step, an atom
// created since, values of another atom) gets a_w = 0 for one step.
constexpr int WALL_ACCELERATION_COLUMNS = 8;
inline void update_wall_acceleration(double *state, const double *v, double step, double tag,
                                     double dt)
{
  if (state[6] == step && state[7] == tag) return;
  const bool previous = state[6] == step - 1.0 && state[7] == tag;
  for (int c = 0; c < 3; c++) {
    state[3 + c] = previous ? (v[c] - state[c]) / dt : 0.0;
    state[c] = v[c];
  }
  state[6] = step;
  state[7] = tag;
}

}    // namespace SDPDVE

#endif
