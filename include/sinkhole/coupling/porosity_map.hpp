#pragma once
// PorosityMap<Coord>: grains -> cell porosity (Appendix B: n = 1 - V_solid / V_total).
//
// Methods (PorosityMethod):
//  exact              Cartesian<2>: disk ∩ cell rectangle, exact; Cartesian<3>: sphere ∩ cell box,
//                     exact for a sphere inside a cell or cut by one plane, otherwise the exact
//                     slice area integrated by Gauss–Legendre (about 1e-12 relative, overlap.hpp).
//                     Polar and Axisymmetric cells are not boxes: `exact` falls back to
//                     `subsampled` there (with the configured sample count).
//  subsampled         each grain's bounding cube (square) is cut into subsamples^Dim lattice cubes;
//                     each cube meeting the grain gives one point (its centre) weighted by the exact
//                     volume (area) of cube ∩ grain; the points are mapped to native coordinates by
//                     the grid's Cartesian mapping and binned into their cells. Any coordinate
//                     system; the grain's volume is exact, the cell faces are resolved to
//                     d_p / subsamples (measured errors in tests/coupling/test_porosity_map.cpp).
//  measurement_sphere the thesis's measurement sphere (Appendix B, as PFC's): a sphere (disk in 2D)
//                     of radius R_m centred on each cell centre; V_solid = sum of the exact
//                     grain ∩ sphere lens volumes, V_total = the part of the sphere inside the
//                     fluid domain (exact for Cartesian boxes, sub-sampled otherwise). R_m defaults
//                     to the radius of the sphere (disk) of the cell's volume (area):
//                     R_m = (3 V_cell / 4 pi)^(1/3) (2D: sqrt(A_cell / pi)).
//
// Periodic Cartesian axes (`periodic`): a grain crossing the grid's side also fills the cells of
// its image on the opposite side (the grid's extent is the period). Axisymmetric (3D DEM in a
// wedge of angle `wedge_angle` about the vertical axis): a grain maps to (r, z), so a grain beyond
// a periodic wedge side counts like its image; the solid volume of a ring cell is compared with
// the cell's share V_cell * wedge_angle / (2 pi).
//
// 2D (Cartesian<2>, Polar): the areal voidage n_2D = 1 - A_solid / A_cell (disk areas) is
// converted to a 3D porosity by `conversion` (voidage.hpp; Kawaguchi et al. 1998 by default).
//
// Every cell also gets solid_by_centre: the sum of the (sphere) volumes of the grains whose
// centre lies in it -- the Darcy-consistent closure shares each cell's seepage force with these.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "../core/coordinates.hpp"
#include "../core/error.hpp"
#include "../darcy/grid.hpp"
#include "../dem/particles.hpp"
#include "overlap.hpp"
#include "voidage.hpp"

namespace sinkhole::coupling {

enum class PorosityMethod { exact, subsampled, measurement_sphere };

inline const char* name(PorosityMethod m) {
  switch (m) {
    case PorosityMethod::exact: return "exact";
    case PorosityMethod::subsampled: return "subsampled";
    case PorosityMethod::measurement_sphere: return "measurement-sphere";
  }
  return "";
}

template <int GridDim>
struct PorositySettings {
  PorosityMethod method = PorosityMethod::exact;
  int subsamples = 8;                     // points per grain diameter (subsampled, and the fallback)
  double measurement_radius = 0.0;        // m; 0 = equal-volume sphere of each cell
  VoidageConversion conversion = VoidageConversion::kawaguchi_1998;  // 2D only
  std::array<bool, GridDim> periodic{};   // Cartesian grids: periodic axes (period = grid extent)
  double wedge_angle = 2.0 * constants::pi;  // Axisymmetric: azimuthal extent of the DEM wedge (rad)
  double wedge_mid_azimuth = 0.0;         // Axisymmetric: where measurement spheres are placed (rad)
  int threads = 1;                        // OpenMP threads of the exact map (results independent of it)

  void validate() const {
    require(threads >= 1, "PorositySettings: threads must be >= 1, got " + std::to_string(threads));
    require(subsamples >= 2 && subsamples <= 64, "PorositySettings: subsamples must be in [2, 64], got " +
                                                      std::to_string(subsamples));
    require(measurement_radius >= 0.0 && std::isfinite(measurement_radius),
            "PorositySettings: measurement_radius must be >= 0 (0 = automatic)");
    require(wedge_angle > 0.0 && wedge_angle <= 2.0 * constants::pi + 1e-12,
            "PorositySettings: wedge_angle must be in (0, 2 pi]");
  }
};

/// The result of one porosity map.
struct PorosityField {
  std::vector<double> porosity;         // 3D porosity per cell (raw; 1 in an empty cell, >= 0)
  std::vector<double> areal_voidage;    // 2D only: n_2D per cell (empty in 3D)
  std::vector<double> solid_by_centre;  // m^3 (sphere volumes) of the grains centred in each cell
  std::vector<double> solid;            // solid volume (3D; 2D: area per unit depth) in each cell
  std::size_t grains_outside = 0;       // grains whose centre lies outside the grid
  std::size_t overfull_cells = 0;       // cells where overlaps made V_solid > V_cell (n set to 0)
};

template <class Coord>
class PorosityMap {
public:
  static constexpr int grid_dim = Coord::dim;
  static constexpr int Dim = Coord::space_dim;  // DEM dimension
  static constexpr bool is_cartesian = std::is_same_v<Coord, Cartesian<Dim>>;
  static constexpr bool is_axisymmetric = std::is_same_v<Coord, Axisymmetric>;
  using Settings = PorositySettings<grid_dim>;

  explicit PorosityMap(const darcy::Grid<Coord>& grid, Settings s = {}) : grid_(&grid), s_(s) {
    s_.validate();
    if constexpr (!is_cartesian)
      for (bool p : s_.periodic) require(!p, "PorosityMap: periodic axes are for Cartesian grids only");
    build_samples();
  }

  const Settings& settings() const { return s_; }
  const darcy::Grid<Coord>& grid() const { return *grid_; }

  /// The effective bulk volume of cell c the solid is compared with (m^3; 2D: m^2 per m).
  double bulk_volume(std::size_t c) const {
    if constexpr (is_axisymmetric) return grid_->cell_volume(c) * s_.wedge_angle / (2.0 * constants::pi);
    else return grid_->cell_volume(c);
  }

  /// Maps the grains onto the cells.
  void map(const dem::Particles<Dim>& p, PorosityField& out) const {
    const std::size_t N = grid_->size();
    out.solid.assign(N, 0.0);
    out.solid_by_centre.assign(N, 0.0);
    out.grains_outside = 0;
    out.overfull_cells = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::size_t c = grid_->locate(wrap(p.position[i]));
      if (c == darcy::Grid<Coord>::npos) ++out.grains_outside;
      else out.solid_by_centre[c] += dem::sphere_volume(p.radius[i]);
    }
    PorosityMethod m = s_.method;
    if constexpr (!is_cartesian)
      if (m == PorosityMethod::exact) m = PorosityMethod::subsampled;
    if (m == PorosityMethod::measurement_sphere) {
      measurement_spheres(p, out);
      return;
    }
    if (m == PorosityMethod::exact) {
      if constexpr (is_cartesian) exact(p, out.solid);
    } else {
      subsampled(p, out.solid);
    }
    finish(out, nullptr);
  }
  PorosityField map(const dem::Particles<Dim>& p) const {
    PorosityField f;
    map(p, f);
    return f;
  }

private:
  const darcy::Grid<Coord>* grid_;
  Settings s_;
  std::vector<Vec<Dim>> unit_pts_;  // sample points in the unit ball
  std::vector<double> unit_wt_;     // weight per point (fraction of the grain)

  // Grain "solid measure": a sphere's volume in 3D, a disk's area in 2D (areal voidage).
  static double solid_measure(double r) {
    if constexpr (Dim == 3) return 4.0 / 3.0 * constants::pi * r * r * r;
    else return constants::pi * r * r;
  }

  // The unit ball cut into the cubes (squares) of an m^Dim lattice: one point per cube that meets
  // the ball, at the cube's centre, weighted by the EXACT volume (area) of cube ∩ ball, so the
  // grain's outline is exact and only the cell faces are resolved to the lattice spacing 2r/m.
  void build_samples() {
    const int m = s_.subsamples;
    unit_pts_.clear();
    unit_wt_.clear();
    const double h = 2.0 / m;
    double total = 0.0;
    if constexpr (Dim == 3) {
      for (int a = 0; a < m; ++a)
        for (int b = 0; b < m; ++b)
          for (int c = 0; c < m; ++c) {
            const std::array<double, 3> lo = {-1.0 + a * h, -1.0 + b * h, -1.0 + c * h};
            const std::array<double, 3> hi = {lo[0] + h, lo[1] + h, lo[2] + h};
            const double w = sphere_box_volume({0.0, 0.0, 0.0}, 1.0, lo, hi);
            if (w <= 0.0) continue;
            unit_pts_.push_back(Vec<3>(lo[0] + 0.5 * h, lo[1] + 0.5 * h, lo[2] + 0.5 * h));
            unit_wt_.push_back(w);
            total += w;
          }
    } else {
      for (int a = 0; a < m; ++a)
        for (int b = 0; b < m; ++b) {
          const double x0 = -1.0 + a * h, y0 = -1.0 + b * h;
          const double w = circle_rect_area(0.0, 0.0, 1.0, x0, x0 + h, y0, y0 + h);
          if (w <= 0.0) continue;
          unit_pts_.push_back(Vec<2>(x0 + 0.5 * h, y0 + 0.5 * h));
          unit_wt_.push_back(w);
          total += w;
        }
    }
    for (double& w : unit_wt_) w /= total;  // fractions of the grain (sum exactly 1)
  }

  // Periodic wrap of a Cartesian point into the grid (Cartesian grids only).
  Vec<Dim> wrap(Vec<Dim> x) const {
    if constexpr (is_cartesian) {
      for (int a = 0; a < Dim; ++a)
        if (s_.periodic[a]) {
          const double lo = grid_->edges(a).front(), L = grid_->edges(a).back() - lo;
          x[a] = lo + std::fmod(std::fmod(x[a] - lo, L) + L, L);
        }
    }
    return x;
  }

  static int axis_index(const std::vector<double>& e, double x) {
    const int i = static_cast<int>(std::upper_bound(e.begin(), e.end(), x) - e.begin()) - 1;
    return std::clamp(i, 0, static_cast<int>(e.size()) - 2);
  }

  // Exact overlap on Cartesian boxes, with periodic images, in three passes so that threads
  // change nothing: the slots of every grain (cells its images' boxes span) are counted, their
  // overlaps computed in parallel (the costly part: sphere_box_volume), then added in grain
  // order -- the order of a serial loop.
  void exact(const dem::Particles<Dim>& p, std::vector<double>& solid) const {
    const std::size_t n = p.size();
    std::vector<std::size_t> start(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t k = 0;
      for_each_image(p, i, [&](const Vec<Dim>& x, double r) {
        std::array<int, Dim> i0{}, i1{};
        if (!cell_range(x, r, i0, i1)) return;
        std::size_t m = 1;
        for (int a = 0; a < Dim; ++a) m *= static_cast<std::size_t>(i1[a] - i0[a] + 1);
        k += m;
      });
      start[i + 1] = start[i] + k;
    }
    std::vector<std::size_t> cell(start[n]);
    std::vector<double> vol(start[n]);
    const std::ptrdiff_t nn = static_cast<std::ptrdiff_t>(n);
#ifdef _OPENMP
#pragma omp parallel for num_threads(s_.threads) if(s_.threads > 1 && n > 256) schedule(dynamic, 64)
#endif
    for (std::ptrdiff_t si = 0; si < nn; ++si) {
      const std::size_t i = static_cast<std::size_t>(si);
      std::size_t q = start[i];
      for_each_image(p, i, [&](const Vec<Dim>& x, double r) {
        q = static_cast<std::size_t>(add_exact(x, r, cell.data() + q, vol.data() + q) - vol.data());
      });
    }
    for (std::size_t q = 0; q < vol.size(); ++q)
      if (vol[q] > 0.0) solid[cell[q]] += vol[q];
  }

  // Grain i at its wrapped position and at its images across the periodic axes it crosses.
  template <class F>
  void for_each_image(const dem::Particles<Dim>& p, std::size_t i, F&& f) const {
    const double r = p.radius[i];
    const Vec<Dim> x0 = wrap(p.position[i]);
    // images: shifts of 0 or +-L along periodic axes the grain crosses
    std::array<std::array<double, 2>, Dim> shifts{};
    std::array<int, Dim> nshift{};
    for (int a = 0; a < Dim; ++a) {
      shifts[a][0] = 0.0;
      nshift[a] = 1;
      if (s_.periodic[a]) {
        const double lo = grid_->edges(a).front(), hi = grid_->edges(a).back(), L = hi - lo;
        if (x0[a] - r < lo) shifts[a][nshift[a]++] = L;
        else if (x0[a] + r > hi) shifts[a][nshift[a]++] = -L;
      }
    }
    int total = 1;
    for (int a = 0; a < Dim; ++a) total *= nshift[a];
    for (int k = 0; k < total; ++k) {
      Vec<Dim> x = x0;
      int rem = k;
      for (int a = 0; a < Dim; ++a) {
        x[a] += shifts[a][rem % nshift[a]];
        rem /= nshift[a];
      }
      f(x, r);
    }
  }

  // The cell index box [i0, i1] the grain's bounding box spans; false when it misses the grid.
  bool cell_range(const Vec<Dim>& x, double r, std::array<int, Dim>& i0, std::array<int, Dim>& i1) const {
    for (int a = 0; a < Dim; ++a) {
      const auto& e = grid_->edges(a);
      if (x[a] + r <= e.front() || x[a] - r >= e.back()) return false;
      i0[a] = axis_index(e, x[a] - r);
      i1[a] = axis_index(e, x[a] + r);
    }
    return true;
  }

  // The overlaps of the grain (x, r) with the cells of its box, written to cell / vol in loop
  // order; returns the end of what was written.
  double* add_exact(const Vec<Dim>& x, double r, std::size_t* cell, double* vol) const {
    std::array<int, Dim> i0{}, i1{};
    if (!cell_range(x, r, i0, i1)) return vol;
    if constexpr (Dim == 3) {
      for (int k = i0[2]; k <= i1[2]; ++k)
        for (int j = i0[1]; j <= i1[1]; ++j)
          for (int ii = i0[0]; ii <= i1[0]; ++ii) {
            const std::array<double, 3> lo = {grid_->edges(0)[ii], grid_->edges(1)[j], grid_->edges(2)[k]};
            const std::array<double, 3> hi = {grid_->edges(0)[ii + 1], grid_->edges(1)[j + 1], grid_->edges(2)[k + 1]};
            *cell++ = grid_->index({ii, j, k});
            *vol++ = sphere_box_volume({x[0], x[1], x[2]}, r, lo, hi);
          }
    } else {
      for (int j = i0[1]; j <= i1[1]; ++j)
        for (int ii = i0[0]; ii <= i1[0]; ++ii) {
          *cell++ = grid_->index({ii, j});
          *vol++ = circle_rect_area(x[0], x[1], r, grid_->edges(0)[ii], grid_->edges(0)[ii + 1], grid_->edges(1)[j],
                                    grid_->edges(1)[j + 1]);
        }
    }
    return vol;
  }

  void subsampled(const dem::Particles<Dim>& p, std::vector<double>& solid) const {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double r = p.radius[i];
      const double w = solid_measure(r);
      for (std::size_t k = 0; k < unit_pts_.size(); ++k) {
        const std::size_t c = grid_->locate(wrap(p.position[i] + r * unit_pts_[k]));
        if (c != darcy::Grid<Coord>::npos) solid[c] += w * unit_wt_[k];
      }
    }
  }

  // Cartesian position of cell c's centre (Axisymmetric: at the wedge's mid azimuth).
  Vec<Dim> centre(std::size_t c) const {
    if constexpr (is_axisymmetric) {
      const auto q = grid_->cell_centre(c);
      const auto& ax = grid_->coord().axis;
      return Vec<3>(ax[0] + q[0] * std::cos(s_.wedge_mid_azimuth), ax[1] + q[0] * std::sin(s_.wedge_mid_azimuth), q[1]);
    } else {
      return grid_->cell_centre_cartesian(c);
    }
  }

  double measurement_radius(std::size_t c) const {
    if (s_.measurement_radius > 0.0) return s_.measurement_radius;
    const double v = bulk_volume(c);
    if constexpr (Dim == 3) return std::cbrt(3.0 * v / (4.0 * constants::pi));
    else return std::sqrt(v / constants::pi);
  }

  // Part of the measurement sphere (centre x, radius R) inside the fluid domain.
  double sphere_in_domain(const Vec<Dim>& x, double R) const {
    if constexpr (is_cartesian) {
      std::array<double, Dim> lo{}, hi{};
      for (int a = 0; a < Dim; ++a) {
        lo[a] = s_.periodic[a] ? -1e300 : grid_->edges(a).front();
        hi[a] = s_.periodic[a] ? 1e300 : grid_->edges(a).back();
      }
      if constexpr (Dim == 3) return sphere_box_volume({x[0], x[1], x[2]}, R, lo, hi);
      else return circle_rect_area(x[0], x[1], R, lo[0], hi[0], lo[1], hi[1]);
    } else {
      double in = 0.0;
      for (std::size_t k = 0; k < unit_pts_.size(); ++k)
        if (grid_->locate(x + R * unit_pts_[k]) != darcy::Grid<Coord>::npos) in += unit_wt_[k];
      return solid_measure(R) * in;
    }
  }

  void measurement_spheres(const dem::Particles<Dim>& p, PorosityField& out) const {
    const std::size_t N = grid_->size();
    double rmax = 0.0, Rmax = 0.0;
    for (double r : p.radius) rmax = std::max(rmax, r);
    std::vector<Vec<Dim>> xc(N);
    std::vector<double> Rm(N);
    for (std::size_t c = 0; c < N; ++c) {
      xc[c] = centre(c);
      Rm[c] = measurement_radius(c);
      Rmax = std::max(Rmax, Rm[c]);
    }
    // bin the grains (uniform hash, bin = Rmax + rmax)
    const double h = Rmax + rmax;
    auto key = [&](const Vec<Dim>& x) {
      std::array<long long, 3> k{0, 0, 0};
      for (int a = 0; a < Dim; ++a) k[a] = static_cast<long long>(std::floor(x[a] / h));
      return k;
    };
    auto hash = [](const std::array<long long, 3>& k) {
      return static_cast<std::size_t>((k[0] * 73856093LL) ^ (k[1] * 19349663LL) ^ (k[2] * 83492791LL));
    };
    std::unordered_map<std::size_t, std::vector<std::size_t>> bins;
    for (std::size_t i = 0; i < p.size(); ++i) bins[hash(key(wrap(p.position[i])))].push_back(i);
    std::vector<double> vtot(N);
    for (std::size_t c = 0; c < N; ++c) {
      vtot[c] = sphere_in_domain(xc[c], Rm[c]);
      // candidate images of the centre for periodic axes
      std::array<std::array<double, 3>, Dim> sh{};
      std::array<int, Dim> ns{};
      for (int a = 0; a < Dim; ++a) {
        ns[a] = 1;
        if constexpr (is_cartesian)
          if (s_.periodic[a]) {
            const double L = grid_->edges(a).back() - grid_->edges(a).front();
            sh[a] = {0.0, L, -L};
            ns[a] = 3;
          }
      }
      int total = 1;
      for (int a = 0; a < Dim; ++a) total *= ns[a];
      double vs = 0.0;
      for (int q = 0; q < total; ++q) {
        Vec<Dim> y = xc[c];
        int rem = q;
        for (int a = 0; a < Dim; ++a) {
          y[a] += sh[a][rem % ns[a]];
          rem /= ns[a];
        }
        const auto k0 = key(y);
        const int span = 3;
        const int nz = Dim == 3 ? span : 1;
        for (int dz = 0; dz < nz; ++dz)
          for (int dy = 0; dy < span; ++dy)
            for (int dx = 0; dx < span; ++dx) {
              std::array<long long, 3> k = k0;
              k[0] += dx - 1;
              k[1] += dy - 1;
              if (Dim == 3) k[2] += dz - 1;
              const auto it = bins.find(hash(k));
              if (it == bins.end()) continue;
              for (std::size_t i : it->second) {
                const Vec<Dim> xi = wrap(p.position[i]);
                if (key(xi) != k) continue;  // hash collision
                const double d = (xi - y).norm();
                if constexpr (Dim == 3) vs += lens_volume(p.radius[i], Rm[c], d);
                else vs += lens_area(p.radius[i], Rm[c], d);
              }
            }
      }
      out.solid[c] = vtot[c] > 0.0 ? vs * bulk_volume(c) / vtot[c] : 0.0;
    }
    finish(out, &vtot);
  }

  void finish(PorosityField& out, const std::vector<double>*) const {
    const std::size_t N = grid_->size();
    out.porosity.assign(N, 1.0);
    if constexpr (Dim == 2) out.areal_voidage.assign(N, 1.0);
    else out.areal_voidage.clear();
    for (std::size_t c = 0; c < N; ++c) {
      const double V = bulk_volume(c);
      double n = 1.0 - out.solid[c] / V;
      if (n < 0.0) {
        n = 0.0;
        ++out.overfull_cells;
      }
      if constexpr (Dim == 2) {
        out.areal_voidage[c] = n;
        out.porosity[c] = porosity_3d_from_2d(n, s_.conversion);
      } else {
        out.porosity[c] = n;
      }
    }
  }
};

}  // namespace sinkhole::coupling
