/* -*- c++ -*- ----------------------------------------------------------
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

#ifndef LMP_SDPD_VE_SOLID_BOUNDARY_H
#define LMP_SDPD_VE_SOLID_BOUNDARY_H

#include "pointers.h"

#include <vector>

namespace LAMMPS_NS {
class PairSDPDVE;

// The solid boundary of pair_style sdpd/ve (Howto_sdpd_ve §14): walls and bodies made of solid
// particles (pair_coeff I I h solid). Per solid atom it forms what the fluid sees there, from the
// fluid around it: the rigid velocity gradient of its body, the generalized wall boundary
// condition of Adami, Hu & Adams (2012) (the pressure or stress, the slip velocity that makes the
// fluid velocity vanish on the surface, the noise velocity of the mirror), and in the force stage
// the fluid-solid forces beyond the bulk pair forces (the mirror's noise and, with wall_polymer
// mirror, its polymer force). The pair style owns it and calls its stages; the boundary has its
// own per-atom state and communication (through the pair's comm calls, PairSDPDVE::communicate).
class SDPDVESolidBoundary : protected Pointers {
 public:
  // pair_style keywords of the solid boundary
  struct Settings {
    double gravity[3] = {0.0, 0.0, 0.0};    // gravity gx gy gz: the fluid's body force
    bool wall_acceleration = false;         // the solid atoms' own acceleration too
    bool polymer_mirror = true;             // wall_polymer mirror (else extrapolate)
  };
  // what the stages communicate: the values of solid atoms only
  enum Stage { STAGE_RIGID_SUMS, STAGE_RIGID, STAGE_WALL_SUMS, STAGE_WALL };

  SDPDVESolidBoundary(class LAMMPS *, PairSDPDVE *pair);
  ~SDPDVESolidBoundary() override;

  Settings settings;

  // init_style: the fix STORE/ATOM of wall_acceleration yes (none without solid types)
  void init(bool any_solid);
  void grow(int nmax);
  // stage 2: the rigid velocity gradient of each solid atom's body, then the wall extrapolation
  // (writes Pi_w / d_w^2 of solid atoms into stress_d2); stage 3: the fluid-solid pair forces
  void compute_rigid_gradient(class NeighList *list);
  void compute_extrapolation(class NeighList *list, double **stress_d2);
  void apply_pair_forces(double **stress_d2, bool kappa_flag, int vflag_either);
  // the velocities the pair forces see: v, plus v - v_mirror for solid atoms
  double **velocities_seen() const { return v_seen; }
  // P_i / d_i^2 of fluid atoms for wall_polymer mirror (else null), set by the pair
  double *pressure_over_density2() const { return pressure_d2; }
  bool hydrostatic() const;

  // the most values per atom a stage sends (Comm sizes its buffers by them)
  int forward_size() const;
  int reverse_size() const;
  int pack_forward(Stage stage, int n, const int *list, double *buf, double **stress_d2) const;
  void unpack_forward(Stage stage, int n, int first, const double *buf, double **stress_d2);
  int pack_reverse(Stage stage, int n, int first, double *buf) const;
  void unpack_reverse(Stage stage, int n, const int *list, const double *buf);
  double memory_usage() const;

 private:
  PairSDPDVE *pair;
  class AtomVecSDPDVE *avec = nullptr;
  class FixStoreAtom *acceleration_store = nullptr;
  int nmax = 0;
  double *pressure_d2 = nullptr;
  // per solid atom: the sums over fluid neighbours (wall_sum_count()), v - v_mirror, the mirror's
  // noise velocity; per atom, the velocities the pair forces see
  double **wall_sums = nullptr, **slip = nullptr, **mirror_noise = nullptr, **v_seen = nullptr;
  // per solid atom: A = sum (v_s - v_w) (x) r_sw W, B = sum r_sw (x) r_sw W over solid neighbours
  // and the rigid velocity gradient L = A B^-1 of its body
  double **rigid_sums = nullptr, **rigid_gradient = nullptr;
  // the fluid-solid pairs of the neighbour list (skin included), collected when it is built and
  // grouped by solid atom (a segment of each): i and j as in the list, the fluid atom, the type
  // pair row (type of the solid atom, type of the fluid one)
  struct Segment {
    int wall, begin, end;
  };
  std::vector<Segment> segments;
  std::vector<int> pair_i, pair_j, pair_fluid, pair_types;
  bool pairs_valid = false;
  std::vector<double> columns;    // the scratch of one chunk of a row

  int wall_sum_count() const;
  void destroy_arrays();
  void collect_pairs(class NeighList *list);
  void sum_wall_rows(double **stress_d2);
  void slip_and_noise(double **stress_d2);
  double hydrostatic_pressure(int i, const double *sums);
  template <class Input> void set_row_common(Input &in) const;
  template <class Input> void set_row_atom(Input &in, int wall) const;
  void tally_pair_virial(int i, int j, const double *fi, const double *fi_rev) const;
};

}    // namespace LAMMPS_NS

#endif
