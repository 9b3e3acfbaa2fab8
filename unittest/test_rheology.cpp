// [validation] Rheometry with the stress output (Howto_sdpd_ve §12, §16): small-amplitude
// oscillatory shear by examples/microrheology/in.saos at reduced resolution, G'(omega) and
// G''(omega) against Oldroyd-B (Howto_sdpd_ve §6.5) in 2D and 3D, FENE-P at small amplitude
// against its linearised (Oldroyd-B) limit, and the solvent alone (G' = 0, G'' = eta omega).
//
// The moduli are fitted here, independently of tools/rheology/saos.py: least squares of
// sigma_xy(t) = gamma0 [G' sin(omega t) + G'' cos(omega t)] + s0 over the whole periods after the
// transient. Before the per-pair virial of sdpd_ve_virial.h (the old r_x f_y tally) the solvent
// part of G'' was missing in 2D: the 2D cases fail by about 1/11 of G'' at omega tau = 1 and by
// 90% at omega tau = 10.
#include "closed_forms.h"
#include "lammps_fixture.h"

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
  Moduli run_saos(const std::string &name, int dim, double wt, const std::string &model,
                  int n, int ncycle, double ttrans = 8.0)
  {
    restart_instance();
    const std::string file = name + ".dat";
    const std::map<std::string, std::string> vars = {
        {"dim", std::to_string(dim)}, {"N", std::to_string(n)}, {"hfac", "1.5"},
        {"wt", fmt::format("{}", wt)}, {"gamma0", fmt::format("{}", kGamma0)},
        {"tau", fmt::format("{}", kTau)}, {"G", fmt::format("{}", kG)},
        {"eta", fmt::format("{}", kEta)}, {"model", model}, {"bmax", "10"}, {"cs", "4.0"},
        {"eos", "tait"}, {"ncycle", std::to_string(ncycle)}, {"ttrans", fmt::format("{}", ttrans)},
        {"nper", "400"}, {"out", file}};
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
    RecordProperty(fmt::format("dim{}_wt{}_nonaffine", dim, wt), fmt::format("{:.3g}", m.nonaffine));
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
  // sqrt(12)); the box average is still G* gamma(t) (linear response, Howto_sdpd_ve §16).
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
