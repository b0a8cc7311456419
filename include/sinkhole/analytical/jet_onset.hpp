#pragma once
// Critical velocity of an upward water jet that fluidises a sand bed (Ch. 8, Eqs. 8.1–8.11),
// in the consistent form of ERRATA E23–E26.
//
// The mobilised wedge is anchored at the inlet (E25): heights y in [lambda H0, H0] above the
// inlet, width W(y) = d_in + 2 y cot(theta) (Eq. 8.7), water velocity v = V d_in / W(y) (8.8),
// wedge length L = (1 - lambda) H0, depth below the bed surface z = H0 - y. Force balance
// F_s + F_y = F_g + F_f (8.1) per unit length of slot:
//   F_s = int [150 mu (1-n) v / ((phi_s d)^2 n) + 1.75 rho_f v^2 / (phi_s d n)] W dy   (8.2)
//   F_g = int (rho_s - rho_f) g (1-n) W dy                                             (8.3)
//   dF_N = K gamma' z dz / (2 sin theta), K = 1 + K0 + cos 2th - K0 cos 2th, K0 = 1 - sin phi (8.4)
//   F_f = int 2 tan(phi) sin(theta) dF_N  (the vertical projection, E23)               (8.5)
//   F_y = int 2 cos(theta) dF_N                                                        (8.6)
// which is A' V^2 + B' V = C with (E24)
//   A' = 1.75 rho_f d_in^2 ln(W(H0) / W(lambda H0)) / (2 phi_s d n cot theta)
//   B' = 150 mu (1-n) d_in L / ((phi_s d)^2 n)
//   C  = gamma' L (d_in + H0 cot theta (1 + lambda)) + K gamma' L^2 (tan phi - cot theta) / 2
// and V(lambda) = (-B' + sqrt(B'^2 + 4 A' C)) / (2 A') (8.9 with the corrected sign). Every
// coefficient is proportional to L, so V has a finite limit as lambda -> 1, computed here by
// dividing through by L (log1p keeps ln(W(H0)/W(lambda H0)) / L accurate). The quadrature
// variant integrates 8.2–8.6 numerically (Gauss–Legendre, point count a knob) and must agree.
// The critical velocity V_c is the minimum over lambda in [0, 1]; for the base case it is at
// lambda = 0 (E25). Re_c = rho_f V_c d_in / mu (8.10), F_o = V_c / sqrt(d_p g (rho_s - rho_f)/rho_f)
// (8.11). The consistent model gives about 2.0 m/s for d_in = 0.62 mm, d_p = 0.9 mm; the
// experiment measured 3.22 m/s (E26).
#include <cmath>
#include <string>

#include "../core/constants.hpp"
#include "../core/error.hpp"
#include "../core/units.hpp"
#include "quadrature.hpp"

namespace sinkhole::analytical {

/// Inputs (Table 8.1 base case: d_p 0.9 mm, d_in 0.62 mm, H0 0.3 m, n 0.35, phi 35 deg,
/// theta 64 deg, phi_s 0.52, rho_s 2650 kg/m^3).
struct JetOnsetParams {
  units::length grain_diameter;                                            // d_p
  units::length inlet_width;                                               // d_in
  units::length bed_height;                                                // H0
  double porosity = 0.35;                                                  // n
  units::angle friction_angle;                                             // phi (internal)
  units::angle wedge_angle = 64.0 * units::deg;                            // theta (Alsaydalani & Clayton)
  double sphericity = 0.52;                                                // phi_s
  units::density grain_density = 2650.0 * units::kg_per_m3;                // rho_s
  units::density fluid_density = 1000.0 * units::kg_per_m3;                // rho_f
  units::dynamic_viscosity viscosity = 1e-3 * units::Pa * units::s;        // mu
  units::acceleration gravity = 9.81 * units::m / (units::s * units::s);  // g
};

namespace jet_detail {

/// The model on SI doubles.
struct Model {
  double dp, din, H0, n, phi, theta, phis, rho_s, rho_f, mu, g;

  double gamma_b() const { return (rho_s - rho_f) * g * (1.0 - n); }  // buoyant unit weight of the bed
  double K() const {
    const double K0 = 1.0 - std::sin(phi);  // Jaky
    return 1.0 + K0 + std::cos(2.0 * theta) - K0 * std::cos(2.0 * theta);
  }
  double cot() const { return 1.0 / std::tan(theta); }

  /// Positive root of a V^2 + b V = c (stable form).
  static double root(double a, double b, double c) { return 2.0 * c / (b + std::sqrt(b * b + 4.0 * a * c)); }

  /// Closed form (E24), coefficients divided by L: finite for lambda in [0, 1].
  double velocity_closed(double lambda) const {
    const double L = (1.0 - lambda) * H0, ct = cot();
    const double W_lambda = din + 2.0 * lambda * H0 * ct;
    const double x = 2.0 * L * ct / W_lambda;
    const double log_ratio_over_L = (2.0 * ct / W_lambda) * (x > 1e-8 ? std::log1p(x) / x : 1.0 - 0.5 * x);
    const double a = 1.75 * rho_f * din * din * log_ratio_over_L / (2.0 * phis * dp * n * ct);
    const double b = 150.0 * mu * (1.0 - n) * din / ((phis * dp) * (phis * dp) * n);
    const double c = gamma_b() * (din + H0 * ct * (1.0 + lambda)) + 0.5 * K() * gamma_b() * L * (std::tan(phi) - ct);
    require(c > 0.0, "jet onset: the wedge is unstable without flow (C <= 0): tan(phi) is too small for theta");
    return root(a, b, c);
  }

  /// Direct quadrature of Eqs. 8.2–8.6 with an n-point Gauss–Legendre rule over [lambda H0, H0].
  double velocity_quadrature(double lambda, const quadrature::GaussLegendreRule& rule) const {
    require(lambda >= 0.0 && lambda < 1.0, "jet onset quadrature: lambda must be in [0, 1)");
    const double ct = cot(), s = std::sin(theta), cth = std::cos(theta), gb = gamma_b(), KK = K();
    const double y0 = lambda * H0;
    auto W = [&](double y) { return din + 2.0 * y * ct; };
    // F_s = a V^2 + b V: with v W = V d_in, the v-term is V d_in and the v^2-term V^2 d_in^2 / W.
    const double a = quadrature::integrate_fixed(
        [&](double y) { return 1.75 * rho_f / (phis * dp * n) * din * din / W(y); }, y0, H0, rule);
    const double b = quadrature::integrate_fixed(
        [&](double) { return 150.0 * mu * (1.0 - n) / ((phis * dp) * (phis * dp) * n) * din; }, y0, H0, rule);
    const double Fg = quadrature::integrate_fixed([&](double y) { return gb * W(y); }, y0, H0, rule);
    const double Ffy = quadrature::integrate_fixed(
        [&](double y) {
          const double dFN = KK * gb * (H0 - y) / (2.0 * s);  // Eq. 8.4, depth z = H0 - y
          return 2.0 * std::tan(phi) * s * dFN - 2.0 * cth * dFN;  // Eq. 8.5 (E23) minus Eq. 8.6
        },
        y0, H0, rule);
    const double c = Fg + Ffy;
    require(c > 0.0, "jet onset: the wedge is unstable without flow (C <= 0): tan(phi) is too small for theta");
    return root(a, b, c);
  }

  /// Minimum of the closed form over lambda in [0, 1]: a 33-point scan, then golden section.
  void minimum(double& lambda_c, double& v_c) const {
    constexpr int scan = 32;
    int best = 0;
    double vbest = velocity_closed(0.0);
    for (int i = 1; i <= scan; ++i) {
      const double v = velocity_closed(static_cast<double>(i) / scan);
      if (v < vbest) vbest = v, best = i;
    }
    double lo = std::max(0.0, (best - 1.0) / scan), hi = std::min(1.0, (best + 1.0) / scan);
    const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = hi - gr * (hi - lo), x2 = lo + gr * (hi - lo);
    double f1 = velocity_closed(x1), f2 = velocity_closed(x2);
    for (int it = 0; it < 80 && hi - lo > 1e-12; ++it) {
      if (f1 < f2) hi = x2, x2 = x1, f2 = f1, x1 = hi - gr * (hi - lo), f1 = velocity_closed(x1);
      else lo = x1, x1 = x2, f1 = f2, x2 = lo + gr * (hi - lo), f2 = velocity_closed(x2);
    }
    lambda_c = 0.5 * (lo + hi);
    v_c = velocity_closed(lambda_c);
    // The ends are candidates too (the minimum sits at lambda = 0 in the base case).
    if (vbest <= v_c) lambda_c = static_cast<double>(best) / scan, v_c = vbest;
  }
};

inline Model make_model(const JetOnsetParams& p) {
  Model m{p.grain_diameter.value(), p.inlet_width.value(), p.bed_height.value(), p.porosity,
          p.friction_angle.value(), p.wedge_angle.value(), p.sphericity, p.grain_density.value(),
          p.fluid_density.value(), p.viscosity.value(), p.gravity.value()};
  require(m.dp > 0.0 && std::isfinite(m.dp), "grain diameter d_p must be > 0");
  require(m.din > 0.0 && std::isfinite(m.din), "inlet width d_in must be > 0");
  require(m.H0 > 0.0 && std::isfinite(m.H0), "bed height H0 must be > 0");
  require(m.n > 0.0 && m.n < 1.0, "porosity must be in (0, 1)");
  require(m.phi > 0.0 && m.phi < 0.5 * constants::pi, "friction angle must be in (0, 90) deg");
  require(m.theta > 0.0 && m.theta < 0.5 * constants::pi, "wedge angle theta must be in (0, 90) deg");
  require(m.phis > 0.0 && m.phis <= 1.0, "sphericity must be in (0, 1]");
  require(m.rho_f > 0.0, "fluid density must be > 0");
  require(m.rho_s > m.rho_f, "grain density must exceed the fluid density");
  require(m.mu > 0.0, "viscosity mu must be > 0");
  require(m.g > 0.0, "gravity g must be > 0");
  return m;
}
}  // namespace jet_detail

/// V(lambda) by the closed form (E24), lambda in [0, 1] (lambda = 1 as the finite limit).
inline units::velocity jet_velocity_closed_form(const JetOnsetParams& p, double lambda) {
  require(lambda >= 0.0 && lambda <= 1.0, "wedge position lambda must be in [0, 1]");
  return jet_detail::make_model(p).velocity_closed(lambda) * units::m_per_s;
}

/// V(lambda) by direct n-point Gauss–Legendre quadrature of Eqs. 8.2–8.6, lambda in [0, 1).
inline units::velocity jet_velocity_quadrature(const JetOnsetParams& p, double lambda, int points = 64) {
  require(lambda >= 0.0 && lambda < 1.0, "wedge position lambda must be in [0, 1) for the quadrature");
  return jet_detail::make_model(p).velocity_quadrature(lambda, quadrature::gauss_legendre_rule(points)) *
         units::m_per_s;
}

/// Critical jet velocity and the numbers the thesis reports with it.
struct JetOnset {
  units::velocity critical_velocity;  // V_c = min over lambda of V(lambda)
  double lambda_c = 0.0;              // where the minimum is
  double reynolds = 0.0;              // Re_c, Eq. 8.10
  double froude = 0.0;                // densimetric Froude F_o, Eq. 8.11
};

inline JetOnset jet_onset(const JetOnsetParams& p) {
  const auto m = jet_detail::make_model(p);
  JetOnset r;
  double v = 0.0;
  m.minimum(r.lambda_c, v);
  r.critical_velocity = v * units::m_per_s;
  r.reynolds = m.rho_f * v * m.din / m.mu;                                // Eq. 8.10
  r.froude = v / std::sqrt(m.dp * m.g * (m.rho_s - m.rho_f) / m.rho_f);  // Eq. 8.11
  return r;
}

}  // namespace sinkhole::analytical
