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

// Constitutive models of the polymer (Howto_sdpd_ve §3): entropy S_p = kB (N_p/2)[phi(tr c) +
// ln det c] gives the Peterlin factor f, the polymer stress -n kB T (f c - 1) and the relaxation
// (1/tau)(1 - f c). Hookean (Oldroyd-B) is f = 1; FENE-P with extensibility b is
// f = 1/(1 - (tr c - D)/b), which tends to 1 as b -> infinity.

#ifndef SDPD_VE_POLYMER_H
#define SDPD_VE_POLYMER_H

#include "sdpd_ve_eigenpairs.h"

#include <cmath>
#include <limits>

namespace SDPDVE {

enum class PolymerModel { NONE, HOOKEAN, FENE_P };

struct PolymerParams {
  PolymerModel model = PolymerModel::NONE;
  double n_polymers = 0.0;    // N_p, polymer molecules per fluid particle
  double tau = 1.0;           // relaxation time
  double b = std::numeric_limits<double>::infinity();    // FENE-P extensibility

  bool active() const { return model != PolymerModel::NONE && n_polymers > 0.0; }

  // Peterlin factor f(tr c) (Howto_sdpd_ve §3). For FENE-P the caller must ensure
  // tr c < b + D (overextension); this returns +inf or a negative value otherwise.
  double peterlin(double trace, int dimension) const
  {
    if (model != PolymerModel::FENE_P) return 1.0;
    return peterlin(trace, dimension, b);
  }

  // the FENE-P formula for extensibility b, 1/(1 - (tr c - D)/b); exactly 1 for b = infinity
  // (Hookean), so that the conformation lanes (sdpd_ve_conformation.h) take it without a branch
  static double peterlin(double trace, int dimension, double b)
  {
    return 1.0 / (1.0 - (trace - dimension) / b);
  }

  // tr c must stay below b + D for FENE-P (f finite and positive)
  bool overextended(double trace, int dimension) const
  {
    return model == PolymerModel::FENE_P && !(trace < b + dimension);
  }
};

// tr c over the D in-plane eigenvalues, the argument of the Peterlin factor
inline double conformation_trace(const double *lambda, int dimension)
{
  return lambda[0] + lambda[1] + (dimension == 3 ? lambda[2] : 0.0);
}

// The polymer stress tau_p = n kB T (f c - 1) of the stored eigenpairs (Howto_sdpd_ve §3), times
// `scale` = n kB T (the reversible stress Pi holds -tau_p; the pair style passes -N_p kB T_i / d_i
// for its Pi_i / d_i^2), entries xx yy zz xy xz yz. 2D: the out-of-plane pair carries none.
inline void polymer_stress(const PolymerParams &pp, const double *lambda, const double *evec,
                           int dimension, double scale, double tau[6])
{
  const double f = pp.peterlin(conformation_trace(lambda, dimension), dimension);
  double c[6];
  conformation_entries(lambda, evec, dimension, c);
  for (int k = 0; k < 3; k++) tau[k] = k < dimension ? scale * (f * c[k] - 1.0) : 0.0;
  for (int k = 3; k < 6; k++) tau[k] = scale * f * c[k];
}

}    // namespace SDPDVE

#endif
