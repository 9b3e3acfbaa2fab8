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

#include "sdpd_ve_solid_boundary.h"

#include "atom.h"
#include "atom_vec_sdpd_ve.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_store_atom.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_sdpd_ve.h"
#include "pair_sdpd_ve_rows.h"
#include "update.h"

#include "sdpd_ve_noise.h"
#include "sdpd_ve_virial.h"
#include "sdpd_ve_wall.h"

#include <Eigen/Dense>

#include <algorithm>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::SDPDVERows;

namespace {
// per solid atom: the Shepard weight, Pi (6), the friction flux (3), Gamma (6); then the
// hydrostatic moment (3), formed and communicated only with gravity or wall_acceleration
constexpr int SUM_W = 0, SUM_P = 1, SUM_FLUX = 7, SUM_GAMMA = 10, SUM_MOMENT = 16;
constexpr int WALL_SUMS_BASE = 16, WALL_SUMS_ALL = 19;
constexpr int WALL_FORWARD = 12;    // Pi/d^2 (6), v - v_mirror (3), the mirror's noise (3)
constexpr int RIGID_SUMS = 18;      // A and B of the rigid velocity gradient (9 each)
constexpr int RIGID_FORWARD = 9;    // the rigid velocity gradient L
// the fix STORE/ATOM of wall_acceleration yes (sdpd_ve_wall.h update_wall_acceleration)
const char *const ACCELERATION_STORE_ID = "SDPD_VE_WALL_ACCELERATION";
}    // namespace

SDPDVESolidBoundary::SDPDVESolidBoundary(LAMMPS *lmp, PairSDPDVE *pair_in) :
    Pointers(lmp), pair(pair_in)
{
}

SDPDVESolidBoundary::~SDPDVESolidBoundary()
{
  destroy_arrays();
}

void SDPDVESolidBoundary::destroy_arrays()
{
  memory->destroy(pressure_d2);
  memory->destroy(wall_sums);
  memory->destroy(slip);
  memory->destroy(mirror_noise);
  memory->destroy(v_seen);
  memory->destroy(rigid_sums);
  memory->destroy(rigid_gradient);
}

bool SDPDVESolidBoundary::hydrostatic() const
{
  const double *g = settings.gravity;
  return settings.wall_acceleration || g[0] != 0.0 || g[1] != 0.0 || g[2] != 0.0;
}

int SDPDVESolidBoundary::wall_sum_count() const
{
  return hydrostatic() ? WALL_SUMS_ALL : WALL_SUMS_BASE;
}

int SDPDVESolidBoundary::forward_size() const
{
  return std::max(WALL_FORWARD, RIGID_FORWARD);
}

int SDPDVESolidBoundary::reverse_size() const
{
  return std::max(WALL_SUMS_ALL, RIGID_SUMS);
}

/* ----------------------------------------------------------------------
   the solid atoms' velocities of the previous force evaluation, for their acceleration: kept by
   a fix STORE/ATOM, which migrates them and writes them to restart files (created again here
   after read_restart, it takes them back); kept when the pair style is re-issued
------------------------------------------------------------------------- */

void SDPDVESolidBoundary::init(bool any_solid)
{
  avec = dynamic_cast<AtomVecSDPDVE *>(atom->avec);
  pairs_valid = false;    // the lists are built again at setup
  acceleration_store = nullptr;
  if (settings.wall_acceleration && !any_solid && comm->me == 0)
    error->warning(FLERR,
                   "Pair style sdpd/ve: wall_acceleration yes has no effect without "
                   "solid types (pair_coeff I I h solid)");
  if (!settings.wall_acceleration || !any_solid) return;
  acceleration_store = dynamic_cast<FixStoreAtom *>(modify->get_fix_by_id(ACCELERATION_STORE_ID));
  if (!acceleration_store)
    acceleration_store = dynamic_cast<FixStoreAtom *>(modify->add_fix(fmt::format(
        "{} all STORE/ATOM {} 0 0 1", ACCELERATION_STORE_ID, SDPDVE::WALL_ACCELERATION_COLUMNS)));
}

void SDPDVESolidBoundary::grow(int nmax_new)
{
  const bool want_pressure = settings.polymer_mirror;
  if (nmax_new <= nmax && wall_sums && want_pressure == (pressure_d2 != nullptr)) return;
  nmax = std::max(nmax_new, 1);
  destroy_arrays();
  if (want_pressure) memory->create(pressure_d2, nmax, "pair:pressure_d2");
  memory->create(rigid_sums, nmax, RIGID_SUMS, "pair:rigid_sums");
  memory->create(rigid_gradient, nmax, 9, "pair:rigid_gradient");
  memory->create(wall_sums, nmax, WALL_SUMS_ALL, "pair:wall_sums");
  memory->create(slip, nmax, 3, "pair:wall_slip");
  memory->create(mirror_noise, nmax, 3, "pair:wall_noise");
  memory->create(v_seen, nmax, 3, "pair:v_eff");
}

/* ----------------------------------------------------------------------
   stage 2, solid atoms: the velocity gradient of the rigid motion of each solid atom's body (or
   wall), L = A B^-1 with A = sum_s (v_s - v_w) (x) (x_s - x_w) W and B = sum_s (x_s - x_w) (x)
   (x_s - x_w) W over its solid neighbours s: exact for any rigid motion (v_s - v_w =
   Omega x (x_s - x_w)) whatever the neighbours, as long as they span the D dimensions. The wall
   extrapolation then mirrors the fluid velocity relative to the body's motion at the fluid
   particle, so that a fluid co-rotating with a body is left alone (Howto_sdpd_ve §14). Zero for
   walls that translate. Relative velocities and positions: unchanged by Lees-Edwards shifts.
   With friction central the friction tensor of a pair is along e_fw, and e_fw . L r_fw = 0 for
   the antisymmetric L of a rigid motion: the gradient drops out of the mirror (not computed).
------------------------------------------------------------------------- */

void SDPDVESolidBoundary::compute_rigid_gradient(NeighList *list)
{
  if (pair->central_friction()) return;
  const SDPDVEMaterial &material = pair->material();
  double **x = atom->x;
  double **v = atom->v;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int nclear = newton_pair ? nlocal + atom->nghost : nlocal;
  for (int i = 0; i < nclear; i++)
    if (material.solid(type[i]))    // the sums of solid atoms only (nothing else reads them)
      for (int k = 0; k < RIGID_SUMS; k++) rigid_sums[i][k] = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int itype = type[i];
    if (!material.solid(itype)) continue;
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      if (!material.solid(jtype)) continue;
      const double r[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
      const double rsq = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
      if (rsq >= pair->cutsq[itype][jtype] || rsq == 0.0) continue;
      const double w = material.kernel(itype, jtype).value(std::sqrt(rsq));
      const double dv[3] = {v[j][0] - v[i][0], v[j][1] - v[i][1], v[j][2] - v[i][2]};
      // the same products for i and j: (v_j - v_i)(x_j - x_i) = (v_i - v_j)(x_i - x_j)
      for (const int a : {i, j}) {
        if (a >= nclear) continue;
        double *sum = rigid_sums[a];
        for (int m = 0; m < 3; m++)
          for (int n = 0; n < 3; n++) {
            sum[3 * m + n] += w * dv[m] * r[n];
            sum[9 + 3 * m + n] += w * r[m] * r[n];
          }
      }
    }
  }
  if (newton_pair) pair->communicate_reverse(STAGE_RIGID_SUMS, RIGID_SUMS);
  const int dimension = domain->dimension;
  for (int i = 0; i < nlocal; i++) {
    for (int k = 0; k < 9; k++) rigid_gradient[i][k] = 0.0;
    if (!material.solid(type[i])) continue;
    const double *sum = rigid_sums[i];
    // L = A B^-1 over the D x D block (B symmetric positive definite unless the solid
    // neighbours lie on a line or plane: then no rotation is extrapolated)
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), B = Eigen::Matrix3d::Identity();
    for (int m = 0; m < dimension; m++)
      for (int n = 0; n < dimension; n++) {
        A(m, n) = sum[3 * m + n];
        B(m, n) = sum[9 + 3 * m + n];
      }
    Eigen::LDLT<Eigen::Matrix3d> ldlt(B);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-12 * B.trace())) continue;
    const Eigen::Matrix3d L = ldlt.solve(A.transpose()).transpose();    // A B^-1, B symmetric
    for (int m = 0; m < 3; m++)
      for (int n = 0; n < 3; n++) rigid_gradient[i][3 * m + n] = L(m, n);
  }
  pair->communicate_forward(STAGE_RIGID, RIGID_FORWARD);
}

/* ----------------------------------------------------------------------
   stage 2, solid atoms (Howto_sdpd_ve §14): the generalized wall boundary condition of Adami,
   Hu & Adams (2012). For each solid atom w, over its fluid neighbours f: the Shepard average
   (weights W(r_wf)) of the fluid's reversible stress, Pi_w = sum Pi_f W / sum W (of its pressure
   alone with wall_polymer mirror, apply_pair_forces() adds the polymer); and the fluid's
   velocity relative to the body's rigid motion averaged with the pairs' friction tensors as
   weights, s_w = Gamma_w^-1 sum A_fw (v_f - v_w - L_w r_fw), Gamma_w = sum A_fw: the viscous
   terms see the solid at v_w - s_w, which makes the velocity vanish on the surface. With noise,
   the random velocity y_w that the mirror needs for fluctuation-dissipation (sdpd_ve_wall.h),
   applied to the friction alone by apply_pair_forces(). The relative velocity is what is summed
   and communicated, so that Lees-Edwards' velocity shifts of ghost atoms cancel. A solid atom
   without fluid neighbours keeps Pi = 0 and its own velocity (it interacts with no fluid).
------------------------------------------------------------------------- */

void SDPDVESolidBoundary::compute_extrapolation(NeighList *list, double **stress_d2)
{
  const SDPDVEMaterial &material = pair->material();
  const int *type = atom->type;
  const int nclear = force->newton_pair ? atom->nlocal + atom->nghost : atom->nlocal;
  const int nsums = wall_sum_count();
  for (int i = 0; i < nclear; i++)
    if (material.solid(type[i]))    // the sums of solid atoms only (nothing else reads them)
      for (int k = 0; k < nsums; k++) wall_sums[i][k] = 0.0;
  // the fluid-solid pairs of the neighbour list, collected again in the step of each rebuild
  // (neighbor->ago == 0; neighbor->ncalls would not do: it restarts at every run's init)
  if (neighbor->ago == 0 || !pairs_valid) collect_pairs(list);
  sum_wall_rows(stress_d2);
  if (force->newton_pair) pair->communicate_reverse(STAGE_WALL_SUMS, nsums);
  slip_and_noise(stress_d2);
  pair->communicate_forward(STAGE_WALL, WALL_FORWARD);
  const int nall = atom->nlocal + atom->nghost;
  double **v = atom->v;
  for (int i = 0; i < nall; i++)
    for (int c = 0; c < 3; c++)
      v_seen[i][c] = v[i][c] + (material.solid(type[i]) ? slip[i][c] : 0.0);
}

// the fluid-solid pairs of the neighbour list, grouped by solid atom in list order within each
// (a stable sort)
void SDPDVESolidBoundary::collect_pairs(NeighList *list)
{
  const SDPDVEMaterial &material = pair->material();
  const int *type = atom->type;
  const int stride = material.rows().stride;
  struct Candidate {
    int i, j, wall, fluid;
  };
  std::vector<Candidate> found;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (material.solid(type[i]) == material.solid(type[j])) continue;
      const int wall = material.solid(type[i]) ? i : j;
      found.push_back({i, j, wall, wall == i ? j : i});
    }
  }
  std::stable_sort(found.begin(), found.end(), [](const Candidate &a, const Candidate &b) {
    return a.wall < b.wall;
  });
  segments.clear();
  pair_i.resize(found.size());
  pair_j.resize(found.size());
  pair_fluid.resize(found.size());
  pair_types.resize(found.size());
  for (size_t k = 0; k < found.size(); k++) {
    const Candidate &c = found[k];
    pair_i[k] = c.i;
    pair_j[k] = c.j;
    pair_fluid[k] = c.fluid;
    pair_types[k] = type[c.wall] * stride + type[c.fluid];
    if (segments.empty() || segments.back().wall != c.wall)
      segments.push_back({c.wall, static_cast<int>(k), static_cast<int>(k)});
    segments.back().end = static_cast<int>(k) + 1;
  }
  pairs_valid = true;
}

// what both wall rows read (SDPDVERows::WallRowCommon): the per-atom arrays and type pair rows,
// then per solid atom its own values
template <class Input> void SDPDVESolidBoundary::set_row_common(Input &in) const
{
  const SDPDVEMaterial::Rows &rows = pair->material().rows();
  in.z_factor = domain->dimension == 3 ? 1.0 : 0.0;
  in.x_all = atom->x[0];
  in.v_all = atom->v[0];
  in.d_all = avec->density;
  in.inv_h = rows.inv_h.data();
  in.w0 = rows.w0.data();
  in.friction_a = rows.friction_a.data();
  in.friction_b = rows.friction_b.data();
  in.force_cutsq = rows.force_cutsq.data();
}

template <class Input> void SDPDVESolidBoundary::set_row_atom(Input &in, int wall) const
{
  for (int c = 0; c < 3; c++) {
    in.x[c] = atom->x[wall][c];
    in.v[c] = atom->v[wall][c];
  }
  in.d = avec->density[wall];
}

// per solid atom, its pairs in chunks (SDPDVERows::wall_row), into wall_sums
void SDPDVESolidBoundary::sum_wall_rows(double **stress_d2)
{
  const int nclear = force->newton_pair ? atom->nlocal + atom->nghost : atom->nlocal;
  const bool moment = hydrostatic();
  const WallRowFn wall_row = wall_row_for(pair->kernel(), !pressure_d2, moment);
  WallRowInput in;
  set_row_common(in);
  in.p_all = pressure_d2 ? pressure_d2 : stress_d2[0];
  in.type = atom->type;
  in.mass = atom->mass;
  for (const Segment &seg : segments) {
    const int wall = seg.wall;
    if (wall >= nclear) continue;    // a ghost's sums, with newton off: its owner forms them
    set_row_atom(in, wall);
    for (int k = 0; k < 9; k++) in.L[k] = pair->central_friction() ? 0.0 : rigid_gradient[wall][k];
    WallRowSums total = {};
    for (int start = seg.begin; start < seg.end; start += ROW_CHUNK) {
      const int n = std::min(ROW_CHUNK, seg.end - start);
      WallRowSums sums;
      wall_row(in, pair_fluid.data() + start, pair_types.data() + start, n, sums);
      total.w += sums.w;
      for (int c = 0; c < 6; c++) total.p[c] += sums.p[c];
      for (int c = 0; c < 3; c++) {
        total.moment[c] += sums.moment[c];
        total.flux[c] += sums.flux[c];
      }
      for (int c = 0; c < 6; c++) total.gamma[c] += sums.gamma[c];
    }
    double *sum = wall_sums[wall];
    sum[SUM_W] += total.w;
    // wall_polymer mirror: the solid atom carries the pressure only
    for (int c = 0; c < 6; c++)
      sum[SUM_P + c] += pressure_d2 ? (c < 3 ? total.p[0] : 0.0) : total.p[c];
    for (int c = 0; c < 3; c++) sum[SUM_FLUX + c] += total.flux[c];
    for (int c = 0; c < 6; c++) sum[SUM_GAMMA + c] += total.gamma[c];
    if (moment)    // sum W rho_f r_fw, for the hydrostatic pressure carried to x_w
      for (int c = 0; c < 3; c++) sum[SUM_MOMENT + c] += total.moment[c];
  }
}

// Adami's hydrostatic term -(g - a_w) . sum W rho_f r_fw of solid atom i (Howto_sdpd_ve §14)
double SDPDVESolidBoundary::hydrostatic_pressure(int i, const double *sums)
{
  const double *g = settings.gravity;
  double g_rel[3] = {g[0], g[1], g[2]};
  if (acceleration_store) {
    double *state = acceleration_store->astore[i];
    SDPDVE::update_wall_acceleration(state, atom->v[i], static_cast<double>(update->ntimestep),
                                     static_cast<double>(atom->tag[i]), update->dt);
    for (int c = 0; c < 3; c++) g_rel[c] -= state[3 + c];
  }
  return SDPDVE::hydrostatic_offset(g_rel, sums + SUM_MOMENT, 1.0);
}

// per owned solid atom: Pi_w / d_w^2 from the sums, and the slip and noise velocities of
// LANES solid atoms at a time (sdpd_ve_wall.h)
void SDPDVESolidBoundary::slip_and_noise(double **stress_d2)
{
  const SDPDVEMaterial &material = pair->material();
  const int *type = atom->type;
  const double *density = avec->density;
  const int dimension = domain->dimension;
  const bool noise = pair->noise();
  const double two_kT_over_dt = 2.0 * pair->temperature() / update->dt;
  int batch[SDPDVE::LANES], nbatch = 0;
  double xi[SDPDVE::LANES][3];
  auto flush = [&]() {
    const double *gamma[SDPDVE::LANES], *flux[SDPDVE::LANES], *numbers[SDPDVE::LANES];
    double *slip_out[SDPDVE::LANES], *noise_out[SDPDVE::LANES];
    for (int l = 0; l < nbatch; l++) {
      const int i = batch[l];
      gamma[l] = wall_sums[i] + SUM_GAMMA;
      flux[l] = wall_sums[i] + SUM_FLUX;
      numbers[l] = xi[l];
      slip_out[l] = slip[i];
      noise_out[l] = mirror_noise[i];
    }
    SDPDVE::wall_slip_and_noise(nbatch, gamma, flux, two_kT_over_dt, noise ? numbers : nullptr,
                                slip_out, noise_out);
    nbatch = 0;
  };
  for (int i = 0; i < atom->nlocal; i++) {
    for (int c = 0; c < 3; c++) slip[i][c] = mirror_noise[i][c] = 0.0;
    if (!material.solid(type[i])) continue;
    const double *sum = wall_sums[i];
    const double inv = sum[SUM_W] > 0.0 ? 1.0 / sum[SUM_W] : 0.0;
    const double inv_d2 = 1.0 / (density[i] * density[i]);
    const double p_hydrostatic = hydrostatic() ? hydrostatic_pressure(i, sum) : 0.0;
    for (int c = 0; c < 6; c++)
      stress_d2[i][c] = (sum[SUM_P + c] + (c < dimension ? p_hydrostatic : 0.0)) * inv * inv_d2;
    if (noise) {
      SDPDVE::CounterRandom rng(pair->noise_seed(), SDPDVE::NoiseStream::WALL, update->ntimestep,
                                atom->tag[i], 0);
      for (int c = 0; c < 3; c++)
        xi[nbatch][c] = pair->gaussian_noise() ? rng.gaussian() : rng.uniform_unit();
    }
    batch[nbatch++] = i;
    if (nbatch == SDPDVE::LANES) flush();
  }
  if (nbatch) flush();
}

/* ----------------------------------------------------------------------
   stage 3, the fluid-solid pairs in range, per solid atom (a row of SDPDVERows::wall_force_row
   each, r and A_fw formed again), in one pass for what each needs beyond the bulk pair forces'
   friction and pressure:

   With noise (Howto_sdpd_ve §14, sdpd_ve_wall.h): the mirror's noise velocity y_w acts through
   the pair's friction alone, A_fw y_w on the fluid atom and -A_fw y_w on the solid one (not
   through the velocity gradient, which must not see a white noise); tallied in the virial as the
   pair noise is.

   wall_polymer mirror (Howto_sdpd_ve §14, "The polymer at walls"): in each fluid-solid pair f-w
   the solid atom carries the fluid atom's own polymer stress, so the pair's reversible force is
   (Pi_f/d_f^2 + P_w/d_w^2 + Pi^p_f/d_w^2) . omega_fw (the bulk pass applied the first two: the
   wall sums carry the pressure only), and kappa_f counts the pair as
   (1 + d_f^2/d_w^2) (v_f - v_w) (x) omega_fw with the solid atom's own velocity (the bulk pass
   summed (v_f - v_w - slip_w) (x) omega_fw). The polymer's power in the pair,
   (1/d_f^2 + 1/d_w^2) Pi^p_f : (v_f - v_w) (x) omega_fw, is then V_f Pi^p_f contracted with the
   pair's part of kappa_f, the rate of the polymer free energy through the conformation (§4): the
   reversible coupling conserves energy at walls as in the bulk. Before kappa's reverse comm.
------------------------------------------------------------------------- */

void SDPDVESolidBoundary::apply_pair_forces(double **stress_d2, bool kappa_flag, int vflag_either)
{
  const bool noise = pair->noise();
  const bool mirror = pressure_d2 && kappa_flag;
  if (!noise && !mirror) return;
  double **f = atom->f;
  const int nlimit = force->newton_pair ? atom->nlocal + atom->nghost : atom->nlocal;
  columns.resize((size_t) NCOL * ROW_CHUNK);
  double *col = columns.data();
  const double *in_range = col + COL_IN * ROW_CHUNK;
  const WallForceRowFn wall_force_row = wall_force_row_for(pair->kernel(), noise, mirror);
  const ScatterRowFn scatter = scatter_row_for(mirror, false, domain->dimension);
  double *kappa = mirror ? avec->kappa[0] : nullptr;
  WallForceInput in;
  set_row_common(in);
  in.s_all = stress_d2[0];
  in.p_all = pressure_d2;
  for (const Segment &seg : segments) {
    const int wall = seg.wall;
    set_row_atom(in, wall);
    for (int c = 0; c < 3; c++) {
      in.slip[c] = slip[wall][c];
      in.noise[c] = mirror_noise[wall][c];
    }
    for (int start = seg.begin; start < seg.end; start += ROW_CHUNK) {
      const int n = std::min(ROW_CHUNK, seg.end - start);
      const int *fluid = pair_fluid.data() + start;
      double on_wall[3];
      wall_force_row(in, fluid, pair_types.data() + start, n, col, on_wall);
      scatter(fluid, n, nlimit, col, f[0], kappa, nullptr, nullptr);
      if (wall < nlimit)
        for (int c = 0; c < 3; c++) f[wall][c] += on_wall[c];
      if (!vflag_either) continue;
      for (int k = 0; k < n; k++) {    // the virial of each pair in range
        if (in_range[k] == 0.0) continue;
        const int i = pair_i[start + k], j = pair_j[start + k];
        const double sign = fluid[k] == i ? -1.0 : 1.0;    // the force on i
        const double fi[3] = {sign * col[COL_FX * ROW_CHUNK + k],
                              sign * col[COL_FY * ROW_CHUNK + k],
                              sign * col[COL_FZ * ROW_CHUNK + k]};
        const double *rev = col + COL_REV * ROW_CHUNK + k;
        const double fi_rev[3] = {sign * rev[0], sign * rev[ROW_CHUNK], sign * rev[2 * ROW_CHUNK]};
        tally_pair_virial(i, j, fi, fi_rev);
      }
    }
  }
}

// the virial of the force fi on atom i of the fluid-solid pair (i, j) of the neighbour list, -fi
// on j, fi_rev its reversible part (wall_polymer mirror's polymer force; the rest, the mirror's
// noise, is dissipative) (sdpd_ve_virial.h)
void SDPDVESolidBoundary::tally_pair_virial(int i, int j, const double *fi,
                                            const double *fi_rev) const
{
  double **x = atom->x;
  const double r[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  const double f_diss[3] = {fi[0] - fi_rev[0], fi[1] - fi_rev[1], fi[2] - fi_rev[2]};
  const SDPDVEMaterial::Rows &rows = pair->material().rows();
  const SDPDVE::SymmetricMatrix vir = pair->flux_stress()
      ? SDPDVE::pair_momentum_flux(r, fi)
      : SDPDVE::pair_virial(
            domain->dimension, r, fi_rev, f_diss,
            rows.virial_weight[(size_t) atom->type[i] * rows.stride + atom->type[j]]);
  pair->tally_virial(i, j, vir);
}

/* ----------------------------------------------------------------------
   communication: the values of solid atoms only (a ghost has its owner's type; a fluid ghost
   has its S_i from the density stage and no slip or mirror noise): about a tenth of the volume
   in a suspension
------------------------------------------------------------------------- */

int SDPDVESolidBoundary::pack_forward(Stage stage, int n, const int *list, double *buf,
                                      double **stress_d2) const
{
  const SDPDVEMaterial &material = pair->material();
  const int *type = atom->type;
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int i = list[k];
    if (!material.solid(type[i])) continue;
    if (stage == STAGE_RIGID) {
      for (int c = 0; c < RIGID_FORWARD; c++) buf[m++] = rigid_gradient[i][c];
      continue;
    }
    for (int c = 0; c < 6; c++) buf[m++] = stress_d2[i][c];
    for (int c = 0; c < 3; c++) buf[m++] = slip[i][c];
    for (int c = 0; c < 3; c++) buf[m++] = mirror_noise[i][c];
  }
  return m;
}

void SDPDVESolidBoundary::unpack_forward(Stage stage, int n, int first, const double *buf,
                                         double **stress_d2)
{
  const SDPDVEMaterial &material = pair->material();
  const int *type = atom->type;
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (!material.solid(type[i])) continue;
    if (stage == STAGE_RIGID) {
      for (int c = 0; c < RIGID_FORWARD; c++) rigid_gradient[i][c] = buf[m++];
      continue;
    }
    for (int c = 0; c < 6; c++) stress_d2[i][c] = buf[m++];
    for (int c = 0; c < 3; c++) slip[i][c] = buf[m++];
    for (int c = 0; c < 3; c++) mirror_noise[i][c] = buf[m++];
  }
}

int SDPDVESolidBoundary::pack_reverse(Stage stage, int n, int first, double *buf) const
{
  const SDPDVEMaterial &material = pair->material();
  const int ncol = stage == STAGE_WALL_SUMS ? wall_sum_count() : RIGID_SUMS;
  double **sums = stage == STAGE_WALL_SUMS ? wall_sums : rigid_sums;
  int m = 0;
  for (int i = first; i < first + n; i++)
    if (material.solid(atom->type[i]))
      for (int c = 0; c < ncol; c++) buf[m++] = sums[i][c];
  return m;
}

void SDPDVESolidBoundary::unpack_reverse(Stage stage, int n, const int *list, const double *buf)
{
  const SDPDVEMaterial &material = pair->material();
  const int ncol = stage == STAGE_WALL_SUMS ? wall_sum_count() : RIGID_SUMS;
  double **sums = stage == STAGE_WALL_SUMS ? wall_sums : rigid_sums;
  int m = 0;
  for (int k = 0; k < n; k++)
    if (material.solid(atom->type[list[k]]))
      for (int c = 0; c < ncol; c++) sums[list[k]][c] += buf[m++];
}

double SDPDVESolidBoundary::memory_usage() const
{
  // the wall sums, slip, mirror noise and velocities seen, the rigid sums and gradient, P/d^2
  const int per_atom = WALL_SUMS_ALL + 3 + 3 + 3 + RIGID_SUMS + 9 + (pressure_d2 ? 1 : 0);
  return (double) per_atom * nmax * sizeof(double) +
      (double) (pair_i.capacity() + pair_j.capacity() + pair_fluid.capacity() +
                pair_types.capacity()) *
      sizeof(int);
}
