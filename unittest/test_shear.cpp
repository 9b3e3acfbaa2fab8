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

// [validation] Steady simple shear under Lees-Edwards: the paper's Figs. 2-3 (Oldroyd-B,
// Howto_sdpd_ve §6.1) and FENE-P steady shear (Howto_sdpd_ve §6.3), in 2D and in a thin 3D slab.
#include "closed_forms.h"
#include "lammps_fixture.h"

#include <cmath>

using namespace SDPDVETest;

namespace {

struct Conformation {
  double xx, yy, zz, xy;
};

}    // namespace

class SteadyShear : public LammpsTest, public ::testing::WithParamInterface<int> {
 protected:
  // Lees-Edwards shear at Wi = tau gamma_dot (tau = 1) from c = 1 to t_end = 10 tau; returns the
  // particle averages of the conformation (the paper's global c_xy of Fig. 2).
  // 10 particles across (3D: a periodic slab of 4 layers), h = 1.5 dr, rho = 1, cs = 1, nu = 0.1:
  // nu does not enter homogeneous shear and 0.1 (instead of the paper's 1) allows dt = 0.02 tau
  // (viscous limit 0.125 h^2/nu = 0.028). The steady state of the trapezoidal conformation step
  // under a constant velocity gradient is the exact one, so dt does not bias it.
  Conformation run_shear(double wi, const std::string &polymer)
  {
    const int dim = GetParam(), n = 10;
    const double dr = 1.0 / n, h = 1.5 * dr, dt = 0.02, t_end = 10.0;
    restart_instance();
    cmds(lattice_box(dim, n, true, 4));
    // polymer modulus G = Np d kT = 0.01: uniform in homogeneous shear, it exerts no force
    const double kT = 0.01 / (10.0 * std::pow(n, dim));
    cmds({fmt::format("pair_style sdpd/ve temperature {}", kT),
          fmt::format("pair_coeff * * {} viscosity 0.1 eos ideal 1.0 polymer {}", h, polymer),
          fmt::format("velocity all ramp vx 0.0 {} y 0.0 1.0 units box", wi),
          fmt::format("fix shear all deform 1 xy erate {} remap v flip yes", wi),
          "fix integrate all sdpd/ve", fmt::format("timestep {}", dt),
          "compute c all property/atom cxx cyy czz cxy", "compute cxx all reduce ave c_c[1]",
          "compute cyy all reduce ave c_c[2]", "compute czz all reduce ave c_c[3]",
          "compute cxy all reduce ave c_c[4]",
          fmt::format("run {}", static_cast<int>(std::lround(t_end / dt)))});
    return {global_scalar(lmp, "cxx"), global_scalar(lmp, "cyy"),
            dim == 3 ? global_scalar(lmp, "czz") : 1.0, global_scalar(lmp, "cxy")};
  }
};

TEST_P(SteadyShear, OldroydBSweep)
{
  // Howto_sdpd_ve §6.1: c_xy = Wi, c_xx - c_yy = 2 Wi^2, c_yy = c_zz = 1, over the paper's range
  // of Wi.
  // At t = 10 tau the start-up transient (6.2) is Wi e^-10 in c_xy (relative 5e-5) and
  // 2 Wi^2 11 e^-10 in N1 (relative 5e-4). The lattice is sheared affinely; a square lattice
  // sheared by an integer strain is the square lattice again, so the velocity gradient's lattice
  // error cycles with the strain. Measured over Wi = 0.005 ... 0.5: |c_xy/Wi - 1| <= 2.6e-4 (2D),
  // 2.9e-4 (3D); |N1/(2 Wi^2) - 1| <= 9.3e-4 (2D, at Wi = 0.005, half of it the transient),
  // 3.2e-4 (3D); |c_yy - 1| <= 6e-9. Checked to 0.5% (c_xy, N1) and 1e-3 (c_yy, c_zz).
  // A transposed kappa flips N1's sign, a factor 2 in kappa doubles c_xy and quadruples N1.
  const int dim = GetParam();
  for (double wi : {0.005, 0.05, 0.2, 0.5}) {
    const Conformation c = run_shear(wi, "hookean 10 1.0");
    const double n1 = c.xx - c.yy;
    EXPECT_NEAR(c.xy / wi, 1.0, 5e-3) << "Wi " << wi << " dim " << dim;
    EXPECT_NEAR(n1 / (2.0 * wi * wi), 1.0, 5e-3) << "Wi " << wi << " dim " << dim;
    EXPECT_NEAR(c.yy, 1.0, 1e-3) << "Wi " << wi << " dim " << dim;
    if (dim == 3) EXPECT_NEAR(c.zz, 1.0, 1e-3) << "Wi " << wi;
    RecordProperty(fmt::format("Wi{}_cxy_rel_err", wi), fmt::format("{:.2e}", c.xy / wi - 1));
    RecordProperty(fmt::format("Wi{}_N1_rel_err", wi),
                   fmt::format("{:.2e}", n1 / (2 * wi * wi) - 1));
    RecordProperty(fmt::format("Wi{}_cyy_err", wi), fmt::format("{:.2e}", c.yy - 1));
  }
}

TEST_P(SteadyShear, FenePSteadyState)
{
  // Howto_sdpd_ve §6.3 with b = 10: at Wi = 2 the Peterlin factor is f = 1.360 (2D), 1.342 (3D), so
  // c_xy = Wi/f^2 is about half its Oldroyd-B value and c_yy = 1/f is 26% below 1 (at Wi = 0.5:
  // f = 1.04). The relaxation rate f/tau is faster than Oldroyd-B's, so the transient is smaller
  // still at 10 tau. Same resolution argument as OldroydBSweep: measured c_xy, N1, c_yy within
  // 8e-5 of the closed form (2D) and 7e-4 (3D); checked to 0.5%. The Oldroyd-B values are off
  // by 50-90% at Wi = 2, a wrong sign or factor in f by tens of percent.
  const int dim = GetParam();
  const double b = 10.0;
  for (double wi : {0.5, 2.0}) {
    const Conformation c = run_shear(wi, fmt::format("fenep 10 1.0 {}", b));
    const double f = fenep_peterlin_factor(wi, b, dim);
    const double cxy = wi / (f * f), n1 = 2.0 * wi * wi / (f * f * f), cyy = 1.0 / f;
    EXPECT_NEAR(c.xy / cxy, 1.0, 5e-3) << "Wi " << wi << " dim " << dim << " f " << f;
    EXPECT_NEAR((c.xx - c.yy) / n1, 1.0, 5e-3) << "Wi " << wi << " dim " << dim << " f " << f;
    EXPECT_NEAR(c.yy / cyy, 1.0, 5e-3) << "Wi " << wi << " dim " << dim << " f " << f;
    if (dim == 3) EXPECT_NEAR(c.zz / cyy, 1.0, 5e-3) << "Wi " << wi << " f " << f;
    RecordProperty(fmt::format("Wi{}_f", wi), fmt::format("{:.6f}", f));
    RecordProperty(fmt::format("Wi{}_cxy_rel_err", wi), fmt::format("{:.2e}", c.xy / cxy - 1));
    RecordProperty(fmt::format("Wi{}_N1_rel_err", wi),
                   fmt::format("{:.2e}", (c.xx - c.yy) / n1 - 1));
    RecordProperty(fmt::format("Wi{}_cyy_rel_err", wi), fmt::format("{:.2e}", c.yy / cyy - 1));
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, SteadyShear, ::testing::Values(2, 3));
