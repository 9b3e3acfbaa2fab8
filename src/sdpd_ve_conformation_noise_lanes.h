/* -*- c++ -*- ----------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

// The tensor model's noise matrices (sdpd_ve_conformation_noise.h) for LANES particles at once,
// as fix sdpd/ve draws them. The law is the same exact non-central Wishart transition,
//   M = (diag(lambda)^(1/2) + s B)(diag(lambda)^(1/2) + s B)^T + s^2 L L^T,
// B a DxD matrix of standard normals, L Bartlett's factor of Wishart_D(Np - D, 1) (the tensor
// noise's main cost when drawn one particle at a time). Here:
//  - the words come from Philox4x32-10 under the key (seed, stream 3) with the counter
//    (tag mod 2^32, tag div 2^32, step mod 2^32, 2^8 (step div 2^32) + block), blocks 0, 1, ...
//    of each particle: eight lanes (four particles, two blocks) per AVX2 instruction, the same
//    words without AVX2 (sdpd_ve_noise_simd.h). A pure function of (seed, step, tag): the result
//    does not depend on ranks, sorting or restarts.
//  - the normals by Marsaglia's polar method on pairs of 32-bit words, with a logarithm that the
//    compiler vectorises (log_of_fraction below, within 2 ulp of std::log);
//  - the chi-squared variates chi^2(n - a) = 2 Gamma((n - a)/2) by Marsaglia and Tsang's
//    rejection with the words of block 0 as its uniforms. A rejected draw (4.8% of them at
//    shape 1, 1.4% at 2.5, 0.3% at 10), a shape below 1 or the singular Wishart of an integer
//    n <= D - 1 (the smallest Np) is drawn instead by CounterRandom (seed, stream 3, step, tag,
//    1 + a): still a pure function of the particle, and an independent draw, so the sample stays
//    exact.

#ifndef SDPD_VE_CONFORMATION_NOISE_LANES_H
#define SDPD_VE_CONFORMATION_NOISE_LANES_H

#include "sdpd_ve_conformation.h"
#include "sdpd_ve_conformation_noise.h"
#include "sdpd_ve_noise_simd.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace SDPDVE {

// words of one call per particle: blocks 4 call .. 4 call + 3
constexpr int CONFORMATION_WORDS = 16;

// The sixteen words of blocks 4 call + j (word 4 j + w) of each of the LANES particles:
// out[4 j + w][l]. tag_lo / tag_hi: the particles' tags mod and div 2^32.
inline void conformation_words(std::uint32_t seed, std::uint64_t step, const std::uint32_t *tag_lo,
                               const std::uint32_t *tag_hi, int call, std::uint32_t (*out)[LANES],
                               bool allow_simd = true)
{
  const std::uint32_t stream = static_cast<std::uint32_t>(NoiseStream::CONFORMATION);
  const std::uint32_t step_lo = static_cast<std::uint32_t>(step);
  const std::uint32_t step_hi = static_cast<std::uint32_t>(step >> 32) << 8;
#ifdef SDPD_VE_X86_INTRINSICS
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2 && allow_simd) {
    conformation_words_avx2<LANES>(seed, stream, step_lo, step_hi, tag_lo, tag_hi, 4 * call, out);
    return;
  }
#endif
  for (int j = 0; j < 4; ++j)
    for (int l = 0; l < LANES; ++l) {
      const PhiloxWords r =
          philox4x32_10(tag_lo[l], tag_hi[l], step_lo,
                        step_hi | static_cast<std::uint32_t>(4 * call + j), seed, stream);
      for (int w = 0; w < 4; ++w) out[4 * j + w][l] = r.w[w];
    }
}

// ln x for 0 < x <= 1 without branches (vectorisable): x = 2^e m with m in [sqrt(1/2), sqrt(2)),
// ln m = 2 atanh(f), f = (m - 1)/(m + 1), |f| <= 0.1716, by its series to f^23 (the next term is
// below 2^-57 of the sum); ln 2 in two parts so that e ln 2 is exact to the last bit.
inline double log_of_fraction(double x)
{
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  // the biased exponent as a double through the bits of 2^52 + exponent (AVX2 has no 64-bit
  // integer to double conversion)
  const std::uint64_t exponent_bits = (bits >> 52) | 0x4330000000000000ull;
  double biased;
  std::memcpy(&biased, &exponent_bits, sizeof biased);
  bits = (bits & 0x000fffffffffffffull) | 0x3ff0000000000000ull;    // m in [1, 2)
  double m;
  std::memcpy(&m, &bits, sizeof m);
  const bool high = m > 1.4142135623730951;
  m = high ? 0.5 * m : m;
  const double de = (biased - 0x1.0p52) - 1023.0 + (high ? 1.0 : 0.0);
  const double f = (m - 1.0) / (m + 1.0), f2 = f * f;
  double series = 1.0 / 23.0;
  for (int k = 21; k >= 1; k -= 2) series = 1.0 / k + f2 * series;
  constexpr double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
  return de * ln2_hi + (de * ln2_lo + 2.0 * f * series);
}

// a 32-bit word as a uniform on (0, 1) and on (-1, 1), never 0
inline double unit_of_word(std::uint32_t w)
{
  return (static_cast<double>(w) + 0.5) * 0x1.0p-32;
}
inline double signed_unit_of_word(std::uint32_t w)
{
  return (static_cast<double>(static_cast<std::int32_t>(w ^ 0x80000000u)) + 0.5) * 0x1.0p-31;
}

// The square root of c in its eigenbasis, diag(lambda)^(1/2), over the DxD block
inline Mat3 eigenvalue_root(const double *lambda, int dimension)
{
  Mat3 root = Mat3::Zero();
  for (int r = 0; r < dimension; ++r) root(r, r) = std::sqrt(lambda[r]);
  return root;
}

// Lower Cholesky factors of the DxD blocks of the lanes' symmetric m (upper triangles read);
// ok[l] = 0 where lane l is not positive definite or not finite (its root is then not to be
// used)
template <int D> inline void cholesky_lanes(const LaneMatrices &m, LaneMatrices &root, LaneFlag *ok)
{
  for (int k = 0; k < MATRIX_ELEMENTS; ++k)
    for (int l = 0; l < LANES; ++l) root.e[k][l] = 0.0;
  for (int l = 0; l < LANES; ++l) ok[l] = 1;
  for (int r = 0; r < D; ++r) {
    for (int c = 0; c < r; ++c)
#pragma omp simd
      for (int l = 0; l < LANES; ++l) {
        double sum = m.e[element(c, r)][l];
        for (int k = 0; k < c; ++k) sum -= root.e[element(r, k)][l] * root.e[element(c, k)][l];
        root.e[element(r, c)][l] = sum / root.e[element(c, c)][l];
      }
#pragma omp simd
    for (int l = 0; l < LANES; ++l) {
      double diagonal = m.e[element(r, r)][l];
      for (int k = 0; k < r; ++k) diagonal -= root.e[element(r, k)][l] * root.e[element(r, k)][l];
      const bool good =
          diagonal > 0.0 && std::fabs(diagonal) <= std::numeric_limits<double>::max();
      ok[l] = good ? ok[l] : 0;
      root.e[element(r, r)][l] = std::sqrt(good ? diagonal : 1.0);
    }
  }
}

// the same for one matrix: false where m is not positive definite (or not finite)
inline bool cholesky_factor(const Mat3 &m, int dimension, Mat3 &root)
{
  LaneMatrices lanes, roots;
  for (int l = 0; l < LANES; ++l) lanes.set(l, l == 0 ? m : Mat3::Identity());
  LaneFlag ok[LANES];
  if (dimension == 3)
    cholesky_lanes<3>(lanes, roots, ok);
  else
    cholesky_lanes<2>(lanes, roots, ok);
  root = roots.get(0);
  return ok[0] != 0;
}

// The tensor noise matrices M' = (A + s B)(A + s B)^T + s^2 W of count (<= LANES) particles from
// square roots A A^T = c of their conformations (any root: B is isotropic, so (A Q + s B) has
// the law of (A + s B) Q for orthogonal Q), in the basis that A is given in, lane-minor as the
// conformation step's matrices; in 2D out_of_plane[l] is M'(2, 2), the inert axis. From tags,
// Np and tau. Every lane is formed (the idle ones from tag 0 and the first particle's polymer)
// and the lanes never mix.
template <int D>
inline void tensor_noise_lanes(std::uint64_t seed, std::uint64_t step, int count,
                               const std::uint64_t *tag, const LaneMatrices &root,
                               const double *out_of_plane, const PolymerParams *const *polymer,
                               double dt, LaneMatrices &out, bool allow_simd = true)
{
  // normals per particle: B (D^2), L below the diagonal, one per chi-squared attempt
  constexpr int BELOW = D * D, ATTEMPT = BELOW + D * (D - 1) / 2, WANTED = ATTEMPT + D;
  // (a lane that still needs normals takes at most 16 more per call: room for 14 + 16)
  constexpr int ROOM = WANTED + 2 * CONFORMATION_WORDS;
  std::uint32_t tag_lo[LANES] = {}, tag_hi[LANES] = {};
  for (int l = 0; l < count; ++l) {
    tag_lo[l] = static_cast<std::uint32_t>(tag[l]);
    tag_hi[l] = static_cast<std::uint32_t>(tag[l] >> 32);
  }
  alignas(64) double normal[ROOM][LANES];
  int have[LANES] = {};
  // the chi-squared attempts' uniforms: words 0 .. 2 of call 0
  alignas(64) double uniform[3][LANES];
  std::uint32_t words[CONFORMATION_WORDS][LANES];
  for (int call = 0;; ++call) {
    conformation_words(static_cast<std::uint32_t>(seed), step, tag_lo, tag_hi, call, words,
                       allow_simd);
    // call 0 keeps its first block for the uniforms; the polar method takes word pairs
    const int first = call == 0 ? 4 : 0;
    if (call == 0)
      for (int a = 0; a < 3; ++a)
        for (int l = 0; l < LANES; ++l) uniform[a][l] = unit_of_word(words[a][l]);
    // the points (u, v) of words 2p, 2p + 1, lane by lane in one flat loop that vectorises
    constexpr int POINTS = CONFORMATION_WORDS / 2, FLAT = POINTS * LANES;
    std::uint32_t word_u[FLAT], word_v[FLAT];
    for (int p = 0; p < POINTS; ++p)
      for (int l = 0; l < LANES; ++l) {
        word_u[p * LANES + l] = words[2 * p][l];
        word_v[p * LANES + l] = words[2 * p + 1][l];
      }
    double nu[FLAT], nv[FLAT];
    int inside[FLAT];
#pragma omp simd
    for (int q = first / 2 * LANES; q < FLAT; ++q) {
      const double u = signed_unit_of_word(word_u[q]);
      const double v = signed_unit_of_word(word_v[q]);
      const double s = u * u + v * v;
      inside[q] = s < 1.0 ? 2 : 0;
      const double t = s < 1.0 ? s : 0.5;    // any value in (0, 1): the point is dropped
      const double scale = std::sqrt(-2.0 * log_of_fraction(t) / t);
      nu[q] = u * scale;
      nv[q] = v * scale;
    }
    // each lane keeps its accepted points in order: written always, counted where inside (no
    // branch on the 21% of points outside the disc); a lane that has enough takes no more
    bool done = true;
    for (int l = 0; l < LANES; ++l) {
      if (have[l] >= WANTED) continue;
      for (int p = first / 2; p < POINTS; ++p) {
        normal[have[l]][l] = nu[p * LANES + l];
        normal[have[l] + 1][l] = nv[p * LANES + l];
        have[l] += inside[p * LANES + l];
      }
      done = done && (have[l] >= WANTED || l >= count);
    }
    // 2^8 blocks per step; the chance of needing more than the first 64 is below 1e-300
    if (done || call == 63) break;
  }
  for (int l = 0; l < count; ++l) {    // (never in practice: the rest one particle at a time)
    if (have[l] >= WANTED) continue;
    CounterRandom more(seed, NoiseStream::CONFORMATION, step, tag[l], 4);
    while (have[l] < WANTED) normal[have[l]++][l] = more.gaussian();
  }
  double s[LANES], n[LANES];
  for (int l = 0; l < LANES; ++l) {
    const PolymerParams &p = *polymer[l < count ? l : 0];
    s[l] = std::sqrt(dt / (p.tau * p.n_polymers));
    n[l] = p.n_polymers - D;
  }
  // Bartlett's factor L of Wishart_D(n, 1): L_aa^2 ~ chi^2(n - a) = 2 Gamma((n - a)/2) by
  // Marsaglia and Tsang from the attempt's normal and uniform (its squeeze in the lanes, the
  // logarithmic test and the rejections one lane at a time), L_ab ~ N(0, 1) below the diagonal
  alignas(64) double diagonal[D][LANES];
  for (int r = 0; r < D; ++r) {
    LaneFlag accepted[LANES], log_test[LANES];
    double gamma[LANES], dd_of[LANES], v_of[LANES];
#pragma omp simd
    for (int l = 0; l < LANES; ++l) {
      const double shape = 0.5 * (n[l] - r);
      const bool regular = shape >= 1.0;
      const double dd = regular ? shape - 1.0 / 3.0 : 1.0, cc = 1.0 / std::sqrt(9.0 * dd);
      const double x = normal[ATTEMPT + r][l], t = 1.0 + cc * x, u = uniform[r][l];
      const double v = t * t * t, x2 = x * x;
      const bool squeeze = u < 1.0 - 0.0331 * x2 * x2;
      accepted[l] = regular && t > 0.0 && squeeze;
      log_test[l] = regular && t > 0.0 && !squeeze;
      gamma[l] = dd * v;
      dd_of[l] = dd;
      v_of[l] = v;
    }
    for (int l = 0; l < count; ++l) {
      if (!(n[l] > D - 1.0)) continue;    // the singular Wishart, below
      if (log_test[l]) {
        const double x = normal[ATTEMPT + r][l], x2 = x * x, dd = dd_of[l], v = v_of[l];
        accepted[l] = std::log(uniform[r][l]) < 0.5 * x2 + dd - dd * v + dd * std::log(v);
      }
      if (!accepted[l]) {
        CounterRandom retry(seed, NoiseStream::CONFORMATION, step, tag[l], 1 + r);
        gamma[l] = retry.gamma(0.5 * (n[l] - r));
      }
    }
#pragma omp simd
    for (int l = 0; l < LANES; ++l) diagonal[r][l] = std::sqrt(2.0 * std::fabs(gamma[l]));
  }
  // M' = (A + s B)(A + s B)^T + s^2 L L^T over the DxD block; L_rk below the diagonal is
  // normal BELOW + r (r - 1)/2 + k (zero above: the sums over k < D add exact zeros)
  LaneMatrices a, lower;
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c)
      for (int l = 0; l < LANES; ++l) {
        a.e[element(r, c)][l] = root.e[element(r, c)][l] + s[l] * normal[r * D + c][l];
        lower.e[element(r, c)][l] =
            c < r ? normal[BELOW + r * (r - 1) / 2 + c][l] : (c == r ? diagonal[r][l] : 0.0);
      }
  for (int r = 0; r < 3; ++r)
    for (int c = r; c < 3; ++c) {
      const int rc = element(r, c), cr = element(c, r);
      if (r >= D || c >= D) {
        for (int l = 0; l < LANES; ++l) {
          out.e[rc][l] = r == c ? out_of_plane[l] : 0.0;
          out.e[cr][l] = out.e[rc][l];
        }
        continue;
      }
#pragma omp simd
      for (int l = 0; l < LANES; ++l) {
        double product = 0.0, wishart = 0.0;
        for (int k = 0; k < D; ++k) {
          product += a.e[element(r, k)][l] * a.e[element(c, k)][l];
          wishart += lower.e[element(r, k)][l] * lower.e[element(c, k)][l];
        }
        out.e[rc][l] = product + s[l] * s[l] * wishart;
      }
      for (int l = 0; l < LANES; ++l) out.e[cr][l] = out.e[rc][l];
    }
  // the singular Wishart of an integer n <= D - 1: one particle at a time
  for (int l = 0; l < count; ++l) {
    if (n[l] > D - 1.0) continue;
    CounterRandom retry(seed, NoiseStream::CONFORMATION, step, tag[l], 1);
    const Mat3 w = wishart_identity(D, n[l], retry);
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) {
        double product = 0.0;
        for (int k = 0; k < D; ++k) product += a.e[element(r, k)][l] * a.e[element(c, k)][l];
        out.e[element(r, c)][l] = product + s[l] * s[l] * w(r, c);
      }
  }
}

// the same from roots and results as 3x3 matrices (count of them)
inline void tensor_noise_matrices(std::uint64_t seed, std::uint64_t step, int count,
                                  const std::uint64_t *tag, const Mat3 *root,
                                  const double *out_of_plane, const PolymerParams *const *polymer,
                                  double dt, int dimension, Mat3 *out, bool allow_simd = true)
{
  LaneMatrices roots, noisy;
  double inert[LANES];
  for (int l = 0; l < LANES; ++l) {
    roots.set(l, l < count ? root[l] : Mat3::Identity());
    inert[l] = l < count ? out_of_plane[l] : 1.0;
  }
  if (dimension == 3)
    tensor_noise_lanes<3>(seed, step, count, tag, roots, inert, polymer, dt, noisy, allow_simd);
  else
    tensor_noise_lanes<2>(seed, step, count, tag, roots, inert, polymer, dt, noisy, allow_simd);
  for (int l = 0; l < count; ++l) out[l] = noisy.get(l);
}

// the same from the eigenvalues, in the eigenbasis (A = diag(lambda)^(1/2))
inline void tensor_noise_matrices(std::uint64_t seed, std::uint64_t step, int count,
                                  const std::uint64_t *tag, const double *const *lambda,
                                  const PolymerParams *const *polymer, double dt, int dimension,
                                  Mat3 *out, bool allow_simd = true)
{
  Mat3 root[LANES];
  double out_of_plane[LANES];
  for (int l = 0; l < count; ++l) {
    root[l] = eigenvalue_root(lambda[l], dimension);
    out_of_plane[l] = lambda[l][2];
  }
  tensor_noise_matrices(seed, step, count, tag, root, out_of_plane, polymer, dt, dimension, out,
                        allow_simd);
}

// noise tensor in fix sdpd/ve: the explicit half step (dt/2, sdpd_ve_conformation.h) and the
// Wishart sub-step (dt) of up to LANES particles with one rediagonalisation. The half step's M,
// in the old eigenbasis, is c after it; its Cholesky factor is a square root of c, which is all
// the noise needs (B is isotropic, so any root gives the same law), and the rediagonalisation of
// the noisy M' gives the new eigen-pairs. A lane whose M is not positive definite (a discrete
// step left the cone) is rediagonalised and repaired first (half_step_status[l]), then takes the
// noise from its eigenvalues. status[l]: the final rediagonalisation, then FENE-P overextension.
template <int D>
inline void explicit_half_step_with_tensor_noise(std::uint64_t seed, std::uint64_t step, int lanes,
                                                 const std::uint64_t *tag, double *const *lambda,
                                                 double *const *evec, const double *const *kappa,
                                                 const PolymerParams *const *polymer, double dt,
                                                 double source, StepStatus *half_step_status,
                                                 StepStatus *status)
{
  LaneMatrices m, root, noisy;
  step_matrices(false, lanes, lambda, evec, kappa, polymer, 0.5 * dt, D, source, m);
  LaneFlag ok[LANES];
  cholesky_lanes<D>(m, root, ok);
  double out_of_plane[LANES];
  for (int l = 0; l < LANES; ++l) out_of_plane[l] = m.e[diagonal_element(2)][l];
  for (int l = 0; l < lanes; ++l) {
    half_step_status[l] = StepStatus::OK;
    if (ok[l]) continue;
    half_step_status[l] = rediagonalise(m.get(l), D, lambda[l], evec[l]);
    root.set(l, eigenvalue_root(lambda[l], D));
    out_of_plane[l] = lambda[l][2];
  }
  tensor_noise_lanes<D>(seed, step, lanes, tag, root, out_of_plane, polymer, dt, noisy);
  rediagonalise(noisy, lanes, D, lambda, evec, status);
  for (int l = 0; l < lanes; ++l)
    status[l] = check_extension(lambda[l], *polymer[l], D, status[l]);
}

inline void explicit_half_step_with_tensor_noise(std::uint64_t seed, std::uint64_t step, int lanes,
                                                 const std::uint64_t *tag, double *const *lambda,
                                                 double *const *evec, const double *const *kappa,
                                                 const PolymerParams *const *polymer, double dt,
                                                 int dimension, double source,
                                                 StepStatus *half_step_status, StepStatus *status)
{
  if (dimension == 3)
    explicit_half_step_with_tensor_noise<3>(seed, step, lanes, tag, lambda, evec, kappa, polymer,
                                            dt, source, half_step_status, status);
  else
    explicit_half_step_with_tensor_noise<2>(seed, step, lanes, tag, lambda, evec, kappa, polymer,
                                            dt, source, half_step_status, status);
}

}    // namespace SDPDVE

#endif
