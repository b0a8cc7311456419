#pragma once
// Wedge: rotational periodicity about a vertical axis, for the axisymmetric DEM variant (DESIGN
// section 3: "for the axisymmetric variant it simulates a wedge with rotationally periodic
// sides"). The grains live in the sector 0 <= phi < angle around the axis (x, y) = axis; a grain
// that leaves through one side re-enters through the other, its position, velocity and spin
// rotated by the wedge angle, and grains near a side touch the images of grains near the other
// side (and, near the axis, their own images). Image shifts are s = +1 and -1 (the image of
// grain j rotated by s * angle); images two wedge angles away are not listed: a grain's own
// images at +/- angle keep its centre at least r / sin(angle/2) from the axis, where the
// +/-2 images are farther than the +/-1 ones. Hence angle <= 120 deg (for 120 deg, +2 = -1).
#include <cmath>
#include <string>
#include <type_traits>

#include "../../core/constants.hpp"
#include "../../core/error.hpp"
#include "../../core/vec.hpp"

namespace sinkhole::dem {

struct Wedge {
  double angle = 0.0;             // rad; 0: no wedge
  double axis_x = 0.0, axis_y = 0.0;
  double cos_angle = 0.0, sin_angle = 0.0;  // set by cache() (the contact loop's rotations)
  bool cached = false;

  /// Stores cos and sin of the angle for the +/-1 rotations.
  void cache() {
    cos_angle = std::cos(angle);
    sin_angle = std::sin(angle);
    cached = true;
  }

  bool active() const { return angle > 0.0; }

  void validate() const {
    require(std::isfinite(angle) && angle >= 0.0 && angle <= 2.0 * constants::pi / 3.0 + 1e-12,
            "Wedge: the angle must lie in (0, 120] deg (images beyond one wedge angle are not listed), got " +
                std::to_string(angle * 180.0 / constants::pi) + " deg");
  }

  /// Azimuth of x about the axis, in (-pi, pi].
  double azimuth(const Vec<3>& x) const { return std::atan2(x[1] - axis_y, x[0] - axis_x); }

  /// The whole number of wedge angles k with azimuth - k angle in [0, angle).
  int sector(const Vec<3>& x) const { return static_cast<int>(std::floor(azimuth(x) / angle)); }

  /// A vector rotated by s wedge angles about the vertical.
  Vec<3> rotate_vector(const Vec<3>& v, int s) const {
    const bool unit = cached && (s == 1 || s == -1);
    const double c = unit ? cos_angle : std::cos(s * angle), sn = unit ? s * sin_angle : std::sin(s * angle);
    return {c * v[0] - sn * v[1], sn * v[0] + c * v[1], v[2]};
  }
  /// A point rotated by s wedge angles about the axis.
  Vec<3> rotate_point(const Vec<3>& x, int s) const {
    const Vec<3> u{x[0] - axis_x, x[1] - axis_y, x[2]};
    Vec<3> r = rotate_vector(u, s);
    r[0] += axis_x;
    r[1] += axis_y;
    return r;
  }

  /// Distance of x from the side plane phi = 0 (k = 0) or phi = angle (k = 1), on the wedge's side
  /// of the axis (its distance from the axis otherwise).
  double side_distance(const Vec<3>& x, int k) const {
    const double u = x[0] - axis_x, v = x[1] - axis_y;
    const double a = k == 0 ? 0.0 : angle;
    const double along = u * std::cos(a) + v * std::sin(a);  // along the side's half plane
    const double across = -u * std::sin(a) + v * std::cos(a);
    return along >= 0.0 ? std::abs(across) : std::hypot(u, v);
  }
};

/// A contact history rotated by s wedge angles (its vector parts turn with the frame).
template <class History>
void rotate_history(History& h, const Wedge& w, int s) {
  if (s == 0) return;
  if constexpr (requires { h.t; })
    if constexpr (std::is_same_v<std::decay_t<decltype(h.t)>, Vec<3>>) h.t = w.rotate_vector(h.t, s);
  if constexpr (requires { h.r; })
    if constexpr (std::is_same_v<std::decay_t<decltype(h.r)>, Vec<3>>) h.r = w.rotate_vector(h.r, s);
}

}  // namespace sinkhole::dem
