/* ----------------------------------------------------------------------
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

// The stored representation of the conformation (sdpd_ve_eigenpairs.h) and the lanes' linear
// algebra that the conformation step and the walls use (sdpd_ve_lanes_linalg.h).
#include "sdpd_ve_eigenpairs.h"
#include "sdpd_ve_lanes_linalg.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

using namespace SDPDVE;

namespace {
Mat3 sample_spd()
{
  Mat3 c;
  c << 2.0, 0.3, -0.1, 0.3, 1.5, 0.2, -0.1, 0.2, 0.7;
  return c;
}
}    // namespace

TEST(Eigenpairs, TensorRoundTrip3D)
{
  double lambda[3], evec[9];
  const Mat3 c = sample_spd();
  const double lmin = eigenpairs_from_tensor(c, 3, lambda, evec);
  EXPECT_GT(lmin, 0.0);
  EXPECT_LT(orthonormality_error(evec), 1e-14);
  EXPECT_LT((tensor_from_eigenpairs(lambda, evec) - c).cwiseAbs().maxCoeff(), 1e-14);
  // trace and determinant are invariants of the decomposition
  EXPECT_NEAR(lambda[0] + lambda[1] + lambda[2], c.trace(), 1e-14);
  EXPECT_NEAR(lambda[0] * lambda[1] * lambda[2], c.determinant(), 1e-14);
}

TEST(Eigenpairs, TwoDimensionalKeepsThirdPairOutOfPlane)
{
  Mat3 c = Mat3::Identity();
  c(0, 0) = 1.8;
  c(1, 1) = 0.9;
  c(0, 1) = c(1, 0) = 0.4;
  double lambda[3], evec[9];
  eigenpairs_from_tensor(c, 2, lambda, evec);
  EXPECT_EQ(out_of_plane_error(lambda, evec), 0.0);
  EXPECT_LT((tensor_from_eigenpairs(lambda, evec) - c).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Eigenpairs, IdentityAndErrors)
{
  double lambda[3], evec[9];
  set_identity(lambda, evec);
  EXPECT_EQ(orthonormality_error(evec), 0.0);
  EXPECT_EQ((tensor_from_eigenpairs(lambda, evec) - Mat3::Identity()).norm(), 0.0);
  evec[0] = 1.0 + 1e-3;    // stretched first eigenvector: |u1|^2 - 1 = 2e-3 + 1e-6
  EXPECT_NEAR(orthonormality_error(evec), 2.001e-3, 1e-15);
  set_identity(lambda, evec);
  evec[2] = 0.5;    // u1 with a z component is out of plane
  EXPECT_EQ(out_of_plane_error(lambda, evec), 0.5);
}

TEST(Eigenpairs, IndefiniteTensorReportsNegativeEigenvalue)
{
  Mat3 c = Mat3::Identity();
  c(0, 1) = c(1, 0) = 2.0;    // eigenvalues 3, -1, 1
  double lambda[3], evec[9];
  EXPECT_NEAR(eigenpairs_from_tensor(c, 3, lambda, evec), -1.0, 1e-14);
}

// ---- the lanes' linear algebra (sdpd_ve_lanes_linalg.h) -----------------------------------

namespace {
// symmetric test matrices: nearly diagonal (the conformation step's case), general, with a
// degenerate pair, diagonal, and a rank-deficient one (the wall's friction in 2D)
Mat3 test_matrix(int k)
{
  Mat3 m;
  switch (k % 5) {
    case 0:
      m << 1.3, 1e-5, -2e-6, 1e-5, 0.9, 3e-6, -2e-6, 3e-6, 1.1;
      break;
    case 1:
      m << 2.0, 0.7, -0.4, 0.7, 1.1, 0.3, -0.4, 0.3, 0.6;
      break;
    case 2:
      m << 1.0, 0.2, 0.0, 0.2, 1.0, 0.0, 0.0, 0.0, 1.0;
      break;
    case 3:
      m << 1.0, 0.0, 0.0, 0.0, 2.5, 0.0, 0.0, 0.0, 0.5;
      break;
    default:
      m << 4.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 0.0;
      break;
  }
  return m * (1.0 + 0.1 * k);
}
}    // namespace

TEST(LanesLinalg, JacobiEigenDecomposesEveryLaneAsAlone)
{
  // m = q diag(m') q^T with q orthogonal, the eigenvalues those of Eigen's solver, to round-off;
  // in 2D only the top-left block moves. Each lane gets bit for bit its result alone.
  for (int dim : {2, 3}) {
    LaneMatrices m, q;
    for (int l = 0; l < LANES; ++l) m.set(l, test_matrix(l));
    jacobi_eigen(m, dim, q);
    for (int l = 0; l < LANES; ++l) {
      const Mat3 a = test_matrix(l);
      Mat3 block = a;
      if (dim == 2) block.row(2).setZero(), block.col(2).setZero();
      const Mat3 u = q.get(l), w = m.get(l);
      Mat3 diagonal = Mat3::Zero();
      for (int k = 0; k < dim; ++k) diagonal(k, k) = w(k, k);
      const Mat3 rebuilt = u * diagonal * u.transpose();
      EXPECT_LT((rebuilt.topLeftCorner(dim, dim) - block.topLeftCorner(dim, dim)).norm(),
                1e-14 * a.norm())
          << dim << "D lane " << l;
      EXPECT_LT((u * u.transpose() - Mat3::Identity()).norm(), 1e-14) << dim << "D lane " << l;
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(block.topLeftCorner(dim, dim));
      std::vector<double> got, want;
      for (int k = 0; k < dim; ++k) {
        got.push_back(w(k, k));
        want.push_back(solver.eigenvalues()(k));
      }
      std::sort(got.begin(), got.end());
      for (int k = 0; k < dim; ++k) EXPECT_NEAR(got[k], want[k], 1e-14 * a.norm());
      LaneMatrices alone, q_alone;
      for (int j = 0; j < LANES; ++j) alone.set(j, j == 0 ? a : Mat3::Identity());
      jacobi_eigen(alone, dim, q_alone);
      EXPECT_EQ(alone.get(0), w) << dim << "D lane " << l;
      EXPECT_EQ(q_alone.get(0), u) << dim << "D lane " << l;
    }
  }
}

TEST(LanesLinalg, CholeskyFactorsThePositiveDefiniteLanes)
{
  // root root^T = m, root lower triangular, to round-off; ok = 0 where m is not positive
  // definite (the rank-deficient test matrix in 3D) or not finite
  LaneMatrices m, root;
  for (int l = 0; l < LANES; ++l) m.set(l, test_matrix(l));
  m.e[element(1, 1)][5] = std::numeric_limits<double>::quiet_NaN();
  LaneFlag ok[LANES];
  cholesky_lanes<3>(m, root, ok);
  for (int l = 0; l < LANES; ++l) {
    const bool positive = l % 5 != 4 && l != 5;
    ASSERT_EQ(ok[l] != 0, positive) << "lane " << l;
    if (!positive) continue;
    const Mat3 r = root.get(l), a = test_matrix(l);
    EXPECT_EQ(r(0, 1), 0.0);
    EXPECT_EQ(r(0, 2), 0.0);
    EXPECT_EQ(r(1, 2), 0.0);
    EXPECT_LT((r * r.transpose() - a).norm(), 1e-15 * a.norm()) << "lane " << l;
  }
}
