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

// [validation] Rheometry with the stress output (Howto_sdpd_ve §12, §15): small-amplitude
// oscillatory shear by examples/microrheology/in.saos at reduced resolution, G'(omega) and
// G''(omega) against Oldroyd-B (Howto_sdpd_ve §6.5) in 2D and 3D, FENE-P at small amplitude
// against its linearised (Oldroyd-B) limit, and the solvent alone (G' = 0, G'' = eta omega).
//
// Green-Kubo at rest (examples/microrheology/in.greenkubo, 3D, thermal noise in momentum and
// conformation): G(t) from the autocorrelation of the box stress, against G exp(-t / tau) and
// eta0 = eta_s + G tau.
//
// The moduli are fitted here, independently of tools/rheology/saos.py: least squares of
// sigma_xy(t) = gamma0 [G' sin(omega t) + G'' cos(omega t)] + s0 over the whole periods after the
// transient. Before the per-pair virial of sdpd_ve_virial.h (the old r_x f_y tally) the solvent
// part of G'' was missing in 2D: the 2D cases fail by about 1/11 of G'' at omega tau = 1 and by
// 90% at omega tau = 10.
#include "closed_forms.h"
#include "lammps_fixture.h"

#include "domain.h"
#include "update.h"
#include "variable.h"

#include "fix.h"

#include <fstream>
#include <map>
#include <sstream>

#ifndef SDPD_VE_EXAMPLES_DIR
#error "SDPD_VE_EXAMPLES_DIR must name the examples directory"
#endif

using namespace SDPDVETest;

namespace {

// the fluid of in.saos's defaults, passed explicitly: G = 1, tau = 1, eta_s = 0.1 (beta = 1/11)
constexpr double kG = 1.0, kTau = 1.0, kEta = 0.1, kGamma0 = 0.01;

struct Moduli {
  double storage = 0.0, loss = 0.0;    // G', G''
  double nonaffine = 0.0;              // max rms deviation from homogeneous shear / (gamma0 w L)
  int periods = 0;
};

// Least squares of s(t) = a sin(wt) + b cos(wt) + c on the samples with t0 <= t < t1.
Moduli fit_moduli(const std::vector<std::array<double, 4>> &rows, double omega, double t0,
                  double t1)
{
  double m[3][3] = {}, r[3] = {};
  double nonaffine = 0.0;
  for (const auto &row : rows) {
    if (row[0] < t0 - 1e-9 || row[0] >= t1 - 1e-9) continue;
    const double basis[3] = {std::sin(omega * row[0]), std::cos(omega * row[0]), 1.0};
    for (int i = 0; i < 3; i++) {
      r[i] += basis[i] * row[2];
      for (int j = 0; j < 3; j++) m[i][j] += basis[i] * basis[j];
    }
    nonaffine = std::max(nonaffine, row[3]);
  }
  // Cramer's rule on the 3 x 3 normal equations
  auto det3 = [](const double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
        a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
        a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  const double d = det3(m);
  double coef[2];
  for (int k = 0; k < 2; k++) {
    double a[3][3];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) a[i][j] = (j == k ? r[i] : m[i][j]);
    coef[k] = det3(a) / d;
  }
  Moduli out;
  out.storage = coef[0] / kGamma0;
  out.loss = coef[1] / kGamma0;
  out.nonaffine = nonaffine;
  return out;
}

std::pair<double, double> oldroyd_b(double omega)
{
  const double wt = omega * kTau;
  return {kG * wt * wt / (1.0 + wt * wt), kEta * omega + kG * wt / (1.0 + wt * wt)};
}

class OscillatoryShear : public LammpsTest {
 protected:
  // Runs in.saos with these variables and fits its series over the measured periods.
  Moduli run_saos(const std::string &name, int dim, double wt, const std::string &model, int n,
                  int ncycle, double ttrans = 8.0)
  {
    restart_instance();
    const std::string file = name + ".dat";
    const std::map<std::string, std::string> vars = {{"dim", std::to_string(dim)},
                                                     {"N", std::to_string(n)},
                                                     {"hfac", "1.5"},
                                                     {"wt", fmt::format("{}", wt)},
                                                     {"gamma0", fmt::format("{}", kGamma0)},
                                                     {"tau", fmt::format("{}", kTau)},
                                                     {"G", fmt::format("{}", kG)},
                                                     {"eta", fmt::format("{}", kEta)},
                                                     {"model", model},
                                                     {"bmax", "10"},
                                                     {"cs", "4.0"},
                                                     {"eos", "tait"},
                                                     {"ncycle", std::to_string(ncycle)},
                                                     {"ttrans", fmt::format("{}", ttrans)},
                                                     {"nper", "400"},
                                                     {"out", file}};
    for (const auto &kv : vars) cmd(fmt::format("variable {} index {}", kv.first, kv.second));
    lmp->input->file(SDPD_VE_EXAMPLES_DIR "/microrheology/in.saos");
    const double omega = wt / kTau, period = 2.0 * M_PI / omega;
    const int transient = static_cast<int>(std::ceil(ttrans * kTau / period));
    std::vector<std::array<double, 4>> rows;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream w(line);
      std::array<double, 4> row{};
      w >> row[0] >> row[1] >> row[2] >> row[3];
      rows.push_back(row);
    }
    EXPECT_FALSE(rows.empty()) << file;
    // the last sample may fall short of the end of the final period: fit the whole ones
    const double t_end = rows.empty() ? 0.0 : rows.back()[0];
    const int whole = static_cast<int>(std::floor((t_end - transient * period) / period + 1e-6));
    EXPECT_EQ(whole, ncycle) << file;
    Moduli m = fit_moduli(rows, omega, transient * period, (transient + whole) * period);
    m.periods = whole;
    return m;
  }

  void expect_oldroyd_b(const Moduli &m, double wt, int dim, double tol)
  {
    const auto [g1, g2] = oldroyd_b(wt / kTau);
    EXPECT_NEAR(m.storage / g1, 1.0, tol) << "G' dim " << dim << " omega tau " << wt;
    EXPECT_NEAR(m.loss / g2, 1.0, tol) << "G'' dim " << dim << " omega tau " << wt;
    RecordProperty(fmt::format("dim{}_wt{}_Gprime_rel_err", dim, wt),
                   fmt::format("{:.2e}", m.storage / g1 - 1.0));
    RecordProperty(fmt::format("dim{}_wt{}_Gsecond_rel_err", dim, wt),
                   fmt::format("{:.2e}", m.loss / g2 - 1.0));
    RecordProperty(fmt::format("dim{}_wt{}_nonaffine", dim, wt),
                   fmt::format("{:.3g}", m.nonaffine));
  }
};

}    // namespace

TEST_F(OscillatoryShear, OldroydB2D)
{
  // 20 across, h = 1.5 dr, 400 steps per period (or the sound limit). Measured: G' within
  // 0.24%, G'' within 0.8% (largest at omega tau = 10, where a phase error of omega dt / 2 per
  // step remains; the lattice's viscosity error is 0.3%, Howto_sdpd_ve §8). Required: 3%.
  // The fluid's inertia: at omega tau = 10 the shear wave's penetration depth
  // sqrt(2 eta0 / (rho omega)) is half the box and the velocity deviates from homogeneous shear
  // by about as much as the shear itself (nonaffine ~ 0.3, i.e. the whole gamma0 omega L /
  // sqrt(12)); the box average is still G* gamma(t) (linear response, Howto_sdpd_ve §15).
  for (double wt : {0.1, 1.0, 10.0}) {
    const Moduli m = run_saos(fmt::format("saos2d_wt{}", wt), 2, wt, "hookean", 20, wt < 1 ? 1 : 3);
    expect_oldroyd_b(m, wt, 2, 0.03);
    if (wt == 10.0) EXPECT_GT(m.nonaffine, 0.1) << "the shear waves should show at omega tau = 10";
  }
}

TEST_F(OscillatoryShear, SolventAlone2D)
{
  // Newtonian: G' = 0 and G'' = eta omega. G' measures what is not viscous: a phase error of
  // the sampling or an elastic response of the particle lattice to the strain (which the
  // ideal-gas solvent's background pressure gives, about 1.5e-2 G at cs = 4: in.saos uses the
  // Tait solvent, whose pressure vanishes at rest). |G'| within 1% of eta omega; G'' within 1%.
  for (double wt : {1.0, 10.0}) {
    const Moduli m = run_saos(fmt::format("saos2d_none_wt{}", wt), 2, wt, "none", 20, 3);
    const double loss = kEta * wt / kTau;
    EXPECT_NEAR(m.storage / loss, 0.0, 0.01) << "omega tau " << wt;
    EXPECT_NEAR(m.loss / loss, 1.0, 0.01) << "omega tau " << wt;
    RecordProperty(fmt::format("solvent_wt{}_Gprime_over_eta_omega", wt),
                   fmt::format("{:.2e}", m.storage / loss));
    RecordProperty(fmt::format("solvent_wt{}_Gsecond_rel_err", wt),
                   fmt::format("{:.2e}", m.loss / loss - 1.0));
  }
}

TEST_F(OscillatoryShear, FenePAtSmallAmplitudeIsOldroydB)
{
  // FENE-P linearised about rest: f = 1 + tr(dc)/b and tr(dc) = 0 to first order in shear, so
  // its G* is Oldroyd-B's; the difference is O(gamma0^2 / b) = 1e-5. Compared with the
  // Oldroyd-B run (same discretisation) to 1e-3 and with the closed form to 3%.
  const double wt = 1.0;
  const Moduli fenep = run_saos("saos2d_fenep", 2, wt, "fenep", 20, 3);
  const Moduli hookean = run_saos("saos2d_hookean", 2, wt, "hookean", 20, 3);
  EXPECT_NEAR(fenep.storage / hookean.storage, 1.0, 1e-3);
  EXPECT_NEAR(fenep.loss / hookean.loss, 1.0, 1e-3);
  expect_oldroyd_b(fenep, wt, 2, 0.03);
}

TEST_F(OscillatoryShear, OldroydB3D)
{
  // 8 across, h = 1.5 dr (the 3D lattice's b-moment is 1.7% low, Howto_sdpd_ve §8, a part of the
  // solvent's G''). At omega tau = 10 the polymer's start-up transient is 0.1 of the periodic
  // response, so 6 tau of transient leave 2.5e-4. Required: 3%.
  for (double wt : {1.0, 10.0}) {
    const Moduli m = run_saos(fmt::format("saos3d_wt{}", wt), 3, wt, "hookean", 8, 2, 6.0);
    expect_oldroyd_b(m, wt, 3, 0.03);
  }
}

// ---------------------------------------------------------------------------------------------
// Green-Kubo: in.greenkubo's fix ave/correlate (running average over the run) of the five stress
// components whose autocorrelation is (kB T / V) G(t) in an isotropic fluid.
class GreenKubo : public LammpsTest {
 protected:
  struct Result {
    double g_p = 0.0, tau_p = 0.0, eta0 = 0.0, g_first_lag = 0.0;
  };
  // fluid: G = 1, tau = 0.25, eta_s = 0.025 (eta0 = 0.275), Np = 100 (thermal velocity gradients
  // over a particle ~ 0.2 / tau: the conformation stays near linear response), 7^3 particles,
  // h = dr, ideal-gas solvent cs = 2, dt = 0.02 tau; stress flux (pair_sdpd_ve.rst)
  static constexpr double kTauGK = 0.25, kEtaGK = 0.025;
  Result run_gk(const std::string &model, double trun, unsigned seed)
  {
    restart_instance();
    const std::map<std::string, std::string> vars = {{"N", "7"},
                                                     {"hfac", "1.0"},
                                                     {"model", model},
                                                     {"G", "1.0"},
                                                     {"Np", "100"},
                                                     {"tau", fmt::format("{}", kTauGK)},
                                                     {"eta", fmt::format("{}", kEtaGK)},
                                                     {"cs", "2.0"},
                                                     {"eos", "ideal"},
                                                     {"stress", "flux"},
                                                     {"trun", fmt::format("{}", trun)},
                                                     {"tequil", "5.0"},
                                                     {"tcorr", "1.5"},
                                                     {"seed", std::to_string(seed)},
                                                     {"out", "gk_" + model + ".dat"}};
    for (const auto &kv : vars) cmd(fmt::format("variable {} index {}", kv.first, kv.second));
    lmp->input->file(SDPD_VE_EXAMPLES_DIR "/microrheology/in.greenkubo");
    auto *fix = lmp->modify->get_fix_by_id("gk");
    EXPECT_NE(fix, nullptr);
    const double kT = lmp->input->variable->compute_equal("v_kT");
    const double volume = lmp->domain->xprd * lmp->domain->yprd * lmp->domain->zprd;
    const double dt = lmp->update->dt;
    const int nlag = fix->size_array_rows;
    std::vector<double> t(nlag), g(nlag);
    for (int k = 0; k < nlag; k++) {
      t[k] = fix->compute_array(k, 0) * dt;
      double sum = 0.0;
      for (int c = 0; c < 5; c++) sum += fix->compute_array(k, 2 + c);
      g[k] = volume / kT * sum / 5.0;
    }
    // slow part: least squares of ln G over 0.3 tau ... 3 tau (the solvent's fast part has decayed
    // by 0.3 tau: its lag-0 white part is over at the first lag)
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (int k = 0; k < nlag; k++) {
      if (t[k] < 0.3 * kTauGK - 1e-12 || t[k] > 3.0 * kTauGK || g[k] <= 0.0) continue;
      const double y = std::log(g[k]);
      sx += t[k], sy += y, sxx += t[k] * t[k], sxy += t[k] * y, n++;
    }
    EXPECT_GT(n, 10);
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    const double intercept = (sy - slope * sx) / n;
    Result r;
    r.g_p = std::exp(intercept);
    r.tau_p = -1.0 / slope;
    // trapezoid from lag 0 (its white part counts half, as in the Helfand form) + fitted tail
    for (int k = 0; k < nlag; k++) r.eta0 += (k == 0 ? 0.5 : 1.0) * dt * g[k];
    r.eta0 += r.g_p * r.tau_p * std::exp(-t.back() / r.tau_p);
    r.g_first_lag = nlag > 1 ? g[1] : 0.0;
    return r;
  }
};

TEST_F(GreenKubo, TensorNoiseRelaxationModulus)
{
  // 2000 tau of sampling (1e5 steps): from the spread of the five components, each lag of G(t) is
  // known to about 3% (1 sigma) and the fitted G_p, tau_p to 2-3%. Required (issue): G(0) and tau
  // within 10%, eta0 within 10%. Measured: G_p = 1.029 G, tau_p = 0.968 tau, eta0 = 0.986 of
  // eta_s + G tau. The solvent's part of eta0 (0.022 of 0.275 here) comes out 0.87 eta_s at
  // h = dr in a Newtonian run (Howto_sdpd_ve §15).
  const Result r = run_gk("tensor", 2000.0, 9137);
  EXPECT_NEAR(r.g_p / 1.0, 1.0, 0.10);
  EXPECT_NEAR(r.tau_p / kTauGK, 1.0, 0.10);
  EXPECT_NEAR(r.eta0 / (kEtaGK + 1.0 * kTauGK), 1.0, 0.10);
  RecordProperty("tensor_Gp_over_G", fmt::format("{:.4f}", r.g_p));
  RecordProperty("tensor_taup_over_tau", fmt::format("{:.4f}", r.tau_p / kTauGK));
  RecordProperty("tensor_eta0_rel", fmt::format("{:.4f}", r.eta0 / (kEtaGK + kTauGK)));
}

TEST_F(GreenKubo, EigenNoiseMissesStressFluctuations)
{
  // The paper's eigenvalue noise has no orientational noise: at rest the eigenvectors move only
  // with the thermal velocity gradient, so the stress fluctuates less than fluctuation-
  // dissipation requires. Measured: G_p = 0.45 G (tau_p = 0.97 tau) at Np = 100, 0.58 G at
  // Np = 10. Checked: G_p below 0.75 G (the tensor model's value is 1 within 10%), over 1000 tau.
  const Result r = run_gk("eigen", 1000.0, 9137);
  EXPECT_LT(r.g_p, 0.75);
  EXPECT_GT(r.g_p, 0.1);
  RecordProperty("eigen_Gp_over_G", fmt::format("{:.4f}", r.g_p));
  RecordProperty("eigen_taup_over_tau", fmt::format("{:.4f}", r.tau_p / kTauGK));
}
