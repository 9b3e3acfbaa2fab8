// Shared helpers for the sdpd-ve tests: a LAMMPS instance driven through its C++ interface.
#ifndef SDPD_VE_LAMMPS_FIXTURE_H
#define SDPD_VE_LAMMPS_FIXTURE_H

#include "atom.h"
#include "atom_vec_sdpd_ve.h"
#include "exceptions.h"
#include "input.h"
#include "lammps.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <regex>
#include <string>
#include <vector>

namespace SDPDVETest {

class LammpsTest : public ::testing::Test {
 protected:
  LAMMPS_NS::LAMMPS *lmp = nullptr;

  void SetUp() override { start(); }
  void TearDown() override { stop(); }

  void start()
  {
    const char *args[] = {"sdpd_ve_test", "-log", "none", "-echo", "none", "-screen", "none",
                          "-nocite"};
    lmp = new LAMMPS_NS::LAMMPS(8, const_cast<char **>(args), MPI_COMM_WORLD);
  }
  void stop()
  {
    delete lmp;
    lmp = nullptr;
  }
  void restart_instance()
  {
    stop();
    start();
  }
  void cmd(const std::string &line) { lmp->input->one(line); }
  void cmds(const std::vector<std::string> &lines)
  {
    for (const auto &l : lines) cmd(l);
  }
  LAMMPS_NS::AtomVecSDPDVE *avec() const
  {
    return dynamic_cast<LAMMPS_NS::AtomVecSDPDVE *>(lmp->atom->avec);
  }
  int rank() const
  {
    int me;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    return me;
  }
  int nprocs() const
  {
    int n;
    MPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
  }
};

// Concatenation of every rank's values, in rank order, on every rank of comm.
inline std::vector<double> allgather(const std::vector<double> &mine, MPI_Comm comm)
{
  int np;
  MPI_Comm_size(comm, &np);
  int n = mine.size();
  std::vector<int> counts(np), displs(np, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int p = 1; p < np; ++p) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<double> all(displs.back() + counts.back());
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE,
                 comm);
  return all;
}

// The LAMMPS error message thrown by running `lines`, or "" if they ran without error.
inline std::string error_of(LAMMPS_NS::LAMMPS *lmp, const std::vector<std::string> &lines)
{
  try {
    for (const auto &l : lines) lmp->input->one(l);
  } catch (LAMMPS_NS::LAMMPSException &e) {
    return e.what();
  }
  return "";
}

}    // namespace SDPDVETest

// Asserts that the commands fail with a LAMMPS error whose message matches the regex.
#define EXPECT_LAMMPS_ERROR(lines, pattern)                                              \
  do {                                                                                   \
    const std::string msg_ = SDPDVETest::error_of(lmp, lines);                           \
    EXPECT_FALSE(msg_.empty()) << "expected an error matching: " << (pattern);           \
    EXPECT_TRUE(std::regex_search(msg_, std::regex(pattern))) << "error was: " << msg_;  \
  } while (0)

#endif
