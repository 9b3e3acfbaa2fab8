/* -*- c++ -*- ----------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

// Time step of the conformation tensor in its stored eigen-representation (model.md section 4):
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
#include "sdpd_ve_polymer.h"

#include <cmath>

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
    for (int n = 0; n < 3; ++n) k(m, n) = kappa[3 * m + n];
  return u * k * u.transpose();
}

// dc/dt in a fixed basis: K M + M K^T + (1/tau)(source 1 - f M) (model.md section 4).
// source = 1 is the deterministic model; the tensor noise model (sdpd_ve_conformation_noise.h)
// takes source = 0 here because its Brownian sub-step supplies the (1/tau) 1 itself.
inline Mat3 conformation_rate(const Mat3 &m, const Mat3 &k, const PolymerParams &p, int dimension,
                              double source = 1.0)
{
  const double trace = (dimension == 2) ? m(0, 0) + m(1, 1) : m.trace();
  const double f = p.peterlin(trace, dimension);
  Mat3 one = Mat3::Identity();
  Mat3 rate = k * m + m * k.transpose() + (source * one - f * m) / p.tau;
  if (dimension == 2) {
    rate.row(2).setZero();
    rate.col(2).setZero();
  }
  return rate;
}

// One Jacobi rotation of the pair (a, b): m <- J^T m J, q <- q J with the rotation J that zeroes
// m(a, b).
inline void jacobi_rotation(Mat3 &m, Mat3 &q, int a, int b)
{
  const double mab = m(a, b);
  if (mab == 0.0) return;
  // rotation that zeroes m(a, b): t = tan(phi) is the small root of t^2 + 2 theta t = 1,
  // theta = (m_bb - m_aa) / (2 m_ab) (Numerical Recipes' jacobi). Nearly diagonal, the
  // usual case here, e = 1/(2 theta) is tiny and the series t = e (1 - e^2 + 2 e^4),
  // c = 1 - t^2/2 + 3 t^4/8 are exact to round-off (next terms e^7, t^6 < 1e-18 for
  // |e| < 1e-3) without the two square roots and divisions of the general formula.
  const double half_gap = 0.5 * (m(b, b) - m(a, a));
  double t, c;
  if (std::fabs(mab) < 1.0e-3 * std::fabs(half_gap)) {
    const double e = 0.5 * mab / half_gap, e2 = e * e;
    t = e * (1.0 - e2 + 2.0 * e2 * e2);
    const double t2 = t * t;
    c = 1.0 - 0.5 * t2 + 0.375 * t2 * t2;
  } else {
    const double theta = half_gap / mab;
    t = (theta >= 0.0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
    c = 1.0 / std::sqrt(t * t + 1.0);
  }
  const double s = t * c;
  for (int k = 0; k < 3; ++k) {    // m <- m J (columns a, b)
    const double mka = m(k, a), mkb = m(k, b);
    m(k, a) = c * mka - s * mkb;
    m(k, b) = s * mka + c * mkb;
  }
  for (int k = 0; k < 3; ++k) {    // m <- J^T m (rows a, b)
    const double mak = m(a, k), mbk = m(b, k);
    m(a, k) = c * mak - s * mbk;
    m(b, k) = s * mak + c * mbk;
  }
  m(a, b) = m(b, a) = 0.0;
  for (int k = 0; k < 3; ++k) {    // q <- q J
    const double qka = q(k, a), qkb = q(k, b);
    q(k, a) = c * qka - s * qkb;
    q(k, b) = s * qka + c * qkb;
  }
}

// Eigen-decomposition m = q diag(m') q^T of the symmetric top-left DxD blocks of `lanes`
// matrices by cyclic Jacobi rotations; m is overwritten by its diagonal form m'. M is nearly
// diagonal here (off-diagonal O(dt) in the old eigenbasis), where Jacobi converges
// quadratically: two sweeps reach round-off, and a diagonal M (the state at rest) costs no
// rotation at all. In 2D one rotation is exact. Columns of q stay close to the axes, so the
// eigen-pairs keep their order. The rotations of one matrix are a serial chain of divisions
// and square roots; the lanes (independent matrices, up to MAX_LANES) are interleaved so that
// these overlap, and each lane gets exactly the rotations it would get alone.
constexpr int MAX_LANES = 8;

inline void jacobi_eigen(Mat3 *m, int lanes, int dimension, Mat3 *q)
{
  bool converged[MAX_LANES];
  for (int l = 0; l < lanes; ++l) {
    q[l] = Mat3::Identity();
    converged[l] = false;
  }
  for (int sweep = 0; sweep < 16; ++sweep) {
    int active = 0;
    for (int l = 0; l < lanes; ++l) {
      if (converged[l]) continue;
      double off = 0.0, diag = 0.0;
      for (int a = 0; a < dimension; ++a) {
        diag += m[l](a, a) * m[l](a, a);
        for (int b = a + 1; b < dimension; ++b) off += m[l](a, b) * m[l](a, b);
      }
      // off-diagonal below round-off of the diagonal
      if (!(off > 1.0e-36 * diag)) converged[l] = true;
      else ++active;
    }
    if (active == 0) break;
    for (int a = 0; a < dimension; ++a)
      for (int b = a + 1; b < dimension; ++b)
        for (int l = 0; l < lanes; ++l)
          if (!converged[l]) jacobi_rotation(m[l], q[l], a, b);
  }
}

// New eigen-pairs from the eigen-decomposition q diag(w) q^T of M given in the basis of the rows
// of evec. Eigen-pairs keep the order and sign closest to the old basis, so that at rest nothing
// is relabelled.
inline StepStatus store_eigenpairs(const Mat3 &q, Vec3 w, int dimension, double *lambda,
                                   double *evec)
{
  const int d = dimension;
  if (d == 2) w(2) = 1.0;
  // match new eigenvectors (columns of q) to old axes greedily by overlap
  int column_of[3] = {0, 1, 2};
  bool taken[3] = {false, false, false};
  for (int a = 0; a < d; ++a) {
    int best = -1;
    for (int c = 0; c < d; ++c)
      if (!taken[c] && (best < 0 || std::fabs(q(a, c)) > std::fabs(q(a, best)))) best = c;
    taken[best] = true;
    column_of[a] = best;
  }
  const Mat3 u = eigenvector_matrix(evec);
  Mat3 unew = u;
  StepStatus status = StepStatus::OK;
  for (int a = 0; a < d; ++a) {
    Vec3 col = q.col(column_of[a]);
    if (col(a) < 0.0) col = -col;
    unew.row(a) = col.transpose() * u;    // u'_a = sum_b Q_ba u_b
    lambda[a] = w(column_of[a]);
    if (!(lambda[a] > EIGENVALUE_FLOOR)) {
      lambda[a] = EIGENVALUE_FLOOR;
      status = StepStatus::REPAIRED;
    }
  }
  // Gram-Schmidt on u_0, u_1: products of rotations would otherwise drift from orthonormality by
  // ~1e-16 per step; exact unit vectors (the state at rest) pass through unchanged
  unew.row(0).normalize();
  unew.row(1) -= unew.row(1).dot(unew.row(0)) * unew.row(0);
  unew.row(1).normalize();
  store_eigenvectors(unew, evec);
  return status;
}

// Diagonalise the matrices M of up to MAX_LANES particles (each given in the basis of the rows
// of its evec) into new eigen-pairs, their Jacobi rotations interleaved: lane l updates
// lambda[l], evec[l] and sets status[l], exactly as a call with that lane alone would.
inline void rediagonalise(const Mat3 *m, int lanes, int dimension, double *const *lambda,
                          double *const *evec, StepStatus *status)
{
  Mat3 work[MAX_LANES], q[MAX_LANES];
  for (int l = 0; l < lanes; ++l) {
    const bool finite = m[l].allFinite();
    status[l] = finite ? StepStatus::OK : StepStatus::NOT_FINITE;
    work[l] = finite ? m[l] : Mat3::Identity();
  }
  jacobi_eigen(work, lanes, dimension, q);
  for (int l = 0; l < lanes; ++l)
    if (status[l] == StepStatus::OK)
      status[l] = store_eigenpairs(q[l], work[l].diagonal(), dimension, lambda[l], evec[l]);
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

// M after an explicit (forward Euler) step of length dt with velocity gradient kappa (row-major
// 3x3), in the basis of the current eigenvectors
inline Mat3 explicit_matrix(const double *lambda, const double *evec, const double *kappa,
                            double dt, const PolymerParams &p, int dimension, double source = 1.0)
{
  const Mat3 k = gradient_in_eigenbasis(evec, kappa);
  const Mat3 m0 = Vec3(lambda[0], lambda[1], lambda[2]).asDiagonal();
  return m0 + dt * conformation_rate(m0, k, p, dimension, source);
}

// M after an implicit (backward Euler) step: solves M = Lambda + dt rate(M) by fixed-point
// iteration, which contracts by a factor ~ dt (2|K| + f/tau) per sweep (small under the timestep
// limits of the doc).
inline Mat3 implicit_matrix(const double *lambda, const double *evec, const double *kappa,
                            double dt, const PolymerParams &p, int dimension, double source = 1.0)
{
  const Mat3 k = gradient_in_eigenbasis(evec, kappa);
  const Mat3 m0 = Vec3(lambda[0], lambda[1], lambda[2]).asDiagonal();
  Mat3 m = m0;
  for (int iter = 0; iter < 50; ++iter) {
    const Mat3 next = m0 + dt * conformation_rate(m, k, p, dimension, source);
    const double change = (next - m).cwiseAbs().maxCoeff();
    m = next;
    if (!(change > 1.0e-15 * (1.0 + m.cwiseAbs().maxCoeff()))) break;
  }
  return m;
}

// Explicit and implicit steps of one particle: the matrix above, rediagonalised.
inline StepStatus explicit_step(double *lambda, double *evec, const double *kappa, double dt,
                                const PolymerParams &p, int dimension, double source = 1.0)
{
  const Mat3 m = explicit_matrix(lambda, evec, kappa, dt, p, dimension, source);
  return check_extension(lambda, p, dimension, rediagonalise(m, dimension, lambda, evec));
}

inline StepStatus implicit_step(double *lambda, double *evec, const double *kappa, double dt,
                                const PolymerParams &p, int dimension, double source = 1.0)
{
  const Mat3 m = implicit_matrix(lambda, evec, kappa, dt, p, dimension, source);
  return check_extension(lambda, p, dimension, rediagonalise(m, dimension, lambda, evec));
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
      // Eq. (83) written for kappa^{mu nu} = dv^mu/dx^nu (model.md section 2); the paper's
      // kappa is the transpose, hence lambda_a K_ba + lambda_b K_ab here (see doc/status.md)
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
