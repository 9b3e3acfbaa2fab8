/* -*- c++ -*- ----------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

// The in-range neighbours of an atom as one bit per entry of its neighbour list: the density pass
// sets bit k of word k / 64 for entry k inside the support (8 bytes per 64 entries, where a list
// of indices took 4 bytes per entry), and the force pass expands them into the indices it loops
// over. The expansion uses AVX-512F's compress where the CPU has it (16 entries per instruction;
// the compress into a register and a full store, since the compressing store is slow on some
// CPUs), otherwise a loop over the set bits; both give the same indices (test_pair checks).

#ifndef SDPD_VE_IN_RANGE_H
#define SDPD_VE_IN_RANGE_H

#include <cstdint>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define SDPD_VE_IN_RANGE_X86_SIMD 1
#endif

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

#ifdef SDPD_VE_IN_RANGE_X86_SIMD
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

// out[0 .. count) = list[k] & mask for the set bits k, in list order; out must hold
// count + IN_RANGE_SLACK entries. Returns count.
inline int expand_in_range(const int *list, int n, const std::uint64_t *bits, int mask, int *out,
                           bool allow_simd = true)
{
#ifdef SDPD_VE_IN_RANGE_X86_SIMD
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  if (avx512 && allow_simd) return expand_in_range_avx512(list, n, bits, mask, out);
#endif
  return expand_in_range_scalar(list, n, bits, mask, out);
}

}    // namespace SDPDVE

#endif
