#pragma once
// Water inflow through a defect on the crown of a buried pipe (Guo et al. 2013b, equivalent
// drain circle): 2D slot exact (Eq. 2.1, ERRATA E1) and small opening (Eq. 3.3, E2), 3D orifice
// (Eq. 4.5-4.6, E7) and the water velocity at a 2D opening (Eq. 7.13).
//
// Datums are part of the parameter names (ERRATA, "Datum"):
//   *_above_pipe_centre  measured up from the pipe centre (Ch. 3: h_s, h_w);
//   water_layer_above_sand  depth of free water above the sand surface (Ch. 4 and Ch. 7: h_w);
//   sand_cover_above_opening  sand thickness between the opening and the sand surface (Ch. 7: h_s).
#include <cmath>

#include "../core/constants.hpp"
#include "../core/error.hpp"
#include "../core/units.hpp"
#include "detail/check.hpp"

namespace sinkhole::analytical {

/// 2D slot of width D on the crown of a pipe of radius r (Ch. 3, Fig. 3.13a).
struct SlotInflow2D {
  units::hydraulic_conductivity conductivity;   // k
  units::length pipe_radius;                    // r
  units::length defect_width;                   // D (slot width)
  units::length sand_height_above_pipe_centre;  // h_s
  units::length water_level_above_pipe_centre;  // h_w
};

/// Radius of the equivalent drain circle of a 2D slot: r' = D/(2 pi) (perimeter = D, Eq. 2.1).
inline units::length equivalent_radius_2d(units::length defect_width) {
  detail::check(defect_width.value() > 0.0, "defect width D must be > 0");
  return defect_width / (2.0 * constants::pi);
}

namespace detail {
struct SlotGeometry {
  double k, r_open, h, head;
};  // h = h_s - r (cover), head = h_w - r
inline SlotGeometry slot_geometry(const SlotInflow2D& in) {
  const double k = in.conductivity.value(), r = in.pipe_radius.value();
  const double hs = in.sand_height_above_pipe_centre.value(), hw = in.water_level_above_pipe_centre.value();
  detail::check(k > 0.0, "permeability k must be > 0");
  detail::check(r > 0.0, "pipe radius r must be > 0");
  const double r_open = equivalent_radius_2d(in.defect_width).value();
  detail::check(hs > r, "sand height h_s (from the pipe centre) must be > pipe radius r");
  detail::check(hw >= hs, [&] {
    return "water level h_w (" + number_text(hw) + " m) must be >= sand height h_s (" + number_text(hs) +
           " m): the model needs free water above the sand (both from the pipe centre)";
  });
  return {k, r_open, hs - r, hw - r};
}
}  // namespace detail

/// Eq. 2.1 (printed cleanly in Ch. 2; Eq. 3.2 is its garbled copy, ERRATA E1): flow per unit
/// length of pipe into a crown slot,
///   q = 2 pi k / arccosh(h/r') [h (r'^2 - a^2)/(r'^2 + a^2) + (h_w - h_s)],
///   h = h_s - r, a = h - sqrt(h^2 - r'^2), arccosh(x) = ln(x + sqrt(x^2 - 1)).
/// Domain: r' < h_s - r (the drain circle lies below the sand surface; arccosh -> 0 at r' = h).
inline units::flow_per_width inflow_2d_exact(const SlotInflow2D& in) {
  const auto g = detail::slot_geometry(in);
  detail::check(g.r_open < g.h, [&] {
    return "r' = D/(2 pi) = " + detail::number_text(g.r_open) + " m must be < h_s - r = " + detail::number_text(g.h) +
           " m (Eq. 2.1)";
  });
  // a = h - sqrt(h^2 - r'^2), written without the cancellation for small r'/h.
  const double a = g.r_open * g.r_open / (g.h + std::sqrt(g.h * g.h - g.r_open * g.r_open));
  const double r2 = g.r_open * g.r_open, a2 = a * a;
  const double hw_minus_hs = in.water_level_above_pipe_centre.value() - in.sand_height_above_pipe_centre.value();
  const double q = 2.0 * constants::pi * g.k / std::acosh(g.h / g.r_open) * (g.h * (r2 - a2) / (r2 + a2) + hw_minus_hs);
  return units::flow_per_width::from_value(q);
}

/// Eq. 3.3, the small-opening limit r' << h_s - r of Eq. 2.1 (ERRATA E2: with both heights from
/// the pipe centre the bracket of 2.1 tends to h_w - r and arccosh(x) to ln 2x):
///   q = 2 pi k (h_w - r) / ln(2 (h_s - r)/r').
/// Domain: r' <= h_s - r (beyond it the equivalent circle pierces the sand surface).
inline units::flow_per_width inflow_2d_small_opening(const SlotInflow2D& in) {
  const auto g = detail::slot_geometry(in);
  detail::check(g.r_open <= g.h, [&] {
    return "r' = D/(2 pi) = " + detail::number_text(g.r_open) + " m must be <= h_s - r = " + detail::number_text(g.h) +
           " m (Eq. 3.3)";
  });
  const double q = 2.0 * constants::pi * g.k * g.head / std::log(2.0 * g.h / g.r_open);
  return units::flow_per_width::from_value(q);
}

/// 3D square orifice of side D on the crown of a pipe (Ch. 4, Fig. 4.14). The sand height is
/// from the pipe centre (h_s - r_pipe is the cover over the orifice, Eq. 4.5); the water layer
/// is the free water above the sand surface.
struct OrificeInflow3D {
  units::hydraulic_conductivity conductivity;   // k
  units::length pipe_radius;                    // r_pipe
  units::length defect_size;                    // D (side of the square orifice)
  units::length sand_height_above_pipe_centre;  // h_s
  units::length water_layer_above_sand;         // h_w (Ch. 4)
};

/// Equivalent opening of the square orifice as printed in Sec. 4.3.5: r = sqrt(2/pi) D (ERRATA E7:
/// it differs from the 2D r' = D/(2 pi); kept as printed).
inline units::length equivalent_radius_3d(units::length defect_size) {
  detail::check(defect_size.value() > 0.0, "defect size D must be > 0");
  return std::sqrt(2.0 / constants::pi) * defect_size;
}

namespace detail {
struct OrificeGeometry {
  double k, r, cover, head;
};
inline OrificeGeometry orifice_geometry(const OrificeInflow3D& in) {
  const double k = in.conductivity.value(), rp = in.pipe_radius.value();
  const double hs = in.sand_height_above_pipe_centre.value(), layer = in.water_layer_above_sand.value();
  detail::check(k > 0.0, "permeability k must be > 0");
  detail::check(rp > 0.0, "pipe radius r_pipe must be > 0");
  detail::check(layer >= 0.0, "water layer h_w above the sand must be >= 0");
  const double r = equivalent_radius_3d(in.defect_size).value();
  detail::check(r <= hs - rp, [&] {
    return "r = sqrt(2/pi) D = " + number_text(r) + " m must be <= h_s - r_pipe = " + number_text(hs - rp) +
           " m (Eq. 4.5)";
  });
  return {k, r, hs - rp, hs - rp + layer};
}
}  // namespace detail

/// Eq. 4.5 as printed: q_w = pi k (h_s - r_pipe + h_w) / ln(2 (h_s - r_pipe)/r), flow per unit
/// length in the plane through the orifice.
inline units::flow_per_width inflow_3d_per_length(const OrificeInflow3D& in) {
  const auto g = detail::orifice_geometry(in);
  return units::flow_per_width::from_value(constants::pi * g.k * g.head / std::log(2.0 * g.cover / g.r));
}

/// Eq. 4.6 as printed (ERRATA E7): Q_w = (pi r/2) q_w = pi^2 k r (h_s - r_pipe + h_w) /
/// (2 ln(2 (h_s - r_pipe)/r)). It under-predicts the Ch. 4 measurements about 3-4x (docs).
inline units::volumetric_flow inflow_3d(const OrificeInflow3D& in) {
  const auto g = detail::orifice_geometry(in);
  const double q = constants::pi * g.k * g.head / std::log(2.0 * g.cover / g.r);
  return units::volumetric_flow::from_value(0.5 * constants::pi * g.r * q);
}

/// Eq. 7.13: interstitial water velocity at a 2D opening of width D,
///   v_f0 = 2 pi k (h_s + h_w) / (n D ln(4 pi h_s / D)),
/// with Ch. 7's datums: h_s the sand cover above the opening, h_w the water layer above the sand.
/// It is Eq. 3.3 divided by n D (r' = D/(2 pi)). Domain: D/(2 pi) <= h_s.
inline units::velocity opening_water_velocity(units::hydraulic_conductivity conductivity, double porosity,
                                              units::length opening_width, units::length sand_cover_above_opening,
                                              units::length water_layer_above_sand) {
  const double k = conductivity.value(), D = opening_width.value();
  const double hs = sand_cover_above_opening.value(), hw = water_layer_above_sand.value();
  detail::check(k > 0.0, "permeability k must be > 0");
  detail::check(porosity > 0.0 && porosity < 1.0, "porosity n must be in (0, 1)");
  detail::check(D > 0.0, "opening width D must be > 0");
  detail::check(hw >= 0.0, "water layer h_w above the sand must be >= 0");
  detail::check(D / (2.0 * constants::pi) <= hs, [&] {
    return "D/(2 pi) = " + detail::number_text(D / (2.0 * constants::pi)) +
           " m must be <= sand cover h_s = " + detail::number_text(hs) + " m (Eq. 7.13)";
  });
  return units::velocity::from_value(2.0 * constants::pi * k * (hs + hw) /
                                     (porosity * D * std::log(4.0 * constants::pi * hs / D)));
}

}  // namespace sinkhole::analytical
