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

// The tensor model's noise sub-step (Howto_sdpd_ve §5.6) as fix sdpd/ve draws it: the formula
// noncentral_wishart (sdpd_ve_conformation_noise.h),
//   M = (A + s B)(A + s B)^T + s^2 L L^T,  A A^T = c,
// B a DxD matrix of standard normals, L Bartlett's factor of Wishart_D(Np - D, 1), with its
// one-particle reference tensor_noise_particle and the LANES-particle version tensor_noise_lanes,
// which is layout over the same scalar pieces and gives each lane the reference's matrix:
//  - the words come from Philox4x32-10 under the key (seed, stream 3) with the counter
//    (tag mod 2^32, tag div 2^32, step mod 2^32, 2^8 (step div 2^32) + block), blocks 0, 1, ...
//    of each particle; the lanes take eight lanes (four particles, two blocks) per AVX2
//    instruction, the same words without AVX2 (sdpd_ve_noise_simd.h). A pure function of
//    (seed, step, tag): the result does not depend on ranks, sorting or restarts.
//  - the normals by Marsaglia's polar method on pairs of 32-bit words (polar_normals), with a
//    logarithm that the compiler vectorises (log_of_fraction, within 2 ulp of std::log);
//  - the chi-squared variates chi^2(n - a) = 2 Gamma((n - a)/2) by one attempt of Marsaglia and
//    Tsang's rejection with the words of block 0 as its uniforms. A rejected draw (4.8% of them
//    at shape 1, 1.4% at 2.5, 0.3% at 10), a shape below 1 or the singular Wishart of an integer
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

// How many normals a particle takes: B (D^2) first, then L below the diagonal, then one per
// chi-squared attempt
template <int D> struct TensorNoiseNormals {
  static constexpr int BELOW = D * D, ATTEMPT = BELOW + D * (D - 1) / 2, WANTED = ATTEMPT + D;
  // the lanes' buffer: a lane that still needs normals takes at most 16 more per call
  static constexpr int ROOM = WANTED + 2 * CONFORMATION_WORDS;
};

// Marsaglia's polar method on the point (u, v) of two words: two normals and 2 where the point
// is inside the unit disc, 0 (and finite values, to be dropped) where it is not
inline int polar_normals(std::uint32_t word_u, std::uint32_t word_v, double &normal_u,
                         double &normal_v)
{
  const double u = signed_unit_of_word(word_u), v = signed_unit_of_word(word_v);
  const double s = u * u + v * v;
  const double t = s < 1.0 ? s : 0.5;    // any value in (0, 1): the point is dropped
  const double scale = std::sqrt(-2.0 * log_of_fraction(t) / t);
  normal_u = u * scale;
  normal_v = v * scale;
  return s < 1.0 ? 2 : 0;
}

// The attempts of Marsaglia and Tsang's rejection: gamma_proposal and its tests (sdpd_ve_noise.h).

// The Gamma((n - a)/2) of Bartlett's L_aa where the attempt fails (or the shape is below 1): an
// independent draw by CounterRandom (seed, stream 3, step, tag, 1 + a), still a pure function
// of the particle, so that the sample stays exact
inline double gamma_retry(std::uint64_t seed, std::uint64_t step, std::uint64_t tag, int a,
                          double shape)
{
  CounterRandom retry(seed, NoiseStream::CONFORMATION, step, tag, 1 + a);
  return retry.gamma(shape);
}

// Bartlett's L_aa = chi^2(n - a)^(1/2) = (2 Gamma((n - a)/2))^(1/2) from the attempt's normal x
// and uniform u (|.|: the lanes also take it of idle lanes' rejected proposals)
inline double bartlett_diagonal(double gamma)
{
  return std::sqrt(2.0 * std::fabs(gamma));
}
inline double bartlett_diagonal(std::uint64_t seed, std::uint64_t step, std::uint64_t tag, int a,
                                double n, double x, double u)
{
  const double shape = 0.5 * (n - a);
  const GammaProposal g = gamma_proposal(shape, x);
  const bool accepted = g.regular && g.positive && (gamma_squeeze(x, u) || gamma_log_test(g, x, u));
  return bartlett_diagonal(accepted ? g.d * g.v : gamma_retry(seed, step, tag, a, shape));
}

// One particle's normals (TensorNoiseNormals order) and the attempts' three uniforms: block 0's
// words 0 .. 2 are the uniforms, the point pairs (words 0, 1) and (2, 3) of blocks 1, 2, ...
// the normals, in order; past block 255 (probability below 1e-300) CounterRandom (..., 4)
inline void particle_normals(std::uint64_t seed, std::uint64_t step, std::uint64_t tag, int wanted,
                             double *normal, double *uniform)
{
  const std::uint32_t stream = static_cast<std::uint32_t>(NoiseStream::CONFORMATION);
  const std::uint32_t step_hi = static_cast<std::uint32_t>(step >> 32) << 8;
  int have = 0;
  for (std::uint32_t block = 0; block < 256 && have < wanted; ++block) {
    const PhiloxWords r =
        philox4x32_10(static_cast<std::uint32_t>(tag), static_cast<std::uint32_t>(tag >> 32),
                      static_cast<std::uint32_t>(step), step_hi | block,
                      static_cast<std::uint32_t>(seed), stream);
    for (int w = 0; w < 3 && block == 0; ++w) uniform[w] = unit_of_word(r.w[w]);
    for (int p = 0; p < 2 && block > 0 && have < wanted; ++p) {
      double pair[2];
      if (!polar_normals(r.w[2 * p], r.w[2 * p + 1], pair[0], pair[1])) continue;
      for (int k = 0; k < 2 && have < wanted; ++k) normal[have++] = pair[k];
    }
  }
  CounterRandom more(seed, NoiseStream::CONFORMATION, step, tag, 4);
  while (have < wanted) normal[have++] = more.gaussian();
}

// The one-particle reference of the tensor noise sub-step: M' of noncentral_wishart from a
// square root A of c (its DxD block; in 2D M'(2, 2) = out_of_plane) and W by Bartlett's
// decomposition from the particle's normals, or, for an integer n = Np - D <= D - 1, the
// singular_wishart of CounterRandom (..., 1). tensor_noise_lanes gives each lane bit for bit
// this matrix.
template <int D>
inline Mat3 tensor_noise_particle(std::uint64_t seed, std::uint64_t step, std::uint64_t tag,
                                  const Mat3 &root, double out_of_plane, const PolymerParams &p,
                                  double dt)
{
  using N = TensorNoiseNormals<D>;
  double normal[N::WANTED], uniform[3];
  particle_normals(seed, step, tag, N::WANTED, normal, uniform);
  const double s = conformation_noise_scale(dt, p), n = p.n_polymers - D;
  double a[D][D], b[D][D], lower[D][D] = {}, w[D][D], m[D][D];
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) {
      a[r][c] = root(r, c);
      b[r][c] = normal[r * D + c];
    }
  if (n > D - 1.0) {
    for (int r = 0; r < D; ++r) {
      for (int c = 0; c < r; ++c) lower[r][c] = normal[N::BELOW + r * (r - 1) / 2 + c];
      lower[r][r] = bartlett_diagonal(seed, step, tag, r, n, normal[N::ATTEMPT + r], uniform[r]);
    }
    bartlett_product<D>(lower, w);
  } else {
    CounterRandom retry(seed, NoiseStream::CONFORMATION, step, tag, 1);
    const Mat3 singular = singular_wishart(D, static_cast<int>(n), retry);
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) w[r][c] = singular(r, c);
  }
  noncentral_wishart<D>(a, s, b, w, m);
  Mat3 out = Mat3::Zero();
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) out(r, c) = m[r][c];
  if (D == 2) out(2, 2) = out_of_plane;
  return out;
}

// The lanes' normals and uniforms, normal[k][l] and uniform[a][l] as particle_normals gives
// them: LANES particles' words at once (conformation_words), the polar method in one flat loop
// that vectorises, each lane keeping its accepted points in order (written always, counted
// where inside: no branch on the 21% of points outside the disc). A lane that has enough takes
// no more calls.
template <int D>
inline void conformation_normals_lanes(std::uint64_t seed, std::uint64_t step, int count,
                                       const std::uint64_t *tag, bool allow_simd,
                                       double (*normal)[LANES], double (*uniform)[LANES])
{
  constexpr int WANTED = TensorNoiseNormals<D>::WANTED;
  constexpr int POINTS = CONFORMATION_WORDS / 2, FLAT = POINTS * LANES;
  std::uint32_t tag_lo[LANES] = {}, tag_hi[LANES] = {};
  for (int l = 0; l < count; ++l) {
    tag_lo[l] = static_cast<std::uint32_t>(tag[l]);
    tag_hi[l] = static_cast<std::uint32_t>(tag[l] >> 32);
  }
  int have[LANES] = {};
  std::uint32_t words[CONFORMATION_WORDS][LANES];
  for (int call = 0; call < 64; ++call) {    // blocks 0 .. 255, as particle_normals
    conformation_words(static_cast<std::uint32_t>(seed), step, tag_lo, tag_hi, call, words,
                       allow_simd);
    const int first = call == 0 ? 2 : 0;    // call 0's first block holds the uniforms
    for (int a = 0; a < 3 && call == 0; ++a)
      for (int l = 0; l < LANES; ++l) uniform[a][l] = unit_of_word(words[a][l]);
    std::uint32_t word_u[FLAT], word_v[FLAT];
    for (int p = 0; p < POINTS; ++p)
      for (int l = 0; l < LANES; ++l) {
        word_u[p * LANES + l] = words[2 * p][l];
        word_v[p * LANES + l] = words[2 * p + 1][l];
      }
    double nu[FLAT], nv[FLAT];
    int inside[FLAT];
#pragma omp simd
    for (int q = first * LANES; q < FLAT; ++q)
      inside[q] = polar_normals(word_u[q], word_v[q], nu[q], nv[q]);
    bool done = true;
    for (int l = 0; l < LANES; ++l) {
      if (have[l] >= WANTED) continue;
      for (int p = first; p < POINTS; ++p) {
        normal[have[l]][l] = nu[p * LANES + l];
        normal[have[l] + 1][l] = nv[p * LANES + l];
        have[l] += inside[p * LANES + l];
      }
      done = done && (have[l] >= WANTED || l >= count);
    }
    if (done) break;
  }
  for (int l = 0; l < count; ++l) {
    if (have[l] >= WANTED) continue;
    CounterRandom more(seed, NoiseStream::CONFORMATION, step, tag[l], 4);
    while (have[l] < WANTED) normal[have[l]++][l] = more.gaussian();
  }
}

// Bartlett's diagonal L_aa of every lane, as bartlett_diagonal: the proposals and squeezes in
// the lanes, the logarithmic tests and the retries one lane at a time. Lanes with the singular
// Wishart (n <= D - 1) are skipped (their values are not used).
template <int D>
inline void bartlett_diagonal_lanes(std::uint64_t seed, std::uint64_t step, int count,
                                    const std::uint64_t *tag, const double *n,
                                    const double (*attempt_normal)[LANES],
                                    const double (*uniform)[LANES], double (*diagonal)[LANES])
{
  for (int r = 0; r < D; ++r) {
    LaneFlag accepted[LANES], log_test[LANES];
    double gamma[LANES], d_of[LANES], v_of[LANES];
#pragma omp simd
    for (int l = 0; l < LANES; ++l) {
      const GammaProposal g = gamma_proposal(0.5 * (n[l] - r), attempt_normal[r][l]);
      const bool squeeze = gamma_squeeze(attempt_normal[r][l], uniform[r][l]);
      accepted[l] = g.regular && g.positive && squeeze;
      log_test[l] = g.regular && g.positive && !squeeze;
      gamma[l] = g.d * g.v;
      d_of[l] = g.d;
      v_of[l] = g.v;
    }
    for (int l = 0; l < count; ++l) {
      if (!(n[l] > D - 1.0)) continue;
      if (log_test[l])
        accepted[l] =
            gamma_log_test({d_of[l], v_of[l], true, true}, attempt_normal[r][l], uniform[r][l]);
      if (!accepted[l]) gamma[l] = gamma_retry(seed, step, tag[l], r, 0.5 * (n[l] - r));
    }
#pragma omp simd
    for (int l = 0; l < LANES; ++l) diagonal[r][l] = bartlett_diagonal(gamma[l]);
  }
}

// M' of noncentral_wishart in every lane, W from Bartlett's factor (the normals below the
// diagonal and the diagonal from bartlett_diagonal_lanes); in 2D the out-of-plane entry
template <int D>
inline void wishart_lanes(const LaneMatrices &root, const double *s, const double (*normal)[LANES],
                          const double (*diagonal)[LANES], const double *out_of_plane,
                          LaneMatrices &out)
{
  using N = TensorNoiseNormals<D>;
  for (int k = 0; k < MATRIX_ELEMENTS; ++k)
    for (int l = 0; l < LANES; ++l) out.e[k][l] = k == diagonal_element(2) ? out_of_plane[l] : 0.0;
#pragma omp simd
  for (int l = 0; l < LANES; ++l) {
    double a[D][D], b[D][D], lower[D][D], w[D][D], m[D][D];
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) {
        a[r][c] = root.e[element(r, c)][l];
        b[r][c] = normal[r * D + c][l];
        lower[r][c] = c < r ? normal[N::BELOW + r * (r - 1) / 2 + c][l]
                            : (c == r ? diagonal[r][l] : 0.0);
      }
    bartlett_product<D>(lower, w);
    noncentral_wishart<D>(a, s[l], b, w, m);
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) out.e[element(r, c)][l] = m[r][c];
  }
}

// The tensor noise matrices M' of count (<= LANES) particles, lane-minor as the conformation
// step's matrices, from square roots A A^T = c of their conformations (any root: B is
// isotropic, so (A Q + s B) has the law of (A + s B) Q for orthogonal Q), in the basis that A
// is given in; in 2D out_of_plane[l] is M'(2, 2), the inert axis. From tags, Np and tau. Lane l
// is tensor_noise_particle of particle l; every lane is formed (the idle ones from tag 0 and the
// first particle's polymer) and the lanes never mix.
template <int D>
inline void tensor_noise_lanes(std::uint64_t seed, std::uint64_t step, int count,
                               const std::uint64_t *tag, const LaneMatrices &root,
                               const double *out_of_plane, const PolymerParams *const *polymer,
                               double dt, LaneMatrices &out, bool allow_simd = true)
{
  using N = TensorNoiseNormals<D>;
  alignas(64) double normal[N::ROOM][LANES], uniform[3][LANES], diagonal[D][LANES];
  conformation_normals_lanes<D>(seed, step, count, tag, allow_simd, normal, uniform);
  double s[LANES], n[LANES];
  for (int l = 0; l < LANES; ++l) {
    const PolymerParams &p = *polymer[l < count ? l : 0];
    s[l] = conformation_noise_scale(dt, p);
    n[l] = p.n_polymers - D;
  }
  bartlett_diagonal_lanes<D>(seed, step, count, tag, n, normal + N::ATTEMPT, uniform, diagonal);
  wishart_lanes<D>(root, s, normal, diagonal, out_of_plane, out);
  // the singular Wishart of an integer n <= D - 1: one particle at a time
  for (int l = 0; l < count; ++l) {
    if (n[l] > D - 1.0) continue;
    CounterRandom retry(seed, NoiseStream::CONFORMATION, step, tag[l], 1);
    const Mat3 singular = singular_wishart(D, static_cast<int>(n[l]), retry);
    double a[D][D], b[D][D], w[D][D], m[D][D];
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) {
        a[r][c] = root.e[element(r, c)][l];
        b[r][c] = normal[r * D + c][l];
        w[r][c] = singular(r, c);
      }
    noncentral_wishart<D>(a, s[l], b, w, m);
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) out.e[element(r, c)][l] = m[r][c];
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
  for (int l = 0; l < lanes; ++l) status[l] = check_extension(lambda[l], *polymer[l], D, status[l]);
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
