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

// The stored representation of a conformation tensor: eigenvalues lambda[3] and orthonormal
// eigenvectors, so that c = sum_a lambda_a u_a u_a^T (Howto_sdpd_ve §1). Only u_0 and u_1 are
// stored, evec[3*a + k] = (u_a)_k for a = 0, 1; the third is u_2 = u_0 x u_1 (a right-handed basis;
// the sign of an eigenvector is free). Six numbers instead of nine keep communication small and
// make the stored state exactly what a data file holds.
// In 2D the third pair is the out-of-plane one: u_0, u_1 lie in the xy plane, so u_2 = (0, 0, +-1),
// and lambda[2] = 1; every 2D formula uses the first two pairs only.
// Header-only so that the atom style, the set command, the fix and the tests share it.

#ifndef SDPD_VE_EIGENPAIRS_H
#define SDPD_VE_EIGENPAIRS_H

#include <Eigen/Dense>
#include <cmath>

namespace SDPDVE {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

// Tolerance on max |U U^T - 1| accepted for eigenvectors read from a data file or an input script.
// Loose enough for values typed with ~7 significant digits, tight enough that the tensor built from
// them is symmetric positive definite to the same relative accuracy.
constexpr double ORTHONORMAL_TOLERANCE = 1.0e-6;

constexpr int NEVEC = 6;    // stored eigenvector components per particle

// u_2 = u_0 x u_1
inline void third_eigenvector(const double *evec, double *u2)
{
  u2[0] = evec[1] * evec[5] - evec[2] * evec[4];
  u2[1] = evec[2] * evec[3] - evec[0] * evec[5];
  u2[2] = evec[0] * evec[4] - evec[1] * evec[3];
}

// Rows of U are the eigenvectors.
inline Mat3 eigenvector_matrix(const double *evec)
{
  Mat3 u;
  double u2[3];
  third_eigenvector(evec, u2);
  for (int k = 0; k < 3; ++k) {
    u(0, k) = evec[k];
    u(1, k) = evec[3 + k];
    u(2, k) = u2[k];
  }
  return u;
}

// stores rows 0 and 1 of an orthogonal U (row 2 is implied)
inline void store_eigenvectors(const Mat3 &u, double *evec)
{
  for (int k = 0; k < 3; ++k) {
    evec[k] = u(0, k);
    evec[3 + k] = u(1, k);
  }
}

// c = sum_a lambda_a u_a u_a^T over the first `pairs` eigenpairs, as its entries xx yy zz xy xz
// yz. The polymer stress takes pairs = D: in 2D the out-of-plane pair carries none.
inline void conformation_entries(const double *lambda, const double *evec, int pairs, double c[6])
{
  double u[9];
  for (int k = 0; k < NEVEC; k++) u[k] = evec[k];
  third_eigenvector(evec, u + 6);
  for (int k = 0; k < 6; k++) c[k] = 0.0;
  for (int a = 0; a < pairs; a++) {
    const double *ua = u + 3 * a;
    c[0] += lambda[a] * ua[0] * ua[0];
    c[1] += lambda[a] * ua[1] * ua[1];
    c[2] += lambda[a] * ua[2] * ua[2];
    c[3] += lambda[a] * ua[0] * ua[1];
    c[4] += lambda[a] * ua[0] * ua[2];
    c[5] += lambda[a] * ua[1] * ua[2];
  }
}

// the whole tensor, all three pairs (in 2D c_zz = lambda_2 = 1)
inline Mat3 tensor_from_eigenpairs(const double *lambda, const double *evec)
{
  double c[6];
  conformation_entries(lambda, evec, 3, c);
  Mat3 m;
  m << c[0], c[3], c[4], c[3], c[1], c[5], c[4], c[5], c[2];
  return m;
}

// max_{ab} |u_a . u_b - delta_ab|: the orthonormality error reported and checked.
inline double orthonormality_error(const double *evec)
{
  const Mat3 u = eigenvector_matrix(evec);
  return (u * u.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff();
}

// Largest out-of-plane coupling of a 2D state: |u_0z|, |u_1z| and |lambda_2 - 1|.
inline double out_of_plane_error(const double *lambda, const double *evec)
{
  double e = std::fabs(lambda[2] - 1.0);
  e = std::fmax(e, std::fabs(evec[2]));
  e = std::fmax(e, std::fabs(evec[5]));
  return e;
}

inline void set_identity(double *lambda, double *evec)
{
  for (int a = 0; a < 3; ++a) lambda[a] = 1.0;
  for (int k = 0; k < NEVEC; ++k) evec[k] = 0.0;
  evec[0] = evec[4] = 1.0;
}

// Diagonalise a symmetric tensor into the stored representation. In 2D only the xy block is
// diagonalised and the third pair is set to (1, z). Returns the smallest eigenvalue found so that
// the caller can refuse a tensor that is not positive definite.
inline double eigenpairs_from_tensor(const Mat3 &c, int dimension, double *lambda, double *evec)
{
  if (dimension == 2) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(c.topLeftCorner<2, 2>());
    set_identity(lambda, evec);
    for (int a = 0; a < 2; ++a) {
      lambda[a] = es.eigenvalues()(a);
      evec[3 * a + 0] = es.eigenvectors()(0, a);
      evec[3 * a + 1] = es.eigenvectors()(1, a);
      evec[3 * a + 2] = 0.0;
    }
    return std::fmin(lambda[0], lambda[1]);
  }
  Eigen::SelfAdjointEigenSolver<Mat3> es(c);
  for (int a = 0; a < 3; ++a) lambda[a] = es.eigenvalues()(a);
  // columns 0 and 1 are stored; the solver's column 2 may be -(u_0 x u_1), which leaves c unchanged
  store_eigenvectors(es.eigenvectors().transpose(), evec);
  return es.eigenvalues().minCoeff();
}

}    // namespace SDPDVE

#endif
