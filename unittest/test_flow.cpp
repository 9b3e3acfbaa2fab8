// Validation of pair sdpd/ve + fix sdpd/ve against the closed forms of Howto_sdpd_ve §6.
// Tolerances: see each test; they follow from the kernel resolution (Howto_sdpd_ve §8) and are
// far above the time-discretisation error (second order, ~1e-5 here).
#include "lammps_fixture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

using namespace SDPDVETest;

namespace {
// the rows of a per-atom array of the owned atoms, by atom ID (one rank)
template <int N>
std::map<LAMMPS_NS::tagint, std::array<double, N>> by_tag(LAMMPS_NS::LAMMPS *lmp, double **array)
{
  std::map<LAMMPS_NS::tagint, std::array<double, N>> rows;
  for (int i = 0; i < lmp->atom->nlocal; ++i)
    std::copy(array[i], array[i] + N, rows[lmp->atom->tag[i]].begin());
  return rows;
}
}    // namespace

// ---- 1. homogeneous start-up of shear under Lees-Edwards (Howto_sdpd_ve §6.2) ----------------

class ShearStartupFlow : public LammpsTest, public ::testing::WithParamInterface<int> {};

TEST_P(ShearStartupFlow, ConformationFollowsClosedForm)
{
  // rho = 1, cs = 1, nu = 1, tau = 1 (the paper's shear runs), 10 particles across, h = 1.5 dr.
  // The velocity gradient of the linear profile is exact on the initial lattice; as the lattice
  // shears (strain 2 Wi at t = 2 tau, remapped by flip) its discrete second moment departs from 1
  // (measured: c_xy and N1 within 0.06% in 2D and 3D); the time error is ~1e-5. Checked to 0.5%
  // for c_xy and N1, 1e-3 for c_yy: a transposed kappa flips N1, a wrong factor 2 in kappa
  // doubles c_xy. 3D: a slab of 4 layers (homogeneous shear has no z dependence).
  const int dim = GetParam();
  const int n = 10;
  const double dr = 1.0 / n, h = 1.5 * dr, tau = 1.0, dt = 0.0025, t_end = 2.0;
  for (double wi : {0.1, 0.3, 0.5}) {
    restart_instance();
    cmds(lattice_box(dim, n, true, dim == 3 ? 4 : 0));
    const double rate = wi / tau;
    // polymer modulus G = Np d kT = 0.01 (eta_p = 0.01 eta_s): uniform in homogeneous shear, it
    // exerts no force; a larger G only tightens the elastic-wave timestep limit
    const double kT = 0.01 / (10.0 * std::pow(n, dim));
    cmds({fmt::format("pair_style sdpd/ve temperature {}", kT),
          fmt::format("pair_coeff * * {} viscosity 1.0 eos ideal 1.0 polymer hookean 10 {}", h,
                      tau),
          fmt::format("velocity all ramp vx 0.0 {} y 0.0 1.0 units box", rate),
          fmt::format("fix shear all deform 1 xy erate {} remap v flip yes", rate),
          "fix integrate all sdpd/ve", fmt::format("timestep {}", dt),
          "compute c all property/atom cxx cyy cxy", "compute cxx all reduce ave c_c[1]",
          "compute cyy all reduce ave c_c[2]", "compute cxy all reduce ave c_c[3]",
          fmt::format("run {}", static_cast<int>(std::lround(t_end / dt)))});
    const double e = std::exp(-t_end / tau);
    const double cxy_exact = wi * (1.0 - e);
    const double n1_exact = 2.0 * wi * wi * (1.0 - (1.0 + t_end / tau) * e);
    const double cxx = global_scalar(lmp, "cxx"), cyy = global_scalar(lmp, "cyy"),
                 cxy = global_scalar(lmp, "cxy");
    EXPECT_NEAR(cxy, cxy_exact, 0.005 * cxy_exact) << "Wi " << wi << " dim " << dim;
    EXPECT_NEAR(cxx - cyy, n1_exact, 0.005 * n1_exact) << "Wi " << wi << " dim " << dim;
    EXPECT_NEAR(cyy, 1.0, 1e-3) << "Wi " << wi << " dim " << dim;
    RecordProperty(fmt::format("Wi{}_cxy_rel_err", wi), fmt::format("{:.4f}", cxy / cxy_exact - 1));
    RecordProperty(fmt::format("Wi{}_N1_rel_err", wi),
                   fmt::format("{:.4f}", (cxx - cyy) / n1_exact - 1));
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, ShearStartupFlow, ::testing::Values(2, 3));

// The velocity gradient of a Newtonian isothermal fluid is computed only for output. With compute
// property/atom asking for it, it equals the one of the same flow of an Oldroyd-B fluid, which
// always computes it (at c = 1 the polymer exerts no force, so the first step is the same); and
// kappa_xy is the shear rate within the lattice-sum error of h = 1.5 dr (measured, relative:
// 1.5e-6 in 2D, 3.4e-4 in 3D; 1e-3 allowed). Without such a compute the pair skips it and it
// stays 0.
TEST_P(ShearStartupFlow, NewtonianVelocityGradientOnRequest)
{
  const int dim = GetParam();
  const int n = 10;
  const double rate = 0.3;
  auto kappa_after_one_step = [&](const std::string &polymer, bool requested) {
    restart_instance();
    cmds(lattice_box(dim, n, true, dim == 3 ? 4 : 0));
    cmds({"pair_style sdpd/ve temperature 1.0e-3",
          "pair_coeff * * 0.15 viscosity 1.0 eos ideal 1.0 polymer " + polymer,
          fmt::format("velocity all ramp vx 0.0 {} y 0.0 1.0 units box", rate),
          fmt::format("fix shear all deform 1 xy erate {} remap v flip yes", rate),
          "fix integrate all sdpd/ve", "timestep 1.0e-6"});
    if (requested) cmd("compute k all property/atom kxy kyx");
    cmd("run 1");
    auto av = dynamic_cast<LAMMPS_NS::AtomVecSDPDVE *>(lmp->atom->avec);
    return std::make_pair(by_tag<9>(lmp, av->kappa), by_tag<3>(lmp, lmp->atom->f));
  };
  const auto oldroyd = kappa_after_one_step("hookean 10 1.0", false).first;
  const auto [requested, forces_requested] = kappa_after_one_step("none", true);
  const auto [skipped, forces_skipped] = kappa_after_one_step("none", false);
  ASSERT_EQ(requested.size(), oldroyd.size());
  for (const auto &[tag, k] : oldroyd) {
    for (int c = 0; c < 9; ++c) {
      EXPECT_NEAR(requested.at(tag)[c], k[c], 1e-14) << "dim " << dim << " component " << c;
      EXPECT_EQ(skipped.at(tag)[c], 0.0) << "dim " << dim;
    }
    EXPECT_NEAR(k[1], rate, 1e-3 * rate) << "dim " << dim;
    // without kappa the force row takes the stress as isotropic (one number per neighbour):
    // the same forces as the full stress tensor of the run that computes kappa, to the
    // round-off of the pair terms (pressure over h, O(10), ~1e-15; the sums cancel to ~1e-10
    // on this lattice, so a relative test would be meaningless)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(forces_skipped.at(tag)[c], forces_requested.at(tag)[c], 1e-14) << "dim " << dim;
  }
}

// fix adapt changes the viscosity through extract(). The forces of a shear wave after the
// viscosity was adapted from 1 to 2 (with a force computation at 1 before, so that the pair's
// per type pair constants must be updated by fix adapt's reinit) equal those of a fresh run at
// 2, to round-off.
TEST_P(ShearStartupFlow, FixAdaptViscosity)
{
  const int dim = GetParam();
  auto forces = [&](double eta, bool adapt) {
    restart_instance();
    cmds(lattice_box(dim, 10, true, dim == 3 ? 4 : 0));
    cmds({"pair_style sdpd/ve temperature 1.0e-3",
          fmt::format("pair_coeff * * 0.15 viscosity {} eos ideal 1.0", eta),
          "variable vx atom 0.1*sin(2*PI*y)", "velocity all set v_vx 0.0 0.0",
          "fix integrate all sdpd/ve", "run 0"});
    if (adapt)
      cmds({"variable eta equal 2.0", "fix a all adapt 1 pair sdpd/ve viscosity * * v_eta",
            "run 0"});
    return by_tag<3>(lmp, lmp->atom->f);
  };
  const auto direct = forces(2.0, false);
  const auto adapted = forces(1.0, true);
  const auto other = forces(1.0, false);
  double adapt_difference = 0.0, viscosity_effect = 0.0, scale = 0.0;
  for (const auto &[tag, f] : direct)
    for (int c = 0; c < 3; ++c) {
      adapt_difference = std::max(adapt_difference, std::fabs(adapted.at(tag)[c] - f[c]));
      viscosity_effect = std::max(viscosity_effect, std::fabs(other.at(tag)[c] - f[c]));
      scale = std::max(scale, std::fabs(f[c]));
    }
  EXPECT_LT(adapt_difference, 1e-12 * scale) << "dim " << dim;
  EXPECT_GT(viscosity_effect, 0.1 * scale) << "dim " << dim;    // the viscosity matters here
}

// ---- 5. Newtonian Kolmogorov flow (Howto_sdpd_ve §6.4 with N_p = 0, §8) --------------

class NewtonianKolmogorov : public LammpsTest,
                            public ::testing::WithParamInterface<std::pair<double, double>> {};

TEST_P(NewtonianKolmogorov, SteadyAmplitude2D)
{
  // 60 particles across, h = 1.5 dr, eta = 0.1, cs = 1, v0 = 0.01. The independent 2D reference
  // of Howto_sdpd_ve §8 measured v0 / (rho g0 / (eta k^2)) = 1.0001 (zeta = 0) and 1.016
  // (zeta = 0.1): the bounds are 1% and 2%. The run starts from the closed-form profile
  // and lasts two viscous times 1/(nu k^2), so that the start-up deviation has decayed to e^-2.
  const double zeta = GetParam().first, bound = GetParam().second;
  const int n = 60;
  const double dr = 1.0 / n, h = 1.5 * dr, eta = 0.1, v0 = 0.01, k = 2.0 * M_PI;
  const double g0 = v0 * eta * k * k;
  const double dt = 0.125 * h * h / eta;
  const double t_end = 2.0 / (eta * k * k);
  cmds(lattice_box(2, n, false));
  cmds({"pair_style sdpd/ve temperature 1.0",
        fmt::format("pair_coeff * * {} viscosity {} bulk {} eos ideal 1.0", h, eta, zeta),
        fmt::format("variable fx atom mass*{}*sin({}*y)", g0, k),
        fmt::format("variable vx0 atom {}*sin({}*y)", v0, k), "velocity all set v_vx0 0 0",
        "fix integrate all sdpd/ve", "fix force all addforce v_fx 0.0 0.0",
        fmt::format("variable us atom vx*sin({}*y)", k), "compute us all reduce ave v_us",
        fmt::format("timestep {}", dt),
        fmt::format("run {}", static_cast<int>(std::lround(t_end / dt)))});
  const double ratio = 2.0 * global_scalar(lmp, "us") / v0;
  RecordProperty("amplitude_ratio", fmt::format("{:.5f}", ratio));
  EXPECT_NEAR(ratio, 1.0, bound) << "zeta " << zeta;
}

INSTANTIATE_TEST_SUITE_P(Viscosities, NewtonianKolmogorov,
                         ::testing::Values(std::make_pair(0.0, 0.01), std::make_pair(0.1, 0.02)));
