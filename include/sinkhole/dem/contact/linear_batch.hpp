#pragma once
// The linear law (LinearNormal x LinearTangential, no rolling: the thesis's and the peers'
// law) evaluated for a batch of grain-grain contacts at once, branch-free, so that the compiler
// turns the loop into SIMD code (OpenMP simd): the contact loop's fast path when no energy is
// tracked. The formulas are those of linear_normal.hpp and tangential_slider.hpp, in the same
// order of operations; every `if` there is a select here (tests/dem/test_linear_batch.cpp
// checks the two against each other on random contacts, sliding and sticking, fixed grains).
//
// A batch lists contacts (pairs whose spheres overlap) by grain indices i, j and history slot
// q. The kernel reads each contact's inputs through an input policy -- `StagedContacts` (the
// inputs first copied into rows by scalar loads: every build) or `GatheredContacts`
// (positions, velocities, spins, radii and inverse masses through the indices: hardware
// gathers, AVX-512; slower than staging on Zen 4, kept as an option) -- and leaves the force on i, the
// torques on i and j and the updated history in structure-of-arrays rows, for the caller to add
// and store (a scatter would not vectorize).
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "kernel_isa.hpp"
#include "law.hpp"

// The kernel is compiled as if FP operations never trap (GCC: -fno-trapping-math for this
// function only): IEEE results are unchanged, but a division or square root under a select may
// then be computed in every lane, so that the loop vectorizes without AVX-512's masked
// arithmetic (with trapping math, SSE2 and AVX2 builds kept the loop scalar). GCC inlines only
// between functions of equal optimize settings: the input policies' accessors carry the same
// setting (SINKHOLE_DEM_NOTRAP).
#if defined(__GNUC__) && !defined(__clang__)
#define SINKHOLE_DEM_NOTRAP __attribute__((optimize("no-trapping-math", "no-math-errno")))
#else
#define SINKHOLE_DEM_NOTRAP
#endif

namespace sinkhole::dem {

/// Whether System evaluates this law with the batch kernel: the linear law, in a GCC build for
/// x86-64 (any level: SSE2, AVX2, AVX-512) or any build for a CPU with AVX-512. Measured
/// (docs/dem.md): AVX-512 1.38x the scalar loop (gathered inputs); on the peers' random S1 bed
/// AVX2 1.27x and SSE2 1.23x (staged inputs), though the regular lattice of BM_Step is 1.25x
/// slower in SSE2 builds. Other compilers keep the scalar loop: without GCC's per-function
/// no-trapping-math the loop would not vectorize below AVX-512.
template <class Law>
inline constexpr bool batchable_law =
#if defined(__AVX512F__) || (defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__))
    std::is_same_v<Law, ContactLaw<Law::dim, LinearNormal, LinearTangential<Law::dim>, NoRolling<Law::dim>>>;
#else
    false;
#endif

/// The kernel's input policy: staged rows in every build. Gathers only with AVX-512 and
/// SINKHOLE_DEM_GATHERED_INPUTS defined: on Zen 4 staging was 8% faster on BM_Step<3>/10000/1
/// and 6% on the peers' S1 bed (docs/dem.md, "Staged inputs with AVX-512").
inline constexpr bool gather_contact_inputs =
#if defined(__AVX512F__) && defined(SINKHOLE_DEM_GATHERED_INPUTS)
    true;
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
  alignas(64) double edge[capacity];             // 1: maybe on a contact's first or last step
};

namespace detail {
// A dashpot coefficient c = a m_eff + b sqrt(m_eff) (rate: a = gamma; restitution: b =
// 2 zeta sqrt(k); none: 0), so that the kernel has no switch on the damping mode.
struct DashpotTerms {
  double a = 0.0, b = 0.0;
  SINKHOLE_DEM_NOTRAP DashpotTerms(const ViscousDamping& d, double k) {
    if (d.mode() == ViscousDamping::Mode::rate) a = d.value();
    else if (d.mode() == ViscousDamping::Mode::restitution) b = 2.0 * d.zeta() * std::sqrt(k);
  }
};
}  // namespace detail

/// The minimum image of one separation component, as a select (pairs are listed within half a
/// period; half is infinite along a non-periodic axis).
SINKHOLE_DEM_INLINE double minimum_image_select(double s, double period, double half) {
  const double below = s - period, above = s + period;
  return s > half ? below : (s < -half ? above : s);
}

/// Input policy: the kernel's inputs per contact copied into structure-of-arrays rows -- the
/// minimum-image separation d = x_i - x_j, r_i, r_j, 1/m_i + 1/m_j, v_i - v_j, the spin term
/// r_i w_i + r_j w_j and the stored spring -- by `stage`, contact by contact with scalar loads
/// (grain i's data is reused along its row; kept out of the vectorizer, which would gather).
/// A caller that computes the separations anyway (System's sort of the neighbour list) writes
/// them with `put_separation` and stages the rest with `stage<true>`.
template <int Dim>
struct StagedContacts {
  static constexpr std::uint32_t capacity = ContactBatch<Dim>::capacity;
  static constexpr int spin_dim = ContactBatch<Dim>::spin_dim;
  alignas(64) double d_[Dim][capacity];
  alignas(64) double dv_[Dim][capacity];
  alignas(64) double spin_[spin_dim][capacity];
  alignas(64) double hist_[Dim][capacity];
  alignas(64) double ri_[capacity], rj_[capacity], imsum_[capacity];

  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double d(int a, std::uint32_t c) const { return d_[a][c]; }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double dv(int a, std::uint32_t c) const { return dv_[a][c]; }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double spin(int a, std::uint32_t c) const { return spin_[a][c]; }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double hist(int a, std::uint32_t c) const { return hist_[a][c]; }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double ri(std::uint32_t c) const { return ri_[c]; }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double rj(std::uint32_t c) const { return rj_[c]; }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double imsum(std::uint32_t c) const { return imsum_[c]; }

  /// r_i w_i + r_j w_j, rounded alike wherever it is staged (an explicit FMA where the CPU has
  /// one: the compiler may contract the expression differently in stage and put_rest, and the
  /// two must give the same bits).
  static SINKHOLE_DEM_INLINE double spin_term(double ri, double wi, double rj, double wj) {
#ifdef __FMA__
    return std::fma(ri, wi, rj * wj);
#else
    return ri * wi + rj * wj;
#endif
  }
  SINKHOLE_DEM_INLINE void put_separation(int a, std::uint32_t c, double d) { d_[a][c] = d; }
  /// The rest of pair c's inputs but the separation, from grain i's values (kept in registers
  /// along its row) and grain j's.
  SINKHOLE_DEM_INLINE void put_rest(std::uint32_t c, const double* vi, const double* si, double ri, double imi,
                                    const double* vj, const double* sj, double rj, double imj, const double* h) {
    for (int a = 0; a < Dim; ++a) {
      dv_[a][c] = vi[a] - vj[a];
      hist_[a][c] = h[a];
    }
    for (int a = 0; a < spin_dim; ++a) spin_[a][c] = spin_term(ri, si[a], rj, sj[a]);
    ri_[c] = ri;
    rj_[c] = rj;
    imsum_[c] = imi + imj;
  }

  template <bool SeparationPut = false, class History>
#if defined(__GNUC__) && !defined(__clang__)
  __attribute__((optimize("no-tree-vectorize")))
#endif
  void stage(const ContactBatch<Dim>& batch, const Vec<Dim>* __restrict x, const Vec<Dim>* __restrict v,
             const Spin<Dim>* __restrict w, const double* __restrict r, const double* __restrict inv_mass,
             const History* __restrict hist, const Vec<Dim>& period, const Vec<Dim>& half_period) {
    for (std::uint32_t c = 0; c < batch.count; ++c) {
      const std::uint32_t i = batch.i[c], j = batch.j[c], q = batch.q[c];
      const double ri = r[i], rj = r[j];
      for (int a = 0; a < Dim; ++a) {
        if constexpr (!SeparationPut) d_[a][c] = minimum_image_select(x[i][a] - x[j][a], period[a], half_period[a]);
        dv_[a][c] = v[i][a] - v[j][a];
        hist_[a][c] = hist[q].t[a];
      }
      if constexpr (Dim == 3) {
        for (int a = 0; a < 3; ++a) spin_[a][c] = spin_term(ri, w[i][a], rj, w[j][a]);
      } else {
        spin_[0][c] = spin_term(ri, w[i], rj, w[j]);
      }
      ri_[c] = ri;
      rj_[c] = rj;
      imsum_[c] = inv_mass[i] + inv_mass[j];
    }
  }
};

/// Input policy: the same inputs read through the batch's indices inside the kernel (the SIMD
/// loop gathers them: AVX-512).
template <int Dim, class History>
struct GatheredContacts {
  static constexpr int S = ContactBatch<Dim>::spin_dim;
  const ContactBatch<Dim>& batch;
  const double* __restrict X;
  const double* __restrict V;
  const double* __restrict W;
  const double* __restrict H;
  const double* __restrict R;
  const double* __restrict IM;
  double per[Dim], half[Dim];

  GatheredContacts(const ContactBatch<Dim>& b, const Vec<Dim>* x, const Vec<Dim>* v, const Spin<Dim>* w,
                   const double* r, const double* inv_mass, const History* hist, const Vec<Dim>& period,
                   const Vec<Dim>& half_period)
      : batch(b), X(x->data()), V(v->data()), W(reinterpret_cast<const double*>(w)), H(hist->t.data()), R(r),
        IM(inv_mass) {
    // raw arrays: Vec<Dim> and the history are Dim packed doubles, a 3D spin 3
    static_assert(sizeof(Vec<Dim>) == Dim * sizeof(double) && sizeof(Spin<Dim>) == S * sizeof(double) &&
                  sizeof(History) == Dim * sizeof(double));
    for (int a = 0; a < Dim; ++a) {
      per[a] = period[a];
      half[a] = half_period[a];
    }
  }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP std::size_t i(std::uint32_t c) const { return batch.i[c]; }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP std::size_t j(std::uint32_t c) const { return batch.j[c]; }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double d(int a, std::uint32_t c) const {
    return minimum_image_select(X[Dim * i(c) + a] - X[Dim * j(c) + a], per[a], half[a]);
  }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double dv(int a, std::uint32_t c) const {
    return V[Dim * i(c) + a] - V[Dim * j(c) + a];
  }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double spin(int a, std::uint32_t c) const {
    return ri(c) * W[S * i(c) + a] + rj(c) * W[S * j(c) + a];
  }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double hist(int a, std::uint32_t c) const {
    return H[Dim * batch.q[c] + a];
  }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double ri(std::uint32_t c) const { return R[i(c)]; }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double rj(std::uint32_t c) const { return R[j(c)]; }
  SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP double imsum(std::uint32_t c) const { return IM[i(c)] + IM[j(c)]; }
};

namespace detail {
struct LinearBatchTerms {
  double kn, ks, mu, dt, kn_dt2;
  DashpotTerms cn, ct;
  bool clip;
};

// Contact c of the batch (the loop body of evaluate_linear_batch). With Edge the spring force
// carries contact_edge_factor; without, it flags in batch.edge a contact that may be on an
// edge step, for the caller to evaluate again with Edge.
template <bool SqrtMass, bool Edge, int Dim, class Inputs>
SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP void linear_contact(const LinearBatchTerms& k, ContactBatch<Dim>& batch,
                                                            const Inputs& in, std::uint32_t c) {
  const double dt = k.dt;
  double d[Dim];
  for (int a = 0; a < Dim; ++a) d[a] = in.d(a, c);
  double d2 = 0.0;
  for (int a = 0; a < Dim; ++a) d2 += d[a] * d[a];
  const double ri = in.ri(c), rj = in.rj(c);
  const double imsum = in.imsum(c);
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
    const double sx = in.spin(0, c), sy = in.spin(1, c), sz = in.spin(2, c);
    vrel[0] = in.dv(0, c) - (sy * nv[2] - sz * nv[1]);
    vrel[1] = in.dv(1, c) - (sz * nv[0] - sx * nv[2]);
    vrel[2] = in.dv(2, c) - (sx * nv[1] - sy * nv[0]);
  } else {
    const double s = in.spin(0, c);
    vrel[0] = in.dv(0, c) - (-s * nv[1]);
    vrel[1] = in.dv(1, c) - (s * nv[0]);
  }
  double vn = 0.0;
  for (int a = 0; a < Dim; ++a) vn += vrel[a] * nv[a];
  double vt[Dim];
  for (int a = 0; a < Dim; ++a) vt[a] = vrel[a] - vn * nv[a];
  const double sqm = SqrtMass ? std::sqrt(m_eff) : 0.0;
  // normal: F_n = g kn delta - c_n vn (linear_normal.hpp; g = 1 but on a contact's first and
  // last step, Edge)
  double fs = k.kn * overlap;
  const double h2 = k.kn_dt2 * imsum;
  if constexpr (Edge) fs *= contact_edge_factor(overlap, vn, dt, h2);
  // maybe on an edge step: overlap < step at the start; at the end the factor's test holds
  // only for overlap (1 - h2) < step (its g < 1 there), so that is a superset of both
  const double step = vn < 0.0 ? -vn * dt : vn * dt;
  const bool maybe_edge = !Edge && overlap * (1.0 - h2) < step;
  if constexpr (!Edge) batch.edge[c] = maybe_edge ? 1.0 : 0.0;
  double fd = -(k.cn.a * m_eff + k.cn.b * sqm) * vn;
  fd = (k.clip && fs + fd < 0.0) ? -fs : fd;
  const double fn = fs + fd;
  // tangential: spring turned into the tangent plane, incremented, Coulomb-limited
  // (tangential_slider.hpp)
  const double cdt = k.ct.a * m_eff + k.ct.b * sqm;
  double xi[Dim];
  for (int a = 0; a < Dim; ++a) xi[a] = in.hist(a, c);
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
    xi[a] = (turn ? turned : xi[a]) + vt[a] * k.dt;
    ft[a] = -k.ks * xi[a] - cdt * vt[a];
    ft2 += ft[a] * ft[a];
  }
  const double fmax = k.mu * (fn > 0.0 ? fn : 0.0);
  const bool slide = ft2 > fmax * fmax;
  const double shrink = fmax / std::sqrt(slide ? ft2 : 1.0);
  for (int a = 0; a < Dim; ++a) {
    const double limited = ft[a] * shrink;
    ft[a] = slide ? limited : ft[a];
    const double slipped = -(ft[a] + cdt * vt[a]) / k.ks;
    xi[a] = slide ? slipped : xi[a];
    batch.history[a][c] = moving ? xi[a] : in.hist(a, c);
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

// The contacts flagged in batch.edge, again with the edge factor, one by one (kept scalar: a
// masked SIMD loop would cost what computing the factor in every lane does).
template <bool SqrtMass, int Dim, class Inputs>
#if defined(__GNUC__) && !defined(__clang__)
__attribute__((optimize("no-trapping-math", "no-math-errno", "no-tree-vectorize")))
#endif
void linear_contact_edges(const LinearBatchTerms& k, ContactBatch<Dim>& batch, const Inputs& in) {
  for (std::uint32_t c = 0; c < batch.count; ++c)
    if (batch.edge[c] != 0.0) linear_contact<SqrtMass, true>(k, batch, in, c);
}

// The kernel's body, inlined into each instruction-set variant (linear_batch below).
template <bool SqrtMass, int Dim, class Inputs>
SINKHOLE_DEM_INLINE SINKHOLE_DEM_NOTRAP void linear_batch_body(
    std::bool_constant<SqrtMass>, const ContactLaw<Dim, LinearNormal, LinearTangential<Dim>, NoRolling<Dim>>& law,
    ContactBatch<Dim>& batch, const Inputs& in, double dt) {
  const double kn = law.normal.kn, ks = law.tangential.ks;
  const LinearBatchTerms k{kn,
                           ks,
                           law.tangential.mu,
                           dt,
                           kn * dt * dt,
                           DashpotTerms(law.normal.damping, kn),
                           DashpotTerms(law.tangential.damping, ks),
                           law.normal.clip_tensile};
  const std::uint32_t n = batch.count;
  // The flagged contacts are counted in a loop of their own: an int count in this loop, beside
  // its double lanes, kept GCC 12 from vectorizing it at all in SSE2 builds (BM_Step<3>/10000/1
  // 1.35x slower, 2D 1.54x; docs/dem.md), and a double one cost AVX2 builds 2%.
#if defined(_OPENMP)
#pragma omp simd
#endif
  for (std::uint32_t c = 0; c < n; ++c) linear_contact<SqrtMass, false>(k, batch, in, c);
  if (!law.normal.edge_correction) return;
  double flagged = 0.0;
#if defined(_OPENMP)
#pragma omp simd reduction(+ : flagged)
#endif
  for (std::uint32_t c = 0; c < n; ++c) flagged += batch.edge[c];
  if (flagged > 0.0) linear_contact_edges<SqrtMass>(k, batch, in);
}
// linear_batch(isa, ...): the body not inlined into the caller (a call per 64 contacts), for the
// build's own instruction set or one of the variants (kernel_isa.hpp)
SINKHOLE_DEM_ISA_VARIANTS_OF(linear_batch, linear_batch_body, SINKHOLE_DEM_NOTRAP, "no-trapping-math", "no-math-errno")
}  // namespace detail

/// Evaluates the contacts of `batch`, whose inputs `in` provides (StagedContacts or
/// GatheredContacts), into its force, torque and history rows, with the instruction set `isa`
/// (kernel_isa.hpp; a variant this build or CPU lacks runs the build's own code). With SqrtMass,
/// the dashpots use sqrt(m_eff) (a restitution setting). The SIMD loop keeps the plain spring;
/// the few contacts on their first or last step (contact_edge_factor) are evaluated again one by
/// one: computing the factor in every lane cost 7-9% of BM_Step<3>/10000/1 (docs/dem.md).
template <bool SqrtMass, int Dim, class Inputs>
inline void evaluate_linear_batch(const ContactLaw<Dim, LinearNormal, LinearTangential<Dim>, NoRolling<Dim>>& law,
                                  ContactBatch<Dim>& batch, const Inputs& in, double dt,
                                  KernelIsa isa = active_kernel_isa()) {
  detail::linear_batch(isa, std::bool_constant<SqrtMass>{}, law, batch, in, dt);
}

}  // namespace sinkhole::dem
