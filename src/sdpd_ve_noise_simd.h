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

// The pair momentum noise over rows of pairs (sdpd_ve_noise.h): Philox4x32-10 of eight pairs per
// AVX2 instruction or sixteen per AVX-512F one (two groups interleaved), and pair_uniform_rows,
// which takes the widest the CPU has. Every path is bit-identical to the scalar reference
// pair_uniforms of sdpd_ve_noise.h (test_noise checks). The x86 intrinsics are kept here, out of
// the header that every file includes; only the row noise (pair_sdpd_ve_rows.cpp), the
// conformation noise lanes and their tests include this one.

#ifndef SDPD_VE_NOISE_SIMD_H
#define SDPD_VE_NOISE_SIMD_H

#include "sdpd_ve_noise.h"

#include <cstdint>

#include "sdpd_ve_simd.h"

namespace SDPDVE {

#ifdef SDPD_VE_X86_INTRINSICS
// Eight pairs at once: 32-bit lanes, _mm256_mul_epu32 multiplies the even lanes, and the odd
// lanes after a shift; the high and low words are blended back into lane order. N independent
// states (words c[4s] .. c[4s + 3]) go round by round together: one state's ten rounds are a chain
// of multiply latencies, and two (the pair's two blocks) keep the multiplier busy.
template <int N>
__attribute__((target("avx2"))) inline void philox4x32_10_avx2(__m256i *c, std::uint32_t k0,
                                                               std::uint32_t k1)
{
  const __m256i m0 = _mm256_set1_epi64x(0xD2511F53u), m1 = _mm256_set1_epi64x(0xCD9E8D57u);
  for (int round = 0; round < 10; ++round) {
    const __m256i key0 = _mm256_set1_epi32(static_cast<int>(k0));
    const __m256i key1 = _mm256_set1_epi32(static_cast<int>(k1));
    for (int s = 0; s < N; ++s) {
      __m256i *w = c + 4 * s;
      const __m256i even0 = _mm256_mul_epu32(w[0], m0);
      const __m256i odd0 = _mm256_mul_epu32(_mm256_srli_epi64(w[0], 32), m0);
      const __m256i even1 = _mm256_mul_epu32(w[2], m1);
      const __m256i odd1 = _mm256_mul_epu32(_mm256_srli_epi64(w[2], 32), m1);
      const __m256i hi0 = _mm256_blend_epi32(_mm256_srli_epi64(even0, 32), odd0, 0xAA);
      const __m256i lo0 = _mm256_blend_epi32(even0, _mm256_slli_epi64(odd0, 32), 0xAA);
      const __m256i hi1 = _mm256_blend_epi32(_mm256_srli_epi64(even1, 32), odd1, 0xAA);
      const __m256i lo1 = _mm256_blend_epi32(even1, _mm256_slli_epi64(odd1, 32), 0xAA);
      w[0] = _mm256_xor_si256(_mm256_xor_si256(hi1, w[1]), key0);
      w[2] = _mm256_xor_si256(_mm256_xor_si256(hi0, w[3]), key1);
      w[1] = lo1;
      w[3] = lo0;
    }
    k0 += 0x9E3779B9u;
    k1 += 0xBB67AE85u;
  }
}

// the halves of eight words as uniforms (unit_uniform_of_half): low halves to low[0 .. 8), high
// halves to high[0 .. 8)
__attribute__((target("avx2"))) inline void unit_halves_avx2(__m256i words, double *low,
                                                             double *high)
{
  const __m256i mask = _mm256_set1_epi32(0xFFFF), offset = _mm256_set1_epi32(32768);
  const __m256d scale = _mm256_set1_pd(1.7320508075688772935 * 0x1.0p-15);
  const __m256d half = _mm256_set1_pd(0.5);
  const __m256i halves[2] = {_mm256_sub_epi32(_mm256_and_si256(words, mask), offset),
                             _mm256_sub_epi32(_mm256_srli_epi32(words, 16), offset)};
  double *out[2] = {low, high};
  for (int h = 0; h < 2; ++h) {
    const __m256d a = _mm256_cvtepi32_pd(_mm256_castsi256_si128(halves[h]));
    const __m256d b = _mm256_cvtepi32_pd(_mm256_extracti128_si256(halves[h], 1));
    _mm256_storeu_pd(out[h], _mm256_mul_pd(_mm256_add_pd(a, half), scale));
    _mm256_storeu_pd(out[h] + 4, _mm256_mul_pd(_mm256_add_pd(b, half), scale));
  }
}

// the eight numbers of 8 N pairs (lo, hi; pairs 8 s .. 8 s + 7 in state s, whose rounds go
// together), number c of pair k to out[c stride + k]
template <int N>
__attribute__((target("avx2"))) inline void
pair_uniforms_avx2(std::uint32_t seed, std::uint64_t timestep, const std::uint32_t *lo,
                   const std::uint32_t *hi, double *out, int stride)
{
  const std::uint32_t stream = static_cast<std::uint32_t>(NoiseStream::PAIR_MOMENTUM);
  const __m256i step_lo = _mm256_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(timestep)));
  const __m256i step_hi =
      _mm256_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(timestep >> 32) << 1));
  __m256i c[4 * N];
  for (int s = 0; s < N; ++s) {
    c[4 * s] = _mm256_loadu_si256(reinterpret_cast<const __m256i *>(lo + 8 * s));
    c[4 * s + 1] = _mm256_loadu_si256(reinterpret_cast<const __m256i *>(hi + 8 * s));
    c[4 * s + 2] = step_lo;
    c[4 * s + 3] = step_hi;
  }
  philox4x32_10_avx2<N>(c, seed, stream);
  for (int s = 0; s < N; ++s)
    for (int w = 0; w < 4; ++w)
      unit_halves_avx2(c[4 * s + w], out + 2 * w * stride + 8 * s,
                       out + (2 * w + 1) * stride + 8 * s);
}

// The tail of m < 2 W pairs of a row, W pairs per state, in padded lanes (a scalar Philox costs
// four times a lane): draw(lo, hi, out, stride, two_states) fills one or two states' worth of
// the padded copy, whose first m pairs go to out (number c of pair k at out[c stride + k])
template <int W, class Draw>
inline void padded_tail(const std::uint32_t *lo, const std::uint32_t *hi, int m, int stride,
                        double *out, Draw draw)
{
  alignas(64) std::uint32_t tail_lo[2 * W] = {}, tail_hi[2 * W] = {};
  alignas(64) double tail[8 * 2 * W];
  for (int l = 0; l < m; ++l) {
    tail_lo[l] = lo[l];
    tail_hi[l] = hi[l];
  }
  draw(tail_lo, tail_hi, tail, 2 * W, m > W);
  for (int c = 0; c < 8; ++c)
    for (int l = 0; l < m; ++l) out[c * stride + l] = tail[c * 2 * W + l];
}

__attribute__((target("avx2"))) inline void
pair_uniform_rows_avx2(std::uint32_t seed, std::uint64_t timestep, const std::uint32_t *lo,
                       const std::uint32_t *hi, int n, int stride, double *out)
{
  int k = 0;
  // four states in flight where the row has 32 pairs left
  for (; k + 32 <= n; k += 32)
    pair_uniforms_avx2<4>(seed, timestep, lo + k, hi + k, out + k, stride);
  for (; k + 16 <= n; k += 16)
    pair_uniforms_avx2<2>(seed, timestep, lo + k, hi + k, out + k, stride);
  if (k == n) return;
  padded_tail<8>(lo + k, hi + k, n - k, stride, out + k,
                 [&](const std::uint32_t *tail_lo, const std::uint32_t *tail_hi, double *tail,
                     int tail_stride, bool two_states) {
                   if (two_states)
                     pair_uniforms_avx2<2>(seed, timestep, tail_lo, tail_hi, tail, tail_stride);
                   else
                     pair_uniforms_avx2<1>(seed, timestep, tail_lo, tail_hi, tail, tail_stride);
                 });
}
// The same with AVX-512F: sixteen pairs per instruction, 32 per call (CPUs with full-width
// 512-bit units take a 16-lane instruction in the time of an 8-lane one; tools/benchmark/README.md).
// Bit-identical to the AVX2 and scalar paths.
template <int N>
__attribute__((target("avx512f"))) inline void philox4x32_10_avx512(__m512i *c, std::uint32_t k0,
                                                                    std::uint32_t k1)
{
  const __m512i m0 = _mm512_set1_epi64(0xD2511F53u), m1 = _mm512_set1_epi64(0xCD9E8D57u);
  constexpr __mmask16 odd = 0xAAAA;
  for (int round = 0; round < 10; ++round) {
    const __m512i key0 = _mm512_set1_epi32(static_cast<int>(k0));
    const __m512i key1 = _mm512_set1_epi32(static_cast<int>(k1));
    for (int s = 0; s < N; ++s) {
      __m512i *w = c + 4 * s;
      const __m512i even0 = _mm512_mul_epu32(w[0], m0);
      const __m512i odd0 = _mm512_mul_epu32(_mm512_srli_epi64(w[0], 32), m0);
      const __m512i even1 = _mm512_mul_epu32(w[2], m1);
      const __m512i odd1 = _mm512_mul_epu32(_mm512_srli_epi64(w[2], 32), m1);
      const __m512i hi0 = _mm512_mask_blend_epi32(odd, _mm512_srli_epi64(even0, 32), odd0);
      const __m512i lo0 = _mm512_mask_blend_epi32(odd, even0, _mm512_slli_epi64(odd0, 32));
      const __m512i hi1 = _mm512_mask_blend_epi32(odd, _mm512_srli_epi64(even1, 32), odd1);
      const __m512i lo1 = _mm512_mask_blend_epi32(odd, even1, _mm512_slli_epi64(odd1, 32));
      w[0] = _mm512_ternarylogic_epi32(hi1, w[1], key0, 0x96);    // hi1 ^ w1 ^ key0
      w[2] = _mm512_ternarylogic_epi32(hi0, w[3], key1, 0x96);
      w[1] = lo1;
      w[3] = lo0;
    }
    k0 += 0x9E3779B9u;
    k1 += 0xBB67AE85u;
  }
}

// unit_halves_avx2 for sixteen words
__attribute__((target("avx512f"))) inline void unit_halves_avx512(__m512i words, double *low,
                                                                  double *high)
{
  const __m512i mask = _mm512_set1_epi32(0xFFFF), offset = _mm512_set1_epi32(32768);
  const __m512d scale = _mm512_set1_pd(1.7320508075688772935 * 0x1.0p-15);
  const __m512d half = _mm512_set1_pd(0.5);
  const __m512i halves[2] = {_mm512_sub_epi32(_mm512_and_si512(words, mask), offset),
                             _mm512_sub_epi32(_mm512_srli_epi32(words, 16), offset)};
  double *out[2] = {low, high};
  for (int h = 0; h < 2; ++h) {
    const __m512d a = _mm512_cvtepi32_pd(_mm512_castsi512_si256(halves[h]));
    const __m512d b = _mm512_cvtepi32_pd(_mm512_extracti64x4_epi64(halves[h], 1));
    _mm512_storeu_pd(out[h], _mm512_mul_pd(_mm512_add_pd(a, half), scale));
    _mm512_storeu_pd(out[h] + 8, _mm512_mul_pd(_mm512_add_pd(b, half), scale));
  }
}

// pair_uniforms_avx2 for 16 N pairs (pairs 16 s .. 16 s + 15 in state s)
template <int N>
__attribute__((target("avx512f"))) inline void
pair_uniforms_avx512(std::uint32_t seed, std::uint64_t timestep, const std::uint32_t *lo,
                     const std::uint32_t *hi, double *out, int stride)
{
  const std::uint32_t stream = static_cast<std::uint32_t>(NoiseStream::PAIR_MOMENTUM);
  const __m512i step_lo = _mm512_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(timestep)));
  const __m512i step_hi =
      _mm512_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(timestep >> 32) << 1));
  __m512i c[4 * N];
  for (int s = 0; s < N; ++s) {
    c[4 * s] = _mm512_loadu_si512(lo + 16 * s);
    c[4 * s + 1] = _mm512_loadu_si512(hi + 16 * s);
    c[4 * s + 2] = step_lo;
    c[4 * s + 3] = step_hi;
  }
  philox4x32_10_avx512<N>(c, seed, stream);
  for (int s = 0; s < N; ++s)
    for (int w = 0; w < 4; ++w)
      unit_halves_avx512(c[4 * s + w], out + 2 * w * stride + 16 * s,
                         out + (2 * w + 1) * stride + 16 * s);
}

__attribute__((target("avx512f"))) inline void
pair_uniform_rows_avx512(std::uint32_t seed, std::uint64_t timestep, const std::uint32_t *lo,
                         const std::uint32_t *hi, int n, int stride, double *out)
{
  int k = 0;
  for (; k + 32 <= n; k += 32)
    pair_uniforms_avx512<2>(seed, timestep, lo + k, hi + k, out + k, stride);
  if (k == n) return;
  padded_tail<16>(lo + k, hi + k, n - k, stride, out + k,
                  [&](const std::uint32_t *tail_lo, const std::uint32_t *tail_hi, double *tail,
                      int tail_stride, bool two_states) {
                    if (two_states)
                      pair_uniforms_avx512<2>(seed, timestep, tail_lo, tail_hi, tail, tail_stride);
                    else
                      pair_uniforms_avx512<1>(seed, timestep, tail_lo, tail_hi, tail, tail_stride);
                  });
}

// The conformation noise's words (sdpd_ve_conformation_noise_lanes.h): blocks first .. first + 3
// of W particles' counters (tag_lo, tag_hi, step_lo, step_hi | block), word w of block
// first + j to out[4 j + w][particle]. Per four particles two states: lanes 0-3 hold the
// particles at one block, 4-7 at the next; the W / 2 states go round by round together.
template <int W>
__attribute__((target("avx2"))) inline void
conformation_words_avx2(std::uint32_t seed, std::uint32_t stream, std::uint32_t step_lo,
                        std::uint32_t step_hi, const std::uint32_t *tag_lo,
                        const std::uint32_t *tag_hi, int first, std::uint32_t (*out)[W])
{
  static_assert(W % 4 == 0, "four particles per state");
  constexpr int QUADS = W / 4;
  __m256i c[8 * QUADS];
  for (int q = 0; q < QUADS; ++q) {
    const __m128i lo = _mm_loadu_si128(reinterpret_cast<const __m128i *>(tag_lo + 4 * q));
    const __m128i hi = _mm_loadu_si128(reinterpret_cast<const __m128i *>(tag_hi + 4 * q));
    for (int s = 0; s < 2; ++s) {
      const std::uint32_t block = step_hi | static_cast<std::uint32_t>(first + 2 * s);
      __m256i *state = c + 4 * (2 * q + s);
      state[0] = _mm256_set_m128i(lo, lo);
      state[1] = _mm256_set_m128i(hi, hi);
      state[2] = _mm256_set1_epi32(static_cast<int>(step_lo));
      state[3] = _mm256_set_m128i(_mm_set1_epi32(static_cast<int>(block + 1)),
                                  _mm_set1_epi32(static_cast<int>(block)));
    }
  }
  philox4x32_10_avx2<2 * QUADS>(c, seed, stream);
  for (int q = 0; q < QUADS; ++q)
    for (int s = 0; s < 2; ++s)
      for (int w = 0; w < 4; ++w) {
        alignas(32) std::uint32_t lanes[8];
        _mm256_store_si256(reinterpret_cast<__m256i *>(lanes), c[4 * (2 * q + s) + w]);
        for (int l = 0; l < 4; ++l) {
          out[4 * (2 * s) + w][4 * q + l] = lanes[l];
          out[4 * (2 * s + 1) + w][4 * q + l] = lanes[4 + l];
        }
      }
}
#endif

// The eight numbers of n pairs given by their (min, max) tags: number c of pair k goes to
// out[c stride + k]. Uses AVX-512F or AVX2 where the CPU has it (allow_avx512 false: AVX2 at
// most); the result is the same either way.
inline void pair_uniform_rows(std::uint32_t seed, std::uint64_t timestep, const std::uint32_t *lo,
                              const std::uint32_t *hi, int n, int stride, double *out,
                              bool allow_simd = true, bool allow_avx512 = true)
{
#ifdef SDPD_VE_X86_INTRINSICS
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  if (avx512 && allow_simd && allow_avx512) {
    pair_uniform_rows_avx512(seed, timestep, lo, hi, n, stride, out);
    return;
  }
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2 && allow_simd) {
    pair_uniform_rows_avx2(seed, timestep, lo, hi, n, stride, out);
    return;
  }
#endif
  for (int k = 0; k < n; ++k) {
    double u[8];
    pair_uniforms(seed, timestep, lo[k], hi[k], u);
    for (int c = 0; c < 8; ++c) out[c * stride + k] = u[c];
  }
}

}    // namespace SDPDVE

#endif
