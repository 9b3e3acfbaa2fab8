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

// pair_coeff ... file sdpd_ve.fluids NAME: the fluids of potentials/sdpd_ve.fluids give the same
// pair parameters as the inline keywords of the paper's benchmark fluids (Howto_sdpd_ve §7),
// inline keywords after the name override the file, and the errors of a missing fluid, a units
// mismatch and a misplaced file keyword.
#include "lammps_fixture.h"

#include "force.h"
#include "pair_sdpd_ve.h"

using namespace SDPDVETest;

namespace {

// the parameters pair_coeff sets for atom type 1 (like pair 1 1)
struct TypeParameters {
  double viscosity, bulk, pressure_at_rho2;
  SDPDVE::PolymerParams polymer;
};

class FluidFile : public LammpsTest {
 protected:
  // a box with one atom type, and a pair_coeff line for it
  std::vector<std::string> setup(const std::string &units, const std::string &coeff) const
  {
    return {fmt::format("units {}", units),
            "atom_style sdpd/ve",
            "region box block 0 1 0 1 0 1",
            "create_box 1 box",
            "mass 1 1.0",
            "pair_style sdpd/ve temperature 1.0e-4",
            "pair_coeff 1 1 0.1 " + coeff};
  }

  TypeParameters parameters_of(const std::string &coeff)
  {
    restart_instance();
    cmds(setup("lj", coeff));
    auto pair = dynamic_cast<LAMMPS_NS::PairSDPDVE *>(lmp->force->pair);
    int dim = 0;
    auto eta = static_cast<double **>(pair->extract("viscosity", dim));
    auto zeta = static_cast<double **>(pair->extract("bulk", dim));
    const double rho = 2.0;    // any density away from the ideal and Tait reference values
    return {eta[1][1], zeta[1][1], pair->material().pressure(1, rho), pair->material().polymer(1)};
  }

  void expect_same(const std::string &from_file, const std::string &inline_form)
  {
    const TypeParameters a = parameters_of(from_file), b = parameters_of(inline_form);
    EXPECT_EQ(a.viscosity, b.viscosity) << from_file;
    EXPECT_EQ(a.bulk, b.bulk) << from_file;
    EXPECT_EQ(a.pressure_at_rho2, b.pressure_at_rho2) << from_file;
    EXPECT_EQ(a.polymer.model, b.polymer.model) << from_file;
    EXPECT_EQ(a.polymer.n_polymers, b.polymer.n_polymers) << from_file;
    EXPECT_EQ(a.polymer.tau, b.polymer.tau) << from_file;
    EXPECT_EQ(a.polymer.b, b.polymer.b) << from_file;
  }
};

}    // namespace

TEST_F(FluidFile, BenchmarkFluidsMatchTheInlineForm)
{
  // Howto_sdpd_ve §7; Np = 10 is the file's documented choice
  expect_same("file sdpd_ve.fluids shear", "viscosity 1.0 eos ideal 1.0 polymer hookean 10 1.0");
  const std::pair<const char *, const char *> kolmogorov[] = {
      {"kolmogorov_tau0.02", "0.02"}, {"kolmogorov_tau2", "2.0"}, {"kolmogorov_tau200", "200.0"}};
  for (const auto &[name, tau] : kolmogorov)
    expect_same(fmt::format("file sdpd_ve.fluids {}", name),
                fmt::format("viscosity 0.02 eos ideal 1.0 polymer hookean 10 {}", tau));
  expect_same("file sdpd_ve.fluids kolmogorov_solvent", "viscosity 0.02 eos ideal 1.0");
}

TEST_F(FluidFile, InlineKeywordsOverrideTheFile)
{
  expect_same("file sdpd_ve.fluids kolmogorov_tau2 bulk 0.1 polymer fenep 20 3.0 50",
              "viscosity 0.02 bulk 0.1 eos ideal 1.0 polymer fenep 20 3.0 50");
  expect_same("file sdpd_ve.fluids shear eos tait 1.0 10.0 7.0 viscosity 0.5",
              "viscosity 0.5 eos tait 1.0 10.0 7.0 polymer hookean 10 1.0");
}

TEST_F(FluidFile, MissingFluidNamesTheFileAndItsFluids)
{
  EXPECT_LAMMPS_ERROR(setup("lj", "file sdpd_ve.fluids kolmogorov_tau3"),
                      "no fluid kolmogorov_tau3 in file sdpd_ve.fluids \\(it defines: shear "
                      "kolmogorov_tau0.02");
}

TEST_F(FluidFile, UnitsMismatchIsRefused)
{
  EXPECT_LAMMPS_ERROR(setup("real", "file sdpd_ve.fluids shear"),
                      "sdpd_ve.fluids requires lj units but real units are in use");
}

TEST_F(FluidFile, MissingFileAndMisplacedKeyword)
{
  EXPECT_LAMMPS_ERROR(setup("lj", "file no_such.fluids shear"), "cannot open .*no_such.fluids");
  restart_instance();
  EXPECT_LAMMPS_ERROR(setup("lj", "file sdpd_ve.fluids"), "file needs a file name and a fluid");
  restart_instance();
  EXPECT_LAMMPS_ERROR(setup("lj", "viscosity 1.0 file sdpd_ve.fluids shear"),
                      "keyword file must directly follow h");
}
