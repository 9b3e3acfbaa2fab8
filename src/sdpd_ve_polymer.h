/* -*- c++ -*- ----------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

// Constitutive models of the polymer (Howto_sdpd_ve §3): entropy S_p = kB (N_p/2)[phi(tr c) +
// ln det c] gives the Peterlin factor f, the polymer stress -n kB T (f c - 1) and the relaxation
// (1/tau)(1 - f c). Hookean (Oldroyd-B) is f = 1; FENE-P with extensibility b is
// f = 1/(1 - (tr c - D)/b), which tends to 1 as b -> infinity.

#ifndef SDPD_VE_POLYMER_H
#define SDPD_VE_POLYMER_H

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

}    // namespace SDPDVE

#endif
