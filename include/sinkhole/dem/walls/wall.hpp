#pragma once
// Wall<Dim>: one rigid wall surface that grains touch with the wall contact law (Table 5.1:
// wall stiffness 1e8 N/m, friction 0.5). Kinds:
//  - plane: a half-space boundary (grains on the side the normal points to);
//  - plane with an orifice: a plane wall with a hole -- a slot of width D (2D), a square of side
//    D or a circle of diameter D (3D) -- used for the lateral orifice of Ch. 5 (Fig. 5.1) and for
//    a flat silo floor with an orifice or slot (Ch. 6);
//  - pipe: a circle (2D) or a horizontal cylinder along y (3D) of radius R, grains outside, with a
//    defect centred at angle alpha on the pipe (alpha = 90 deg crown, 0 springline,
//    -90 deg invert; Tables 3.2, 4.1): a slot of width D (2D; in 3D a slit along the whole pipe),
//    or a square / circular orifice of side / diameter D (3D) at axial position y0.
// A defect is the set of surface points inside a prism of the defect's shape cut radially
// (pipe) or normally (plane) through the surface at the defect centre; for the pipe its
// half-width in the circumferential direction is measured as the chord R sin(theta - alpha).
// Grains touch the surface except over the hole; a grain over the hole touches the hole's rim
// (the edge line or circle), at the rim point nearest to it.
// A grain whose centre passes through the defect (inside the pipe, or across the plane) is
// eroded: `passed(x)`.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "../../core/constants.hpp"
#include "../../core/error.hpp"
#include "../../core/vec.hpp"
#include "../domain.hpp"
#include "../spin.hpp"

namespace sinkhole::dem {

enum class DefectShape { none, slot, square, circle };

inline const char* to_string(DefectShape s) {
  switch (s) {
    case DefectShape::slot: return "slot";
    case DefectShape::square: return "square";
    case DefectShape::circle: return "circle";
    default: return "none";
  }
}

/// A hole in a wall: its shape and size D (slot width, square side or circle diameter, m).
struct Defect {
  DefectShape shape = DefectShape::none;
  double size = 0.0;
};

template <int Dim>
class Wall {
public:
  enum class Kind { plane, plane_with_orifice, pipe };
  using VecD = Vec<Dim>;

  /// A plane through `point` with `normal` pointing into the grains' side.
  static Wall plane(const VecD& point, const VecD& normal) {
    Wall w;
    w.kind_ = Kind::plane;
    w.point_ = point;
    require(normal.allFinite() && normal.norm() > 0.0, "Wall::plane: the normal must be non-zero");
    w.normal_ = normal.normalized();
    return w;
  }

  /// A plane wall with a hole centred at `centre` (a point of the plane). `u_axis` orients a
  /// square hole (ignored otherwise; any in-plane direction not parallel to it in 2D).
  static Wall plane_with_orifice(const VecD& point, const VecD& normal, const VecD& centre,
                                 Defect defect, const VecD& u_axis = VecD::Zero()) {
    Wall w = plane(point, normal);
    w.kind_ = Kind::plane_with_orifice;
    w.check_defect(defect, "Wall::plane_with_orifice");
    w.defect_ = defect;
    w.centre_ = centre - w.normal_.dot(centre - point) * w.normal_;  // onto the plane
    VecD u = u_axis;
    if constexpr (Dim == 2) {
      u = VecD(-w.normal_.y(), w.normal_.x());
    } else {
      if (u.norm() == 0.0 || std::abs(u.normalized().dot(w.normal_)) > 0.999) {
        u = std::abs(w.normal_.x()) < 0.9 ? VecD::UnitX() : VecD::UnitY();
      }
      u = (u - u.dot(w.normal_) * w.normal_).normalized();
      w.v_ = cross3(w.normal_, u);
    }
    w.u_ = u;
    return w;
  }

  /// A horizontal floor at height `height` (normal up) with a hole centred at `centre`.
  static Wall floor_with_orifice(double height, const VecD& centre, Defect defect) {
    VecD p = centre;
    p[vertical_axis<Dim>] = height;
    return plane_with_orifice(p, VecD::Unit(vertical_axis<Dim>), p, defect, VecD::UnitX());
  }

  /// A pipe of `radius` around the axis through `centre` (2D: the circle's centre; 3D: the
  /// cylinder's axis is along y through centre), with a defect centred at angle `alpha`
  /// (radians, measured from +x towards up) and, in 3D, at axial position centre.y().
  static Wall pipe(const VecD& centre, double radius, Defect defect = {}, double alpha = 0.0) {
    Wall w;
    w.kind_ = Kind::pipe;
    require(std::isfinite(radius) && radius > 0.0,
            "Wall::pipe: radius must be positive, got " + std::to_string(radius));
    w.point_ = centre;
    w.radius_ = radius;
    if (defect.shape != DefectShape::none) w.check_defect(defect, "Wall::pipe");
    if (defect.shape != DefectShape::none && defect.shape != DefectShape::slot)
      require(defect.size < 2.0 * radius, "Wall::pipe: defect size " + std::to_string(defect.size) +
                                              " m must be smaller than the pipe diameter " +
                                              std::to_string(2 * radius) + " m");
    if (defect.shape == DefectShape::slot)
      require(defect.size < 2.0 * radius, "Wall::pipe: slot width must be smaller than the pipe diameter");
    w.defect_ = defect;
    w.alpha_ = alpha;
    w.dir_ = {std::cos(alpha), std::sin(alpha)};
    w.tan_ = {-std::sin(alpha), std::cos(alpha)};
    return w;
  }

  Kind kind() const { return kind_; }
  const Defect& defect() const { return defect_; }
  bool has_defect() const { return defect_.shape != DefectShape::none; }
  double radius() const { return radius_; }
  double alpha() const { return alpha_; }
  const VecD& point() const { return point_; }
  const VecD& normal() const { return normal_; }
  const VecD& centre() const { return kind_ == Kind::pipe ? point_ : centre_; }
  /// Whether grains passing the defect are eroded (default on for walls with a defect).
  bool erodes() const { return erodes_ && has_defect(); }
  void set_erodes(bool on) { erodes_ = on; }

  /// Distance s from the wall surface (or the hole's rim) to the point x, and the unit normal
  /// n pointing from the surface towards x. A grain of radius r touches the wall when s < r.
  double gap(const VecD& x, VecD& n) const {
    switch (kind_) {
      case Kind::plane: n = normal_; return normal_.dot(x - point_);
      case Kind::plane_with_orifice: return gap_orifice_plane(x, n);
      case Kind::pipe: return gap_pipe(x, n);
    }
    n = normal_;  // not reached (every kind is handled); keeps n defined for the compiler
    return normal_.dot(x - point_);
  }

  /// True when a grain centre at x has passed through the defect (eroded).
  bool passed(const VecD& x) const {
    if (!has_defect()) return false;
    if (kind_ == Kind::pipe) {
      double a, b;
      cross_section(x, a, b);
      return a * a + b * b < radius_ * radius_;
    }
    return normal_.dot(x - point_) < 0.0;
  }

private:
  Kind kind_ = Kind::plane;
  VecD point_ = VecD::Zero();
  VecD normal_ = VecD::Unit(Dim - 1);
  VecD centre_ = VecD::Zero();
  VecD u_ = VecD::UnitX();
  VecD v_ = VecD::Zero();
  Defect defect_{};
  double radius_ = 0.0;
  double alpha_ = 0.0;
  std::array<double, 2> dir_{1.0, 0.0};  // unit vector to the defect centre in the cross-section
  std::array<double, 2> tan_{0.0, 1.0};
  bool erodes_ = true;

  void check_defect(const Defect& d, const char* where) const {
    require(std::isfinite(d.size) && d.size > 0.0,
            std::string(where) + ": defect size must be positive, got " + std::to_string(d.size));
    if constexpr (Dim == 2)
      require(d.shape == DefectShape::slot,
              std::string(where) + ": a 2D wall can only have a slot, got a " + to_string(d.shape));
    else
      require(d.shape != DefectShape::none, std::string(where) + ": a defect shape is required");
  }

  // Cross-section coordinates of x relative to the pipe axis (2D: x, y; 3D: x, z).
  void cross_section(const VecD& x, double& a, double& b) const {
    a = x[0] - point_[0];
    b = x[Dim - 1] - point_[Dim - 1];
  }

  // Whether surface coordinates (u, w) lie in the hole; if so, clamps them onto its rim.
  bool clamp_to_rim(double& u, double& w) const {
    const double h = 0.5 * defect_.size;
    switch (defect_.shape) {
      case DefectShape::slot:
        if (std::abs(u) >= h) return false;
        u = u >= 0.0 ? h : -h;
        return true;
      case DefectShape::square: {
        if (std::abs(u) >= h || std::abs(w) >= h) return false;
        if (h - std::abs(u) <= h - std::abs(w)) u = u >= 0.0 ? h : -h;
        else w = w >= 0.0 ? h : -h;
        return true;
      }
      case DefectShape::circle: {
        const double r2 = u * u + w * w;
        if (r2 >= h * h) return false;
        if (r2 == 0.0) { u = h; return true; }
        const double s = h / std::sqrt(r2);
        u *= s;
        w *= s;
        return true;
      }
      default: return false;
    }
  }

  double gap_orifice_plane(const VecD& x, VecD& n) const {
    const double s = normal_.dot(x - point_);
    const VecD q = x - s * normal_ - centre_;
    double u = q.dot(u_);
    double w = 0.0;
    if constexpr (Dim == 3) w = q.dot(v_);
    if (!clamp_to_rim(u, w)) { n = normal_; return s; }
    VecD rim = centre_ + u * u_;
    if constexpr (Dim == 3) rim += w * v_;
    const VecD d = x - rim;
    const double dist = d.norm();
    n = dist > 0.0 ? VecD(d / dist) : normal_;
    return dist;
  }

  double gap_pipe(const VecD& x, VecD& n) const {
    double a, b;
    cross_section(x, a, b);
    const double rho = std::sqrt(a * a + b * b);
    double er_a = 1.0, er_b = 0.0;
    if (rho > 0.0) { er_a = a / rho; er_b = b / rho; }
    if (has_defect()) {
      const double c = er_a * dir_[0] + er_b * dir_[1];  // cos(theta - alpha)
      if (c > 0.0) {
        double u = radius_ * (er_a * tan_[0] + er_b * tan_[1]);  // R sin(theta - alpha)
        double w = 0.0;
        if constexpr (Dim == 3) w = x[1] - point_[1];
        if (clamp_to_rim(u, w)) {
          const double sn = u / radius_;
          const double cs = std::sqrt(std::max(0.0, 1.0 - sn * sn));
          const double ra = radius_ * (cs * dir_[0] + sn * tan_[0]);
          const double rb = radius_ * (cs * dir_[1] + sn * tan_[1]);
          VecD d;
          d[0] = a - ra;
          d[Dim - 1] = b - rb;
          if constexpr (Dim == 3) d[1] = x[1] - (point_[1] + w);
          const double dist = d.norm();
          if (dist > 0.0) n = d / dist;
          else { n.setZero(); n[0] = er_a; n[Dim - 1] = er_b; }
          return dist;
        }
      }
    }
    n.setZero();
    n[0] = er_a;
    n[Dim - 1] = er_b;
    return rho - radius_;
  }
};

}  // namespace sinkhole::dem
