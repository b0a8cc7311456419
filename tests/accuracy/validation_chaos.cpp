// The reference case's chaos floor as an ensemble (label validation, about a minute): the
// reference setting from 12 starts that differ from the shared one by one grain moved 1-7 nm.
// The spread of the sand and water rates over the 0.03 s window is what any knob's error on
// this case is measured against; the presets' documented bounds (scene/accuracy.hpp) must not
// be tighter than 3 standard deviations of the difference of two such runs, or the preset test
// would fail on noise.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "presets.hpp"

using namespace sinkhole;
using namespace sinkhole::accuracy_cost;

namespace {
double standard_deviation(const std::vector<double>& x) {
  double m = 0.0, s = 0.0;
  for (double v : x) m += v / static_cast<double>(x.size());
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}
}  // namespace

TEST_CASE("validation_the_preset_bounds_are_at_least_three_sd_of_the_reference_case_noise") {
  const BedGeometry g;
  const Bed start = settled_bed(g);
  const WindowResult ref = preset_reference_run(start, g);
  std::vector<double> sand{1.0}, water{1.0};
  for (double dx : {1e-9, 2e-9, -1e-9, 3e-9, -2e-9, 4e-9, -3e-9, 5e-9, -4e-9, 6e-9, -5e-9, 7e-9}) {
    const WindowResult r = preset_reference_run(perturbed(start, dx), g);
    sand.push_back(r.sand_rate / ref.sand_rate);
    water.push_back(r.water_rate / ref.water_rate);
  }
  // two independent runs differ by sqrt(2) sd
  const double sand_noise = std::sqrt(2.0) * standard_deviation(sand);
  const double water_noise = std::sqrt(2.0) * standard_deviation(water);
  MESSAGE("13 runs: sd of the difference of two runs: sand ", sand_noise, ", water ", water_noise);
  CHECK(water_noise > 0.0);
  for (const auto& p : scene::accuracy_presets()) {
    CHECK(p.documented_sand_rate_error >= 3.0 * sand_noise);
    CHECK(p.documented_water_rate_error >= 3.0 * water_noise);
  }
}
