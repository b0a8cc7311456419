#pragma once
// Nedderman–Tüzün kinematic model of the sand velocity above a defect (Sec. 4.3.4, Eq. 4.4).
// The horizontal velocity is u = -B dv/dx, so continuity gives the diffusion equation
// dv/dy = B lap_x v with y the height above the defect; the bin walls carry no flux and the
// defect plane (y = 0) has v = V_o over the opening, 0 elsewhere.
//  - plane (slot of width D in a bin of width W, Eq. 4.4 — which is the plane solution, ERRATA
//    E9): v = V_p + sum_n (2 W V_p / (n pi D)) exp(-4 n^2 pi^2 B y / W^2) sin(n pi D / W)
//    cos(2 n pi x / W), with V_p the far-field mean velocity (= V_orifice D / W, E9).
//  - axisymmetric (orifice of diameter D in a bin of diameter W, R_b = W/2, a = D/2): the same
//    equation in cylindrical coordinates, v = V_p + sum_n c_n J0(beta_n r / R_b)
//    exp(-B beta_n^2 y / R_b^2), J1(beta_n) = 0, c_n = 2 V_p R_b J1(beta_n a / R_b) /
//    (a beta_n J0(beta_n)^2), V_p = V_orifice (D / W)^2.
// Terms are added until a rigorous bound on the tail is below tol * V_p (see tail bounds below);
// at y = 0 the boundary value itself is returned (0 terms). B is 2.3 d_p (plane) and 2.8 d_p
// (axisymmetric) in the thesis (Sec. 4.3.4).
#include <cmath>
#include <string>

#include "../core/constants.hpp"
#include "../core/error.hpp"
#include "../core/units.hpp"

namespace sinkhole::analytical {

enum class BinGeometry { plane, axisymmetric };

/// The thesis's kinematic constant: B = 2.3 d_p (plane), 2.8 d_p (axisymmetric), Sec. 4.3.4.
inline units::length default_kinematic_constant(BinGeometry g, units::length grain_diameter) {
  return (g == BinGeometry::plane ? 2.3 : 2.8) * grain_diameter;
}

/// Value and the number of series terms used.
struct KinematicVelocity {
  units::velocity v;        // downward sand velocity at (x, y)
  int terms = 0;            // series terms summed
  double tail_bound = 0.0;  // bound on |v - v_terms| / V_p
};

namespace kinematic_detail {
/// n-th positive zero of J1 (n >= 1): McMahon's asymptotic start, Newton on J1 (J1' = J0 - J1/x).
inline double bessel_j1_zero(int n) {
  const double b = (n + 0.25) * constants::pi;
  double x = b - 3.0 / (8.0 * b);
  for (int it = 0; it < 20; ++it) {
    const double j1 = std::cyl_bessel_j(1.0, x), j0 = std::cyl_bessel_j(0.0, x);
    const double dx = j1 / (j0 - j1 / x);
    x -= dx;
    if (std::abs(dx) < 1e-15 * x) break;
  }
  return x;
}

inline constexpr int max_terms = 1000000;

/// The first zeros of J1 and J0 at them, computed once (thread-safe static initialisation).
struct BesselZeroTable {
  static constexpr int size = 256;
  double beta[size], j0[size];
  BesselZeroTable() {
    for (int i = 0; i < size; ++i) {
      beta[i] = bessel_j1_zero(i + 1);
      j0[i] = std::cyl_bessel_j(0.0, beta[i]);
    }
  }
};
inline const BesselZeroTable& bessel_zero_table() {
  static const BesselZeroTable table;
  return table;
}

/// Plane series on doubles: returns v / V_p; terms and tail bound through the references.
inline double plane(double D, double W, double B, double x, double y, double tol, int& terms, double& bound) {
  const double ratio = W / D;
  const double alpha = 4.0 * constants::pi * constants::pi * B * y / (W * W);
  double sum = 1.0;
  for (int n = 1; n <= max_terms; ++n) {
    const double nn = static_cast<double>(n);
    sum += 2.0 * ratio / (nn * constants::pi) * std::exp(-alpha * nn * nn) * std::sin(nn * constants::pi / ratio) *
           std::cos(2.0 * nn * constants::pi * x / W);
    // |term_k| <= 2 (W/D) / (k pi) exp(-alpha k^2); for k > n the exp factors fall at least
    // geometrically with ratio exp(-alpha (2n + 3)).
    const double m = nn + 1.0;
    bound = 2.0 * ratio / (m * constants::pi) * std::exp(-alpha * m * m) / (-std::expm1(-alpha * (2.0 * nn + 3.0)));
    if (bound <= tol) {
      terms = n;
      return sum;
    }
  }
  throw Error("kinematic velocity: the series needs more than " + std::to_string(max_terms) +
              " terms for tol = " + std::to_string(tol) + " at this y; raise y or tol");
}

/// Axisymmetric series on doubles (r = |x|): returns v / V_p.
inline double axisymmetric(double D, double W, double B, double r, double y, double tol, int& terms,
                           double& bound) {
  const double Rb = 0.5 * W, a = 0.5 * D;
  const double gamma = B * y / (Rb * Rb);
  double sum = 1.0;
  const auto& table = bessel_zero_table();
  for (int n = 1; n <= max_terms; ++n) {
    const bool cached = n <= BesselZeroTable::size;
    const double beta = cached ? table.beta[n - 1] : bessel_j1_zero(n);
    const double j0b = cached ? table.j0[n - 1] : std::cyl_bessel_j(0.0, beta);
    const double cn = 2.0 * Rb * std::cyl_bessel_j(1.0, beta * a / Rb) / (a * beta * j0b * j0b);
    sum += cn * std::cyl_bessel_j(0.0, beta * r / Rb) * std::exp(-gamma * beta * beta);
    // |J1| <= 0.5819, |J0| <= 1, beta_k J0(beta_k)^2 >= 0.62 and beta_k > k pi, so
    // |term_k| <= 1.877 (R_b / a) exp(-gamma pi^2 k^2), summed geometrically beyond n.
    const double m = n + 1.0, g = gamma * constants::pi * constants::pi;
    bound = 1.877 * (Rb / a) * std::exp(-g * m * m) / (-std::expm1(-g * (2.0 * n + 3.0)));
    if (bound <= tol) {
      terms = n;
      return sum;
    }
  }
  throw Error("kinematic velocity: the series needs more than " + std::to_string(max_terms) +
              " terms for tol = " + std::to_string(tol) + " at this y; raise y or tol");
}

/// v / V_p on doubles with domain checks (x from the centreline, y above the defect).
inline double velocity_ratio(BinGeometry g, double D, double W, double B, double x, double y, double tol, int& terms,
                             double& bound) {
  require(D > 0.0, "defect width D must be > 0");
  require(W > D, "bin width W must be > defect width D");
  require(B > 0.0, "kinematic constant B must be > 0");
  require(y >= 0.0 && std::isfinite(y), "height y above the defect must be >= 0");
  require(std::abs(x) <= 0.5 * W, "|x| must be <= W/2 (inside the bin)");
  require(tol > 0.0 && tol < 1.0, "tolerance must be in (0, 1)");
  if (y == 0.0) {  // the boundary value itself: V_o over the opening (V_o/2 at its edge), 0 outside
    terms = 0;
    bound = 0.0;
    const double vo = g == BinGeometry::plane ? W / D : (W / D) * (W / D);
    const double ax = std::abs(x);
    return ax < 0.5 * D ? vo : (ax == 0.5 * D ? 0.5 * vo : 0.0);
  }
  return g == BinGeometry::plane ? plane(D, W, B, x, y, tol, terms, bound)
                                 : axisymmetric(D, W, B, std::abs(x), y, tol, terms, bound);
}
}  // namespace kinematic_detail

/// Inputs: D the slot width (plane) or orifice diameter (axisymmetric); W the bin width or
/// diameter; V_p the far-field mean downward velocity (ERRATA E9); B the kinematic constant.
struct KinematicVelocityParams {
  BinGeometry geometry = BinGeometry::plane;
  units::length defect_width;
  units::length bin_width;
  units::velocity far_velocity;
  units::length kinematic_constant;
};

/// Sand velocity at horizontal offset x from the centreline and height y above the defect
/// (Eq. 4.4, E9), the series truncated when its tail is bounded by tol * V_p.
inline KinematicVelocity kinematic_velocity(const KinematicVelocityParams& p, units::length x, units::length y,
                                            double tol = 1e-9) {
  require(p.far_velocity.value() >= 0.0 && std::isfinite(p.far_velocity.value()),
          "far-field velocity V_p must be >= 0");
  KinematicVelocity r;
  const double ratio = kinematic_detail::velocity_ratio(p.geometry, p.defect_width.value(), p.bin_width.value(),
                                                        p.kinematic_constant.value(), x.value(), y.value(), tol,
                                                        r.terms, r.tail_bound);
  r.v = ratio * p.far_velocity;
  return r;
}

}  // namespace sinkhole::analytical
