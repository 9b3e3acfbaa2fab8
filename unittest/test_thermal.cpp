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

// [validation] The non-isothermal model (pair_style sdpd/ve ... thermal yes, sdpd_ve_thermal.h)
// against Howto_sdpd_ve §4, §5 and §10: energy conservation and the second law, heat conduction,
// viscous heating, and temperature fluctuations with noise.
#include "lammps_fixture.h"

#include "atom.h"
#include "domain.h"

#include "fix.h"
#include "modify.h"
#include "variable.h"

#include <array>
#include <cmath>
#include <map>

using namespace SDPDVETest;

namespace {
double equal(LAMMPS_NS::LAMMPS *lmp, const std::string &expr)
{
  return lmp->input->variable->compute_equal(expr);
}
}    // namespace

class Thermal : public LammpsTest, public ::testing::WithParamInterface<int> {};

// ---- 1. total energy and entropy -----------------------------------------------------------

TEST_P(Thermal, EnergyConservedEntropyNonDecreasing)
{
  // An Oldroyd-B fluid with random velocities, a perturbed conformation and a temperature
  // perturbation, with conduction and bulk viscosity. The pair's dE/dt balances the pair power
  // exactly and fix sdpd/ve books the kinetic energy of the kicks, so kinetic + internal energy is
  // conserved to round-off from the first step on; before it (step 0) the half-step pairing of
  // kinetic and internal energy differs by O(dt^2): shown by halving dt (ratio 4).
  const int dim = GetParam();
  double offset[2];
  for (int run = 0; run < 2; ++run) {
    restart_instance();
    const int n = 12;
    const double dr = 1.0 / n, dt = run == 0 ? 0.001 : 0.0005;
    cmds(lattice_box(dim, n, false, 4));
    cmds({"pair_style sdpd/ve temperature 1.0e-4 thermal yes",
          fmt::format("pair_coeff * * {} viscosity 0.1 bulk 0.05 eos ideal 1.0 polymer hookean 10 "
                      "0.5 heat_capacity 1.0 conductivity 1e-3",
                      1.5 * dr),
          "velocity all create 0.0002 87287 loop geom",
          "variable e atom 1.0e-4*(1.0+0.2*sin(2*PI*x))", "sdpd/ve/set all energy v_e",
          "variable a atom 1.0+0.1*sin(2*PI*x)", "variable s atom 0.05*cos(2*PI*y)",
          dim == 2 ? "sdpd/ve/set all conformation v_a 1.0 v_s"
                   : "sdpd/ve/set all conformation v_a 1.0 1.0 v_s 0.0 0.0",
          "fix integrate all sdpd/ve", fmt::format("timestep {}", dt),
          "compute th all sdpd/ve/thermo", "thermo_modify norm no", "run 0"});
    const double e0 = equal(lmp, "c_th[3]");
    cmd("run 1");
    const double e1 = equal(lmp, "c_th[3]");
    double s_prev = equal(lmp, "c_th[6]");
    const int steps = std::lround(0.2 / dt), chunk = steps / 10;
    for (int k = 0; k < 10; ++k) {
      cmd(fmt::format("run {} pre no post no", chunk));
      const double s = equal(lmp, "c_th[6]");
      EXPECT_GE(s, s_prev) << "entropy decreased, D " << dim;
      EXPECT_GE(equal(lmp, "c_th[7]"), 0.0) << "negative entropy production, D " << dim;
      s_prev = s;
    }
    const double e_end = equal(lmp, "c_th[3]");
    // round-off of sums of ~N terms of size e/N over 200-400 steps
    EXPECT_NEAR(e_end, e1, 1e-12 * std::fabs(e1)) << "D " << dim << " dt " << dt;
    offset[run] = std::fabs(e1 - e0);
  }
  RecordProperty("step0_offset_ratio", fmt::format("{:.3f}", offset[0] / offset[1]));
  EXPECT_NEAR(offset[0] / offset[1], 4.0, 0.4) << "D " << dim;
}

TEST_P(Thermal, EnergyConservedWithNoise)
{
  // Catches: the work of the momentum noise, -1/2 dP . v_ij to each of E_i and E_j, with a wrong
  // factor (sdpd_ve_pair.h), and any noise term that reaches the momenta but not the energies:
  // with momentum and heat noise the pair terms still balance the power of the pair forces
  // exactly, the heat noise is +-C dV and fix sdpd/ve books the kinetic energy of its kicks in E
  // (Howto_sdpd_ve §5.2-5.3, §10), so kinetic + internal energy is conserved to round-off from the
  // first step on, as without noise (EnergyConservedEntropyNonDecreasing). C_v = 20 and a
  // thermal Mach number of 0.15, so that the noise work is a sizeable part of the energy flow:
  // x 0.9 on it leaves 2.5e-4 of the energy after 100 steps (measured 1e-15 without).
  const int dim = GetParam(), n = 12;
  const double dr = 1.0 / n, dt = 0.001;
  cmds(lattice_box(dim, n, false));    // 3D: the cube (noise needs a box over twice the cutoff)
  cmds({"pair_style sdpd/ve temperature 1.0e-4 thermal yes noise yes seed 4471",
        fmt::format("pair_coeff * * {} viscosity 0.1 eos ideal 1.0 heat_capacity 20.0 "
                    "conductivity 0.05",
                    1.5 * dr),
        "velocity all create 1.0e-4 87287 loop geom", "sdpd/ve/set all energy 2.1e-3",
        "fix integrate all sdpd/ve", fmt::format("timestep {}", dt),
        "compute th all sdpd/ve/thermo", "thermo_modify norm no", "run 1"});
  const double e1 = equal(lmp, "c_th[3]");
  cmd("run 100 pre no post no");
  const double e_end = equal(lmp, "c_th[3]");
  RecordProperty("relative_energy_change", fmt::format("{:.2e}", (e_end - e1) / e1));
  EXPECT_NEAR(e_end, e1, 1e-12 * std::fabs(e1)) << "D " << dim;
}

// ---- 2. heat conduction --------------------------------------------------------------------

TEST_P(Thermal, SinusoidalTemperatureDecaysAtConductionRate)
{
  // At rest, T = T0 (1 + 0.01 sin kx) decays at kappa_T k^2 / (d C_v) (rho c_v = d C_v). The
  // solvent's C_p - C_v = m cs^2 / T0 = 6e-4 C_v (2D; less in 3D): whether the mode is isobaric
  // or isochoric changes the rate by < 0.1%. Amplitude A = 2 <(T - <T>) sin kx>, rate fitted between
  // t = 0.1 and 0.6. Resolution: h = 1.5 dr, k h = 0.24 (2D, 40 across) and 0.31 (3D, 30
  // across, thin slab).
  const int dim = GetParam();
  const int n = dim == 2 ? 40 : 30;
  const double dr = 1.0 / n, h = 1.5 * dr, k = 2.0 * M_PI, cv = 1.0, t0 = 1.0;
  const double d = std::pow(n, dim), kappa_t = 40.0 * d / 1600.0;
  const double rate_exact = kappa_t * k * k / (d * cv);
  const double dt = 0.001;
  cmds(lattice_box(dim, n, false, 4));
  cmds({fmt::format("pair_style sdpd/ve temperature {} thermal yes", t0),
        fmt::format("pair_coeff * * {} viscosity 0.1 eos ideal 1.0 heat_capacity {} conductivity "
                    "{}",
                    h, cv, kappa_t),
        fmt::format("variable e atom {}*(1.0+0.01*sin({}*x))", cv * t0, k),
        "sdpd/ve/set all energy v_e", "fix integrate all sdpd/ve", fmt::format("timestep {}", dt),
        // the deviation from the mean: the pressure perturbation displaces the particles, and the
        // mean temperature times sin(kx) of displaced particles would mimic a mode
        "compute e all property/atom energy", "compute emean all reduce ave c_e",
        "variable emean equal c_emean",
        fmt::format("variable ts atom (c_e-v_emean)/{}*sin({}*x)", cv, k),
        "compute amp all reduce ave v_ts", "variable A equal 2*c_amp",
        fmt::format("run {}", std::lround(0.1 / dt))});
  const double a1 = equal(lmp, "v_A");
  cmd(fmt::format("run {}", std::lround(0.5 / dt)));
  const double a2 = equal(lmp, "v_A");
  const double rate = std::log(a1 / a2) / 0.5;
  RecordProperty("rate_over_exact", fmt::format("{:.4f}", rate / rate_exact));
  EXPECT_NEAR(rate / rate_exact, 1.0, 0.02) << "D " << dim;
}

// ---- 3. viscous heating --------------------------------------------------------------------

TEST_P(Thermal, ShearHeatingRate)
{
  // Steady Lees-Edwards shear at rate 0.5: the internal energy grows at (eta + eta_p) rate^2 V
  // (V = 1), eta = 1; Oldroyd-B started at its steady conformation (c_xx = 1 + 2 Wi^2, c_xy = Wi,
  // Wi = 0.5) with eta_p = G tau = 0.5 (all polymer work is dissipated in steady state). C_v =
  // 1e4 keeps T within 1e-3 of T0 over the run, so eta_p (proportional to T) stays put.
  // Accuracy: the lattice a-moment (viscosity) is exact to 0.1% (Howto_sdpd_ve §8) and the
  // velocity gradient of the linear profile is exact; bound 2% (the issue's).
  const int dim = GetParam();
  const int n = 10;
  const double dr = 1.0 / n, h = 1.5 * dr, rate = 0.5, eta = 1.0, tau = 1.0, np = 10.0;
  const double d = std::pow(n, dim), eta_p = 0.5, t0 = eta_p / (tau * np * d), cv = 1e4;
  const double dt = 0.1 * h * h / eta;
  for (bool polymer : {false, true}) {
    restart_instance();
    cmds(lattice_box(dim, n, true));
    const double wi = rate * tau;
    cmds({fmt::format("pair_style sdpd/ve temperature {} thermal yes", t0),
          fmt::format("pair_coeff * * {} viscosity {} eos ideal 1.0 heat_capacity {} {}", h, eta,
                      cv, polymer ? fmt::format("polymer hookean {} {}", np, tau) : ""),
          fmt::format("sdpd/ve/set all energy {}", cv * t0),
          dim == 2 ? fmt::format("sdpd/ve/set all conformation {} 1.0 {}", 1 + 2 * wi * wi, wi)
                   : fmt::format("sdpd/ve/set all conformation {} 1.0 1.0 {} 0.0 0.0",
                                 1 + 2 * wi * wi, wi),
          fmt::format("velocity all ramp vx 0.0 {} y 0.0 1.0 units box", rate),
          fmt::format("fix shear all deform 1 xy erate {} remap v flip yes", rate),
          "fix integrate all sdpd/ve", fmt::format("timestep {}", dt),
          "compute th all sdpd/ve/thermo", "thermo_modify norm no", "run 10"});
    const double e1 = equal(lmp, "c_th[2]"), t1 = equal(lmp, "time");
    cmd(fmt::format("run {}", std::lround(0.5 / dt)));
    const double e2 = equal(lmp, "c_th[2]"), t2 = equal(lmp, "time");
    const double expected = (eta + (polymer ? eta_p : 0.0)) * rate * rate;
    const double measured = (e2 - e1) / (t2 - t1);
    RecordProperty(polymer ? "oldroyd_b_ratio" : "newtonian_ratio",
                   fmt::format("{:.4f}", measured / expected));
    EXPECT_NEAR(measured / expected, 1.0, 0.02) << "D " << dim << " polymer " << polymer;
  }
}

TEST_P(Thermal, ShearHeatingSteadyThroughBoxFlips)
{
  // Lees-Edwards shear with box flips of a fluid with bulk viscosity and a row of atoms on the
  // sheared boundary plane (lattice origin 0; the case: 10 across, h = 1.5 dr, eta = 0.5,
  // zeta = 0.3, rate 0.3, dt = 0.005), through three flips in one run: the viscous heating rate
  // over every 10 steps follows a smooth curve (the sheared lattice modulates it by 0.1-0.5%
  // with the period of the strain), without a jump at a flip: each value within 1e-3 of the mean
  // of its two neighbours. On main before the flip's wrap (sdpd_ve_box.h), the 10 steps after the
  // first flip heated at 2.65 times the steady rate in 3D (and the kinetic energy fell by 3%): an
  // atom of the plane y = 0 that round-off had put just below it was wrapped by the flip without
  // its Lees-Edwards velocity shift. Whether that happens depends on round-off only (in 2D with
  // zeta = 0 the same spike, 1.17 times, came and went with the length of the run, 345 or 341
  // steps), not on the bulk viscosity; LeesEdwardsMomentumThroughBoxFlipsWithNoise below catches
  // the defect at every flip.
  const int dim = GetParam();
  const int n = 10;
  const double dr = 1.0 / n, h = 1.5 * dr, rate = 0.3, eta = 0.5, zeta = 0.3, cv = 1e4;
  const double t0 = 1e-4, dt = 0.005;
  const int every = 10, nflip = static_cast<int>(std::lround(1.0 / (rate * dt)));
  cmds(lattice_box(dim, n, true));
  cmds({fmt::format("pair_style sdpd/ve temperature {} thermal yes", t0),
        fmt::format("pair_coeff * * {} viscosity {} bulk {} eos ideal 1.0 heat_capacity {}", h, eta,
                    zeta, cv),
        fmt::format("sdpd/ve/set all energy {}", cv * t0),
        fmt::format("velocity all ramp vx 0.0 {} y 0.0 1.0 units box", rate),
        fmt::format("fix shear all deform 1 xy erate {} remap v flip yes", rate),
        "fix integrate all sdpd/ve", fmt::format("timestep {}", dt),
        "compute th all sdpd/ve/thermo", "thermo_modify norm no", "variable e equal c_th[2]",
        "variable tilt equal xy", fmt::format("fix series all vector {} v_e v_tilt", every),
        // the tilt reaches 0.5 after half a flip period, then flips every period: three flips
        fmt::format("run {}", every * ((nflip / 2 + 3 * nflip) / every + 2))});
  auto *series = lmp->modify->get_fix_by_id("series");
  const int rows = series->size_array_rows;
  std::vector<double> rates;
  int flips = 0;
  for (int k = 1; k < rows; k++) {
    rates.push_back((series->compute_array(k, 0) - series->compute_array(k - 1, 0)) / (every * dt));
    if (series->compute_array(k, 1) < series->compute_array(k - 1, 1)) flips++;
  }
  EXPECT_GE(flips, 3);
  double mean = 0.0, worst = 0.0;
  for (double r : rates) mean += r / rates.size();
  for (size_t k = 1; k + 1 < rates.size(); k++)
    worst = std::max(worst, std::fabs(rates[k] - 0.5 * (rates[k - 1] + rates[k + 1])) / mean);
  RecordProperty("worst_jump_over_mean", fmt::format("{:.2e}", worst));
  RecordProperty("mean_over_eta_rate2", fmt::format("{:.4f}", mean / (eta * rate * rate)));
  EXPECT_LT(worst, 1e-3) << "D " << dim << ": the heating rate jumps at a box flip";
}

TEST_P(Thermal, LeesEdwardsMomentumThroughBoxFlipsWithNoise)
{
  // Under Lees-Edwards the peculiar momentum P = sum m (v_x - rate (y - ylo)) is conserved: the
  // pair forces and the pair noise conserve sum m v, sum m v_y stays 0, and an atom wrapped across
  // y by Domain::pbc has v_x shifted by rate L_y, leaving its peculiar velocity as it was. At a
  // box flip fix deform remaps every atom with Domain::remap_all, which wraps an atom that crossed
  // y since the last reneighbouring without the shift: P then jumps by m rate L_y for each such
  // atom. With momentum noise atoms cross the sheared planes at every step, so a flip without
  // the package's wrap beforehand (sdpd_ve_box.h) catches some; on main before that change the
  // run below failed at its first flip (jumps of one or more m rate L_y). Three flips in 2D, two
  // in 3D (8 across, h = dr); bound: a millionth of one atom's jump (round-off is ~1e-16 of it
  // per atom).
  const int dim = GetParam();
  const int n = dim == 2 ? 10 : 8, flips_wanted = dim == 2 ? 3 : 2;
  const double dr = 1.0 / n, h = (dim == 2 ? 1.5 : 1.0) * dr, rate = 0.3, eta = 0.5, dt = 0.005;
  const double mass = std::pow(dr, dim), t0 = 10.0 * mass * rate * rate;    // v_th ~ 3 rate L
  const int every = 5, nflip = static_cast<int>(std::lround(1.0 / (rate * dt)));
  cmds(lattice_box(dim, n, true));
  cmds({fmt::format("pair_style sdpd/ve temperature {} noise yes seed 4417", t0),
        fmt::format("pair_coeff * * {} viscosity {} eos ideal 1.0", h, eta),
        fmt::format("velocity all ramp vx 0.0 {} y 0.0 1.0 units box", rate),
        fmt::format("fix shear all deform 1 xy erate {} remap v flip yes", rate),
        "fix integrate all sdpd/ve", fmt::format("timestep {}", dt),
        fmt::format("variable pec atom mass*(vx-{}*(y-ylo))", rate),
        "compute pec all reduce sum v_pec", "variable p equal c_pec", "variable tilt equal xy",
        fmt::format("fix series all vector {} v_p v_tilt", every),
        fmt::format("run {}", every * ((nflip / 2 + (flips_wanted - 1) * nflip) / every + 2))});
  auto *series = lmp->modify->get_fix_by_id("series");
  int flips = 0;
  double worst = 0.0;
  for (int k = 1; k < series->size_array_rows; k++) {
    if (series->compute_array(k, 1) < series->compute_array(k - 1, 1)) flips++;
    worst = std::max(worst, std::fabs(series->compute_array(k, 0) - series->compute_array(0, 0)));
  }
  const double kick = mass * rate * 1.0;    // m rate L_y: one atom wrapped without its shift
  RecordProperty("worst_drift_over_one_kick", fmt::format("{:.2e}", worst / kick));
  EXPECT_GE(flips, flips_wanted);
  EXPECT_LT(worst, 1e-6 * kick) << "D " << dim << ": a box flip changed the peculiar momentum";
}

TEST_P(Thermal, LeesEdwardsFlipLeavesTheTrajectory)
{
  // A box flip relabels the periodic lattice of a Lees-Edwards box and nothing else: the same run
  // with flip yes and flip no (the tilt then passes half the box) gives the same trajectory -
  // unwrapped positions, and velocities relative to the shear flow at the wrapped positions -
  // with momentum noise (keyed on IDs and steps, so the same numbers) to round-off. This catches
  // a flip that wraps atoms without their velocity shift (as
  // LeesEdwardsMomentumThroughBoxFlipsWithNoise does) and one that moves atoms at a step whose
  // neighbour lists still hold the old positions (wrong forces for a step; momentum is still
  // conserved). The box starts at a tilt of 0.4 and the
  // flip is due at step 67; 120 steps; bound 1e-9 of a spacing and of the shear velocity. Two
  // cases: (a) momentum noise, atoms crossing the sheared planes at every step; (b) no noise, the
  // fluid drifting up so that its top row crosses y = L at step 62, the neighbour lists rebuilt
  // every 20 steps only (neigh_modify every 20 check no): at step 67 that row stands outside the
  // box while the lists hold it inside. On main (b) failed in 2D and 3D (1e-2 dr), (a) in 3D (1e-2
  // dr; in 2D no atom stood outside at the flip); wrapping the atoms at step 67 without forcing
  // the reneighbouring there failed (b) by 4e-4 dr.
  const int dim = GetParam();
  const int n = dim == 2 ? 10 : 8;
  const double dr = 1.0 / n, h = (dim == 2 ? 1.5 : 1.0) * dr, rate = 0.3, eta = 0.5, dt = 0.005;
  const double mass = std::pow(dr, dim), t0 = 10.0 * mass * rate * rate;
  // by atom ID: xu, yu, zu, vx - rate (y - ylo), vy, vz
  auto run = [&](bool flip, bool noise) {
    restart_instance();
    cmds(lattice_box(dim, n, true));
    cmds({"change_box all xy final 0.4 remap units box",
          fmt::format("pair_style sdpd/ve temperature {} {}", t0,
                      noise ? "noise yes seed 4417" : ""),
          fmt::format("pair_coeff * * {} viscosity {} eos ideal 1.0", h, eta),
          fmt::format("velocity all ramp vx 0.0 {} y 0.0 1.0 units box", rate)});
    if (!noise)    // the top row (y = 1 - dr) reaches y = 1 at step 62
      cmds({fmt::format("velocity all set NULL {} NULL sum yes units box", dr / (62 * dt)),
            "neigh_modify every 20 delay 0 check no"});
    cmds({fmt::format("fix shear all deform 1 xy erate {} remap v flip {}", rate,
                      flip ? "yes" : "no"),
          fmt::format("neighbor {} bin", dr), "fix integrate all sdpd/ve",
          fmt::format("timestep {}", dt), "run 120"});
    auto *atom = lmp->atom;
    auto *domain = lmp->domain;
    const auto state = gather_by_tag(lmp, 6, [&](int i, double *out) {
      domain->unmap(atom->x[i], atom->image[i], out);
      out[3] = atom->v[i][0] - rate * (atom->x[i][1] - domain->boxlo[1]);
      out[4] = atom->v[i][1];
      out[5] = atom->v[i][2];
    });
    return std::make_pair(state, domain->xy);
  };
  for (bool noise : {true, false}) {
    const auto [flipped, tilt_flipped] = run(true, noise);
    const auto [straight, tilt_straight] = run(false, noise);
    EXPECT_LT(tilt_flipped, 0.0);    // it flipped
    EXPECT_GT(tilt_straight, 0.5);
    const double dx = largest_difference(flipped, straight, 0, 3);
    const double dv = largest_difference(flipped, straight, 3, 6);
    const std::string name = noise ? "noise" : "drift";
    RecordProperty(name + "_position_over_dr", fmt::format("{:.2e}", dx / dr));
    RecordProperty(name + "_velocity_over_rate_L", fmt::format("{:.2e}", dv / rate));
    EXPECT_LT(dx, 1e-9 * dr) << "D " << dim << " " << name;
    EXPECT_LT(dv, 1e-9 * rate) << "D " << dim << " " << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, Thermal, ::testing::Values(2, 3));

// ---- 4. temperature fluctuations with noise at rest -----------------------------------------

TEST_P(Thermal, TemperatureFluctuationsAndEquipartition)
{
  // With momentum and heat noise, every particle's energy is Gamma(C_v + 1, T) at equilibrium
  // (exp(S/kB) with S = C_v ln E): <T_i> = T (1 + 1/C_v), Var T_i / <T_i>^2 = 1/(C_v + 1), the
  // textbook kB T^2 / C_v to O(1/C_v) (Howto_sdpd_ve §9.9). C_v = 100: relative fluctuations 0.1.
  // Equipartition <m v_mu^2> = kB T at the mean temperature T = <E>/(C_v + 1). 2D 20 x 20,
  // h = 1.5 dr; 3D 7^3, h = dr (the box must exceed twice the cutoff). Thermal diffusivity
  // kappa_T/(d C_v) = nu, so energies equilibrate on the viscous time; 20 snapshots 100 steps
  // (~ 4 viscous times h^2/nu) apart after 1000 steps. Standard errors from the snapshot spread;
  // bounds 4 of them plus the velocity-Verlet time-step bias of 0.5% (test_fluctuations).
  const int dim = GetParam();
  const int n = dim == 2 ? 20 : 7;
  const double dr = 1.0 / n, h = (dim == 2 ? 1.5 : 1.0) * dr, t0 = 1e-5, cv = 100.0, eta = 0.1;
  const double d = std::pow(n, dim), kappa_t = eta * d * cv;
  const double dt = std::fmin(0.1 * h * h / eta, 0.1 * h);
  cmds(lattice_box(dim, n, false));
  cmds({fmt::format("pair_style sdpd/ve temperature {} thermal yes noise yes seed 9182", t0),
        fmt::format("pair_coeff * * {} viscosity {} eos ideal 1.0 heat_capacity {} conductivity {}",
                    h, eta, cv, kappa_t),
        fmt::format("sdpd/ve/set all energy {}", (cv + 1.0) * t0), "fix integrate all sdpd/ve",
        fmt::format("timestep {}", dt), "compute e all property/atom energy",
        "compute emean all reduce ave c_e", "variable emean equal c_emean",
        "variable dev2 atom (c_e-v_emean)^2", "compute evar all reduce ave v_dev2",
        "variable mv2 atom mass*(vx*vx+vy*vy+vz*vz)", "compute mv2 all reduce ave v_mv2",
        "run 1000"});
  std::vector<double> rel_var, equipartition;
  for (int s = 0; s < 20; ++s) {
    cmd("run 100 pre no post no");
    const double emean = equal(lmp, "c_emean"), evar = equal(lmp, "c_evar");
    const double t = emean / (cv + 1.0);
    rel_var.push_back(evar / (emean * emean) * (cv + 1.0));    // 1 at equilibrium
    equipartition.push_back(equal(lmp, "c_mv2") / (dim * t));
  }
  const Sample var = mean_and_error(rel_var), equi = mean_and_error(equipartition);
  RecordProperty("var_T_times_Cv_plus_1", fmt::format("{:.4f} +- {:.4f}", var.mean, var.error));
  RecordProperty("equipartition", fmt::format("{:.4f} +- {:.4f}", equi.mean, equi.error));
  EXPECT_NEAR(var.mean, 1.0, 4.0 * var.error + 0.005) << "D " << dim;
  EXPECT_NEAR(equi.mean, 1.0, 4.0 * equi.error + 0.005) << "D " << dim;
}

TEST_P(Thermal, FluctuationsAtSmallAndUnequalHeatCapacities)
{
  // Catches: the conduction Ito drift's sign flipped, or T_j/C_i and T_i/C_j swapped
  // (sdpd_ve_thermal.h), which C_v = 100 and one heat capacity hide (the drift is O(kB/C_v) and
  // its asymmetric part vanishes at C_i = C_j). Half the particles C_v = 20, half C_v = 40 (type
  // 2, at random), kappa_T = 6 eta d, otherwise TemperatureFluctuationsAndEquipartition: at
  // equilibrium each energy is Gamma(C_v + 1, T) with one T (Howto_sdpd_ve §10), so per type
  // Var E / <E>^2 (C_v + 1) = 1, <m v^2> = D <E>/(C_v + 1), and the two temperatures
  // <E>/(C_v + 1) agree. With the flipped sign the variance ratio is 1.13 at C_v = 20 (issue 30).
  // Time step: the Ito terms' discretisation error grows as C_v falls: at the dt of
  // TemperatureFluctuationsAndEquipartition and C_v = 20 the variance ratio is 1.07 in 2D and
  // 1.21 in 3D (1.08, 1.05 at dt/2, dt/4 in 3D); at dt/2 in 2D 1.004 +- 0.029 (C_v = 20 alone),
  // here 1.0125 +- 0.016 (C_v = 20), 1.015 +- 0.019 (C_v = 40), equipartition 1.010 +- 0.018,
  // 1.011 +- 0.015, temperature ratio 0.995 +- 0.004. So 2D at dt/2 (3D would need dt/4 and
  // 40 s); 20 snapshots 200 steps apart after 2000 steps, standard errors from their spread;
  // bounds 4 of them plus the 0.5% time-step bias.
  const int dim = GetParam();
  if (dim == 3) GTEST_SKIP() << "2D only (see the comment)";
  const int n = dim == 2 ? 20 : 7;
  const double dr = 1.0 / n, h = (dim == 2 ? 1.5 : 1.0) * dr, t0 = 1e-5, eta = 0.1;
  const double cv[2] = {20.0, 40.0};
  const double d = std::pow(n, dim), kappa_t = eta * d * 6.0;
  const double dt = 0.5 * std::fmin(0.1 * h * h / eta, 0.1 * h);
  std::vector<std::string> box = lattice_box(dim, n, false);
  for (std::string &c : box) {    // two types of the same mass
    if (c == "create_box 1 box") c = "create_box 2 box";
    if (c.rfind("mass 1 ", 0) == 0) c.replace(0, 7, "mass * ");
  }
  cmds(box);
  cmds({"set group all type/fraction 2 0.5 771", "group one type 1", "group two type 2",
        fmt::format("pair_style sdpd/ve temperature {} thermal yes noise yes seed 9183", t0)});
  for (int t = 0; t < 2; t++)
    cmd(fmt::format("pair_coeff {0} {0} {1} viscosity {2} eos ideal 1.0 heat_capacity {3} "
                    "conductivity {4}",
                    t + 1, h, eta, cv[t], kappa_t));
  cmds({fmt::format("sdpd/ve/set one energy {}", (cv[0] + 1.0) * t0),
        fmt::format("sdpd/ve/set two energy {}", (cv[1] + 1.0) * t0), "fix integrate all sdpd/ve",
        fmt::format("timestep {}", dt), "compute e all property/atom energy",
        "variable mv2 atom mass*(vx*vx+vy*vy+vz*vz)"});
  for (const char *g : {"one", "two"})
    cmds({fmt::format("compute emean_{0} {0} reduce ave c_e", g),
          fmt::format("variable emean_{0} equal c_emean_{0}", g),
          fmt::format("variable dev2_{0} atom (c_e-v_emean_{0})^2", g),
          fmt::format("compute evar_{0} {0} reduce ave v_dev2_{0}", g),
          fmt::format("compute mv2_{0} {0} reduce ave v_mv2", g)});
  const int snapshots = 20, every = 200;
  const double bias = 0.005;
  cmd("run 2000");
  std::vector<double> rel_var[2], equipartition[2], temperature_ratio;
  for (int s = 0; s < snapshots; ++s) {
    cmd(fmt::format("run {} pre no post no", every));
    double t[2];
    for (int k = 0; k < 2; k++) {
      const std::string g = k == 0 ? "one" : "two";
      const double emean = equal(lmp, "c_emean_" + g), evar = equal(lmp, "c_evar_" + g);
      rel_var[k].push_back(evar / (emean * emean) * (cv[k] + 1.0));
      t[k] = emean / (cv[k] + 1.0);
      equipartition[k].push_back(equal(lmp, "c_mv2_" + g) / (dim * t[k]));
    }
    temperature_ratio.push_back(t[1] / t[0]);
  }
  for (int k = 0; k < 2; k++) {
    const Sample var = mean_and_error(rel_var[k]), equi = mean_and_error(equipartition[k]);
    RecordProperty(fmt::format("var_T_times_Cv_plus_1_Cv{}", cv[k]),
                   fmt::format("{:.4f} +- {:.4f}", var.mean, var.error));
    RecordProperty(fmt::format("equipartition_Cv{}", cv[k]),
                   fmt::format("{:.4f} +- {:.4f}", equi.mean, equi.error));
    EXPECT_NEAR(var.mean, 1.0, 4.0 * var.error + bias) << "D " << dim << " C_v " << cv[k];
    EXPECT_NEAR(equi.mean, 1.0, 4.0 * equi.error + bias) << "D " << dim << " C_v " << cv[k];
  }
  const Sample ratio = mean_and_error(temperature_ratio);
  RecordProperty("temperature_ratio", fmt::format("{:.4f} +- {:.4f}", ratio.mean, ratio.error));
  EXPECT_NEAR(ratio.mean, 1.0, 4.0 * ratio.error + 0.005) << "D " << dim;
}
