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

// Time step of the conformation tensor in its stored eigen-representation (Howto_sdpd_ve §4):
//   dc/dt = kappa c + c kappa^T + (1/tau)(1 - f c).
// Written in the eigenbasis of the current state (rows u_a of U), c is diag(lambda) and kappa is
// K = U kappa U^T, K_ab = u_a . kappa . u_b (Eq. 81). One step forms the new tensor M in that
// basis and rediagonalises it: M = Q diag(lambda') Q^T, U' = Q^T U. The diagonal of the increment
// is Eq. (84) for the eigenvalues; the off-diagonal part, rotated away by Q, is the eigenvector
// motion of Eqs. (82)-(83) without its 1/(lambda_a - lambda_b): the scheme stays exact at the
// degenerate state c = 1, where H is singular.
//
// The fix uses a trapezoidal pair of half steps: an explicit half step with the velocity gradient
// at the start of the step (initial_integrate) and an implicit half step with the one at its end
// (final_integrate); together second order in dt. The Cayley alternative (Appendix C) moves U with
// the orthogonal map cay(dt H) and the eigenvalues by Eq. (84); it is first order and regularises H
// near degeneracy.

#ifndef SDPD_VE_CONFORMATION_H
#define SDPD_VE_CONFORMATION_H

#include "sdpd_ve_eigenpairs.h"
#include "sdpd_ve_lanes_linalg.h"
#include "sdpd_ve_polymer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace SDPDVE {

enum class StepStatus { OK, REPAIRED, OVEREXTENDED, NOT_FINITE };

// Eigenvalues at or below this are reset to it (and counted): discrete steps may leave the
// positive-definite cone although the exact dynamics cannot.
constexpr double EIGENVALUE_FLOOR = 1.0e-8;

// velocity gradient in the eigenbasis, K = U kappa U^T
inline Mat3 gradient_in_eigenbasis(const double *evec, const double *kappa)
{
  const Mat3 u = eigenvector_matrix(evec);
  Mat3 k;
  for (int m = 0; m < 3; ++m)
    for (int n = 0; n < 3; ++n) k(m, n) = kappa[element(m, n)];
  return u * k * u.transpose();
}

// New eigen-pairs of the lanes from their eigen-decompositions q diag(w) q^T of M (w the
// diagonal of m after jacobi_eigen), each M given in the basis of the rows of its evec.
// Eigen-pairs keep the order and sign closest to the old basis, so that at rest nothing is
// relabelled; lanes with status other than OK are left as they are.
inline void store_eigenpairs(const LaneMatrices &q, const LaneMatrices &m, int lanes, int dimension,
                             double *const *lambda, double *const *evec, StepStatus *status)
{
  const int d = dimension;
  // per lane: match the new eigenvectors (columns of q) to the old axes greedily by overlap;
  // p_ab = +-q(b, column of a), the sign making p_aa >= 0
  LaneMatrices p;
  double old_u[6][LANES];
  for (int l = 0; l < LANES; ++l) {
    const bool store = l < lanes && status[l] == StepStatus::OK;
    int column_of[3] = {0, 1, 2};
    bool taken[3] = {false, false, false};
    for (int a = 0; a < d; ++a) {
      int best = -1;
      for (int c = 0; c < d; ++c)
        if (!taken[c] &&
            (best < 0 || std::fabs(q.e[element(a, c)][l]) > std::fabs(q.e[element(a, best)][l])))
          best = c;
      taken[best] = true;
      column_of[a] = best;
    }
    for (int a = 0; a < 3; ++a) {
      const int c = column_of[a];
      const double sign = q.e[element(a, c)][l] < 0.0 ? -1.0 : 1.0;
      for (int b = 0; b < 3; ++b) p.e[element(a, b)][l] = sign * q.e[element(b, c)][l];
    }
    for (int k = 0; k < NEVEC; ++k) old_u[k][l] = store ? evec[l][k] : (on_diagonal(k) ? 1.0 : 0.0);
    if (!store) continue;
    for (int a = 0; a < d; ++a) {
      lambda[l][a] = m.e[diagonal_element(column_of[a])][l];
      if (!(lambda[l][a] > EIGENVALUE_FLOOR)) {
        lambda[l][a] = EIGENVALUE_FLOOR;
        status[l] = StepStatus::REPAIRED;
      }
    }
  }
  // u'_a = sum_b p_ab u_b for a = 0, 1 (u_2 = u_0 x u_1 is implied), then Gram-Schmidt on
  // u'_0, u'_1: products of rotations would otherwise drift from orthonormality by ~1e-16 per
  // step; exact unit vectors (the state at rest) pass through unchanged
  double u_new[6][LANES];
#pragma omp simd
  for (int l = 0; l < LANES; ++l) {
    double u[9];
    for (int k = 0; k < 6; ++k) u[k] = old_u[k][l];
    u[6] = u[1] * u[5] - u[2] * u[4];
    u[7] = u[2] * u[3] - u[0] * u[5];
    u[8] = u[0] * u[4] - u[1] * u[3];
    double r[6];
    for (int a = 0; a < 2; ++a)
      for (int k = 0; k < 3; ++k)
        r[element(a, k)] = p.e[element(a, 0)][l] * u[element(0, k)] +
            p.e[element(a, 1)][l] * u[element(1, k)] + p.e[element(a, 2)][l] * u[element(2, k)];
    const double n0 = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    for (int k = 0; k < 3; ++k) r[k] /= n0;
    const double overlap = r[3] * r[0] + r[4] * r[1] + r[5] * r[2];
    for (int k = 0; k < 3; ++k) r[3 + k] -= overlap * r[k];
    const double n1 = std::sqrt(r[3] * r[3] + r[4] * r[4] + r[5] * r[5]);
    for (int k = 0; k < 3; ++k) r[3 + k] /= n1;
    for (int k = 0; k < 6; ++k) u_new[k][l] = r[k];
  }
  for (int l = 0; l < lanes; ++l)
    if (status[l] == StepStatus::OK || status[l] == StepStatus::REPAIRED)
      for (int k = 0; k < NEVEC; ++k) evec[l][k] = u_new[k][l];
}

// Diagonalise the matrices M of up to LANES particles, given lane-minor, each in the basis of
// the rows of its evec, into new eigen-pairs: lane l updates lambda[l], evec[l] and sets
// status[l], exactly as a call with that particle alone would.
inline void rediagonalise(LaneMatrices m, int lanes, int dimension, double *const *lambda,
                          double *const *evec, StepStatus *status)
{
  for (int l = 0; l < LANES; ++l) {
    bool finite = true;
    for (int e = 0; e < MATRIX_ELEMENTS; ++e) finite = finite && std::isfinite(m.e[e][l]);
    if (l < lanes) status[l] = finite ? StepStatus::OK : StepStatus::NOT_FINITE;
    // idle and non-finite lanes: nothing to rotate
    if (!finite || l >= lanes)
      for (int e = 0; e < MATRIX_ELEMENTS; ++e) m.e[e][l] = on_diagonal(e) ? 1.0 : 0.0;
  }
  LaneMatrices q;
  jacobi_eigen(m, dimension, q);
  store_eigenpairs(q, m, lanes, dimension, lambda, evec, status);
}

// the same for `count` matrices
inline void rediagonalise(const Mat3 *m, int count, int dimension, double *const *lambda,
                          double *const *evec, StepStatus *status)
{
  for (int first = 0; first < count; first += LANES) {
    const int lanes = std::min(LANES, count - first);
    LaneMatrices work;
    for (int l = 0; l < lanes; ++l) work.set(l, m[first + l]);
    rediagonalise(work, lanes, dimension, lambda + first, evec + first, status + first);
  }
}

// one particle
inline StepStatus rediagonalise(const Mat3 &m, int dimension, double *lambda, double *evec)
{
  StepStatus status;
  rediagonalise(&m, 1, dimension, &lambda, &evec, &status);
  return status;
}

inline StepStatus check_extension(const double *lambda, const PolymerParams &p, int dimension,
                                  StepStatus status)
{
  const double trace = lambda[0] + lambda[1] + (dimension == 3 ? lambda[2] : 0.0);
  if (p.overextended(trace, dimension)) return StepStatus::OVEREXTENDED;
  return status;
}

// The deterministic half steps (the scheme at the top of this file), LANES particles at a time:
// per lane the eigen-pairs, the velocity gradient kappa (row-major 3x3) and the
// polymer's tau and FENE-P b (infinite for Hookean, so that f = 1 exactly).
struct StepLanes {
  alignas(64) double lambda[3][LANES];
  LaneMatrices u, kappa;    // rows of U: the eigenvectors
  double tau[LANES], b[LANES];
  void set(int lane, const double *lambda_l, const double *evec, const double *kappa_l,
           const PolymerParams &p)
  {
    const Mat3 u_l = eigenvector_matrix(evec);
    for (int a = 0; a < 3; ++a) lambda[a][lane] = lambda_l[a];
    for (int k = 0; k < MATRIX_ELEMENTS; ++k) {
      u.e[k][lane] = u_l(element_row(k), element_column(k));
      kappa.e[k][lane] = kappa_l[k];
    }
    tau[lane] = p.tau;
    b[lane] = p.model == PolymerModel::FENE_P ? p.b : std::numeric_limits<double>::infinity();
  }
  void set_idle(int lane)    // c = 1 at rest
  {
    const double one[3] = {1.0, 1.0, 1.0}, axes[NEVEC] = {1, 0, 0, 0, 1, 0}, zero[9] = {};
    set(lane, one, axes, zero, PolymerParams{PolymerModel::HOOKEAN, 1.0, 1.0});
  }
};

// K = U kappa U^T, the velocity gradient in the eigenbasis (Eq. 81). D is the dimension: in 2D
// the eigenvectors u_0, u_1 and kappa lie in the plane, so the in-plane block of K is formed from
// in-plane components only (the rest of K is zero and not read).
template <int D> void gradient_in_eigenbasis(const StepLanes &in, LaneMatrices &k)
{
  LaneMatrices uk;    // U kappa
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c)
#pragma omp simd
      for (int l = 0; l < LANES; ++l) {
        double sum = 0.0;
        for (int p = 0; p < D; ++p) sum += in.u.e[element(r, p)][l] * in.kappa.e[element(p, c)][l];
        uk.e[element(r, c)][l] = sum;
      }
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c)
#pragma omp simd
      for (int l = 0; l < LANES; ++l) {
        double sum = 0.0;
        for (int p = 0; p < D; ++p) sum += uk.e[element(r, p)][l] * in.u.e[element(c, p)][l];
        k.e[element(r, c)][l] = sum;
      }
}

// One Euler update towards M = m0 + dt rate(M), with dc/dt in a fixed basis
//   rate(M) = K M + M K^T + (1/tau)(source 1 - f M)   (Howto_sdpd_ve §4),
// from the estimate m: explicit, next = m0 + dt rate(m); implicit, the relaxation taken at
// the new M, next = (m0 + dt (K m + m K^T + source/tau 1)) / (1 + dt f(m)/tau), a fixed point of
// the same equation that contracts by ~ 2 dt |K| per update (by dt (2|K| + f/tau) if the
// relaxation were iterated too). M symmetric, so M K^T = (K M)^T and next is exactly symmetric.
// source = 1 is the deterministic model; the tensor noise model (sdpd_ve_conformation_noise.h)
// takes source = 0 because its Brownian sub-step supplies the (1/tau) 1 itself. Only the DxD
// block moves: in 2D the out-of-plane row and column keep their values of m0.
template <int D>
void euler_update(const LaneMatrices &m0, const LaneMatrices &m, const LaneMatrices &k,
                  const StepLanes &in, bool implicit, double dt, double source, LaneMatrices &next)
{
  double f[LANES], dt_over_tau[LANES], inv_denominator[LANES];
#pragma omp simd
  for (int l = 0; l < LANES; ++l) {
    const double trace = m.e[diagonal_element(0)][l] + m.e[diagonal_element(1)][l] +
        (D == 3 ? m.e[diagonal_element(2)][l] : 0.0);
    f[l] = PolymerParams::peterlin(trace, D, in.b[l]);
    dt_over_tau[l] = dt / in.tau[l];
    inv_denominator[l] = 1.0 / (1.0 + dt_over_tau[l] * f[l]);
  }
  LaneMatrices km;
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c)
#pragma omp simd
      for (int l = 0; l < LANES; ++l) {
        double sum = 0.0;
        for (int p = 0; p < D; ++p) sum += k.e[element(r, p)][l] * m.e[element(p, c)][l];
        km.e[element(r, c)][l] = sum;
      }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const int rc = element(r, c), cr = element(c, r);
      const double one = r == c ? source : 0.0;
      if (r >= D || c >= D) {
        for (int l = 0; l < LANES; ++l) next.e[rc][l] = m0.e[rc][l];
      } else if (implicit) {
#pragma omp simd
        for (int l = 0; l < LANES; ++l)
          next.e[rc][l] = (m0.e[rc][l] + dt * (km.e[rc][l] + km.e[cr][l]) + dt_over_tau[l] * one) *
              inv_denominator[l];
      } else {
#pragma omp simd
        for (int l = 0; l < LANES; ++l)
          next.e[rc][l] = m0.e[rc][l] + dt * (km.e[rc][l] + km.e[cr][l]) +
              dt_over_tau[l] * (one - f[l] * m.e[rc][l]);
      }
    }
}

// M after an explicit (forward Euler, implicit = false) or implicit (backward Euler) step of
// length dt, in the basis of the current eigenvectors. The implicit M = Lambda + dt rate(M) is
// solved by iterating the updates above (small contraction under the timestep limits of the doc); each
// lane iterates until its own change is below round-off.
template <int D>
void step_matrix(const StepLanes &in, bool implicit, double dt, double source, LaneMatrices &m)
{
  LaneMatrices k, m0, next;
  gradient_in_eigenbasis<D>(in, k);
  for (int e = 0; e < MATRIX_ELEMENTS; ++e)
    for (int l = 0; l < LANES; ++l)
      m0.e[e][l] = on_diagonal(e) ? in.lambda[diagonal_index(e)][l] : 0.0;
  if (!implicit) {
    euler_update<D>(m0, m0, k, in, false, dt, source, m);
    return;
  }
  m = m0;
  LaneFlag iterating[LANES];
  for (int l = 0; l < LANES; ++l) iterating[l] = 1;
  for (int iter = 0; iter < 50; ++iter) {
    euler_update<D>(m0, m, k, in, true, dt, source, next);
    LaneFlag go_on[LANES], active = 0;
#pragma omp simd reduction(+ : active)
    for (int l = 0; l < LANES; ++l) {
      double change = 0.0, size = 0.0;
      for (int r = 0; r < D; ++r)
        for (int c = 0; c < D; ++c) {
          change = std::max(change, std::fabs(next.e[element(r, c)][l] - m.e[element(r, c)][l]));
          size = std::max(size, std::fabs(next.e[element(r, c)][l]));
        }
      // (a NaN, skipped by max, is reported by the rediagonalisation)
      go_on[l] = iterating[l] & (change > 1.0e-15 * (1.0 + size));
      active += go_on[l];
    }
    // a lane takes the update while it iterates, and keeps the M it stopped with after
    for (int e = 0; e < MATRIX_ELEMENTS; ++e)
#pragma omp simd
      for (int l = 0; l < LANES; ++l) m.e[e][l] = iterating[l] ? next.e[e][l] : m.e[e][l];
    for (int l = 0; l < LANES; ++l) iterating[l] = go_on[l];
    if (active == 0) break;
  }
}

// M of step_matrix for up to LANES particles (lane l of m: particle l), not rediagonalised:
// the tensor noise sub-step that follows the explicit half step takes a Cholesky factor of M for
// its square root of c, and one rediagonalisation serves both (fix sdpd/ve)
inline void step_matrices(bool implicit, int lanes, const double *const *lambda,
                          const double *const *evec, const double *const *kappa,
                          const PolymerParams *const *p, double dt, int dimension, double source,
                          LaneMatrices &m)
{
  StepLanes in;
  for (int l = 0; l < LANES; ++l) {
    if (l < lanes)
      in.set(l, lambda[l], evec[l], kappa[l], *p[l]);
    else
      in.set_idle(l);
  }
  if (dimension == 3)
    step_matrix<3>(in, implicit, dt, source, m);
  else
    step_matrix<2>(in, implicit, dt, source, m);
}

// Half steps of `count` particles, LANES at a time: M of step_matrix, rediagonalised into new
// eigen-pairs; status as for rediagonalise, then FENE-P overextension.
inline void conformation_steps(bool implicit, int count, double *const *lambda, double *const *evec,
                               const double *const *kappa, const PolymerParams *const *p, double dt,
                               int dimension, double source, StepStatus *status)
{
  for (int first = 0; first < count; first += LANES) {
    const int lanes = std::min(LANES, count - first);
    LaneMatrices m;
    step_matrices(implicit, lanes, lambda + first, evec + first, kappa + first, p + first, dt,
                  dimension, source, m);
    rediagonalise(m, lanes, dimension, lambda + first, evec + first, status + first);
    for (int l = 0; l < lanes; ++l)
      status[first + l] =
          check_extension(lambda[first + l], *p[first + l], dimension, status[first + l]);
  }
}

// Explicit and implicit half steps of one particle (one lane of the above).
inline StepStatus explicit_step(double *lambda, double *evec, const double *kappa, double dt,
                                const PolymerParams &p, int dimension, double source = 1.0)
{
  StepStatus status;
  const PolymerParams *pp = &p;
  conformation_steps(false, 1, &lambda, &evec, &kappa, &pp, dt, dimension, source, &status);
  return status;
}

inline StepStatus implicit_step(double *lambda, double *evec, const double *kappa, double dt,
                                const PolymerParams &p, int dimension, double source = 1.0)
{
  StepStatus status;
  const PolymerParams *pp = &p;
  conformation_steps(true, 1, &lambda, &evec, &kappa, &pp, dt, dimension, source, &status);
  return status;
}

// Cayley step (Appendix C): eigenvalues by Eq. (84) with the Peterlin factor, eigenvectors by
// U' = (1 - dt H/2)^{-1} (1 + dt H/2) U with H of Eq. (83), antisymmetric, so U' is orthogonal
// to round-off. H_ab ~ K/(lambda_a - lambda_b) is singular at degeneracy, and the eigen-ODE cannot
// leave an exactly degenerate state (at c = 1 under shear it would keep c = 1): wherever
// |lambda_a - lambda_b| <= 10 dt (|K_ab| + |K_ba|) max(lambda), i.e. where dt |H| is not small,
// the step is taken by rediagonalisation (explicit_step) instead.
inline StepStatus cayley_step(double *lambda, double *evec, const double *kappa, double dt,
                              const PolymerParams &p, int dimension, double source = 1.0)
{
  const int d = dimension;
  const Mat3 k = gradient_in_eigenbasis(evec, kappa);
  const double trace = lambda[0] + lambda[1] + (d == 3 ? lambda[2] : 0.0);
  const double f = p.peterlin(trace, d);
  const double lmax = std::fmax(std::fmax(lambda[0], lambda[1]), d == 3 ? lambda[2] : 0.0);
  Mat3 h = Mat3::Zero();
  for (int a = 0; a < d; ++a)
    for (int b = 0; b < d; ++b) {
      if (a == b) continue;
      const double diff = lambda[a] - lambda[b];
      const double coupling = std::fabs(k(a, b)) + std::fabs(k(b, a));
      if (!(std::fabs(diff) > 10.0 * dt * coupling * lmax)) {
        if (coupling == 0.0) continue;    // no coupling: nothing rotates this pair
        return explicit_step(lambda, evec, kappa, dt, p, dimension, source);
      }
      // Eq. (83) written for kappa^{mu nu} = dv^mu/dx^nu (Howto_sdpd_ve §2); the paper's
      // kappa is the transpose, hence lambda_a K_ba + lambda_b K_ab here (Howto_sdpd_ve §9.5)
      h(a, b) = (lambda[a] * k(b, a) + lambda[b] * k(a, b)) / diff;
    }
  // du_a/dt = sum_b H_ab u_b: with eigenvectors as rows, dU/dt = H U (Eq. C1)
  const Mat3 one = Mat3::Identity();
  const Mat3 rot = (one - 0.5 * dt * h).inverse() * (one + 0.5 * dt * h);
  const Mat3 unew = rot * eigenvector_matrix(evec);
  StepStatus status = StepStatus::OK;
  for (int a = 0; a < d; ++a) {
    lambda[a] += dt * (2.0 * lambda[a] * k(a, a) + (source - f * lambda[a]) / p.tau);
    if (!std::isfinite(lambda[a])) return StepStatus::NOT_FINITE;
    if (!(lambda[a] > EIGENVALUE_FLOOR)) {
      lambda[a] = EIGENVALUE_FLOOR;
      status = StepStatus::REPAIRED;
    }
  }
  if (!unew.allFinite()) return StepStatus::NOT_FINITE;
  store_eigenvectors(unew, evec);
  return check_extension(lambda, p, d, status);
}

}    // namespace SDPDVE

#endif
