/* -*- c++ -*- ----------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

// Counter-based random numbers for the thermal noise (Howto_sdpd_ve §5.4).
//
// Every number is a pure function of (seed, stream, timestep, id1, id2, index): Random123's
// Philox4x64-10 is applied to the counter (timestep, id1, id2, block) under the key (seed, stream).
// A pair draws with id1 = min(tag_i, tag_j), id2 = max(tag_i, tag_j); a particle with
// id1 = tag, id2 = 0. Consequences: the pair i-j gets the same numbers on every rank that
// computes it (momentum is conserved with newton off), and a trajectory does not depend on the
// number of ranks, the neighbour order, atom sorting, or where a run was split by a restart.
// Streams keep the different noises of one pair or particle independent.
//
// The pair momentum noise, drawn for every pair and step, takes Philox4x32-10 instead (the last
// part of this file): the same construction in 32-bit words, which SIMD units multiply eight at a
// time, so that a row of pairs draws its numbers in one vector sweep.

#ifndef SDPD_VE_NOISE_H
#define SDPD_VE_NOISE_H

#include <Random123/philox.h>
#include <Random123/uniform.hpp>

#include <cmath>
#include <cstdint>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define SDPD_VE_PHILOX_X86_SIMD 1
#endif

namespace SDPDVE {

enum class NoiseStream : std::uint64_t {
  PAIR_MOMENTUM = 1,    // dW_ij of the momentum noise, then dV_ij of the heat noise
  CONFORMATION = 3      // per-particle conformation noise
};

class CounterRandom {
 public:
  CounterRandom(std::uint64_t seed, NoiseStream stream, std::uint64_t timestep, std::uint64_t id1,
                std::uint64_t id2) :
      key_{{seed, static_cast<std::uint64_t>(stream)}}, ctr_{{timestep, id1, id2, 0}}, next_(0),
      count_(0), uniform_buffered_(false)
  {
  }

  // a pair's generator: symmetric in the two tags
  static CounterRandom pair(std::uint64_t seed, NoiseStream stream, std::uint64_t timestep,
                            std::uint64_t tag_i, std::uint64_t tag_j)
  {
    return CounterRandom(seed, stream, timestep, tag_i < tag_j ? tag_i : tag_j,
                         tag_i < tag_j ? tag_j : tag_i);
  }

  // standard normal; on average pi per Philox block (polar method, refill below)
  double gaussian()
  {
    if (next_ == count_ || uniform_buffered_) refill();
    return buffer_[next_++];
  }

  // uniform in (0, 1]; one fresh block per call (the gamma sampler takes one per attempt)
  double uniform()
  {
    const r123::Philox4x64::ctr_type r = next_block();
    return r123::u01<double>(r[0]);
  }

  // zero mean, unit variance, uniform on [-sqrt 3, sqrt 3] with 32-bit resolution; eight per
  // block, no transcendental functions. Its first three moments are those of a normal, which is
  // all a weak first-order scheme needs (Groot and Warren's choice for DPD); exactly symmetric
  // about 0.
  double uniform_unit()
  {
    if (next_ == count_ || !uniform_buffered_) refill_uniform();
    return buffer_[next_++];
  }

  // Gamma(shape, 1) by Marsaglia and Tsang (2000); shape < 1 through Gamma(shape + 1) U^(1/shape).
  // The rejection loop only advances the block counter, so the result stays a pure function of
  // the key and counter.
  double gamma(double shape)
  {
    if (shape < 1.0) return gamma(shape + 1.0) * std::pow(uniform(), 1.0 / shape);
    const double d = shape - 1.0 / 3.0, c = 1.0 / std::sqrt(9.0 * d);
    for (;;) {
      const double x = gaussian();
      const double t = 1.0 + c * x;
      if (t <= 0.0) continue;
      const double v = t * t * t;
      const double u = uniform();
      const double x2 = x * x;
      if (u < 1.0 - 0.0331 * x2 * x2) return d * v;    // their squeeze: most accept here
      if (std::log(u) < 0.5 * x2 + d - d * v + d * std::log(v)) return d * v;
    }
  }

  // chi-squared with k (> 0, not necessarily integer) degrees of freedom
  double chi_squared(double k) { return 2.0 * gamma(0.5 * k); }

 private:
  r123::Philox4x64::key_type key_;
  r123::Philox4x64::ctr_type ctr_;
  double buffer_[8];
  int next_, count_;         // the next number of the buffer to hand out, and how many it holds
  bool uniform_buffered_;    // which kind the buffer holds: a switch of kind draws a fresh block

  r123::Philox4x64::ctr_type next_block()
  {
    const r123::Philox4x64::ctr_type r = r123::Philox4x64()(ctr_, key_);
    ctr_[3] += 1;
    return r;
  }
  // the eight 32-bit halves of a block as uniforms on [-sqrt 3, sqrt 3]
  static void unit_uniforms(const r123::Philox4x64::ctr_type &r, double *out)
  {
    constexpr double scale = 1.7320508075688772935 * 0x1.0p-31;    // 2 sqrt(3) / 2^32
    for (int k = 0; k < 4; ++k) {
      out[2 * k] = ((r[k] >> 32) + 0.5) * scale - 1.7320508075688772935;
      out[2 * k + 1] = ((r[k] & 0xffffffffu) + 0.5) * scale - 1.7320508075688772935;
    }
  }
  void refill_uniform()
  {
    unit_uniforms(next_block(), buffer_);
    next_ = 0;
    count_ = 8;
    uniform_buffered_ = true;
  }
  // Marsaglia's polar method: each half of a block is a point (u, v) uniform in [-1, 1]^2, kept
  // if inside the unit disc (probability pi/4), and gives the two independent normals
  // (u, v) sqrt(-2 ln s / s), s = u^2 + v^2: one logarithm and no sine or cosine per pair (the
  // Box-Muller transform's sincos is the dearer half). A block gives 4, 2 or 0 normals; with 0
  // the next block is drawn.
  void refill()
  {
    count_ = 0;
    while (count_ == 0) {
      const r123::Philox4x64::ctr_type r = next_block();
      for (int k = 0; k < 2; ++k) {
        const double u = r123::uneg11<double>(r[2 * k]), v = r123::uneg11<double>(r[2 * k + 1]);
        const double s = u * u + v * v;
        if (s < 1.0) {    // s > 0: uneg11 is never 0
          const double scale = std::sqrt(-2.0 * std::log(s) / s);
          buffer_[count_++] = u * scale;
          buffer_[count_++] = v * scale;
        }
      }
    }
    next_ = 0;
    uniform_buffered_ = false;
  }
};

// ---- the pair momentum noise: Philox4x32-10 over rows of pairs ---------------------------------
//
// A pair (tag_lo = min(tag_i, tag_j), tag_hi = max) at timestep n draws eight uniforms of zero mean
// and unit variance on (-sqrt 3, sqrt 3) with 32-bit resolution: the words of blocks b = 0, 1 of
// Random123's Philox4x32-10 with counter (tag_lo, tag_hi, n mod 2^32, 2 (n div 2^32) + b) and key
// (seed, stream 1). IDs must be below 2^32 (the pair style checks).

// Philox4x32-10 of one counter, bit-identical to r123::Philox4x32 (test_noise checks)
struct PhiloxWords {
  std::uint32_t w[4];
};

inline PhiloxWords philox4x32_10(std::uint32_t c0, std::uint32_t c1, std::uint32_t c2,
                                 std::uint32_t c3, std::uint32_t k0, std::uint32_t k1)
{
  constexpr std::uint32_t M0 = 0xD2511F53u, M1 = 0xCD9E8D57u;    // Random123's multipliers
  constexpr std::uint32_t W0 = 0x9E3779B9u, W1 = 0xBB67AE85u;    // and Weyl key increments
  for (int round = 0; round < 10; ++round) {
    const std::uint64_t p0 = static_cast<std::uint64_t>(M0) * c0;
    const std::uint64_t p1 = static_cast<std::uint64_t>(M1) * c2;
    const std::uint32_t n0 = static_cast<std::uint32_t>(p1 >> 32) ^ c1 ^ k0;
    const std::uint32_t n2 = static_cast<std::uint32_t>(p0 >> 32) ^ c3 ^ k1;
    c1 = static_cast<std::uint32_t>(p1);
    c3 = static_cast<std::uint32_t>(p0);
    c0 = n0;
    c2 = n2;
    k0 += W0;
    k1 += W1;
  }
  return {{c0, c1, c2, c3}};
}

// a 32-bit word as a uniform of zero mean and unit variance: (s + 1/2) 2 sqrt(3) / 2^32 with
// s = u - 2^31 as a signed integer; exactly symmetric about 0
inline double unit_uniform_of_word(std::uint32_t u)
{
  constexpr double scale = 1.7320508075688772935 * 0x1.0p-31;
  return (static_cast<double>(static_cast<std::int32_t>(u ^ 0x80000000u)) + 0.5) * scale;
}

// the eight numbers of one pair (scalar reference of pair_uniform_rows)
inline void pair_uniforms(std::uint32_t seed, std::uint64_t timestep, std::uint32_t tag_i,
                          std::uint32_t tag_j, double *out)
{
  const std::uint32_t lo = tag_i < tag_j ? tag_i : tag_j, hi = tag_i < tag_j ? tag_j : tag_i;
  const std::uint32_t step_lo = static_cast<std::uint32_t>(timestep);
  const std::uint32_t step_hi = static_cast<std::uint32_t>(timestep >> 32) << 1;
  const std::uint32_t stream = static_cast<std::uint32_t>(NoiseStream::PAIR_MOMENTUM);
  for (std::uint32_t b = 0; b < 2; ++b) {
    const PhiloxWords r = philox4x32_10(lo, hi, step_lo, step_hi | b, seed, stream);
    for (int k = 0; k < 4; ++k) out[4 * b + k] = unit_uniform_of_word(r.w[k]);
  }
}

#ifdef SDPD_VE_PHILOX_X86_SIMD
// Eight pairs at once: 32-bit lanes, _mm256_mul_epu32 multiplies the even lanes, and the odd
// lanes after a shift; the high and low words are blended back into lane order.
__attribute__((target("avx2"))) inline void philox4x32_10_avx2(__m256i &c0, __m256i &c1,
                                                                __m256i &c2, __m256i &c3,
                                                                std::uint32_t k0, std::uint32_t k1)
{
  const __m256i m0 = _mm256_set1_epi64x(0xD2511F53u), m1 = _mm256_set1_epi64x(0xCD9E8D57u);
  for (int round = 0; round < 10; ++round) {
    const __m256i even0 = _mm256_mul_epu32(c0, m0);
    const __m256i odd0 = _mm256_mul_epu32(_mm256_srli_epi64(c0, 32), m0);
    const __m256i even1 = _mm256_mul_epu32(c2, m1);
    const __m256i odd1 = _mm256_mul_epu32(_mm256_srli_epi64(c2, 32), m1);
    const __m256i hi0 = _mm256_blend_epi32(_mm256_srli_epi64(even0, 32), odd0, 0xAA);
    const __m256i lo0 = _mm256_blend_epi32(even0, _mm256_slli_epi64(odd0, 32), 0xAA);
    const __m256i hi1 = _mm256_blend_epi32(_mm256_srli_epi64(even1, 32), odd1, 0xAA);
    const __m256i lo1 = _mm256_blend_epi32(even1, _mm256_slli_epi64(odd1, 32), 0xAA);
    const __m256i key0 = _mm256_set1_epi32(static_cast<int>(k0));
    const __m256i key1 = _mm256_set1_epi32(static_cast<int>(k1));
    c0 = _mm256_xor_si256(_mm256_xor_si256(hi1, c1), key0);
    c2 = _mm256_xor_si256(_mm256_xor_si256(hi0, c3), key1);
    c1 = lo1;
    c3 = lo0;
    k0 += 0x9E3779B9u;
    k1 += 0xBB67AE85u;
  }
}

__attribute__((target("avx2"))) inline void unit_uniforms_avx2(__m256i words, double *out)
{
  const __m256i sign = _mm256_set1_epi32(static_cast<int>(0x80000000u));
  const __m256d scale = _mm256_set1_pd(1.7320508075688772935 * 0x1.0p-31);
  const __m256d half = _mm256_set1_pd(0.5);
  const __m256i s = _mm256_xor_si256(words, sign);
  const __m256d a = _mm256_cvtepi32_pd(_mm256_castsi256_si128(s));
  const __m256d b = _mm256_cvtepi32_pd(_mm256_extracti128_si256(s, 1));
  _mm256_storeu_pd(out, _mm256_mul_pd(_mm256_add_pd(a, half), scale));
  _mm256_storeu_pd(out + 4, _mm256_mul_pd(_mm256_add_pd(b, half), scale));
}

__attribute__((target("avx2"))) inline void pair_uniform_rows_avx2(
    std::uint32_t seed, std::uint64_t timestep, const std::uint32_t *lo, const std::uint32_t *hi,
    int n, int stride, double *out)
{
  const std::uint32_t stream = static_cast<std::uint32_t>(NoiseStream::PAIR_MOMENTUM);
  const __m256i step_lo = _mm256_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(timestep)));
  const std::uint32_t step_hi = static_cast<std::uint32_t>(timestep >> 32) << 1;
  int k = 0;
  for (; k + 8 <= n; k += 8) {
    const __m256i tlo = _mm256_loadu_si256(reinterpret_cast<const __m256i *>(lo + k));
    const __m256i thi = _mm256_loadu_si256(reinterpret_cast<const __m256i *>(hi + k));
    for (std::uint32_t b = 0; b < 2; ++b) {
      __m256i c0 = tlo, c1 = thi, c2 = step_lo;
      __m256i c3 = _mm256_set1_epi32(static_cast<int>(step_hi | b));
      philox4x32_10_avx2(c0, c1, c2, c3, seed, stream);
      unit_uniforms_avx2(c0, out + (4 * b + 0) * stride + k);
      unit_uniforms_avx2(c1, out + (4 * b + 1) * stride + k);
      unit_uniforms_avx2(c2, out + (4 * b + 2) * stride + k);
      unit_uniforms_avx2(c3, out + (4 * b + 3) * stride + k);
    }
  }
  for (; k < n; ++k) {
    double u[8];
    pair_uniforms(seed, timestep, lo[k], hi[k], u);
    for (int c = 0; c < 8; ++c) out[c * stride + k] = u[c];
  }
}
// The same with 16 lanes (AVX-512F): twice the pairs per instruction
__attribute__((target("avx512f"))) inline void philox4x32_10_avx512(__m512i &c0, __m512i &c1,
                                                                     __m512i &c2, __m512i &c3,
                                                                     std::uint32_t k0,
                                                                     std::uint32_t k1)
{
  const __m512i m0 = _mm512_set1_epi64(0xD2511F53u), m1 = _mm512_set1_epi64(0xCD9E8D57u);
  constexpr __mmask16 odd = 0xAAAA;
  for (int round = 0; round < 10; ++round) {
    const __m512i even0 = _mm512_mul_epu32(c0, m0);
    const __m512i odd0 = _mm512_mul_epu32(_mm512_srli_epi64(c0, 32), m0);
    const __m512i even1 = _mm512_mul_epu32(c2, m1);
    const __m512i odd1 = _mm512_mul_epu32(_mm512_srli_epi64(c2, 32), m1);
    const __m512i hi0 = _mm512_mask_blend_epi32(odd, _mm512_srli_epi64(even0, 32), odd0);
    const __m512i lo0 = _mm512_mask_blend_epi32(odd, even0, _mm512_slli_epi64(odd0, 32));
    const __m512i hi1 = _mm512_mask_blend_epi32(odd, _mm512_srli_epi64(even1, 32), odd1);
    const __m512i lo1 = _mm512_mask_blend_epi32(odd, even1, _mm512_slli_epi64(odd1, 32));
    const __m512i key0 = _mm512_set1_epi32(static_cast<int>(k0));
    const __m512i key1 = _mm512_set1_epi32(static_cast<int>(k1));
    c0 = _mm512_xor_si512(_mm512_xor_si512(hi1, c1), key0);
    c2 = _mm512_xor_si512(_mm512_xor_si512(hi0, c3), key1);
    c1 = lo1;
    c3 = lo0;
    k0 += 0x9E3779B9u;
    k1 += 0xBB67AE85u;
  }
}

__attribute__((target("avx512f"))) inline void unit_uniforms_avx512(__m512i words, double *out)
{
  const __m512i sign = _mm512_set1_epi32(static_cast<int>(0x80000000u));
  const __m512d scale = _mm512_set1_pd(1.7320508075688772935 * 0x1.0p-31);
  const __m512d half = _mm512_set1_pd(0.5);
  const __m512i s = _mm512_xor_si512(words, sign);
  const __m512d a = _mm512_cvtepi32_pd(_mm512_castsi512_si256(s));
  const __m512d b = _mm512_cvtepi32_pd(_mm512_extracti64x4_epi64(s, 1));
  _mm512_storeu_pd(out, _mm512_mul_pd(_mm512_add_pd(a, half), scale));
  _mm512_storeu_pd(out + 8, _mm512_mul_pd(_mm512_add_pd(b, half), scale));
}

__attribute__((target("avx512f"))) inline void pair_uniform_rows_avx512(
    std::uint32_t seed, std::uint64_t timestep, const std::uint32_t *lo, const std::uint32_t *hi,
    int n, int stride, double *out)
{
  const std::uint32_t stream = static_cast<std::uint32_t>(NoiseStream::PAIR_MOMENTUM);
  const __m512i step_lo = _mm512_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(timestep)));
  const std::uint32_t step_hi = static_cast<std::uint32_t>(timestep >> 32) << 1;
  int k = 0;
  for (; k + 16 <= n; k += 16) {
    const __m512i tlo = _mm512_loadu_si512(lo + k), thi = _mm512_loadu_si512(hi + k);
    for (std::uint32_t b = 0; b < 2; ++b) {
      __m512i c0 = tlo, c1 = thi, c2 = step_lo;
      __m512i c3 = _mm512_set1_epi32(static_cast<int>(step_hi | b));
      philox4x32_10_avx512(c0, c1, c2, c3, seed, stream);
      unit_uniforms_avx512(c0, out + (4 * b + 0) * stride + k);
      unit_uniforms_avx512(c1, out + (4 * b + 1) * stride + k);
      unit_uniforms_avx512(c2, out + (4 * b + 2) * stride + k);
      unit_uniforms_avx512(c3, out + (4 * b + 3) * stride + k);
    }
  }
  pair_uniform_rows_avx2(seed, timestep, lo + k, hi + k, n - k, stride, out + k);
}
#endif

// The eight numbers of n pairs given by their (min, max) tags: number c of pair k goes to
// out[c stride + k]. Uses AVX2 where the CPU has it; the result is the same either way.
inline void pair_uniform_rows(std::uint32_t seed, std::uint64_t timestep, const std::uint32_t *lo,
                              const std::uint32_t *hi, int n, int stride, double *out,
                              bool allow_simd = true)
{
#ifdef SDPD_VE_PHILOX_X86_SIMD
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx512 && allow_simd) {
    pair_uniform_rows_avx512(seed, timestep, lo, hi, n, stride, out);
    return;
  }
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
