#pragma once
// Dimensionless checks of the Darcy model (Sec. 5.3, Appendix B): the pore length L_pore, the
// pore Reynolds number, Darcy validity (Re < 10, Bear 1972) and the explicit Darcy stable step
// (Eq. B.2 corrected for n dimensions, ERRATA E15).
#include <array>
#include <cmath>
#include <cstddef>

#include "../core/constants.hpp"
#include "../core/error.hpp"
#include "../core/units.hpp"
#include "detail/check.hpp"

namespace sinkhole::analytical {

/// Reynolds number below which Darcy's law holds (Sec. 5.3).
inline constexpr double darcy_reynolds_limit = 10.0;

/// L_pore = 0.5 d_p [(4/3) pi n/(1-n)]^(1/3) (Sec. 5.3): about 0.70 d_p at n = 0.4.
inline units::length pore_length(units::length grain_diameter, double porosity) {
  detail::check(grain_diameter.value() > 0.0, "grain diameter d_p must be > 0");
  detail::check(porosity > 0.0 && porosity < 1.0, "porosity n must be in (0, 1)");
  return 0.5 * std::cbrt(4.0 / 3.0 * constants::pi * porosity / (1.0 - porosity)) * grain_diameter;
}

/// Re = rho_f |u_f| L_pore / mu (Sec. 5.3), u_f the pore water velocity.
inline double pore_reynolds_number(
    units::velocity water_velocity, units::length grain_diameter, double porosity,
    units::density fluid_density = units::density::from_value(constants::water_density),
    units::dynamic_viscosity viscosity = units::dynamic_viscosity::from_value(constants::water_viscosity)) {
  detail::check(fluid_density.value() > 0.0, "fluid density rho_f must be > 0");
  detail::check(viscosity.value() > 0.0, "viscosity mu must be > 0");
  const double L = pore_length(grain_diameter, porosity).value();
  return fluid_density.value() * std::abs(water_velocity.value()) * L / viscosity.value();
}

/// Darcy's law is valid for Re < 10 (Bear 1972, Sec. 5.3).
inline bool darcy_valid(double reynolds_number) { return reynolds_number < darcy_reynolds_limit; }

/// The largest stable step of the explicit Darcy scheme (Eq. B.1) on a grid with the given
/// spacings, ERRATA E15: dt <= n beta_f gamma / (2 k sum_i 1/dx_i^2). Eq. B.2 as printed takes
/// the 1D bound per direction (min_i n beta_f gamma dx_i^2/(2 k)), which is unstable in 2D/3D.
template <std::size_t Dim>
units::time darcy_stable_step(
    double porosity, units::hydraulic_conductivity conductivity, const std::array<units::length, Dim>& spacing,
    units::compressibility water_compressibility = units::compressibility::from_value(constants::water_compressibility),
    units::unit_weight unit_weight = units::unit_weight::from_value(constants::water_density * constants::gravity)) {
  static_assert(Dim >= 1 && Dim <= 3, "darcy_stable_step: a grid has 1, 2 or 3 spacings");
  detail::check(porosity > 0.0 && porosity < 1.0, "porosity n must be in (0, 1)");
  detail::check(conductivity.value() > 0.0, "permeability k must be > 0");
  detail::check(water_compressibility.value() > 0.0, "compressibility beta_f must be > 0");
  detail::check(unit_weight.value() > 0.0, "unit weight gamma must be > 0");
  double sum = 0.0;
  for (const auto& dx : spacing) {
    detail::check(dx.value() > 0.0, "grid spacing must be > 0");
    sum += 1.0 / (dx.value() * dx.value());
  }
  return units::time::from_value(porosity * water_compressibility.value() * unit_weight.value() /
                                 (2.0 * conductivity.value() * sum));
}

}  // namespace sinkhole::analytical
