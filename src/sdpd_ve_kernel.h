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

// Smoothing kernels W(r) and F(r) = -W'(r)/r (Howto_sdpd_ve §1), normalised in 1D, 2D and 3D.
// Header-only: the pair style and the unit tests call these directly.

#ifndef SDPD_VE_KERNEL_H
#define SDPD_VE_KERNEL_H

#include <cmath>

namespace SDPDVE {

enum class KernelType { QUINTIC, WENDLAND_C2 };

// Support radius in units of h.
inline double kernel_support(KernelType type)
{
  return type == KernelType::QUINTIC ? 3.0 : 2.0;
}

// The kernels' shapes in s = r/h, without their normalisation w0:
//   W(r) = w0 shape(s),   -W'(r) = (w0/h) minus_slope(s).
// Branch-free (the pieces of the spline are ramps), so that the pair loops, which read w0 and
// 1/h per pair, vectorise over neighbours; zero beyond the support.
namespace kernel_detail {
  // max(x, 0) without a branch (exact: x + |x| is 2x or 0): a piece beyond its support adds
  // exactly 0, and the distances of a neighbour list would mispredict a branch
  inline double ramp(double x)
  {
    return 0.5 * (x + std::fabs(x));
  }
  inline double pow4(double x)
  {
    return (x * x) * (x * x);
  }
  inline double pow5(double x)
  {
    return pow4(x) * x;
  }
}    // namespace kernel_detail

template <KernelType K> inline double kernel_shape(double s)
{
  using namespace kernel_detail;
  if constexpr (K == KernelType::QUINTIC)    // Eq. (13)
    return pow5(ramp(3.0 - s)) - 6.0 * pow5(ramp(2.0 - s)) + 15.0 * pow5(ramp(1.0 - s));
  else    // Wendland C2 on support 2h: (1 - s/2)^4 (1 + 2s)
    return pow4(ramp(1.0 - 0.5 * s)) * (1.0 + 2.0 * s);
}

template <KernelType K> inline double kernel_minus_slope(double s)
{
  using namespace kernel_detail;
  if constexpr (K == KernelType::QUINTIC)    // 5 [(3-s)^4 - 6(2-s)^4 + 15(1-s)^4]
    return 5.0 * (pow4(ramp(3.0 - s)) - 6.0 * pow4(ramp(2.0 - s)) + 15.0 * pow4(ramp(1.0 - s)));
  else {    // Wendland C2: 5 s (1 - s/2)^3
    const double t = ramp(1.0 - 0.5 * s);
    return 5.0 * s * t * t * t;
  }
}

class Kernel {
 public:
  Kernel() = default;
  Kernel(KernelType kind_in, int dimension, double h_in) : kind(kind_in), h(h_in), inv_h(1.0 / h_in)
  {
    constexpr double pi = 3.14159265358979323846;
    if (kind == KernelType::QUINTIC) {
      // Eq. (13) with the normalisation of Howto_sdpd_ve §1 (checked by quadrature in tests):
      // 1D 1/(120 h), 2D 7/(478 pi h^2), 3D 1/(120 pi h^3)
      if (dimension == 1)
        w0 = 1.0 / (120.0 * h);
      else if (dimension == 2)
        w0 = 7.0 / (478.0 * pi * h * h);
      else
        w0 = 1.0 / (120.0 * pi * h * h * h);
    } else {
      // Wendland C2 on support 2h, W = w0 (1 - q/2)^4 (1 + 2q), q = r/h (the 2D/3D form; in 1D
      // the same polynomial is normalised but is not positive definite, which SDPD does not need)
      if (dimension == 1)
        w0 = 3.0 / (4.0 * h);
      else if (dimension == 2)
        w0 = 7.0 / (4.0 * pi * h * h);
      else
        w0 = 21.0 / (16.0 * pi * h * h * h);
    }
  }

  double cutoff() const { return kernel_support(kind) * h; }

  // W(r); zero beyond the support
  double value(double r) const
  {
    const double s = r * inv_h;
    return w0 *
        (kind == KernelType::QUINTIC ? kernel_shape<KernelType::QUINTIC>(s)
                                     : kernel_shape<KernelType::WENDLAND_C2>(s));
  }

  // F(r) = -W'(r)/r >= 0, finite at r = 0 for both kernels
  double gradient_factor(double r) const
  {
    const double s = r * inv_h;
    if (kind == KernelType::QUINTIC) {
      // the bracket of -W' (minus_derivative) vanishes at s = 0 with slope 24, so
      // F(0) = 120 w0 / h^2; below s = 1e-8 that limit replaces 0/0.
      if (s >= 3.0) return 0.0;
      if (s < 1.0e-8) return 120.0 * w0 * inv_h * inv_h;
      return minus_derivative(r) / r;
    }
    // Wendland C2: -W'(r) = w0 (5/h) s (1 - s/2)^3, so F = 5 w0 (1 - s/2)^3 / h^2
    if (s >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * s;
    return 5.0 * w0 * inv_h * inv_h * t * t * t;
  }

  // -W'(r) >= 0, zero beyond the support: F(r) r without the division
  double minus_derivative(double r) const
  {
    const double s = r * inv_h;
    return w0 * inv_h *
        (kind == KernelType::QUINTIC ? kernel_minus_slope<KernelType::QUINTIC>(s)
                                     : kernel_minus_slope<KernelType::WENDLAND_C2>(s));
  }

  // the shape, h, 1/h and the normalisation w0 (W = w0 shape(r/h)), which the pair loops read
  KernelType kind = KernelType::QUINTIC;
  double h = 1.0, inv_h = 1.0, w0 = 0.0;
};

}    // namespace SDPDVE

#endif
