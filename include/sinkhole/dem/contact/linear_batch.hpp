#pragma once
// The linear law (LinearNormal x LinearTangential, no rolling: the thesis's and the peers'
// law) evaluated for a batch of grain-grain contacts at once, branch-free, so that the compiler
// turns the loop into SIMD code (OpenMP simd): the contact loop's fast path when no energy is
// tracked. The formulas are those of linear_normal.hpp and tangential_slider.hpp, in the same
// order of operations; every `if` there is a select here (tests/dem/test_linear_batch.cpp
// checks the two against each other on random contacts, sliding and sticking, fixed grains).
// Needs -fno-math-errno: with errno, sqrt is a branch and the loop does not vectorize.
//
// A batch lists contacts (pairs whose spheres overlap) by grain indices i, j and history slot
// q; the kernel reads positions, velocities, spins, radii and inverse masses through those
// indices and leaves the force on i, the torques on i and j and the updated history in
// structure-of-arrays rows, for the caller to add and store (a scatter would not vectorize).
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "law.hpp"

namespace sinkhole::dem {

/// Whether System evaluates this law with the batch kernel: the linear law, in a build for a
/// CPU with AVX-512 (e.g. -march=native on one). Measured (docs/dem.md): 1.38x the scalar loop
/// there; with SSE2 or AVX2 the gathers cost what the SIMD arithmetic saves (AVX2: 797 vs
/// 789 us a step), so those builds keep the scalar loop.
template <class Law>
inline constexpr bool batchable_law =
#if defined(__AVX512F__)
    std::is_same_v<Law, ContactLaw<Law::dim, LinearNormal, LinearTangential<Law::dim>, NoRolling<Law::dim>>>;
#else
    false;
#endif

template <int Dim>
struct ContactBatch {
  static constexpr std::uint32_t capacity = 64;
  static constexpr int spin_dim = Dim == 3 ? 3 : 1;
  std::uint32_t count = 0;
  std::uint32_t i[capacity], j[capacity], q[capacity];
  alignas(64) double force[Dim][capacity];       // on i (j gets minus this)
  alignas(64) double torque_i[spin_dim][capacity];
  alignas(64) double torque_j[spin_dim][capacity];
  alignas(64) double history[Dim][capacity];     // the updated tangential spring
};

namespace detail {
// A dashpot coefficient c = a m_eff + b sqrt(m_eff) (rate: a = gamma; restitution: b =
// 2 zeta sqrt(k); none: 0), so that the kernel has no switch on the damping mode.
struct DashpotTerms {
  double a = 0.0, b = 0.0;
  DashpotTerms(const ViscousDamping& d, double k) {
    if (d.mode() == ViscousDamping::Mode::rate) a = d.value();
    else if (d.mode() == ViscousDamping::Mode::restitution) b = 2.0 * d.zeta() * std::sqrt(k);
  }
};
}  // namespace detail

/// Evaluates the contacts of `batch`: x, v, w, r, inv_mass are the grains' arrays, hist the
/// pair histories, (period, half_period) the minimum-image shift (half_period infinite along
/// a non-periodic axis). With SqrtMass, the dashpots use sqrt(m_eff) (a restitution setting).
template <bool SqrtMass, int Dim, class History>
SINKHOLE_DEM_INLINE void evaluate_linear_batch(const ContactLaw<Dim, LinearNormal, LinearTangential<Dim>, NoRolling<Dim>>& law,
                                               ContactBatch<Dim>& batch, const Vec<Dim>* __restrict x,
                                               const Vec<Dim>* __restrict v, const Spin<Dim>* __restrict w,
                                               const double* __restrict r, const double* __restrict inv_mass,
                                               const History* __restrict hist, const Vec<Dim>& period,
                                               const Vec<Dim>& half_period, double dt) {
  const double kn = law.normal.kn, ks = law.tangential.ks, mu = law.tangential.mu;
  const detail::DashpotTerms cn(law.normal.damping, kn), ct(law.tangential.damping, ks);
  const bool clip = law.normal.clip_tensile;
  const std::uint32_t n = batch.count;
  double per[Dim], half[Dim];
  for (int a = 0; a < Dim; ++a) {
    per[a] = period[a];
    half[a] = half_period[a];
  }
  // raw arrays (Vec<Dim> and the history are Dim packed doubles; a 3D spin is 3)
  constexpr int S = ContactBatch<Dim>::spin_dim;
  static_assert(sizeof(Vec<Dim>) == Dim * sizeof(double) && sizeof(Spin<Dim>) == S * sizeof(double) &&
                sizeof(History) == Dim * sizeof(double));
  const double* __restrict X = x->data();
  const double* __restrict V = v->data();
  const double* __restrict W = reinterpret_cast<const double*>(w);
  const double* __restrict H = hist->t.data();
  SINKHOLE_DEM_OMP_SIMD
  for (std::uint32_t c = 0; c < n; ++c) {
    const std::size_t i = batch.i[c], j = batch.j[c], q = batch.q[c];
    double d[Dim];
    for (int a = 0; a < Dim; ++a) {
      const double s = X[Dim * i + a] - X[Dim * j + a];  // minimum image, as pair_rows
      const double below = s - per[a], above = s + per[a];
      d[a] = s > half[a] ? below : (s < -half[a] ? above : s);
    }
    double d2 = 0.0;
    for (int a = 0; a < Dim; ++a) d2 += d[a] * d[a];
    const double ri = r[i], rj = r[j];
    const double imsum = inv_mass[i] + inv_mass[j];
    const bool moving = imsum != 0.0;  // two fixed grains exert nothing
    const double dist = std::sqrt(d2);
    const double inv_dist = 1.0 / (dist > 0.0 ? dist : 1.0);
    double nv[Dim];
    for (int a = 0; a < Dim; ++a) {
      const double na = d[a] * inv_dist;
      nv[a] = dist > 0.0 ? na : (a == 0 ? 1.0 : 0.0);
    }
    const double overlap = (ri + rj) - dist;
    const double m_eff = 1.0 / (moving ? imsum : 1.0);
    // relative velocity at the contact point: (v_i - v_j) - (r_i w_i + r_j w_j) x n
    double vrel[Dim];
    if constexpr (Dim == 3) {
      const double sx = ri * W[S * i + 0] + rj * W[S * j + 0], sy = ri * W[S * i + 1] + rj * W[S * j + 1],
                   sz = ri * W[S * i + 2] + rj * W[S * j + 2];
      vrel[0] = (V[Dim * i + 0] - V[Dim * j + 0]) - (sy * nv[2] - sz * nv[1]);
      vrel[1] = (V[Dim * i + 1] - V[Dim * j + 1]) - (sz * nv[0] - sx * nv[2]);
      vrel[2] = (V[Dim * i + 2] - V[Dim * j + 2]) - (sx * nv[1] - sy * nv[0]);
    } else {
      const double s = ri * W[i] + rj * W[j];
      vrel[0] = (V[Dim * i + 0] - V[Dim * j + 0]) - (-s * nv[1]);
      vrel[1] = (V[Dim * i + 1] - V[Dim * j + 1]) - (s * nv[0]);
    }
    double vn = 0.0;
    for (int a = 0; a < Dim; ++a) vn += vrel[a] * nv[a];
    double vt[Dim];
    for (int a = 0; a < Dim; ++a) vt[a] = vrel[a] - vn * nv[a];
    const double sqm = SqrtMass ? std::sqrt(m_eff) : 0.0;
    // normal: F_n = kn delta - c_n vn (linear_normal.hpp)
    const double fs = kn * overlap;
    double fd = -(cn.a * m_eff + cn.b * sqm) * vn;
    fd = (clip && fs + fd < 0.0) ? -fs : fd;
    const double fn = fs + fd;
    // tangential: spring turned into the tangent plane, incremented, Coulomb-limited
    // (tangential_slider.hpp)
    const double cdt = ct.a * m_eff + ct.b * sqm;
    double xi[Dim];
    for (int a = 0; a < Dim; ++a) xi[a] = H[Dim * q + a];
    double old2 = 0.0, xn = 0.0;
    for (int a = 0; a < Dim; ++a) {
      old2 += xi[a] * xi[a];
      xn += xi[a] * nv[a];
    }
    for (int a = 0; a < Dim; ++a) xi[a] -= xn * nv[a];
    double new2 = 0.0;
    for (int a = 0; a < Dim; ++a) new2 += xi[a] * xi[a];
    const bool turn = new2 > 0.0 && new2 != old2;
    const double scale = std::sqrt(old2 / (turn ? new2 : 1.0));
    double ft[Dim];
    double ft2 = 0.0;
    for (int a = 0; a < Dim; ++a) {
      const double turned = xi[a] * scale;
      xi[a] = (turn ? turned : xi[a]) + vt[a] * dt;
      ft[a] = -ks * xi[a] - cdt * vt[a];
      ft2 += ft[a] * ft[a];
    }
    const double fmax = mu * (fn > 0.0 ? fn : 0.0);
    const bool slide = ft2 > fmax * fmax;
    const double shrink = fmax / std::sqrt(slide ? ft2 : 1.0);
    for (int a = 0; a < Dim; ++a) {
      const double limited = ft[a] * shrink;
      ft[a] = slide ? limited : ft[a];
      const double slipped = -(ft[a] + cdt * vt[a]) / ks;
      xi[a] = slide ? slipped : xi[a];
      batch.history[a][c] = moving ? xi[a] : H[Dim * q + a];
      const double fa = fn * nv[a] + ft[a];
      batch.force[a][c] = moving ? fa : 0.0;
    }
    // torques of the tangential force: -r_i (n x F_t) on i, -r_j (n x F_t) on j
    if constexpr (Dim == 3) {
      const double tx = nv[1] * ft[2] - nv[2] * ft[1], ty = nv[2] * ft[0] - nv[0] * ft[2],
                   tz = nv[0] * ft[1] - nv[1] * ft[0];
      const double li = moving ? -ri : 0.0, lj = moving ? -rj : 0.0;
      batch.torque_i[0][c] = li * tx;
      batch.torque_i[1][c] = li * ty;
      batch.torque_i[2][c] = li * tz;
      batch.torque_j[0][c] = lj * tx;
      batch.torque_j[1][c] = lj * ty;
      batch.torque_j[2][c] = lj * tz;
    } else {
      const double tz = nv[0] * ft[1] - nv[1] * ft[0];
      const double li = moving ? -ri : 0.0, lj = moving ? -rj : 0.0;
      batch.torque_i[0][c] = li * tz;
      batch.torque_j[0][c] = lj * tz;
    }
  }
}

}  // namespace sinkhole::dem
