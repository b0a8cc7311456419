#pragma once
// Boost.Units aliases for the quantities the thesis uses, and parse<Q>("0.96 mm") returning a
// typed quantity. This header pulls in Boost.Units: include it only at the API edge (analytical
// models, scene configuration, reports); kernels take SI doubles.
#include <boost/units/cmath.hpp>
#include <boost/units/get_dimension.hpp>
#include <boost/units/io.hpp>
#include <boost/units/quantity.hpp>
#include <boost/units/systems/si.hpp>
#include <boost/units/systems/si/io.hpp>
#include <string_view>

#include "unit_string.hpp"

namespace sinkhole::units {

namespace bu = boost::units;
namespace si = boost::units::si;

using length = bu::quantity<si::length>;
using area = bu::quantity<si::area>;
using volume = bu::quantity<si::volume>;
using time = bu::quantity<si::time>;
using mass = bu::quantity<si::mass>;
using velocity = bu::quantity<si::velocity>;
using acceleration = bu::quantity<si::acceleration>;
/// Hydraulic conductivity k (m/s), as the thesis uses it (Eq. 3.4): dimensionally a velocity.
using hydraulic_conductivity = bu::quantity<si::velocity>;
using dynamic_viscosity = bu::quantity<si::dynamic_viscosity>;
using density = bu::quantity<si::mass_density>;
using pressure = bu::quantity<si::pressure>;
using force = bu::quantity<si::force>;
using energy = bu::quantity<si::energy>;
using angle = bu::quantity<si::plane_angle>;
using dimensionless = bu::quantity<si::dimensionless>;
using unit_weight_unit = bu::divide_typeof_helper<si::force, si::volume>::type;
/// Unit weight gamma (N/m^3), e.g. gamma_w = rho_f g.
using unit_weight = bu::quantity<unit_weight_unit>;
using mass_rate_unit = bu::divide_typeof_helper<si::mass, si::time>::type;
using mass_rate = bu::quantity<mass_rate_unit>;
/// Mass rate per unit width (kg/(s m)) for 2D slot flows.
using mass_rate_per_width = bu::quantity<bu::divide_typeof_helper<mass_rate_unit, si::length>::type>;
using volumetric_flow_unit = bu::divide_typeof_helper<si::volume, si::time>::type;
using volumetric_flow = bu::quantity<volumetric_flow_unit>;
/// Flow per unit width q (m^2/s) for 2D slot flows (Ch. 3, Ch. 7).
using flow_per_width = bu::quantity<bu::divide_typeof_helper<si::area, si::time>::type>;
using stiffness = bu::quantity<bu::divide_typeof_helper<si::force, si::length>::type>;
using compressibility = bu::quantity<bu::divide_typeof_helper<si::dimensionless, si::pressure>::type>;
using frequency = bu::quantity<si::frequency>;

// Literal-style helpers: 0.96 * mm, 36.0 * deg.
inline const auto m = si::meter;
inline const auto s = si::second;
inline const auto kg = si::kilogram;
inline const auto mm = 1e-3 * si::meter;
inline const auto Pa = si::pascal;
inline const auto N = si::newton;
inline const auto rad = si::radian;
inline const auto deg = (3.14159265358979323846 / 180.0) * si::radian;
inline const auto m_per_s = si::meter_per_second;
inline const auto kg_per_m3 = si::kilogram_per_cubic_meter;

/// The SI double inside a quantity (for the kernels).
template <class Unit>
constexpr double si_value(const bu::quantity<Unit>& q) { return q.value(); }

namespace detail {
template <class List> struct exponents;
template <> struct exponents<bu::dimensionless_type> {
  static constexpr units_text::Dimension value{};
};
template <class Tag, class Exp, class Next>
struct exponents<bu::list<bu::dim<Tag, Exp>, Next>> {
  static_assert(Exp::Denominator == 1, "fractional unit exponents are not supported");
  static constexpr int slot() {
    if constexpr (std::is_same_v<Tag, bu::length_base_dimension>) return 0;
    else if constexpr (std::is_same_v<Tag, bu::mass_base_dimension>) return 1;
    else if constexpr (std::is_same_v<Tag, bu::time_base_dimension>) return 2;
    else if constexpr (std::is_same_v<Tag, bu::plane_angle_base_dimension>) return 3;
    else return -1;
  }
  static_assert(slot() >= 0, "parse<Q>: only length, mass, time and angle dimensions are supported");
  static constexpr units_text::Dimension value = [] {
    units_text::Dimension d = exponents<Next>::value;
    d.exponent[slot()] += static_cast<int>(Exp::Numerator);
    return d;
  }();
};
}  // namespace detail

/// The dimension of a quantity type, as the text parser counts it.
template <class Q>
inline constexpr units_text::Dimension dimension_of =
    detail::exponents<typename bu::get_dimension<typename Q::unit_type>::type>::value;

/// Parses "0.96 mm" into quantity type Q (e.g. units::length). Throws sinkhole::Error naming
/// the text and the expected dimension when the unit is unknown, of the wrong dimension or
/// the number is missing.
template <class Q>
Q parse(std::string_view text) {
  return Q::from_value(units_text::parse_si(text, dimension_of<Q>));
}

}  // namespace sinkhole::units
