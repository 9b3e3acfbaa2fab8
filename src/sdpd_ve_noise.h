/* -*- c++ -*- ----------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

// Counter-based random numbers for the thermal noise (model.md section 5).
//
// Every number is a pure function of (seed, stream, timestep, id1, id2, index): Random123's
// Philox4x64-10 is applied to the counter (timestep, id1, id2, block) under the key (seed, stream).
// A pair draws with id1 = min(tag_i, tag_j), id2 = max(tag_i, tag_j); a particle with
// id1 = tag, id2 = 0. Consequences: the pair i-j gets the same numbers on every rank that
// computes it (momentum is conserved with newton off), and a trajectory does not depend on the
// number of ranks, the neighbour order, atom sorting, or where a run was split by a restart.
// Streams keep the different noises of one pair or particle independent.

#ifndef SDPD_VE_NOISE_H
#define SDPD_VE_NOISE_H

#include <Random123/boxmuller.hpp>
#include <Random123/philox.h>
#include <Random123/uniform.hpp>

#include <cmath>
#include <cstdint>

namespace SDPDVE {

enum class NoiseStream : std::uint64_t {
  PAIR_MOMENTUM = 1,    // dW_ij of the momentum noise, then dV_ij of the heat noise
  CONFORMATION = 3      // per-particle conformation noise
};

class CounterRandom {
 public:
  CounterRandom(std::uint64_t seed, NoiseStream stream, std::uint64_t timestep, std::uint64_t id1,
                std::uint64_t id2) :
      key_{{seed, static_cast<std::uint64_t>(stream)}}, ctr_{{timestep, id1, id2, 0}}, left_(0),
      uniform_buffered_(false)
  {
  }

  // a pair's generator: symmetric in the two tags
  static CounterRandom pair(std::uint64_t seed, NoiseStream stream, std::uint64_t timestep,
                            std::uint64_t tag_i, std::uint64_t tag_j)
  {
    return CounterRandom(seed, stream, timestep, tag_i < tag_j ? tag_i : tag_j,
                         tag_i < tag_j ? tag_j : tag_i);
  }

  // standard normal; four per Philox block (two Box-Muller pairs)
  double gaussian()
  {
    if (left_ == 0 || uniform_buffered_) refill();
    return buffer_[--left_];
  }

  // uniform in (0, 1]; one fresh block per call (rare: gamma rejection only)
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
    if (left_ == 0 || !uniform_buffered_) refill_uniform();
    return buffer_[--left_];
  }

  // Gamma(shape, 1) by Marsaglia and Tsang (2000); shape < 1 through Gamma(shape + 1) U^(1/shape).
  // The rejection loop only advances the block counter, so the result stays a pure function of
  // the key and counter.
  double gamma(double shape)
  {
    if (shape < 1.0) return gamma(shape + 1.0) * std::pow(uniform(), 1.0 / shape);
    const double d = shape - 1.0 / 3.0, c = 1.0 / std::sqrt(9.0 * d);
    for (;;) {
      const double x = gaussian();
      const double t = 1.0 + c * x;
      if (t <= 0.0) continue;
      const double v = t * t * t;
      const double u = uniform();
      if (std::log(u) < 0.5 * x * x + d - d * v + d * std::log(v)) return d * v;
    }
  }

  // chi-squared with k (> 0, not necessarily integer) degrees of freedom
  double chi_squared(double k) { return 2.0 * gamma(0.5 * k); }

 private:
  r123::Philox4x64::key_type key_;
  r123::Philox4x64::ctr_type ctr_;
  double buffer_[8];
  int left_;
  bool uniform_buffered_;    // which kind the buffer holds: a switch of kind draws a fresh block

  r123::Philox4x64::ctr_type next_block()
  {
    const r123::Philox4x64::ctr_type r = r123::Philox4x64()(ctr_, key_);
    ctr_[3] += 1;
    return r;
  }
  void refill_uniform()
  {
    constexpr double scale = 1.7320508075688772935 * 0x1.0p-31;    // 2 sqrt(3) / 2^32
    const r123::Philox4x64::ctr_type r = next_block();
    for (int k = 0; k < 4; ++k) {
      buffer_[2 * k] = ((r[k] >> 32) + 0.5) * scale - 1.7320508075688772935;
      buffer_[2 * k + 1] = ((r[k] & 0xffffffffu) + 0.5) * scale - 1.7320508075688772935;
    }
    left_ = 8;
    uniform_buffered_ = true;
  }
  void refill()
  {
    const r123::Philox4x64::ctr_type r = next_block();
    const r123::double2 a = r123::boxmuller(r[0], r[1]);
    const r123::double2 b = r123::boxmuller(r[2], r[3]);
    buffer_[0] = a.x;
    buffer_[1] = a.y;
    buffer_[2] = b.x;
    buffer_[3] = b.y;
    left_ = 4;
    uniform_buffered_ = false;
  }
};

}    // namespace SDPDVE

#endif
