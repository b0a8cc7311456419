#pragma once
// The conservative finite-volume operator of Eq. 5.1 on a Grid<Coord>, in "transmissibility
// form": for every cell c,
//   (s_c + sum_b D_b + sum_f T_f) phi_c - sum_f T_f phi_nb(f) = rhs_c
// with T_f = A_f / (d_c / k_c + d_nb / k_nb) the harmonic-mean face transmissibility (exact for
// layered media: the series resistance of the two half cells), D_b = A_b k_c / d_c the
// conductance to a prescribed head on a boundary face (or to a fixed neighbour cell), s_c the
// storage term V n beta_f gamma / dt of backward Euler (0 for steady state). Fixed cells carry
// the identity row phi_c = value. The matrix is symmetric positive definite when at least one
// head is prescribed (or s > 0).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "boundary.hpp"
#include "fields.hpp"
#include "grid.hpp"

namespace sinkhole::darcy {

template <int Dim>
struct StencilSystem {
  std::array<int, Dim> n{};
  std::array<std::size_t, Dim> stride{};
  std::size_t size = 0;
  std::vector<double> diag;                        // full diagonal
  std::vector<double> rhs;                         // right-hand side
  std::array<std::vector<double>, Dim> t;          // t[a][c]: coupling of c and c + stride[a]
  std::array<std::vector<double>, Dim> dirichlet;  // D per axis (kept for coarsening)
  std::vector<double> storage;                     // s_c
  std::vector<std::uint8_t> active;                // 0: identity row (fixed cell / isolated)
  std::array<std::vector<double>, Dim> edges;      // cell edges per axis (for coarsening ratios)

  void resize(std::size_t N) {
    size = N;
    diag.assign(N, 0.0);
    rhs.assign(N, 0.0);
    storage.assign(N, 0.0);
    active.assign(N, 1);
    for (int a = 0; a < Dim; ++a) {
      t[a].assign(N, 0.0);
      dirichlet[a].assign(N, 0.0);
    }
  }

  /// y = A x (identity on inactive rows).
  void apply(const double* x, double* y) const {
    for_each_row([&](std::size_t c0, std::size_t len, const std::array<bool, 2 * Dim>& has) {
      for (std::size_t i = 0; i < len; ++i) {
        const std::size_t c = c0 + i;
        double s = diag[c] * x[c];
        if (i > 0) s -= t[0][c - 1] * x[c - 1];
        if (i + 1 < len) s -= t[0][c] * x[c + 1];
        for (int a = 1; a < Dim; ++a) {
          if (has[2 * a]) s -= t[a][c - stride[a]] * x[c - stride[a]];
          if (has[2 * a + 1]) s -= t[a][c] * x[c + stride[a]];
        }
        y[c] = active[c] ? s : x[c];
      }
    });
  }
  /// r = rhs - A x.
  void residual(const double* x, const double* b, double* r) const {
    apply(x, r);
    for (std::size_t c = 0; c < size; ++c) r[c] = b[c] - r[c];
  }

  /// Calls f(first cell, row length n[0], neighbour flags) for every row along axis 0; the flags
  /// say whether the row has neighbours on the low/high side of axes 1..Dim-1.
  template <class F>
  void for_each_row(F&& f) const {
    const std::size_t n0 = static_cast<std::size_t>(n[0]);
    std::array<bool, 2 * Dim> has{};
    if constexpr (Dim == 2) {
      for (int j = 0; j < n[1]; ++j) {
        has[2] = j > 0;
        has[3] = j + 1 < n[1];
        f(static_cast<std::size_t>(j) * stride[1], n0, has);
      }
    } else {
      for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j) {
          has[2] = j > 0;
          has[3] = j + 1 < n[1];
          has[4] = k > 0;
          has[5] = k + 1 < n[2];
          f(static_cast<std::size_t>(j) * stride[1] + static_cast<std::size_t>(k) * stride[2], n0, has);
        }
    }
  }
};

/// Distances from the centre of cell c to its face on side s and the area of that face.
template <class Coord>
struct FaceGeometry {
  double d_centre;  // centre -> face (m)
  double area;      // m^2 (per unit depth in 2D)
};

template <class Coord>
FaceGeometry<Coord> face_geometry(const Grid<Coord>& g, std::size_t c, Side s) {
  const auto pc = g.cell_centre(c);
  const auto pf = g.face_centre(c, s);
  const double h = g.coord().scale_factor(s.axis, pf);
  return {h * std::abs(pf[s.axis] - pc[s.axis]), g.face_area(c, s)};
}

/// Harmonic-mean transmissibility between cell c and its +axis neighbour (0 across an
/// impermeable cell). Flux from c to nb = T (phi_c - phi_nb).
template <class Coord>
double face_transmissibility(const Grid<Coord>& g, const Fields<Coord::dim>& f, std::size_t c, int a) {
  const std::size_t nb = c + g.stride(a);
  const Side hi{a, true};
  const auto pc = g.cell_centre(c);
  const auto pf = g.face_centre(c, hi);
  const double h = g.coord().scale_factor(a, pf);
  const double dc = h * (pf[a] - pc[a]);
  const double dn = h * (g.centres(a)[static_cast<std::size_t>(g.index_along(c, a) + 1)] - pf[a]);
  const double kc = f.conductivity[a][c], kn = f.conductivity[a][nb];
  if (!(kc > 0.0) || !(kn > 0.0)) return 0.0;
  return g.face_area(c, hi) / (dc / kc + dn / kn);
}

/// Conductance between cell c and a prescribed head on its boundary face on side s.
template <class Coord>
double boundary_conductance(const Grid<Coord>& g, const Fields<Coord::dim>& f, std::size_t c, Side s) {
  const auto fg = face_geometry(g, c, s);
  const double k = f.conductivity[s.axis][c];
  if (!(k > 0.0) || fg.area <= 0.0) return 0.0;
  return fg.area * k / fg.d_centre;
}

/// Assembles the steady (storage == nullptr) or backward-Euler system. `storage` holds s_c =
/// V_c S_c / dt per cell, `old_head` the head at the start of the step.
template <class Coord>
void assemble(const Grid<Coord>& g, const Fields<Coord::dim>& f, const BoundaryConditions<Coord>& bc,
              StencilSystem<Coord::dim>& sys, const std::vector<double>* storage = nullptr,
              const std::vector<double>* old_head = nullptr) {
  constexpr int Dim = Coord::dim;
  const std::size_t N = g.size();
  require(f.head.size() == N && f.porosity.size() == N && f.source.size() == N,
          "darcy::assemble: field sizes do not match the grid");
  for (int a = 0; a < Dim; ++a)
    require(f.conductivity[a].size() == N, "darcy::assemble: conductivity size does not match the grid");
  sys.resize(N);
  for (int a = 0; a < Dim; ++a) {
    sys.n[a] = g.cells(a);
    sys.stride[a] = g.stride(a);
    sys.edges[a] = g.edges(a);
  }
  // Interior faces.
  for (std::size_t c = 0; c < N; ++c) {
    for (int a = 0; a < Dim; ++a) {
      if (g.index_along(c, a) + 1 >= g.cells(a)) continue;
      const double T = face_transmissibility(g, f, c, a);
      require(std::isfinite(T), "darcy::assemble: non-finite face conductivity at cell " + std::to_string(c) +
                                    " (check k for NaN/inf)");
      const std::size_t nb = c + g.stride(a);
      const bool fc = bc.is_fixed(c), fn = bc.is_fixed(nb);
      if (!fc && !fn) {
        sys.t[a][c] = T;
      } else if (!fc && fn) {
        sys.dirichlet[a][c] += T;
        sys.rhs[c] += T * bc.fixed_value(nb);
      } else if (fc && !fn) {
        sys.dirichlet[a][nb] += T;
        sys.rhs[nb] += T * bc.fixed_value(c);
      }
    }
  }
  // Boundary patches.
  for (const Patch& p : bc.patches()) {
    for (std::size_t i = 0; i < p.cells.size(); ++i) {
      const std::size_t c = p.cells[i];
      if (bc.is_fixed(c)) continue;
      if (p.kind == BoundaryKind::head) {
        const double D = boundary_conductance(g, f, c, p.side);
        sys.dirichlet[p.side.axis][c] += D;
        sys.rhs[c] += D * p.value(i);
      } else if (p.kind == BoundaryKind::flux) {
        sys.rhs[c] += p.value(i) * g.face_area(c, p.side);
      }
    }
  }
  // Sources, storage, diagonal.
  for (std::size_t c = 0; c < N; ++c) {
    if (bc.is_fixed(c)) {
      sys.active[c] = 0;
      sys.diag[c] = 1.0;
      sys.rhs[c] = bc.fixed_value(c);
      continue;
    }
    sys.rhs[c] += f.source[c] * g.cell_volume(c);
    double d = 0.0;
    if (storage) {
      sys.storage[c] = (*storage)[c];
      d += sys.storage[c];
      sys.rhs[c] += sys.storage[c] * (*old_head)[c];
    }
    for (int a = 0; a < Dim; ++a) {
      d += sys.dirichlet[a][c] + sys.t[a][c];
      if (g.index_along(c, a) > 0) d += sys.t[a][c - g.stride(a)];
    }
    if (!(d > 0.0)) {  // isolated cell (k = 0 all round): keep its head
      sys.active[c] = 0;
      sys.diag[c] = 1.0;
      sys.rhs[c] = f.head[c];
      continue;
    }
    sys.diag[c] = d;
  }
}

}  // namespace sinkhole::darcy
