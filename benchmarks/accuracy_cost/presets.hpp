#pragma once
// The accuracy presets (include/sinkhole/scene/accuracy.hpp) on the reference bed: the knob values a
// preset stands for, the reference setting they are measured against, and the measurement itself
// (shared by accuracy_cost's `presets` CSV and the regression test tests/accuracy).
#include <sinkhole/scene/accuracy.hpp>

#include "reference_bed.hpp"

namespace sinkhole::accuracy_cost {

inline coupling::PorosityMethod porosity_method(scene::PorosityMapChoice m) {
  switch (m) {
    case scene::PorosityMapChoice::exact: return coupling::PorosityMethod::exact;
    case scene::PorosityMapChoice::subsampled: return coupling::PorosityMethod::subsampled;
    case scene::PorosityMapChoice::measurement_sphere: return coupling::PorosityMethod::measurement_sphere;
  }
  return coupling::PorosityMethod::exact;
}

/// The bed's knobs for a preset (the bed's stiffness 1e6 N/m times the preset's scale).
inline BedKnobs knobs_of(const scene::AccuracyPreset& p, const BedGeometry& g = {}) {
  BedKnobs k;
  k.dt_safety = p.time_step_safety;
  k.stiffness = 1e6 * p.stiffness_scale;
  k.skin = p.skin_diameters * g.d_mean;
  k.coupling_interval = p.coupling_interval.value();
  k.porosity = porosity_method(p.porosity_map);
  k.cell_size = p.cell_size_diameters;
  k.darcy_tolerance = p.darcy_tolerance;
  return k;
}

/// The reference setting of the preset errors: every knob at the tight end of its sweep (safety
/// 0.1: below it the dt sweep shows no change beyond the trajectory noise; interval 1e-4 s, exact
/// porosity map on cells of 1 d_p, tolerance 1e-10).
inline BedKnobs preset_reference(const BedGeometry& g = {}) {
  BedKnobs k;
  k.dt_safety = 0.1;
  k.stiffness = 1e6;
  k.skin = 0.1 * g.d_mean;
  k.coupling_interval = 1e-4;
  k.porosity = coupling::PorosityMethod::exact;
  k.cell_size = 1.0;
  k.darcy_tolerance = 1e-10;
  return k;
}

/// The short window of the preset measurement and test (the quick window of the sweeps).
inline WindowSpec preset_window() {
  WindowSpec w;
  w.window = 0.03;
  w.rate_from = 0.01;
  return w;
}

struct PresetErrors {
  double sand = 0.0, water = 0.0;  // relative errors of the rates
  WindowResult run;
};

/// The reference run of the preset errors.
inline WindowResult preset_reference_run(const Bed& start, const BedGeometry& g = {}) {
  return run_wet(start, g, preset_reference(g), preset_window());
}

inline PresetErrors measure_preset(const Bed& start, const scene::AccuracyPreset& p, const WindowResult& reference,
                                   const BedGeometry& g = {}) {
  PresetErrors e;
  e.run = run_wet(start, g, knobs_of(p, g), preset_window());
  e.sand = std::abs(e.run.sand_rate - reference.sand_rate) / reference.sand_rate;
  e.water = std::abs(e.run.water_rate - reference.water_rate) / reference.water_rate;
  return e;
}

}  // namespace sinkhole::accuracy_cost
