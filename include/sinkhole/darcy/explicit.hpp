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
// ExplicitScheme::conservative is the same forward-Euler step on the finite-volume operator
// (harmonic-mean faces); its limit is the Gershgorin bound of that operator (equal to E15 on a
// uniform grid).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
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

}  // namespace detail

/// ERRATA E15 limit for Eq. B.1: min over free cells of n beta_f gamma / (2 sum_a k_a / dx_a^2),
/// with dx_a the smallest physical centre spacing of the cell along a.
template <class Coord>
double explicit_stable_step(const Grid<Coord>& g, const Fields<Coord::dim>& f, const BoundaryConditions<Coord>& bc,
                            const WaterProperties& w = {}) {
  double limit = std::numeric_limits<double>::infinity();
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

/// Fast interior update for uniform Cartesian grids (exactly Eq. B.1); returns false if not
/// applicable. Boundary cells are left to the general path.
template <class Coord>
bool b1_interior_uniform(const Grid<Coord>& g, const Fields<Coord::dim>& f, const BoundaryConditions<Coord>& bc,
                         const std::vector<double>& phi, std::vector<double>& out, double dt, const WaterProperties& w) {
  constexpr int Dim = Coord::dim;
  if constexpr (!std::is_same_v<Coord, Cartesian<Dim>>) {
    return false;
  } else {
    for (int a = 0; a < Dim; ++a)
      if (!g.is_uniform(a) || g.cells(a) < 3) return false;
    std::array<double, Dim> inv_dx2{}, inv_4dx2{};
    std::array<std::size_t, Dim> st{};
    for (int a = 0; a < Dim; ++a) {
      const double dx = g.width(a, 0);
      inv_dx2[a] = 1.0 / (dx * dx);
      inv_4dx2[a] = 0.25 / (dx * dx);
      st[a] = g.stride(a);
    }
    const double inv_bg = 1.0 / (w.compressibility * w.unit_weight);
    const double* p = phi.data();
    const double* n = f.porosity.data();
    const double* q = f.source.data();
    const std::uint8_t* fx = bc.fixed_mask().data();
    double* o = out.data();
    const std::size_t n0 = static_cast<std::size_t>(g.cells(0));
    auto row = [&](std::size_t c0) {
      for (std::size_t c = c0 + 1; c < c0 + n0 - 1; ++c) {
        double r = q[c];
        for (int a = 0; a < Dim; ++a) {
          const double* k = f.conductivity[a].data();
          const double pm = p[c - st[a]], pp = p[c + st[a]];
          r += (k[c + st[a]] - k[c - st[a]]) * (pp - pm) * inv_4dx2[a] + k[c] * (pp - 2.0 * p[c] + pm) * inv_dx2[a];
        }
        o[c] = fx[c] ? p[c] : p[c] + dt * inv_bg / n[c] * r;
      }
    };
    if constexpr (Dim == 2) {
      for (int j = 1; j + 1 < g.cells(1); ++j) row(static_cast<std::size_t>(j) * st[1]);
    } else {
      for (int k = 1; k + 1 < g.cells(2); ++k)
        for (int j = 1; j + 1 < g.cells(1); ++j) row(static_cast<std::size_t>(j) * st[1] + static_cast<std::size_t>(k) * st[2]);
    }
    return true;
  }
}
}  // namespace detail

/// Advances phi (f.head) by `steps` explicit steps of size dt from time t0 with the scheme of
/// Eq. B.1 (or the conservative variant). Time-dependent head levels follow bc.update_time(t).
/// `scratch` avoids reallocation across calls.
template <class Coord>
ExplicitReport advance_explicit(const Grid<Coord>& g, Fields<Coord::dim>& f, BoundaryConditions<Coord>& bc, double t0,
                                double dt, long steps, ExplicitScheme scheme = ExplicitScheme::thesis_b1,
                                const WaterProperties& w = {}, std::vector<double>* scratch = nullptr) {
  ExplicitReport rep;
  rep.dt = dt;
  rep.time = t0;
  const std::size_t N = g.size();
  std::vector<double> local;
  std::vector<double>& next = scratch ? *scratch : local;
  next.resize(N);
  for (std::size_t c = 0; c < N; ++c)
    if (bc.is_fixed(c)) f.head[c] = bc.fixed_value(c);
  if (scheme == ExplicitScheme::thesis_b1) {
    rep.stable_limit = explicit_stable_step(g, f, bc, w);
    detail::refuse_step(dt, rep.stable_limit, "Eq. B.1");
    // boundary cells (those the fast interior loop does not cover)
    std::vector<std::size_t> edge_cells;
    bool fast = detail::b1_interior_uniform(g, f, bc, f.head, next, dt, w);  // probe (also first interior update)
    if (fast) {
      for (std::size_t c = 0; c < N; ++c) {
        bool boundary = false;
        for (int a = 0; a < Coord::dim; ++a) {
          const int i = g.index_along(c, a);
          boundary = boundary || i == 0 || i + 1 == g.cells(a);
        }
        if (boundary) edge_cells.push_back(c);
      }
    }
    const double inv_bg = 1.0 / (w.compressibility * w.unit_weight);
    for (long s = 0; s < steps; ++s) {
      bc.update_time(rep.time);
      if (fast) {
        if (s > 0) detail::b1_interior_uniform(g, f, bc, f.head, next, dt, w);
        for (std::size_t c : edge_cells)
          next[c] = bc.is_fixed(c) ? f.head[c]
                                   : f.head[c] + dt * inv_bg / f.porosity[c] * detail::b1_rate(g, f, bc, f.head, c);
      } else {
        for (std::size_t c = 0; c < N; ++c)
          next[c] = bc.is_fixed(c) ? f.head[c]
                                   : f.head[c] + dt * inv_bg / f.porosity[c] * detail::b1_rate(g, f, bc, f.head, c);
      }
      f.head.swap(next);
      rep.time += dt;
      ++rep.steps;
    }
  } else {
    StencilSystem<Coord::dim> sys;
    std::vector<double> r(N);
    for (long s = 0; s < steps; ++s) {
      bc.update_time(rep.time);
      if (s == 0 || bc.patches().end() != std::find_if(bc.patches().begin(), bc.patches().end(),
                                                       [](const Patch& p) { return bool(p.level_of_time); }))
        assemble(g, f, bc, sys);
      if (s == 0) {
        rep.stable_limit = conservative_stable_step(g, f, sys, w);
        detail::refuse_step(dt, rep.stable_limit, "conservative");
      }
      sys.residual(f.head.data(), sys.rhs.data(), r.data());
      for (std::size_t c = 0; c < N; ++c)
        if (sys.active[c])
          f.head[c] += dt * r[c] / (g.cell_volume(c) * f.porosity[c] * w.compressibility * w.unit_weight);
      rep.time += dt;
      ++rep.steps;
    }
  }
  for (double v : f.head)
    if (!std::isfinite(v)) throw Error("darcy explicit: the head became non-finite (unstable step?)");
  return rep;
}

}  // namespace sinkhole::darcy
