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

// Equations of state of the solvent (Howto_sdpd_ve §3, §7): the paper's isothermal ideal gas
// P = c_s^2 rho, and Tait's P = (rho0 c_s^2 / gamma) [(rho/rho0)^gamma - 1], which vanishes at
// the reference density (no background pressure). The thermal model scales the ideal gas by
// T_i / T0 (Howto_sdpd_ve §10); that is done where T_i is known.

#ifndef SDPD_VE_EOS_H
#define SDPD_VE_EOS_H

#include <cmath>

namespace SDPDVE {

enum class EOS { IDEAL, TAIT };

struct Solvent {
  EOS eos = EOS::IDEAL;
  double sound_speed = 0.0;    // c_s
  double rho0 = 1.0;           // Tait reference density
  double gamma = 7.0;          // Tait exponent
  bool set = false;

  double pressure(double rho) const
  {
    const double c2 = sound_speed * sound_speed;
    if (eos == EOS::IDEAL) return c2 * rho;
    return rho0 * c2 / gamma * (std::pow(rho / rho0, gamma) - 1.0);
  }
};

}    // namespace SDPDVE

#endif
