// The accuracy presets (scene/accuracy.hpp) keep the error docs/accuracy-cost.md states for them on
// the short reference case: the 2D silo bed under water, 0.03 s after the slot opens, sand and water
// rates against the reference setting (benchmarks/accuracy_cost/presets.hpp). A regression in any
// knob's accuracy (time integration, coupling, porosity map, Darcy solve) moves these errors.
#include <doctest/doctest.h>

#include "presets.hpp"

using namespace sinkhole;
using namespace sinkhole::accuracy_cost;

TEST_CASE("presets_are_ordered_and_unknown_names_are_errors") {
  const auto& p = scene::accuracy_presets();
  REQUIRE(p.size() == 3);
  CHECK(scene::accuracy_preset("fast").time_step_safety >= scene::accuracy_preset("balanced").time_step_safety);
  CHECK(scene::accuracy_preset("balanced").time_step_safety >= scene::accuracy_preset("accurate").time_step_safety);
  CHECK(scene::accuracy_preset("fast").coupling_interval >= scene::accuracy_preset("accurate").coupling_interval);
  CHECK_THROWS_WITH_AS(scene::accuracy_preset("medium"), doctest::Contains("fast, balanced or accurate"), Error);
  const auto keys = scene::preset_keys(scene::accuracy_preset("balanced"), 1.5e-3 * units::si::meters);
  bool interval = false;
  for (const auto& [k, v] : keys)
    if (k == "darcy.interval") interval = v.find(" s") != std::string::npos;
  CHECK(interval);
}

TEST_CASE("each_preset_keeps_its_documented_sand_and_water_rate_error_on_the_reference_bed") {
  const BedGeometry g;
  const Bed start = settled_bed(g);
  const WindowResult ref = preset_reference_run(start, g);
  REQUIRE(ref.sand_rate > 0.0);
  REQUIRE(ref.water_rate > 0.0);
  double last_steps = 0.0;
  for (const auto& p : scene::accuracy_presets()) {
    const PresetErrors e = measure_preset(start, p, ref, g);
    MESSAGE(p.name << ": sand rate error " << e.sand << " (documented <= " << p.documented_sand_rate_error
                   << "), water rate error " << e.water << " (<= " << p.documented_water_rate_error << "), "
                   << e.run.wall_seconds << " CPU s");
    CHECK(e.sand <= p.documented_sand_rate_error);
    CHECK(e.water <= p.documented_water_rate_error);
    CHECK(e.run.steps > last_steps);  // each preset does more work than the one before
    last_steps = e.run.steps;
  }
}
