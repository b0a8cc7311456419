#pragma once
// Grid<Coord>: a structured, cell-centred finite-volume grid in the native coordinates of Coord
// (Cartesian<2>, Cartesian<3>, Polar, Axisymmetric). Each axis has its own (possibly non-uniform)
// list of cell edges. Cells are numbered with axis 0 fastest: c = i0 + n0 * (i1 + n1 * i2).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "../core/coordinates.hpp"
#include "../core/error.hpp"

namespace sinkhole::darcy {

/// A side of the grid box: axis a, low (high = false) or high end.
struct Side {
  int axis = 0;
  bool high = false;
  constexpr int id() const { return 2 * axis + (high ? 1 : 0); }
  friend constexpr bool operator==(Side, Side) = default;
};

/// Edges of n equal cells on [lo, hi].
inline std::vector<double> uniform_edges(double lo, double hi, int n) {
  require(n >= 1, "uniform_edges: need at least one cell");
  require(hi > lo, "uniform_edges: hi must exceed lo");
  std::vector<double> e(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) e[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / n;
  e.back() = hi;
  return e;
}

/// Edges of n cells on [lo, hi] whose widths grow geometrically by `ratio` from lo to hi
/// (ratio > 1: fine near lo, e.g. near the pipe surface).
inline std::vector<double> graded_edges(double lo, double hi, int n, double ratio) {
  require(n >= 1, "graded_edges: need at least one cell");
  require(hi > lo, "graded_edges: hi must exceed lo");
  require(ratio > 0, "graded_edges: ratio must be > 0");
  if (std::abs(ratio - 1.0) < 1e-14) return uniform_edges(lo, hi, n);
  std::vector<double> e(static_cast<std::size_t>(n) + 1);
  const double total = (std::pow(ratio, n) - 1.0) / (ratio - 1.0);
  double w = (hi - lo) / total, x = lo;
  for (int i = 0; i < n; ++i) {
    e[static_cast<std::size_t>(i)] = x;
    x += w;
    w *= ratio;
  }
  e[static_cast<std::size_t>(n)] = hi;
  return e;
}

/// Edges on [lo, hi] with uniform cells of width about h in [fine_lo, fine_hi] (the count is
/// rounded up so that they fit exactly) and cells growing geometrically by `ratio` (>= 1) from
/// there out to lo and hi. For grids fine near a defect.
inline std::vector<double> refined_edges(double lo, double hi, double fine_lo, double fine_hi, double h,
                                         double ratio) {
  require(hi > lo, "refined_edges: hi must exceed lo");
  require(h > 0 && ratio >= 1.0, "refined_edges: need h > 0 and ratio >= 1");
  fine_lo = std::max(lo, fine_lo);
  fine_hi = std::min(hi, fine_hi);
  require(fine_hi > fine_lo, "refined_edges: the fine interval must overlap [lo, hi]");
  const int nf = std::max(1, static_cast<int>(std::ceil((fine_hi - fine_lo) / h - 1e-9)));
  const double hf = (fine_hi - fine_lo) / nf;
  std::vector<double> left, e;
  for (double x = fine_lo, w = hf; x > lo;) {
    w *= ratio;
    if (x - 1.5 * w <= lo) {
      left.push_back(lo);
      break;
    }
    x -= w;
    left.push_back(x);
  }
  e.assign(left.rbegin(), left.rend());
  for (int i = 0; i <= nf; ++i) e.push_back(i == nf ? fine_hi : fine_lo + hf * i);
  for (double x = fine_hi, w = hf; x < hi;) {
    w *= ratio;
    if (x + 1.5 * w >= hi) {
      e.push_back(hi);
      break;
    }
    x += w;
    e.push_back(x);
  }
  return e;
}

template <class Coord>
class Grid {
public:
  static constexpr int dim = Coord::dim;
  static constexpr int space_dim = Coord::space_dim;
  using Point = typename Coord::Point;
  using Index = std::array<int, dim>;
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  /// A grid from the cell edges of each axis (strictly increasing, >= 2 edges per axis).
  Grid(Coord coord, std::array<std::vector<double>, dim> edges)
      : coord_(std::move(coord)), edges_(std::move(edges)) {
    Point lo{}, hi{};
    std::size_t total = 1;
    for (int a = 0; a < dim; ++a) {
      const auto& e = edges_[a];
      require(e.size() >= 2, std::string("Grid: axis ") + Coord::axis_name(a) + " needs at least one cell");
      for (std::size_t i = 1; i < e.size(); ++i)
        require(e[i] > e[i - 1] && std::isfinite(e[i]),
                std::string("Grid: edges of axis ") + Coord::axis_name(a) + " must be finite and strictly increasing");
      n_[a] = static_cast<int>(e.size() - 1);
      lo[a] = e.front();
      hi[a] = e.back();
      stride_[a] = total;
      total *= static_cast<std::size_t>(n_[a]);
      centres_[a].resize(e.size() - 1);
      for (std::size_t i = 0; i + 1 < e.size(); ++i) centres_[a][i] = 0.5 * (e[i] + e[i + 1]);
      double wmin = e[1] - e[0], wmax = wmin;
      for (std::size_t i = 1; i + 1 < e.size(); ++i) {
        wmin = std::min(wmin, e[i + 1] - e[i]);
        wmax = std::max(wmax, e[i + 1] - e[i]);
      }
      uniform_[a] = (wmax - wmin) <= 1e-10 * wmax;
      inv_span_[a] = n_[a] / (e.back() - e.front());
      lo_[a] = e.front();
      hi_[a] = e.back();
    }
    all_uniform_ = std::all_of(uniform_.begin(), uniform_.end(), [](bool u) { return u; });
    coord_.validate_box(lo, hi);
    size_ = total;
    volume_.resize(size_);
    for (std::size_t c = 0; c < size_; ++c) volume_[c] = coord_.volume(cell_lo(c), cell_hi(c));
  }

  /// n[a] equal cells per axis on the box [lo, hi].
  static Grid uniform(Coord coord, const Point& lo, const Point& hi, const Index& n) {
    std::array<std::vector<double>, dim> e;
    for (int a = 0; a < dim; ++a) e[a] = uniform_edges(lo[a], hi[a], n[a]);
    return Grid(std::move(coord), std::move(e));
  }

  const Coord& coord() const { return coord_; }
  std::size_t size() const { return size_; }
  int cells(int a) const { return n_[a]; }
  const Index& shape() const { return n_; }
  std::size_t stride(int a) const { return stride_[a]; }
  const std::vector<double>& edges(int a) const { return edges_[a]; }
  const std::vector<double>& centres(int a) const { return centres_[a]; }
  bool is_uniform(int a) const { return uniform_[a]; }
  double width(int a, int i) const { return edges_[a][i + 1] - edges_[a][i]; }

  std::size_t index(const Index& i) const {
    std::size_t c = 0;
    for (int a = 0; a < dim; ++a) c += static_cast<std::size_t>(i[a]) * stride_[a];
    return c;
  }
  Index unravel(std::size_t c) const {
    Index i{};
    for (int a = 0; a < dim; ++a) {
      i[a] = static_cast<int>(c % static_cast<std::size_t>(n_[a]));
      c /= static_cast<std::size_t>(n_[a]);
    }
    return i;
  }
  int index_along(std::size_t c, int a) const {
    return static_cast<int>((c / stride_[a]) % static_cast<std::size_t>(n_[a]));
  }

  Point cell_centre(std::size_t c) const {
    const Index i = unravel(c);
    Point p{};
    for (int a = 0; a < dim; ++a) p[a] = centres_[a][i[a]];
    return p;
  }
  Point cell_lo(std::size_t c) const {
    const Index i = unravel(c);
    Point p{};
    for (int a = 0; a < dim; ++a) p[a] = edges_[a][i[a]];
    return p;
  }
  Point cell_hi(std::size_t c) const {
    const Index i = unravel(c);
    Point p{};
    for (int a = 0; a < dim; ++a) p[a] = edges_[a][i[a] + 1];
    return p;
  }
  double cell_volume(std::size_t c) const { return volume_[c]; }
  const std::vector<double>& volumes() const { return volume_; }
  Vec<space_dim> cell_centre_cartesian(std::size_t c) const { return coord_.to_cartesian(cell_centre(c)); }

  /// Native point at the centre of the face of cell c on side s.
  Point face_centre(std::size_t c, Side s) const {
    Point p = cell_centre(c);
    const int i = index_along(c, s.axis);
    p[s.axis] = edges_[s.axis][i + (s.high ? 1 : 0)];
    return p;
  }
  /// Area of the face of cell c on side s (per unit depth in 2D).
  double face_area(std::size_t c, Side s) const {
    const int i = index_along(c, s.axis);
    return coord_.face_area(s.axis, edges_[s.axis][i + (s.high ? 1 : 0)], cell_lo(c), cell_hi(c));
  }
  bool on_boundary(std::size_t c, Side s) const {
    const int i = index_along(c, s.axis);
    return s.high ? i == n_[s.axis] - 1 : i == 0;
  }
  /// The cells adjacent to side s (the boundary faces of that side), in index order.
  std::vector<std::size_t> boundary_cells(Side s) const {
    std::vector<std::size_t> out;
    for (std::size_t c = 0; c < size_; ++c)
      if (on_boundary(c, s)) out.push_back(c);
    return out;
  }

  /// The cell holding native point p, or npos when p is outside the grid. A point on an interior
  /// edge belongs to the upper cell; on the upper boundary edge to the last cell.
  std::size_t locate_native(const Point& p) const {
    if constexpr (!std::is_same_v<Coord, Polar>)
      if (all_uniform_) return locate_uniform(p);
    std::size_t c = 0;
    for (int a = 0; a < dim; ++a) {
      const auto& e = edges_[a];
      double x = p[a];
      if constexpr (std::is_same_v<Coord, Polar>) {
        if (a == 1) {  // bring theta into [theta0, theta0 + 2 pi)
          const double two_pi = 2.0 * constants::pi;
          x = e.front() + std::fmod(std::fmod(x - e.front(), two_pi) + two_pi, two_pi);
        }
      }
      if (!(x >= e.front() && x <= e.back())) return npos;
      int i;
      if (uniform_[a]) {
        i = static_cast<int>((x - e.front()) * inv_span_[a]);  // a multiply: the two checks below fix the rounding
        i = std::clamp(i, 0, n_[a] - 1);
        if (x < e[i]) --i;
        else if (i + 1 < n_[a] && x >= e[i + 1]) ++i;
      } else {
        i = static_cast<int>(std::upper_bound(e.begin(), e.end(), x) - e.begin()) - 1;
        i = std::clamp(i, 0, n_[a] - 1);
      }
      c += static_cast<std::size_t>(i) * stride_[a];
    }
    return c;
  }
  /// The cell holding Cartesian point x (Polar: about the centre; Axisymmetric: r = distance to
  /// the axis), or npos.
  std::size_t locate(const Vec<space_dim>& x) const { return locate_native(coord_.from_cartesian(x)); }

private:
  // locate_native on a grid uniform along every axis (the per-grain-per-step path of the drag):
  // plain arrays and no per-axis branch on the spacing (BM_drag 0.093 -> 0.073 ms)
  std::size_t locate_uniform(const Point& p) const {
    std::size_t c = 0;
    for (int a = 0; a < dim; ++a) {
      const double x = p[a];
      if (!(x >= lo_[a] && x <= hi_[a])) return npos;
      const double* e = edges_[a].data();
      int i = std::min(static_cast<int>((x - lo_[a]) * inv_span_[a]), n_[a] - 1);  // the checks fix the rounding
      if (x < e[i]) --i;
      else if (i + 1 < n_[a] && x >= e[i + 1]) ++i;
      c += static_cast<std::size_t>(i) * stride_[a];
    }
    return c;
  }

  Coord coord_;
  std::array<std::vector<double>, dim> edges_;
  std::array<std::vector<double>, dim> centres_;
  Index n_{};
  std::array<std::size_t, dim> stride_{};
  std::array<bool, dim> uniform_{};
  std::array<double, dim> inv_span_{};  // cells per metre along each axis (uniform axes)
  std::array<double, dim> lo_{}, hi_{};  // the first and last edge of each axis
  bool all_uniform_ = false;
  std::size_t size_ = 0;
  std::vector<double> volume_;
};

}  // namespace sinkhole::darcy
