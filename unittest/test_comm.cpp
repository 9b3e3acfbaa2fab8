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

// Communication of atom style sdpd/ve: every field a ghost carries (position, velocity, energy,
// density) equals its owner's (1 and 2 ranks), after borders and after a forward communication,
// ghost velocities across a Lees-Edwards boundary carry the box-rate shift, and the ghosts of a
// polymer fluid get their owner's stress Pi/d^2 from pair sdpd/ve (the conformation itself is
// not sent to ghosts).
#include "lammps_fixture.h"

#include "comm.h"
#include "domain.h"
#include "force.h"
#include "pair_sdpd_ve.h"

#include <cmath>
#include <map>

using namespace SDPDVETest;
using LAMMPS_NS::tagint;

namespace {

struct Record {
  double x[3], v[3], energy, density, lambda[3], evec[6];
};

Record record_of(LAMMPS_NS::LAMMPS *lmp, int i)
{
  auto av = dynamic_cast<LAMMPS_NS::AtomVecSDPDVE *>(lmp->atom->avec);
  Record r;
  for (int k = 0; k < 3; ++k) {
    r.x[k] = lmp->atom->x[i][k];
    r.v[k] = lmp->atom->v[i][k];
    r.lambda[k] = av->lambda[i][k];
  }
  for (int k = 0; k < 6; ++k) r.evec[k] = av->evec[i][k];
  r.energy = av->energy[i];
  r.density = av->density[i];
  return r;
}

// all owned atoms of all ranks, by tag
std::map<tagint, Record> gather_owners(LAMMPS_NS::LAMMPS *lmp)
{
  const int nlocal = lmp->atom->nlocal;
  std::vector<double> mine;
  for (int i = 0; i < nlocal; ++i) {
    Record r = record_of(lmp, i);
    mine.push_back(static_cast<double>(lmp->atom->tag[i]));
    const double *p = reinterpret_cast<const double *>(&r);
    mine.insert(mine.end(), p, p + sizeof(Record) / sizeof(double));
  }
  const std::vector<double> all = allgather(mine, MPI_COMM_WORLD);
  std::map<tagint, Record> owners;
  const size_t stride = 1 + sizeof(Record) / sizeof(double);
  for (size_t k = 0; k + stride <= all.size(); k += stride) {
    Record r;
    std::copy(all.begin() + k + 1, all.begin() + k + stride, reinterpret_cast<double *>(&r));
    owners[static_cast<tagint>(all[k])] = r;
  }
  return owners;
}

}    // namespace

class CommTest : public LammpsTest {
 protected:
  // Compare every ghost with its owner. Returns the number of ghosts whose image lies across the
  // sheared (y) boundary, so that the caller can check the shift was exercised at all.
  int check_ghosts()
  {
    const auto owners = gather_owners(lmp);
    auto atom = lmp->atom;
    auto domain = lmp->domain;
    const double *h = domain->h;
    const double *h_rate = domain->h_rate;
    int nsheared = 0;
    for (int i = atom->nlocal; i < atom->nlocal + atom->nghost; ++i) {
      const auto it = owners.find(atom->tag[i]);
      if (it == owners.end()) {
        ADD_FAILURE() << "ghost of unknown atom " << atom->tag[i];
        continue;
      }
      const Record &o = it->second;
      const Record g = record_of(lmp, i);
      // image of the ghost relative to its owner (box: yz = xz = 0, tilt xy; ghost positions lag
      // the tilt by up to a step between reneighbourings, so positions only identify the image)
      const double nz = std::round((g.x[2] - o.x[2]) / h[2]);
      const double ny = std::round((g.x[1] - o.x[1]) / h[1]);
      const double nx = std::round((g.x[0] - o.x[0] - ny * h[5]) / h[0]);
      // Lees-Edwards: the ghost moves with the image of the box it sits in
      const double dvx = nx * h_rate[0] + ny * h_rate[5] + nz * h_rate[4];
      const double dvy = ny * h_rate[1] + nz * h_rate[3];
      const double dvz = nz * h_rate[2];
      if (ny != 0.0) ++nsheared;
      EXPECT_DOUBLE_EQ(g.v[0], o.v[0] + dvx) << "tag " << atom->tag[i];
      EXPECT_DOUBLE_EQ(g.v[1], o.v[1] + dvy);
      EXPECT_DOUBLE_EQ(g.v[2], o.v[2] + dvz);
      EXPECT_EQ(g.energy, o.energy);
      EXPECT_EQ(g.density, o.density);
    }
    int total = 0;
    MPI_Allreduce(&nsheared, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    return total;
  }

  void perturb_owners(double phase)
  {
    auto av = avec();
    for (int i = 0; i < lmp->atom->nlocal; ++i) {
      const double t = static_cast<double>(lmp->atom->tag[i]);
      av->energy[i] = 2.0 + sin(t + phase);
      av->lambda[i][0] = 1.0 + 0.1 * cos(t * phase);
      av->lambda[i][2] = 0.9 + 0.05 * sin(2 * t);
      const double a = 0.1 * t + phase, c = cos(a), s = sin(a);
      const double u[6] = {c, s, 0, -s, c, 0};
      for (int k = 0; k < 6; ++k) av->evec[i][k] = u[k];
      for (int k = 0; k < 3; ++k) lmp->atom->v[i][k] = 0.1 * sin(t * (k + 1) + phase);
    }
  }
};

TEST_F(CommTest, GhostsEqualOwnersUnderLeesEdwards)
{
  cmds({"units lj", "atom_style sdpd/ve", "atom_modify map array", "comm_modify vel yes",
        "lattice sc 1.0", "region box prism 0 6 0 6 0 6 0 0 0", "create_box 1 box",
        "create_atoms 1 box", "mass 1 1.0", "pair_style zero 1.5", "pair_coeff * *",
        "neighbor 0.3 bin", "timestep 0.01"});
  perturb_owners(0.3);
  for (int i = 0; i < lmp->atom->nlocal; ++i) avec()->density[i] = 1.0 + 0.01 * lmp->atom->tag[i];
  // xy erate 0.05: h_rate[5] = 0.05 * Ly = 0.3 (set when a run of nonzero length is set up)
  cmds({"fix shear all deform 1 xy erate 0.05 remap v", "run 2"});
  ASSERT_NEAR(lmp->domain->h_rate[5], 0.3, 1e-12);
  ASSERT_GT(lmp->atom->nghost, 0);
  EXPECT_GT(check_ghosts(), 0);    // after borders (setup) and the forward comm of each step

  perturb_owners(1.7);    // new owner values reach the ghosts by forward comm alone
  lmp->comm->forward_comm();
  EXPECT_GT(check_ghosts(), 0);
}

TEST_F(CommTest, GhostsOfAPolymerFluidGetTheOwnersStress)
{
  // the owners' conformations perturbed (different on every atom), then one force computation:
  // the pair's Pi/d^2 of each ghost is its owner's, bit for bit, and not the isotropic part alone
  cmds({"units lj", "atom_style sdpd/ve", "atom_modify map array", "comm_modify vel yes",
        "lattice sc 1.0", "region box block 0 6 0 6 0 6", "create_box 1 box", "create_atoms 1 box",
        "mass 1 1.0", "pair_style sdpd/ve temperature 1.0", "neighbor 0.3 bin",
        "pair_coeff 1 1 1.5 viscosity 1.0 eos ideal 1.0 polymer hookean 10 1.0"});
  perturb_owners(0.9);
  cmd("run 0");
  auto pair = dynamic_cast<LAMMPS_NS::PairSDPDVE *>(lmp->force->pair);
  ASSERT_NE(pair, nullptr);
  auto atom = lmp->atom;
  std::vector<double> mine;
  for (int i = 0; i < atom->nlocal; ++i) {
    mine.push_back(static_cast<double>(atom->tag[i]));
    for (int c = 0; c < 6; ++c) mine.push_back(pair->stress_over_density(i)[c]);
  }
  const std::vector<double> all = allgather(mine, MPI_COMM_WORLD);
  std::map<tagint, std::vector<double>> owners;
  for (size_t k = 0; k + 7 <= all.size(); k += 7)
    owners[static_cast<tagint>(all[k])] =
        std::vector<double>(all.begin() + k + 1, all.begin() + k + 7);
  ASSERT_GT(atom->nghost, 0);
  double largest_shear = 0.0;
  for (int i = atom->nlocal; i < atom->nlocal + atom->nghost; ++i) {
    const std::vector<double> &o = owners.at(atom->tag[i]);
    for (int c = 0; c < 6; ++c) ASSERT_EQ(pair->stress_over_density(i)[c], o[c]) << c;
    largest_shear = std::fmax(largest_shear, std::fabs(o[3]));
  }
  EXPECT_GT(largest_shear, 0.0);    // the polymer's shear stress reached the ghosts
}

TEST_F(CommTest, AtomsMigrateWithTheirState)
{
  // atoms crossing subdomain boundaries (and the periodic boundary) keep their fields
  cmds({"units lj", "atom_style sdpd/ve", "atom_modify map array", "comm_modify vel yes",
        "lattice sc 1.0", "region box block 0 6 0 6 0 6", "create_box 1 box", "create_atoms 1 box",
        "mass 1 1.0", "pair_style zero 1.5", "pair_coeff * *", "neighbor 0.3 bin",
        "neigh_modify every 1 delay 0 check no", "timestep 0.1", "velocity all set 1.3 0.7 -0.9",
        "fix move all nve"});
  perturb_owners(0.5);
  for (int i = 0; i < lmp->atom->nlocal; ++i) lmp->atom->v[i][0] = 1.3;
  std::map<tagint, Record> before = gather_owners(lmp);
  cmd("run 30");    // 3 box lengths in x: every atom changed owner at least once with 2 ranks
  const auto after = gather_owners(lmp);
  ASSERT_EQ(after.size(), before.size());
  for (const auto &kv : after) {
    const Record &a = kv.second, &b = before.at(kv.first);
    EXPECT_EQ(a.energy, b.energy);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.lambda[k], b.lambda[k]);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(a.evec[k], b.evec[k]);
  }
  check_ghosts();    // unsheared box: equality only
}

TEST_F(CommTest, RankWithoutAtoms)
{
  // Fluid in the left quarter of a box that is not periodic in x: with 2 ranks the right one
  // holds neither atoms nor ghosts. The pair and fix must run there (they take the base
  // pointers of per-atom arrays that have no entries), with every noise on.
  int np;
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  cmds({"units lj", "dimension 2", "boundary f p p", "atom_style sdpd/ve", "comm_modify vel yes",
        fmt::format("processors {} 1 1", np), "region box block 0 4 0 1 -0.05 0.05",
        "create_box 1 box", "region fluid block 0 1 0 1 -0.05 0.05", "lattice sq 100",
        "create_atoms 1 region fluid", "mass 1 0.01",
        "pair_style sdpd/ve temperature 1.0e-3 noise yes seed 5",
        "pair_coeff 1 1 0.15 viscosity 1.0 eos ideal 1.0 polymer hookean 10 1.0",
        "fix integrate all sdpd/ve noise tensor seed 3", "fix plane all enforce2d",
        "timestep 1.0e-4"});
  const auto natoms = lmp->atom->natoms;
  cmd("run 10");
  const double n = lmp->atom->nlocal + lmp->atom->nghost;
  double fewest = 0.0;
  MPI_Allreduce(&n, &fewest, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  if (np > 1) EXPECT_EQ(fewest, 0.0) << "a rank without atoms was meant to be tested";
  EXPECT_EQ(lmp->atom->natoms, natoms);    // none lost
}
