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

// The non-isothermal model (Howto_sdpd_ve §4, §5.2-5.3, §10), in units with kB = 1 (temperatures
// are energies, as the pair style's `temperature`).
//
// Solvent: ideal, with heat capacity C_v per particle and the entropy
//   S_i(E_i, V_i) = C_v ln E_i + (m c_s^2 / T0) ln V_i,            V_i = 1/d_i,
// so that 1/T = dS/dE gives T_i = E_i / C_v and P/T = dS/dV gives P_i = c_s^2 rho_i T_i / T0: at
// T = T0 the isothermal P = c_s^2 rho. Its heat capacity at constant pressure is
// C_v + m c_s^2 / T0.
//
// Polymer: S_p = (N_p/2) [phi(tr c) + ln det c] (Howto_sdpd_ve §3); its relaxation
// (1/tau)(1 - f c) produces entropy at the rate (N_p/2)(1/tau) sum_a (1 - f lambda_a)^2/lambda_a.
//
// Pair terms (each pair i-j, F_ij/(d_i d_j) = w):
//   viscous heating      1/2 w [a v_ij^2 + b (e.v_ij)^2] to each of i and j
//   heat conduction      -2 kappa_T w (T_i - T_j) to i, the opposite to j
// and with thermal noise the terms that make the fluctuations consistent (kB d/dx . M of GENERIC,
// see the functions below).

#ifndef SDPD_VE_THERMAL_H
#define SDPD_VE_THERMAL_H

#include "sdpd_ve_polymer.h"

#include <cmath>

namespace SDPDVE {

// temperature of the pair in the noise amplitudes, T_ij = 2 T_i T_j / (T_i + T_j) (Howto_sdpd_ve
// §5.1)
inline double pair_temperature(double ti, double tj)
{
  return 2.0 * ti * tj / (ti + tj);
}

// Solvent entropy of one particle (up to a constant), kB = 1.
inline double solvent_entropy(double energy, double heat_capacity, double volume, double mass,
                              double sound_speed, double t0)
{
  return heat_capacity * std::log(energy) +
      mass * sound_speed * sound_speed / t0 * std::log(volume);
}

// Polymer entropy of one particle, (N_p/2)[phi(tr c) + ln det c], kB = 1; phi = D - tr c (Hookean),
// b ln(1 - (tr c - D)/b) (FENE-P).
inline double polymer_entropy(const double *lambda, const PolymerParams &p, int dimension)
{
  if (!p.active()) return 0.0;
  double trace = 0.0, log_det = 0.0;
  for (int a = 0; a < dimension; ++a) {
    trace += lambda[a];
    log_det += std::log(lambda[a]);
  }
  const double phi = (p.model == PolymerModel::FENE_P)
      ? p.b * std::log(1.0 - (trace - dimension) / p.b)
      : dimension - trace;
  return 0.5 * p.n_polymers * (phi + log_det);
}

// Entropy production of the polymer relaxation of one particle: (dS_p/dc) : (1/tau)(1 - f c) with
// dS_p/dc = (N_p/2)(c^-1 - f 1), in the eigenbasis (N_p / (2 tau)) sum_a (1 - f l_a)^2 / l_a >= 0.
inline double polymer_entropy_production(const double *lambda, const PolymerParams &p,
                                         int dimension)
{
  if (!p.active()) return 0.0;
  double trace = 0.0;
  for (int a = 0; a < dimension; ++a) trace += lambda[a];
  const double f = p.peterlin(trace, dimension);
  double s = 0.0;
  for (int a = 0; a < dimension; ++a) {
    const double r = 1.0 - f * lambda[a];
    s += r * r / lambda[a];
  }
  return 0.5 * p.n_polymers / p.tau * s;
}

// With noise, the Ito drift kB d/dx . M of the momentum-energy coupling. The friction matrix of
// a pair depends on the energies through T_ij, which scales the pair's friction and its viscous
// heating by 1 + kB c_ij with
//   c_ij = (1/2)(dT_ij/dE_i + dT_ij/dE_j) = (T_j^2/C_i + T_i^2/C_j) / (T_i + T_j)^2
// (1/(2 C_v) at equal temperatures and heat capacities): O(kB/C_v), it vanishes for large
// particles and keeps their equilibrium distribution exp(S/kB).
inline double friction_fluctuation_factor(double ti, double tj, double ci, double cj)
{
  const double s = ti + tj;
  return 1.0 + (tj * tj / ci + ti * ti / cj) / (s * s);
}

// With noise, the Ito drift of the heat conduction between i and j: the noise amplitude
// C_ij^2 = 4 kappa_T kB T_i T_j w depends on the energies, which adds
// 2 kappa_T w kB (T_j / C_i - T_i / C_j) to E_i (the opposite to E_j). At equal heat capacities
// the conduction -2 kappa_T w (T_i - T_j) is simply scaled by 1 + kB/C_v.
inline double conduction_fluctuation_term(double ti, double tj, double ci, double cj)
{
  return tj / ci - ti / cj;
}

}    // namespace SDPDVE

#endif
