#pragma once
// Coordinate systems as types (DESIGN section 3): Cartesian<Dim>, Polar (r, theta about the pipe
// centre, Eq. 7.14-7.16) and Axisymmetric (r, z about a vertical axis through a crown orifice).
//
// A coordinate type describes a structured "box" of native coordinates [lo, hi] and supplies what
// a finite-volume operator needs -- the cell volume, the area of a face normal to an axis, the
// scale (Lame) factor of each axis, the first-derivative coefficient of the non-conservative form
// (Eq. 7.14's (1/r) k dphi/dr) -- plus the map to Cartesian space for coupling with the DEM.
//
// Conventions:
//  - `dim` is the number of grid axes, `space_dim` the dimension of the Cartesian space the
//    coordinates map to. The last Cartesian component is "up" (gravity along -e_{space_dim-1}).
//  - Cartesian<2> and Polar measure volumes per unit depth out of the plane (m^2 = m^3 per m);
//    Axisymmetric measures the full revolution (2 pi rad), so fluxes are real m^3/s.
//  - Polar: x = cx + r cos(theta), y = cy + r sin(theta); theta from +x counter-clockwise, so the
//    pipe crown is theta = pi/2 (Eq. 7.16: v_x = v_r cos - v_theta sin, v_z = v_r sin + v_theta cos).
//  - Axisymmetric: axis 0 is r >= 0 (r = 0 is the symmetry axis), axis 1 is z (up); the axis
//    passes through (ax, ay) in the horizontal plane of 3D space. to_cartesian() returns the point
//    in the half-plane of azimuth 0 (+x side).
// Light header: Eigen/Core only.
#include <array>
#include <cmath>
#include <string>

#include "constants.hpp"
#include "error.hpp"
#include "vec.hpp"

namespace sinkhole {

template <int Dim>
struct Cartesian {
  static_assert(Dim == 2 || Dim == 3, "Cartesian<Dim> needs Dim = 2 or 3");
  static constexpr int dim = Dim;
  static constexpr int space_dim = Dim;
  using Point = std::array<double, Dim>;  // native coordinates (x, y[, z])

  static std::string name() { return Dim == 2 ? "Cartesian<2>" : "Cartesian<3>"; }
  static const char* axis_name(int a) { return a == 0 ? "x" : (a == 1 ? "y" : "z"); }

  /// Length per unit of coordinate a at p (Lame factor): 1 for every axis.
  double scale_factor(int /*a*/, const Point& /*p*/) const { return 1.0; }
  /// Coefficient c_a of c_a * k * dphi/dx_a in the expanded (non-conservative) Laplacian.
  double divergence_coefficient(int /*a*/, const Point& /*p*/) const { return 0.0; }
  /// Volume of the box [lo, hi] (per unit depth in 2D).
  double volume(const Point& lo, const Point& hi) const {
    double v = 1.0;
    for (int a = 0; a < Dim; ++a) v *= hi[a] - lo[a];
    return v;
  }
  /// Area of the face normal to axis a at x_a, spanning [lo, hi] in the other axes.
  double face_area(int a, double /*x_a*/, const Point& lo, const Point& hi) const {
    double s = 1.0;
    for (int b = 0; b < Dim; ++b)
      if (b != a) s *= hi[b] - lo[b];
    return s;
  }
  Vec<Dim> to_cartesian(const Point& p) const {
    Vec<Dim> x;
    for (int a = 0; a < Dim; ++a) x[a] = p[a];
    return x;
  }
  Point from_cartesian(const Vec<Dim>& x) const {
    Point p;
    for (int a = 0; a < Dim; ++a) p[a] = x[a];
    return p;
  }
  /// Native vector components v at native point p, as Cartesian components.
  Vec<Dim> vector_to_cartesian(const Point& /*p*/, const Point& v) const {
    Vec<Dim> out;
    for (int a = 0; a < Dim; ++a) out[a] = v[a];
    return out;
  }
  /// Native components at the Cartesian point x (inverse of vector_to_cartesian).
  Point vector_from_cartesian(const Vec<Dim>& /*x*/, const Vec<Dim>& v) const {
    Point out;
    for (int a = 0; a < Dim; ++a) out[a] = v[a];
    return out;
  }
  void validate_box(const Point& lo, const Point& hi) const {
    for (int a = 0; a < Dim; ++a)
      require(hi[a] > lo[a], std::string("Cartesian box: upper ") + axis_name(a) +
                                 " bound must exceed the lower bound");
  }
};

/// Polar (r, theta) about a centre (cx, cy): the 2D pipe grid of Fig. 7.3a.
struct Polar {
  static constexpr int dim = 2;
  static constexpr int space_dim = 2;
  using Point = std::array<double, 2>;  // (r, theta)
  Vec<2> centre = Vec<2>::Zero();

  Polar() = default;
  explicit Polar(const Vec<2>& c) : centre(c) {}

  static std::string name() { return "Polar"; }
  static const char* axis_name(int a) { return a == 0 ? "r" : "theta"; }

  double scale_factor(int a, const Point& p) const { return a == 0 ? 1.0 : p[0]; }
  // Eq. 7.14: (1/r) k_r dphi/dr is the extra term of the expanded radial operator.
  double divergence_coefficient(int a, const Point& p) const { return a == 0 ? 1.0 / p[0] : 0.0; }
  double volume(const Point& lo, const Point& hi) const {
    return 0.5 * (hi[0] * hi[0] - lo[0] * lo[0]) * (hi[1] - lo[1]);
  }
  double face_area(int a, double x_a, const Point& lo, const Point& hi) const {
    return a == 0 ? x_a * (hi[1] - lo[1]) : (hi[0] - lo[0]);
  }
  Vec<2> to_cartesian(const Point& p) const {
    return centre + p[0] * Vec<2>(std::cos(p[1]), std::sin(p[1]));
  }
  /// theta in (-pi, pi]; grids with theta beyond that range are handled by Grid::locate.
  Point from_cartesian(const Vec<2>& x) const {
    const Vec<2> d = x - centre;
    return {d.norm(), std::atan2(d[1], d[0])};
  }
  // Eq. 7.16 (with v = -k grad(phi), ERRATA E22, applied by the caller).
  Vec<2> vector_to_cartesian(const Point& p, const Point& v) const {
    const double c = std::cos(p[1]), s = std::sin(p[1]);
    return Vec<2>(v[0] * c - v[1] * s, v[0] * s + v[1] * c);
  }
  Point vector_from_cartesian(const Vec<2>& x, const Vec<2>& v) const {
    const Vec<2> d = x - centre;
    const double r = d.norm();
    const double c = r > 0 ? d[0] / r : 1.0, s = r > 0 ? d[1] / r : 0.0;
    return {v[0] * c + v[1] * s, -v[0] * s + v[1] * c};
  }
  void validate_box(const Point& lo, const Point& hi) const {
    require(lo[0] > 0.0, "Polar grid: the inner radius (the pipe radius) must be > 0");
    require(hi[0] > lo[0], "Polar grid: r_out must exceed r_pipe");
    require(hi[1] > lo[1], "Polar grid: theta1 must exceed theta0");
    require(hi[1] - lo[1] <= 2.0 * constants::pi + 1e-12,
            "Polar grid: the theta range must not exceed 2 pi");
  }
};

/// Axisymmetric (r, z) about the vertical axis through (ax, ay): full revolution volumes.
struct Axisymmetric {
  static constexpr int dim = 2;
  static constexpr int space_dim = 3;
  using Point = std::array<double, 2>;  // (r, z)
  Vec<2> axis = Vec<2>::Zero();         // (x, y) of the symmetry axis

  Axisymmetric() = default;
  explicit Axisymmetric(const Vec<2>& a) : axis(a) {}

  static std::string name() { return "Axisymmetric"; }
  static const char* axis_name(int a) { return a == 0 ? "r" : "z"; }

  double scale_factor(int /*a*/, const Point& /*p*/) const { return 1.0; }
  // (1/r) d/dr (r k dphi/dr) = k d2phi/dr2 + (dk/dr)(dphi/dr) + (1/r) k dphi/dr.
  double divergence_coefficient(int a, const Point& p) const { return a == 0 ? 1.0 / p[0] : 0.0; }
  double volume(const Point& lo, const Point& hi) const {
    return constants::pi * (hi[0] * hi[0] - lo[0] * lo[0]) * (hi[1] - lo[1]);
  }
  /// r-face at radius x_a: 2 pi r dz (zero on the axis, so the axis carries no flux);
  /// z-face: the annulus pi (r1^2 - r0^2).
  double face_area(int a, double x_a, const Point& lo, const Point& hi) const {
    return a == 0 ? 2.0 * constants::pi * x_a * (hi[1] - lo[1])
                  : constants::pi * (hi[0] * hi[0] - lo[0] * lo[0]);
  }
  Vec<3> to_cartesian(const Point& p) const { return Vec<3>(axis[0] + p[0], axis[1], p[1]); }
  Point from_cartesian(const Vec<3>& x) const {
    return {std::hypot(x[0] - axis[0], x[1] - axis[1]), x[2]};
  }
  /// In the azimuth-0 half-plane: (v_r, 0, v_z). Use vector_to_cartesian_at for other azimuths.
  Vec<3> vector_to_cartesian(const Point& /*p*/, const Point& v) const { return Vec<3>(v[0], 0.0, v[1]); }
  /// Native (v_r, v_z) rotated to the azimuth of the Cartesian point x.
  Vec<3> vector_to_cartesian_at(const Vec<3>& x, const Point& v) const {
    const double dx = x[0] - axis[0], dy = x[1] - axis[1];
    const double r = std::hypot(dx, dy);
    const double c = r > 0 ? dx / r : 1.0, s = r > 0 ? dy / r : 0.0;
    return Vec<3>(v[0] * c, v[0] * s, v[1]);
  }
  Point vector_from_cartesian(const Vec<3>& x, const Vec<3>& v) const {
    const double dx = x[0] - axis[0], dy = x[1] - axis[1];
    const double r = std::hypot(dx, dy);
    const double c = r > 0 ? dx / r : 1.0, s = r > 0 ? dy / r : 0.0;
    return {v[0] * c + v[1] * s, v[2]};
  }
  void validate_box(const Point& lo, const Point& hi) const {
    require(lo[0] >= 0.0, "Axisymmetric grid: r must be >= 0 (r = 0 is the axis)");
    require(hi[0] > lo[0], "Axisymmetric grid: r_out must exceed r_in");
    require(hi[1] > lo[1], "Axisymmetric grid: z_top must exceed z_bottom");
  }
};

}  // namespace sinkhole
