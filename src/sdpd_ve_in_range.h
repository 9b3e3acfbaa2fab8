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

// The in-range neighbours of an atom as one bit per entry of its neighbour list: the density pass
// sets bit k of word k / 64 for entry k inside the support (8 bytes per 64 entries, where a list
// of indices took 4 bytes per entry), and the force pass expands them into the indices it loops
// over. The expansion uses AVX-512F's compress where the CPU has it (16 entries per instruction;
// the compress into a register and a full store, since the compressing store is slow on some
// CPUs), AVX2's permute by a table of left-packing orders (8 entries per instruction), otherwise
// a loop over the set bits; all give the same indices (test_pair checks).

#ifndef SDPD_VE_IN_RANGE_H
#define SDPD_VE_IN_RANGE_H

#include <cstdint>

#include "sdpd_ve_simd.h"

namespace SDPDVE {

// how many entries out[] must have beyond the in-range count (the vector path stores 16 lanes)
constexpr int IN_RANGE_SLACK = 16;

// words of bits for a list of n entries
inline int in_range_words(int n)
{
  return (n + 63) / 64;
}

inline int expand_in_range_scalar(const int *list, int n, const std::uint64_t *bits, int mask,
                                  int *out)
{
  int count = 0;
  for (int w = 0; w < in_range_words(n); w++) {
    const int *block = list + 64 * w;
    for (std::uint64_t word = bits[w]; word; word &= word - 1)
      out[count++] = block[__builtin_ctzll(word)] & mask;
  }
  return count;
}

#ifdef SDPD_VE_X86_INTRINSICS
__attribute__((target("avx512f,popcnt"))) inline int
expand_in_range_avx512(const int *list, int n, const std::uint64_t *bits, int mask, int *out)
{
  const __m512i entry_mask = _mm512_set1_epi32(mask);
  int count = 0;
  for (int k = 0; k < n; k += 16) {
    // bits past the list's end are zero (the density pass writes whole words), so the masked
    // load reads list entries only
    const __mmask16 in = static_cast<__mmask16>((bits[k >> 6] >> (k & 63)) & 0xFFFF);
    const __m512i entries = _mm512_and_si512(_mm512_maskz_loadu_epi32(in, list + k), entry_mask);
    _mm512_storeu_si512(out + count, _mm512_maskz_compress_epi32(in, entries));
    count += __builtin_popcount(static_cast<unsigned>(in));
  }
  return count;
}
#endif

// The word of bits of up to 64 entries with one cutoff for all: bit k set where
// 0 < rsq[k] < cutsq (with AVX2 four entries per comparison, their signs gathered by movemask)
inline std::uint64_t in_range_word_scalar(const double *rsq, int n, double cutsq)
{
  std::uint64_t word = 0;
  for (int k = 0; k < n; k++)
    word |= static_cast<std::uint64_t>((rsq[k] < cutsq) & (rsq[k] > 0.0)) << k;
  return word;
}

#ifdef SDPD_VE_X86_INTRINSICS
__attribute__((target("avx2"))) inline std::uint64_t in_range_word_avx2(const double *rsq, int n,
                                                                        double cutsq)
{
  const __m256d cut = _mm256_set1_pd(cutsq), zero = _mm256_setzero_pd();
  std::uint64_t word = 0;
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    const __m256d r = _mm256_loadu_pd(rsq + k);
    const __m256d in =
        _mm256_and_pd(_mm256_cmp_pd(r, cut, _CMP_LT_OQ), _mm256_cmp_pd(r, zero, _CMP_GT_OQ));
    word |= static_cast<std::uint64_t>(_mm256_movemask_pd(in)) << k;
  }
  return word | (k < n ? in_range_word_scalar(rsq + k, n - k, cutsq) << k : 0);
}
#endif

inline std::uint64_t in_range_word(const double *rsq, int n, double cutsq, bool allow_simd = true)
{
#ifdef SDPD_VE_X86_INTRINSICS
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2 && allow_simd) return in_range_word_avx2(rsq, n, cutsq);
#endif
  return in_range_word_scalar(rsq, n, cutsq);
}

#ifdef SDPD_VE_X86_INTRINSICS
// AVX2 has no compress: eight entries at a time, their set bits' positions from a table of the
// 256 left-packing permutations (8 KB), applied by one vpermd
struct LeftPackTable {
  alignas(32) std::uint32_t index[256][8];
};
constexpr LeftPackTable make_left_pack_table()
{
  LeftPackTable t{};
  for (int bits = 0; bits < 256; bits++) {
    int count = 0;
    for (int k = 0; k < 8; k++)
      if (bits & (1 << k)) t.index[bits][count++] = k;
    for (; count < 8; count++) t.index[bits][count] = 0;
  }
  return t;
}
inline constexpr LeftPackTable LEFT_PACK = make_left_pack_table();

__attribute__((target("avx2,popcnt"))) inline int
expand_in_range_avx2(const int *list, int n, const std::uint64_t *bits, int mask, int *out)
{
  const __m256i entry_mask = _mm256_set1_epi32(mask);
  const __m256i lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  int count = 0;
  for (int k = 0; k < n; k += 8) {
    const unsigned in = static_cast<unsigned>((bits[k >> 6] >> (k & 63)) & 0xFF);
    // bits past the list's end are zero: the masked load reads list entries only
    const __m256i selected = _mm256_and_si256(_mm256_set1_epi32(static_cast<int>(in)), lane_bit);
    const __m256i load_mask = _mm256_cmpeq_epi32(selected, lane_bit);
    const __m256i entries =
        _mm256_and_si256(_mm256_maskload_epi32(list + k, load_mask), entry_mask);
    const __m256i order = _mm256_load_si256(reinterpret_cast<const __m256i *>(LEFT_PACK.index[in]));
    _mm256_storeu_si256(reinterpret_cast<__m256i *>(out + count),
                        _mm256_permutevar8x32_epi32(entries, order));
    count += __builtin_popcount(in);
  }
  return count;
}
#endif

// out[0 .. count) = list[k] & mask for the set bits k, in list order; out must hold
// count + IN_RANGE_SLACK entries. Returns count.
inline int expand_in_range(const int *list, int n, const std::uint64_t *bits, int mask, int *out,
                           bool allow_simd = true)
{
#ifdef SDPD_VE_X86_INTRINSICS
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx512 && allow_simd) return expand_in_range_avx512(list, n, bits, mask, out);
  if (avx2 && allow_simd) return expand_in_range_avx2(list, n, bits, mask, out);
#endif
  return expand_in_range_scalar(list, n, bits, mask, out);
}

}    // namespace SDPDVE

#endif
