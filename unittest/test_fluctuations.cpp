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

// [validation] Thermal fluctuations of pair sdpd/ve + fix sdpd/ve against the exact laws of
// Howto_sdpd_ve §5 and §6.7: equipartition with the momentum noise, the stationary conformation
// laws of the eigen and tensor noise models in a fluid at rest, and the 1/Np scaling of the
// conformation fluctuations in Kolmogorov start-up (the paper's Fig. 11).
//
// Statistical tolerances are derived in each test from the sample size (block averages or
// snapshots spaced by several correlation times); the seeds are fixed, so a run is deterministic.
#include "lammps_fixture.h"

#include "compute.h"
#include "fix.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include "sdpd_ve_eigenpairs.h"

#include <cmath>

using namespace SDPDVETest;

namespace {

double fix_vector(LAMMPS_NS::LAMMPS *lmp, const std::string &id, int k)
{
  return lmp->modify->get_fix_by_id(id)->compute_vector(k);
}

// regularised lower incomplete gamma function P(a, x) (series / continued fraction)
double gamma_p(double a, double x)
{
  if (x <= 0.0) return 0.0;
  const double log_prefactor = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 1000 && term > 1e-16 * sum; ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return sum * std::exp(log_prefactor);
  }
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < 1e-15) break;
  }
  return 1.0 - std::exp(log_prefactor) * h;
}

// Pearson chi^2 of samples against a CDF over `bins` equiprobable bins
template <class Cdf> double chi_squared(const std::vector<double> &samples, Cdf cdf, int bins)
{
  std::vector<double> count(bins, 0.0);
  for (double s : samples) {
    const int b = std::min(bins - 1, static_cast<int>(cdf(s) * bins));
    count[b] += 1.0;
  }
  const double expected = static_cast<double>(samples.size()) / bins;
  double chi2 = 0.0;
  for (double c : count) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}

}    // namespace

// ---- 1. equipartition <m (v - vbar)^2> = kT per component (Howto_sdpd_ve §6.7) --------------

struct EquipartitionCase {
  int dim;
  double eta, zeta;
  bool central = false;    // pair_style ... friction central (the noise is then B only)
};

class Equipartition : public LammpsTest, public ::testing::WithParamInterface<EquipartitionCase> {};

TEST_P(Equipartition, EachComponentCarriesKT)
{
  // kT = 1e-5 with m = dr^D: thermal Mach number <= 0.1. 2D: 20 x 20, h = 1.5 dr; 3D: 7^3,
  // h = dr (the box must exceed twice the cutoff 3h for the pair noise). dt = 0.1 h^2/nu, at most
  // 0.1 h/cs. The total momentum is zero (it starts at rest and is conserved), so vbar = 0.
  // Block means of 200 steps (each a time average of 20 samples) give the standard error; the
  // bound is 4 standard errors plus 0.5% for the time-step bias of velocity Verlet with the
  // friction at the half-step velocity (O(dt), measured <= 0.3% at this dt in 2D).
  const EquipartitionCase p = GetParam();
  const int n = p.dim == 2 ? 20 : 7;
  const double dr = 1.0 / n, h = (p.dim == 2 ? 1.5 : 1.0) * dr, kT = 1e-5;
  const double dt = std::fmin(0.1 * h * h / p.eta, 0.1 * h);
  cmds(lattice_box(p.dim, n, false));
  cmds({fmt::format("pair_style sdpd/ve temperature {} noise yes seed 8123{}", kT,
                    p.central ? " friction central" : ""),
        fmt::format("pair_coeff * * {} viscosity {} bulk {} eos ideal 1.0", h, p.eta, p.zeta),
        "fix integrate all sdpd/ve", fmt::format("timestep {}", dt),
        fmt::format("variable tx atom mass*vx*vx/{}", kT),
        fmt::format("variable ty atom mass*vy*vy/{}", kT),
        fmt::format("variable tz atom mass*vz*vz/{}", kT),
        "compute t all reduce ave v_tx v_ty v_tz",
        "fix av all ave/time 10 20 200 c_t[1] c_t[2] c_t[3]",
        // equilibrate over several sound-damping times 1/(nu k^2) of the box mode, >= 1000 steps
        "run 1000"});
  const int blocks = 16;
  std::vector<std::vector<double>> block(p.dim);
  for (int b = 0; b < blocks; ++b) {
    cmd("run 200 pre no post no");
    for (int k = 0; k < p.dim; ++k) block[k].push_back(fix_vector(lmp, "av", k));
  }
  for (int k = 0; k < p.dim; ++k) {
    const Sample s = mean_and_error(block[k]);
    RecordProperty(fmt::format("component{}", k), fmt::format("{:.4f} +- {:.4f}", s.mean, s.error));
    EXPECT_NEAR(s.mean, 1.0, 4.0 * s.error + 0.005)
        << "component " << k << " D " << p.dim << " eta " << p.eta << " zeta " << p.zeta;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fluids, Equipartition,
    ::testing::Values(EquipartitionCase{2, 0.1, 0.0}, EquipartitionCase{2, 0.02, 0.0},
                      EquipartitionCase{2, 0.1, 0.1}, EquipartitionCase{3, 0.1, 0.0},
                      EquipartitionCase{3, 0.02, 0.0}, EquipartitionCase{3, 0.1, 0.1},
                      EquipartitionCase{2, 0.1, 0.0, true}, EquipartitionCase{3, 0.1, 0.0, true}));

// ---- 4, 5, 7. conformation noise at rest --------------------------------------------------

namespace {
// A fluid at rest with noise on c only and a negligible polymer modulus (kT = 1e-10), so the
// conformation evolves at kappa = 0; snapshots every 3 tau after 5 tau (correlation of the
// eigenvalues e^-3 = 0.05 between snapshots). Returns the final repair count too.
struct RestSnapshots {
  std::vector<std::vector<double>> lambda;    // per snapshot, per atom: lambda_1..lambda_D
  std::vector<std::vector<double>> cxx, cxy;
  double repairs = 0.0;
};

RestSnapshots conformation_at_rest(LAMMPS_NS::LAMMPS *lmp, int dim, const std::string &model,
                                   double np, int snapshots)
{
  const int n = dim == 2 ? 20 : 10;
  const double dr = 1.0 / n, tau = 1.0, dt = 0.01 * tau;
  for (const auto &c : lattice_box(dim, n, false, 4)) lmp->input->one(c);
  for (const auto &c :
       {std::string("pair_style sdpd/ve temperature 1e-10"),
        // dt = 0.01 tau inside the viscous (0.125 h^2/nu) and sound (0.25 h/cs) limits
        fmt::format("pair_coeff * * {} viscosity 0.01 eos ideal 0.5 polymer hookean {} {}", dr, np,
                    tau),
        fmt::format("fix integrate all sdpd/ve noise {} seed 4242", model),
        fmt::format("timestep {}", dt), fmt::format("run {}", std::lround(5 * tau / dt))})
    lmp->input->one(c);
  RestSnapshots r;
  auto avec = dynamic_cast<LAMMPS_NS::AtomVecSDPDVE *>(lmp->atom->avec);
  for (int s = 0; s < snapshots; ++s) {
    lmp->input->one(fmt::format("run {} pre no post no", std::lround(3 * tau / dt)));
    std::vector<double> l, xx, xy;
    for (int i = 0; i < lmp->atom->nlocal; ++i) {
      for (int a = 0; a < dim; ++a) l.push_back(avec->lambda[i][a]);
      const SDPDVE::Mat3 c = SDPDVE::tensor_from_eigenpairs(avec->lambda[i], avec->evec[i]);
      xx.push_back(c(0, 0));
      xy.push_back(c(0, 1));
    }
    r.lambda.push_back(l);
    r.cxx.push_back(xx);
    r.cxy.push_back(xy);
  }
  r.repairs = lmp->modify->get_fix_by_id("integrate")->compute_vector(1);
  return r;
}
}    // namespace

class ConformationAtRest : public LammpsTest, public ::testing::WithParamInterface<int> {};

TEST_P(ConformationAtRest, EigenModelFollowsGammaLaw)
{
  // Eq. (94): lambda ~ Gamma(Np/2 + 1, rate Np/2), mean 1 + 2/Np. 10 snapshots of 400 atoms
  // (2D 20 x 20, 3D 10 x 10 x 4) x D eigenvalues. Goodness of fit: Pearson chi^2 over 20
  // equiprobable bins (19 degrees of freedom), bound 43.8 (p = 0.001); the residual snapshot
  // correlation (0.05) inflates chi^2 by ~10%. A missing Ito drift 2/(tau Np) shifts the mean by
  // 2/Np (>= 10 standard errors for Np = 100) and fails both checks.
  const int dim = GetParam();
  for (double np : {10.0, 100.0}) {
    restart_instance();
    const RestSnapshots r = conformation_at_rest(lmp, dim, "eigen", np, 10);
    std::vector<double> all;
    for (const auto &l : r.lambda) all.insert(all.end(), l.begin(), l.end());
    const double shape = 0.5 * np + 1.0, rate = 0.5 * np;
    const double chi2 = chi_squared(
        all,
        [&](double x) {
          return gamma_p(shape, rate * x);
        },
        20);
    const Sample m = mean_and_error(all);
    RecordProperty(fmt::format("Np{}_chi2", np), fmt::format("{:.1f}", chi2));
    RecordProperty(fmt::format("Np{}_mean", np), fmt::format("{:.5f}", m.mean));
    EXPECT_LT(chi2, 43.8) << "Np " << np << " D " << dim;
    // the standard error of independent samples, inflated by 1.1 for the correlation
    EXPECT_NEAR(m.mean, 1.0 + 2.0 / np, 4.0 * 1.1 * m.error) << "Np " << np << " D " << dim;
    EXPECT_EQ(r.repairs, 0.0);
  }
}

TEST_P(ConformationAtRest, TensorModelFollowsWishartMoments)
{
  // Wishart(Np, 1/Np): <c> = 1, Var c_xy = 1/Np, Var c_xx = 2/Np (Np = 10). Samples: 10
  // snapshots x atoms; the standard error of a variance is var sqrt((2 + excess)/N), excess
  // kurtosis ~ 12/Np for c_xx and 6/Np for c_xy; bound 4 standard errors (x 1.1 correlation).
  const int dim = GetParam();
  const double np = 10.0;
  const RestSnapshots r = conformation_at_rest(lmp, dim, "tensor", np, 10);
  std::vector<double> xx, xy;
  for (const auto &s : r.cxx) xx.insert(xx.end(), s.begin(), s.end());
  for (const auto &s : r.cxy) xy.insert(xy.end(), s.begin(), s.end());
  const double n = xx.size();
  auto variance = [](const std::vector<double> &x, double mean) {
    double s = 0.0;
    for (double v : x) s += (v - mean) * (v - mean);
    return s / x.size();
  };
  const Sample mxx = mean_and_error(xx), mxy = mean_and_error(xy);
  const double vxx = variance(xx, mxx.mean), vxy = variance(xy, mxy.mean);
  RecordProperty("mean_cxx", fmt::format("{:.5f}", mxx.mean));
  RecordProperty("var_cxy_times_Np", fmt::format("{:.4f}", vxy * np));
  RecordProperty("var_cxx_times_Np", fmt::format("{:.4f}", vxx * np));
  EXPECT_NEAR(mxx.mean, 1.0, 4.0 * 1.1 * mxx.error);
  EXPECT_NEAR(mxy.mean, 0.0, 4.0 * 1.1 * mxy.error);
  EXPECT_NEAR(vxy, 1.0 / np, 4.0 * 1.1 * (1.0 / np) * std::sqrt((2.0 + 6.0 / np) / n));
  EXPECT_NEAR(vxx, 2.0 / np, 4.0 * 1.1 * (2.0 / np) * std::sqrt((2.0 + 12.0 / np) / n));
  EXPECT_EQ(r.repairs, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, ConformationAtRest, ::testing::Values(2, 3));

// ---- 6. Kolmogorov start-up with noise on c only: Var c_xy ~ 1/Np (the paper's Fig. 11) -----

namespace {
// examples/fluctuations/in.fluctuations (30 across, h = 1.5 dr, tau = 2, We = 0.04, G fixed)
// run to t = 12 (the underdamped start-up has settled to the steady profile within ~1%), then
// 5 snapshots 4 time units (2 tau) apart: mean of the variance of c_xy about C cos(ky), and C
struct FluctuationRun {
  double variance = 0.0, amplitude = 0.0, repairs = 0.0;
};
FluctuationRun kolmogorov_with_conformation_noise(LAMMPS_NS::LAMMPS *lmp, const std::string &model,
                                                  double np, double v0 = 0.02)
{
  lmp->input->one(fmt::format("variable Np index {}", np));
  lmp->input->one(fmt::format("variable v0 index {}", v0));
  lmp->input->one(fmt::format("variable model index {}", model));
  lmp->input->one("variable tend index 12.0");
  lmp->input->one(fmt::format("include {}/fluctuations/in.fluctuations", SDPD_VE_EXAMPLES_DIR));
  const double dt = lmp->update->dt;
  FluctuationRun r;
  const int snapshots = 5;
  for (int s = 0; s < snapshots; ++s) {
    lmp->input->one(fmt::format("run {} pre no post no", std::lround(4.0 / dt)));
    r.variance += lmp->input->variable->compute_equal("c_var") / snapshots;
    r.amplitude += lmp->input->variable->compute_equal("v_C") / snapshots;
  }
  r.repairs = lmp->modify->get_fix_by_id("integrate")->compute_vector(1);
  return r;
}
}    // namespace

class KolmogorovFluctuations : public LammpsTest {};

TEST_F(KolmogorovFluctuations, TensorModelVarianceIsWishart)
{
  // In steady laminar flow each particle sees a fixed local shear, so the tensor model's c is
  // Wishart(Np, cbar/Np) about the local mean: Var c_xy = (cbar_xx cbar_yy + cbar_xy^2)/Np. With
  // the Oldroyd-B profile cbar_xy = C cos ky, cbar_xx = 1 + 2 C^2 cos^2 ky, cbar_yy = 1, its
  // average over y is (1 + 3 C^2 / 2)/Np. 5 snapshots x 900 particles (correlation between
  // snapshots e^-2): standard error of the variance ~ sqrt((2 + 6/Np)/4500) x 1.3 <= 3.1%;
  // bound 4 standard errors, 11-12%. The flow is driven harder than in the example (v0 = 0.05,
  // Re = 2.5, C = 0.63) so that the C^2 term, 59%, is five bounds wide: with v0 = 0.02 it was
  // 9% and the bound could not tell it from zero. Measured 0.934 (Np 10), 0.994 (Np 100); a
  // wrong amplitude (sqrt 2, missing 1/Np) is >= 40% off.
  const double v0 = 0.05;
  for (double np : {10.0, 100.0}) {
    restart_instance();
    const FluctuationRun r = kolmogorov_with_conformation_noise(lmp, "tensor", np, v0);
    const double expected = (1.0 + 1.5 * r.amplitude * r.amplitude) / np;
    RecordProperty(fmt::format("Np{}_var_over_expected", np),
                   fmt::format("{:.4f}", r.variance / expected));
    EXPECT_NEAR(r.variance / expected, 1.0, 4.0 * 1.3 * std::sqrt((2.0 + 6.0 / np) / 4500.0))
        << "Np " << np;
    EXPECT_EQ(r.repairs, 0.0);
  }
}

TEST_F(KolmogorovFluctuations, EigenModelVarianceFallsAsOneOverNp)
{
  // The eigen model has no closed form in flow (it lacks the orientational fluctuations,
  // Howto_sdpd_ve §5.7; its c_xy fluctuates only as far as the flow turns the eigenvectors), so
  // this checks the scaling exponent between Np = 10 and 100: d ln Var / d ln Np = -1 within
  // 0.15 (statistical error of the exponent ~0.02; the orientation factor depends weakly on Np:
  // measured -0.93). A noise amplitude scaling as 1/Np or Np^0 gives -2 or 0.
  restart_instance();
  const FluctuationRun r10 = kolmogorov_with_conformation_noise(lmp, "eigen", 10.0);
  restart_instance();
  const FluctuationRun r100 = kolmogorov_with_conformation_noise(lmp, "eigen", 100.0);
  const double exponent = std::log(r100.variance / r10.variance) / std::log(10.0);
  RecordProperty("exponent", fmt::format("{:.3f}", exponent));
  EXPECT_NEAR(exponent, -1.0, 0.15);
  EXPECT_EQ(r10.repairs + r100.repairs, 0.0);
}
