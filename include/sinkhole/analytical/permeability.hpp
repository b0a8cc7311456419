#pragma once
// Kozeny–Carman permeability (Eq. 3.4 = 5.7 = 7.14, ERRATA E4) and the porosity scaling of a
// calibrated permeability, k(e) = k0 f(e)/f(e0) with f(e) = e^3/(1+e) (Sec. 5.2.3).
#include <cmath>
#include <string>

#include "../core/constants.hpp"
#include "../core/error.hpp"
#include "../core/units.hpp"
#include "../core/void_ratio.hpp"
#include "detail/check.hpp"

namespace sinkhole::analytical {

/// Unit weight of water rho_f g (9810 N/m^3): the default gamma_w of Eq. 7.14. Eq. 3.4 prints
/// gamma_w = 10 kN/m^3 instead (ERRATA E4); pass that explicitly to reproduce Ch. 3.
inline units::unit_weight water_unit_weight() {
  return units::unit_weight::from_value(constants::water_density * constants::gravity);
}

/// Void ratio e = n/(1 - n) of a porosity n in (0, 1).
inline double void_ratio(double porosity) {
  detail::check(porosity > 0.0 && porosity < 1.0,
                [&] { return "porosity n must be in (0, 1), got " + detail::number_text(porosity); });
  return void_ratio_of(porosity);
}

/// f(e) = e^3/(1 + e), the void-ratio dependence of Kozeny–Carman (Sec. 5.2.3).
inline double kozeny_carman_void_function(double void_ratio_e) {
  detail::check(void_ratio_e > 0.0, "void ratio e must be > 0");
  return kozeny_carman_shape(void_ratio_e);
}

/// The constants of Eq. 3.4 for sand (Lambe and Whitman): shape factor C_s = 2.5 and
/// tortuosity T = sqrt(2); the specific surface is S_s = 6/d_p (spheres).
struct KozenyCarmanConstants {
  double shape_factor = 2.5;               // C_s
  double tortuosity = 1.4142135623730951;  // T
};

/// Kozeny–Carman hydraulic conductivity, Eq. 3.4 (= 7.14 with the default constants):
///   k = gamma_w e^3 / (C_s S_s^2 T^2 mu (1+e)),  S_s = 6/d_p,  e = n/(1-n).
/// gamma_w is a parameter (ERRATA E4): default rho_f g (Eq. 7.14); Eq. 3.4 uses 10 kN/m^3.
inline units::hydraulic_conductivity kozeny_carman(
    units::length grain_diameter, double porosity, units::unit_weight gamma_w = water_unit_weight(),
    units::dynamic_viscosity viscosity = units::dynamic_viscosity::from_value(constants::water_viscosity),
    KozenyCarmanConstants c = {}) {
  const double d = grain_diameter.value();
  detail::check(d > 0.0, "grain diameter d_p must be > 0");
  detail::check(gamma_w.value() > 0.0, "unit weight gamma_w must be > 0");
  detail::check(viscosity.value() > 0.0, "viscosity mu must be > 0");
  detail::check(c.shape_factor > 0.0 && c.tortuosity > 0.0, "shape factor C_s and tortuosity T must be > 0");
  const double e = void_ratio(porosity);
  const double specific_surface = 6.0 / d;  // S_s for spheres
  const double k = gamma_w.value() / viscosity.value() * kozeny_carman_void_function(e) /
                   (c.shape_factor * specific_surface * specific_surface * c.tortuosity * c.tortuosity);
  return units::hydraulic_conductivity::from_value(k);
}

/// A permeability k0 known (calibrated) at porosity n0, carried to porosity n by
/// k = k0 f(e)/f(e0), f(e) = e^3/(1+e) (Sec. 5.2.3; k0 = 0.025 m/s in Ch. 5, 0.074 m/s in Ch. 7).
inline units::hydraulic_conductivity permeability_at_porosity(units::hydraulic_conductivity k0,
                                                              double reference_porosity, double porosity) {
  detail::check(k0.value() > 0.0, "reference permeability k0 must be > 0");
  const double f0 = kozeny_carman_void_function(void_ratio(reference_porosity));
  const double f = kozeny_carman_void_function(void_ratio(porosity));
  return units::hydraulic_conductivity::from_value(k0.value() * f / f0);
}

}  // namespace sinkhole::analytical
