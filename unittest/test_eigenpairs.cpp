// The stored representation of the conformation (sdpd_ve_eigenpairs.h).
#include "sdpd_ve_eigenpairs.h"

#include <gtest/gtest.h>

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
