/* ----------------------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

#include "fix_sdpd_ve.h"

#include "atom.h"
#include "atom_vec_sdpd_ve.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "pair_sdpd_ve.h"
#include "update.h"

#include "sdpd_ve_conformation_noise.h"
#include "sdpd_ve_find_pair.h"
#include "sdpd_ve_simd.h"

#include "sdpd_ve_citation.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// the lanes of the conformation step, everything they call inlined (flatten) and compiled for
// AVX2/FMA beside the baseline (sdpd_ve_simd.h)
SDPD_VE_CLONES __attribute__((flatten)) void
simd_conformation_steps(bool implicit, int count, double *const *lambda, double *const *evec,
                        const double *const *kappa, const SDPDVE::PolymerParams *const *p,
                        double dt, int dimension, double source, SDPDVE::StepStatus *status)
{
  SDPDVE::conformation_steps(implicit, count, lambda, evec, kappa, p, dt, dimension, source,
                             status);
}

SDPD_VE_CLONES __attribute__((flatten)) void
simd_rediagonalise(const SDPDVE::Mat3 *m, int count, int dimension, double *const *lambda,
                   double *const *evec, SDPDVE::StepStatus *status)
{
  SDPDVE::rediagonalise(m, count, dimension, lambda, evec, status);
}
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group sdpd/ve [rotation jacobi|cayley] [noise none|eigen|tensor] [seed S]
------------------------------------------------------------------------- */

FixSDPDVE::FixSDPDVE(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), rotation(Rotation::JACOBI), noise_model(SDPDVE::ConformationNoise::NONE),
    seed(0), dtv(0.0), dtf(0.0), nrepairs(0.0), nrepairs_reported(0.0), pair(nullptr), avec(nullptr)
{
  if (lmp->citeme) lmp->citeme->add(SDPDVE::citation);
  time_integrate = 1;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;

  for (int iarg = 3; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) error->all(FLERR, "Fix sdpd/ve: missing value after {}", key);
    if (key == "rotation") {
      const std::string r = arg[iarg + 1];
      if (r == "jacobi")
        rotation = Rotation::JACOBI;
      else if (r == "cayley")
        rotation = Rotation::CAYLEY;
      else
        error->all(FLERR, "Fix sdpd/ve: rotation must be jacobi or cayley (got {})", r);
    } else if (key == "noise") {
      const std::string m = arg[iarg + 1];
      if (m == "none")
        noise_model = SDPDVE::ConformationNoise::NONE;
      else if (m == "eigen")
        noise_model = SDPDVE::ConformationNoise::EIGEN;
      else if (m == "tensor")
        noise_model = SDPDVE::ConformationNoise::TENSOR;
      else
        error->all(FLERR, "Fix sdpd/ve: noise must be none, eigen or tensor (got {})", m);
    } else if (key == "seed") {
      seed = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (seed <= 0)
        error->all(FLERR, "Fix sdpd/ve: seed must be a positive integer (got {})", seed);
    } else
      error->all(FLERR, "Fix sdpd/ve: unknown keyword {} (allowed: rotation, noise, seed)", key);
  }
  if (noise_model != SDPDVE::ConformationNoise::NONE && seed == 0)
    error->all(FLERR,
               "Fix sdpd/ve: noise eigen or tensor requires keyword seed (a positive "
               "integer)");
  if (noise_model == SDPDVE::ConformationNoise::TENSOR && rotation == Rotation::CAYLEY)
    error->all(FLERR,
               "Fix sdpd/ve: noise tensor moves the eigenvectors by rediagonalisation; "
               "use rotation jacobi");
}

int FixSDPDVE::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

void FixSDPDVE::init()
{
  avec = dynamic_cast<AtomVecSDPDVE *>(atom->avec);
  if (!avec) error->all(FLERR, "Fix sdpd/ve requires atom style sdpd/ve");
  pair = find_pair_sdpd_ve(lmp);
  if (!pair) error->all(FLERR, "Fix sdpd/ve requires pair style sdpd/ve");
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
  max_step.assign(atom->ntypes + 1, 0.0);
  for (int t = 1; t <= atom->ntypes; t++) max_step[t] = 0.5 * pair->smoothing_length(t);
  // solid particles (pair_coeff I I h solid) have no conformation and are moved by LAMMPS only
  int solid_type = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && pair->solid(atom->type[i])) solid_type = atom->type[i];
  int any = 0;
  MPI_Allreduce(&solid_type, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    error->all(FLERR,
               "Fix sdpd/ve: group {} contains atoms of solid type {}; solid particles are "
               "moved by LAMMPS (left frozen, by fix move, or as rigid bodies by fix "
               "rigid/small), not by fix sdpd/ve: give fix sdpd/ve the fluid's group",
               group->names[igroup], any);
  if (noise_model == SDPDVE::ConformationNoise::TENSOR)
    for (int t = 1; t <= atom->ntypes; t++) {
      const SDPDVE::PolymerParams &p = pair->polymer(t);
      const char *why = SDPDVE::tensor_noise_unsupported(p.n_polymers, domain->dimension);
      if (p.active() && why)
        error->all(FLERR,
                   "Fix sdpd/ve: noise tensor {} (atom type {} has Np = {} in {}D); use "
                   "noise eigen",
                   why, t, p.n_polymers, domain->dimension);
    }
}

/* ----------------------------------------------------------------------
   calls step(atoms, n) for the local atoms of the group that carry a polymer, up to
   SDPDVE::LANES of them at a time (the lanes of sdpd_ve_conformation.h)
------------------------------------------------------------------------- */

template <class Step> void FixSDPDVE::for_polymer_atoms(Step step)
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const int *type = atom->type;
  int atoms[SDPDVE::LANES], n = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !pair->polymer(type[i]).active()) continue;
    atoms[n++] = i;
    if (n == SDPDVE::LANES) {
      step(atoms, n);
      n = 0;
    }
  }
  if (n) step(atoms, n);
}

/* ----------------------------------------------------------------------
   half a step of the conformation: explicit with the velocity gradient at the start of the
   step, implicit with the one at its end (trapezoidal rule, sdpd_ve_conformation.h)
------------------------------------------------------------------------- */

void FixSDPDVE::conformation_half_step(bool implicit)
{
  const int *type = atom->type;
  const int dimension = domain->dimension;
  const double half = 0.5 * dtv;
  const double source = SDPDVE::relaxation_source(noise_model);
  double **lambda = avec->lambda;
  double **evec = avec->evec;
  double **kappa = avec->kappa;
  if (rotation == Rotation::CAYLEY) {
    for_polymer_atoms([&](const int *atoms, int n) {
      for (int a = 0; a < n; a++) {
        const int i = atoms[a];
        count_status(SDPDVE::cayley_step(lambda[i], evec[i], kappa[i], half, pair->polymer(type[i]),
                                         dimension, source),
                     i);
      }
    });
    return;
  }
  // the lanes together (sdpd_ve_conformation.h): the same result as one at a time
  for_polymer_atoms([&](const int *atoms, int n) {
    double *lane_lambda[SDPDVE::LANES], *lane_evec[SDPDVE::LANES];
    const double *lane_kappa[SDPDVE::LANES];
    const SDPDVE::PolymerParams *lane_polymer[SDPDVE::LANES];
    SDPDVE::StepStatus status[SDPDVE::LANES];
    for (int a = 0; a < n; a++) {
      const int i = atoms[a];
      lane_lambda[a] = lambda[i];
      lane_evec[a] = evec[i];
      lane_kappa[a] = kappa[i];
      lane_polymer[a] = &pair->polymer(type[i]);
    }
    simd_conformation_steps(implicit, n, lane_lambda, lane_evec, lane_kappa, lane_polymer, half,
                            dimension, source, status);
    for (int a = 0; a < n; a++) count_status(status[a], atoms[a]);
  });
}

/* ----------------------------------------------------------------------
   the stochastic sub-step of length dt between the two half steps (Strang splitting), with
   numbers keyed on (seed, timestep, tag): independent of ranks, sorting and restarts
------------------------------------------------------------------------- */

void FixSDPDVE::conformation_noise_step()
{
  if (noise_model == SDPDVE::ConformationNoise::NONE) return;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const int dimension = domain->dimension;
  const std::uint64_t step = update->ntimestep;
  double **lambda = avec->lambda;
  double **evec = avec->evec;
  for_polymer_atoms([&](const int *atoms, int n) {
    if (noise_model == SDPDVE::ConformationNoise::EIGEN) {
      for (int a = 0; a < n; a++) {
        const int i = atoms[a];
        SDPDVE::CounterRandom rng(seed, SDPDVE::NoiseStream::CONFORMATION, step, tag[i], 0);
        count_status(
            SDPDVE::eigen_noise_step(lambda[i], dtv, pair->polymer(type[i]), dimension, rng), i);
      }
      return;
    }
    // tensor: the Wishart sub-step's matrices, rediagonalised in lanes
    SDPDVE::Mat3 m[SDPDVE::LANES];
    double *lane_lambda[SDPDVE::LANES], *lane_evec[SDPDVE::LANES];
    SDPDVE::StepStatus status[SDPDVE::LANES];
    for (int a = 0; a < n; a++) {
      const int i = atoms[a];
      SDPDVE::CounterRandom rng(seed, SDPDVE::NoiseStream::CONFORMATION, step, tag[i], 0);
      m[a] = SDPDVE::tensor_noise_matrix(lambda[i], dtv, pair->polymer(type[i]), dimension, rng);
      lane_lambda[a] = lambda[i];
      lane_evec[a] = evec[i];
    }
    simd_rediagonalise(m, n, dimension, lane_lambda, lane_evec, status);
    for (int a = 0; a < n; a++) {
      const int i = atoms[a];
      count_status(SDPDVE::check_extension(lambda[i], pair->polymer(type[i]), dimension, status[a]),
                   i);
    }
  });
}

void FixSDPDVE::count_status(SDPDVE::StepStatus s, int i)
{
  if (s == SDPDVE::StepStatus::REPAIRED)
    nrepairs += 1.0;
  else if (s == SDPDVE::StepStatus::NOT_FINITE)
    error->one(FLERR,
               "Fix sdpd/ve: conformation of atom {} is not finite at step {} (velocity "
               "gradient or timestep too large?)",
               atom->tag[i], update->ntimestep);
  else if (s == SDPDVE::StepStatus::OVEREXTENDED)
    error->one(FLERR,
               "Fix sdpd/ve: FENE-P conformation of atom {} overextended at step {} "
               "(tr c >= b + D; reduce the timestep or the flow rate)",
               atom->tag[i], update->ntimestep);
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   after the setup force computation (densities known): warn where the timestep exceeds the
   stability limits of a fluid type (Howto_sdpd_ve §11): sound and elastic waves 0.25 h / c with
   c^2 = c_s^2 + G/rho, viscosity 0.125 rho h^2 / eta, relaxation tau / 10 (accuracy of the
   conformation step); and set the runaway limit of initial_integrate: half of h per step
------------------------------------------------------------------------- */

void FixSDPDVE::setup(int)
{
  check_timestep_limits();
}

void FixSDPDVE::check_timestep_limits()
{
  const int ntypes = atom->ntypes;
  // mean number density of each type in the group
  std::vector<double> local(2 * (ntypes + 1), 0.0), sums(2 * (ntypes + 1), 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    local[2 * atom->type[i]] += avec->density[i];
    local[2 * atom->type[i] + 1] += 1.0;
  }
  MPI_Allreduce(local.data(), sums.data(), (int) local.size(), MPI_DOUBLE, MPI_SUM, world);
  const double dt = update->dt;
  for (int t = 1; t <= ntypes; t++) {
    if (pair->solid(t)) continue;
    const double h = pair->smoothing_length(t);
    if (sums[2 * t + 1] == 0.0) continue;
    const double d = sums[2 * t] / sums[2 * t + 1], rho = atom->mass[t] * d;
    const SDPDVE::PolymerParams &p = pair->polymer(t);
    const double modulus = p.active() ? p.n_polymers * d * pair->temperature() : 0.0;
    const double cs = pair->sound_speed(t);
    const double sound = 0.25 * h / std::sqrt(cs * cs + modulus / rho);
    const double viscous = 0.125 * rho * h * h / pair->viscosity(t);
    const double relaxation = p.active() ? 0.1 * p.tau : 0.0;
    const bool too_large = dt > sound || dt > viscous || (p.active() && dt > relaxation);
    if (too_large && comm->me == 0)
      error->warning(FLERR,
                     "Fix sdpd/ve: timestep {} exceeds a limit of atom type {}: sound "
                     "0.25 h/c = {:.4g}, viscous 0.125 rho h^2/eta = {:.4g}{}",
                     dt, t, sound, viscous,
                     p.active() ? fmt::format(", relaxation tau/10 = {:.4g}", relaxation)
                                : std::string());
  }
}

void FixSDPDVE::initial_integrate(int)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / mass[type[i]];
    for (int k = 0; k < 3; k++) v[i][k] += dtfm * f[i][k];
    // a blow-up is stopped here, naming the atom, before LAMMPS loses atoms: no stable SDPD
    // step moves a particle by half a smoothing length relative to the flow of the box (the CFL
    // number of the sound speed is 0.25); a non-finite velocity fails the same test. Under fix
    // deform remap v the streaming velocity of the box is taken off (as compute temp/deform)
    double u[3] = {v[i][0], v[i][1], v[i][2]};
    if (domain->deform_vremap) {
      double lamda[3];
      domain->x2lamda(x[i], lamda);
      const double *rate = domain->h_rate, *ratelo = domain->h_ratelo;
      u[0] -= rate[0] * lamda[0] + rate[5] * lamda[1] + rate[4] * lamda[2] + ratelo[0];
      u[1] -= rate[1] * lamda[1] + rate[3] * lamda[2] + ratelo[1];
      u[2] -= rate[2] * lamda[2] + ratelo[2];
    }
    const double step = dtv * std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    if (!(step <= max_step[type[i]]))
      error->one(FLERR,
                 "Fix sdpd/ve: atom {} would move {} in one step at step {} (velocity {} "
                 "{} {}), more than half its smoothing length: the run is unstable (timestep "
                 "too large for the sound speed, viscosity or relaxation time?)",
                 atom->tag[i], step, update->ntimestep + 1, v[i][0], v[i][1], v[i][2]);
    for (int k = 0; k < 3; k++) x[i][k] += dtv * v[i][k];
  }
  energy_half_step(0.375);
  conformation_half_step(false);
  conformation_noise_step();
}

void FixSDPDVE::final_integrate()
{
  double **v = atom->v;
  double **f = atom->f;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / mass[type[i]];
    for (int k = 0; k < 3; k++) v[i][k] += dtfm * f[i][k];
    if (!std::isfinite(v[i][0] + v[i][1] + v[i][2]))
      error->one(FLERR,
                 "Fix sdpd/ve: velocity of atom {} is not finite at step {} (timestep too "
                 "large for the sound speed or viscosity?)",
                 atom->tag[i], update->ntimestep);
  }
  energy_half_step(0.125);
  conformation_half_step(true);
}

/* ----------------------------------------------------------------------
   thermal model: half a step of the internal energy with dE/dt of the last force computation,
   like the velocities, and the kinetic-energy bookkeeping that makes the total energy exact.
   The pair's dE/dt balances the power F . v at the velocities of the force computation,
   v^{n+1/2}; the kicks by F^{n+1} change the kinetic energy by dt F . v^{n+1/2} +
   dt^2 |F|^2 / (2m), the second term split 1/8 (final_integrate) and 3/8 (next
   initial_integrate, before the kick). Taking it from E_i conserves kinetic + internal energy to
   round-off, and with noise it is the Ito heating of the momentum noise, which the Ito drift
   kB d/dx . M of GENERIC removes from E (Howto_sdpd_ve §5.3).
------------------------------------------------------------------------- */

void FixSDPDVE::energy_half_step(double kick_share)
{
  if (!pair->thermal()) return;
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const double *mass = atom->mass;
  double **f = atom->f;
  const double *rate = pair->energy_rate();
  double *energy = avec->energy;
  const double half = 0.5 * dtv;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double fsq = f[i][0] * f[i][0] + f[i][1] * f[i][1] + f[i][2] * f[i][2];
    energy[i] += half * rate[i] - kick_share * dtv * dtv * fsq / mass[type[i]];
    if (!std::isfinite(energy[i]))
      error->one(FLERR, "Fix sdpd/ve: internal energy of atom {} is not finite at step {}",
                 atom->tag[i], update->ntimestep);
  }
}

/* ---------------------------------------------------------------------- */

double FixSDPDVE::total_repairs()
{
  double total = 0.0;
  MPI_Allreduce(&nrepairs, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  return total;
}

/* ---------------------------------------------------------------------- */

void FixSDPDVE::post_run()
{
  const double total = total_repairs();
  if (total > nrepairs_reported && comm->me == 0)
    error->warning(FLERR,
                   "Fix sdpd/ve: {} conformation eigenvalue(s) fell to <= {} and were "
                   "reset (positive-definiteness repairs); reduce the timestep",
                   total - nrepairs_reported, SDPDVE::EIGENVALUE_FLOOR);
  nrepairs_reported = total;
}

/* ----------------------------------------------------------------------
   0: largest orthonormality error max|u_a.u_b - delta_ab| in the group
   1: cumulative count of positive-definiteness repairs
------------------------------------------------------------------------- */

double FixSDPDVE::compute_vector(int n)
{
  if (n == 1) return total_repairs();
  double local = 0.0;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) local = std::fmax(local, SDPDVE::orthonormality_error(avec->evec[i]));
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, world);
  return global;
}

/* ---------------------------------------------------------------------- */

void FixSDPDVE::write_restart(FILE *fp)
{
  const double total = total_repairs();
  if (comm->me == 0) {
    int size = sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(&total, sizeof(double), 1, fp);
  }
}

void FixSDPDVE::restart(char *buf)
{
  // the whole count is kept by rank 0
  const double total = reinterpret_cast<double *>(buf)[0];
  nrepairs = (comm->me == 0) ? total : 0.0;
  nrepairs_reported = total;
}
