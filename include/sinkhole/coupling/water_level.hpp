#pragma once
// WaterLevel: the reservoir above the sand (Eqs. 3.6 / 4.8: Q_w dt = dh_w * A). The free surface
// `level` (m, the DEM's vertical coordinate) drops by the defect outflow: above the sand surface
// the storage is the reservoir's plan area A (dV = A dh); once the level reaches the sand surface
// the pore water drains instead (dV = n_s A dh, n_s the sand's drainable porosity). The head of the
// top patch is level - datum (the free surface is at zero pressure); below the sand surface the
// phreatic surface is taken as the head boundary of the top patch (the unsaturated sand above it
// is ignored).
//
// The update over an interval dt uses the outflow Q of the last solve (explicit, as Eq. 3.6), and
// splits the interval where the level crosses the sand surface, so that
//   outflow volume = reservoir drop + change in pore water          (closes to round-off)
// Events: `water-below-sand` when the level first reaches the sand surface, `drained` when it
// reaches `drain_level` (e.g. the defect's elevation) -- the level then stays there.
// `area` = +infinity (default) keeps the level constant (a constant-head reservoir).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../core/error.hpp"

namespace sinkhole::coupling {

struct Event {
  std::string name;
  double time = 0.0;
};

struct WaterLevelSettings {
  double initial_level = 0.0;   // m, free surface elevation (DEM vertical coordinate)
  double sand_surface = 0.0;    // m, elevation of the sand surface
  double area = std::numeric_limits<double>::infinity();  // m^2 (2D: m^2 per m = the width)
  double sand_porosity = 0.4;   // drainable porosity below the sand surface
  double drain_level = -std::numeric_limits<double>::infinity();  // m, level at which `drained`
  double datum = 0.0;           // m, elevation of the total head's datum plane

  void validate() const {
    require(std::isfinite(initial_level) && std::isfinite(sand_surface), "WaterLevel: levels must be finite");
    require(area > 0.0, "WaterLevel: reservoir area must be > 0 (infinity = constant level)");
    require(sand_porosity > 0.0 && sand_porosity <= 1.0, "WaterLevel: sand porosity must be in (0, 1]");
    require(std::isfinite(datum), "WaterLevel: datum must be finite");
  }
};

class WaterLevel {
public:
  WaterLevel() = default;
  explicit WaterLevel(WaterLevelSettings s) : s_(s), level_(s.initial_level) {
    s_.validate();
    if (level_ <= s_.sand_surface) below_ = true;
  }

  const WaterLevelSettings& settings() const { return s_; }
  double level() const { return level_; }
  /// Total head of the top patch (m): level - datum.
  double head() const { return level_ - s_.datum; }
  bool constant() const { return std::isinf(s_.area); }
  bool drained() const { return drained_; }
  bool below_sand() const { return below_; }
  const std::vector<Event>& events() const { return events_; }
  /// Cumulative defect outflow volume (m^3; 2D per m).
  double outflow_volume() const { return outflow_; }

  /// Water stored above `base` (m^3): reservoir A (level - sand)+ plus pores n_s A (min(level,
  /// sand) - base)+. The water balance is outflow = stored(initial) - stored(now).
  double stored(double level, double base) const {
    if (constant()) return 0.0;
    const double above = std::max(0.0, level - s_.sand_surface);
    const double pores = std::max(0.0, std::min(level, s_.sand_surface) - base);
    return s_.area * above + s_.sand_porosity * s_.area * pores;
  }

  /// Lowers the level by the outflow Q (m^3/s) over dt (s) ending at time t_end.
  void advance(double Q, double dt, double t_end) {
    require(std::isfinite(Q) && std::isfinite(dt), "WaterLevel::advance: non-finite outflow or interval");
    if (dt <= 0.0 || constant() || drained_) {
      if (!constant() && !drained_) outflow_ += 0.0;
      return;
    }
    double vol = Q * dt;  // m^3 leaving
    const double t0 = t_end - dt;
    if (vol <= 0.0) {     // inflow raises the level (reservoir only; no upper limit)
      level_ -= vol / area_at(level_ + 1e-300);
      outflow_ += vol;
      return;
    }
    double t = t0;
    while (vol > 0.0 && !drained_) {
      if (level_ > s_.sand_surface) {
        const double cap = s_.area * (level_ - s_.sand_surface);
        if (vol < cap) {
          level_ -= vol / s_.area;
          outflow_ += vol;
          vol = 0.0;
        } else {
          t += dt * cap / (Q * dt);
          level_ = s_.sand_surface;
          outflow_ += cap;
          vol -= cap;
          mark_below(t);
        }
      } else {
        mark_below(t);
        const double a = s_.sand_porosity * s_.area;
        const double cap = a * std::max(0.0, level_ - s_.drain_level);
        if (vol < cap) {
          level_ -= vol / a;
          outflow_ += vol;
          vol = 0.0;
        } else {
          t += dt * cap / (Q * dt);
          level_ = std::max(s_.drain_level, level_ - cap / a);
          outflow_ += cap;
          vol = 0.0;
          drained_ = true;
          events_.push_back({"drained", t});
        }
      }
    }
  }

private:
  WaterLevelSettings s_;
  double level_ = 0.0;
  double outflow_ = 0.0;
  bool below_ = false;
  bool drained_ = false;
  bool below_reported_ = false;
  std::vector<Event> events_;

  double area_at(double level) const { return level > s_.sand_surface ? s_.area : s_.sand_porosity * s_.area; }
  void mark_below(double t) {
    below_ = true;
    if (!below_reported_) {
      below_reported_ = true;
      events_.push_back({"water-below-sand", t});
    }
  }
};

}  // namespace sinkhole::coupling
