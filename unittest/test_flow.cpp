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
    cmds(
        {fmt::format("pair_style sdpd/ve temperature {}", kT),
         fmt::format("pair_coeff * * {} viscosity 1.0 eos ideal 1.0 polymer hookean 10 {}", h, tau),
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

class NewtonianKolmogorov :
    public LammpsTest,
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

// ---------------------------------------------------------------------------------------------
// A standing sound wave, v_x = u0 sin(kx) at t = 0 in a periodic box (Newtonian, ideal gas,
// k = 2 pi): the mode's amplitude A(t) = <v_x sin(kx)> / <sin^2> oscillates as a damped
// oscillator, A0 e^{-Gamma t} [cos(W t) + (Gamma/W) sin(W t)], whose extrema lie exactly at
// W t = n pi with |A| = A0 e^{-Gamma t}. The damping rate is the longitudinal viscosity's,
// Gamma = k^2 [zeta + 2 eta (D - 1)/D] / (2 rho) (Howto_sdpd_ve §4): the test of the bulk
// viscosity where it acts (a friction b without its (D+2) factor on zeta lowers Gamma by half at
// zeta = eta, 3 (D+1) zeta / (2 (D+2)) of the longitudinal coefficient).
class SoundWave : public LammpsTest, public ::testing::WithParamInterface<int> {};

TEST_P(SoundWave, DampingRateIsTheLongitudinalViscosity)
{
  // 2D 30 across, 3D slab 20 x 20 x 4 layers (a 3D lattice: the wave travels along x), h = 1.5
  // dr, cs = 1, eta = 0.01, zeta = 0 and eta: Gamma = 0.2 - 0.46, W = 6.28; 3 periods. The lattice
  // moments (Howto_sdpd_ve §8) carry the b-part of the longitudinal coefficient (a/2 + 3 beta)
  // with the fourth-rank moment along a lattice axis, 1-3% off; the wave's own discretisation
  // (kh)^2 ~ 0.1 changes W, not Gamma, to that order. Measured Gamma / closed form: 2D 0.989
  // (zeta = 0), 0.997 (zeta = eta); 3D 0.979, 0.983 (the b-part is 3/8 of the coefficient at
  // zeta = 0 and the 3D lattice's fourth moment is a few % low). Bound 3%.
  const int dim = GetParam();
  const int n = dim == 2 ? 30 : 20;
  const double dr = 1.0 / n, h = 1.5 * dr, cs = 1.0, eta = 0.01, k = 2.0 * M_PI, u0 = 1e-3;
  const double dt = 0.1 * h / cs;
  for (double zeta : {0.0, eta}) {
    restart_instance();
    cmds(lattice_box(dim, n, false, dim == 3 ? 4 : 0));
    cmds({"pair_style sdpd/ve temperature 1.0",
          fmt::format("pair_coeff * * {} viscosity {} bulk {} eos ideal {}", h, eta, zeta, cs),
          fmt::format("variable ux atom {}*sin({}*x)", u0, k), "velocity all set v_ux 0 0",
          "fix integrate all sdpd/ve", fmt::format("timestep {}", dt),
          fmt::format("variable proj atom vx*sin({}*x)/0.5", k),
          "compute proj all reduce ave v_proj", "thermo_style custom step c_proj", "run 0"});
    const int steps = static_cast<int>(std::lround(3.0 / dt));
    std::vector<double> amp;
    amp.push_back(global_scalar(lmp, "proj"));
    for (int s = 0; s < steps; s++) {
      cmd("run 1 pre no post no");
      amp.push_back(lmp->modify->get_compute_by_id("proj")->compute_scalar());
    }
    // local extrema of |A|, refined by a parabola through the three samples around each
    std::vector<double> te, le;
    for (size_t s = 1; s + 1 < amp.size(); s++) {
      const double a = std::fabs(amp[s - 1]), b = std::fabs(amp[s]), c = std::fabs(amp[s + 1]);
      if (b >= a && b > c && b > 0.05 * u0) {
        const double denom = a - 2 * b + c;
        const double off = denom != 0.0 ? 0.5 * (a - c) / denom : 0.0;
        te.push_back((s + off) * dt);
        le.push_back(std::log(b - 0.25 * (a - c) * off));
      }
    }
    ASSERT_GE(te.size(), 4u);
    // least squares of ln|A| on t (the extrema with t > 0)
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t j = 0; j < te.size(); j++)
      sx += te[j], sy += le[j], sxx += te[j] * te[j], sxy += te[j] * le[j];
    const double m = te.size();
    const double gamma = -(m * sxy - sx * sy) / (m * sxx - sx * sx);
    const double expected = k * k * (zeta + 2.0 * eta * (dim - 1) / dim) / 2.0;    // rho = 1
    RecordProperty(fmt::format("zeta{}_gamma_ratio", zeta),
                   fmt::format("{:.4f}", gamma / expected));
    EXPECT_NEAR(gamma / expected, 1.0, 0.03) << "D " << dim << " zeta " << zeta;
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, SoundWave, ::testing::Values(2, 3));
