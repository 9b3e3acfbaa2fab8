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

// The paper the package implements, for LAMMPS' log.cite (Citeme keeps one copy per text)

#ifndef SDPD_VE_CITATION_H
#define SDPD_VE_CITATION_H

namespace SDPDVE {

static const char citation[] =
    "pair_style sdpd/ve, fix sdpd/ve, atom_style sdpd/ve (SDPD-VE package):\n\n"
    "@article{VazquezQuesada2009,\n"
    " author = {V{\\'a}zquez-Quesada, Adolfo and Ellero, Marco and Espa{\\~n}ol, Pep},\n"
    " title = {Smoothed particle hydrodynamic model for viscoelastic fluids with thermal "
    "fluctuations},\n"
    " journal = {Physical Review E},\n"
    " volume = {79},\n"
    " number = {5},\n"
    " pages = {056707},\n"
    " year = {2009},\n"
    " doi = {10.1103/PhysRevE.79.056707}\n"
    "}\n\n";

}    // namespace SDPDVE

#endif
