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

// The value of one keyword of an input command, checked so that a bad value names the command
// and the keyword: LAMMPS' utils::numeric, inumeric and logical say only "Expected floating
// point parameter instead of 'x'". After the syntax check the utils functions convert (they
// also refuse inf, nan and out-of-range numbers, with their own message).

#ifndef SDPD_VE_KEYWORDS_H
#define SDPD_VE_KEYWORDS_H

#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <initializer_list>
#include <string>

namespace SDPDVE {

// Called as keyword_number(FLERR, lmp, ...): the error names the caller's file and line.
// command: as it starts the message ("Pair style sdpd/ve"); what: the keyword or the value's name
inline double keyword_number(const std::string &file, int line, LAMMPS_NS::LAMMPS *lmp,
                             const std::string &command, const std::string &what,
                             const std::string &text)
{
  if (!LAMMPS_NS::utils::is_double(text))
    lmp->error->all(file, line, "{}: {} must be a number (got '{}')", command, what, text);
  return LAMMPS_NS::utils::numeric(file.c_str(), line, text, false, lmp);
}

inline int keyword_integer(const std::string &file, int line, LAMMPS_NS::LAMMPS *lmp,
                           const std::string &command, const std::string &what,
                           const std::string &text)
{
  if (!LAMMPS_NS::utils::is_integer(text))
    lmp->error->all(file, line, "{}: {} must be an integer (got '{}')", command, what, text);
  return LAMMPS_NS::utils::inumeric(file.c_str(), line, text, false, lmp);
}

// the words utils::logical takes
inline bool keyword_yes_no(const std::string &file, int line, LAMMPS_NS::LAMMPS *lmp,
                           const std::string &command, const std::string &what,
                           const std::string &text)
{
  if (text == "yes" || text == "on" || text == "true" || text == "1") return true;
  if (text == "no" || text == "off" || text == "false" || text == "0") return false;
  lmp->error->all(file, line, "{}: {} must be yes or no (got '{}')", command, what, text);
  return false;
}

// the index of text among the allowed words ("kernel must be quintic or wendland (got x)")
inline int keyword_choice(const std::string &file, int line, LAMMPS_NS::LAMMPS *lmp,
                          const std::string &command, const std::string &what,
                          const std::string &text, std::initializer_list<const char *> allowed)
{
  int k = 0;
  std::string words;
  for (const char *word : allowed) {
    if (text == word) return k;
    words += (k == 0 ? "" : (k + 1 == (int) allowed.size() ? " or " : ", ")) + std::string(word);
    k++;
  }
  lmp->error->all(file, line, "{}: {} must be {} (got {})", command, what, words, text);
  return -1;
}

}    // namespace SDPDVE

#endif
