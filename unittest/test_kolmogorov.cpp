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

// [validation] Kolmogorov flow, g = g0 sin(ky) x (Howto_sdpd_ve §6.4; the paper's Figs. 4-9), in
// 2D and in a thin periodic 3D slab, by running examples/kolmogorov/in.kolmogorov at reduced
// resolution: steady profiles, start-up at the paper's three Weissenberg numbers, Newtonian
// flow in 3D.
//
// Where the errors come from (doc/Howto_sdpd_ve_validation.rst): (1) resolution. On the lattice, the SPH velocity
// gradient of sin(ky) is q k cos(ky) and the SPH viscous term is p times the continuum one, with
// lattice sums q, p < 1 that approach 1 as (kh)^2 (lattice_factors below); (2) the background
// pressure of the paper's ideal-gas solvent, P = cs^2 rho = 1, acting on the lattice as its rows
// slide past each other: a slow drift of U proportional to cs^2 t / eta (measured), absent with a
// Tait solvent whose pressure vanishes at the lattice density. With that solvent the runs follow
// the closed forms with eta -> p eta, G -> q^2 G, C -> q C to 1e-4.
#include "closed_forms.h"
#include "lammps_fixture.h"

#include "fix.h"

#include <complex>
#include <fstream>
#include <map>
#include <sstream>

#ifndef SDPD_VE_EXAMPLES_DIR
#error "SDPD_VE_EXAMPLES_DIR must name the examples directory"
#endif

using namespace SDPDVETest;

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

// Fluid of Howto_sdpd_ve §6.4 with unit density and box: viscosity eta, polymer modulus G = n kB T,
// relaxation time tau, k = 2 pi.
struct Kolmogorov {
  double eta, G, tau, v0;
  double k = kTwoPi, rho = 1.0;
  double g0() const { return v0 * k * k * (eta + G * tau) / rho; }
  // Eqs. 67-68: U(t), and C(t) = (rho g0 - eta k^2 U - rho U') / (G k) (complex roots cover the
  // underdamped case)
  std::pair<double, double> startup(double t) const
  {
    using cd = std::complex<double>;
    const double gam = tau * eta * k * k + rho;
    const cd sq = std::sqrt(cd(gam * gam - 4.0 * rho * tau * k * k * (eta + G * tau)));
    const cd a1 = (-gam + sq) / (2.0 * tau * rho), a2 = (-gam - sq) / (2.0 * tau * rho);
    const cd c1 = (2.0 * tau * rho * g0() - v0 * (gam + sq)) / (2.0 * sq), c2 = -c1 - v0;
    const double u = (c1 * std::exp(a1 * t) + c2 * std::exp(a2 * t)).real() + v0;
    const double du = (c1 * a1 * std::exp(a1 * t) + c2 * a2 * std::exp(a2 * t)).real();
    return {u, (rho * g0() - eta * k * k * u - rho * du) / (G * k)};
  }
  bool underdamped() const
  {
    const double gam = tau * eta * k * k + rho;
    return gam * gam < 4.0 * rho * tau * k * k * (eta + G * tau);
  }
};

// Amplitudes of a profile f(y) sampled at n equally spaced bin centres over one period:
// f = mean + s sin ky + c cos ky + c2 cos 2ky + residual (the modes are orthogonal on such a grid).
struct Modes {
  double mean = 0, s = 0, c = 0, c2 = 0, rms_residual = 0;
};
Modes fourier_modes(const std::vector<double> &y, const std::vector<double> &f)
{
  const double n = y.size(), k = kTwoPi;
  Modes m;
  for (size_t i = 0; i < y.size(); ++i) {
    m.mean += f[i] / n;
    m.s += 2.0 * f[i] * std::sin(k * y[i]) / n;
    m.c += 2.0 * f[i] * std::cos(k * y[i]) / n;
    m.c2 += 2.0 * f[i] * std::cos(2.0 * k * y[i]) / n;
  }
  for (size_t i = 0; i < y.size(); ++i) {
    const double r = f[i] - m.mean - m.s * std::sin(k * y[i]) - m.c * std::cos(k * y[i]) -
        m.c2 * std::cos(2.0 * k * y[i]);
    m.rms_residual += r * r / n;
  }
  m.rms_residual = std::sqrt(m.rms_residual);
  return m;
}

}    // namespace

class KolmogorovTest : public LammpsTest {
 protected:
  struct Sample {
    double t, U, C;
  };
  std::vector<Sample> series;
  // profile at the end of the run, one row per bin: y, v_x, c_xx, c_yy, c_xy
  std::vector<double> y, vx, cxx, cyy, cxy;

  // Runs in.kolmogorov with the given index variables (every physical parameter is passed, so
  // the example's defaults do not enter); reads back the time series U(t), C(t) and the final
  // profiles of its fix ave/chunk.
  void run_example(const std::string &name, const std::map<std::string, std::string> &vars)
  {
    for (const auto &kv : vars) cmd(fmt::format("variable {} index {}", kv.first, kv.second));
    const std::string file = name + "_series.dat";
    cmds({"variable series index " + file, "variable profile index " + name + "_profile.dat"});
    lmp->input->file(SDPD_VE_EXAMPLES_DIR "/kolmogorov/in.kolmogorov");
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream w(line);
      Sample s;
      w >> s.t >> s.U >> s.C;
      series.push_back(s);
    }
    auto fix = lmp->modify->get_fix_by_id("profile");
    for (int i = 0; i < fix->size_array_rows; ++i) {
      y.push_back(fix->compute_array(i, 0));
      vx.push_back(fix->compute_array(i, 2));
      cxx.push_back(fix->compute_array(i, 3));
      cyy.push_back(fix->compute_array(i, 4));
      cxy.push_back(fix->compute_array(i, 5));
    }
  }
  Modes vx_modes() const { return fourier_modes(y, vx); }
  Modes cxy_modes() const { return fourier_modes(y, cxy); }
  Modes cxx_minus_one_modes() const
  {
    std::vector<double> d(cxx.size());
    for (size_t i = 0; i < cxx.size(); ++i) d[i] = cxx[i] - 1.0;
    return fourier_modes(y, d);
  }
  // max |U - U_exact| / max |U_exact| and the same for C over the time series; exact(t) = {U, C}
  template <typename Exact> std::pair<double, double> startup_errors(Exact exact) const
  {
    double err_u = 0, err_c = 0, max_u = 0, max_c = 0;
    for (const auto &s : series) {
      const auto [u, c] = exact(s.t);
      err_u = std::fmax(err_u, std::fabs(s.U - u));
      err_c = std::fmax(err_c, std::fabs(s.C - c));
      max_u = std::fmax(max_u, std::fabs(u));
      max_c = std::fmax(max_c, std::fabs(c));
    }
    return {err_u / max_u, err_c / max_c};
  }
};

// ---- steady profiles (Eqs. 65-66; Figs. 4-6) ----------------------------------------------
// tau = 2, G = 0.01 (eta_p = eta_s), nu = 0.02, v0 = 2e-4 (the paper's We = 4e-4), started from
// the closed-form profiles (sdpd/ve/set with atom-style variables) and run 10 time units: the
// momentum-stress modes decay at gamma/(2 tau rho) = 0.65 and c_xx at 1/tau = 0.5, so what is
// left of the difference between the continuum and the discrete steady state (a few percent) is
// below 1e-4. 2D: 30 across; 3D: 20 across, 4 layers; h = 1.5 dr.

class KolmogorovSteady : public KolmogorovTest, public ::testing::WithParamInterface<int> {
 protected:
  const Kolmogorov fluid{0.02, 0.01, 2.0, 2e-4};
  int dim() const { return GetParam(); }
  int across() const { return dim() == 2 ? 30 : 20; }
  void run(const std::string &eos)
  {
    run_example(fmt::format("steady{}d_{}", dim(), eos),
                {{"dim", std::to_string(dim())},
                 {"N", std::to_string(across())},
                 {"Nz", "4"},
                 {"hfac", "1.5"},
                 {"tau", "2.0"},
                 {"G", "0.01"},
                 {"nu", "0.02"},
                 {"v0", "2e-4"},
                 {"zeta", "0.0"},
                 {"eos", eos},
                 {"start", "steady"},
                 {"tend", "10"}});
  }
};

TEST_P(KolmogorovSteady, ProfilesFollowClosedForm)
{
  // The paper's ideal-gas solvent. Measured at the end (2D / 3D): v_x sin amplitude / v0 =
  // 1.0121 / 1.0741, c_xy cos amplitude / (tau v0 k) = 0.9917 / 1.0189, c_xx - 1 mean and
  // cos 2ky amplitude / (tau v0 k)^2 = 0.9863 / 1.0364. The lattice factors predict +3.0% / +6.6%
  // for v_x, +0.6% / +1.3% for c_xy and +1.2% / +2.6% for c_xx (resolution, kh = 0.31 / 0.47); the
  // rest is the background-pressure drift. Bounds, about 1.5 x measured: v_x 2% / 11%, c_xy
  // 1.5% / 3%, c_xx 2.5% / 6%. A missing polymer stress doubles v_x, tau wrong by 2 changes c_xy
  // by 2 and c_xx by 4, a transposed kappa gives c_yy != 1.
  run("ideal");
  const double wk = fluid.tau * fluid.v0 * fluid.k;
  const Modes mv = vx_modes(), mc = cxy_modes(), mx = cxx_minus_one_modes();
  const bool d2 = dim() == 2;
  EXPECT_NEAR(mv.s / fluid.v0, 1.0, d2 ? 0.02 : 0.11);
  EXPECT_NEAR(mc.c / wk, 1.0, d2 ? 0.015 : 0.03);
  EXPECT_NEAR(mx.mean / (wk * wk), 1.0, d2 ? 0.025 : 0.06);
  EXPECT_NEAR(mx.c2 / (wk * wk), 1.0, d2 ? 0.025 : 0.06);
  // shape: the other modes and the residual are round-off-small (measured < 1e-4 of v0)
  EXPECT_LT(std::fabs(mv.c) + std::fabs(mv.mean) + mv.rms_residual, 1e-3 * fluid.v0);
  EXPECT_LT(std::fabs(mc.s) + std::fabs(mc.mean) + mc.rms_residual, 1e-3 * wk);
  for (double c : cyy) EXPECT_NEAR(c, 1.0, 0.01 * wk * wk);
  RecordProperty("vx_amplitude_ratio", fmt::format("{:.5f}", mv.s / fluid.v0));
  RecordProperty("cxy_amplitude_ratio", fmt::format("{:.5f}", mc.c / wk));
  RecordProperty("cxx_mean_ratio", fmt::format("{:.5f}", mx.mean / (wk * wk)));
  RecordProperty("cxx_cos2_ratio", fmt::format("{:.5f}", mx.c2 / (wk * wk)));
}

TEST_P(KolmogorovSteady, DiscreteOperatorsFollowLatticeSums)
{
  // A Tait solvent (P = 0 at rho = 1, so no background pressure): the steady state is then that
  // of the continuum equations with the lattice transfer factors, eta -> p eta, G -> q^2 G:
  // U = v0 (eta + G tau) / (p eta + q^2 G tau), C = q tau k U, c_xx - 1 = 2 C^2 cos^2 ky. This is
  // the discrete model's own steady state, computed from the kernel alone. Measured: U, C, c_xx
  // within 2e-5, 8e-5, 2.7e-4 of it (2D) and 8e-5, 6e-5, 1.1e-4 (3D; c_xx: its relaxation, e^-5
  // of the start offset); the continuum values differ by 0.6-3% (2D) and 1.3-6.6% (3D). Checked
  // to 1e-3: an error in any discrete operator (density normalisation, friction coefficients a, b
  // (3D: b = a = 5 eta/3), stress symmetrisation) shows at the percent level.
  run("tait");
  const auto [q, p] = lattice_factors(across(), 1.5, dim());
  const double u =
      fluid.v0 * (fluid.eta + fluid.G * fluid.tau) / (p * fluid.eta + q * q * fluid.G * fluid.tau);
  const double c = q * fluid.tau * fluid.k * u;
  const Modes mv = vx_modes(), mc = cxy_modes(), mx = cxx_minus_one_modes();
  EXPECT_NEAR(mv.s / u, 1.0, 1e-3) << "q " << q << " p " << p;
  EXPECT_NEAR(mc.c / c, 1.0, 1e-3) << "q " << q << " p " << p;
  EXPECT_NEAR(mx.mean / (c * c), 1.0, 1e-3);
  EXPECT_NEAR(mx.c2 / (c * c), 1.0, 1e-3);
  RecordProperty("q", fmt::format("{:.5f}", q));
  RecordProperty("p", fmt::format("{:.5f}", p));
  RecordProperty("vx_vs_lattice", fmt::format("{:.2e}", mv.s / u - 1));
  RecordProperty("cxy_vs_lattice", fmt::format("{:.2e}", mc.c / c - 1));
  RecordProperty("cxx_vs_lattice", fmt::format("{:.2e}", mx.mean / (c * c) - 1));
}

INSTANTIATE_TEST_SUITE_P(Dimensions, KolmogorovSteady, ::testing::Values(2, 3));

// The paper's Figs. 4-6 are at We = 0.04 (tau = 200): the polymer carries 99% of the stress
// (eta_p = 100 eta_s), so v0 is the small difference between the body force and the elastic
// stress divergence, and c_xx relaxes only on tau = 200. 2D, 30 across, from the closed form, 15
// time units (decay rate of the momentum-stress modes 0.40: e^-6). Measured: v_x / v0 = 1.0505,
// c_xy / (tau v0 k) = 1.0231; the lattice factors predict +4.9% and +2.4%; bounds 7% and 3.5%.
// c_xx relaxes on tau = 200, so it stays near where the start transient put it (measured
// (c_xx - 1) / (tau v0 k)^2 = 1.0248 in the mean, bound 5%); its shape 1 + A (1 + cos 2ky), i.e.
// cos 2ky amplitude = mean, holds to 1e-5 (bound 1e-3).
TEST_F(KolmogorovTest, SteadyProfilesElastic2D)
{
  const Kolmogorov fluid{0.02, 0.01, 200.0, 2e-4};
  run_example("steady2d_tau200",
              {{"dim", "2"},
               {"N", "30"},
               {"hfac", "1.5"},
               {"tau", "200"},
               {"G", "0.01"},
               {"nu", "0.02"},
               {"v0", "2e-4"},
               {"zeta", "0.0"},
               {"eos", "ideal"},
               {"start", "steady"},
               {"tend", "15"}});
  const double wk = fluid.tau * fluid.v0 * fluid.k;
  const Modes mv = vx_modes(), mc = cxy_modes(), mx = cxx_minus_one_modes();
  EXPECT_NEAR(mv.s / fluid.v0, 1.0, 0.07);
  EXPECT_NEAR(mc.c / wk, 1.0, 0.035);
  EXPECT_NEAR(mx.c2 / mx.mean, 1.0, 1e-3);
  EXPECT_NEAR(mx.mean / (wk * wk), 1.0, 0.05);
  RecordProperty("vx_amplitude_ratio", fmt::format("{:.5f}", mv.s / fluid.v0));
  RecordProperty("cxy_amplitude_ratio", fmt::format("{:.5f}", mc.c / wk));
  RecordProperty("cxx_mean_ratio", fmt::format("{:.5f}", mx.mean / (wk * wk)));
  RecordProperty("cxx_cos2_over_mean", fmt::format("{:.5f}", mx.c2 / mx.mean));
}

// ---- start-up from rest at the paper's three Weissenberg numbers (Eqs. 67-68; Figs. 7-9) ------
// nu = 0.02, v0 = 2e-4, G = n kB T = 0.01 for every tau (the paper does not give it; this one
// gives its regimes: overdamped at tau = 0.02, underdamped at 2 and 200). h = 1.5 dr (at h = dr
// the square lattice under the ideal-gas background pressure is unstable, doc/Howto_sdpd_ve_validation.rst).
// Windows: tau = 0.02: t <= 4 (five viscous times 1/(nu k^2) = 1.27: U at 96% of v0), dt = tau/4
// (the trapezoidal relaxation step; measured change against dt = tau/10: 3e-4 in U, 6e-4 in C);
// tau = 2: t <= 10 (oscillation decays at 0.65); tau = 200: t <= 20 (decay rate 0.40; U peaks at
// 63 v0 and the rows slide by up to 0.047, 1.4 dr at 30 across). Errors: max |U - U_exact| / max |U_exact| and the
// same for C, over 200 samples of the window.

struct StartupCase {
  int dim;
  double tau, tend, dtau, tol_u, tol_c;
};

// particles across for a start-up case, and the variables of in.kolmogorov for its start from
// rest with the given solvent equation of state
int startup_particles(const StartupCase &sc)
{
  return sc.dim == 2 ? 30 : 20;
}
std::map<std::string, std::string> startup_variables(const StartupCase &sc, const std::string &eos)
{
  return {{"dim", std::to_string(sc.dim)},
          {"N", std::to_string(startup_particles(sc))},
          {"Nz", "4"},
          {"hfac", "1.5"},
          {"tau", fmt::format("{}", sc.tau)},
          {"G", "0.01"},
          {"nu", "0.02"},
          {"v0", "2e-4"},
          {"zeta", "0.0"},
          {"eos", eos},
          {"start", "rest"},
          {"dtau", fmt::format("{}", sc.dtau)},
          {"tend", fmt::format("{}", sc.tend)}};
}

class KolmogorovStartup :
    public KolmogorovTest,
    public ::testing::WithParamInterface<StartupCase> {};

TEST_P(KolmogorovStartup, FollowsEqs67And68)
{
  const StartupCase sc = GetParam();
  const Kolmogorov fluid{0.02, 0.01, sc.tau, 2e-4};
  run_example(fmt::format("startup{}d_tau{}", sc.dim, sc.tau), startup_variables(sc, "ideal"));
  ASSERT_GT(series.size(), 150u);
  const auto [err_u, err_c] = startup_errors([&](double t) {
    return fluid.startup(t);
  });
  EXPECT_GT(series.back().t, 0.99 * sc.tend);
  EXPECT_LT(err_u, sc.tol_u) << "tau " << sc.tau << " dim " << sc.dim;
  EXPECT_LT(err_c, sc.tol_c) << "tau " << sc.tau << " dim " << sc.dim;
  RecordProperty("regime", fluid.underdamped() ? "underdamped" : "overdamped");
  RecordProperty("U_rel_err", fmt::format("{:.4f}", err_u));
  RecordProperty("C_rel_err", fmt::format("{:.4f}", err_c));
}

// Tolerances: 1.5 x the measured error, which the lattice factors explain: 2D (30 across):
// tau = 0.02: U 0.6%, C 1.9% (C ~ q U, q = 0.976); tau = 2: U 2.3%, C 0.8%; tau = 200: U 5.3%,
// C 5.4% (mostly the background pressure on the sliding rows: 0.5% with a Tait solvent, below). 3D (20 across, kh = 0.47, q = 0.950): tau = 0.02: U 2.7%,
// C 2.8%; tau = 2: U 6.5%, C 1.9%; tau = 200: U 7.9%, C 5.2%. A missing or doubled polymer stress,
// or tau off by 2, moves U or C by tens of percent in each case.
INSTANTIATE_TEST_SUITE_P(Weissenberg, KolmogorovStartup,
                         ::testing::Values(StartupCase{2, 0.02, 4.0, 0.25, 0.01, 0.03},
                                           StartupCase{2, 2.0, 10.0, 0.02, 0.035, 0.013},
                                           StartupCase{2, 200.0, 20.0, 0.02, 0.08, 0.08},
                                           StartupCase{3, 0.02, 4.0, 0.25, 0.04, 0.042},
                                           StartupCase{3, 2.0, 10.0, 0.02, 0.10, 0.03},
                                           StartupCase{3, 200.0, 20.0, 0.02, 0.12, 0.08}));

// The same start-ups in 2D and 3D with a Tait solvent (no background pressure), against Eqs. 67-68 with
// the lattice factors (eta -> p eta, G -> q^2 G, C -> q C, same g0): this isolates what the
// resolution does from what the ideal-gas background pressure does. Measured max errors (U, C):
// tau = 0.02: 0.08%, 0.18%; tau = 2: 0.40%, 0.18%; tau = 200: 0.47%, 0.22% (the rows slide by
// 1.4 dr there); against the plain Eqs. 67-68 the same runs are off by 1.1-3.8%. 3D (20 across,
// slab of 4 layers): tau = 0.02: 0.08%, 0.18%; tau = 2: 0.56%, 0.25% (an independent check of a
// 3D cube start-up gave 0.56%, 0.25%); against the plain equations 2.7-6.5%. Bound 1%.
class KolmogorovStartupLattice :
    public KolmogorovTest,
    public ::testing::WithParamInterface<StartupCase> {};

TEST_P(KolmogorovStartupLattice, FollowsLatticeCorrectedEqs67And68)
{
  const StartupCase sc = GetParam();
  const Kolmogorov fluid{0.02, 0.01, sc.tau, 2e-4};
  const int n = startup_particles(sc);
  run_example(fmt::format("startup{}d_tait_tau{}", sc.dim, sc.tau), startup_variables(sc, "tait"));
  ASSERT_GT(series.size(), 150u);
  const std::pair<double, double> qp = lattice_factors(n, 1.5, sc.dim);
  const double q = qp.first, p = qp.second;    // plain variables: a lambda captures q below
  Kolmogorov lattice{p * fluid.eta, q * q * fluid.G, fluid.tau, 0.0};
  lattice.v0 =
      fluid.g0() * fluid.rho / (fluid.k * fluid.k * (lattice.eta + lattice.G * lattice.tau));
  const auto [err_u, err_c] = startup_errors([&](double t) {
    const auto [u, c_tilde] = lattice.startup(t);
    return std::make_pair(u, q * c_tilde);
  });
  EXPECT_LT(err_u, sc.tol_u) << "tau " << sc.tau << " dim " << sc.dim;
  EXPECT_LT(err_c, sc.tol_c) << "tau " << sc.tau << " dim " << sc.dim;
  RecordProperty("U_rel_err", fmt::format("{:.4f}", err_u));
  RecordProperty("C_rel_err", fmt::format("{:.4f}", err_c));
}

INSTANTIATE_TEST_SUITE_P(Weissenberg, KolmogorovStartupLattice,
                         ::testing::Values(StartupCase{2, 0.02, 4.0, 0.25, 0.01, 0.01},
                                           StartupCase{2, 2.0, 10.0, 0.02, 0.01, 0.01},
                                           StartupCase{2, 200.0, 20.0, 0.02, 0.01, 0.01},
                                           StartupCase{3, 0.02, 4.0, 0.25, 0.01, 0.01},
                                           StartupCase{3, 2.0, 10.0, 0.02, 0.01, 0.01}));

// ---- Newtonian Kolmogorov flow in 3D (N_p = 0; Howto_sdpd_ve §6.4 with n kB T = 0, §8) ---
// As NewtonianKolmogorov.SteadyAmplitude2D in test_flow.cpp, in a periodic slab of 4 layers:
// eta = 0.1, cs = 1, v0 = 0.01, h = 1.5 dr, from the closed-form profile for two viscous times.
// 40 across (6400 particles, ~16 s; 60 across would take ~80 s). Measured
// v0 / (rho g0 / (eta k^2)) = 1.0075; the lattice factor 1/p predicts 1.0085 (the rest: the
// background-pressure drift); bound 0.3% around the lattice prediction (a friction 2% off moves
// the ratio by 1.7%). The ratio is 1/(effective viscosity / eta): errors in
// the 3D friction coefficients (a = b = 5 eta/3) or in the kernel normalisation show directly.
TEST_F(KolmogorovTest, NewtonianSteadyAmplitude3D)
{
  const int n = 40;
  const double eta = 0.1, v0 = 0.01, k = kTwoPi;
  const double tend = 2.0 / (eta * k * k);
  run_example("newtonian3d",
              {{"dim", "3"},
               {"N", std::to_string(n)},
               {"Nz", "4"},
               {"hfac", "1.5"},
               {"G", "0"},
               {"tau", "1"},
               {"nu", fmt::format("{}", eta)},
               {"v0", fmt::format("{}", v0)},
               {"zeta", "0.0"},
               {"eos", "ideal"},
               {"start", "steady"},
               {"tend", fmt::format("{}", tend)}});
  const double ratio = vx_modes().s / v0;
  const double p = lattice_factors(n, 1.5, 3).second;
  EXPECT_NEAR(ratio, 1.0 / p, 0.003);
  RecordProperty("amplitude_ratio", fmt::format("{:.5f}", ratio));
  RecordProperty("lattice_prediction", fmt::format("{:.5f}", 1.0 / p));
}
