#pragma once
// Erosion-void timelines: the void above a crown defect grows by the eroded sand while the free
// water above the sand drains through the defect.
//   2D slot (Ch. 3, Eq. 3.5-3.10): inflow Eq. 3.3 (or 2.1), q_s = 0.18 ln(D/d_p) q_w (Eq. 3.1),
//     triangular void h^2/tan(phi) (Eq. 3.5), drawdown q_w dt / L (Eq. 3.8).
//   3D orifice (Ch. 4, Eq. 4.7-4.12): inflow Eq. 4.6, Q_s = 0.18 ln(D/d_p) Q_w (Eq. 4.1), conical
//     void, drawdown Q_w dt / (L W) (Eq. 4.10).
// Corrections (ERRATA): the full cone (pi/3) h^3/tan^2(phi) (E5, the printed pi/6 is half a cone);
// the truncated cone with its height, (pi h/3)(R1^2 + R1 r_p + r_p^2), R1 = r_p + h/tan(phi) (E6);
// a clean stop where the model ends instead of the divergence of Eq. 4.6 (E8).
//
// Datums: every height in a sample is measured up from the pipe centre. The sand height used by
// the inflow formula is the apex (lowest point) of the void, h_s^m = h_s^ini - h_void^m (Eq. 3.9,
// 4.11); the water surface falls by the drawdown (Eq. 3.10, 4.12). In 3D the "water layer above
// the sand" passed to Eq. 4.6 is the water surface minus the apex, so the driving head is the
// water surface elevation minus r_pipe, exactly as in 2D (Eq. 3.3: h_w - r).
//
// Stops: the model's equivalent drain circle (radius r' = D/(2 pi) in 2D, r = sqrt(2/pi) D in 3D)
// is centred on the defect; when the void apex reaches the top of that circle (cover h_s - r_pipe
// = r_eq) the void has reached the defect and the model ends: `void-reached-defect`. With the
// exact 2D form (Eq. 2.1) arccosh(h/r') -> 0 there and the inflow diverges: `inflow-singularity`.
// The row of a void stop carries the rates of the last step (finite in every form). The small-opening forms would
// diverge only at cover r_eq/2 (E8), which is never reached. `drained`: the water surface fell to the initial sand
// surface (the end of the erosion stage, Sec. 2.1.1). The last step is shortened so that the series ends exactly at the
// event; no value is ever infinite.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../core/constants.hpp"
#include "../core/error.hpp"
#include "../core/units.hpp"
#include "detail/check.hpp"
#include "erosion_ratio.hpp"
#include "inflow.hpp"

namespace sinkhole::analytical {

enum class VoidShape { cone, truncated };
enum class SlotInflowForm { exact, small_opening };
enum class StopReason { void_reached_defect, inflow_singularity, drained };

inline const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::void_reached_defect:
      return "void-reached-defect";
    case StopReason::inflow_singularity:
      return "inflow-singularity";
    case StopReason::drained:
      return "drained";
  }
  return "unknown";
}

// ---- void geometry ------------------------------------------------------------------------

namespace detail {
inline double repose_tangent(units::angle repose) {
  const double phi = repose.value();
  detail::check(phi > 0.0 && phi < constants::pi / 2.0, "repose angle phi must be in (0, 90) deg");
  return std::tan(phi);
}
inline void check_void_inputs(double porosity, units::length pipe_radius) {
  detail::check(porosity > 0.0 && porosity < 1.0, "porosity n must be in (0, 1)");
  detail::check(pipe_radius.value() >= 0.0, "pipe radius must be >= 0");
}
}  // namespace detail

/// Eroded solid area per unit length of a 2D void of height h (Eq. 3.5): the triangle
/// h^2/tan(phi) (1-n); `truncated` is the trapezoid over the pipe, h (2 r_p + h/tan(phi)) (1-n),
/// the 2D analogue of E6 (not in the thesis).
inline units::area void_solid_area_2d(units::length void_height, double porosity, units::angle repose,
                                      VoidShape shape = VoidShape::cone, units::length pipe_radius = {}) {
  detail::check_void_inputs(porosity, pipe_radius);
  const double t = detail::repose_tangent(repose), h = void_height.value();
  detail::check(h >= 0.0, "void height must be >= 0");
  const double rp = shape == VoidShape::truncated ? pipe_radius.value() : 0.0;
  return units::area::from_value(h * (2.0 * rp + h / t) * (1.0 - porosity));
}

/// Inverse of void_solid_area_2d (Eq. 3.7 for the triangle): h = sqrt(t A/(1-n) + (r_p t)^2) - r_p t.
inline units::length void_height_2d(units::area eroded_solid, double porosity, units::angle repose,
                                    VoidShape shape = VoidShape::cone, units::length pipe_radius = {}) {
  detail::check_void_inputs(porosity, pipe_radius);
  const double t = detail::repose_tangent(repose), A = eroded_solid.value();
  detail::check(A >= 0.0, "eroded area must be >= 0");
  const double b = shape == VoidShape::truncated ? pipe_radius.value() * t : 0.0;
  return units::length::from_value(std::sqrt(t * A / (1.0 - porosity) + b * b) - b);
}

/// Eroded solid volume of a 3D void of height h: full cone (pi/3) h^3/tan^2(phi) (1-n) (Eq. 4.2
/// corrected, E5) or truncated cone (pi h/3)(R1^2 + R1 r_p + r_p^2)(1-n), R1 = r_p + h/tan(phi)
/// (Eq. 4.3 corrected, E6).
inline units::volume void_solid_volume_3d(units::length void_height, double porosity, units::angle repose,
                                          VoidShape shape = VoidShape::cone, units::length pipe_radius = {}) {
  detail::check_void_inputs(porosity, pipe_radius);
  const double t = detail::repose_tangent(repose), h = void_height.value();
  detail::check(h >= 0.0, "void height must be >= 0");
  const double rp = shape == VoidShape::truncated ? pipe_radius.value() : 0.0;
  const double R1 = rp + h / t;
  return units::volume::from_value(constants::pi * h / 3.0 * (R1 * R1 + R1 * rp + rp * rp) * (1.0 - porosity));
}

/// Inverse of void_solid_volume_3d (Eq. 4.9 for the cone). The frustum is a cone of height
/// h + r_p t minus its tip of height r_p t, so h = cbrt(3 t^2 V/(pi (1-n)) + (r_p t)^3) - r_p t.
inline units::length void_height_3d(units::volume eroded_solid, double porosity, units::angle repose,
                                    VoidShape shape = VoidShape::cone, units::length pipe_radius = {}) {
  detail::check_void_inputs(porosity, pipe_radius);
  const double t = detail::repose_tangent(repose), V = eroded_solid.value();
  detail::check(V >= 0.0, "eroded volume must be >= 0");
  const double b = shape == VoidShape::truncated ? pipe_radius.value() * t : 0.0;
  return units::length::from_value(std::cbrt(3.0 * t * t * V / (constants::pi * (1.0 - porosity)) + b * b * b) - b);
}

// ---- inputs and results -------------------------------------------------------------------

/// Ch. 3 slot experiment (Table 3.2); heights from the pipe centre.
struct SlotErosionInput {
  units::length grain_diameter;                 // d_p
  units::length defect_width;                   // D
  units::length pipe_radius;                    // r
  units::length sand_height_above_pipe_centre;  // h_s^ini
  units::length water_level_above_pipe_centre;  // h_w^ini
  double porosity;                              // n
  units::angle repose_angle;                    // phi
  units::length box_length;                     // L (Eq. 3.6)
  units::hydraulic_conductivity conductivity;   // k
  VoidShape shape = VoidShape::cone;
  SlotInflowForm form = SlotInflowForm::small_opening;   // Eq. 3.3 as the thesis, or Eq. 2.1
  units::time time_step = units::time::from_value(0.0);  // 0: automatic (about 400 steps)
  Extrapolation extrapolation = Extrapolation::forbid;   // of Eq. 3.1 beyond D/d_p = 53.6
};

/// Ch. 4 orifice experiment (Table 4.1); sand height from the pipe centre, water layer above the sand.
struct OrificeErosionInput {
  units::length grain_diameter;                 // d_p
  units::length defect_size;                    // D
  units::length pipe_radius;                    // r_pipe
  units::length sand_height_above_pipe_centre;  // h_s^ini
  units::length water_layer_above_sand;         // h_w^ini
  double porosity;                              // n
  units::angle repose_angle;                    // phi
  units::length box_length;                     // L (Eq. 4.8)
  units::length box_width;                      // W (Eq. 4.8)
  units::hydraulic_conductivity conductivity;   // k
  VoidShape shape = VoidShape::cone;
  units::time time_step = units::time::from_value(0.0);  // 0: automatic (about 400 steps)
  Extrapolation extrapolation = Extrapolation::forbid;
};

/// One row of a timeline: the state at `time` and the rates at that state.
template <class Flow, class Amount>
struct TimelineSample {
  units::time time;
  units::length void_height;                      // h_void
  units::length sand_height_above_pipe_centre;    // apex of the void, h_s^m
  units::length water_surface_above_pipe_centre;  // h_w^m (2D) = h_s^ini + water layer (3D)
  Flow water_rate;                                // q_w (2D, per unit length) or Q_w (3D)
  Flow sand_rate;                                 // solid-volume rate q_s or Q_s
  Amount eroded_solid;                            // cumulative solid area (2D) or volume (3D)
};

template <class Flow, class Amount>
struct ErosionTimeline {
  std::vector<TimelineSample<Flow, Amount>> series;
  units::time t_reach;  // time the timeline stops (void arrival, singularity, or drained)
  StopReason stop_reason;
  double ratio;      // q_s/q_w of Eq. 3.1 (0 if jammed)
  bool jammed;       // D/d_p < 3.1: no sand flows, the water drains
  bool exceeds_box;  // the void's top width at the stop exceeds the box (the model ignores walls)
};

using SlotErosionTimeline = ErosionTimeline<units::flow_per_width, units::area>;
using OrificeErosionTimeline = ErosionTimeline<units::volumetric_flow, units::volume>;

// ---- the integrator (SI doubles) ----------------------------------------------------------

namespace detail {

struct TimelineRow {
  double t, h_void, apex, surface, q_w, q_s, amount;
};

/// Explicit Euler in the thesis's form (rates at t_m, Eq. 3.5-3.6 / 4.7-4.8), with the last step
/// cut to land on the first event.
template <class Rate, class HeightOf>
std::vector<TimelineRow> integrate_timeline(double sand0, double surface0, double apex_stop, double amount_stop,
                                            double drain_area, double ratio, double dt, Rate&& water_rate,
                                            HeightOf&& height_of, bool& drained) {
  constexpr std::size_t max_steps = 1000000;
  std::vector<TimelineRow> rows;
  double t = 0.0, amount = 0.0, h_void = 0.0, apex = sand0, surface = surface0;
  double qw = water_rate(apex, surface), qs = ratio * qw;
  detail::check(std::isfinite(qw) && qw > 0.0, "inflow is not positive at the initial state");
  if (dt <= 0.0) {  // automatic: about 400 steps to the first event at the initial rates
    const double t_void = qs > 0.0 ? amount_stop / qs : std::numeric_limits<double>::infinity();
    const double t_drain = (surface0 - sand0) * drain_area / qw;
    dt = std::min(t_void, t_drain) / 400.0;
  }
  rows.push_back({t, h_void, apex, surface, qw, qs, amount});
  drained = false;
  for (std::size_t step = 0;; ++step) {
    detail::check(step < max_steps,
                  [&] { return "time step dt = " + number_text(dt) + " s is too small: more than 1e6 steps"; });
    const double d_amount = qs * dt, d_surface = qw * dt / drain_area;
    constexpr double never = std::numeric_limits<double>::infinity();
    const double f_void = d_amount > 0.0 ? (amount_stop - amount) / d_amount : never;
    const double f_drain = (surface - sand0) / d_surface;
    bool stop_void = f_void <= 1.0 && f_void <= f_drain;
    const bool stop_drain = !stop_void && f_drain <= 1.0;
    const double f = stop_void ? f_void : (stop_drain ? f_drain : 1.0);
    t += f * dt;
    amount = stop_void ? amount_stop : amount + f * d_amount;
    surface = stop_drain ? sand0 : surface - f * d_surface;
    h_void = stop_void ? sand0 - apex_stop : height_of(amount);
    // A step that ends within rounding of the stop level is the stop (never evaluate past it).
    if (!stop_void && sand0 - h_void <= apex_stop) stop_void = true, h_void = sand0 - apex_stop;
    apex = stop_void ? apex_stop : sand0 - h_void;
    if (stop_void || stop_drain) {
      // The void stop row keeps the rates of the last step (the exact form is singular there).
      const double qw_end = stop_void ? qw : water_rate(apex, surface);
      rows.push_back({t, h_void, apex, surface, qw_end, ratio * qw_end, amount});
      drained = stop_drain;
      return rows;
    }
    qw = water_rate(apex, surface);
    qs = ratio * qw;
    rows.push_back({t, h_void, apex, surface, qw, qs, amount});
  }
}

template <class Flow, class Amount>
ErosionTimeline<Flow, Amount> to_timeline(const std::vector<TimelineRow>& rows, bool drained, bool singular_end,
                                          const ErosionRatio& ratio, bool exceeds_box) {
  ErosionTimeline<Flow, Amount> out;
  out.series.reserve(rows.size());
  for (const auto& r : rows)
    out.series.push_back({units::time::from_value(r.t), units::length::from_value(r.h_void),
                          units::length::from_value(r.apex), units::length::from_value(r.surface),
                          Flow::from_value(r.q_w), Flow::from_value(r.q_s), Amount::from_value(r.amount)});
  out.t_reach = units::time::from_value(rows.back().t);
  out.stop_reason =
      drained ? StopReason::drained : (singular_end ? StopReason::inflow_singularity : StopReason::void_reached_defect);
  out.ratio = ratio.ratio;
  out.jammed = ratio.jammed;
  out.exceeds_box = exceeds_box;
  return out;
}

inline void check_common(double sand0, double rp, double box, double dt, double porosity) {
  detail::check(rp > 0.0, "pipe radius must be > 0");
  detail::check(sand0 > rp, "sand height (from the pipe centre) must be > pipe radius");
  detail::check(box > 0.0, "box length must be > 0");
  detail::check(dt >= 0.0, "time step dt must be >= 0 (0: automatic)");
  detail::check(porosity > 0.0 && porosity < 1.0, "porosity n must be in (0, 1)");
}

}  // namespace detail

/// The 2D slot timeline of Sec. 3.3 (Eq. 3.3/2.1, 3.1, 3.5-3.10).
inline SlotErosionTimeline erosion_timeline_2d(const SlotErosionInput& in) {
  const double rp = in.pipe_radius.value(), sand0 = in.sand_height_above_pipe_centre.value();
  const double surface0 = in.water_level_above_pipe_centre.value(), L = in.box_length.value();
  detail::check_common(sand0, rp, L, in.time_step.value(), in.porosity);
  detail::check(
      surface0 > sand0,
      "water level h_w (from the pipe centre) must be > sand height h_s: free water must stand above the sand");
  const auto ratio = erosion_ratio(in.defect_width, in.grain_diameter, in.extrapolation);
  const double r_eq = equivalent_radius_2d(in.defect_width).value();
  const double apex_stop = rp + r_eq;
  detail::check(sand0 > apex_stop,
                [&] { return "sand cover h_s - r must be > r' = D/(2 pi) = " + detail::number_text(r_eq) + " m"; });
  const double h_stop = sand0 - apex_stop;
  const double amount_stop =
      void_solid_area_2d(units::length::from_value(h_stop), in.porosity, in.repose_angle, in.shape, in.pipe_radius)
          .value();
  auto water_rate = [&](double apex, double surface) {
    const SlotInflow2D s{in.conductivity, in.pipe_radius, in.defect_width, units::length::from_value(apex),
                         units::length::from_value(surface)};
    return (in.form == SlotInflowForm::exact ? inflow_2d_exact(s) : inflow_2d_small_opening(s)).value();
  };
  auto height_of = [&](double amount) {
    return void_height_2d(units::area::from_value(amount), in.porosity, in.repose_angle, in.shape, in.pipe_radius)
        .value();
  };
  bool drained = false;
  const auto rows = detail::integrate_timeline(sand0, surface0, apex_stop, amount_stop, L, ratio.ratio,
                                               in.time_step.value(), water_rate, height_of, drained);
  const double t = std::tan(in.repose_angle.value());
  const double rp_top = in.shape == VoidShape::truncated ? rp : 0.0;
  const bool exceeds = 2.0 * (rp_top + rows.back().h_void / t) > L;
  return detail::to_timeline<units::flow_per_width, units::area>(rows, drained, in.form == SlotInflowForm::exact, ratio,
                                                                 exceeds);
}

/// The 3D orifice timeline of Sec. 4.3.5 (Eq. 4.6, 4.1, 4.7-4.12 with E5/E6).
inline OrificeErosionTimeline erosion_timeline_3d(const OrificeErosionInput& in) {
  const double rp = in.pipe_radius.value(), sand0 = in.sand_height_above_pipe_centre.value();
  const double layer0 = in.water_layer_above_sand.value(), L = in.box_length.value(), W = in.box_width.value();
  detail::check_common(sand0, rp, L, in.time_step.value(), in.porosity);
  detail::check(W > 0.0, "box width must be > 0");
  detail::check(layer0 > 0.0, "water layer h_w above the sand must be > 0");
  const auto ratio = erosion_ratio(in.defect_size, in.grain_diameter, in.extrapolation);
  const double r_eq = equivalent_radius_3d(in.defect_size).value();
  const double apex_stop = rp + r_eq;
  detail::check(sand0 > apex_stop, [&] {
    return "sand cover h_s - r_pipe must be > r = sqrt(2/pi) D = " + detail::number_text(r_eq) + " m";
  });
  const double h_stop = sand0 - apex_stop;
  const double amount_stop =
      void_solid_volume_3d(units::length::from_value(h_stop), in.porosity, in.repose_angle, in.shape, in.pipe_radius)
          .value();
  auto water_rate = [&](double apex, double surface) {
    return inflow_3d({in.conductivity, in.pipe_radius, in.defect_size, units::length::from_value(apex),
                      units::length::from_value(surface - apex)})
        .value();
  };
  auto height_of = [&](double amount) {
    return void_height_3d(units::volume::from_value(amount), in.porosity, in.repose_angle, in.shape, in.pipe_radius)
        .value();
  };
  bool drained = false;
  const auto rows = detail::integrate_timeline(sand0, sand0 + layer0, apex_stop, amount_stop, L * W, ratio.ratio,
                                               in.time_step.value(), water_rate, height_of, drained);
  const double t = std::tan(in.repose_angle.value());
  const double rp_top = in.shape == VoidShape::truncated ? rp : 0.0;
  const double top_radius = rp_top + rows.back().h_void / t;
  const bool exceeds = 2.0 * top_radius > std::min(L, W);
  return detail::to_timeline<units::volumetric_flow, units::volume>(rows, drained, false, ratio, exceeds);
}

}  // namespace sinkhole::analytical
