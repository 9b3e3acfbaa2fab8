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

// The 3D force row's scatter to the neighbours (newton on): f_j -= f_ij and kappa_j += the nine
// velocity-gradient terms of the pair, from a chunk's columns (column c of neighbour k at
// columns[c stride + k]; the three force columns, then the nine kappa columns). One neighbour at a
// time this is twelve scalar read-modify-writes per pair, about a sixth of an Oldroyd-B run. With
// AVX2 four neighbours' columns are transposed in registers into each neighbour's consecutive
// values, so that f_j takes a 128-bit (x, y) and a scalar (z) read-modify-write, and kappa_j two
// 256-bit ones (0-3, 4-7) and a scalar one (8): none of them reaches into another atom's values
// (no false store-to-load forwarding between neighbours that follow each other in memory). The
// same additions in the same order: the result is bit-identical to the scalar loop (test_pair).

#ifndef SDPD_VE_SCATTER_H
#define SDPD_VE_SCATTER_H

#include "sdpd_ve_simd.h"

namespace SDPDVE {

// jc[0 .. n): the neighbours; those at or above nlimit (ghosts with newton off) are skipped.
// f: 3 per atom, kappa: 9 per atom.
inline void scatter_force_kappa_scalar(const int *jc, int n, int nlimit, const double *columns,
                                       int stride, double *f, double *kappa)
{
  const double *fc = columns, *kc = columns + 3 * stride;
  for (int k = 0; k < n; k++) {
    const int j = jc[k];
    if (j >= nlimit) continue;
    for (int c = 0; c < 3; c++) f[3 * j + c] -= fc[c * stride + k];
    for (int c = 0; c < 9; c++) kappa[9 * j + c] += kc[c * stride + k];
  }
}

#ifdef SDPD_VE_X86_INTRINSICS
// rows of the 4x4 block a[0..3] (a[c]: column c of four neighbours) as each neighbour's four
// values: out[l] = (a[0][l], a[1][l], a[2][l], a[3][l])
__attribute__((target("avx2"))) inline void transpose4(const __m256d *a, __m256d *out)
{
  const __m256d t0 = _mm256_unpacklo_pd(a[0], a[1]), t1 = _mm256_unpackhi_pd(a[0], a[1]);
  const __m256d t2 = _mm256_unpacklo_pd(a[2], a[3]), t3 = _mm256_unpackhi_pd(a[2], a[3]);
  out[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
  out[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
  out[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
  out[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}

__attribute__((target("avx2"))) inline void
scatter_force_kappa_avx2(const int *jc, int n, int nlimit, const double *columns, int stride,
                         double *f, double *kappa)
{
  const double *fc = columns, *kc = columns + 3 * stride;
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    __m256d a[4], low[4], high[4];
    for (int c = 0; c < 4; c++) a[c] = _mm256_loadu_pd(kc + c * stride + k);
    transpose4(a, low);
    for (int c = 0; c < 4; c++) a[c] = _mm256_loadu_pd(kc + (4 + c) * stride + k);
    transpose4(a, high);
    const __m256d fx = _mm256_loadu_pd(fc + k), fy = _mm256_loadu_pd(fc + stride + k);
    const __m256d even = _mm256_unpacklo_pd(fx, fy), odd = _mm256_unpackhi_pd(fx, fy);
    const __m128d fxy[4] = {_mm256_castpd256_pd128(even), _mm256_castpd256_pd128(odd),
                            _mm256_extractf128_pd(even, 1), _mm256_extractf128_pd(odd, 1)};
    for (int l = 0; l < 4; l++) {
      const int j = jc[k + l];
      if (j >= nlimit) continue;
      double *fj = f + 3 * j, *kj = kappa + 9 * j;
      _mm_storeu_pd(fj, _mm_sub_pd(_mm_loadu_pd(fj), fxy[l]));
      fj[2] -= fc[2 * stride + k + l];
      _mm256_storeu_pd(kj, _mm256_add_pd(_mm256_loadu_pd(kj), low[l]));
      _mm256_storeu_pd(kj + 4, _mm256_add_pd(_mm256_loadu_pd(kj + 4), high[l]));
      kj[8] += kc[8 * stride + k + l];
    }
  }
  scatter_force_kappa_scalar(jc + k, n - k, nlimit, columns + k, stride, f, kappa);
}
#endif

inline void scatter_force_kappa(const int *jc, int n, int nlimit, const double *columns, int stride,
                                double *f, double *kappa, bool allow_simd = true)
{
#ifdef SDPD_VE_X86_INTRINSICS
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2 && allow_simd) {
    scatter_force_kappa_avx2(jc, n, nlimit, columns, stride, f, kappa);
    return;
  }
#endif
  scatter_force_kappa_scalar(jc, n, nlimit, columns, stride, f, kappa);
}

}    // namespace SDPDVE

#endif
