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

// Kernels (sdpd_ve_kernel.h): normalisation, derivative, and the second-moment identity
// integral of -W'(r) r e e d^D r = 1 that makes the velocity gradient (Howto_sdpd_ve §2) exact.
#include "sdpd_ve_kernel.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace SDPDVE;

namespace {
constexpr double PI = 3.14159265358979323846;

// radial integral of g(r) over D-dimensional space: surface factor 2 (1D), 2 pi r, 4 pi r^2;
// composite Simpson on [0, rc] with n intervals (the kernels are C^4 / C^2: 4000 intervals give
// relative errors below 1e-10 for the quintic, 1e-9 for Wendland)
template <class G> double radial_integral(int dim, double rc, G g, int n = 4000)
{
  auto integrand = [&](double r) {
    const double surface = dim == 1 ? 2.0 : (dim == 2 ? 2.0 * PI * r : 4.0 * PI * r * r);
    return surface * g(r);
  };
  const double dr = rc / n;
  double s = integrand(0.0) + integrand(rc);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * integrand(i * dr);
  return s * dr / 3.0;
}

struct Case {
  KernelType type;
  int dim;
};

class KernelTest : public ::testing::TestWithParam<Case> {};
}    // namespace

TEST_P(KernelTest, Normalised)
{
  const auto c = GetParam();
  const double h = 0.37;
  Kernel k(c.type, c.dim, h);
  EXPECT_NEAR(radial_integral(c.dim, k.cutoff(),
                              [&](double r) {
                                return k.value(r);
                              }),
              1.0, 1e-9);
  // (3-s)^5 or (1-s/2)^4 at the rounded support: zero to ~1e-70 of W(0)
  EXPECT_LT(k.value(k.cutoff()), 1e-60 * k.value(0.0));
  EXPECT_EQ(k.value(1.01 * k.cutoff()), 0.0);
}

TEST_P(KernelTest, GradientFactorIsMinusDerivativeOverR)
{
  const auto c = GetParam();
  const double h = 0.37;
  Kernel k(c.type, c.dim, h);
  for (double s : {1e-3, 0.3, 0.99, 1.5, 1.99, 2.5, 2.9}) {
    const double r = s * h;
    if (r >= k.cutoff()) continue;
    const double eps = 1e-6 * h;
    const double dwdr = (k.value(r + eps) - k.value(r - eps)) / (2 * eps);    // O(eps^2)
    EXPECT_NEAR(k.gradient_factor(r), -dwdr / r, 1e-6 * std::fabs(dwdr / r) + 1e-9) << s;
    EXPECT_NEAR(k.minus_derivative(r), -dwdr, 1e-6 * std::fabs(dwdr) + 1e-9) << s;
  }
  // the r -> 0 limit is continuous: F(r) = F(0) (1 - O(s)), s = r/h = 1e-4
  EXPECT_NEAR(k.gradient_factor(0.0), k.gradient_factor(1e-4 * h), 1e-3 * k.gradient_factor(0.0));
  EXPECT_GE(k.gradient_factor(0.5 * h), 0.0);
}

TEST_P(KernelTest, SecondMomentIsIdentity)
{
  // integral of F(r) r^2 e_x e_x = (1/D) integral of F(r) r^2 over space = 1
  const auto c = GetParam();
  Kernel k(c.type, c.dim, 0.5);
  const double m2 = radial_integral(c.dim, k.cutoff(), [&](double r) {
    return k.gradient_factor(r) * r * r;
  });
  EXPECT_NEAR(m2 / c.dim, 1.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    All, KernelTest,
    ::testing::Values(Case{KernelType::QUINTIC, 1}, Case{KernelType::QUINTIC, 2},
                      Case{KernelType::QUINTIC, 3}, Case{KernelType::WENDLAND_C2, 1},
                      Case{KernelType::WENDLAND_C2, 2}, Case{KernelType::WENDLAND_C2, 3}));

TEST(Kernel, QuinticConstantsOfModelSheet)
{
  // Howto_sdpd_ve §1, §9.3: 3D w0 = 1/(120 pi h^3), not the 3/(359 pi h^3) found in the literature
  Kernel k(KernelType::QUINTIC, 3, 1.0);
  const double w0 = k.value(0.0) / (243.0 - 6.0 * 32.0 + 15.0);
  EXPECT_NEAR(w0, 1.0 / (120.0 * PI), 1e-15);
  Kernel k2(KernelType::QUINTIC, 2, 1.0);
  EXPECT_NEAR(k2.value(0.0) / 66.0, 7.0 / (478.0 * PI), 1e-15);
}
