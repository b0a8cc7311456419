#pragma once
// Free-fall arch above a 2D opening and the dry discharge it implies (Ch. 6, Eqs. 6.12–6.25).
//
// Unknowns: the angle between neighbouring arch grains delta-theta and the arch half-angle
// theta. Equations (ERRATA E16, E17):
//   Eq. 6.20  2 (cos dth + t sin dth) / (m (M - 2) (sin dth + t cos dth))
//               = (cos th - t sin th) / (sin th + t cos th),          t = tan(phi_p)
//   Eq. 6.13  M = theta / sin(dth / 2)              (continuous, E17)
//   chord     2 R sin(theta) = D0, R = d_p / (2 sin(dth / 2)) (Eq. 6.12)  (E16: implied by
//             6.21/6.23, it closes the system: sin(theta) = D0 sin(dth/2) / d_p)
//   D0 = D - k_p d_p, k_p = 1.5 (Beverloo's correction, Sec. 6.2.1).
// m = 2 when round(M) is odd, 1 when even (Eq. 6.14). The parity rule is discontinuous, so
// (E17) the starting m comes from the parity of round(D0 / d_p) (M's lower bound, the arch
// as wide as the opening, theta -> 0); 6.20 is solved for that m; if the root's round(M) has
// the other parity the other m is tried; if neither root is parity consistent the first is
// kept and parity_consistent = false. Roots are the smallest dth in (0, dth_max] with M > 2
// (dth_max: theta = 90 deg), bracketed on a grid and refined by bisection. No root -> the
// result "no arch" (arch = false, flows 0), never a crash.
// s0 = R - D0 / (2 tan theta) (Eq. 6.21) = R (1 - cos theta) under the chord condition.
// Q (per unit width) by Eq. 6.24 (adaptive Gauss–Kronrod; h clipped at 0, E19) and by 6.25,
// Q = (1 - n) D0 sqrt(2 g s0). The corrected model under-predicts Table 6.1 (E16): see
// docs/analytical.md; the "s0 ~ 0.06 m" of Sec. 6.3 is not reproduced (E18).
#include <cmath>
#include <string>

#include "../core/constants.hpp"
#include "../core/error.hpp"
#include "../core/units.hpp"
#include "quadrature.hpp"

namespace sinkhole::analytical {

namespace arch_detail {

/// Eq. 6.24 on doubles: Q = 2 (1 - n) int_0^{D0/2} sqrt(2 g h(x)) dx with
/// h(x) = max(0, sqrt(R^2 - x^2) - D0 / (2 tan theta)) (Eq. 6.23, clipped at 0: ERRATA E19).
/// Needs R >= D0/2. Returns the quadrature result (value = Q in m^2/s).
inline quadrature::Result discharge_integral(double R, double D0, double theta, double porosity, double g,
                                             double rel_tol = 1e-10) {
  require(R >= 0.5 * D0, "free-fall arch: R must be >= D0/2 for Eq. 6.24");
  const double offset = 0.5 * D0 / std::tan(theta);
  auto integrand = [&](double x) {
    const double h = std::sqrt(std::max(0.0, R * R - x * x)) - offset;
    return h > 0.0 ? std::sqrt(2.0 * g * h) : 0.0;
  };
  auto r = quadrature::integrate(integrand, 0.0, 0.5 * D0, 1e-300, rel_tol, 4000);
  r.value *= 2.0 * (1.0 - porosity);
  r.error_estimate *= 2.0 * (1.0 - porosity);
  return r;
}

/// Eq. 6.25 on doubles: Q = (1 - n) D0 sqrt(2 g s0).
inline double discharge_approx(double s0, double D0, double porosity, double g) {
  return (1.0 - porosity) * D0 * std::sqrt(2.0 * g * std::max(0.0, s0));
}

/// Residual of Eq. 6.20 (left minus right) at dth for a given m, with theta from the chord
/// condition and M from Eq. 6.13. Returns false when dth is outside the domain (sin theta > 1).
inline bool residual(double dth, int m, double dp, double D0, double t, double& f, double& theta, double& M) {
  const double s = std::sin(0.5 * dth);
  const double st = D0 * s / dp;
  if (!(st <= 1.0) || s <= 0.0) return false;
  theta = std::asin(st);
  M = theta / s;
  const double lhs = 2.0 * (std::cos(dth) + t * std::sin(dth)) / (m * (M - 2.0) * (std::sin(dth) + t * std::cos(dth)));
  const double rhs = (std::cos(theta) - t * std::sin(theta)) / (std::sin(theta) + t * std::cos(theta));
  f = lhs - rhs;
  return true;
}

struct Root {
  bool found = false;
  double dtheta = 0.0, theta = 0.0, M = 0.0;
};

/// Smallest root of Eq. 6.20 in (0, dth_max] for the given m with M > 2.
inline Root solve(int m, double dp, double D0, double t, int grid = 400) {
  Root root;
  const double dth_max = 2.0 * std::asin(std::min(1.0, dp / D0));
  double prev_x = 0.0, prev_f = 0.0;
  bool have_prev = false;
  for (int i = 1; i <= grid; ++i) {
    const double x = dth_max * i / grid;
    double f, th, M;
    if (!residual(x, m, dp, D0, t, f, th, M) || !(M > 2.0) || !std::isfinite(f)) {
      have_prev = false;
      continue;
    }
    if (have_prev && ((prev_f < 0.0) != (f < 0.0))) {
      double a = prev_x, b = x, fa = prev_f;
      for (int it = 0; it < 200 && b - a > 1e-15 * b; ++it) {
        const double c = 0.5 * (a + b);
        double fc, thc, Mc;
        residual(c, m, dp, D0, t, fc, thc, Mc);
        if ((fc < 0.0) == (fa < 0.0)) a = c, fa = fc;
        else b = c;
      }
      root.found = true;
      root.dtheta = 0.5 * (a + b);
      double f2;
      residual(root.dtheta, m, dp, D0, t, f2, root.theta, root.M);
      return root;
    }
    prev_x = x;
    prev_f = f;
    have_prev = true;
  }
  return root;
}

/// m implied by the parity of round(M) (Eq. 6.14): 2 when odd, 1 when even.
inline int parity_m(double M) { return (static_cast<long long>(std::llround(M)) % 2 != 0) ? 2 : 1; }

}  // namespace arch_detail

/// Inputs of the Ch. 6 model.
struct FreeFallArchParams {
  units::length grain_diameter;                                              // d_p
  units::length opening_width;                                               // D
  double porosity = 0.4;                                                     // n (epsilon at the opening)
  units::angle friction_angle;                                               // phi_p (inter-particle)
  double k_p = 1.5;                                                          // D0 = D - k_p d_p
  units::acceleration gravity = 9.81 * units::m / (units::s * units::s);    // g
  double quadrature_rel_tol = 1e-10;                                         // Eq. 6.24 tolerance
};

/// The arch and the discharge it implies (flows per unit width of slot).
struct FreeFallArch {
  bool arch = false;             // false: no root of Eq. 6.20 ("no arch"), flows 0
  std::string reason;            // why there is no arch (empty when arch)
  units::angle theta, dtheta;    // half central angle, angle between neighbouring grains
  double M = 0.0;                // grains in the arch (Eq. 6.13, continuous)
  int m = 0;                     // 1 or 2 (Eq. 6.14)
  bool parity_consistent = false;
  units::length R, s0, D0;       // radius (6.12), apex height (6.21), effective opening
  units::flow_per_width q_integral, q_approx;  // Eq. 6.24, Eq. 6.25
  std::size_t quadrature_evaluations = 0;
};

/// Solves Eqs. 6.12–6.21 with the chord condition (E16, E17) and evaluates Eqs. 6.24/6.25.
inline FreeFallArch free_fall_arch(const FreeFallArchParams& p) {
  const double dp = p.grain_diameter.value(), D = p.opening_width.value(), n = p.porosity;
  const double phi = p.friction_angle.value(), g = p.gravity.value();
  require(dp > 0.0 && std::isfinite(dp), "grain diameter d_p must be > 0");
  require(D > 0.0 && std::isfinite(D), "opening width D must be > 0");
  require(n >= 0.0 && n < 1.0, "porosity must be in [0, 1)");
  require(phi > 0.0 && phi < 0.5 * constants::pi, "friction angle must be in (0, 90) deg");
  require(p.k_p >= 0.0, "k_p must be >= 0");
  require(g > 0.0, "gravity g must be > 0");
  require(p.quadrature_rel_tol > 0.0, "quadrature tolerance must be > 0");
  FreeFallArch r;
  const double D0 = D - p.k_p * dp;
  r.D0 = D0 * units::m;
  const auto zero_flow = 0.0 * units::m * units::m / units::s;
  r.q_integral = r.q_approx = zero_flow;
  if (D0 <= 2.0 * dp) {  // M >= D0/d_p can never exceed 2: Eq. 6.20 has no root
    r.reason = "D0 = D - k_p d_p must exceed 2 d_p for an arch of more than 2 grains";
    return r;
  }
  const double t = std::tan(phi);
  const int m0 = arch_detail::parity_m(D0 / dp);
  arch_detail::Root first = arch_detail::solve(m0, dp, D0, t), chosen = first;
  int m = m0;
  bool consistent = first.found && arch_detail::parity_m(first.M) == m0;
  if (!consistent) {
    const int m1 = 3 - m0;
    const arch_detail::Root second = arch_detail::solve(m1, dp, D0, t);
    if (second.found && arch_detail::parity_m(second.M) == m1) {
      chosen = second;
      m = m1;
      consistent = true;
    } else if (!first.found && second.found) {
      chosen = second;
      m = m1;
    }
  }
  if (!chosen.found) {
    r.reason = "Eq. 6.20 has no root with M > 2 for m = 1 or 2";
    return r;
  }
  r.arch = true;
  r.m = m;
  r.parity_consistent = consistent;
  r.M = chosen.M;
  r.theta = chosen.theta * units::rad;
  r.dtheta = chosen.dtheta * units::rad;
  const double R = dp / (2.0 * std::sin(0.5 * chosen.dtheta));  // Eq. 6.12
  const double s0 = R - 0.5 * D0 / std::tan(chosen.theta);      // Eq. 6.21
  r.R = R * units::m;
  r.s0 = s0 * units::m;
  const auto qi = arch_detail::discharge_integral(R, D0, chosen.theta, n, g, p.quadrature_rel_tol);
  r.quadrature_evaluations = qi.evaluations;
  r.q_integral = qi.value * units::m * units::m / units::s;
  r.q_approx = arch_detail::discharge_approx(s0, D0, n, g) * units::m * units::m / units::s;
  return r;
}

}  // namespace sinkhole::analytical
