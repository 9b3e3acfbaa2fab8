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

// The physics of one SDPD pair i-j: reversible force, friction, momentum noise, the energy
// equation's pair terms and the velocity-gradient sum (Howto_sdpd_ve §2, §4, §5, §10). The pair
// style's row functions (pair_sdpd_ve_rows.cpp) call pair_interaction() for every neighbour of
// a row inside a vectorised loop, so it is inline, branch-free and takes and returns plain
// values; a test calls it for one pair.

#ifndef SDPD_VE_PAIR_H
#define SDPD_VE_PAIR_H

#include "sdpd_ve_friction.h"
#include "sdpd_ve_thermal.h"

#include <cmath>

namespace SDPDVE {

// What one pair needs. Geometry: r_ij = x_i - x_j, |r_ij| and -W'(r); d_i d_j. Stress:
// S = Pi_i/d_i^2 + Pi_j/d_j^2 (xx yy zz xy xz yz; only xx is read when the stress is isotropic).
// Friction a, b (sdpd_ve_friction.h). Noise: amplitudes A, B, the pair's numbers (diagonal of
// sym(W), then its off-diagonal, then the heat-noise number) and 1/dt. Thermal: T_i, T_j,
// heat capacities, conductivity kappa_T and the sign of dV_ij (+ for tag_i < tag_j).
struct PairInput {
  double dx, dy, dz, r, minus_dw, didj;
  double s[6];
  double a, b;
  double amp_a, amp_b, inv_dt;
  double xi[7];
  double kT, ti, tj, cvi, cvj, conductivity, sign;
};

// What one pair gives: the force on i from j (its reversible part apart, for the virial), dE_i/dt
// and dE_j/dt, their irreversible parts over T (entropy production), and v_ij (x) omega_ij,
// the pair's share of d_i kappa_i and d_j kappa_j (row-major, kappa^{mu nu} = dv^mu/dx^nu).
struct PairOutput {
  double f_rev[3], f[3];
  double de_i, de_j, ds_i, ds_j;
  double vw[9];
};

// The reversible force (Howto_sdpd_ve §4): (Pi_i/d_i^2 + Pi_j/d_j^2) . omega_ij, S = p.s
// (ISOTROPIC: s[0] 1)
template <bool ISOTROPIC>
inline Vector3 reversible_force(const PairInput &p, double wx, double wy, double wz)
{
  if constexpr (ISOTROPIC) {
    return {p.s[0] * wx, p.s[0] * wy, p.s[0] * wz};
  } else {
    return {p.s[0] * wx + p.s[3] * wy + p.s[4] * wz, p.s[3] * wx + p.s[1] * wy + p.s[5] * wz,
            p.s[4] * wx + p.s[5] * wy + p.s[2] * wz};
  }
}

// The momentum noise force (Howto_sdpd_ve §5.1): M . e_ij sqrt(kB T_ij F_ij/(d_i d_j) / dt),
// M from the pair's own numbers (noise_matrix), so that i-j and j-i cancel exactly;
// fric = F_ij/(d_i d_j)
template <int D>
inline Vector3 momentum_noise(const PairInput &p, double tij, double fric, double inv_r)
{
  const SymmetricMatrix m =
      noise_matrix<D>(p.amp_a, p.amp_b, p.xi[0], p.xi[1], p.xi[2], D == 3 ? p.xi[3] : 0.0,
                      D == 3 ? p.xi[4] : 0.0, D == 3 ? p.xi[5] : 0.0);
  const double scale = std::sqrt(tij * fric * p.inv_dt);
  const double ex = p.dx * inv_r, ey = p.dy * inv_r, ez = p.dz * inv_r;
  return {scale * (m.xx * ex + m.xy * ey + m.xz * ez), scale * (m.xy * ex + m.yy * ey + m.yz * ez),
          scale * (m.xz * ex + m.yz * ey + m.zz * ez)};
}

// The energy equation's pair terms (Howto_sdpd_ve §4, §10) into out.de_i, de_j and their
// irreversible parts over T, out.ds_i, ds_j (the entropy production): viscous heating shared
// equally, heat conduction i -> j; with NOISE the work of the noise force `noise` and the heat
// noise. wfric, fric: F_ij/(d_i d_j) with and without the Ito factor; vdotr = r_ij . v_ij.
template <int D, bool NOISE>
inline void pair_energy(const PairInput &p, double wfric, double fric, double vx, double vy,
                        double vz, double vdotr, double inv_r, const Vector3 &noise,
                        PairOutput &out)
{
  const double heating =
      0.5 * wfric * (p.a * (vx * vx + vy * vy + vz * vz) + p.b * vdotr * vdotr * inv_r * inv_r);
  const double kw = 2.0 * p.conductivity * fric;
  const double conduction = kw * (p.ti - p.tj);
  double de_i = heating - conduction, de_j = heating + conduction;
  out.ds_i = de_i / p.ti;
  out.ds_j = de_j / p.tj;
  if constexpr (NOISE) {
    // the work of the noise force, -1/2 dP . v_ij for each (Howto_sdpd_ve §5.2); its Ito part
    // (§5.3) is in the kinetic-energy bookkeeping of fix sdpd/ve
    const double work = -0.5 * (noise.x * vx + noise.y * vy + noise.z * vz);
    // heat noise C_ij dV_ij, dV_ij = -dV_ji, C_ij^2 = 4 kappa_T kB T_i T_j F/(d_i d_j), and
    // its Ito drift
    constexpr int heat = pair_noise_draws(D);
    const double heat_noise = p.sign * std::sqrt(2.0 * kw * p.ti * p.tj * p.inv_dt) * p.xi[heat];
    const double drift = kw * conduction_fluctuation_term(p.ti, p.tj, p.cvi, p.cvj);
    de_i += work + heat_noise + drift;
    de_j += work - heat_noise - drift;
  }
  out.de_i = de_i;
  out.de_j = de_j;
}

// D: dimension. ISOTROPIC: S = s[0] 1 (a Newtonian fluid: one number per neighbour is read).
// NOISE: momentum (and, with THERMAL, heat) noise. THERMAL: non-isothermal model.
template <int D, bool ISOTROPIC, bool NOISE, bool THERMAL>
inline PairOutput pair_interaction(const PairInput &p, double vx, double vy, double vz)
{
  PairOutput out;
  // one division per pair: t = 1/(r d_i d_j) gives 1/r = t d_i d_j and F_ij/(d_i d_j) = -W' t
  const double t = 1.0 / (p.r * p.didj);
  const double inv_r = t * p.didj;
  const double fr = p.minus_dw * inv_r;    // F_ij = -W'(r)/r
  // omega_ij = -W'(r) e_ij = F_ij r_ij (Howto_sdpd_ve §1)
  const double wx = fr * p.dx, wy = fr * p.dy, wz = fr * p.dz;
  const Vector3 rev = reversible_force<ISOTROPIC>(p, wx, wy, wz);
  out.f_rev[0] = rev.x;
  out.f_rev[1] = rev.y;
  out.f_rev[2] = rev.z;

  // friction (Howto_sdpd_ve §4): -(F_ij/(d_i d_j)) [a v_ij + b e_ij (e_ij . v_ij)], with
  // thermal noise scaled by the Ito factor 1 + kB c_ij (Howto_sdpd_ve §5.3)
  const double fric = p.minus_dw * t;    // F_ij/(d_i d_j)
  double tij = p.kT, factor = 1.0;
  if constexpr (THERMAL) {
    tij = pair_temperature(p.ti, p.tj);
    if constexpr (NOISE) factor = friction_fluctuation_factor(p.ti, p.tj, p.cvi, p.cvj);
  }
  const double wfric = factor * fric;
  const double vdotr = p.dx * vx + p.dy * vy + p.dz * vz;
  const double bproj = p.b * vdotr * inv_r * inv_r;
  double fx = rev.x - wfric * (p.a * vx + bproj * p.dx);
  double fy = rev.y - wfric * (p.a * vy + bproj * p.dy);
  double fz = rev.z - wfric * (p.a * vz + bproj * p.dz);
  Vector3 noise = {0.0, 0.0, 0.0};
  if constexpr (NOISE) {
    noise = momentum_noise<D>(p, tij, fric, inv_r);
    fx += noise.x;
    fy += noise.y;
    fz += noise.z;
  }
  out.f[0] = fx;
  out.f[1] = fy;
  out.f[2] = fz;
  out.de_i = out.de_j = out.ds_i = out.ds_j = 0.0;
  if constexpr (THERMAL)
    pair_energy<D, NOISE>(p, wfric, fric, vx, vy, vz, vdotr, inv_r, noise, out);

  // velocity gradient sums (Howto_sdpd_ve §2): v_ij (x) omega_ij, the same for i and j
  out.vw[0] = vx * wx;
  out.vw[1] = vx * wy;
  out.vw[2] = vx * wz;
  out.vw[3] = vy * wx;
  out.vw[4] = vy * wy;
  out.vw[5] = vy * wz;
  out.vw[6] = vz * wx;
  out.vw[7] = vz * wy;
  out.vw[8] = vz * wz;
  return out;
}

}    // namespace SDPDVE

#endif
