#pragma once
// Accuracy presets `fast`, `balanced`, `accurate`: one set of solver-knob values each, read off the
// measured error-versus-cost curves of docs/accuracy-cost.md (benchmarks/accuracy_cost), with the
// error each keeps on the reference case measured there and asserted by tests/accuracy.
//
// How a scene file uses them (for the scene runner, include/sinkhole/scene/*):
//   accuracy = "balanced"          # top-level key; default "balanced"
//   [contact]
//   time_step_safety = 0.1         # an explicit key always overrides the preset's value
// The loader resolves a preset into the scene keys it stands for (preset_keys below: key -> value
// text with units, e.g. "darcy.interval" -> "0.001 s") and uses them as the defaults of those keys;
// keys the file sets itself win. Keys: contact.time_step_safety, contact.skin, darcy.interval,
// darcy.cell_size, darcy.tolerance, darcy.porosity_map (exact | subsampled | measurement-sphere).
// Lengths are in grain diameters here and become lengths with the scene's mean grain diameter.
// Contact stiffness is not a preset knob (stiffness_scale is 1 in every preset): it changes the
// physics of the collisions (docs/accuracy-cost.md measures by how much), so a scene sets it.
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "../core/error.hpp"
#include "../core/units.hpp"

namespace sinkhole::scene {

/// The porosity-map methods by their scene-file names (coupling::PorosityMethod in the coupling).
enum class PorosityMapChoice { exact, subsampled, measurement_sphere };

inline const char* porosity_map_name(PorosityMapChoice m) {
  switch (m) {
    case PorosityMapChoice::exact: return "exact";
    case PorosityMapChoice::subsampled: return "subsampled";
    case PorosityMapChoice::measurement_sphere: return "measurement-sphere";
  }
  return "";
}

/// One preset: the knob values and the error bounds documented for them on the reference case (2D
/// silo bed under water, benchmarks/accuracy_cost/reference_bed.hpp, 0.03 s window, relative to
/// the reference setting of docs/accuracy-cost.md). The window resolves the rates only to its
/// chaos floor: 13 runs of the reference setting from starts 1-7 nm apart differ by 4.9% (sand)
/// and 0.75% (water), one standard deviation of the difference of two runs
/// (tests/accuracy/validation_chaos.cpp, 2026-12-22). A bound is 3 of those where the measured
/// error is at that floor (all sand rates; balanced's and accurate's water), else 1.5 x the
/// measured error + one (fast's water: 4.6%), rounded up. (Until 2026-12-22 the floor was one
/// perturbed run, 1.3% and 0.81%, and the sand bound 4.5%: tighter than the noise.)
struct AccuracyPreset {
  std::string_view name;
  double time_step_safety;             // dt = safety sqrt(m_min / k_max)
  double stiffness_scale;              // multiplies the scene's kn, ks (1: not a preset knob)
  double skin_diameters;               // Verlet skin / mean grain diameter
  units::time coupling_interval;       // between Darcy exchanges
  PorosityMapChoice porosity_map;
  double cell_size_diameters;          // Darcy cell size / mean grain diameter
  double darcy_tolerance;              // relative residual of the steady solve
  double documented_sand_rate_error;   // upper bound measured on the reference case
  double documented_water_rate_error;
};

inline const std::array<AccuracyPreset, 3>& accuracy_presets() {
  using units::si::seconds;
  static const std::array<AccuracyPreset, 3> presets{{
      {"fast", 0.5, 1.0, 0.1, 3e-3 * seconds, PorosityMapChoice::exact, 1.0, 1e-6, 0.15, 0.08},
      {"balanced", 0.2, 1.0, 0.1, 1e-3 * seconds, PorosityMapChoice::exact, 1.0, 1e-8, 0.15, 0.025},
      {"accurate", 0.1, 1.0, 0.1, 3e-4 * seconds, PorosityMapChoice::exact, 1.0, 1e-10, 0.15, 0.025},
  }};
  return presets;
}

/// The preset of that name; sinkhole::Error naming the choices otherwise.
inline const AccuracyPreset& accuracy_preset(std::string_view name) {
  for (const auto& p : accuracy_presets())
    if (p.name == name) return p;
  throw Error("accuracy = \"" + std::string(name) + "\": unknown preset (choose fast, balanced or accurate)");
}

/// The scene keys a preset stands for, as value texts with units (lengths from the mean grain
/// diameter `grain_diameter`), for the loader to use as defaults.
inline std::vector<std::pair<std::string, std::string>> preset_keys(const AccuracyPreset& p, units::length grain_diameter) {
  const double d = grain_diameter.value();
  require(std::isfinite(d) && d > 0.0, "accuracy preset: the grain diameter must be positive");
  auto text = [](double v, const char* unit) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g%s%s", v, *unit ? " " : "", unit);
    return std::string(buf);
  };
  return {{"contact.time_step_safety", text(p.time_step_safety, "")},
          {"contact.skin", text(p.skin_diameters * d, "m")},
          {"darcy.interval", text(p.coupling_interval.value(), "s")},
          {"darcy.cell_size", text(p.cell_size_diameters * d, "m")},
          {"darcy.tolerance", text(p.darcy_tolerance, "")},
          {"darcy.porosity_map", porosity_map_name(p.porosity_map)}};
}

}  // namespace sinkhole::scene
