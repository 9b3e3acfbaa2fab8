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

// Counter-based random numbers for the thermal noise (Howto_sdpd_ve §5.4).
//
// Every number is a pure function of (seed, stream, timestep, id1, id2, index): Random123's
// Philox4x64-10 is applied to the counter (timestep, id1, id2, block) under the key (seed, stream).
// A pair draws with id1 = min(tag_i, tag_j), id2 = max(tag_i, tag_j); a particle with
// id1 = tag, id2 = 0. Consequences: the pair i-j gets the same numbers on every rank that
// computes it (momentum is conserved with newton off), and a trajectory does not depend on the
// number of ranks, the neighbour order, atom sorting, or where a run was split by a restart.
// Streams keep the different noises of one pair or particle independent.
//
// The pair momentum noise, drawn for every pair and step, takes Philox4x32-10 instead (the last
// part of this file): the same construction in 32-bit words, which SIMD units multiply eight at a
// time, so that a row of pairs draws its numbers in one vector sweep (the AVX2 / AVX-512 row
// functions and their dispatch, pair_uniform_rows, are in sdpd_ve_noise_simd.h).

#ifndef SDPD_VE_NOISE_H
#define SDPD_VE_NOISE_H

#include <Random123/philox.h>
#include <Random123/uniform.hpp>

#include <cmath>
#include <cstdint>

namespace SDPDVE {

enum class NoiseStream : std::uint64_t {
  PAIR_MOMENTUM = 1,    // dW_ij of the momentum noise, then dV_ij of the heat noise
  CONFORMATION = 3,     // per-particle conformation noise
  WALL = 4              // per-solid-atom noise of the mirrored wall velocity (sdpd_ve_wall.h)
};

// One attempt of Marsaglia and Tsang's (2000) rejection for Gamma(shape), shape >= 1 ("regular"): the
// proposal d v, d = shape - 1/3, v = (1 + x/(9 d)^(1/2))^3 from a normal x, accepted with a
// uniform u by the squeeze u < 1 - 0.0331 x^4 or else by the logarithmic test
struct GammaProposal {
  double d, v;
  bool regular, positive;    // shape >= 1; 1 + x/(9 d)^(1/2) > 0
};
inline GammaProposal gamma_proposal(double shape, double x)
{
  const bool regular = shape >= 1.0;
  const double d = regular ? shape - 1.0 / 3.0 : 1.0, c = 1.0 / std::sqrt(9.0 * d);
  const double t = 1.0 + c * x;
  return {d, t * t * t, regular, t > 0.0};
}
inline bool gamma_squeeze(double x, double u)
{
  const double x2 = x * x;
  return u < 1.0 - 0.0331 * x2 * x2;
}
inline bool gamma_log_test(const GammaProposal &g, double x, double u)
{
  return std::log(u) < 0.5 * (x * x) + g.d - g.d * g.v + g.d * std::log(g.v);
}

class CounterRandom {
 public:
  CounterRandom(std::uint64_t seed, NoiseStream stream, std::uint64_t timestep, std::uint64_t id1,
                std::uint64_t id2) :
      key{{seed, static_cast<std::uint64_t>(stream)}},
      counter{{timestep, id1, id2, 0}}, next(0), count(0), holds_uniforms(false)
  {
  }

  // a pair's generator: symmetric in the two tags
  static CounterRandom pair(std::uint64_t seed, NoiseStream stream, std::uint64_t timestep,
                            std::uint64_t tag_i, std::uint64_t tag_j)
  {
    return CounterRandom(seed, stream, timestep, tag_i < tag_j ? tag_i : tag_j,
                         tag_i < tag_j ? tag_j : tag_i);
  }

  // standard normal; on average pi per Philox block (polar method, refill below)
  double gaussian()
  {
    if (next == count || holds_uniforms) refill();
    return buffer[next++];
  }

  // uniform in (0, 1]; one fresh block per call (the gamma sampler takes one per attempt)
  double uniform()
  {
    const r123::Philox4x64::ctr_type r = next_block();
    return r123::u01<double>(r[0]);
  }

  // zero mean, unit variance, uniform on [-sqrt 3, sqrt 3] with 32-bit resolution; eight per
  // block, no transcendental functions. Its first three moments are those of a normal, which is
  // all a weak first-order scheme needs (Groot and Warren's choice for DPD); exactly symmetric
  // about 0.
  double uniform_unit()
  {
    if (next == count || !holds_uniforms) refill_uniform();
    return buffer[next++];
  }

  // Gamma(shape, 1) by Marsaglia and Tsang (2000); shape < 1 through Gamma(shape + 1) U^(1/shape).
  // The rejection loop only advances the block counter, so the result stays a pure function of
  // the key and counter.
  double gamma(double shape)
  {
    if (shape < 1.0) return gamma(shape + 1.0) * std::pow(uniform(), 1.0 / shape);
    for (;;) {
      const double x = gaussian();
      const GammaProposal g = gamma_proposal(shape, x);
      if (!g.positive) continue;
      const double u = uniform();
      // their squeeze (most accept there), else the logarithmic test
      if (gamma_squeeze(x, u) || gamma_log_test(g, x, u)) return g.d * g.v;
    }
  }

  // chi-squared with k (> 0, not necessarily integer) degrees of freedom
  double chi_squared(double k) { return 2.0 * gamma(0.5 * k); }

 private:
  r123::Philox4x64::key_type key;
  r123::Philox4x64::ctr_type counter;
  double buffer[8];
  int next, count;        // the next number of the buffer to hand out, and how many it holds
  bool holds_uniforms;    // which kind the buffer holds: a switch of kind draws a fresh block

  r123::Philox4x64::ctr_type next_block()
  {
    const r123::Philox4x64::ctr_type r = r123::Philox4x64()(counter, key);
    counter[3] += 1;
    return r;
  }
  // the eight 32-bit halves of a block as uniforms on [-sqrt 3, sqrt 3]
  static void unit_uniforms(const r123::Philox4x64::ctr_type &r, double *out)
  {
    constexpr double scale = 1.7320508075688772935 * 0x1.0p-31;    // 2 sqrt(3) / 2^32
    for (int k = 0; k < 4; ++k) {
      out[2 * k] = ((r[k] >> 32) + 0.5) * scale - 1.7320508075688772935;
      out[2 * k + 1] = ((r[k] & 0xffffffffu) + 0.5) * scale - 1.7320508075688772935;
    }
  }
  void refill_uniform()
  {
    unit_uniforms(next_block(), buffer);
    next = 0;
    count = 8;
    holds_uniforms = true;
  }
  // Marsaglia's polar method: each half of a block is a point (u, v) uniform in [-1, 1]^2, kept
  // if inside the unit disc (probability pi/4), and gives the two independent normals
  // (u, v) sqrt(-2 ln s / s), s = u^2 + v^2: one logarithm and no sine or cosine per pair (the
  // Box-Muller transform's sincos is the dearer half). A block gives 4, 2 or 0 normals; with 0
  // the next block is drawn.
  void refill()
  {
    count = 0;
    while (count == 0) {
      const r123::Philox4x64::ctr_type r = next_block();
      for (int k = 0; k < 2; ++k) {
        const double u = r123::uneg11<double>(r[2 * k]), v = r123::uneg11<double>(r[2 * k + 1]);
        const double s = u * u + v * v;
        if (s < 1.0) {    // s > 0: uneg11 is never 0
          const double scale = std::sqrt(-2.0 * std::log(s) / s);
          buffer[count++] = u * scale;
          buffer[count++] = v * scale;
        }
      }
    }
    next = 0;
    holds_uniforms = false;
  }
};

// ---- the pair momentum noise: Philox4x32-10 over rows of pairs ---------------------------------
//
// A pair (tag_lo = min(tag_i, tag_j), tag_hi = max) at timestep n draws eight uniforms of zero mean
// and unit variance on (-sqrt 3, sqrt 3) with 16-bit resolution: number 2 w + h is half h (0 the
// low, 1 the high 16 bits) of word w of Random123's Philox4x32-10 with counter
// (tag_lo, tag_hi, n mod 2^32, 2 (n div 2^32)) and key (seed, stream 1). One block per pair: the
// numbers' law is the uniform's to a variance of 1 - 2^-32, and sixteen bits are far finer than
// anything a sum of pair kicks resolves. IDs must be below 2^32 (the pair style checks).

// Philox4x32-10 of one counter, bit-identical to r123::Philox4x32 (test_noise checks)
struct PhiloxWords {
  std::uint32_t w[4];
};

inline PhiloxWords philox4x32_10(std::uint32_t c0, std::uint32_t c1, std::uint32_t c2,
                                 std::uint32_t c3, std::uint32_t k0, std::uint32_t k1)
{
  constexpr std::uint32_t M0 = 0xD2511F53u, M1 = 0xCD9E8D57u;    // Random123's multipliers
  constexpr std::uint32_t W0 = 0x9E3779B9u, W1 = 0xBB67AE85u;    // and Weyl key increments
  for (int round = 0; round < 10; ++round) {
    const std::uint64_t p0 = static_cast<std::uint64_t>(M0) * c0;
    const std::uint64_t p1 = static_cast<std::uint64_t>(M1) * c2;
    const std::uint32_t n0 = static_cast<std::uint32_t>(p1 >> 32) ^ c1 ^ k0;
    const std::uint32_t n2 = static_cast<std::uint32_t>(p0 >> 32) ^ c3 ^ k1;
    c1 = static_cast<std::uint32_t>(p1);
    c3 = static_cast<std::uint32_t>(p0);
    c0 = n0;
    c2 = n2;
    k0 += W0;
    k1 += W1;
  }
  return {{c0, c1, c2, c3}};
}

// a 16-bit half word as a uniform of zero mean and unit variance: (s + 1/2) 2 sqrt(3) / 2^16
// with s = h - 2^15; exactly symmetric about 0
inline double unit_uniform_of_half(std::uint32_t h)
{
  constexpr double scale = 1.7320508075688772935 * 0x1.0p-15;
  return (static_cast<double>(static_cast<std::int32_t>(h) - 32768) + 0.5) * scale;
}

// the eight numbers of one pair (scalar reference of pair_uniform_rows, sdpd_ve_noise_simd.h)
inline void pair_uniforms(std::uint32_t seed, std::uint64_t timestep, std::uint32_t tag_i,
                          std::uint32_t tag_j, double *out)
{
  const std::uint32_t lo = tag_i < tag_j ? tag_i : tag_j, hi = tag_i < tag_j ? tag_j : tag_i;
  const std::uint32_t step_lo = static_cast<std::uint32_t>(timestep);
  const std::uint32_t step_hi = static_cast<std::uint32_t>(timestep >> 32) << 1;
  const std::uint32_t stream = static_cast<std::uint32_t>(NoiseStream::PAIR_MOMENTUM);
  const PhiloxWords r = philox4x32_10(lo, hi, step_lo, step_hi, seed, stream);
  for (int w = 0; w < 4; ++w) {
    out[2 * w] = unit_uniform_of_half(r.w[w] & 0xFFFFu);
    out[2 * w + 1] = unit_uniform_of_half(r.w[w] >> 16);
  }
}

}    // namespace SDPDVE

#endif
