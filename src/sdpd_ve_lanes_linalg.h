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

// Linear algebra of small symmetric matrices, LANES of them at a time (lane-minor storage):
// cyclic Jacobi eigen-decomposition and Cholesky factorisation of the top-left DxD blocks of
// 3x3 matrices. Used by the conformation step (sdpd_ve_conformation.h), its tensor noise
// (sdpd_ve_conformation_noise_lanes.h) and the wall slip and noise (sdpd_ve_wall.h). Every
// lane gets bit for bit the result it would get alone.

#ifndef SDPD_VE_LANES_LINALG_H
#define SDPD_VE_LANES_LINALG_H

#include "sdpd_ve_eigenpairs.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace SDPDVE {

// The element index k of the row-major 3x3 matrices: (r, c) is k = element(r, c), the diagonal
// (a, a) is diagonal_element(a) = 4 a. The stored eigenvectors (evec, NEVEC) are the rows u_0,
// u_1 in the same layout.
constexpr int MATRIX_ELEMENTS = 9;
constexpr int element(int r, int c)
{
  return 3 * r + c;
}
constexpr int diagonal_element(int a)
{
  return 4 * a;
}
constexpr bool on_diagonal(int k)    // k = element(a, a)
{
  return k % 4 == 0;
}
constexpr int diagonal_index(int k)    // a of k = diagonal_element(a)
{
  return k / 4;
}
constexpr int element_row(int k)
{
  return k / 3;
}
constexpr int element_column(int k)
{
  return k % 3;
}

// LANES matrices at once, stored lane-minor (element k of the row-major 3x3 matrix of lane l at
// e[k][l]), so that every operation below is one loop over the lanes that the compiler turns
// into SIMD code. The lanes never mix: each lane gets bit for bit the result it would get alone
// (a single matrix is one lane, the others idle). Sixteen lanes are four AVX2 vectors (two
// AVX-512) per operation: the Jacobi rotations below are chains of dependent square roots and
// divisions, and independent vectors keep the divider busy (the results do not depend on the
// number of lanes).
constexpr int LANES = 16;
// per-lane flags as wide as a double, so that flags and values share the vector lanes
using LaneFlag = std::int64_t;

struct LaneMatrices {
  alignas(64) double e[MATRIX_ELEMENTS][LANES];
  void set(int lane, const Mat3 &m)
  {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) e[element(r, c)][lane] = m(r, c);
  }
  Mat3 get(int lane) const
  {
    Mat3 m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m(r, c) = e[element(r, c)][lane];
    return m;
  }
};

// One Jacobi rotation of the pair (a, b) in every lane with rotate[l] = 1: m <- J^T m J,
// q <- q J with the rotation J that zeroes m(a, b); the other lanes keep their values. m is
// symmetric and only its upper triangle is read and updated.
inline void jacobi_rotation(LaneMatrices &m, LaneMatrices &q, int a, int b, int dimension,
                            const LaneFlag *rotate)
{
  const int aa = diagonal_element(a), bb = diagonal_element(b), ab = element(a, b);
  double tangent[LANES], sine[LANES], tan_half[LANES], keep[LANES];
#pragma omp simd
  for (int l = 0; l < LANES; ++l) {
    const double mab = m.e[ab][l];
    // t = tan(phi) is the small root of t^2 + 2 theta t = 1, theta = (m_bb - m_aa) / (2 m_ab)
    // (Numerical Recipes' jacobi). Nearly diagonal, the usual case here, e = 1/(2 theta) is
    // tiny and the series t = e (1 - e^2 + 2 e^4), c = 1 - t^2/2 + 3 t^4/8 are exact to
    // round-off (next terms e^7, t^6 < 1e-18 for |e| < 1e-3) without the square roots and
    // divisions of the general formula. Both are formed and one is selected (no branch).
    const double half_gap = 0.5 * (m.e[bb][l] - m.e[aa][l]);
    const bool series = std::fabs(mab) < 1.0e-3 * std::fabs(half_gap);
    const double safe_gap = series ? half_gap : 1.0, safe_mab = mab != 0.0 ? mab : 1.0;
    const double e = 0.5 * mab / safe_gap, e2 = e * e;
    const double t_series = e * (1.0 - e2 + 2.0 * e2 * e2);
    const double theta = half_gap / safe_mab;
    const double t_general =
        (theta >= 0.0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
    const double c_general = 1.0 / std::sqrt(t_general * t_general + 1.0);
    const double ts2 = t_series * t_series;
    const double c_series = 1.0 - 0.5 * ts2 + 0.375 * ts2 * ts2;
    const bool turn = (rotate[l] != 0) & (mab != 0.0);
    const double t = turn ? (series ? t_series : t_general) : 0.0;
    const double c = turn ? (series ? c_series : c_general) : 1.0;
    tangent[l] = t;
    sine[l] = t * c;
    // tan(phi/2) = s/(1 + c) = (1 - c)/s: rotations as x - s (y + tan(phi/2) x)
    tan_half[l] = t * c / (1.0 + c);
    keep[l] = turn ? 0.0 : 1.0;
  }
  // the pair itself: m_aa - t m_ab, m_bb + t m_ab, m_ab -> 0 (NR's form, exact for J's t)
#pragma omp simd
  for (int l = 0; l < LANES; ++l) {
    const double mab = m.e[ab][l];
    m.e[aa][l] -= tangent[l] * mab;
    m.e[bb][l] += tangent[l] * mab;
    m.e[ab][l] = keep[l] * mab;    // zeroed where rotated (m is finite here)
  }
  // the third axis (3D): (m_ak, m_bk) rotate like a vector
  if (dimension == 3) {
    const int k = 3 - a - b;
    double *mak = m.e[a < k ? element(a, k) : element(k, a)];
    double *mbk = m.e[b < k ? element(b, k) : element(k, b)];
#pragma omp simd
    for (int l = 0; l < LANES; ++l) {
      const double x = mak[l], y = mbk[l];
      mak[l] = x - sine[l] * (y + tan_half[l] * x);
      mbk[l] = y + sine[l] * (x - tan_half[l] * y);
    }
  }
  for (int k = 0; k < 3; ++k) {    // q <- q J
    double *qka = q.e[element(k, a)], *qkb = q.e[element(k, b)];
#pragma omp simd
    for (int l = 0; l < LANES; ++l) {
      const double x = qka[l], y = qkb[l];
      qka[l] = x - sine[l] * (y + tan_half[l] * x);
      qkb[l] = y + sine[l] * (x - tan_half[l] * y);
    }
  }
}

// Eigen-decomposition m = q diag(m') q^T of the symmetric top-left DxD blocks of the lanes'
// matrices by cyclic Jacobi rotations (upper triangles read; the diagonal of m ends as m'). M is
// nearly diagonal here (off-diagonal O(dt) in the old eigenbasis), where Jacobi converges
// quadratically: two sweeps reach round-off, and a diagonal M (the state at rest) costs no
// rotation at all. In 2D one rotation is exact. Columns of q stay close to the axes, so the
// eigen-pairs keep their order. A lane stops rotating when its own off-diagonal is below
// round-off, so that it does not depend on the other lanes.
inline void jacobi_eigen(LaneMatrices &m, int dimension, LaneMatrices &q)
{
  for (int k = 0; k < MATRIX_ELEMENTS; ++k)
    for (int l = 0; l < LANES; ++l) q.e[k][l] = on_diagonal(k) ? 1.0 : 0.0;
  for (int cycle = 0; cycle < 16; ++cycle) {    // cyclic sweeps over the pairs
    LaneFlag rotate[LANES], active = 0;
#pragma omp simd reduction(+ : active)
    for (int l = 0; l < LANES; ++l) {
      const double m00 = m.e[diagonal_element(0)][l], m11 = m.e[diagonal_element(1)][l];
      const double m01 = m.e[element(0, 1)][l];
      double off = m01 * m01, diag = m00 * m00 + m11 * m11;
      if (dimension == 3) {
        const double m22 = m.e[diagonal_element(2)][l];
        const double m02 = m.e[element(0, 2)][l], m12 = m.e[element(1, 2)][l];
        off += m02 * m02 + m12 * m12;
        diag += m22 * m22;
      }
      // off-diagonal below round-off of the diagonal
      rotate[l] = off > 1.0e-36 * diag;
      active += rotate[l];
    }
    if (active == 0) break;
    for (int a = 0; a < dimension; ++a)
      for (int b = a + 1; b < dimension; ++b) jacobi_rotation(m, q, a, b, dimension, rotate);
  }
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
      const bool good = diagonal > 0.0 && std::fabs(diagonal) <= std::numeric_limits<double>::max();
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

}    // namespace SDPDVE

#endif
