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

// The pair style sdpd/ve of a run, for the styles that read its parameters (fix sdpd/ve, the
// computes): the pair style itself or its one sub-style of pair_style hybrid or hybrid/overlay
// (Force::pair_match); nullptr if there is none.

#ifndef SDPD_VE_FIND_PAIR_H
#define SDPD_VE_FIND_PAIR_H

#include "force.h"
#include "lammps.h"
#include "pair_sdpd_ve.h"

namespace LAMMPS_NS {

inline PairSDPDVE *find_pair_sdpd_ve(LAMMPS *lmp)
{
  return dynamic_cast<PairSDPDVE *>(lmp->force->pair_match("^sdpd/ve", 0));
}

}    // namespace LAMMPS_NS

#endif
