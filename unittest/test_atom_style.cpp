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

// Atom style sdpd/ve: initial state, data-file and restart round trips, the sdpd/ve/set command,
// compute property/atom outputs and the errors for malformed input.
#include "lammps_fixture.h"

#include "compute.h"
#include "modify.h"
#include "sdpd_ve_eigenpairs.h"

#include <cmath>
#include <fstream>
#include <map>

using namespace SDPDVETest;

namespace {

// Every per-atom value the style stores, keyed by atom ID (serial tests: all atoms are local).
std::map<LAMMPS_NS::tagint, std::vector<double>> state_by_tag(LAMMPS_NS::LAMMPS *lmp)
{
  auto atom = lmp->atom;
  auto av = dynamic_cast<LAMMPS_NS::AtomVecSDPDVE *>(atom->avec);
  std::map<LAMMPS_NS::tagint, std::vector<double>> s;
  for (int i = 0; i < atom->nlocal; ++i) {
    std::vector<double> v;
    for (int k = 0; k < 3; ++k) v.push_back(atom->x[i][k]);
    for (int k = 0; k < 3; ++k) v.push_back(atom->v[i][k]);
    v.push_back(atom->type[i]);
    v.push_back(av->energy[i]);
    for (int k = 0; k < 3; ++k) v.push_back(av->lambda[i][k]);
    for (int k = 0; k < 6; ++k) v.push_back(av->evec[i][k]);
    s[atom->tag[i]] = v;
  }
  return s;
}

// a box of 27 (3D) or 9 (2D) particles with non-trivial velocities, energies and conformations
std::vector<std::string> sample_system(int dimension)
{
  std::vector<std::string> c = {"units lj", fmt::format("dimension {}", dimension),
                                "atom_style sdpd/ve", "atom_modify map array", "lattice sq 1.0"};
  if (dimension == 3) {
    c.back() = "lattice sc 1.0";
    c.push_back("region box block 0 3 0 3 0 3");
  } else
    c.push_back("region box block 0 3 0 3 -0.5 0.5");
  c.insert(c.end(),
           {"create_box 2 box", "create_atoms 1 box", "mass * 1.5",
            "velocity all create 1.0 4928459 loop geom", "variable e atom 1.0+0.1*x+0.01*y*y",
            "variable a atom 1.0+0.2*sin(x+2*y)", "variable b atom 0.8+0.1*cos(y)",
            "variable s atom 0.3*sin(x*y+z)", "variable t atom 0.1*cos(x-z)",
            "variable r atom 0.05*sin(3*z+x)", "group high id > 13", "set group high type 2",
            "sdpd/ve/set all energy v_e"});
  if (dimension == 3)
    c.push_back("sdpd/ve/set all conformation v_a v_b 1.1 v_s v_t v_r");
  else
    c.push_back("sdpd/ve/set all conformation v_a v_b v_s");
  return c;
}

void write_file(const std::string &name, const std::string &text)
{
  std::ofstream(name) << text;
}

// one-atom data file with the given Atoms line, Velocities line (if any) and dimension
std::string one_atom_data(const std::string &atom_line, int dimension,
                          const std::string &velocity_line = "")
{
  std::string text = fmt::format("test data\n\n1 atoms\n1 atom types\n0 2 xlo xhi\n0 2 ylo yhi\n"
                                 "{} zlo zhi\n\nMasses\n\n1 1.0\n\nAtoms # sdpd/ve\n\n{}\n",
                                 dimension == 3 ? "0 2" : "-0.5 0.5", atom_line);
  if (!velocity_line.empty()) text += fmt::format("\nVelocities\n\n{}\n", velocity_line);
  return text;
}

}    // namespace

TEST_F(LammpsTest, StyleIsSdpdVe)
{
  cmds({"atom_style sdpd/ve"});
  ASSERT_NE(avec(), nullptr);
}

TEST_F(LammpsTest, CreateAtomsStartsAtIdentity)
{
  cmds({"atom_style sdpd/ve", "lattice sc 1.0", "region box block 0 3 0 3 0 3", "create_box 1 box",
        "create_atoms 1 box"});
  auto av = avec();
  ASSERT_EQ(lmp->atom->nlocal, 27);
  for (int i = 0; i < lmp->atom->nlocal; ++i) {
    EXPECT_EQ(av->energy[i], 0.0);
    EXPECT_EQ(av->density[i], 0.0);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(av->lambda[i][a], 1.0);
      if (a < 2)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(av->evec[i][3 * a + k], a == k ? 1.0 : 0.0);
    }
  }
}

TEST_F(LammpsTest, SetConformationAndPropertyAtom)
{
  cmds(sample_system(3));
  cmds({"compute p all property/atom cxx cyy czz cxy cxz cyz energy lambda1 u1x kxy density",
        "run 0"});
  auto c = lmp->modify->get_compute_by_id("p");
  c->compute_peratom();
  auto atom = lmp->atom;
  auto av = avec();
  for (int i = 0; i < atom->nlocal; ++i) {
    const double x = atom->x[i][0], y = atom->x[i][1], z = atom->x[i][2];
    const double expected[] = {
        1.0 + 0.2 * sin(x + 2 * y),  0.8 + 0.1 * cos(y), 1.1,
        0.3 * sin(x * y + z),        0.1 * cos(x - z),   0.05 * sin(3 * z + x),
        1.0 + 0.1 * x + 0.01 * y * y};
    for (int k = 0; k < 7; ++k) EXPECT_NEAR(c->array_atom[i][k], expected[k], 1e-13) << k;
    EXPECT_EQ(c->array_atom[i][7], av->lambda[i][0]);
    EXPECT_EQ(c->array_atom[i][8], av->evec[i][0]);
    EXPECT_EQ(c->array_atom[i][9], av->kappa[i][1]);
    EXPECT_EQ(c->array_atom[i][10], av->density[i]);
    EXPECT_LT(SDPDVE::orthonormality_error(av->evec[i]), 1e-14);
  }
}

TEST_F(LammpsTest, SetConformation2D)
{
  cmds(sample_system(2));
  auto av = avec();
  for (int i = 0; i < lmp->atom->nlocal; ++i) {
    EXPECT_EQ(SDPDVE::out_of_plane_error(av->lambda[i], av->evec[i]), 0.0);
    const auto c = SDPDVE::tensor_from_eigenpairs(av->lambda[i], av->evec[i]);
    EXPECT_NEAR(c(0, 1), 0.3 * sin(lmp->atom->x[i][0] * lmp->atom->x[i][1]), 1e-13);
  }
}

class DataRoundTrip : public LammpsTest, public ::testing::WithParamInterface<int> {};

TEST_P(DataRoundTrip, WriteDataReadsBackIdentical)
{
  const int dim = GetParam();
  cmds(sample_system(dim));
  const auto before = state_by_tag(lmp);
  const std::string file = fmt::format("roundtrip_{}d.data", dim);
  cmd("write_data " + file);
  restart_instance();
  cmds({"units lj", fmt::format("dimension {}", dim), "atom_style sdpd/ve", "atom_modify map array",
        "read_data " + file});
  EXPECT_EQ(state_by_tag(lmp), before);    // bit for bit
}

TEST_P(DataRoundTrip, RestartReadsBackIdentical)
{
  const int dim = GetParam();
  cmds(sample_system(dim));
  const auto before = state_by_tag(lmp);
  const std::string file = fmt::format("roundtrip_{}d.restart", dim);
  cmd("write_restart " + file);
  restart_instance();
  cmds({"read_restart " + file});
  ASSERT_NE(avec(), nullptr);
  EXPECT_EQ(state_by_tag(lmp), before);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, DataRoundTrip, ::testing::Values(2, 3));

TEST_F(LammpsTest, AtomStyleRedefinedKeepsOneFieldEntry)
{
  cmds({"atom_style sdpd/ve", "atom_style sdpd/ve"});
  int n = 0;
  for (const auto &p : lmp->atom->peratom) n += (p.name == "sdpdve_lambda");
  EXPECT_EQ(n, 1);
  cmds({"region box block 0 2 0 2 0 2", "create_box 1 box", "create_atoms 1 single 1 1 1"});
  EXPECT_EQ(avec()->lambda[0][1], 1.0);
}

// The fields are reachable as custom properties (Atom::extract, i.e. the library's and Python's
// extract_atom; dump custom; set) in place, after the arrays grow, and after read_restart
// re-creates the style (before: extract("density") and every other name gave nullptr).
TEST_F(LammpsTest, FieldsAreCustomPropertiesInPlace)
{
  const auto check_in_place = [this](const char *when) {
    auto atom = lmp->atom;
    auto av = avec();
    EXPECT_EQ(atom->extract("d_density"), av->density) << when;
    EXPECT_EQ(atom->extract("d_energy"), av->energy) << when;
    EXPECT_EQ(atom->extract("d2_lambda"), av->lambda) << when;
    EXPECT_EQ(atom->extract("d2_evec"), av->evec) << when;
    EXPECT_EQ(atom->extract("d2_kappa"), av->kappa) << when;
    EXPECT_EQ(atom->extract_datatype("d2_lambda"), 3 /* LAMMPS_DOUBLE_2D */) << when;
    EXPECT_EQ(atom->extract_size("d2_lambda", 5 /* LMP_SIZE_COLS */), 3) << when;
    EXPECT_EQ(atom->extract_size("d2_evec", 5 /* LMP_SIZE_COLS */), SDPDVE::NEVEC) << when;
    EXPECT_EQ(atom->extract_size("d_energy", 4 /* LMP_SIZE_ROWS */), atom->nlocal + atom->nghost)
        << when;
  };
  cmds(sample_system(3));
  check_in_place("after create_atoms");
  const int nmax = lmp->atom->nmax;
  cmds({"region more block 0 3 0 3 3 2000", "change_box all z final 0 2000",
        "create_atoms 1 region more"});
  ASSERT_GT(lmp->atom->nmax, nmax);    // the arrays were re-allocated
  check_in_place("after the arrays grew");
  // set and compute property/atom (the path dump custom takes too) act on the fields themselves
  cmds({"set atom 5 d_energy 2.5", "set atom 6 d_density 0.75"});
  EXPECT_EQ(avec()->energy[lmp->atom->map(5)], 2.5);
  EXPECT_EQ(avec()->density[lmp->atom->map(6)], 0.75);
  cmds({"compute p all property/atom d_energy d2_lambda[2] energy lambda2", "run 0"});
  auto c = lmp->modify->get_compute_by_id("p");
  c->compute_peratom();
  for (int i = 0; i < lmp->atom->nlocal; ++i) {
    EXPECT_EQ(c->array_atom[i][0], c->array_atom[i][2]);
    EXPECT_EQ(c->array_atom[i][1], c->array_atom[i][3]);
  }
  cmd("write_restart custom_alias.restart");
  restart_instance();
  cmds({"read_restart custom_alias.restart"});
  check_in_place("after read_restart");
  EXPECT_EQ(avec()->energy[lmp->atom->map(5)], 2.5);
  // a property of the same name made by the user cannot take the storage
  EXPECT_LAMMPS_ERROR({"fix mine all property/atom d_energy"}, "vector name already exists");
}

// ---- malformed input ----------------------------------------------------------------------

TEST_F(LammpsTest, DataFileWrongColumnCount)
{
  write_file("bad_columns.data", one_atom_data("1 1 0.0 1 1 1 0.5 0.5", 3));
  EXPECT_LAMMPS_ERROR(
      std::vector<std::string>({"atom_style sdpd/ve", "read_data bad_columns.data"}),
      "Incorrect format in Atoms section");
}

TEST_F(LammpsTest, DataFileNonPositiveEigenvalue)
{
  write_file("bad_lambda.data", one_atom_data("1 1 0.0 1 -0.5 1 0.5 0.5 0.5", 3));
  EXPECT_LAMMPS_ERROR(std::vector<std::string>({"atom_style sdpd/ve", "read_data bad_lambda.data"}),
                      "atom 1 .*eigenvalue lambda2 = -0.5 \\(must be > 0\\)");
}

TEST_F(LammpsTest, DataFileEigenvectorsNotOrthonormal)
{
  write_file("bad_evec.data",
             one_atom_data("1 1 0.0 1 1 1 0.5 0.5 0.5", 3, "1 0 0 0 1 0.01 0 0 1 0"));
  EXPECT_LAMMPS_ERROR(std::vector<std::string>({"atom_style sdpd/ve", "read_data bad_evec.data"}),
                      "atom 1 in the Velocities section .*not orthonormal .*> 1e-06");
}

TEST_F(LammpsTest, DataFile2DOutOfPlane)
{
  // eigenvectors rotated about x: orthonormal, but u2 and u3 leave the plane
  const double s = std::sqrt(0.5);
  write_file(
      "bad_2d.data",
      one_atom_data("1 1 0.0 1 1 1 0.5 0.5 0.0", 2, fmt::format("1 0 0 0 1 0 0 0 {} {}", s, s)));
  EXPECT_LAMMPS_ERROR(
      std::vector<std::string>({"dimension 2", "atom_style sdpd/ve", "read_data bad_2d.data"}),
      "atom 1 .*out-of-plane conformation components in 2D");
}

TEST_F(LammpsTest, DataFile2DOutOfPlaneEigenvalue)
{
  write_file("bad_2d_lambda.data", one_atom_data("1 1 0.0 1 1 1.2 0.5 0.5 0.0", 2));
  EXPECT_LAMMPS_ERROR(std::vector<std::string>(
                          {"dimension 2", "atom_style sdpd/ve", "read_data bad_2d_lambda.data"}),
                      "atom 1 in the Atoms section has lambda3 = 1.2 in 2D");
}

TEST_F(LammpsTest, DataFile2DInPlaceAccepted)
{
  const double s = std::sqrt(0.5);
  write_file("good_2d.data",
             one_atom_data("1 1 0.0 1.5 0.5 1 0.5 0.5 0.0", 2,
                           fmt::format("1 0 0 0 {} {} 0 {} {} 0", s, s, -s, s)));
  EXPECT_EQ(error_of(lmp, {"dimension 2", "atom_style sdpd/ve", "read_data good_2d.data"}), "");
}

TEST_F(LammpsTest, SetCommandErrors)
{
  cmds({"atom_style sdpd/ve", "region box block 0 2 0 2 0 2", "create_box 1 box",
        "create_atoms 1 single 1 1 1"});
  EXPECT_LAMMPS_ERROR(std::vector<std::string>({"sdpd/ve/set all conformation 1 1 1 2 0 0"}),
                      "atom 1 is not positive definite");
  EXPECT_LAMMPS_ERROR(std::vector<std::string>({"sdpd/ve/set all conformation 1 1 1"}),
                      "needs 6 values in 3D");
  EXPECT_LAMMPS_ERROR(std::vector<std::string>({"sdpd/ve/set all temperature 1"}),
                      "unknown keyword temperature");
  EXPECT_LAMMPS_ERROR(std::vector<std::string>({"sdpd/ve/set nogroup energy 1"}),
                      "could not find group ID nogroup");
  EXPECT_LAMMPS_ERROR(std::vector<std::string>({"sdpd/ve/set all energy v_missing"}),
                      "variable missing does not exist");
  EXPECT_LAMMPS_ERROR(std::vector<std::string>({"sdpd/ve/set all energy abc"}),
                      "Sdpd/ve/set: energy must be a number \\(got 'abc'\\)");
}

TEST_F(LammpsTest, SetRequiresAtomStyle)
{
  cmds({"atom_style atomic", "region box block 0 2 0 2 0 2", "create_box 1 box"});
  EXPECT_LAMMPS_ERROR(std::vector<std::string>({"sdpd/ve/set all energy 1"}),
                      "requires atom style sdpd/ve");
}

// dump image writes PNG and JPEG (the build links libpng and libjpeg), colouring by a
// conformation component
TEST_F(LammpsTest, DumpImageWritesPngAndJpeg)
{
  cmds(SDPDVETest::lattice_box(2, 8, false));
  cmds({"pair_style sdpd/ve temperature 1e-4",
        "pair_coeff * * 0.1875 viscosity 0.1 eos ideal 1.0 polymer hookean 10 1.0",
        "sdpd/ve/set all conformation 1.2 0.9 0.1", "compute c all property/atom cxy",
        "variable cxy atom c_c", "dump png all image 1 dump_image_test.*.png v_cxy type",
        "dump jpg all image 1 dump_image_test.*.jpg type type", "run 0"});
  const std::pair<const char *, std::string> files[] = {
      {"dump_image_test.0.png", std::string("\x89PNG", 4)},
      {"dump_image_test.0.jpg", "\xff\xd8\xff"}};
  for (const auto &f : files) {
    std::ifstream in(f.first, std::ios::binary);
    ASSERT_TRUE(in.good()) << f.first << " was not written";
    std::string head(f.second.size(), '\0');
    in.read(&head[0], head.size());
    EXPECT_EQ(head, f.second) << f.first << " does not start with its format's signature";
  }
}
