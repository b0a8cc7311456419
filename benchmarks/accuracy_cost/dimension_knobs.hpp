#pragma once
// Dimension itself (issue 7): Run 2D-14_T as 2D disks against the thesis's thin 3D slice of it
// (Sec. 7.3.2), the built-in scenes slot-2d-14T and slot-3d-slice (examples/sinkhole-run/scenes),
// both with contacts of 1e6 N/m (what the 30,000-sphere slice affords here), the same 120 x 60 mm
// block, pipe, 9 mm crown slot, sand, head and reservoir per metre:
//   dimension  method sand / water: the 2D scene with its water on the Cartesian grid over the bed
//              (the slice's water boundaries: head at the sand surface, drained pipe cells),
//              knob 2; sand_polar / water_polar: slot-2d-14T itself (the Polar grid out to
//              r = 250 mm); sand_seed / water_seed: the 2D Cartesian scene packed from bed.seed
//              2 ... 4 against seed 1 (what one 2D packing can resolve); the reference (knob 3)
//              is the 3D slice.
// Rates per metre of slot (the 3D slice's divided by its 15 mm), the sand rate the solid volume
// lost between the window's ends over its length, the water rate the mean slot inflow; window
// [T/5, T] of a run of T = 0.05 s (quick: 0.01 s) from the packed bed, the slot opening at t = 0.
// Error: |Q - Q_3D| / Q_3D. Wall seconds: the whole run, packing included (the slice packs in
// minutes); work units: particle-steps. Opt-in (`--only dimension`): about 8 min on two threads.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sinkhole/scene/run.hpp>
#include <sinkhole/scene/scene.hpp>
#include <sinkhole/scene/schema.hpp>

#include "analytical_knobs.hpp"

namespace sinkhole::accuracy_cost {

template <int Dim, class Coord>
using SlotScene = scene::Scene<Dim, Coord, scene::Gravity, scene::Walls, scene::DarcyFlow<>, scene::Buoyancy,
                               scene::Supply, scene::WaterLevel>;

struct SlotRun {
  double sand = 0, water = 0, wall = 0, steps = 0;
  std::size_t grains = 0;
};

/// The built-in scene NAME's text with `key = value` lines replaced (the first line of each key).
inline std::string slot_scene_text(const std::string& name, const std::vector<std::pair<std::string, std::string>>& keys) {
  std::ifstream f(std::string(SINKHOLE_SOURCE_DIR) + "/examples/sinkhole-run/scenes/" + name + ".toml");
  require(f.good(), "accuracy_cost: cannot read the built-in scene " + name);
  std::stringstream ss;
  ss << f.rdbuf();
  std::string text = ss.str();
  for (const auto& [key, value] : keys) {
    const auto at = text.find("\n" + key + " = ");
    require(at != std::string::npos, "accuracy_cost: scene " + name + " has no key " + key);
    text.replace(at + 1, text.find('\n', at + 1) - at - 1, key + " = " + value);
  }
  return text;
}

template <class SceneT>
SlotRun run_slot(const std::string& text, const std::string& label, double T, double per_metre, const KnobOptions& opt) {
  const scene::Config c = scene::load_scene_config(text, label + ".toml");
  scene::RunOptions o;
  o.out = opt.out_dir / "dimension" / label;
  o.progress = false;
  o.until = T;
  o.window_start = T / 5;
  o.window_end = T;
  const auto t0 = std::chrono::steady_clock::now();
  const scene::RunSummary s = scene::run_scene<SceneT>(c, text, o);
  SlotRun r;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.sand = s.sand_rate / per_metre;
  r.water = s.water_rate / per_metre;
  r.grains = s.grains;
  r.steps = s.particle_steps_per_s * s.wall_seconds;
  std::printf("  %s: %zu grains, sand %.5g m^2/s, water %.5g m^2/s per m of slot, %.0f s wall (%.3g particle-steps/s)\n",
              label.c_str(), r.grains, r.sand, r.water, r.wall, s.particle_steps_per_s);
  std::fflush(stdout);
  return r;
}

inline std::filesystem::path sweep_dimension(const KnobOptions& opt) {
  const double T = opt.quick ? 0.01 : 0.05, depth = 0.015;
  char dur[32];
  std::snprintf(dur, sizeof dur, "\"%g s\"", T);
  const std::string threads = std::to_string(opt.threads);
  const std::vector<std::pair<std::string, std::string>> soft{
      {"normal_stiffness", "\"1e6 N/m\""}, {"shear_stiffness", "\"1e6 N/m\""}, {"duration", dur}, {"threads", threads}};
  auto two_d = [&](const std::string& grid, int seed) {
    auto keys = soft;
    keys.push_back({"grid", "\"" + grid + "\""});
    keys.push_back({"seed", std::to_string(seed)});
    return slot_scene_text("slot-2d-14T", keys);
  };
  char window[200];
  std::snprintf(window, sizeof window, "window: the slot opens at t = 0, run %g s, rates over [%g, %g] s, per metre of slot", T,
                T / 5, T);
  CsvWriter q(opt, "dimension",
              {"knob: dimension (2: disks, 3: the 15 mm slice of spheres, periodic along the pipe) of Run 2D-14_T at "
               "kn = ks = 1e6 N/m",
               "case: slot-2d-14T and slot-3d-slice (examples/sinkhole-run/scenes): 120 x 60 mm block, 50 mm pipe, 9 mm crown "
               "slot, d_p = 1.52 mm, head 0.45 m, k0 = 0.074 m/s, supply layer; method sand/water: the 2D scene's water on "
               "the slice's Cartesian grid; _polar: on slot-2d-14T's Polar grid; _seed: 2D packings of other seeds",
               window,
               "error: |Q - Q_3D| / Q_3D for the sand rate (sand*) and the water rate (water*); reference: the 3D slice",
               "wall_seconds: wall seconds of the whole run (packing included; threads as given); work_units: particle-steps"});
  auto rows = [&](const std::string& suffix, double knob, const SlotRun& r, const SlotRun& ref) {
    q.row("sand" + suffix, knob, relative_error(r.sand, ref.sand), ref.sand, r.wall, r.steps);
    q.row("water" + suffix, knob, relative_error(r.water, ref.water), ref.water, r.wall, r.steps);
  };
  const SlotRun slice = run_slot<SlotScene<3, Cartesian<3>>>(slot_scene_text("slot-3d-slice", soft), "slot-3d-slice", T,
                                                             depth, opt);
  rows("", 3, slice, slice);
  const SlotRun cart = run_slot<SlotScene<2, Cartesian<2>>>(two_d("cartesian", 1), "slot-2d-cartesian", T, 1.0, opt);
  rows("", 2, cart, slice);
  rows("_polar", 2, run_slot<SlotScene<2, Polar>>(two_d("polar", 1), "slot-2d-14T-polar", T, 1.0, opt), slice);
  if (!opt.quick)
    for (int seed = 2; seed <= 4; ++seed) {
      const SlotRun r =
          run_slot<SlotScene<2, Cartesian<2>>>(two_d("cartesian", seed), "slot-2d-cartesian-seed" + std::to_string(seed), T, 1.0, opt);
      q.row("sand_seed", 2, relative_error(r.sand, cart.sand), cart.sand, r.wall, r.steps);
      q.row("water_seed", 2, relative_error(r.water, cart.water), cart.water, r.wall, r.steps);
    }
  return q.path();
}

}  // namespace sinkhole::accuracy_cost
