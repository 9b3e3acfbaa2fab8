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

#include "sdpd_ve_setup_checks.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "group.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

#include "sdpd_ve_material.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   The noise of a pair is keyed on its two atom IDs, so no pair may interact through two
   periodic images (nor an atom with its own image).
------------------------------------------------------------------------- */

void SDPDVE::check_noise_images(LAMMPS *lmp, double cutoff)
{
  Domain *domain = lmp->domain;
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
  if (shortest >= 0.0 && !(shortest > 2.0 * cutoff))
    lmp->error->all(
        FLERR,
        "Pair style sdpd/ve: with noise yes the shortest periodic vector of the box "
        "({} {} {}, length {}) must exceed twice the cutoff ({}): the noise of a pair is "
        "keyed on its atom IDs, so a pair must not interact through two images",
        vec[0], vec[1], vec[2], shortest, 2.0 * cutoff);
}

/* ----------------------------------------------------------------------
   The noise is keyed on atom IDs (and a duplicated ID is a broken data file anyway): refuse
   duplicates, naming one. Counts per ID in chunks of the ID range, summed over the ranks.
------------------------------------------------------------------------- */

void SDPDVE::check_unique_ids(LAMMPS *lmp, bool noise)
{
  Atom *atom = lmp->atom;
  MPI_Comm world = lmp->world;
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
        lmp->error->all(FLERR,
                        "Pair style sdpd/ve: atom ID {} is used by more than one atom (the "
                        "noise and the reproducibility are keyed on unique IDs)",
                        lo + k);
  }
  // the pair noise counter holds 32-bit IDs (sdpd_ve_noise.h); only -DLAMMPS_BIGBIG has larger
  if (noise && sizeof(tagint) > 4 && max_tag > (tagint) 0xffffffffu)
    lmp->error->all(
        FLERR, "Pair style sdpd/ve: noise yes needs atom IDs below 2^32 (largest is {})", max_tag);
}

/* ----------------------------------------------------------------------
   Atoms of a polymer type that no fix sdpd/ve integrates keep their conformation: fix nve
   instead of fix sdpd/ve makes a Newtonian fluid with a frozen polymer stress, silently. Warn.
------------------------------------------------------------------------- */

void SDPDVE::check_conformation_integrated(LAMMPS *lmp, const SDPDVEMaterial &material)
{
  Atom *atom = lmp->atom;
  int groupbits = 0;
  for (const auto &fix : lmp->modify->get_fix_list())
    if (strcmp(fix->style, "sdpd/ve") == 0) groupbits |= fix->groupbit;
  bigint local = 0, count = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (material.polymer(atom->type[i]).active() && !(atom->mask[i] & groupbits)) local++;
  MPI_Allreduce(&local, &count, 1, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
  if (count && lmp->comm->me == 0)
    lmp->error->warning(FLERR,
                        "Pair style sdpd/ve: {} atoms of polymer types are in no fix sdpd/ve "
                        "group: their conformation does not evolve (fix nve moves them as a "
                        "Newtonian fluid with a frozen polymer stress); integrate them with fix "
                        "sdpd/ve",
                        count);
}

/* ----------------------------------------------------------------------
   LAMMPS 4Feb2025 shifts ghost velocities under fix deform remap v correctly only for group all:
   AtomVec::pack_comm_vel() and pack_border_vel() test mask[i] of the loop counter i instead of
   mask[j] of the atom j being packed when they add the box-rate shift, so with any other group
   a ghost gets the shift or not according to an unrelated atom; the velocity gradient and
   friction across the sheared boundary would be wrong otherwise. fix rigid and rigid/small of
   LAMMPS 4Feb2025 give bodies that cross or straddle the sheared boundary the wrong velocity
   (fix_rigid_small_le.h); fix rigid/small/le corrects it. A solid atom integrated on its own
   (fix nve, nvt, ...) is not part of a body and feels the fluid alone: a body of solid particles
   is moved by a rigid-body fix, by fix move, or left in place.
------------------------------------------------------------------------- */

void SDPDVE::check_integrators(LAMMPS *lmp, const SDPDVEMaterial &material, bool any_solid)
{
  Domain *domain = lmp->domain;
  Error *error = lmp->error;
  if (domain->deform_vremap && any_solid)
    for (const auto &fix : lmp->modify->get_fix_list())
      if (utils::strmatch(fix->style, "^rigid") && strcmp(fix->style, "rigid/small/le") != 0)
        error->all(FLERR,
                   "Pair style sdpd/ve: fix {} ({}) is not correct under fix deform remap "
                   "v (bodies crossing the sheared boundary keep the wrong velocity): use fix "
                   "rigid/small/le, which takes the same arguments",
                   fix->id, fix->style);
  if (domain->deform_vremap && domain->deform_groupbit != lmp->group->bitmask[0])
    error->all(FLERR,
               "Pair style sdpd/ve: fix deform with remap v must use group all (LAMMPS "
               "shifts ghost velocities correctly only then)");
  if (!any_solid) return;
  Atom *atom = lmp->atom;
  for (const auto &fix : lmp->modify->get_fix_list()) {
    if (!fix->time_integrate || utils::strmatch(fix->style, "^rigid") ||
        strcmp(fix->style, "move") == 0 || strcmp(fix->style, "sdpd/ve") == 0)
      continue;
    bigint local = 0, count = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & fix->groupbit) && material.solid(atom->type[i])) local++;
    MPI_Allreduce(&local, &count, 1, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
    if (count && lmp->comm->me == 0)
      error->warning(FLERR,
                     "Pair style sdpd/ve: fix {} ({}) integrates {} solid atoms one by one: a "
                     "body of solid particles moves as a body only with a rigid-body fix "
                     "(rigid/small/le, rigid/small, rigid), a wall with fix move or nothing",
                     fix->id, fix->style, count);
  }
}

/* ----------------------------------------------------------------------
   The mass of a type sets its mass density m d: with a wrong mass the equation of state starts
   far from its reference (a Tait fluid at 3 times its rho0 blows up in a few steps, suggesting
   a time step too large). Tait: a warning beyond 10% of rho0 (the weakly compressible fluid
   stays within about 1% of it at Mach 0.1). The ideal gas has no reference density: its mean
   mass density is logged, as the Tait one is.
------------------------------------------------------------------------- */

void SDPDVE::check_mass_density(LAMMPS *lmp, const SDPDVEMaterial &material, const double *density)
{
  Atom *atom = lmp->atom;
  const int ntypes = atom->ntypes;
  std::vector<double> local(2 * (ntypes + 1), 0.0), total(2 * (ntypes + 1), 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    local[2 * t] += atom->mass[t] * density[i];
    local[2 * t + 1] += 1.0;
  }
  MPI_Allreduce(local.data(), total.data(), 2 * (ntypes + 1), MPI_DOUBLE, MPI_SUM, lmp->world);
  if (lmp->comm->me != 0) return;
  for (int t = 1; t <= ntypes; t++) {
    if (material.solid(t) || total[2 * t + 1] == 0.0) continue;
    const double rho = total[2 * t] / total[2 * t + 1];
    double rho0 = 0.0;
    if (!material.reference_density(t, rho0)) {
      utils::logmesg(
          lmp, "Pair style sdpd/ve: type {} mean mass density m d = {:.6g} (eos ideal)\n", t, rho);
      continue;
    }
    utils::logmesg(lmp,
                   "Pair style sdpd/ve: type {} mean mass density m d = {:.6g} (eos tait rho0 "
                   "{:.6g})\n",
                   t, rho, rho0);
    if (std::fabs(rho / rho0 - 1.0) > 0.1)
      lmp->error->warning(FLERR,
                          "Pair style sdpd/ve: type {} has mean mass density m d = {:.6g} (mass {} "
                          "times the mean number density), {:.3g} times the reference density "
                          "rho0 = {} of its eos tait: check the mass command",
                          t, rho, atom->mass[t], rho / rho0, rho0);
  }
}

void SDPDVE::check_per_atom_masses(LAMMPS *lmp)
{
  Atom *atom = lmp->atom;
  if (!atom->rmass_flag) return;
  tagint local = 0, first = 0;    // the smallest ID of an atom whose mass is not its type's
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->rmass[i] != atom->mass[atom->type[i]] && (local == 0 || atom->tag[i] < local))
      local = atom->tag[i];
  if (local == 0) local = MAXTAGINT;
  MPI_Allreduce(&local, &first, 1, MPI_LMP_TAGINT, MPI_MIN, lmp->world);
  if (first != MAXTAGINT)
    lmp->error->all(FLERR,
                    "Pair style sdpd/ve: atom {} has a per-atom mass (fix property/atom rmass) "
                    "other than the mass of its type: sdpd/ve and fix sdpd/ve use the per-type "
                    "mass of the mass command",
                    first);
}
