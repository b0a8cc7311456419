#pragma once
// Explicit transient Darcy solver, reproducing the thesis's scheme (Appendix B):
//
//   phi^{t+dt} = phi^t + dt / (n beta_f gamma) [ Q + sum_a ( (k_{a+} - k_{a-}) / (2 dx_a)
//                 * (phi_{a+} - phi_{a-}) / (2 dx_a) + k_a (phi_{a+} - 2 phi + phi_{a-}) / dx_a^2 ) ]
//                                                                                    (Eq. B.1)
// i.e. central differences of the expanded (non-conservative) operator. On non-uniform spacing
// the three-point formulas for unequal steps are used (they reduce to B.1 on uniform grids); in
// Polar and Axisymmetric coordinates the expanded operator of Eq. 7.14 adds (1/r) k_r dphi/dr
// and uses the physical length r dtheta along theta. Boundary faces enter through ghost cells:
// head: phi_g = 2 phi_b - phi_c; impermeable: phi_g = phi_c; inflow q: phi_g = phi_c + 2 d q / k.
//
// Stable step: Eq. B.2 applies the 1D criterion per direction, which is not stable in 2D/3D.
// The corrected nD limit (ERRATA E15) is
//     dt <= n beta_f gamma / (2 sum_a k_a / dx_a^2)        (minimum over the free cells),
// and a step above it is refused with an Error that quotes the limit.
//
// On uniform Cartesian grids the interior cells go through a vectorised row kernel and, where no
// boundary level varies in time, two steps share one sweep over the slabs (the same bits as one
// step at a time; each array then streams from memory once per two steps).
//
// ExplicitScheme::conservative is the same forward-Euler step on the finite-volume operator
// (harmonic-mean faces); its limit is the Gershgorin bound of that operator (equal to E15 on a
// uniform grid).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <array>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "../core/constants.hpp"
#include "stencil.hpp"

namespace sinkhole::darcy {

enum class ExplicitScheme { thesis_b1, conservative };

struct WaterProperties {
  double compressibility = constants::water_compressibility;                // beta_f, 1/Pa
  double unit_weight = constants::water_density * constants::gravity;       // gamma_w, N/m^3
  double density = constants::water_density;                                // kg/m^3
  double viscosity = constants::water_viscosity;                            // Pa s
};

struct ExplicitReport {
  long steps = 0;
  double dt = 0.0;
  double stable_limit = 0.0;
  double time = 0.0;  // time at return
};

namespace detail {

/// Physical centre spacing to the neighbours along a (or 2 d_face for a boundary ghost).
template <class Coord>
void axis_spacings(const Grid<Coord>& g, std::size_t c, int a, double& dm, double& dp) {
  const auto pc = g.cell_centre(c);
  const double h = g.coord().scale_factor(a, pc);
  const int i = g.index_along(c, a);
  const auto& x = g.centres(a);
  const auto& e = g.edges(a);
  dm = h * (i > 0 ? x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(i - 1)]
                  : 2.0 * (x[static_cast<std::size_t>(i)] - e[static_cast<std::size_t>(i)]));
  dp = h * (i + 1 < g.cells(a) ? x[static_cast<std::size_t>(i + 1)] - x[static_cast<std::size_t>(i)]
                               : 2.0 * (e[static_cast<std::size_t>(i + 1)] - x[static_cast<std::size_t>(i)]));
}

/// Neighbour (or ghost) head and conductivity of cell c on side s for the B.1 stencil.
template <class Coord>
void b1_neighbour(const Grid<Coord>& g, const Fields<Coord::dim>& f, const BoundaryConditions<Coord>& bc,
                  const std::vector<double>& phi, std::size_t c, Side s, double d, double& phin, double& kn) {
  const int a = s.axis;
  const int i = g.index_along(c, a);
  const bool inside = s.high ? i + 1 < g.cells(a) : i > 0;
  if (inside) {
    const std::size_t nb = s.high ? c + g.stride(a) : c - g.stride(a);
    phin = phi[nb];
    kn = f.conductivity[a][nb];
    return;
  }
  kn = f.conductivity[a][c];
  phin = phi[c];  // impermeable (and the zero-area axis face)
  const int id = bc.patch_of(c, s);
  if (id < 0 || g.face_area(c, s) <= 0.0) return;
  const Patch& p = bc.patch(id);
  const double v = bc.face_value(c, s);
  if (p.kind == BoundaryKind::head) phin = 2.0 * v - phi[c];
  else if (p.kind == BoundaryKind::flux && kn > 0.0) phin = phi[c] + d * v / kn;  // d = 2 d_face
}

/// The bracket of Eq. B.1 (plus Q) at cell c, general coordinates and spacing.
template <class Coord>
double b1_rate(const Grid<Coord>& g, const Fields<Coord::dim>& f, const BoundaryConditions<Coord>& bc,
               const std::vector<double>& phi, std::size_t c) {
  double rate = f.source[c];
  const auto pc = g.cell_centre(c);
  for (int a = 0; a < Coord::dim; ++a) {
    double dm, dp, pm, pp, km, kp;
    axis_spacings(g, c, a, dm, dp);
    b1_neighbour(g, f, bc, phi, c, Side{a, false}, dm, pm, km);
    b1_neighbour(g, f, bc, phi, c, Side{a, true}, dp, pp, kp);
    const double k = f.conductivity[a][c];
    const double dphi = (pp - pm) / (dm + dp);
    const double dk = (kp - km) / (dm + dp);
    const double d2phi = 2.0 * ((pp - phi[c]) / dp - (phi[c] - pm) / dm) / (dm + dp);
    rate += dk * dphi + k * d2phi + g.coord().divergence_coefficient(a, pc) * k * dphi;
  }
  return rate;
}

/// Eq. B.1's bracket at cell c as an affine form of the heads: rate = constant + w_self phi_c +
/// sum_s w[s] phi[nb[s]] (ghost cells folded into w_self and constant). Same arithmetic as
/// b1_rate, precomputed once per call of advance_explicit.
template <int Dim>
struct B1Row {
  std::size_t c = 0;
  double w_self = 0.0, constant = 0.0;
  std::array<std::size_t, 2 * Dim> nb{};
  std::array<double, 2 * Dim> w{};
};

template <class Coord>
B1Row<Coord::dim> b1_row(const Grid<Coord>& g, const Fields<Coord::dim>& f, const BoundaryConditions<Coord>& bc,
                         std::size_t c) {
  B1Row<Coord::dim> row;
  row.c = c;
  row.constant = f.source[c];
  const auto pc = g.cell_centre(c);
  for (int a = 0; a < Coord::dim; ++a) {
    double d[2];
    axis_spacings(g, c, a, d[0], d[1]);
    const double k = f.conductivity[a][c];
    // neighbour s = 0 (minus), 1 (plus): phi_s = ga * phi_c + gb (ghost) or phi[nb]
    double kn[2], ga[2] = {0, 0}, gb[2] = {0, 0};
    std::size_t nb[2] = {Grid<Coord>::npos, Grid<Coord>::npos};
    for (int s = 0; s < 2; ++s) {
      const Side side{a, s == 1};
      const int i = g.index_along(c, a);
      const bool inside = side.high ? i + 1 < g.cells(a) : i > 0;
      if (inside) {
        nb[s] = side.high ? c + g.stride(a) : c - g.stride(a);
        kn[s] = f.conductivity[a][nb[s]];
        continue;
      }
      kn[s] = k;
      ga[s] = 1.0;  // impermeable
      const int id = bc.patch_of(c, side);
      if (id < 0 || g.face_area(c, side) <= 0.0) continue;
      const Patch& p = bc.patch(id);
      const double v = bc.face_value(c, side);
      if (p.kind == BoundaryKind::head) {
        ga[s] = -1.0;
        gb[s] = 2.0 * v;
      } else if (p.kind == BoundaryKind::flux && k > 0.0) {
        gb[s] = d[s] * v / k;
      }
    }
    const double sum = d[0] + d[1];
    const double dk = (kn[1] - kn[0]) / sum;
    const double first = (dk + g.coord().divergence_coefficient(a, pc) * k) / sum;
    const double wp = first + 2.0 * k / (d[1] * sum);
    const double wm = -first + 2.0 * k / (d[0] * sum);
    row.w_self += -2.0 * k / (d[1] * sum) - 2.0 * k / (d[0] * sum);
    const double wn[2] = {wm, wp};
    for (int s = 0; s < 2; ++s) {
      if (nb[s] != Grid<Coord>::npos) {
        row.nb[static_cast<std::size_t>(2 * a + s)] = nb[s];
        row.w[static_cast<std::size_t>(2 * a + s)] = wn[s];
      } else {
        row.nb[static_cast<std::size_t>(2 * a + s)] = c;
        row.w[static_cast<std::size_t>(2 * a + s)] = 0.0;
        row.w_self += wn[s] * ga[s];
        row.constant += wn[s] * gb[s];
      }
    }
  }
  return row;
}

template <int Dim>
inline double b1_row_rate(const B1Row<Dim>& r, const double* phi) {
  double s = r.constant + r.w_self * phi[r.c];
  for (int j = 0; j < 2 * Dim; ++j) s += r.w[static_cast<std::size_t>(j)] * phi[r.nb[static_cast<std::size_t>(j)]];
  return s;
}

}  // namespace detail

/// ERRATA E15 limit for Eq. B.1: min over free cells of n beta_f gamma / (2 sum_a k_a / dx_a^2),
/// with dx_a the smallest physical centre spacing of the cell along a.
template <class Coord>
double explicit_stable_step(const Grid<Coord>& g, const Fields<Coord::dim>& f, const BoundaryConditions<Coord>& bc,
                            const WaterProperties& w = {}) {
  double limit = std::numeric_limits<double>::infinity();
  if constexpr (std::is_same_v<Coord, Cartesian<Coord::dim>>) {
    bool uniform = true;
    for (int a = 0; a < Coord::dim; ++a) uniform = uniform && g.is_uniform(a);
    if (uniform) {  // dx_a constant: one pass over the fields
      std::array<double, Coord::dim> inv{};
      for (int a = 0; a < Coord::dim; ++a) inv[a] = 1.0 / (g.width(a, 0) * g.width(a, 0));
      const double bg = w.compressibility * w.unit_weight;
      for (std::size_t c = 0; c < g.size(); ++c) {
        if (bc.is_fixed(c)) continue;
        double s = 0.0;
        for (int a = 0; a < Coord::dim; ++a) s += f.conductivity[a][c] * inv[a];
        if (s > 0.0) limit = std::min(limit, f.porosity[c] * bg / (2.0 * s));
      }
      return limit;
    }
  }
  for (std::size_t c = 0; c < g.size(); ++c) {
    if (bc.is_fixed(c)) continue;
    double s = 0.0;
    for (int a = 0; a < Coord::dim; ++a) {
      double dm, dp;
      detail::axis_spacings(g, c, a, dm, dp);
      const double dx = std::min({dm, dp, g.coord().scale_factor(a, g.cell_centre(c)) * g.width(a, g.index_along(c, a))});
      s += f.conductivity[a][c] / (dx * dx);
    }
    if (s > 0.0) limit = std::min(limit, f.porosity[c] * w.compressibility * w.unit_weight / (2.0 * s));
  }
  return limit;
}

/// Gershgorin limit of the conservative forward-Euler step: dt * lambda_max <= 2 with lambda_max
/// bounded by the absolute row sum, dt <= min_c 2 V_c n_c beta_f gamma / (diag_c + sum_nb T),
/// which equals the E15 value on a uniform grid (interior and boundary cells alike).
template <class Coord>
double conservative_stable_step(const Grid<Coord>& g, const Fields<Coord::dim>& f, const StencilSystem<Coord::dim>& sys,
                                const WaterProperties& w = {}) {
  double limit = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < g.size(); ++c) {
    if (!sys.active[c] || !(sys.diag[c] > 0.0)) continue;
    double offdiag = sys.diag[c] - sys.storage[c];
    for (int a = 0; a < Coord::dim; ++a) offdiag -= sys.dirichlet[a][c];
    limit = std::min(limit, 2.0 * g.cell_volume(c) * f.porosity[c] * w.compressibility * w.unit_weight /
                                (sys.diag[c] + std::max(offdiag, 0.0)));
  }
  return limit;
}

#if !defined(SINKHOLE_DARCY_AVX2_CLONES) && defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SINKHOLE_DARCY_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#elif !defined(SINKHOLE_DARCY_AVX2_CLONES)
#define SINKHOLE_DARCY_AVX2_CLONES
#endif

namespace detail {
inline void refuse_step(double dt, double limit, const char* which) {
  if (dt > limit * (1.0 + 1e-12)) {
    std::ostringstream os;
    os.precision(6);
    os << "darcy explicit (" << which << "): time step dt = " << dt << " s exceeds the stable limit " << limit
       << " s (ERRATA E15: dt <= n beta_f gamma / (2 sum_a k_a / dx_a^2)); use dt <= " << limit
       << " s or the implicit solver";
    throw Error(os.str());
  }
  require(dt > 0.0 && std::isfinite(dt), "darcy explicit: dt must be > 0 and finite");
}

/// Eq. B.1 along one row of a uniform Cartesian grid, cells 1 ... m after the pointers' cell 0
/// (the row's boundary cell, updated elsewhere). Every neighbour has its
/// own restrict pointer so that the loop vectorises without run-time alias checks; w holds
/// 1/dx_a^2 and 1/(4 dx_a^2) for a = x, y, z. (In 2D the z pointers are unused.) Compiled twice
/// under GCC, for the x86-64 baseline and for AVX2, picked at load time (ifunc; clang 14 cannot
/// clone templates): the 4-wide loop is about 1.2x faster in 3D (docs/darcy.md). No FMA either
/// way, so both give the same bits.
template <int Dim, bool Source>
SINKHOLE_DARCY_AVX2_CLONES inline void b1_row_uniform(std::size_t m, const double* __restrict P, const double* __restrict Ps,
                           const double* __restrict Pn, const double* __restrict Pb, const double* __restrict Pt,
                           const double* __restrict X, const double* __restrict Y, const double* __restrict Ys,
                           const double* __restrict Yn, const double* __restrict Z, const double* __restrict Zb,
                           const double* __restrict Zt, const double* __restrict F, const double* __restrict Q,
                           double* __restrict O, std::array<double, 6> w) {
  const double ax2 = w[0], ay2 = w[1], az2 = w[2], ax4 = w[3], ay4 = w[4], az4 = w[5];
  for (std::size_t i = 1; i <= m; ++i) {
    const double pc = P[i];
    double r = 0.0;
    if constexpr (Source) r = Q[i];
    r += (X[i + 1] - X[i - 1]) * (P[i + 1] - P[i - 1]) * ax4 + X[i] * (P[i + 1] - 2.0 * pc + P[i - 1]) * ax2;
    r += (Yn[i] - Ys[i]) * (Pn[i] - Ps[i]) * ay4 + Y[i] * (Pn[i] - 2.0 * pc + Ps[i]) * ay2;
    if constexpr (Dim == 3) r += (Zt[i] - Zb[i]) * (Pt[i] - Pb[i]) * az4 + Z[i] * (Pt[i] - 2.0 * pc + Pb[i]) * az2;
    O[i] = pc + F[i] * r;
  }
}

/// Eq. B.1 on the interior cells of a uniform Cartesian grid, one slab at a time (a plane of
/// constant z in 3D, a row of constant y in 2D): `applies` is false for any other grid, and the
/// boundary cells are left to the general path.
template <class Coord>
class B1UniformInterior {
 public:
  static constexpr int Dim = Coord::dim;

  B1UniformInterior(const Grid<Coord>& g, const Fields<Dim>& f, const std::vector<double>& factor, bool has_source)
      : g_(g), f_(f), fac_(factor.data()), has_source_(has_source) {
    if constexpr (!std::is_same_v<Coord, Cartesian<Dim>>) {
      return;
    } else {
      for (int a = 0; a < Dim; ++a)
        if (!g.is_uniform(a) || g.cells(a) < 3) return;
      applies_ = true;
      for (int a = 0; a < Dim; ++a) {
        const double dx = g.width(a, 0);
        w_[static_cast<std::size_t>(a)] = 1.0 / (dx * dx);
        w_[static_cast<std::size_t>(a + 3)] = 0.25 / (dx * dx);
      }
      if constexpr (Dim == 2) w_[2] = w_[5] = 0.0;
    }
  }
  bool applies() const { return applies_; }
  /// Slabs along the last axis; slab s holds the cells [s * stride, (s + 1) * stride).
  int slabs() const { return g_.cells(Dim - 1); }
  std::size_t slab_stride() const { return g_.stride(Dim - 1); }

  /// out = in + dt / (n beta_f gamma) * (Eq. B.1's bracket) on the interior cells of slab s
  /// (0 < s < slabs() - 1; nothing otherwise).
  void slab(int s, const double* in, double* out) const {
    if (!applies_ || s < 1 || s + 1 >= slabs()) return;
    if (has_source_) slab_rows<true>(s, in, out);
    else slab_rows<false>(s, in, out);
  }

 private:
  template <bool Source>
  void slab_rows(int s, const double* p, double* o) const {
    const std::size_t n0 = static_cast<std::size_t>(g_.cells(0)), sy = g_.stride(1), sz = g_.stride(Dim - 1);
    const double* kx = f_.conductivity[0].data();
    const double* ky = f_.conductivity[1].data();
    const double* kz = f_.conductivity[Dim - 1].data();
    const double* q = f_.source.data();
    // Eq. B.1, one row of interior cells (c + 1 ... c + n0 - 2), pointers per neighbour
    auto row = [&](std::size_t c) {
      b1_row_uniform<Dim, Source>(n0 - 2, p + c, p + c - sy, p + c + sy, p + c - sz, p + c + sz, kx + c, ky + c,
                                  ky + c - sy, ky + c + sy, kz + c, kz + c - sz, kz + c + sz, fac_ + c, q + c, o + c, w_);
    };
    if constexpr (Dim == 2) {
      row(static_cast<std::size_t>(s) * sy);
    } else {
      for (int j = 1; j + 1 < g_.cells(1); ++j)
        row(static_cast<std::size_t>(j) * sy + static_cast<std::size_t>(s) * sz);
    }
  }

  const Grid<Coord>& g_;
  const Fields<Dim>& f_;
  const double* fac_;  // dt / (n beta_f gamma); 0 in fixed cells
  bool has_source_ = false, applies_ = false;
  std::array<double, 6> w_{};  // 1/dx_a^2, then 1/(4 dx_a^2), a = x, y, z
};
}  // namespace detail

/// Buffers of advance_explicit, kept across calls by the owner (Flow) so that a call allocates
/// nothing: the second head buffer, dt / (n beta_f gamma) per cell, the last clean head, and the
/// precomputed B.1 rows of the cells outside the fast interior kernel.
template <int Dim>
struct ExplicitWorkspace {
  std::vector<double> next, factor, clean;
  std::vector<std::size_t> rows_cells;
  std::vector<detail::B1Row<Dim>> rows;
};

namespace detail {
/// First non-finite head, or npos.
inline std::size_t first_non_finite(const std::vector<double>& phi) {
  for (std::size_t c = 0; c < phi.size(); ++c)
    if (!std::isfinite(phi[c])) return c;
  return static_cast<std::size_t>(-1);
}

template <class Coord>
[[noreturn]] void throw_diverged(const Grid<Coord>& g, const char* which, long step, double t, std::size_t c, double v) {
  std::ostringstream os;
  os.precision(6);
  os << "darcy explicit (" << which << "): the head became non-finite (" << v << ") at step " << step
     << " (t = " << t << " s) in cell " << c << " (";
  for (int a = 0; a < Coord::dim; ++a) os << (a ? ", " : "") << "i" << a << " = " << g.index_along(c, a);
  os << "): the scheme diverged";
  if (std::string(which) == "Eq. B.1")
    os << " (Eq. B.1's central difference of k is not monotone where k jumps by more than about 4x between "
          "neighbours; use ExplicitScheme::conservative or the implicit solver)";
  throw Error(os.str());
}
}  // namespace detail

/// Advances phi (f.head) by `steps` explicit steps of size dt from time t0 with the scheme of
/// Eq. B.1 (or the conservative variant). Time-dependent head levels follow bc.update_time(t).
/// `work` keeps the buffers across calls (no allocation per call). A non-finite head is an Error naming the step,
/// the time and the first non-finite cell: the head is scanned every `check_interval` steps
/// (a copy of the last clean state is kept) and on a failure the steps since that copy are
/// replayed one by one, so the step reported is the first one whose head is non-finite.
template <class Coord>
ExplicitReport advance_explicit(const Grid<Coord>& g, Fields<Coord::dim>& f, BoundaryConditions<Coord>& bc, double t0,
                                double dt, long steps, ExplicitScheme scheme = ExplicitScheme::thesis_b1,
                                const WaterProperties& w = {}, ExplicitWorkspace<Coord::dim>* work = nullptr) {
  constexpr long check_interval = 32;
  constexpr std::size_t npos = static_cast<std::size_t>(-1);
  ExplicitReport rep;
  rep.dt = dt;
  rep.time = t0;
  const std::size_t N = g.size();
  ExplicitWorkspace<Coord::dim> local;
  ExplicitWorkspace<Coord::dim>& ws = work ? *work : local;
  std::vector<double>& next = ws.next;
  next.resize(N);
  for (std::size_t c = 0; c < N; ++c)
    if (bc.is_fixed(c)) f.head[c] = bc.fixed_value(c);
  next = f.head;  // fixed cells keep their value in both buffers
  const bool timed = std::any_of(bc.patches().begin(), bc.patches().end(),
                                 [](const Patch& p) { return bool(p.level_of_time); });
  const char* which = scheme == ExplicitScheme::thesis_b1 ? "Eq. B.1" : "conservative";
  // The state after the last clean scan and the replay on a failure (see above).
  std::vector<double>& clean = ws.clean;
  clean = f.head;
  long clean_steps = 0;
  double clean_time = rep.time;
  // `pair_step`, where given, does two steps in one sweep (bit-identical to two calls of one_step);
  // pairs keep rep.steps even, so the scans still fall on multiples of check_interval.
  auto run = [&](auto&& one_step, auto&& pair_step, bool pairs) {
    for (long s = 0; s < steps;) {
      const bool pair = pairs && s + 1 < steps;
      pair ? pair_step(s) : one_step(s);
      for (long k = 0; k < (pair ? 2 : 1); ++k, ++s) {
        rep.time += dt;
        ++rep.steps;
      }
      if (rep.steps % check_interval != 0 && rep.steps != steps) continue;
      if (detail::first_non_finite(f.head) == npos) {
        clean = f.head;
        clean_steps = rep.steps;
        clean_time = rep.time;
        continue;
      }
      f.head = clean;
      rep.time = clean_time;
      for (long r = clean_steps; r < steps; ++r) {
        one_step(r);
        rep.time += dt;
        if (const std::size_t c = detail::first_non_finite(f.head); c != npos)
          detail::throw_diverged(g, which, r + 1, rep.time, c, f.head[c]);
      }
      throw Error(std::string("darcy explicit (") + which + "): the head became non-finite (unstable step?)");
    }
  };
  if (scheme == ExplicitScheme::thesis_b1) {
    rep.stable_limit = explicit_stable_step(g, f, bc, w);
    detail::refuse_step(dt, rep.stable_limit, "Eq. B.1");
    // the fast direct kernel covers the interior of uniform Cartesian grids; every other cell
    // (all cells otherwise) uses its precomputed affine form
    const double inv_bg = 1.0 / (w.compressibility * w.unit_weight);
    std::vector<double>& factor = ws.factor;
    factor.resize(N);
    bool has_source = false;
    for (std::size_t c = 0; c < N; ++c) {
      factor[c] = bc.is_fixed(c) ? 0.0 : dt * inv_bg / f.porosity[c];
      has_source = has_source || f.source[c] != 0.0;
    }
    const detail::B1UniformInterior<Coord> interior(g, f, factor, has_source);
    const bool fast = interior.applies();
    std::vector<std::size_t>& rows_cells = ws.rows_cells;
    rows_cells.clear();
    std::array<int, Coord::dim> idx{};  // the cell's indices, advanced like an odometer (no division)
    for (std::size_t c = 0; c < N; ++c) {
      bool edge = !fast;
      for (int a = 0; a < Coord::dim && !edge; ++a) edge = idx[a] == 0 || idx[a] + 1 == g.cells(a);
      if (edge && !bc.is_fixed(c)) rows_cells.push_back(c);
      for (int a = 0; a < Coord::dim && ++idx[a] == g.cells(a); ++a) idx[a] = 0;
    }
    std::vector<detail::B1Row<Coord::dim>>& rows = ws.rows;
    rows.resize(rows_cells.size());
    bool rows_ready = false;
    auto update_rows = [&] {
      bc.update_time(rep.time);
      if (!rows_ready || timed)
        for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = detail::b1_row(g, f, bc, rows_cells[r]);
      rows_ready = true;
    };
    auto apply_rows = [&](std::size_t r0, std::size_t r1, const double* in, double* out) {
      for (std::size_t r = r0; r < r1; ++r) out[rows[r].c] = in[rows[r].c] + factor[rows[r].c] * detail::b1_row_rate(rows[r], in);
    };
    auto one_step = [&](long) {
      update_rows();
      for (int s = 1; s + 1 < interior.slabs(); ++s) interior.slab(s, f.head.data(), next.data());
      apply_rows(0, rows.size(), f.head.data(), next.data());
      f.head.swap(next);
    };
    // Two steps in one sweep over the slabs (a wavefront in time): slab s of step 1 (head ->
    // next), then slab s - 1 of step 2 (next -> head), whose inputs, slabs s - 2 ... s of step 1,
    // are all done and still in cache; step 1 of slab s + 1 no longer reads head's slab s - 1.
    // The arrays stream from memory once per two steps. Untimed boundaries only (the rows of
    // step 2 would need the level at t + dt).
    std::vector<std::size_t> slab_rows;  // rows [slab_rows[s], slab_rows[s + 1]) lie in slab s
    if (fast && !timed) {
      slab_rows.assign(static_cast<std::size_t>(interior.slabs()) + 1, rows.size());
      for (std::size_t r = rows_cells.size(); r-- > 0;)
        slab_rows[rows_cells[r] / interior.slab_stride()] = r;
      for (std::size_t s = slab_rows.size() - 1; s-- > 0;) slab_rows[s] = std::min(slab_rows[s], slab_rows[s + 1]);
    }
    auto stage = [&](int s, const double* in, double* out) {
      interior.slab(s, in, out);
      apply_rows(slab_rows[static_cast<std::size_t>(s)], slab_rows[static_cast<std::size_t>(s) + 1], in, out);
    };
    auto pair_step = [&](long) {
      update_rows();
      double* head = f.head.data();
      double* mid = next.data();
      for (int s = 0; s < interior.slabs(); ++s) {
        stage(s, head, mid);
        if (s > 0) stage(s - 1, mid, head);
      }
      stage(interior.slabs() - 1, mid, head);
    };
    run(one_step, pair_step, !slab_rows.empty());
  } else {
    StencilSystem<Coord::dim> sys;
    std::vector<double> r(N);
    bool assembled = false;
    auto step = [&](long) {
      bc.update_time(rep.time);
      if (!assembled || timed) assemble(g, f, bc, sys);
      if (!assembled) {
        rep.stable_limit = conservative_stable_step(g, f, sys, w);
        detail::refuse_step(dt, rep.stable_limit, "conservative");
      }
      assembled = true;
      sys.residual(f.head.data(), sys.rhs.data(), r.data());
      for (std::size_t c = 0; c < N; ++c)
        if (sys.active[c])
          f.head[c] += dt * r[c] / (g.cell_volume(c) * f.porosity[c] * w.compressibility * w.unit_weight);
    };
    run(step, step, false);
  }
  return rep;
}

}  // namespace sinkhole::darcy
