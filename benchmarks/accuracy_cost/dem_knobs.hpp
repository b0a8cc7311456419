#pragma once
// Accuracy-versus-cost sweeps of the DEM knobs (issue 7) on the reference bed of
// reference_bed.hpp, every point started from ONE shared settled state:
//   dem_dt_discharge   time-step safety factor (dt / sqrt(m/k)): sand discharge rate
//   dem_dt_stress      time-step safety factor: vertical stress profile after a load step (2 g,
//                      slot closed: the bed re-settles under twice its weight)
//   dem_stiffness      contact stiffness kn = ks: discharge rate vs speed-up
//   dem_skin           neighbour skin: time only; the trajectory must not change beyond round-off
//                      (checked after 2 ms, before chaos amplifies it, and over the window)
// Every CSV also has a `chaos_floor` row: the reference setting started from the shared state with
// one grain moved by 1 nm. Granular flow amplifies any difference, so errors at or below the floor
// are invisible over the window.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "analytical_knobs.hpp"
#include "reference_bed.hpp"

namespace sinkhole::accuracy_cost {

/// The shared state and window of the DEM and coupled rows.
struct BedStudy {
  BedGeometry geometry;
  Bed start;
  WindowSpec window;
  WindowSpec load_step;
  explicit BedStudy(bool quick) : start(settled_bed(geometry)) {
    window.window = quick ? 0.03 : 0.05;
    window.rate_from = quick ? 0.01 : 0.015;
    load_step.open_slot = false;
    load_step.gravity_scale = 2.0;
    load_step.window = 0.02;
    load_step.rate_from = 0.02;
  }
  std::string window_text() const {
    char buf[200];
    std::snprintf(buf, sizeof buf, "window: slot opens at t = 0, run %.3g s, rate = mean band flux through the slot over [%.3g, %.3g] s",
                  window.window, window.rate_from, window.window);
    return buf;
  }
  std::string case_text() const {
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "case: 2D silo %.0f mm wide, %zu disks d = 1.5 mm +-10%%, slot %.0f d_p, Table 5.1 law, local damping 0.1 "
                  "(benchmarks/accuracy_cost/reference_bed.hpp)",
                  1e3 * geometry.width, start.size(), geometry.slot);
    return buf;
  }
};

inline double relative_error(double x, double ref) { return ref != 0.0 ? std::abs(x - ref) / std::abs(ref) : std::abs(x); }

/// max over slabs |s - s_ref| / max s_ref.
inline double profile_error(const std::vector<double>& s, const std::vector<double>& ref) {
  double e = 0.0, m = 0.0;
  for (std::size_t i = 0; i < ref.size() && i < s.size(); ++i) {
    e = std::max(e, std::abs(s[i] - ref[i]));
    m = std::max(m, std::abs(ref[i]));
  }
  return m > 0.0 ? e / m : e;
}

/// Largest distance between the same grain (by id) in two end states, in mean diameters (over the
/// grains still in both; a grain discharged in one run only is at least a diameter off, so 1).
inline double trajectory_difference(const WindowResult& a, const WindowResult& b, double d) {
  std::unordered_map<dem::GrainId, Vec<2>> pos;
  for (std::size_t i = 0; i < b.final_ids.size(); ++i) pos.emplace(b.final_ids[i], b.final_state[i]);
  double e = 0.0;
  for (std::size_t i = 0; i < a.final_ids.size(); ++i) {
    const auto it = pos.find(a.final_ids[i]);
    e = std::max(e, it == pos.end() ? d : (a.final_state[i] - it->second).norm());
  }
  if (a.final_ids.size() != b.final_ids.size()) e = std::max(e, d);
  return e / d;
}

/// Time-step safety factor: discharge rate and load-step stress profile (kn = 1e6 N/m).
inline std::vector<std::filesystem::path> sweep_dem_time_step(const KnobOptions& opt, const BedStudy& st) {
  const std::vector<double> factors = opt.quick ? std::vector<double>{0.1, 0.2, 0.5} : std::vector<double>{0.05, 0.1, 0.2, 0.3, 0.5};
  BedKnobs k;
  k.dt_safety = factors.front();
  const WindowResult ref = run_dry(st.start, st.geometry, k, st.window);
  const WindowResult ref_load = run_dry(st.start, st.geometry, k, st.load_step);
  const WindowResult floor = run_dry(perturbed(st.start), st.geometry, k, st.window);
  const WindowResult floor_load = run_dry(perturbed(st.start), st.geometry, k, st.load_step);
  char refs[160];
  std::snprintf(refs, sizeof refs, "reference: safety %.3g (the smallest); kn = ks = 1e6 N/m", factors.front());
  CsvWriter q(opt, "dem_dt_discharge",
              {"knob: DEM time step dt = safety * sqrt(m_min/k_max), knob_value = safety", st.case_text(), st.window_text(),
               "error: |Q - Q_ref| / Q_ref, Q the sand discharge rate (m^2/s solid area per m of slot)", refs,
               "wall_seconds: CPU seconds of the run (single thread); work_units: time steps"});
  CsvWriter s(opt, "dem_dt_stress",
              {"knob: DEM time step dt = safety * sqrt(m_min/k_max), knob_value = safety", st.case_text(),
               "window: load step, slot closed, gravity doubled at t = 0, profile at t = 0.02 s (Love-Weber, 6 slabs)",
               "error: max_slab |sigma_yy - ref| / max ref, sigma_yy the vertical stress profile", refs,
               "wall_seconds: CPU seconds of the run (single thread); work_units: time steps"});
  q.row("safety", factors.front(), 0.0, ref.sand_rate, ref.wall_seconds, ref.steps);
  s.row("safety", factors.front(), 0.0, ref_load.stress.front(), ref_load.wall_seconds, ref_load.steps);
  for (std::size_t i = 1; i < factors.size(); ++i) {
    k.dt_safety = factors[i];
    const WindowResult r = run_dry(st.start, st.geometry, k, st.window);
    const WindowResult l = run_dry(st.start, st.geometry, k, st.load_step);
    q.row("safety", factors[i], relative_error(r.sand_rate, ref.sand_rate), ref.sand_rate, r.wall_seconds, r.steps);
    s.row("safety", factors[i], profile_error(l.stress, ref_load.stress), ref_load.stress.front(), l.wall_seconds, l.steps);
  }
  q.row("chaos_floor", factors.front(), relative_error(floor.sand_rate, ref.sand_rate), ref.sand_rate, floor.wall_seconds, floor.steps);
  s.row("chaos_floor", factors.front(), profile_error(floor_load.stress, ref_load.stress), ref_load.stress.front(),
        floor_load.wall_seconds, floor_load.steps);
  return {q.path(), s.path()};
}

/// Contact stiffness kn = ks at safety 0.2: discharge-rate error vs speed-up (reference 1e8 N/m,
/// Table 5.1).
inline std::filesystem::path sweep_dem_stiffness(const KnobOptions& opt, const BedStudy& st) {
  const std::vector<double> ks = opt.quick ? std::vector<double>{1e8, 1e7, 1e6} : std::vector<double>{1e8, 3e7, 1e7, 3e6, 1e6};
  BedKnobs k;
  k.stiffness = ks.front();
  const WindowResult ref = run_dry(st.start, st.geometry, k, st.window);
  CsvWriter q(opt, "dem_stiffness",
              {"knob: contact stiffness kn = ks (N/m), dt = 0.2 sqrt(m/k) follows it", st.case_text(), st.window_text(),
               "error: |Q - Q_ref| / Q_ref, Q the sand discharge rate; reference: 1e8 N/m (Table 5.1)",
               "wall_seconds: CPU seconds of the run (single thread); work_units: time steps"});
  q.row("stiffness", ks.front(), 0.0, ref.sand_rate, ref.wall_seconds, ref.steps);
  for (std::size_t i = 1; i < ks.size(); ++i) {
    k.stiffness = ks[i];
    const WindowResult r = run_dry(st.start, st.geometry, k, st.window);
    q.row("stiffness", ks[i], relative_error(r.sand_rate, ref.sand_rate), ref.sand_rate, r.wall_seconds, r.steps);
  }
  return q.path();
}

/// Neighbour skin: the cost of the rebuilds vs the pair loop; the trajectory must be the same
/// up to round-off (error: the largest end-position difference in d_p vs the chaos floor).
inline std::filesystem::path sweep_dem_skin(const KnobOptions& opt, const BedStudy& st) {
  const double d = st.geometry.d_mean;
  const std::vector<double> skins = opt.quick ? std::vector<double>{0.1, 0.025, 0.4} : std::vector<double>{0.1, 0.025, 0.05, 0.2, 0.4};
  BedKnobs k;
  k.skin = skins.front() * d;
  const WindowResult ref = run_dry(st.start, st.geometry, k, st.window);
  const WindowResult floor = run_dry(perturbed(st.start), st.geometry, k, st.window);
  CsvWriter q(opt, "dem_skin",
              {"knob: Verlet neighbour skin, knob_value = skin / d_p (default 0.15 mm = 0.1 d_p)", st.case_text(), st.window_text(),
               "error: largest end-of-window distance between the same grain in the two runs, in d_p (0 = bit-identical); "
               "reference: skin 0.1 d_p",
               "wall_seconds: CPU seconds of the run (single thread); work_units: neighbour-list builds"});
  q.row("skin", skins.front(), 0.0, ref.sand_rate, ref.wall_seconds, ref.rebuilds);
  for (std::size_t i = 1; i < skins.size(); ++i) {
    k.skin = skins[i] * d;
    const WindowResult r = run_dry(st.start, st.geometry, k, st.window);
    q.row("skin", skins[i], trajectory_difference(r, ref, d), ref.sand_rate, r.wall_seconds, r.rebuilds);
  }
  q.row("chaos_floor", skins.front(), trajectory_difference(floor, ref, d), ref.sand_rate, floor.wall_seconds, floor.rebuilds);
  // The same after 2 ms (about 4,600 steps, before chaos amplifies the round-off of a reordered
  // sum): the difference must be at round-off level.
  WindowSpec early = st.window;
  early.window = 2e-3;
  early.rate_from = 0.0;
  k.skin = skins.front() * d;
  const WindowResult ref_early = run_dry(st.start, st.geometry, k, early);
  for (std::size_t i = 1; i < skins.size(); ++i) {
    k.skin = skins[i] * d;
    const WindowResult r = run_dry(st.start, st.geometry, k, early);
    q.row("skin_at_2ms", skins[i], trajectory_difference(r, ref_early, d), ref_early.sand_rate, r.wall_seconds, r.rebuilds);
  }
  return q.path();
}


}  // namespace sinkhole::accuracy_cost
