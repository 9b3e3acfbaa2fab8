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

// The virial of one SDPD pair (Howto_sdpd_ve §12). LAMMPS' ev_tally_xyz stores r_x f_y for xy,
// which is the stress only for central forces; the friction a v_ij is not central, and for a
// shear v_x(y) that tally loses the whole a-part of the solvent stress (all of it in 2D). Each
// part of the pair force is tallied so that its mean over a uniform lattice in a linear flow
// v = x.G is the continuum stress it discretises:
//  - reversible force (pressure and polymer stress): sym(r (x) f_rev), whose mean is Pi;
//  - dissipative force f_d (friction and momentum noise):
//      r (x) f_d + f_d (x) r + (r.f_d) [(w - 1) e (x) e - w 1],  w = a / (a + b),
//    which for the friction is r (x) f_a + f_a (x) r - (r.f_a) 1 for the a-part and r (x) f_b
//    for the central b-part; its mean is eta (G + G^T) + (zeta - 2 eta / D) 1 tr G in any D.
//    The noise goes through the same map as the friction it balances.
// The forces are not changed by this, only what is reported as the virial.
//
// The alternative tally (pair_style ... stress flux) is the momentum flux itself: sum r_b f_a
// stored as the (a, b) component, the flux of a-momentum across planes normal to b, which LAMMPS
// stores as xy, xz, yz for (a, b) = (x, y), (x, z), (y, z). Its mean is the stress above for the
// flows v_x(y), v_x(z), v_y(z) (LAMMPS' tilts xy, xz, yz) but not for the transposed ones; its
// fluctuations are those that fluctuation-dissipation fixes (the noise's momentum flux has the
// variance 2 kB T x the friction's flux per unit rate), which is what Green-Kubo integrates.

#ifndef SDPD_VE_VIRIAL_H
#define SDPD_VE_VIRIAL_H

#include "sdpd_ve_friction.h"

namespace SDPDVE {

// w = a / (a + b) of a pair's friction (any value when both vanish: the force is then zero)
inline double dissipative_virial_weight(const Friction &fr)
{
  const double sum = fr.a + fr.b;
  return sum > 0.0 ? fr.a / sum : 1.0;
}

// The virial of a pair: r = x_i - x_j, f_rev and f_diss the reversible and dissipative forces
// on i from j, w the pair's dissipative_virial_weight, in dimension D (1 is the D x D identity).
// Symmetric: xx yy zz xy xz yz.
inline SymmetricMatrix pair_virial(int dimension, const double *r, const double *f_rev,
                                   const double *f_diss, double w)
{
  const double rsq = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  const double p = r[0] * f_diss[0] + r[1] * f_diss[1] + r[2] * f_diss[2];
  const double q = p * (w - 1.0) / rsq;
  const double iso = w * p;
  auto component = [&](int m, int n) {
    return 0.5 * (r[m] * f_rev[n] + r[n] * f_rev[m]) + r[m] * f_diss[n] + r[n] * f_diss[m] +
        q * r[m] * r[n];
  };
  return {
      component(0, 0) - iso, component(1, 1) - iso, component(2, 2) - (dimension == 3 ? iso : 0.0),
      component(0, 1),       component(0, 2),       component(1, 2)};
}

// The momentum flux of a pair (stress flux): f the total force on i from j, r = x_i - x_j;
// xx yy zz, then r_y f_x, r_z f_x, r_z f_y.
inline SymmetricMatrix pair_momentum_flux(const double *r, const double *f)
{
  return {r[0] * f[0], r[1] * f[1], r[2] * f[2], r[1] * f[0], r[2] * f[0], r[2] * f[1]};
}

}    // namespace SDPDVE

#endif
