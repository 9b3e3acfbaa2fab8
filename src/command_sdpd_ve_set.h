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

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(sdpd/ve/set,SDPDVESet);
// clang-format on
#else

#ifndef LMP_COMMAND_SDPD_VE_SET_H
#define LMP_COMMAND_SDPD_VE_SET_H

#include "command.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// sdpd/ve/set group-ID keyword values ...: sets internal energy and conformation tensor of a
// group (LAMMPS' own `set` cannot reach the fields of atom style sdpd/ve).
class SDPDVESet : public Command {
 public:
  SDPDVESet(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  // one value per atom: a constant or an atom-style variable v_name evaluated on the group
  std::vector<double> per_atom_values(const std::string &keyword, const char *arg, int igroup);
};

}    // namespace LAMMPS_NS

#endif
#endif
