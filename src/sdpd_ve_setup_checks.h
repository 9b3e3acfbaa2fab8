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

// The checks pair_style sdpd/ve makes of a run's set-up (PairSDPDVE::setup): what would make it
// run silently wrong is an error or a warning naming what to change.

#ifndef LMP_SDPD_VE_SETUP_CHECKS_H
#define LMP_SDPD_VE_SETUP_CHECKS_H

namespace LAMMPS_NS {
class LAMMPS;
class SDPDVEMaterial;
}    // namespace LAMMPS_NS

namespace SDPDVE {

// with noise: no pair may interact through two periodic images (the noise is keyed on the IDs)
void check_noise_images(LAMMPS_NS::LAMMPS *lmp, double cutoff);
// no atom ID used twice; with noise, IDs below 2^32 (the counter's width)
void check_unique_ids(LAMMPS_NS::LAMMPS *lmp, bool noise);
// atoms of polymer types outside every fix sdpd/ve group keep their conformation: warning
void check_conformation_integrated(LAMMPS_NS::LAMMPS *lmp, const LAMMPS_NS::SDPDVEMaterial &m);
// Lees-Edwards with bodies needs fix rigid/small/le and fix deform on group all; solid atoms
// integrated one by one (fix nve ...) do not move as a body: warning
void check_integrators(LAMMPS_NS::LAMMPS *lmp, const LAMMPS_NS::SDPDVEMaterial &m, bool any_solid);
// the density rho = m d and fix sdpd/ve take the per-type mass: per-atom masses (fix
// property/atom rmass) that differ from it are refused, naming an atom
void check_per_atom_masses(LAMMPS_NS::LAMMPS *lmp);
// after the first densities of a run: each fluid type's mean mass density m d against the
// reference density of its equation of state (a wrong mass); logged for every fluid type
void check_mass_density(LAMMPS_NS::LAMMPS *lmp, const LAMMPS_NS::SDPDVEMaterial &m,
                        const double *density);

}    // namespace SDPDVE

#endif
