/* -*- c++ -*- ----------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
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
