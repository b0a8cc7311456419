#pragma once
// Matrix-free geometric multigrid for the cell-centred stencil (the fast path of the implicit
// Darcy solves). Cells are aggregated 2 x 2 (x 2) -- an odd last cell joins its neighbour -- and
// the coarse operator is re-discretised from the fine transmissibilities: a coarse face's T is
// the sum of the fine faces' T across it, scaled by (fine centre distance / coarse centre
// distance) -- exact for uniform and for layered media; boundary conductances likewise; storage
// terms add up. Transfers are piecewise constant (restriction sums residuals, prolongation
// injects). The smoother is red-black Gauss-Seidel, forward before and reversed after the coarse
// correction, so the V-cycle is a symmetric operator usable as a CG preconditioner. The coarsest
// level (<= coarsest_cells) is solved directly (Eigen SimplicialLDLT).
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "stencil.hpp"

namespace sinkhole::darcy {

template <int Dim>
class Multigrid {
public:
  struct Options {
    int smoothing = 2;             // red-black sweeps before and after the coarse correction
    std::size_t coarsest_cells = 400;
    /// A level whose cells couple more than this much more strongly along one axis than along
    /// another (stretched cells of a graded grid, anisotropic k) is smoothed with alternating
    /// zebra line Gauss-Seidel instead of point red-black.
    double line_anisotropy = 8.0;
  };

  Multigrid() = default;
  explicit Multigrid(const StencilSystem<Dim>& fine, Options opt = {}) { setup(fine, opt); }

  /// Builds the hierarchy (copies the fine operator).
  void setup(const StencilSystem<Dim>& fine, Options opt = {}) {
    opt_ = opt;
    levels_.clear();
    levels_.push_back(Level{});
    levels_[0].op = fine;
    levels_[0].op.rhs.clear();
    while (true) {
      Level& L = levels_.back();
      bool can = false;
      for (int a = 0; a < Dim; ++a) can = can || L.op.n[a] >= 2;
      if (L.op.size <= opt_.coarsest_cells || !can) break;
      Level C;
      coarsen(L, C);
      levels_.push_back(std::move(C));
    }
    for (auto& L : levels_) {
      L.line = anisotropy(L.op) > opt_.line_anisotropy;
      L.x.assign(L.op.size, 0.0);
      L.b.assign(L.op.size, 0.0);
      L.r.assign(L.op.size, 0.0);
    }
    factor_coarsest();
  }

  std::size_t levels() const { return levels_.size(); }
  bool line_smoothing(std::size_t level) const { return levels_.at(level).line; }

  /// z = M^{-1} r: one V-cycle from a zero initial guess (symmetric).
  void precondition(const double* r, double* z) {
    Level& L = levels_[0];
    std::copy(r, r + L.op.size, L.b.begin());
    std::fill(L.x.begin(), L.x.end(), 0.0);
    vcycle(0);
    std::copy(L.x.begin(), L.x.end(), z);
  }

private:
  struct Level {
    bool line = false;  // line smoother on this level
    StencilSystem<Dim> op;
    std::vector<std::size_t> parent;  // fine cell -> coarse cell of the next level
    std::vector<double> x, b, r;
  };

  static int coarse_count(int n) { return n >= 2 ? n / 2 : 1; }
  static int coarse_of(int i, int n) { return n >= 2 ? std::min(i / 2, n / 2 - 1) : 0; }

  void coarsen(Level& F, Level& C) {
    const auto& fo = F.op;
    auto& co = C.op;
    std::size_t N = 1;
    for (int a = 0; a < Dim; ++a) {
      co.n[a] = coarse_count(fo.n[a]);
      co.stride[a] = N;
      N *= static_cast<std::size_t>(co.n[a]);
      // coarse edges: every other fine edge, the last coarse cell ends at the fine end
      co.edges[a].clear();
      for (int I = 0; I < co.n[a]; ++I) co.edges[a].push_back(fo.edges[a][static_cast<std::size_t>(fo.n[a] >= 2 ? 2 * I : 0)]);
      co.edges[a].push_back(fo.edges[a].back());
    }
    co.resize(N);
    std::fill(co.active.begin(), co.active.end(), std::uint8_t{0});
    F.parent.assign(fo.size, 0);
    std::array<int, Dim> i{};
    for (std::size_t c = 0; c < fo.size; ++c) {
      std::size_t P = 0;
      for (int a = 0; a < Dim; ++a) P += static_cast<std::size_t>(coarse_of(i[a], fo.n[a])) * co.stride[a];
      F.parent[c] = P;
      if (fo.active[c]) {
        co.active[P] = 1;
        co.storage[P] += fo.storage[c];
        for (int a = 0; a < Dim; ++a) {
          const int I = coarse_of(i[a], fo.n[a]);
          const double wf = fo.edges[a][i[a] + 1] - fo.edges[a][i[a]];
          const double wc = co.edges[a][I + 1] - co.edges[a][I];
          co.dirichlet[a][P] += fo.dirichlet[a][c] * (wf / wc);
          if (i[a] + 1 < fo.n[a]) {
            const std::size_t nb = c + fo.stride[a];
            const int J = coarse_of(i[a] + 1, fo.n[a]);
            if (J != I && fo.active[nb] && fo.t[a][c] > 0.0) {
              const double df = 0.5 * (fo.edges[a][i[a] + 2] - fo.edges[a][i[a]]);
              const double dc = 0.5 * (co.edges[a][J + 1] - co.edges[a][I]);
              co.t[a][P] += fo.t[a][c] * (df / dc);
            }
          }
        }
      }
      for (int a = 0; a < Dim; ++a) {  // odometer
        if (++i[a] < fo.n[a]) break;
        i[a] = 0;
      }
    }
    std::array<int, Dim> I{};
    for (std::size_t P = 0; P < N; ++P) {
      double d = co.storage[P];
      for (int a = 0; a < Dim; ++a) {
        d += co.dirichlet[a][P] + co.t[a][P];
        if (I[a] > 0) d += co.t[a][P - co.stride[a]];
      }
      if (!co.active[P] || !(d > 0.0)) {
        co.active[P] = 0;
        d = 1.0;
      }
      co.diag[P] = d;
      for (int a = 0; a < Dim; ++a) {
        if (++I[a] < co.n[a]) break;
        I[a] = 0;
      }
    }
  }

  void factor_coarsest() {
    const auto& op = levels_.back().op;
    std::vector<Eigen::Triplet<double>> trip;
    std::array<int, Dim> i{};
    for (std::size_t c = 0; c < op.size; ++c) {
      trip.emplace_back(static_cast<int>(c), static_cast<int>(c), op.diag[c]);
      if (op.active[c]) {
        for (int a = 0; a < Dim; ++a) {
          if (i[a] + 1 < op.n[a]) {
            const std::size_t nb = c + op.stride[a];
            if (op.active[nb] && op.t[a][c] != 0.0) {
              trip.emplace_back(static_cast<int>(c), static_cast<int>(nb), -op.t[a][c]);
              trip.emplace_back(static_cast<int>(nb), static_cast<int>(c), -op.t[a][c]);
            }
          }
        }
      }
      for (int a = 0; a < Dim; ++a) {
        if (++i[a] < op.n[a]) break;
        i[a] = 0;
      }
    }
    Eigen::SparseMatrix<double> A(static_cast<int>(op.size), static_cast<int>(op.size));
    A.setFromTriplets(trip.begin(), trip.end());
    coarse_solver_ = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>();
    coarse_solver_->compute(A);
    require(coarse_solver_->info() == Eigen::Success, "darcy multigrid: coarsest-level factorisation failed");
  }

  // One red-black Gauss-Seidel half sweep over cells of colour `colour` (sum of indices parity).
  static void smooth_colour(const StencilSystem<Dim>& op, const double* b, double* x, int colour) {
    const auto& t0 = op.t[0];
    int row = 0;
    op.for_each_row([&](std::size_t c0, std::size_t len, const std::array<bool, 2 * Dim>& has) {
      int parity = 0;
      if constexpr (Dim == 2) {
        parity = row % 2;
      } else {
        parity = (row % op.n[1] + row / op.n[1]) % 2;
      }
      ++row;
      const std::size_t start = static_cast<std::size_t>((colour + parity) % 2);
      for (std::size_t i = start; i < len; i += 2) {
        const std::size_t c = c0 + i;
        if (!op.active[c]) {
          x[c] = b[c] / op.diag[c];
          continue;
        }
        double s = b[c];
        if (i > 0) s += t0[c - 1] * x[c - 1];
        if (i + 1 < len) s += t0[c] * x[c + 1];
        for (int a = 1; a < Dim; ++a) {
          const std::size_t st = op.stride[a];
          if (has[2 * a]) s += op.t[a][c - st] * x[c - st];
          if (has[2 * a + 1]) s += op.t[a][c] * x[c + st];
        }
        x[c] = s / op.diag[c];
      }
    });
  }

  /// max over cells of (strongest axis coupling / weakest axis coupling).
  static double anisotropy(const StencilSystem<Dim>& op) {
    double worst = 1.0;
    std::array<int, Dim> i{};
    for (std::size_t c = 0; c < op.size; ++c) {
      if (op.active[c]) {
        double lo = 0.0, hi = 0.0;
        bool first = true;
        for (int a = 0; a < Dim; ++a) {
          if (op.n[a] < 2) continue;
          double s = op.t[a][c] + (i[a] > 0 ? op.t[a][c - op.stride[a]] : 0.0);
          if (i[a] == 0 || i[a] + 1 == op.n[a]) s *= 2.0;  // one-sided at a boundary
          if (first) lo = hi = s, first = false;
          else lo = std::min(lo, s), hi = std::max(hi, s);
        }
        if (lo > 0.0) worst = std::max(worst, hi / lo);
      }
      for (int a = 0; a < Dim; ++a) {
        if (++i[a] < op.n[a]) break;
        i[a] = 0;
      }
    }
    return worst;
  }

  // Zebra line Gauss-Seidel: solves exactly (Thomas algorithm) along every line of axis `ax`
  // whose other indices have parity `colour`.
  void smooth_lines(const StencilSystem<Dim>& op, const double* b, double* x, int ax, int colour) {
    const int n = op.n[ax];
    const std::size_t st = op.stride[ax];
    cp_.resize(static_cast<std::size_t>(n));
    dp_.resize(static_cast<std::size_t>(n));
    std::array<int, Dim> i{};  // index of the line start (i[ax] = 0)
    const std::size_t lines = op.size / static_cast<std::size_t>(n);
    for (std::size_t l = 0; l < lines; ++l) {
      int par = 0;
      std::size_t c0 = 0;
      for (int a = 0; a < Dim; ++a) {
        c0 += static_cast<std::size_t>(i[a]) * op.stride[a];
        if (a != ax) par += i[a];
      }
      if (par % 2 == colour) {
        // forward sweep
        double prev_c = 0.0, prev_d = 0.0;
        for (int k = 0; k < n; ++k) {
          const std::size_t c = c0 + static_cast<std::size_t>(k) * st;
          double rhs = b[c], lower = 0.0, upper = 0.0, diag = op.diag[c];
          if (op.active[c]) {
            for (int a = 0; a < Dim; ++a) {
              if (a == ax) continue;
              const std::size_t sa = op.stride[a];
              if (i[a] > 0) rhs += op.t[a][c - sa] * x[c - sa];
              if (i[a] + 1 < op.n[a]) rhs += op.t[a][c] * x[c + sa];
            }
            if (k > 0) lower = -op.t[ax][c - st];
            if (k + 1 < n) upper = -op.t[ax][c];
          }
          const double denom = diag - lower * prev_c;
          prev_c = upper / denom;
          prev_d = (rhs - lower * prev_d) / denom;
          cp_[static_cast<std::size_t>(k)] = prev_c;
          dp_[static_cast<std::size_t>(k)] = prev_d;
        }
        double next = 0.0;
        for (int k = n - 1; k >= 0; --k) {
          const std::size_t c = c0 + static_cast<std::size_t>(k) * st;
          next = dp_[static_cast<std::size_t>(k)] - cp_[static_cast<std::size_t>(k)] * next;
          x[c] = next;
        }
      }
      for (int a = 0; a < Dim; ++a) {  // odometer over the other axes
        if (a == ax) continue;
        if (++i[a] < op.n[a]) break;
        i[a] = 0;
      }
    }
  }

  void smooth(Level& L, bool forward) {
    if (!L.line) {
      for (int s = 0; s < opt_.smoothing; ++s) {
        smooth_colour(L.op, L.b.data(), L.x.data(), forward ? 0 : 1);
        smooth_colour(L.op, L.b.data(), L.x.data(), forward ? 1 : 0);
      }
      return;
    }
    for (int s = 0; s < opt_.smoothing; ++s) {
      if (forward) {
        for (int a = 0; a < Dim; ++a)
          if (L.op.n[a] >= 2) {
            smooth_lines(L.op, L.b.data(), L.x.data(), a, 0);
            smooth_lines(L.op, L.b.data(), L.x.data(), a, 1);
          }
      } else {
        for (int a = Dim - 1; a >= 0; --a)
          if (L.op.n[a] >= 2) {
            smooth_lines(L.op, L.b.data(), L.x.data(), a, 1);
            smooth_lines(L.op, L.b.data(), L.x.data(), a, 0);
          }
      }
    }
  }

  void vcycle(std::size_t l) {
    Level& L = levels_[l];
    if (l + 1 == levels_.size()) {
      Eigen::Map<const Eigen::VectorXd> b(L.b.data(), static_cast<Eigen::Index>(L.b.size()));
      Eigen::Map<Eigen::VectorXd> x(L.x.data(), static_cast<Eigen::Index>(L.x.size()));
      x = coarse_solver_->solve(b);
      for (std::size_t c = 0; c < L.op.size; ++c)
        if (!L.op.active[c]) L.x[c] = (l == 0) ? L.b[c] : 0.0;
      return;
    }
    smooth(L, true);
    L.op.residual(L.x.data(), L.b.data(), L.r.data());
    Level& C = levels_[l + 1];
    std::fill(C.b.begin(), C.b.end(), 0.0);
    std::fill(C.x.begin(), C.x.end(), 0.0);
    for (std::size_t c = 0; c < L.op.size; ++c)
      if (L.op.active[c]) C.b[L.parent[c]] += L.r[c];
    vcycle(l + 1);
    for (std::size_t c = 0; c < L.op.size; ++c)
      if (L.op.active[c]) L.x[c] += C.x[L.parent[c]];
    smooth(L, false);
  }

  Options opt_;
  std::vector<Level> levels_;
  std::vector<double> cp_, dp_;
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> coarse_solver_;
};

}  // namespace sinkhole::darcy
