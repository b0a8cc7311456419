#pragma once
// Darcy outputs from a head field: face flows, superficial velocity q = -k grad(phi) (ERRATA
// E22: with the minus sign, also in the polar form Eq. 7.15) at faces and cell centres, its
// Cartesian components (Eq. 7.16), the interstitial velocity q / n, the flow through a boundary
// patch (the defect flow is the water inflow Q_w), the mass balance, and the pore Reynolds
// number of Sec. 5.3.
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "../core/constants.hpp"
#include "stencil.hpp"

namespace sinkhole::darcy {

/// Volumetric flows (m^3/s; per unit depth in Cartesian<2> and Polar).
template <int Dim>
struct FaceFlows {
  std::array<std::vector<double>, Dim> interior;        // [a][c]: from c to c + stride_a
  std::array<std::vector<double>, 2 * Dim> boundary;    // [side][slot]: outward through that face
};

/// Outward flow through the boundary face of cell c on side s (0 on impermeable faces).
template <class Coord>
double boundary_outflow(const Grid<Coord>& g, const Fields<Coord::dim>& f, const BoundaryConditions<Coord>& bc,
                        std::size_t c, Side s) {
  const int id = bc.patch_of(c, s);
  if (id < 0) return 0.0;
  const Patch& p = bc.patch(id);
  if (p.kind == BoundaryKind::head) return boundary_conductance(g, f, c, s) * (f.head[c] - bc.face_value(c, s));
  if (p.kind == BoundaryKind::flux) return -bc.face_value(c, s) * g.face_area(c, s);
  return 0.0;
}

template <class Coord>
FaceFlows<Coord::dim> face_flows(const Grid<Coord>& g, const Fields<Coord::dim>& f,
                                 const BoundaryConditions<Coord>& bc) {
  constexpr int Dim = Coord::dim;
  FaceFlows<Dim> out;
  const std::size_t N = g.size();
  for (int a = 0; a < Dim; ++a) {
    out.interior[a].assign(N, 0.0);
    for (std::size_t c = 0; c < N; ++c) {
      if (g.index_along(c, a) + 1 >= g.cells(a)) continue;
      out.interior[a][c] = face_transmissibility(g, f, c, a) * (f.head[c] - f.head[c + g.stride(a)]);
    }
  }
  for (int s = 0; s < 2 * Dim; ++s) {
    const Side side{s / 2, (s % 2) == 1};
    out.boundary[s].assign(N / static_cast<std::size_t>(g.cells(side.axis)), 0.0);
    for (std::size_t c : g.boundary_cells(side)) out.boundary[s][bc.face_slot(c, side)] = boundary_outflow(g, f, bc, c, side);
  }
  return out;
}

/// Superficial velocity at cell centres in native components: the mean of the two face
/// velocities (flow / area) along each axis; a face of zero area (the axis r = 0) has zero flow.
template <class Coord>
void cell_velocity_native(const Grid<Coord>& g, const BoundaryConditions<Coord>& bc,
                          const FaceFlows<Coord::dim>& flows, std::array<std::vector<double>, Coord::dim>& q) {
  constexpr int Dim = Coord::dim;
  const std::size_t N = g.size();
  for (int a = 0; a < Dim; ++a) {
    q[a].assign(N, 0.0);
    const Side lo{a, false}, hi{a, true};
    for (std::size_t c = 0; c < N; ++c) {
      const int i = g.index_along(c, a);
      const double f_lo = i > 0 ? flows.interior[a][c - g.stride(a)] : -flows.boundary[lo.id()][bc.face_slot(c, lo)];
      const double f_hi = i + 1 < g.cells(a) ? flows.interior[a][c] : flows.boundary[hi.id()][bc.face_slot(c, hi)];
      const double a_lo = g.face_area(c, lo), a_hi = g.face_area(c, hi);
      const double v_lo = a_lo > 0 ? f_lo / a_lo : 0.0, v_hi = a_hi > 0 ? f_hi / a_hi : 0.0;
      q[a][c] = 0.5 * (v_lo + v_hi);
    }
  }
}

/// Native components -> Cartesian at each cell centre (Eq. 7.16 for Polar; Axisymmetric: the
/// azimuth-0 half-plane).
template <class Coord>
void to_cartesian_vectors(const Grid<Coord>& g, const std::array<std::vector<double>, Coord::dim>& v,
                          std::vector<Vec<Coord::space_dim>>& out) {
  out.resize(g.size());
  for (std::size_t c = 0; c < g.size(); ++c) {
    typename Coord::Point vc{};
    for (int a = 0; a < Coord::dim; ++a) vc[a] = v[a][c];
    out[c] = g.coord().vector_to_cartesian(g.cell_centre(c), vc);
  }
}

/// Head gradient per cell (native components, per unit length): -q_a / k_a (consistent with the
/// cell's own Darcy law, exact across layer interfaces); 0 in impermeable cells.
template <int Dim>
void head_gradient_native(const Fields<Dim>& f, const std::array<std::vector<double>, Dim>& q,
                          std::array<std::vector<double>, Dim>& grad) {
  for (int a = 0; a < Dim; ++a) {
    grad[a].assign(q[a].size(), 0.0);
    for (std::size_t c = 0; c < q[a].size(); ++c)
      grad[a][c] = f.conductivity[a][c] > 0 ? -q[a][c] / f.conductivity[a][c] : 0.0;
  }
}

/// Outward flow through a boundary patch (m^3/s, per unit depth in 2D); faces of fixed cells
/// are excluded (a fixed cell is its own source/sink). For a defect patch this is Q_w.
template <class Coord>
double patch_outflow(const Grid<Coord>& g, const Fields<Coord::dim>& f, const BoundaryConditions<Coord>& bc,
                     PatchId id) {
  const Patch& p = bc.patch(id);
  double sum = 0.0;
  for (std::size_t c : p.cells)
    if (!bc.is_fixed(c)) sum += boundary_outflow(g, f, bc, c, p.side);
  return sum;
}

/// Flow from free cells into fixed cells (a drained internal region).
template <class Coord>
double fixed_cells_inflow(const Grid<Coord>& g, const Fields<Coord::dim>& f, const BoundaryConditions<Coord>& bc) {
  double sum = 0.0;
  for (std::size_t c = 0; c < g.size(); ++c)
    for (int a = 0; a < Coord::dim; ++a) {
      if (g.index_along(c, a) + 1 >= g.cells(a)) continue;
      const std::size_t nb = c + g.stride(a);
      const bool fc = bc.is_fixed(c), fn = bc.is_fixed(nb);
      if (fc == fn) continue;
      const double F = face_transmissibility(g, f, c, a) * (f.head[c] - f.head[nb]);
      sum += fn ? F : -F;
    }
  return sum;
}

/// Mass balance of the free cells: sources = boundary outflow + inflow to fixed cells (+ storage
/// change, not included here: steady state).
struct MassBalance {
  double sources = 0.0;
  double boundary_outflow = 0.0;
  double fixed_inflow = 0.0;
  double imbalance() const { return sources - boundary_outflow - fixed_inflow; }
};

template <class Coord>
MassBalance mass_balance(const Grid<Coord>& g, const Fields<Coord::dim>& f, const BoundaryConditions<Coord>& bc) {
  MassBalance m;
  for (std::size_t c = 0; c < g.size(); ++c)
    if (!bc.is_fixed(c)) m.sources += f.source[c] * g.cell_volume(c);
  for (int s = 0; s < 2 * Coord::dim; ++s) {
    const Side side{s / 2, (s % 2) == 1};
    for (std::size_t c : g.boundary_cells(side))
      if (!bc.is_fixed(c)) m.boundary_outflow += boundary_outflow(g, f, bc, c, side);
  }
  m.fixed_inflow = fixed_cells_inflow(g, f, bc);
  return m;
}

/// L_pore = 0.5 d [(4/3) pi n / (1 - n)]^(1/3) (Sec. 5.3; n = 0.4 gives 0.70 d).
inline double pore_length(double grain_diameter, double porosity) {
  return 0.5 * grain_diameter * std::cbrt((4.0 / 3.0) * constants::pi * porosity / (1.0 - porosity));
}

/// Re = rho |u_f| L_pore / mu (Sec. 5.3), with u_f the interstitial velocity |q| / n.
inline double pore_reynolds(double superficial_speed, double porosity, double grain_diameter,
                            double density = constants::water_density, double viscosity = constants::water_viscosity) {
  return density * (superficial_speed / porosity) * pore_length(grain_diameter, porosity) / viscosity;
}

struct ReynoldsReport {
  double max_reynolds = 0.0;
  std::size_t cell = 0;               // where the maximum is
  std::size_t cells_above_limit = 0;  // cells with Re >= limit
  double limit = 10.0;                // Darcy's law holds for Re < 10 (Bear 1972, Sec. 5.3)
  bool exceeded() const { return cells_above_limit > 0; }
};

}  // namespace sinkhole::darcy
