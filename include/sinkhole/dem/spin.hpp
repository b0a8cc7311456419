#pragma once
// Spin<Dim>: the angular velocity / torque type of a grain. A 2D disk rotates about the
// out-of-plane axis, so its spin is a scalar; a 3D sphere has a vector spin. The trait below
// picks the type, and the helpers give the two cross products the contact laws need in a
// dimension-generic form (no run-time dimension switch).
#include <cmath>

#include "../core/vec.hpp"

namespace sinkhole::dem {

template <int Dim>
struct SpinTrait;

template <>
struct SpinTrait<2> {
  using type = double;  // omega_z
  static constexpr double zero() { return 0.0; }
};

template <>
struct SpinTrait<3> {
  using type = Vec<3>;
  static Vec<3> zero() { return Vec<3>::Zero(); }
};

/// Spin (angular velocity, torque, rolling history) of a Dim-dimensional grain.
template <int Dim>
using Spin = typename SpinTrait<Dim>::type;

template <int Dim>
inline Spin<Dim> zero_spin() { return SpinTrait<Dim>::zero(); }

template <int Dim>
inline Vec<Dim> zero_vec() { return Vec<Dim>::Zero(); }

/// a x b for 3-vectors (written out: Eigen's cross() needs the heavy <Eigen/Geometry>).
inline Vec<3> cross3(const Vec<3>& a, const Vec<3>& b) {
  return Vec<3>(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x());
}

/// omega x a (velocity of a point at lever arm a of a body spinning at omega).
inline Vec<2> spin_cross(double w, const Vec<2>& a) { return Vec<2>(-w * a.y(), w * a.x()); }
inline Vec<3> spin_cross(const Vec<3>& w, const Vec<3>& a) { return cross3(w, a); }

/// a x b as a spin (the torque of force b at lever arm a).
inline double torque_cross(const Vec<2>& a, const Vec<2>& b) { return a.x() * b.y() - a.y() * b.x(); }
inline Vec<3> torque_cross(const Vec<3>& a, const Vec<3>& b) { return cross3(a, b); }

/// The part of a spin that rolls a grain over a contact of normal n: in 2D the whole spin, in
/// 3D the component perpendicular to n (the twisting part about n is removed).
inline double rolling_part(double w, const Vec<2>&) { return w; }
inline Vec<3> rolling_part(const Vec<3>& w, const Vec<3>& n) { return w - w.dot(n) * n; }

inline double spin_norm2(double w) { return w * w; }
inline double spin_norm2(const Vec<3>& w) { return w.squaredNorm(); }
inline double spin_dot(double a, double b) { return a * b; }
inline double spin_dot(const Vec<3>& a, const Vec<3>& b) { return a.dot(b); }

inline bool spin_finite(double w) { return std::isfinite(w); }
inline bool spin_finite(const Vec<3>& w) { return w.allFinite(); }
/// 0 when every component is finite, NaN otherwise (x * 0 is NaN only for an infinite or NaN x):
/// a branch-free finiteness test for the per-grain loops -- sum probes, compare once with 0.
inline double finite_probe(double w) { return 0.0 * w; }
template <int D>
inline double finite_probe(const Vec<D>& v) {
  double s = 0.0;
  for (int a = 0; a < D; ++a) s += 0.0 * v[a];
  return s;
}

}  // namespace sinkhole::dem
