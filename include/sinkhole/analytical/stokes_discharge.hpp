#pragma once
// Stokes-law sand and water discharge through a 2D opening (Ch. 7, Eqs. 7.1–7.16).
// A grain starts at rest on the free-fall arch (height s0 above the opening) and is dragged by
// water moving at the constant velocity v_f (gravity neglected, as the thesis does). With
// k_s = 3 pi mu d / m = 18 mu / (rho_s d^2) (Eq. 7.3), v_s(t) = v_f (1 - exp(-k_s t)) (Eq. 7.5)
// and the fall time t0 solves s0 = v_f (t0 - (1 - exp(-k_s t0)) / k_s) (Eq. 7.6).
//  - exact (Eq. 7.8 as corrected, ERRATA E20): with P = k_s s0 / v_f,
//      k_s t0 = P + 1 + W0(-exp(-1 - P))        (principal branch; Eq. 7.8 as printed puts a
//                                               dimensional argument inside W);
//  - Taylor (Eq. 7.11): k_s t0 = sqrt(2 P), exact as P -> 0, increasingly short for P > 0.2
//    (ERRATA E21: both are offered and the Taylor error is reported).
// v_s0 = v_f0 (1 - exp(-k_s t0)) (Eq. 7.12 with the chosen t0), q_f = v_f0 D n (7.15),
// q_s = v_s0 D (1 - n) (7.16), per unit width of slot.
#include <cmath>
#include <string>

#include "../core/error.hpp"
#include "../core/units.hpp"
#include "lambert_w.hpp"

namespace sinkhole::analytical {

/// Dimensionless fall time tau = k_s t0 from P = k_s s0 / v_f, exact (Lambert W0, ERRATA E20).
/// tau -> sqrt(2P) as P -> 0 and tau -> P + 1 as P -> infinity; finite for every P >= 0.
inline double stokes_fall_time_exact(double P) {
  require(std::isfinite(P) && P >= 0.0, "stokes: P = k_s s0 / v_f must be finite and >= 0");
  // q = 1 + e x with x = -exp(-1 - P): q = 1 - exp(-P), computed without cancellation.
  return P + lambert_w0_plus_one(-std::expm1(-P));
}

/// Dimensionless fall time tau = k_s t0 by the Taylor form (Eq. 7.11): sqrt(2 P).
inline double stokes_fall_time_taylor(double P) {
  require(std::isfinite(P) && P >= 0.0, "stokes: P = k_s s0 / v_f must be finite and >= 0");
  return std::sqrt(2.0) * std::sqrt(P);  // not sqrt(2 P): 2 P overflows for P > DBL_MAX / 2
}

/// Stokes relaxation rate k_s = 18 mu / (rho_s d^2) = 3 pi mu d / m (Eq. 7.3), 1/s.
inline double stokes_relaxation_rate(double grain_diameter, double grain_density, double viscosity) {
  return 18.0 * viscosity / (grain_density * grain_diameter * grain_diameter);
}

// The opening water velocity v_f0 (Eq. 7.13) is analytical/inflow.hpp's opening_water_velocity.

/// Inputs of the Ch. 7 model (SI quantities; water defaults).
struct StokesDischargeParams {
  units::length grain_diameter;                                    // d_p
  units::length opening_width;                                     // D (slot width)
  double porosity = 0.4;                                           // n
  units::density grain_density = 2650.0 * units::kg_per_m3;        // rho_s
  units::dynamic_viscosity viscosity = 1e-3 * units::Pa * units::s;  // mu
  units::length arch_height;                                       // s0 (free-fall arch apex, Ch. 6)
};

/// Results per unit width of slot.
struct StokesDischarge {
  units::velocity water_velocity;       // v_f0
  double P = 0.0;                       // k_s s0 / v_f0
  units::frequency relaxation_rate;     // k_s
  units::time t0_exact, t0_taylor;      // Eq. 7.8 (E20) and Eq. 7.11
  units::velocity sand_velocity;        // v_s0 with the exact t0
  units::velocity sand_velocity_taylor; // v_s0 with the Taylor t0 (Eq. 7.12 as printed)
  units::flow_per_width water_flow;     // q_f (7.15)
  units::flow_per_width sand_flow;      // q_s (7.16), exact t0
};

/// The Ch. 7 model for a given opening water velocity v_f0 (> 0).
inline StokesDischarge stokes_discharge(const StokesDischargeParams& p, units::velocity water_velocity) {
  const double d = p.grain_diameter.value(), D = p.opening_width.value(), n = p.porosity;
  const double rho_s = p.grain_density.value(), mu = p.viscosity.value(), s0 = p.arch_height.value();
  const double vf = water_velocity.value();
  require(d > 0.0, "grain diameter d_p must be > 0");
  require(D > 0.0, "opening width D must be > 0");
  require(n > 0.0 && n < 1.0, "porosity must be in (0, 1)");
  require(rho_s > 0.0, "grain density must be > 0");
  require(mu > 0.0, "viscosity mu must be > 0");
  require(s0 >= 0.0 && std::isfinite(s0), "arch height s0 must be >= 0");
  require(vf > 0.0 && std::isfinite(vf), "water velocity v_f0 must be > 0");
  const double ks = stokes_relaxation_rate(d, rho_s, mu);
  const double P = ks * s0 / vf;
  const double tau = stokes_fall_time_exact(P), tau_t = stokes_fall_time_taylor(P);
  StokesDischarge r;
  r.water_velocity = water_velocity;
  r.P = P;
  r.relaxation_rate = ks / units::s;
  r.t0_exact = (tau / ks) * units::s;
  r.t0_taylor = (tau_t / ks) * units::s;
  const double vs = -vf * std::expm1(-tau), vs_t = -vf * std::expm1(-tau_t);  // Eq. 7.5 / 7.12
  r.sand_velocity = vs * units::m_per_s;
  r.sand_velocity_taylor = vs_t * units::m_per_s;
  r.water_flow = (vf * D * n) * units::m * units::m / units::s;         // Eq. 7.15
  r.sand_flow = (vs * D * (1.0 - n)) * units::m * units::m / units::s;  // Eq. 7.16
  return r;
}

}  // namespace sinkhole::analytical
