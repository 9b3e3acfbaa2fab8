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

// The noise scale of both models, s = (dt/(tau Np))^(1/2) (Howto_sdpd_ve §5.5, §5.6)
inline double conformation_noise_scale(double dt, const PolymerParams &p)
{
  return std::sqrt(dt / (p.tau * p.n_polymers));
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

// Wishart_D(count, 1) of an integer count in the top-left DxD block (the rest zero): the sum of
// count outer products of normal D-vectors. The tensor noise's W for the integers
// n = Np - D <= D - 1, where Bartlett's decomposition (bartlett_product) does not apply.
inline Mat3 singular_wishart(int dimension, int count, CounterRandom &rng)
{
  Mat3 w = Mat3::Zero();
  for (int k = 0; k < count; ++k) {
    Vec3 g = Vec3::Zero();
    for (int a = 0; a < dimension; ++a) g(a) = rng.gaussian();
    w += g * g.transpose();
  }
  return w;
}

// eigen model: the exact noise sub-step of each eigenvalue over dt (Howto_sdpd_ve §5.5)
inline StepStatus eigen_noise_step(double *lambda, double dt, const PolymerParams &p, int dimension,
                                   CounterRandom &rng)
{
  const double s = conformation_noise_scale(dt, p);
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

// Tensor model: the exact Brownian sub-step of the Np dumbbells over dt (Howto_sdpd_ve §5.6),
//   M' = (A + s B)(A + s B)^T + s^2 W,
// over the DxD blocks (row-major D x D arrays) of a square root A of c (A A^T = c), the normals
// B and a W ~ Wishart_D(Np - D, 1), s of conformation_noise_scale. The upper triangle is formed
// and mirrored, so M' is exactly symmetric. The draws (sdpd_ve_conformation_noise_lanes.h) take
// it one particle at a time and LANES at a time.
template <int D>
inline void noncentral_wishart(const double (&root)[D][D], double s, const double (&b)[D][D],
                               const double (&w)[D][D], double (&m)[D][D])
{
  double a[D][D];
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) a[r][c] = root[r][c] + s * b[r][c];
  for (int r = 0; r < D; ++r)
    for (int c = r; c < D; ++c) {
      double product = 0.0;
      for (int k = 0; k < D; ++k) product += a[r][k] * a[c][k];
      m[r][c] = product + s * s * w[r][c];
      m[c][r] = m[r][c];
    }
}

// W = L L^T from Bartlett's lower triangular factor L (zero above the diagonal, as given)
template <int D> inline void bartlett_product(const double (&lower)[D][D], double (&w)[D][D])
{
  for (int r = 0; r < D; ++r)
    for (int c = r; c < D; ++c) {
      double sum = 0.0;
      for (int k = 0; k < D; ++k) sum += lower[r][k] * lower[c][k];
      w[r][c] = sum;
      w[c][r] = sum;
    }
}

}    // namespace SDPDVE

#endif
