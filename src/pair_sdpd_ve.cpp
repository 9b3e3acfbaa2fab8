/* ----------------------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

#include "pair_sdpd_ve.h"

#include "atom.h"
#include "atom_vec_sdpd_ve.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_store_atom.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_sdpd_ve_rows.h"
#include "potential_file_reader.h"
#include "update.h"

#include "sdpd_ve_eigenpairs.h"
#include "sdpd_ve_in_range.h"
#include "sdpd_ve_keywords.h"
#include "sdpd_ve_noise.h"
#include "sdpd_ve_virial.h"
#include "sdpd_ve_wall.h"

#include "sdpd_ve_citation.h"

#include <Eigen/Dense>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::SDPDVERows;

namespace {
// what the comm calls pack: the density; the sums of the force stage; the wall extrapolation's
// sums (reverse) and its results (forward: Pi/d^2, v - v_mirror and the mirror's noise of solid atoms)
enum { STAGE_DENSITY, STAGE_FORCE, STAGE_WALL_SUMS, STAGE_WALL, STAGE_RIGID_SUMS, STAGE_RIGID };
// Shepard weight, Pi (6), friction flux (3), Gamma (6); then the hydrostatic moment (3), formed
// and communicated only with gravity or wall_acceleration
constexpr int WALL_SUMS_BASE = 16, WALL_MOMENT = 16, WALL_SUMS = 19;
// the fix STORE/ATOM of pair_style ... wall_acceleration yes (sdpd_ve_wall.h
// update_wall_acceleration: v, a, step, tag)
// how the messages of settings() and coeff() start
const char *const STYLE = "Pair style sdpd/ve", *const COEFF = "Pair_coeff sdpd/ve";
const char *const WALL_ACCELERATION_STORE_ID = "SDPD_VE_WALL_ACCELERATION";
constexpr int WALL_FORWARD = 12;    // Pi/d^2 (6), v - v_mirror (3), the mirror's noise (3)
constexpr int RIGID_SUMS = 18;      // A and B of the rigid velocity gradient (9 each)
constexpr int RIGID_FORWARD = 9;    // the rigid velocity gradient L
constexpr int RESTART_INTS = 9;     // the integer settings in restart files
}    // namespace

/* ---------------------------------------------------------------------- */

PairSDPDVE::PairSDPDVE(LAMMPS *lmp) :
    Pair(lmp), kT(1.0), kernel_type(SDPDVE::KernelType::QUINTIC), cut(nullptr), h(nullptr),
    eta(nullptr), zeta(nullptr), conductivity(nullptr), noise_flag(false), gaussian_noise(false),
    thermal_flag(false), kappa_flag(true), any_polymer(false), central_friction(false),
    momentum_flux_virial(false), seed(0), comm_stage(STAGE_DENSITY), nmax(0), stress_d2(nullptr),
    temperature_(nullptr), energy_rate_(nullptr), entropy_rate_(nullptr), wall_sums(nullptr),
    wall_slip(nullptr), wall_noise(nullptr), v_eff(nullptr), rigid_sums(nullptr),
    rigid_gradient(nullptr), any_solid(false), avec(nullptr)
{
  if (lmp->citeme) lmp->citeme->add(SDPDVE::citation);
  restartinfo = 1;
  single_enable = 0;
  one_coeff = 0;
  manybody_flag = 1;    // forces depend on the density of all neighbours
  // the virial is tallied per pair, by the parts of the force (sdpd_ve_virial.h): sum_i x_i f_i
  // would store r_x f_y as xy, the stress only of central forces
  no_virial_fdotr_compute = 1;
  comm_forward = WALL_FORWARD;    // the density, or the wall extrapolation's results
  // kappa (9) and dE/dt, dS/dt of the thermal model (11); the wall sums (10); the rigid sums (18)
  comm_reverse = RIGID_SUMS;
}

PairSDPDVE::~PairSDPDVE()
{
  memory->destroy(stress_d2);
  memory->destroy(temperature_);
  memory->destroy(energy_rate_);
  memory->destroy(entropy_rate_);
  memory->destroy(wall_sums);
  memory->destroy(wall_slip);
  memory->destroy(wall_noise);
  memory->destroy(v_eff);
  memory->destroy(rigid_sums);
  memory->destroy(rigid_gradient);
  memory->destroy(pressure_d2_);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(cut);
    memory->destroy(h);
    memory->destroy(eta);
    memory->destroy(zeta);
    memory->destroy(conductivity);
  }
}

/* ---------------------------------------------------------------------- */

void PairSDPDVE::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(cut, n, n, "pair:cut");
  memory->create(h, n, n, "pair:h");
  memory->create(eta, n, n, "pair:eta");
  memory->create(zeta, n, n, "pair:zeta");
  memory->create(conductivity, n, n, "pair:conductivity");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      setflag[i][j] = 0;
      h[i][j] = eta[i][j] = zeta[i][j] = conductivity[i][j] = cut[i][j] = 0.0;
    }
  solvent.assign(n, Solvent());
  polymer_.assign(n, SDPDVE::PolymerParams());
  heat_capacity_.assign(n, 0.0);
  solid_.assign(n, 0);
  kernel.assign(n, std::vector<SDPDVE::Kernel>(n));
  rows_.stride = n;
  for (auto *row : {&rows_.inv_h, &rows_.w0, &rows_.w0_over_h, &rows_.a, &rows_.b, &rows_.amp_a,
                    &rows_.amp_b, &rows_.conductivity, &rows_.virial_weight, &rows_.force_cutsq})
    row->assign((size_t) n * n, 0.0);
  rows_.cv.assign(n, 1.0);
}

/* ----------------------------------------------------------------------
   pair_style sdpd/ve temperature kT [kernel quintic|wendland] [noise yes|no] [seed S]
                      [distribution uniform|gaussian] [thermal yes|no]
                      [friction full|central] [stress symmetric|flux]
------------------------------------------------------------------------- */

void PairSDPDVE::settings(int narg, char **arg)
{
  bool have_temperature = false, have_seed = false;
  noise_flag = false;
  gaussian_noise = false;
  thermal_flag = false;
  central_friction = false;
  momentum_flux_virial = false;
  for (double &g : gravity) g = 0.0;
  wall_acceleration = false;
  wall_polymer_mirror = true;
  for (int iarg = 0; iarg < narg;) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) error->all(FLERR, "Pair style sdpd/ve: missing value after {}", key);
    if (key == "temperature") {
      kT = SDPDVE::keyword_number(lmp, STYLE, key, arg[iarg + 1]);
      if (!(kT > 0.0))
        error->all(FLERR, "Pair style sdpd/ve: temperature must be > 0 (got {})", kT);
      have_temperature = true;
    } else if (key == "kernel") {
      const std::string k = arg[iarg + 1];
      if (k == "quintic")
        kernel_type = SDPDVE::KernelType::QUINTIC;
      else if (k == "wendland")
        kernel_type = SDPDVE::KernelType::WENDLAND_C2;
      else
        error->all(FLERR, "Pair style sdpd/ve: kernel must be quintic or wendland (got {})", k);
    } else if (key == "noise") {
      noise_flag = SDPDVE::keyword_yes_no(lmp, STYLE, key, arg[iarg + 1]);
    } else if (key == "friction") {
      const std::string fr = arg[iarg + 1];
      if (fr == "full")
        central_friction = false;
      else if (fr == "central")
        central_friction = true;
      else
        error->all(FLERR, "Pair style sdpd/ve: friction must be full or central (got {})", fr);
    } else if (key == "stress") {
      const std::string st = arg[iarg + 1];
      if (st == "symmetric")
        momentum_flux_virial = false;
      else if (st == "flux")
        momentum_flux_virial = true;
      else
        error->all(FLERR, "Pair style sdpd/ve: stress must be symmetric or flux (got {})", st);
    } else if (key == "thermal") {
      thermal_flag = SDPDVE::keyword_yes_no(lmp, STYLE, key, arg[iarg + 1]);
    } else if (key == "distribution") {
      const std::string d = arg[iarg + 1];
      if (d == "uniform")
        gaussian_noise = false;
      else if (d == "gaussian")
        gaussian_noise = true;
      else
        error->all(FLERR, "Pair style sdpd/ve: distribution must be uniform or gaussian (got {})",
                   d);
    } else if (key == "gravity") {
      if (iarg + 4 > narg)
        error->all(FLERR, "Pair style sdpd/ve: gravity needs three values gx gy gz");
      for (int c = 0; c < 3; c++)
        gravity[c] = SDPDVE::keyword_number(lmp, STYLE, key, arg[iarg + 1 + c]);
      iarg += 2;    // + 2 below
    } else if (key == "wall_acceleration") {
      wall_acceleration = SDPDVE::keyword_yes_no(lmp, STYLE, key, arg[iarg + 1]);
    } else if (key == "wall_polymer") {
      const std::string wp = arg[iarg + 1];
      if (wp == "mirror")
        wall_polymer_mirror = true;
      else if (wp == "extrapolate")
        wall_polymer_mirror = false;
      else
        error->all(FLERR, "Pair style sdpd/ve: wall_polymer must be mirror or extrapolate (got {})",
                   wp);
    } else if (key == "seed") {
      seed = SDPDVE::keyword_integer(lmp, STYLE, key, arg[iarg + 1]);
      if (seed <= 0)
        error->all(FLERR, "Pair style sdpd/ve: seed must be a positive integer (got {})", seed);
      have_seed = true;
    } else
      error->all(FLERR,
                 "Pair style sdpd/ve: unknown keyword {} (allowed: temperature, kernel, "
                 "noise, seed, distribution, thermal, friction, stress, gravity, "
                 "wall_acceleration, wall_polymer)",
                 key);
    iarg += 2;
  }
  if (!have_temperature)
    error->all(FLERR, "Pair style sdpd/ve: keyword temperature (kB T > 0) is required");
  if (noise_flag && !have_seed)
    error->all(FLERR, "Pair style sdpd/ve: noise yes requires keyword seed (a positive integer)");
}

/* ----------------------------------------------------------------------
   pair_coeff I J h keyword values ...
     viscosity eta | bulk zeta | eos ideal cs | eos tait rho0 cs gamma
     | polymer none | polymer hookean Np tau | polymer fenep Np tau b
     | heat_capacity Cv | conductivity kappa_T
   eos, polymer and heat_capacity are properties of a type: they are applied to the I == J
   entries in range
------------------------------------------------------------------------- */

void PairSDPDVE::coeff(int narg, char **arg)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, "pair_coeff sdpd/ve", error);
  if (narg > 3 && strcmp(arg[3], "file") == 0) {
    coeff_from_file(narg, arg);
    return;
  }
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const double h_one = SDPDVE::keyword_number(lmp, COEFF, "smoothing length h", arg[2]);
  if (!(h_one > 0.0))
    error->all(FLERR, "Pair_coeff sdpd/ve: smoothing length h must be > 0 (got {})", h_one);

  double eta_one = -1.0, zeta_one = 0.0, conductivity_one = 0.0, heat_capacity_one = 0.0;
  Solvent solvent_one;
  SDPDVE::PolymerParams polymer_one;
  bool have_polymer = false, solid_one = false;

  for (int iarg = 3; iarg < narg;) {
    const std::string key = arg[iarg];
    auto need = [&](int n) {
      if (iarg + n >= narg)
        error->all(FLERR, "Pair_coeff sdpd/ve: keyword {} needs {} value(s)", key, n);
    };
    auto positive = [&](const char *what, const char *s) {
      const double v = SDPDVE::keyword_number(lmp, COEFF, what, s);
      if (!(v > 0.0)) error->all(FLERR, "Pair_coeff sdpd/ve: {} must be > 0 (got {})", what, v);
      return v;
    };
    if (key == "solid") {
      solid_one = true;
      iarg += 1;
    } else if (key == "viscosity") {
      need(1);
      eta_one = positive("viscosity", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "conductivity") {
      need(1);
      conductivity_one = SDPDVE::keyword_number(lmp, COEFF, key, arg[iarg + 1]);
      if (!(conductivity_one >= 0.0))
        error->all(FLERR, "Pair_coeff sdpd/ve: conductivity must be >= 0 (got {})",
                   conductivity_one);
      iarg += 2;
    } else if (key == "heat_capacity") {
      need(1);
      heat_capacity_one = positive("heat_capacity", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "bulk") {
      need(1);
      zeta_one = SDPDVE::keyword_number(lmp, COEFF, key, arg[iarg + 1]);
      if (!(zeta_one >= 0.0))
        error->all(FLERR, "Pair_coeff sdpd/ve: bulk viscosity must be >= 0 (got {})", zeta_one);
      iarg += 2;
    } else if (key == "eos") {
      need(1);
      const std::string e = arg[iarg + 1];
      if (e == "ideal") {
        need(2);
        solvent_one.eos = EOS::IDEAL;
        solvent_one.sound_speed = positive("eos ideal sound speed", arg[iarg + 2]);
        iarg += 3;
      } else if (e == "tait") {
        need(4);
        solvent_one.eos = EOS::TAIT;
        solvent_one.rho0 = positive("eos tait rho0", arg[iarg + 2]);
        solvent_one.sound_speed = positive("eos tait sound speed", arg[iarg + 3]);
        solvent_one.gamma = positive("eos tait gamma", arg[iarg + 4]);
        iarg += 5;
      } else
        error->all(FLERR, "Pair_coeff sdpd/ve: eos must be ideal or tait (got {})", e);
      solvent_one.set = true;
    } else if (key == "polymer") {
      need(1);
      const std::string m = arg[iarg + 1];
      have_polymer = true;
      if (m == "none") {
        polymer_one = SDPDVE::PolymerParams();
        iarg += 2;
      } else if (m == "hookean" || m == "fenep") {
        const bool fene = (m == "fenep");
        need(fene ? 4 : 3);
        polymer_one.model = fene ? SDPDVE::PolymerModel::FENE_P : SDPDVE::PolymerModel::HOOKEAN;
        polymer_one.n_polymers = positive("polymer N_p", arg[iarg + 2]);
        polymer_one.tau = positive("polymer relaxation time tau", arg[iarg + 3]);
        if (fene) polymer_one.b = positive("polymer fenep extensibility b", arg[iarg + 4]);
        iarg += fene ? 5 : 4;
      } else
        error->all(FLERR, "Pair_coeff sdpd/ve: polymer must be none, hookean or fenep (got {})", m);
    } else if (key == "file")
      error->all(FLERR,
                 "Pair_coeff sdpd/ve: keyword file must directly follow h (and may not "
                 "appear in a fluid entry)");
    else
      error->all(FLERR,
                 "Pair_coeff sdpd/ve: unknown keyword {} (allowed: viscosity, bulk, eos, "
                 "polymer, heat_capacity, conductivity, solid, file)",
                 key);
  }
  if (solid_one) {
    // pair_coeff I I h solid: a solid type (Howto_sdpd_ve §14); its pairs with a fluid take the
    // fluid's viscosity unless pair_coeff I J sets them
    if (ilo != jlo || ihi != jhi)
      error->all(FLERR,
                 "Pair_coeff sdpd/ve: keyword solid is a per-type property: give it with "
                 "pair_coeff I I h solid");
    if (solvent_one.set || have_polymer || heat_capacity_one > 0.0 || eta_one >= 0.0)
      error->all(FLERR,
                 "Pair_coeff sdpd/ve: a solid type takes no other keyword (its pressure, "
                 "stress and velocity seen by the fluid are extrapolated from the fluid)");
    for (int i = ilo; i <= ihi; i++) {
      solid_[i] = 1;
      polymer_[i] = SDPDVE::PolymerParams();
      h[i][i] = h_one;
      eta[i][i] = zeta[i][i] = conductivity[i][i] = 0.0;
      setflag[i][i] = 1;
    }
    return;
  }
  if (eta_one < 0.0) error->all(FLERR, "Pair_coeff sdpd/ve: keyword viscosity is required");

  int count = 0, ndiagonal = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      h[i][j] = h_one;
      eta[i][j] = eta_one;
      zeta[i][j] = zeta_one;
      conductivity[i][j] = conductivity_one;
      setflag[i][j] = 1;
      count++;
      if (i == j) {
        ndiagonal++;
        solid_[i] = 0;
        if (solvent_one.set) solvent[i] = solvent_one;
        if (have_polymer) polymer_[i] = polymer_one;
        if (heat_capacity_one > 0.0) heat_capacity_[i] = heat_capacity_one;
      }
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
  if ((solvent_one.set || have_polymer || heat_capacity_one > 0.0) && ndiagonal == 0)
    error->all(
        FLERR,
        "Pair_coeff sdpd/ve: eos, polymer and heat_capacity are per-type properties; give them "
        "with pair_coeff I I (or a wildcard range that includes I I)");
}

/* ----------------------------------------------------------------------
   pair_coeff I J h file filename fluid [keyword values ...]
   the fluid's entry in the file supplies keywords as on the pair_coeff line; inline keywords
   after the fluid name come later and therefore override them
------------------------------------------------------------------------- */

void PairSDPDVE::coeff_from_file(int narg, char **arg)
{
  if (narg < 6)
    error->all(FLERR, "Pair_coeff sdpd/ve: keyword file needs a file name and a fluid name");
  std::vector<std::string> words(arg, arg + 3);
  for (const auto &w : read_fluid(arg[4], arg[5])) words.push_back(w);
  words.insert(words.end(), arg + 6, arg + narg);
  std::vector<char *> args;
  for (auto &w : words) args.push_back(&w[0]);
  coeff(args.size(), args.data());
}

/* ----------------------------------------------------------------------
   the keywords and values of one fluid: a line "name keyword values ..." of a file in LAMMPS'
   potential-file format (UNITS metadata checked against the units command)
------------------------------------------------------------------------- */

std::vector<std::string> PairSDPDVE::read_fluid(const std::string &file, const std::string &name)
{
  // on rank 0: the entry's words if the fluid is found once, else the names the file defines
  std::string text;
  int found = 0;
  if (comm->me == 0) {
    std::string entry, names;
    PotentialFileReader reader(lmp, fluid_file_path(file), "pair sdpd/ve", " fluid");
    while (char *line = reader.next_line()) {
      ValueTokenizer words(line);
      const std::string fluid = words.next_string();
      names += " " + fluid;
      if (fluid != name) continue;
      found++;
      while (words.has_next()) entry += words.next_string() + " ";
    }
    text = (found == 1) ? entry : names;
  }
  MPI_Bcast(&found, 1, MPI_INT, 0, world);
  int length = text.size();
  MPI_Bcast(&length, 1, MPI_INT, 0, world);
  text.resize(length);
  MPI_Bcast(&text[0], length, MPI_CHAR, 0, world);
  if (found == 0)
    error->all(FLERR, "Pair_coeff sdpd/ve: no fluid {} in file {} (it defines:{})", name, file,
               text);
  if (found > 1)
    error->all(FLERR, "Pair_coeff sdpd/ve: fluid {} is defined {} times in file {}", name, found,
               file);
  const std::vector<std::string> words = Tokenizer(text).as_vector();
  for (const auto &w : words)
    if (w == "file")
      error->all(FLERR, "Pair_coeff sdpd/ve: fluid {} in file {} may not use keyword file", name,
                 file);
  return words;
}

/* ----------------------------------------------------------------------
   where a fluid file is looked for: as LAMMPS looks for potential files (the name as given,
   then the folders in $LAMMPS_POTENTIALS), last in this package's potentials/ folder
------------------------------------------------------------------------- */

std::string PairSDPDVE::fluid_file_path(const std::string &file)
{
  if (!utils::get_potential_file_path(file).empty()) return file;
#ifdef SDPD_VE_POTENTIALS_DIR
  const std::string packaged = platform::path_join(SDPD_VE_POTENTIALS_DIR, file);
  if (platform::file_is_readable(packaged)) return packaged;
#endif
  return file;
}

/* ---------------------------------------------------------------------- */

void PairSDPDVE::init_style()
{
  avec = dynamic_cast<AtomVecSDPDVE *>(atom->avec);
  if (!avec) error->all(FLERR, "Pair style sdpd/ve requires atom style sdpd/ve");
  wall_candidates_valid_ = false;    // the lists are built again at setup
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair style sdpd/ve requires ghost velocities: use comm_modify vel yes");
  if (!atom->tag_enable)
    error->all(FLERR,
               "Pair style sdpd/ve requires atom IDs (atom_modify id yes): the noise and "
               "its reproducibility are keyed on them");
  if (force->ftm2v != 1.0 || force->mvv2e != 1.0)
    error->all(FLERR,
               "Pair style sdpd/ve requires units lj, si, cgs, micro or nano (mass, "
               "velocity, force and energy consistent without conversion factors), not units {}",
               update->unit_style);
  any_solid = false;
  for (int i = 1; i <= atom->ntypes; i++) {
    if (solid_[i]) {
      any_solid = true;
      continue;
    }
    if (!solvent[i].set) {
      bool any_coeff = false;
      for (int j = 1; j <= atom->ntypes; j++)
        any_coeff = any_coeff || setflag[std::min(i, j)][std::max(i, j)];
      if (!any_coeff && force->pair != this)
        error->all(
            FLERR,
            "Pair style sdpd/ve: atom type {} has no sdpd/ve coefficients. Under "
            "pair_style hybrid, sdpd/ve must see every type its particles touch (the "
            "densities count all neighbours): make type {} a fluid (pair_coeff {} {} "
            "sdpd/ve h viscosity ... eos ...) or a solid (pair_coeff {} {} sdpd/ve h solid), "
            "and add other potentials between solid types with pair_style hybrid/overlay",
            i, i, i, i, i, i);
      error->all(FLERR,
                 "Pair style sdpd/ve: no equation of state for atom type {} (pair_coeff "
                 "{} {} ... eos ideal|tait ..., or pair_coeff {} {} h solid for a solid type)",
                 i, i, i, i, i);
    }
  }
  if (any_solid && thermal_flag)
    error->all(FLERR, "Pair style sdpd/ve: thermal yes is not available with solid types");
  // the solid atoms' velocities of the previous force evaluation, for their acceleration: kept
  // by a fix STORE/ATOM, which migrates them and writes them to restart files (created again
  // here after read_restart, it takes them back); kept when the pair style is re-issued
  wall_acceleration_store = nullptr;
  if (wall_acceleration && !any_solid && comm->me == 0)
    error->warning(FLERR,
                   "Pair style sdpd/ve: wall_acceleration yes has no effect without "
                   "solid types (pair_coeff I I h solid)");
  if (wall_acceleration && any_solid) {
    wall_acceleration_store =
        dynamic_cast<FixStoreAtom *>(modify->get_fix_by_id(WALL_ACCELERATION_STORE_ID));
    if (!wall_acceleration_store)
      wall_acceleration_store = dynamic_cast<FixStoreAtom *>(
          modify->add_fix(fmt::format("{} all STORE/ATOM {} 0 0 1", WALL_ACCELERATION_STORE_ID,
                                      SDPDVE::WALL_ACCELERATION_COLUMNS)));
  }
  // every pair counts in the density sums (solid-solid pairs too, for the density of solid
  // particles); the pair style itself skips solid-solid pairs in the forces
  // (Neighbor::exclude is set only later, by Neighbor::init: read the lists themselves)
  if (neighbor->nex_type || neighbor->nex_group || neighbor->nex_mol)
    error->all(FLERR,
               "Pair style sdpd/ve: neigh_modify exclude would remove pairs from the "
               "density sums and change the fluid's density; pairs of solid particles are "
               "skipped by the pair style itself, so no exclusion is needed");
  if (thermal_flag)
    for (int i = 1; i <= atom->ntypes; i++) {
      if (solid_[i]) continue;
      if (!(heat_capacity_[i] > 0.0))
        error->all(FLERR,
                   "Pair style sdpd/ve: thermal yes needs heat_capacity > 0 for atom type "
                   "{} (pair_coeff {} {} ... heat_capacity Cv)",
                   i, i, i);
      if (solvent[i].eos != EOS::IDEAL)
        error->all(FLERR,
                   "Pair style sdpd/ve: thermal yes needs eos ideal for atom type {} (the "
                   "Tait solvent has no temperature dependence)",
                   i);
    }
  // the velocity gradient: for the conformation (any type with a polymer), the reversible work
  // of the thermal model, and output (compute property/atom asked the atom style for it);
  // a Newtonian isothermal fluid with no such output skips it. The force row relies on this:
  // without kappa the stress is isotropic
  any_polymer = false;
  for (int i = 1; i <= atom->ntypes; i++)
    if (polymer_[i].active()) any_polymer = true;
  kappa_flag = thermal_flag || avec->kappa_requested || any_polymer;
  // the most values per atom a stage communicates (Comm sizes its buffers by them): the density
  // (with the stress of a polymer fluid: 7), kappa and the thermal rates (9 + 2), the solid
  // stages
  comm_forward =
      std::max(any_solid ? std::max<int>(WALL_FORWARD, RIGID_FORWARD) : 1, density_forward_size());
  comm_reverse = any_solid ? std::max<int>(WALL_SUMS, RIGID_SUMS)
                           : std::max(1, (kappa_flag ? 9 : 0) + (thermal_flag ? 2 : 0));
  neighbor->add_request(this);
}

/* ----------------------------------------------------------------------
   The noise of a pair is keyed on its two atom IDs, so no pair may interact through two
   periodic images (nor an atom with its own image): every periodic width of the box, between
   opposite faces for a triclinic one, must exceed twice the largest cutoff.
------------------------------------------------------------------------- */

void PairSDPDVE::setup()
{
  check_noise_images();
  check_unique_ids();
  check_conformation_integrated();
  // the pair noise counter holds 32-bit IDs (sdpd_ve_noise.h); only -DLAMMPS_BIGBIG has larger
  if (noise_flag && sizeof(tagint) > 4) {
    tagint local = 0, largest = 0;
    for (int i = 0; i < atom->nlocal; i++) local = std::max(local, atom->tag[i]);
    MPI_Allreduce(&local, &largest, 1, MPI_LMP_TAGINT, MPI_MAX, world);
    if (largest > (tagint) 0xffffffffu)
      error->all(FLERR, "Pair style sdpd/ve: noise yes needs atom IDs below 2^32 (largest is {})",
                 largest);
  }
  // LAMMPS 4Feb2025 shifts ghost velocities under fix deform remap v correctly only for group all:
  // AtomVec::pack_comm_vel() and pack_border_vel() test mask[i] of the loop counter i instead of
  // mask[j] of the atom j being packed when they add the box-rate shift, so with any other group
  // a ghost gets the shift or not according to an unrelated atom; the velocity gradient and
  // friction across the sheared boundary would be wrong otherwise
  // fix rigid and rigid/small of LAMMPS 4Feb2025 give bodies that cross or straddle the sheared
  // boundary the wrong velocity (fix_rigid_small_le.h); fix rigid/small/le corrects it
  if (domain->deform_vremap && any_solid)
    for (const auto &fix : modify->get_fix_list())
      if (utils::strmatch(fix->style, "^rigid") && strcmp(fix->style, "rigid/small/le") != 0)
        error->all(FLERR,
                   "Pair style sdpd/ve: fix {} ({}) is not correct under fix deform remap "
                   "v (bodies crossing the sheared boundary keep the wrong velocity): use fix "
                   "rigid/small/le, which takes the same arguments",
                   fix->id, fix->style);
  if (domain->deform_vremap && domain->deform_groupbit != group->bitmask[0])
    error->all(FLERR,
               "Pair style sdpd/ve: fix deform with remap v must use group all (LAMMPS "
               "shifts ghost velocities correctly only then)");
}

/* ----------------------------------------------------------------------
   Atoms of a polymer type that no fix sdpd/ve integrates keep their conformation: fix nve
   instead of fix sdpd/ve makes a Newtonian fluid with a frozen polymer stress, silently. Warn.
------------------------------------------------------------------------- */

void PairSDPDVE::check_conformation_integrated()
{
  int groupbits = 0;
  for (const auto &fix : modify->get_fix_list())
    if (strcmp(fix->style, "sdpd/ve") == 0) groupbits |= fix->groupbit;
  bigint local = 0, count = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (polymer_[atom->type[i]].active() && !(atom->mask[i] & groupbits)) local++;
  MPI_Allreduce(&local, &count, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (count && comm->me == 0)
    error->warning(FLERR,
                   "Pair style sdpd/ve: {} atoms of polymer types are in no fix sdpd/ve "
                   "group: their conformation does not evolve (fix nve moves them as a "
                   "Newtonian fluid with a frozen polymer stress); integrate them with fix "
                   "sdpd/ve",
                   count);
}

/* ----------------------------------------------------------------------
   The noise is keyed on atom IDs (and a duplicated ID is a broken data file anyway): refuse
   duplicates, naming one. Counts per ID in chunks of the ID range, summed over the ranks.
------------------------------------------------------------------------- */

void PairSDPDVE::check_unique_ids()
{
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  tagint local_max = 0, max_tag = 0;
  for (int i = 0; i < nlocal; i++) local_max = std::max(local_max, tag[i]);
  MPI_Allreduce(&local_max, &max_tag, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  constexpr tagint CHUNK = 1 << 22;
  std::vector<unsigned char> mine, all;
  for (tagint lo = 1; lo <= max_tag; lo += CHUNK) {
    const int n = (int) std::min(CHUNK, max_tag - lo + 1);
    mine.assign(n, 0);
    all.assign(n, 0);
    for (int i = 0; i < nlocal; i++)
      if (tag[i] >= lo && tag[i] < lo + n && mine[tag[i] - lo] < 2) mine[tag[i] - lo]++;
    MPI_Allreduce(mine.data(), all.data(), n, MPI_UNSIGNED_CHAR, MPI_SUM, world);
    for (int k = 0; k < n; k++)
      if (all[k] > 1)
        error->all(FLERR,
                   "Pair style sdpd/ve: atom ID {} is used by more than one atom (the "
                   "noise and the reproducibility are keyed on unique IDs)",
                   lo + k);
  }
}

void PairSDPDVE::check_noise_images()
{
  if (!noise_flag) return;
  // A pair sees j through two images T1, T2 only if |T1 - T2| < 2 rc: the shortest periodic
  // lattice vector decides, not the face-to-face widths (which are shorter in a tilted box:
  // 0.894 L at xy = L/2, where the shortest vector is still L). The combinations n_a a + n_b b +
  // n_c c of the periodic edge vectors with |n| <= 3 contain the shortest vector of any box whose
  // tilts are at most the edge they lean on (LAMMPS warns beyond half of it; flips keep them
  // there).
  const double *h = domain->h;    // xx yy zz yz xz xy
  const double edge[3][3] = {{h[0], 0.0, 0.0}, {h[5], h[1], 0.0}, {h[4], h[3], h[2]}};
  const int periodic[3] = {domain->xperiodic, domain->yperiodic,
                           domain->dimension == 3 ? domain->zperiodic : 0};
  const int range[3] = {periodic[0] ? 3 : 0, periodic[1] ? 3 : 0, periodic[2] ? 3 : 0};
  double shortest = -1.0, vec[3] = {0.0, 0.0, 0.0};
  for (int na = -range[0]; na <= range[0]; na++)
    for (int nb = -range[1]; nb <= range[1]; nb++)
      for (int nc = -range[2]; nc <= range[2]; nc++) {
        if (na == 0 && nb == 0 && nc == 0) continue;
        double t[3];
        for (int k = 0; k < 3; k++) t[k] = na * edge[0][k] + nb * edge[1][k] + nc * edge[2][k];
        const double len = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        if (shortest < 0.0 || len < shortest) {
          shortest = len;
          for (int k = 0; k < 3; k++) vec[k] = t[k];
        }
      }
  if (shortest >= 0.0 && !(shortest > 2.0 * cutforce))
    error->all(FLERR,
               "Pair style sdpd/ve: with noise yes the shortest periodic vector of the box "
               "({} {} {}, length {}) must exceed twice the cutoff ({}): the noise of a pair is "
               "keyed on its atom IDs, so a pair must not interact through two images",
               vec[0], vec[1], vec[2], shortest, 2.0 * cutforce);
}

/* ---------------------------------------------------------------------- */

double PairSDPDVE::init_one(int i, int j)
{
  if (setflag[i][j] == 0) {
    // unset cross pair: arithmetic means of the like pairs
    if (!setflag[i][i] || !setflag[j][j])
      error->all(FLERR, "Pair sdpd/ve: coefficients for types {} {} are not set", i, j);
    h[i][j] = 0.5 * (h[i][i] + h[j][j]);
    if (solid_[i] != solid_[j]) {
      // fluid-solid: the fluid's friction
      const int fluid = solid_[i] ? j : i;
      eta[i][j] = eta[fluid][fluid];
      zeta[i][j] = zeta[fluid][fluid];
      conductivity[i][j] = conductivity[fluid][fluid];
    } else {
      eta[i][j] = 0.5 * (eta[i][i] + eta[j][j]);
      zeta[i][j] = 0.5 * (zeta[i][i] + zeta[j][j]);
      conductivity[i][j] = 0.5 * (conductivity[i][i] + conductivity[j][j]);
    }
  }
  conductivity[j][i] = conductivity[i][j];
  h[j][i] = h[i][j];
  eta[j][i] = eta[i][j];
  zeta[j][i] = zeta[i][j];
  const int dimension = domain->dimension;
  // friction central: the angular-momentum-conserving central form of the same shear viscosity
  // (Howto_sdpd_ve §4, §14); its bulk viscosity is fixed at (D+2) eta / D
  if (central_friction && zeta[i][j] != 0.0)
    error->all(FLERR,
               "Pair sdpd/ve: friction central fixes the bulk viscosity at (D+2) eta/D; "
               "remove keyword bulk (types {} {} have bulk {})",
               i, j, zeta[i][j]);
  const SDPDVE::Friction fr = central_friction
      ? SDPDVE::central_friction_coefficients(dimension, eta[i][j])
      : SDPDVE::friction_coefficients(dimension, eta[i][j], zeta[i][j]);
  if (fr.a < 0.0)
    error->all(FLERR,
               "Pair sdpd/ve: bulk viscosity {} too large for shear viscosity {} of types "
               "{} {} (friction a = (D+2) eta/D - zeta must be >= 0)",
               zeta[i][j], eta[i][j], i, j);
  const SDPDVE::Friction amp = SDPDVE::noise_amplitudes(dimension, fr);
  kernel[i][j] = kernel[j][i] = SDPDVE::Kernel(kernel_type, domain->dimension, h[i][j]);
  cut[i][j] = cut[j][i] = kernel[i][j].cutoff();
  // the constants the pair loops read by the type of j (this is also where fix adapt's reinit
  // lands): entries (i, j) and (j, i) of the rows
  const SDPDVE::Kernel &w = kernel[i][j];
  for (const size_t k : {(size_t) i * rows_.stride + j, (size_t) j * rows_.stride + i}) {
    rows_.inv_h[k] = w.inv_h();
    rows_.w0[k] = w.w0();
    rows_.w0_over_h[k] = w.w0() * w.inv_h();
    rows_.a[k] = fr.a;
    rows_.b[k] = fr.b;
    rows_.amp_a[k] = amp.a;
    rows_.amp_b[k] = amp.b;
    rows_.conductivity[k] = conductivity[i][j];
    rows_.virial_weight[k] = SDPDVE::dissipative_virial_weight(fr);
    // the force pass sees no pair of two solid particles (their densities count them)
    rows_.force_cutsq[k] = solid_[i] && solid_[j] ? 0.0 : cut[i][j] * cut[i][j];
  }
  for (const int t : {i, j}) rows_.cv[t] = thermal_flag && !solid_[t] ? heat_capacity_[t] : 1.0;
  rows_.find_uniform();
  return cut[i][j];
}

void PairSDPDVE::TypeRows::find_uniform()
{
  density_uniform.assign(stride, 0);
  force_uniform.assign(stride, 0);
  force_type.assign(stride, 1);
  for (int i = 1; i < stride; i++) {
    const size_t row = (size_t) i * stride;
    bool same = true;
    for (const auto *r : {&inv_h, &w0, &force_cutsq})
      for (int j = 2; j < stride; j++) same = same && (*r)[row + j] == (*r)[row + 1];
    density_uniform[i] = same;
    int first = 0;    // the first type j whose pairs with i reach the force pass
    for (int j = 1; j < stride && !first; j++)
      if (force_cutsq[row + j] > 0.0) first = j;
    same = true;
    for (int j = first + 1; first && j < stride; j++) {
      if (!(force_cutsq[row + j] > 0.0)) continue;
      same = same && cv[j] == cv[first];
      for (const auto *r : {&inv_h, &w0_over_h, &a, &b, &amp_a, &amp_b, &conductivity})
        same = same && (*r)[row + j] == (*r)[row + first];
    }
    force_uniform[i] = same;
    force_type[i] = first ? first : 1;
  }
}

/* ---------------------------------------------------------------------- */

double PairSDPDVE::pressure(int type, double rho) const
{
  return solvent[type].pressure(rho);
}

/* ----------------------------------------------------------------------
   stage 1: d_i = sum_j W(r_ij), self term included (Eq. 11); keeps the in-range neighbours of
   each atom for stage 3 (the positions do not change in between)
------------------------------------------------------------------------- */

void PairSDPDVE::compute_density()
{
  const double *x = atom->x[0];
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int nall = nlocal + atom->nghost;
  double *density = avec->density;

  const int nclear = newton_pair ? nall : nlocal;
  for (int i = 0; i < nclear; i++) density[i] = 0.0;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  size_t words = 0;
  int longest = 0;
  for (int ii = 0; ii < inum; ii++) {
    words += SDPDVE::in_range_words(numneigh[ilist[ii]]);
    longest = std::max(longest, numneigh[ilist[ii]]);
  }
  if (words > (size_t) INT_MAX)
    error->one(FLERR, "Pair sdpd/ve: neighbour lists too long for one rank ({} entries)",
               64 * words);
  in_range_bits.resize(words);
  in_range_first.resize(inum + 1);
  in_range_row.resize(longest + SDPDVE::IN_RANGE_SLACK);
  columns_.resize((size_t) NCOL * ROW_CHUNK);
  double *w = columns_.data() + COL_W * ROW_CHUNK, *rsq = columns_.data() + COL_RSQ * ROW_CHUNK;
  const int stride = rows_.stride;
  const DensityRowFn density_rows[2] = {density_row_for(kernel_type, false),
                                         density_row_for(kernel_type, true)};
  static_assert(ROW_CHUNK % 64 == 0, "a chunk of a row fills whole words of in_range_bits");

  int next = 0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const double *inv_h = rows_.inv_h.data() + (size_t) itype * stride;
    const double *w0 = rows_.w0.data() + (size_t) itype * stride;
    const double *force_cutsq = rows_.force_cutsq.data() + (size_t) itype * stride;
    const bool uniform = rows_.density_uniform[itype];
    const DensityRowFn density_row = density_rows[uniform];
    in_range_first[ii] = next;
    uint64_t *bits = in_range_bits.data() + next;
    double di = kernel[itype][itype].value(0.0);
    for (int start = 0; start < jnum; start += ROW_CHUNK) {
      const int *chunk = jlist + start;
      const int m = std::min(ROW_CHUNK, jnum - start);
      di += density_row(x + 3 * i, x, chunk, m, type, inv_h, w0, force_cutsq, w, rsq,
                        bits + (start >> 6));
      for (int k = 0; k < m; k++) {
        const int j = chunk[k] & NEIGHMASK;
        if (newton_pair || j < nlocal) density[j] += w[k];
      }
    }
    next += SDPDVE::in_range_words(jnum);
    density[i] += di;
  }
  in_range_first[inum] = next;

  comm_stage = STAGE_DENSITY;
  if (newton_pair) comm->reverse_comm(this, 1);
  // the owners' stress: from their conformation, which the atom style does not send to ghosts
  // (nine fewer values per ghost in every forward and border communication; Comm sizes its
  // buffers by the largest); the ghosts receive it with the density
  compute_stress_over_density(0, nlocal, true);
  comm->forward_comm(this, density_forward_size());
}

/* ----------------------------------------------------------------------
   stage 2, ghosts: a Newtonian fluid forms S = P/d^2 1 from the density it has received; a
   polymer fluid has received S, and forms T and P/d^2 only
------------------------------------------------------------------------- */

void PairSDPDVE::compute_ghost_stress_over_density()
{
  compute_stress_over_density(atom->nlocal, atom->nlocal + atom->nghost, !any_polymer);
}

/* ----------------------------------------------------------------------
   stage 2: S_i = Pi_i / d_i^2 with Pi = P 1 - Np d kT (f c - 1) (Howto_sdpd_ve §3)
------------------------------------------------------------------------- */

void PairSDPDVE::grow_per_atom_arrays()
{
  const int nall = atom->nlocal + atom->nghost;
  // allocated even for a rank without atoms: the pair loops take the arrays' base pointers
  // the arrays of solid atoms only where there are solid types
  const bool want_pressure = any_solid && wall_polymer_mirror;
  if (nall > nmax || !stress_d2 || (any_solid && !wall_sums) || (thermal_flag != !!energy_rate_) ||
      (want_pressure != !!pressure_d2_)) {
    nmax = std::max(atom->nmax, 1);
    memory->destroy(stress_d2);
    memory->destroy(temperature_);
    memory->destroy(energy_rate_);
    memory->destroy(entropy_rate_);
    memory->destroy(wall_sums);
    memory->destroy(wall_slip);
    memory->destroy(wall_noise);
    memory->destroy(v_eff);
    memory->destroy(rigid_sums);
    memory->destroy(rigid_gradient);
    memory->destroy(pressure_d2_);
    if (want_pressure) memory->create(pressure_d2_, nmax, "pair:pressure_d2");
    if (any_solid) {
      memory->create(rigid_sums, nmax, RIGID_SUMS, "pair:rigid_sums");
      memory->create(rigid_gradient, nmax, 9, "pair:rigid_gradient");
      memory->create(wall_sums, nmax, WALL_SUMS, "pair:wall_sums");
      memory->create(wall_slip, nmax, 3, "pair:wall_slip");
      memory->create(wall_noise, nmax, 3, "pair:wall_noise");
      memory->create(v_eff, nmax, 3, "pair:v_eff");
    }
    memory->create(stress_d2, nmax, 6, "pair:stress_d2");
    // the thermal model's temperatures and rates only where it is on (isothermal: T = kT;
    // compute sdpd/ve/thermo then counts no solvent entropy production)
    if (thermal_flag) {
      memory->create(temperature_, nmax, "pair:temperature");
      memory->create(energy_rate_, nmax, "pair:energy_rate");
      memory->create(entropy_rate_, nmax, "pair:entropy_rate");
    }
  }
}

// S_i for atoms first .. last - 1; with_polymer false: the isotropic part, T_i and P_i/d_i^2
// only, S_i itself left as it is (ghosts of a polymer fluid, whose S_i their owner has sent)
void PairSDPDVE::compute_stress_over_density(int first, int last, bool with_polymer)
{
  const int dimension = domain->dimension;
  const int *type = atom->type;
  const double *mass = atom->mass;
  const double *density = avec->density;
  double **lambda = avec->lambda;
  double **evec = avec->evec;
  const double *energy = avec->energy;
  for (int i = first; i < last; i++) {
    const int itype = type[i];
    const double d = density[i];
    if (solid_[itype]) {    // extrapolated from the fluid by compute_wall_extrapolation()
      if (with_polymer)
        for (int k = 0; k < 6; k++) stress_d2[i][k] = 0.0;
      continue;
    }
    // thermal model: T_i = E_i / C_v and the ideal solvent P = cs^2 rho T_i / T0
    // (sdpd_ve_thermal.h); isothermal: T_i = T0
    double t = kT;
    if (thermal_flag) {
      t = energy[i] / heat_capacity_[itype];
      if (!(t > 0.0) && i < atom->nlocal)
        error->one(FLERR,
                   "Pair sdpd/ve: internal energy of atom {} is {} at step {}: the "
                   "temperature must stay > 0 (timestep too large for the heating rate?)",
                   atom->tag[i], energy[i], update->ntimestep);
    }
    if (thermal_flag) temperature_[i] = t;
    double p_over_d2 = pressure(itype, mass[itype] * d) / (d * d);
    if (thermal_flag) p_over_d2 *= t / kT;
    if (pressure_d2_) pressure_d2_[i] = p_over_d2;
    if (!with_polymer) continue;
    double *s = stress_d2[i];
    s[0] = s[1] = s[2] = p_over_d2;
    s[3] = s[4] = s[5] = 0.0;
    const SDPDVE::PolymerParams &pp = polymer_[itype];
    if (!pp.active()) continue;
    const double *l = lambda[i];
    const double trace = l[0] + l[1] + (dimension == 3 ? l[2] : 0.0);
    if (pp.overextended(trace, dimension) && i < atom->nlocal)
      error->one(FLERR,
                 "Pair sdpd/ve: FENE-P conformation of atom {} overextended at step {} "
                 "(tr c = {} >= b + D = {})",
                 atom->tag[i], update->ntimestep, trace, pp.b + dimension);
    const double f = pp.peterlin(trace, dimension);
    // polymer part over d^2: -Np kB T_i (f c - 1) / d, with c = sum_a lambda_a u_a u_a^T
    const double g = -pp.n_polymers * t / d;
    double u[9];
    for (int k = 0; k < SDPDVE::NEVEC; k++) u[k] = evec[i][k];
    SDPDVE::third_eigenvector(evec[i], u + 6);
    double c[6] = {0, 0, 0, 0, 0, 0};
    for (int a = 0; a < dimension; a++) {    // 2D: the out-of-plane pair carries no stress
      const double *ua = u + 3 * a;
      c[0] += l[a] * ua[0] * ua[0];
      c[1] += l[a] * ua[1] * ua[1];
      c[2] += l[a] * ua[2] * ua[2];
      c[3] += l[a] * ua[0] * ua[1];
      c[4] += l[a] * ua[0] * ua[2];
      c[5] += l[a] * ua[1] * ua[2];
    }
    for (int k = 0; k < dimension; k++) s[k] += g * (f * c[k] - 1.0);
    s[3] += g * f * c[3];
    s[4] += g * f * c[4];
    s[5] += g * f * c[5];
  }
}

/* ----------------------------------------------------------------------
   the stages of the force computation (see pair_sdpd_ve.h)
------------------------------------------------------------------------- */

void PairSDPDVE::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (domain->box_change) check_noise_images();
  grow_per_atom_arrays();
  compute_density();    // 1: d_i (reverse comm), S_i = Pi_i / d_i^2 of owned atoms, forward comm
  compute_ghost_stress_over_density();    // 2: S_i (Newtonian) or T_i, P_i / d_i^2 of ghosts
  compute_rigid_gradient();               //    solid atoms: the rigid motion of their body
  compute_wall_extrapolation();           //    solid atoms: Pi and velocity seen by the fluid
  compute_forces();                       // 3: forces, kappa and thermal sums, virial
  apply_wall_pair_forces();               //    fluid-solid pairs: the mirror's noise and polymer
  finish_pair_sums();                     //    reverse comm, kappa_i /= d_i, reversible work
}

/* ----------------------------------------------------------------------
   stage 2, solid atoms: the velocity gradient of the rigid motion of each solid atom's body (or
   wall), L = A B^-1 with A = sum_s (v_s - v_w) (x) (x_s - x_w) W and B = sum_s (x_s - x_w) (x)
   (x_s - x_w) W over its solid neighbours s: exact for any rigid motion (v_s - v_w =
   Omega x (x_s - x_w)) whatever the neighbours, as long as they span the D dimensions. The wall
   extrapolation then mirrors the fluid velocity relative to the body's motion at the fluid
   particle, so that a fluid co-rotating with a body is left alone (Howto_sdpd_ve §14). Zero for
   walls that translate. Relative velocities and positions: unchanged by Lees-Edwards shifts.
------------------------------------------------------------------------- */

void PairSDPDVE::compute_rigid_gradient()
{
  // with friction central the friction tensor of a pair is along e_fw, and e_fw . L r_fw = 0 for
  // the antisymmetric L of a rigid motion: the gradient drops out of the mirror (not computed)
  if (!any_solid || central_friction) return;
  double **x = atom->x;
  double **v = atom->v;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const int nclear = newton_pair ? nall : nlocal;
  const int dimension = domain->dimension;
  for (int i = 0; i < nclear; i++)
    if (solid_[type[i]])    // the sums of solid atoms only (nothing else reads or sends them)
      for (int k = 0; k < RIGID_SUMS; k++) rigid_sums[i][k] = 0.0;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    if (!solid_[itype]) continue;
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      if (!solid_[jtype]) continue;
      const double r[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
      const double rsq = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
      if (rsq >= cutsq[itype][jtype] || rsq == 0.0) continue;
      const double w = kernel[itype][jtype].value(std::sqrt(rsq));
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
  comm_stage = STAGE_RIGID_SUMS;
  if (newton_pair) comm->reverse_comm(this, RIGID_SUMS);
  for (int i = 0; i < nlocal; i++) {
    for (int k = 0; k < 9; k++) rigid_gradient[i][k] = 0.0;
    if (!solid_[type[i]]) continue;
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
  comm_stage = STAGE_RIGID;
  comm->forward_comm(this, RIGID_FORWARD);
}

/* ----------------------------------------------------------------------
   stage 2, solid atoms (Howto_sdpd_ve §14): the generalized wall boundary condition of Adami,
   Hu & Adams (2012). For each solid atom w, over its fluid neighbours f: the Shepard average
   (weights W(r_wf)) of the fluid's reversible stress, Pi_w = sum Pi_f W / sum W (of its pressure
   alone with wall_polymer mirror, apply_wall_pair_forces() adds the polymer); and the fluid's
   velocity relative to the body's rigid motion averaged with the pairs' friction tensors as
   weights, s_w = Gamma_w^-1 sum A_fw (v_f - v_w - L_w r_fw), Gamma_w = sum A_fw: the viscous
   terms see the solid at v_w - s_w, which makes the velocity vanish on the surface. With noise,
   the random velocity y_w that the mirror needs for fluctuation-dissipation (sdpd_ve_wall.h),
   applied to the friction alone by apply_wall_pair_forces(). The relative velocity is what is
   summed and communicated, so that Lees-Edwards' velocity shifts of ghost atoms cancel. A solid atom
   without fluid neighbours keeps Pi = 0 and its own velocity (it interacts with no fluid).
------------------------------------------------------------------------- */

void PairSDPDVE::compute_wall_extrapolation()
{
  if (!any_solid) return;
  double **v = atom->v;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int nclear = force->newton_pair ? nall : nlocal;
  const int dimension = domain->dimension;
  const double *density = avec->density;
  const double *mass = atom->mass;
  const bool hydrostatic = hydrostatic_term();
  const int nsums = wall_sum_count();
  for (int i = 0; i < nclear; i++)
    if (solid_[type[i]])    // the sums of solid atoms only (nothing else reads or sends them)
      for (int k = 0; k < nsums; k++) wall_sums[i][k] = 0.0;

  // the fluid-solid pairs of the neighbour list, collected again in the step of each rebuild
  // (neighbor->ago == 0; neighbor->ncalls would not do: it restarts at every run's init), grouped
  // by solid atom in list order within each (a stable sort)
  if (neighbor->ago == 0 || !wall_candidates_valid_) collect_wall_candidates();

  // per solid atom, its pairs in chunks (SDPDVERows::wall_row)
  const SDPDVERows::WallRowFn wall_row =
      SDPDVERows::wall_row_for(kernel_type, !pressure_d2_, hydrostatic);
  SDPDVERows::WallRowInput in;
  set_wall_row_common(in);
  in.p_all = pressure_d2_ ? pressure_d2_ : stress_d2[0];
  in.type = type;
  in.mass = mass;
  for (const WallSegment &seg : wall_segments_) {
    const int wall = seg.wall;
    if (wall >= nclear) continue;    // a ghost's sums, with newton off: its owner forms them
    set_wall_row_atom(in, wall);
    for (int k = 0; k < 9; k++)    // (see compute_rigid_gradient)
      in.L[k] = central_friction ? 0.0 : rigid_gradient[wall][k];
    SDPDVERows::WallRowSums total = {};
    for (int start = seg.begin; start < seg.end; start += ROW_CHUNK) {
      const int n = std::min(ROW_CHUNK, seg.end - start);
      SDPDVERows::WallRowSums sums;
      wall_row(in, wall_cand_fluid_.data() + start, wall_cand_tp_.data() + start, n, sums);
      total.w += sums.w;
      for (int c = 0; c < 6; c++) total.p[c] += sums.p[c];
      for (int c = 0; c < 3; c++) {
        total.moment[c] += sums.moment[c];
        total.flux[c] += sums.flux[c];
      }
      for (int c = 0; c < 6; c++) total.gamma[c] += sums.gamma[c];
    }
    double *sum = wall_sums[wall];
    sum[0] += total.w;
    // wall_polymer mirror: the solid atom carries the pressure only
    for (int c = 0; c < 6; c++)
      sum[1 + c] += pressure_d2_ ? (c < 3 ? total.p[0] : 0.0) : total.p[c];
    for (int c = 0; c < 3; c++) sum[7 + c] += total.flux[c];
    for (int c = 0; c < 6; c++) sum[10 + c] += total.gamma[c];
    if (hydrostatic)    // sum W rho_f r_fw, for the hydrostatic pressure carried to x_w
      for (int c = 0; c < 3; c++) sum[WALL_MOMENT + c] += total.moment[c];
  }
  comm_stage = STAGE_WALL_SUMS;
  if (force->newton_pair) comm->reverse_comm(this, nsums);

  const double two_kT_over_dt = 2.0 * kT / update->dt;
  const std::uint64_t step = update->ntimestep;
  double **accel_state = wall_acceleration_store ? wall_acceleration_store->astore : nullptr;
  // the slip and noise velocities of LANES solid atoms at a time (sdpd_ve_wall.h)
  int batch[SDPDVE::LANES], nbatch = 0;
  double xi[SDPDVE::LANES][3];
  auto slip_and_noise = [&]() {
    const double *gamma[SDPDVE::LANES], *flux[SDPDVE::LANES], *numbers[SDPDVE::LANES];
    double *slip[SDPDVE::LANES], *noise[SDPDVE::LANES];
    for (int l = 0; l < nbatch; l++) {
      const int i = batch[l];
      gamma[l] = wall_sums[i] + 10;
      flux[l] = wall_sums[i] + 7;
      numbers[l] = xi[l];
      slip[l] = wall_slip[i];
      noise[l] = wall_noise[i];
    }
    SDPDVE::wall_slip_and_noise(nbatch, gamma, flux, two_kT_over_dt, noise_flag ? numbers : nullptr,
                                slip, noise);
    nbatch = 0;
  };
  for (int i = 0; i < nlocal; i++) {
    for (int c = 0; c < 3; c++) wall_slip[i][c] = wall_noise[i][c] = 0.0;
    if (!solid_[type[i]]) continue;
    const double *sum = wall_sums[i];
    const double inv = sum[0] > 0.0 ? 1.0 / sum[0] : 0.0;
    const double inv_d2 = 1.0 / (density[i] * density[i]);
    // Adami's hydrostatic term, -(g - a_w) . sum W rho_f r_fw (Howto_sdpd_ve §14)
    double p_hydrostatic = 0.0;
    if (hydrostatic) {
      double g_rel[3] = {gravity[0], gravity[1], gravity[2]};
      if (accel_state) {
        SDPDVE::update_wall_acceleration(accel_state[i], v[i], static_cast<double>(step),
                                         static_cast<double>(tag[i]), update->dt);
        for (int c = 0; c < 3; c++) g_rel[c] -= accel_state[i][3 + c];
      }
      p_hydrostatic = SDPDVE::hydrostatic_offset(g_rel, sum + WALL_MOMENT, 1.0);
    }
    for (int c = 0; c < 6; c++)
      stress_d2[i][c] = (sum[1 + c] + (c < dimension ? p_hydrostatic : 0.0)) * inv * inv_d2;
    if (noise_flag) {
      SDPDVE::CounterRandom rng(seed, SDPDVE::NoiseStream::WALL, step, tag[i], 0);
      for (int c = 0; c < 3; c++)
        xi[nbatch][c] = gaussian_noise ? rng.gaussian() : rng.uniform_unit();
    }
    batch[nbatch++] = i;
    if (nbatch == SDPDVE::LANES) slip_and_noise();
  }
  if (nbatch) slip_and_noise();
  comm_stage = STAGE_WALL;
  comm->forward_comm(this, WALL_FORWARD);
  for (int i = 0; i < nall; i++)
    for (int c = 0; c < 3; c++) v_eff[i][c] = v[i][c] + (solid_[type[i]] ? wall_slip[i][c] : 0.0);
}

// the virial of the force fi on atom i of the fluid-solid pair (i, j) of the neighbour list, -fi
// on j, fi_rev its reversible part (wall_polymer mirror's polymer force; the rest, the mirror's
// noise, is dissipative) (sdpd_ve_virial.h)
void PairSDPDVE::tally_wall_pair_virial(int i, int j, const double *fi, const double *fi_rev)
{
  double **x = atom->x;
  const double r[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  const double f_diss[3] = {fi[0] - fi_rev[0], fi[1] - fi_rev[1], fi[2] - fi_rev[2]};
  const SDPDVE::SymmetricMatrix vir = momentum_flux_virial
      ? SDPDVE::pair_momentum_flux(r, fi)
      : SDPDVE::pair_virial(
            domain->dimension, r, fi_rev, f_diss,
            rows_.virial_weight[(size_t) atom->type[i] * rows_.stride + atom->type[j]]);
  v_tally_tensor(i, j, atom->nlocal, force->newton_pair, vir.xx, vir.yy, vir.zz, vir.xy, vir.xz,
                 vir.yz);
}

// what both wall rows read (SDPDVERows::WallRowCommon): the per-atom arrays and type pair rows,
// then per solid atom its own values
void PairSDPDVE::set_wall_row_common(SDPDVERows::WallRowCommon &in) const
{
  in.z_factor = domain->dimension == 3 ? 1.0 : 0.0;
  in.x_all = atom->x[0];
  in.v_all = atom->v[0];
  in.d_all = avec->density;
  in.inv_h = rows_.inv_h.data();
  in.w0 = rows_.w0.data();
  in.a = rows_.a.data();
  in.b = rows_.b.data();
  in.force_cutsq = rows_.force_cutsq.data();
}

void PairSDPDVE::set_wall_row_atom(SDPDVERows::WallRowCommon &in, int wall) const
{
  for (int c = 0; c < 3; c++) {
    in.x[c] = atom->x[wall][c];
    in.v[c] = atom->v[wall][c];
  }
  in.d = avec->density[wall];
}

// the fluid-solid pairs of the neighbour list, grouped by solid atom (wall_segments_)
void PairSDPDVE::collect_wall_candidates()
{
  const int *type = atom->type;
  const int stride = rows_.stride;
  struct Candidate {
    int i, j, wall, fluid;
  };
  std::vector<Candidate> found;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (solid_[type[i]] == solid_[type[j]]) continue;
      const int wall = solid_[type[i]] ? i : j;
      found.push_back({i, j, wall, wall == i ? j : i});
    }
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const Candidate &a, const Candidate &b) { return a.wall < b.wall; });
  wall_segments_.clear();
  wall_cand_i_.resize(found.size());
  wall_cand_j_.resize(found.size());
  wall_cand_fluid_.resize(found.size());
  wall_cand_tp_.resize(found.size());
  for (size_t k = 0; k < found.size(); k++) {
    const Candidate &c = found[k];
    wall_cand_i_[k] = c.i;
    wall_cand_j_[k] = c.j;
    wall_cand_fluid_[k] = c.fluid;
    wall_cand_tp_[k] = type[c.wall] * stride + type[c.fluid];
    if (wall_segments_.empty() || wall_segments_.back().wall != c.wall)
      wall_segments_.push_back({c.wall, static_cast<int>(k), static_cast<int>(k)});
    wall_segments_.back().end = static_cast<int>(k) + 1;
  }
  wall_candidates_valid_ = true;
}

/* ----------------------------------------------------------------------
   stage 3, the fluid-solid pairs in range, per solid atom (wall_segments_, a row of
   SDPDVERows::wall_force_row each, r and A_fw formed again), in one pass for what each needs
   beyond compute_forces' friction and pressure:

   With noise (Howto_sdpd_ve §14, sdpd_ve_wall.h): the mirror's noise velocity y_w acts through
   the pair's friction alone, A_fw y_w on the fluid atom and -A_fw y_w on the solid one (not
   through the velocity gradient, which must not see a white noise); tallied in the virial as the
   pair noise is.

   wall_polymer mirror (Howto_sdpd_ve §14, "The polymer at walls"): in each fluid-solid pair f-w
   the solid atom carries the fluid atom's own polymer stress, so the pair's reversible force is
   (Pi_f/d_f^2 + P_w/d_w^2 + Pi^p_f/d_w^2) . omega_fw (compute_forces applied the first two: the
   wall sums carry the pressure only), and kappa_f counts the pair as
   (1 + d_f^2/d_w^2) (v_f - v_w) (x) omega_fw with the solid atom's own velocity (compute_forces
   summed (v_f - v_w - slip_w) (x) omega_fw). The polymer's power in the pair,
   (1/d_f^2 + 1/d_w^2) Pi^p_f : (v_f - v_w) (x) omega_fw, is then V_f Pi^p_f contracted with the
   pair's part of kappa_f, the rate of the polymer free energy through the conformation (§4): the
   reversible coupling conserves energy at walls as in the bulk. Before kappa's reverse comm.
------------------------------------------------------------------------- */

void PairSDPDVE::apply_wall_pair_forces()
{
  const bool noise = any_solid && noise_flag;
  const bool mirror = pressure_d2_ && kappa_flag;
  if (!noise && !mirror) return;
  double **f = atom->f;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int nlimit = newton_pair ? nlocal + atom->nghost : nlocal;    // whose sums this rank adds
  double *columns = columns_.data();
  const double *in_range = columns + SDPDVERows::COL_IN * ROW_CHUNK;
  const SDPDVERows::WallForceRowFn wall_force_row =
      SDPDVERows::wall_force_row_for(kernel_type, noise, mirror);
  const ScatterRowFn scatter = scatter_row_for(mirror, false, domain->dimension);
  SDPDVERows::WallForceInput in;
  set_wall_row_common(in);
  in.s_all = stress_d2[0];
  in.p_all = pressure_d2_;
  for (const WallSegment &seg : wall_segments_) {
    const int wall = seg.wall;
    set_wall_row_atom(in, wall);
    for (int c = 0; c < 3; c++) {
      in.slip[c] = wall_slip[wall][c];
      in.noise[c] = wall_noise[wall][c];
    }
    for (int start = seg.begin; start < seg.end; start += ROW_CHUNK) {
      const int n = std::min(ROW_CHUNK, seg.end - start);
      const int *fluid = wall_cand_fluid_.data() + start;
      double on_wall[3];
      wall_force_row(in, fluid, wall_cand_tp_.data() + start, n, columns, on_wall);
      scatter(fluid, n, nlimit, columns, f[0], mirror ? avec->kappa[0] : nullptr, nullptr,
              nullptr);
      if (wall < nlimit)
        for (int c = 0; c < 3; c++) f[wall][c] += on_wall[c];
      if (!vflag_either) continue;
      for (int k = 0; k < n; k++) {    // the virial of each pair in range
        if (in_range[k] == 0.0) continue;
        const int i = wall_cand_i_[start + k], j = wall_cand_j_[start + k];
        const double sign = fluid[k] == i ? -1.0 : 1.0;    // the force on i
        const double fi[3] = {sign * columns[SDPDVERows::COL_FX * ROW_CHUNK + k],
                              sign * columns[SDPDVERows::COL_FY * ROW_CHUNK + k],
                              sign * columns[SDPDVERows::COL_FZ * ROW_CHUNK + k]};
        const double *rev = columns + SDPDVERows::COL_REV * ROW_CHUNK + k;
        const double fi_rev[3] = {sign * rev[0], sign * rev[ROW_CHUNK], sign * rev[2 * ROW_CHUNK]};
        tally_wall_pair_virial(i, j, fi, fi_rev);
      }
    }
  }
}

/* ----------------------------------------------------------------------
   stage 3: forces (Eqs. 49/91), the velocity-gradient sums (Eq. 26), the thermal rates and
   the virial, row by row (pair_sdpd_ve_rows.h)
------------------------------------------------------------------------- */

void PairSDPDVE::compute_forces()
{
  double **x = atom->x;
  double **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int nall = nlocal + atom->nghost;
  const double *density = avec->density;
  double **kappa = avec->kappa;
  const tagint *tag = atom->tag;
  const int dimension = domain->dimension;
  const int ndraws = SDPDVE::pair_noise_draws(dimension) + (thermal_flag ? 1 : 0);
  const std::uint64_t step = update->ntimestep;

  // the atoms whose sums this rank accumulates: with newton on the ghosts too (reverse comm)
  const int nclear = newton_pair ? nall : nlocal;
  if (kappa_flag)
    for (int i = 0; i < nclear; i++)
      for (int k = 0; k < 9; k++) kappa[i][k] = 0.0;
  if (thermal_flag)
    for (int i = 0; i < nclear; i++) energy_rate_[i] = entropy_rate_[i] = 0.0;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  double *columns = columns_.data();
  double *fp = f[0], *kp = kappa[0];

  ForceRowInput in;
  in.x_all = x[0];
  // the velocities the pair forces see: v_eff = v + (v - v_extrapolated) for solid atoms
  double **v = any_solid ? v_eff : atom->v;
  in.v_all = v[0];
  in.s_all = stress_d2[0];
  in.d_all = density;
  in.t_all = temperature_;
  in.cv_type = rows_.cv.data();
  in.type = type;
  in.tag_all = tag;
  in.kT = kT;
  in.inv_dt = 1.0 / update->dt;
  const ForceRowFn rows[2] = {
      force_row_for(kernel_type, dimension, noise_flag, thermal_flag, kappa_flag,
                    vflag_either != 0, false),
      force_row_for(kernel_type, dimension, noise_flag, thermal_flag, kappa_flag,
                    vflag_either != 0, true)};
  const ScatterRowFn scatter = scatter_row_for(kappa_flag, thermal_flag, dimension);

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const size_t row_offset = (size_t) itype * rows_.stride;
    for (int c = 0; c < 3; c++) {
      in.x[c] = x[i][c];
      in.v[c] = v[i][c];
    }
    for (int c = 0; c < 6; c++) in.s[c] = stress_d2[i][c];
    in.d = density[i];
    in.t = thermal_flag ? temperature_[i] : kT;
    in.cv = rows_.cv[itype];
    in.tag = tag[i];
    in.inv_h = rows_.inv_h.data() + row_offset;
    in.w0_over_h = rows_.w0_over_h.data() + row_offset;
    in.a = rows_.a.data() + row_offset;
    in.b = rows_.b.data() + row_offset;
    in.amp_a = rows_.amp_a.data() + row_offset;
    in.amp_b = rows_.amp_b.data() + row_offset;
    in.conductivity = rows_.conductivity.data() + row_offset;
    in.uniform_type = rows_.force_type[itype];

    // the in-range neighbours, from the density pass's bits
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const uint64_t *bits = in_range_bits.data() + in_range_first[ii];
    int *row_j = in_range_row.data();
    const int nrow = SDPDVE::expand_in_range(jlist, jnum, bits, NEIGHMASK, row_j);
    for (int start = 0; start < nrow; start += ROW_CHUNK) {
      const int *jc = row_j + start;
      const int n = std::min(ROW_CHUNK, nrow - start);

      // the pair's noise numbers, keyed on its two tags (i-j and j-i draw the same)
      if (noise_flag && !gaussian_noise) uniform_noise_row(seed, step, tag[i], tag, jc, n, columns);
      if (noise_flag && gaussian_noise)
        gaussian_noise_row(seed, step, tag[i], tag, jc, n, ndraws, columns);

      ForceRowSums sums;
      rows[rows_.force_uniform[itype]](in, jc, n, columns, sums);

      // scatter to the neighbours (newton on, or owned j)
      scatter(jc, n, nclear, columns, fp, kp, energy_rate_, entropy_rate_);
      if (vflag_either) tally_row_virial(i, jc, n, rows_.virial_weight.data() + row_offset);
      for (int c = 0; c < 3; c++) f[i][c] += sums.f[c];
      if (kappa_flag)
        for (int c = 0; c < 9; c++) kappa[i][c] += sums.kappa[c];
      if (thermal_flag) {
        energy_rate_[i] += sums.de;
        entropy_rate_[i] += sums.ds;
      }
    }
  }
}

/* ----------------------------------------------------------------------
   stage 3, end: the sums of ghost atoms back to their owners (newton on), kappa_i = sum / d_i,
   and the reversible work of the thermal model
------------------------------------------------------------------------- */

void PairSDPDVE::finish_pair_sums()
{
  const int nlocal = atom->nlocal;
  const double *density = avec->density;
  double **kappa = avec->kappa;
  comm_stage = STAGE_FORCE;
  const int nreverse = (kappa_flag ? 9 : 0) + (thermal_flag ? 2 : 0);
  if (force->newton_pair && nreverse) comm->reverse_comm(this, nreverse);
  if (kappa_flag)
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 9; k++) kappa[i][k] /= density[i];

  // reversible work: dE_i = -(Pi_i / d_i^2) : sum_j omega_ij v_ij = -d_i (Pi_i/d_i^2) : kappa_i
  // (Howto_sdpd_ve §4), with Pi_i/d_i^2 symmetric
  if (thermal_flag)
    for (int i = 0; i < nlocal; i++) {
      const double *s = stress_d2[i];
      const double *k = kappa[i];
      const double contraction = s[0] * k[0] + s[1] * k[4] + s[2] * k[8] + s[3] * (k[1] + k[3]) +
          s[4] * (k[2] + k[6]) + s[5] * (k[5] + k[7]);
      energy_rate_[i] -= density[i] * contraction;
    }
}

/* ----------------------------------------------------------------------
   the virial of the pairs of atom i in the chunk jc[0..n) just computed by the force row:
   each pair force split into its reversible and dissipative parts (sdpd_ve_virial.h)
------------------------------------------------------------------------- */

void PairSDPDVE::tally_row_virial(int i, const int *jc, int n, const double *weight)
{
  double **x = atom->x;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int dimension = domain->dimension;
  const double *columns = columns_.data();
  const double *fx = columns + COL_FX * ROW_CHUNK, *fy = columns + COL_FY * ROW_CHUNK;
  const double *fz = columns + COL_FZ * ROW_CHUNK, *rev = columns + COL_REV * ROW_CHUNK;
  for (int k = 0; k < n; k++) {
    const int j = jc[k];
    const double r[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
    const double f_rev[3] = {rev[k], rev[ROW_CHUNK + k], rev[2 * ROW_CHUNK + k]};
    const double f[3] = {fx[k], fy[k], fz[k]};
    const double f_diss[3] = {f[0] - f_rev[0], f[1] - f_rev[1], f[2] - f_rev[2]};
    const SDPDVE::SymmetricMatrix v = momentum_flux_virial
        ? SDPDVE::pair_momentum_flux(r, f)
        : SDPDVE::pair_virial(dimension, r, f_rev, f_diss, weight[type[j]]);
    v_tally_tensor(i, j, nlocal, newton_pair, v.xx, v.yy, v.zz, v.xy, v.xz, v.yz);
  }
}

/* ---------------------------------------------------------------------- */

int PairSDPDVE::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  // the solid stages send the values of solid atoms only (a ghost has its owner's type; a
  // fluid ghost has its S_i from the density stage and no slip or mirror noise): about a tenth
  // of the volume in a suspension
  const int *type = atom->type;
  if (comm_stage == STAGE_RIGID) {
    int m = 0;
    for (int k = 0; k < n; k++)
      if (solid_[type[list[k]]])
        for (int c = 0; c < RIGID_FORWARD; c++) buf[m++] = rigid_gradient[list[k]][c];
    return m;
  }
  if (comm_stage == STAGE_WALL) {
    int m = 0;
    for (int k = 0; k < n; k++) {
      const int i = list[k];
      if (!solid_[type[i]]) continue;
      for (int c = 0; c < 6; c++) buf[m++] = stress_d2[i][c];
      for (int c = 0; c < 3; c++) buf[m++] = wall_slip[i][c];
      for (int c = 0; c < 3; c++) buf[m++] = wall_noise[i][c];
    }
    return m;
  }
  const double *density = avec->density;
  if (!any_polymer) {
    for (int k = 0; k < n; k++) buf[k] = density[list[k]];
    return n;
  }
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int i = list[k];
    buf[m++] = density[i];
    for (int c = 0; c < 6; c++) buf[m++] = stress_d2[i][c];
  }
  return m;
}

void PairSDPDVE::unpack_forward_comm(int n, int first, double *buf)
{
  const int *type = atom->type;    // the solid stages: solid atoms only (pack_forward_comm)
  if (comm_stage == STAGE_RIGID) {
    int m = 0;
    for (int i = first; i < first + n; i++)
      if (solid_[type[i]])
        for (int c = 0; c < RIGID_FORWARD; c++) rigid_gradient[i][c] = buf[m++];
    return;
  }
  if (comm_stage == STAGE_WALL) {
    int m = 0;
    for (int i = first; i < first + n; i++) {
      if (!solid_[type[i]]) continue;
      for (int c = 0; c < 6; c++) stress_d2[i][c] = buf[m++];
      for (int c = 0; c < 3; c++) wall_slip[i][c] = buf[m++];
      for (int c = 0; c < 3; c++) wall_noise[i][c] = buf[m++];
    }
    return;
  }
  double *density = avec->density;
  if (!any_polymer) {
    for (int k = 0; k < n; k++) density[first + k] = buf[k];
    return;
  }
  int m = 0;
  for (int i = first; i < first + n; i++) {
    density[i] = buf[m++];
    for (int c = 0; c < 6; c++) stress_d2[i][c] = buf[m++];
  }
}

int PairSDPDVE::wall_sum_count() const
{
  return hydrostatic_term() ? WALL_SUMS : WALL_SUMS_BASE;
}

// the per-atom sums of solid atoms that the reverse stage in progress moves, and their width
double **PairSDPDVE::solid_sums(int &ncol) const
{
  ncol = comm_stage == STAGE_WALL_SUMS ? wall_sum_count() : RIGID_SUMS;
  return comm_stage == STAGE_WALL_SUMS ? wall_sums : rigid_sums;
}

int PairSDPDVE::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_stage == STAGE_DENSITY) {
    for (int i = first; i < first + n; i++) buf[m++] = avec->density[i];
  } else if (comm_stage == STAGE_WALL_SUMS || comm_stage == STAGE_RIGID_SUMS) {
    int ncol;    // solid atoms only, as in pack_forward_comm
    double **sums = solid_sums(ncol);
    for (int i = first; i < first + n; i++)
      if (solid_[atom->type[i]])
        for (int c = 0; c < ncol; c++) buf[m++] = sums[i][c];
  } else {
    for (int i = first; i < first + n; i++) {
      if (kappa_flag)
        for (int k = 0; k < 9; k++) buf[m++] = avec->kappa[i][k];
      if (thermal_flag) {
        buf[m++] = energy_rate_[i];
        buf[m++] = entropy_rate_[i];
      }
    }
  }
  return m;
}

void PairSDPDVE::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  if (comm_stage == STAGE_DENSITY) {
    for (int k = 0; k < n; k++) avec->density[list[k]] += buf[m++];
  } else if (comm_stage == STAGE_WALL_SUMS || comm_stage == STAGE_RIGID_SUMS) {
    int ncol;
    double **sums = solid_sums(ncol);
    for (int k = 0; k < n; k++)
      if (solid_[atom->type[list[k]]])
        for (int c = 0; c < ncol; c++) sums[list[k]][c] += buf[m++];
  } else {
    for (int k = 0; k < n; k++) {
      if (kappa_flag)
        for (int c = 0; c < 9; c++) avec->kappa[list[k]][c] += buf[m++];
      if (thermal_flag) {
        energy_rate_[list[k]] += buf[m++];
        entropy_rate_[list[k]] += buf[m++];
      }
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairSDPDVE::write_restart_settings(FILE *fp)
{
  const int ints[RESTART_INTS] = {
      static_cast<int>(kernel_type), noise_flag ? 1 : 0,        seed,
      gaussian_noise ? 1 : 0,        thermal_flag ? 1 : 0,      central_friction ? 1 : 0,
      momentum_flux_virial ? 1 : 0,  wall_acceleration ? 1 : 0, wall_polymer_mirror ? 1 : 0};
  fwrite(&kT, sizeof(double), 1, fp);
  fwrite(ints, sizeof(int), RESTART_INTS, fp);
  fwrite(gravity, sizeof(double), 3, fp);
}

void PairSDPDVE::read_restart_settings(FILE *fp)
{
  int ints[RESTART_INTS] = {};
  if (comm->me == 0) {
    utils::sfread(FLERR, &kT, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, ints, sizeof(int), RESTART_INTS, fp, nullptr, error);
    utils::sfread(FLERR, gravity, sizeof(double), 3, fp, nullptr, error);
  }
  MPI_Bcast(&kT, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(ints, RESTART_INTS, MPI_INT, 0, world);
  MPI_Bcast(gravity, 3, MPI_DOUBLE, 0, world);
  kernel_type = static_cast<SDPDVE::KernelType>(ints[0]);
  noise_flag = ints[1] != 0;
  seed = ints[2];
  gaussian_noise = ints[3] != 0;
  thermal_flag = ints[4] != 0;
  central_friction = ints[5] != 0;
  momentum_flux_virial = ints[6] != 0;
  wall_acceleration = ints[7] != 0;
  wall_polymer_mirror = ints[8] != 0;
}

void PairSDPDVE::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    const Solvent &s = solvent[i];
    const SDPDVE::PolymerParams &p = polymer_[i];
    const double per_type[11] = {
        static_cast<double>(s.eos),   s.sound_speed, s.rho0, s.gamma, s.set ? 1.0 : 0.0,
        static_cast<double>(p.model), p.n_polymers,  p.tau,  p.b,     heat_capacity_[i],
        solid_[i] ? 1.0 : 0.0};
    fwrite(per_type, sizeof(double), 11, fp);
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const double pair_values[4] = {h[i][j], eta[i][j], zeta[i][j], conductivity[i][j]};
        fwrite(pair_values, sizeof(double), 4, fp);
      }
    }
  }
}

void PairSDPDVE::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++) {
    double per_type[11];
    if (me == 0) utils::sfread(FLERR, per_type, sizeof(double), 11, fp, nullptr, error);
    MPI_Bcast(per_type, 11, MPI_DOUBLE, 0, world);
    solvent[i].eos = static_cast<EOS>(static_cast<int>(per_type[0]));
    solvent[i].sound_speed = per_type[1];
    solvent[i].rho0 = per_type[2];
    solvent[i].gamma = per_type[3];
    solvent[i].set = per_type[4] != 0.0;
    polymer_[i].model = static_cast<SDPDVE::PolymerModel>(static_cast<int>(per_type[5]));
    polymer_[i].n_polymers = per_type[6];
    polymer_[i].tau = per_type[7];
    polymer_[i].b = per_type[8];
    heat_capacity_[i] = per_type[9];
    solid_[i] = per_type[10] != 0.0 ? 1 : 0;
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        double v[4];
        if (me == 0) utils::sfread(FLERR, v, sizeof(double), 4, fp, nullptr, error);
        MPI_Bcast(v, 4, MPI_DOUBLE, 0, world);
        h[i][j] = v[0];
        eta[i][j] = v[1];
        zeta[i][j] = v[2];
        conductivity[i][j] = v[3];
      }
    }
  }
}

/* ----------------------------------------------------------------------
   fix adapt: viscosity, bulk and conductivity (per type pair), temperature (global)
------------------------------------------------------------------------- */

void *PairSDPDVE::extract(const char *str, int &dim)
{
  if (strcmp(str, "viscosity") == 0) {
    dim = 2;
    return (void *) eta;
  }
  if (strcmp(str, "bulk") == 0) {
    dim = 2;
    return (void *) zeta;
  }
  if (strcmp(str, "conductivity") == 0) {
    dim = 2;
    return (void *) conductivity;
  }
  if (strcmp(str, "temperature") == 0) {
    dim = 0;
    return (void *) &kT;
  }
  return nullptr;
}

double PairSDPDVE::memory_usage()
{
  // per atom: Pi/d^2 (6); T, dE/dt, dS/dt (thermal yes); with solid types the wall sums, slip,
  // mirror noise and velocities seen, the rigid sums and gradient (as allocated in
  // compute_stress_over_density); the in-range bits; the row scratch
  const int solid_columns = WALL_SUMS + 3 + 3 + 3 + RIGID_SUMS + 9;
  const int columns =
      6 + (thermal_flag ? 3 : 0) + (any_solid ? solid_columns : 0) + (pressure_d2_ ? 1 : 0);
  return Pair::memory_usage() + (double) columns * nmax * sizeof(double) +
      (double) in_range_bits.capacity() * sizeof(uint64_t) +
      (double) (in_range_first.capacity() + in_range_row.capacity()) * sizeof(int) +
      (double) columns_.capacity() * sizeof(double);
}
