/* -*- c++ -*- ----------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

// Thermal noise of the conformation (Howto_sdpd_ve §5.5-5.8), as one exactly sampled stochastic
// sub-step of a Strang splitting: deterministic half step, noise step of dt, deterministic half
// step (fix sdpd/ve). Both sub-steps keep c positive definite, so the splitting does too.
//
// eigen (the paper's Eqs. 73/87/88): per eigenvalue, the noise part of
//   d lambda = [... + 2/(tau Np)] dt + (4 lambda/(tau Np))^(1/2) dW
// is a Cox-Ingersoll-Ross process without mean reversion and with 2 degrees of freedom; its exact
// transition is lambda' = (sqrt(lambda) + s xi_1)^2 + (s xi_2)^2 with s^2 = dt/(tau Np), i.e. the
// squared length of a 2-vector random walk. The eigenvectors do not move. The deterministic
// sub-steps keep the relaxation (1/tau)(1 - f lambda) (source = 1).
//
// tensor (the paper's Eq. 69, the exact statistics of Np Hookean dumbbells): with
// c = (1/Np) sum_k Q_k Q_k^T, the noise part is the Brownian motion dQ_k = tau^(-1/2) dB_k of every
// dumbbell, whose exact transition is a non-central Wishart:
//   c' = (c^(1/2) + s B)(c^(1/2) + s B)^T + s^2 W,  s^2 = dt/(tau Np),
// B a DxD matrix of standard normals, W ~ Wishart_D(Np - D, 1). It adds (dt/tau) 1 on average:
// the deterministic sub-steps therefore relax by -(f/tau) c only (source = 0). Needs Np >= D + 1.

#ifndef SDPD_VE_CONFORMATION_NOISE_H
#define SDPD_VE_CONFORMATION_NOISE_H

#include "sdpd_ve_conformation.h"
#include "sdpd_ve_noise.h"

#include <cmath>

namespace SDPDVE {

enum class ConformationNoise { NONE, EIGEN, TENSOR };

// the source term of the deterministic sub-steps (see above)
inline double relaxation_source(ConformationNoise model)
{
  return model == ConformationNoise::TENSOR ? 0.0 : 1.0;
}

// Why the tensor model cannot run with Np dumbbells in dimension D, or nullptr if it can. A
// Wishart_D(n, 1) exists for real n > D - 1 and for the integers n = 1 .. D - 1 (singular).
inline const char *tensor_noise_unsupported(double n_polymers, int dimension)
{
  if (n_polymers < dimension + 1.0) return "needs Np >= D + 1";
  const double n = n_polymers - dimension;
  if (!(n > dimension - 1.0) && n != std::floor(n)) return "needs Np >= 2D or an integer Np";
  return nullptr;
}

// Wishart_D(n, 1) in the top-left DxD block (the rest zero): Bartlett's decomposition W = L L^T,
// L lower triangular with L_aa^2 ~ chi^2(n - a) and L_ab ~ N(0, 1) below the diagonal, for
// n > D - 1; for the integers n <= D - 1 the sum of n outer products of normal D-vectors.
inline Mat3 wishart_identity(int dimension, double n, CounterRandom &rng)
{
  Mat3 w = Mat3::Zero();
  if (n > dimension - 1.0) {
    Mat3 l = Mat3::Zero();
    for (int a = 0; a < dimension; ++a) {
      l(a, a) = std::sqrt(rng.chi_squared(n - a));
      for (int b = 0; b < a; ++b) l(a, b) = rng.gaussian();
    }
    w = l * l.transpose();
  } else {
    const int count = static_cast<int>(n);
    for (int k = 0; k < count; ++k) {
      Vec3 g = Vec3::Zero();
      for (int a = 0; a < dimension; ++a) g(a) = rng.gaussian();
      w += g * g.transpose();
    }
  }
  return w;
}

// eigen model: the exact noise sub-step of each eigenvalue over dt
inline StepStatus eigen_noise_step(double *lambda, double dt, const PolymerParams &p, int dimension,
                                   CounterRandom &rng)
{
  const double s = std::sqrt(dt / (p.tau * p.n_polymers));
  StepStatus status = StepStatus::OK;
  for (int a = 0; a < dimension; ++a) {
    const double r = std::sqrt(lambda[a]) + s * rng.gaussian();
    const double t = s * rng.gaussian();
    lambda[a] = r * r + t * t;
    if (!(lambda[a] > EIGENVALUE_FLOOR)) {    // probability zero in exact arithmetic
      lambda[a] = EIGENVALUE_FLOOR;
      status = StepStatus::REPAIRED;
    }
  }
  return check_extension(lambda, p, dimension, status);
}

// tensor model: the exact Brownian sub-step of the Np dumbbells over dt, drawn LANES particles
// at a time with the explicit half step (sdpd_ve_conformation_noise_lanes.h)

}    // namespace SDPDVE

#endif
