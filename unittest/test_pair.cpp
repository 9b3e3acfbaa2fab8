// [unit] The physics of one pair (sdpd_ve_pair.h) and its virial (sdpd_ve_virial.h), called
// directly: the friction and reversible force against their formulas (Howto_sdpd_ve §4), the
// antisymmetry that conserves momentum, the viscous heating that balances the friction's work,
// and the virial map's split into its a- and b-parts (Howto_sdpd_ve §12); the expansion of the
// in-range bits of a neighbour list (sdpd_ve_in_range.h).
#include "sdpd_ve_in_range.h"
#include "sdpd_ve_pair.h"
#include "sdpd_ve_scatter.h"
#include "sdpd_ve_virial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

using namespace SDPDVE;

namespace {

// a reproducible sequence for test inputs (Knuth's MMIX linear congruential generator, top 53 bits)
struct TestSequence {
  std::uint64_t state;
  std::uint64_t next()
  {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 11;
  }
  double uniform() { return (double) next() * 0x1.0p-53 - 0.5; }    // on [-1/2, 1/2)
};

// a pair at r = (0.3, -0.2, 0.1), with a kernel slope, densities and a full stress
PairInput sample_pair()
{
  PairInput p{};
  p.dx = 0.3;
  p.dy = -0.2;
  p.dz = 0.1;
  p.r = std::sqrt(p.dx * p.dx + p.dy * p.dy + p.dz * p.dz);
  p.minus_dw = 1.7;
  p.didj = 0.9 * 1.1;
  const double s[6] = {0.8, 1.1, 0.9, 0.2, -0.1, 0.05};
  for (int c = 0; c < 6; c++) p.s[c] = s[c];
  const Friction fr = friction_coefficients(3, 0.7, 0.2);
  p.a = fr.a;
  p.b = fr.b;
  const Friction amp = noise_amplitudes(3, fr);
  p.amp_a = amp.a;
  p.amp_b = amp.b;
  p.inv_dt = 100.0;
  const double xi[7] = {0.3, -1.2, 0.5, 0.9, -0.4, 1.1, 0.7};
  for (int c = 0; c < 7; c++) p.xi[c] = xi[c];
  p.kT = 0.01;
  p.ti = 0.011;
  p.tj = 0.009;
  p.cvi = 50.0;
  p.cvj = 60.0;
  p.conductivity = 0.05;
  p.sign = 1.0;
  return p;
}
constexpr double V[3] = {0.05, 0.02, -0.03};    // v_i - v_j

}    // namespace

TEST(PairInteraction, ForceIsTheFormula)
{
  const PairInput p = sample_pair();
  const PairOutput o = pair_interaction<3, false, false, false>(p, V[0], V[1], V[2]);
  const double r[3] = {p.dx, p.dy, p.dz}, e[3] = {p.dx / p.r, p.dy / p.r, p.dz / p.r};
  const double fij = p.minus_dw / p.r;    // F_ij
  const double omega[3] = {fij * r[0], fij * r[1], fij * r[2]};
  const double s[3][3] = {
      {p.s[0], p.s[3], p.s[4]}, {p.s[3], p.s[1], p.s[5]}, {p.s[4], p.s[5], p.s[2]}};
  const double ev = e[0] * V[0] + e[1] * V[1] + e[2] * V[2];
  for (int m = 0; m < 3; m++) {
    const double rev = s[m][0] * omega[0] + s[m][1] * omega[1] + s[m][2] * omega[2];
    const double fric = -(fij / p.didj) * (p.a * V[m] + p.b * e[m] * ev);
    EXPECT_NEAR(o.f_rev[m], rev, 1e-14);
    EXPECT_NEAR(o.f[m], rev + fric, 1e-14);
    for (int n = 0; n < 3; n++) EXPECT_NEAR(o.vw[3 * m + n], V[m] * omega[n], 1e-15);
  }
  // the isotropic path reads s[0] alone
  PairInput iso = p;
  iso.s[1] = iso.s[2] = iso.s[0];
  iso.s[3] = iso.s[4] = iso.s[5] = 0.0;
  const PairOutput full = pair_interaction<3, false, false, false>(iso, V[0], V[1], V[2]);
  const PairOutput one = pair_interaction<3, true, false, false>(iso, V[0], V[1], V[2]);
  for (int m = 0; m < 3; m++) EXPECT_NEAR(one.f[m], full.f[m], 1e-15);
}

TEST(PairInteraction, AntisymmetricWithNoiseAndHeat)
{
  // j-i: r and v reversed, T_i and T_j (and C_v) swapped, the heat-noise sign reversed, the
  // same numbers: the force reverses exactly (momentum), dE_i and dE_j swap (energy)
  const PairInput p = sample_pair();
  PairInput q = p;
  q.dx = -p.dx;
  q.dy = -p.dy;
  q.dz = -p.dz;
  std::swap(q.ti, q.tj);
  std::swap(q.cvi, q.cvj);
  q.sign = -p.sign;
  const PairOutput ij = pair_interaction<3, false, true, true>(p, V[0], V[1], V[2]);
  const PairOutput ji = pair_interaction<3, false, true, true>(q, -V[0], -V[1], -V[2]);
  for (int m = 0; m < 3; m++) {
    EXPECT_DOUBLE_EQ(ij.f[m], -ji.f[m]);
    EXPECT_DOUBLE_EQ(ij.f_rev[m], -ji.f_rev[m]);
  }
  EXPECT_NEAR(ij.de_i, ji.de_j, 1e-15);
  EXPECT_NEAR(ij.de_j, ji.de_i, 1e-15);
  for (int c = 0; c < 9; c++) EXPECT_DOUBLE_EQ(ij.vw[c], ji.vw[c]);
}

TEST(PairInteraction, ViscousHeatingIsTheFrictionWork)
{
  // without noise and at equal temperatures (no conduction): dE_i + dE_j = -f_d . v_ij, the
  // kinetic energy the friction removes (Howto_sdpd_ve §4); each gets half
  PairInput p = sample_pair();
  p.tj = p.ti;
  const PairOutput o = pair_interaction<3, false, false, true>(p, V[0], V[1], V[2]);
  double work = 0.0;
  for (int m = 0; m < 3; m++) work -= (o.f[m] - o.f_rev[m]) * V[m];
  EXPECT_GT(work, 0.0);
  EXPECT_NEAR(o.de_i + o.de_j, work, 1e-15);
  EXPECT_NEAR(o.de_i, o.de_j, 1e-15);
  EXPECT_NEAR(o.ds_i, o.de_i / p.ti, 1e-15);
}

TEST(PairInteraction, CentralFrictionLeavesRigidRotationAlone)
{
  // friction central: b e (e . v_ij) only; a rigid rotation v_ij = Omega x r_ij is perpendicular
  // to e_ij, so the pair exerts no friction (angular momentum, Howto_sdpd_ve §14), while the
  // paper's a v_ij does
  PairInput p = sample_pair();
  for (double &c : p.s) c = 0.0;
  const Friction central = central_friction_coefficients(3, 0.7);
  EXPECT_EQ(central.a, 0.0);
  EXPECT_NEAR(central.b, 10.0 * 0.7, 1e-15);
  const double omega[3] = {0.3, -0.5, 0.8};
  const double v[3] = {omega[1] * p.dz - omega[2] * p.dy, omega[2] * p.dx - omega[0] * p.dz,
                       omega[0] * p.dy - omega[1] * p.dx};
  p.a = central.a;
  p.b = central.b;
  const PairOutput o = pair_interaction<3, false, false, false>(p, v[0], v[1], v[2]);
  for (int m = 0; m < 3; m++) EXPECT_NEAR(o.f[m], 0.0, 1e-15);
  const Friction full = friction_coefficients(3, 0.7, 0.0);
  p.a = full.a;
  p.b = full.b;
  const PairOutput f = pair_interaction<3, false, false, false>(p, v[0], v[1], v[2]);
  EXPECT_GT(std::fabs(f.f[0]) + std::fabs(f.f[1]) + std::fabs(f.f[2]), 1e-3);
  // its noise is the trace part alone, of the FDT amplitude for b
  const Friction amp = noise_amplitudes(3, central);
  EXPECT_EQ(amp.a, 0.0);
  EXPECT_NEAR(amp.b * amp.b, 4.0 * 1.5 * central.b, 1e-12);
}

TEST(PairVirial, FrictionTallyIsItsTwoParts)
{
  // for the friction, the dissipative map equals [r f_a + f_a r - (r.f_a) 1] + r f_b, pair by
  // pair (Howto_sdpd_ve §12); the reversible part is sym(r f_rev)
  const PairInput p = sample_pair();
  const double r[3] = {p.dx, p.dy, p.dz}, e[3] = {p.dx / p.r, p.dy / p.r, p.dz / p.r};
  const double c = p.minus_dw / p.r / p.didj, ev = e[0] * V[0] + e[1] * V[1] + e[2] * V[2];
  double fa[3], fb[3], fd[3];
  const double frev[3] = {0.4, -0.3, 0.2};
  for (int m = 0; m < 3; m++) {
    fa[m] = -c * p.a * V[m];
    fb[m] = -c * p.b * e[m] * ev;
    fd[m] = fa[m] + fb[m];
  }
  const double w = dissipative_virial_weight({p.a, p.b});
  const SymmetricMatrix v = pair_virial(3, r, frev, fd, w);
  const double got[6] = {v.xx, v.yy, v.zz, v.xy, v.xz, v.yz};
  const int row[6] = {0, 1, 2, 0, 0, 1}, col[6] = {0, 1, 2, 1, 2, 2};
  const double rfa = r[0] * fa[0] + r[1] * fa[1] + r[2] * fa[2];
  for (int k = 0; k < 6; k++) {
    const int m = row[k], n = col[k];
    const double expected = 0.5 * (r[m] * frev[n] + r[n] * frev[m]) + r[m] * fa[n] + fa[m] * r[n] -
        (m == n ? rfa : 0.0) + r[m] * fb[n];
    EXPECT_NEAR(got[k], expected, 1e-15) << "component " << k;
  }
  // a central b-force is symmetric: r fb = fb r
  EXPECT_NEAR(r[0] * fb[1], r[1] * fb[0], 1e-16);
}

// The in-range bits of a neighbour list expand to the listed entries whose bits are set, in list
// order and with the special-bond bits masked off: every path (AVX-512F compress, the AVX2
// permutation, where the CPU has them; the loop over set bits) against a direct selection, for
// lengths around the word and 16-entry boundaries and random bit patterns.
TEST(InRange, ExpandsTheSetBitsInListOrder)
{
  const int mask = 0x1FFFFFFF;    // LAMMPS' NEIGHMASK
  TestSequence sequence{12345};
  for (const int n : {0, 1, 15, 16, 17, 63, 64, 65, 73, 128, 200}) {
    std::vector<int> list(n);
    for (int k = 0; k < n; k++)
      list[k] = (int) (sequence.next() % 100000) | ((int) (sequence.next() & 3) << 30);
    std::vector<std::uint64_t> bits(in_range_words(n), 0);
    std::vector<int> expected;
    for (int k = 0; k < n; k++)
      if (sequence.next() % 4 != 0) {
        bits[k / 64] |= std::uint64_t(1) << (k % 64);
        expected.push_back(list[k] & mask);
      }
    for (const bool simd : {true, false}) {
      std::vector<int> out(n + IN_RANGE_SLACK, -1);
      const int count = expand_in_range(list.data(), n, bits.data(), mask, out.data(), simd);
      ASSERT_EQ(count, (int) expected.size()) << "n " << n << " simd " << simd;
      out.resize(count);
      EXPECT_EQ(out, expected) << "n " << n << " simd " << simd;
    }
#ifdef SDPD_VE_X86_INTRINSICS
    if (__builtin_cpu_supports("avx2")) {    // the AVX2 path also where AVX-512F is preferred
      std::vector<int> out(n + IN_RANGE_SLACK, -1);
      const int count = expand_in_range_avx2(list.data(), n, bits.data(), mask, out.data());
      ASSERT_EQ(count, (int) expected.size()) << "n " << n << " avx2";
      out.resize(count);
      EXPECT_EQ(out, expected) << "n " << n << " avx2";
    }
#endif
  }
}

// The in-range word of up to 64 entries with one cutoff: bit k set where 0 < r^2 < cutoff^2,
// with and without AVX2, against the direct test, for lengths around the groups of four and
// entries at exactly 0 and exactly the cutoff (both out)
TEST(InRange, WordOfOneCutoff)
{
  TestSequence sequence{99};
  const double cutsq = 9.0;
  for (const int n : {0, 1, 3, 4, 5, 31, 63, 64}) {
    std::vector<double> rsq(n);
    for (int k = 0; k < n; k++) rsq[k] = (double) (sequence.next() % 1200) * 0.01;    // 0 .. 12
    if (n > 2) rsq[1] = 0.0, rsq[2] = cutsq;
    std::uint64_t expected = 0;
    for (int k = 0; k < n; k++)
      if (rsq[k] > 0.0 && rsq[k] < cutsq) expected |= std::uint64_t(1) << k;
    for (const bool simd : {true, false})
      EXPECT_EQ(in_range_word(rsq.data(), n, cutsq, simd), expected) << "n " << n << " " << simd;
  }
}

// The 3D scatter of a chunk's force and velocity-gradient columns to the neighbours: f_j -= the
// three force columns, kappa_j += the nine kappa columns, neighbours at or above nlimit skipped;
// both paths (AVX2 four neighbours at a time, one at a time) against the direct sums, bit for
// bit, for lengths around the groups of four and neighbours that are consecutive atoms (their
// values adjoin in memory).
TEST(Scatter, ForceAndVelocityGradientReachEachNeighbourOnce)
{
  const int stride = 128, atoms = 40, nlimit = 30;
  TestSequence sequence{777};
  std::vector<double> columns(12 * stride);
  for (double &c : columns) c = sequence.uniform();
  for (const int n : {0, 1, 3, 4, 5, 8, 13, 36}) {
    std::vector<int> jc(n);
    for (int k = 0; k < n; k++) jc[k] = (k < 20) ? k + 2 : atoms - 1 - (k - 20);    // 2, 3, ...
    std::vector<double> f0(3 * atoms), kappa0(9 * atoms);
    for (double &v : f0) v = sequence.uniform();
    for (double &v : kappa0) v = sequence.uniform();
    std::vector<double> f_expected = f0, kappa_expected = kappa0;
    for (int k = 0; k < n; k++) {
      if (jc[k] >= nlimit) continue;
      for (int c = 0; c < 3; c++) f_expected[3 * jc[k] + c] -= columns[c * stride + k];
      for (int c = 0; c < 9; c++) kappa_expected[9 * jc[k] + c] += columns[(3 + c) * stride + k];
    }
    for (const bool simd : {true, false}) {
      std::vector<double> f = f0, kappa = kappa0;
      scatter_force_kappa(jc.data(), n, nlimit, columns.data(), stride, f.data(), kappa.data(),
                          simd);
      EXPECT_EQ(f, f_expected) << "n " << n << " simd " << simd;
      EXPECT_EQ(kappa, kappa_expected) << "n " << n << " simd " << simd;
    }
  }
}
