#pragma once
// Beverloo's dry discharge through an opening (Eq. 2.17 = 5.8): M = C rho_b sqrt(g) (W0 - k d_p)^p,
// p = 2.5 for a 3D orifice (mass rate) and p = 1.5 for a 2D slot (mass rate per unit width,
// Sec. 3.3.3). rho_b is the bulk density rho_s (1 - n) (Sec. 5.4.2). ERRATA E14: the mass rate,
// the bulk-volume rate M/rho_b and the solid-volume rate M/rho_s are reported separately.
#include <cmath>

#include "../core/constants.hpp"
#include "../core/error.hpp"
#include "../core/units.hpp"
#include "detail/check.hpp"

namespace sinkhole::analytical {

/// Empirical constants (Nedderman 1992: C = 0.55-0.65, k = 1-3). Eq. 5.8 uses C = 0.264,
/// k = 2.5 for a lateral orifice (Sheldon and Durian 2010).
struct BeverlooConstants {
  double C = 0.58;
  double k = 1.5;
};

/// 2D slot rates, per unit length of slot.
struct BeverlooSlotRate {
  units::mass_rate_per_width mass_rate;
  units::flow_per_width bulk_volume_rate;
  units::flow_per_width solid_volume_rate;
  bool in_stated_range;  // 0.4 mm < d_p < W0/6 (Sec. 2.3.1)
};

/// 3D orifice rates.
struct BeverlooOrificeRate {
  units::mass_rate mass_rate;
  units::volumetric_flow bulk_volume_rate;
  units::volumetric_flow solid_volume_rate;
  bool in_stated_range;  // 0.4 mm < d_p < W0/6 (Sec. 2.3.1)
};

namespace detail {
struct BeverlooCore {
  double mass, bulk_density, grain_density;
  bool in_range;
};
inline BeverlooCore beverloo_core(double exponent, units::length opening, units::length grain_diameter,
                                  units::density grain_density, double porosity, BeverlooConstants c, double g) {
  const double W0 = opening.value(), d = grain_diameter.value(), rho_s = grain_density.value();
  detail::check(W0 > 0.0, "opening W0 must be > 0");
  detail::check(d > 0.0, "grain diameter d_p must be > 0");
  detail::check(rho_s > 0.0, "grain density rho_s must be > 0");
  detail::check(porosity > 0.0 && porosity < 1.0, "porosity n must be in (0, 1)");
  detail::check(c.C > 0.0, "Beverloo C must be > 0");
  detail::check(c.k >= 0.0, "Beverloo k must be >= 0");
  detail::check(g > 0.0, "gravity g must be > 0");
  detail::check(W0 > c.k * d, [&] {
    return "opening W0 = " + number_text(W0) + " m must be > k d_p = " + number_text(c.k * d) +
           " m (Eq. 5.8: no effective opening)";
  });
  const double rho_b = rho_s * (1.0 - porosity);
  const double mass = c.C * rho_b * std::sqrt(g) * std::pow(W0 - c.k * d, exponent);
  return {mass, rho_b, rho_s, d > 0.4e-3 && d < W0 / 6.0};
}
}  // namespace detail

/// Eq. 2.17 with exponent 1.5: 2D slot of width W0, rates per unit slot length.
inline BeverlooSlotRate beverloo_slot(units::length opening, units::length grain_diameter, units::density grain_density,
                                      double porosity, BeverlooConstants c = {},
                                      units::acceleration g = units::acceleration::from_value(constants::gravity)) {
  const auto r = detail::beverloo_core(1.5, opening, grain_diameter, grain_density, porosity, c, g.value());
  return {units::mass_rate_per_width::from_value(r.mass), units::flow_per_width::from_value(r.mass / r.bulk_density),
          units::flow_per_width::from_value(r.mass / r.grain_density), r.in_range};
}

/// Eq. 2.17 = 5.8 with exponent 2.5: 3D orifice of diameter (or size) W0.
inline BeverlooOrificeRate beverloo_orifice(
    units::length opening, units::length grain_diameter, units::density grain_density, double porosity,
    BeverlooConstants c = {}, units::acceleration g = units::acceleration::from_value(constants::gravity)) {
  const auto r = detail::beverloo_core(2.5, opening, grain_diameter, grain_density, porosity, c, g.value());
  return {units::mass_rate::from_value(r.mass), units::volumetric_flow::from_value(r.mass / r.bulk_density),
          units::volumetric_flow::from_value(r.mass / r.grain_density), r.in_range};
}

}  // namespace sinkhole::analytical
