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

// SDPD_VE_CLONES before a function that holds vectorised loops (the pair rows, the conformation
// lanes): with GCC >= 12 on x86-64 ELF an AVX-512 (x86-64-v4) and an AVX2/FMA (x86-64-v3) clone
// are built beside the baseline one and chosen at load time by the CPU, so no -march is needed
// and the binary runs anywhere. The clones round differently (FMA, row sums over four or eight
// lanes), so results are reproducible on one kind of CPU, not across kinds.
// -DSDPD_VE_NO_CLONES turns it off.

#ifndef SDPD_VE_SIMD_H
#define SDPD_VE_SIMD_H

#if defined(__x86_64__) && defined(__ELF__) && defined(__GNUC__) && !defined(__clang__) && \
    (__GNUC__ >= 12) && !defined(SDPD_VE_NO_CLONES)
#define SDPD_VE_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SDPD_VE_CLONES
#endif

// SDPD_VE_X86_INTRINSICS where GCC-style x86 intrinsics are available: the hand-vectorised paths
// (sdpd_ve_in_range.h, sdpd_ve_noise_simd.h, sdpd_ve_scatter.h) are compiled for AVX2 or
// AVX-512F by target attributes and chosen at run time by the CPU, with scalar paths beside them
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define SDPD_VE_X86_INTRINSICS 1
#endif

#endif
