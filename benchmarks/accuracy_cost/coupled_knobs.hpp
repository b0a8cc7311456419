#pragma once
// Accuracy-versus-cost sweeps of the coupled DEM–Darcy knobs (issue 7) on the reference bed under
// water (reference_bed.hpp: run_wet, DarcyConsistent drag + buoyancy), from the same shared
// settled state as the DEM rows, kn = 1e6 N/m, dt = 0.2 sqrt(m/k):
//   coupled_interval        coupling interval (s): sand and water rate
//   coupled_porosity_sand   porosity-map method x cell size (d_p): sand rate
//   coupled_porosity_water  the same runs: water rate
//   coupled_darcy_tolerance relative residual of the steady solve: sand and water rate
//   coupled_grain_size      grain size at fixed k0, slot and box (coarse-graining, Sec. 5.3): each
//                           size settles its own bed (same seed, same bed height)
// Error: |Q - Q_ref| / Q_ref for the sand discharge rate and the mean defect water inflow over the
// rate window; a `chaos_floor` row (one grain moved by 1 nm) bounds what the window can resolve.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "dem_knobs.hpp"
#include "presets.hpp"

namespace sinkhole::accuracy_cost {

inline std::string coupled_case_text(const BedStudy& st) {
  char buf[260];
  std::snprintf(buf, sizeof buf,
                "coupled: water %.0f mm above the bed, Cartesian<2> Darcy grid floor..bed top, slot faces at zero pressure, "
                "k0 = %.3g m/s at n0 = %.2g, DarcyConsistent drag + buoyancy, kn = 1e6 N/m, safety 0.2",
                1e3 * st.geometry.water_above_bed, st.geometry.k0, st.geometry.n0);
  return buf;
}

/// The sand and water rows of one coupled run against the reference run.
inline void rate_rows(CsvWriter& q, const std::string& prefix, double knob, const WindowResult& r, const WindowResult& ref) {
  q.row(prefix + "sand", knob, relative_error(r.sand_rate, ref.sand_rate), ref.sand_rate, r.wall_seconds, r.exchanges);
  q.row(prefix + "water", knob, relative_error(r.water_rate, ref.water_rate), ref.water_rate, r.wall_seconds, r.exchanges);
}

/// Coupling interval 1e-4 ... 1e-2 s (exact porosity, cells 2 d_p).
inline std::filesystem::path sweep_coupling_interval(const KnobOptions& opt, const BedStudy& st) {
  const std::vector<double> iv =
      opt.quick ? std::vector<double>{1e-4, 1e-3, 1e-2} : std::vector<double>{1e-4, 3e-4, 1e-3, 3e-3, 1e-2};
  BedKnobs k;
  k.coupling_interval = iv.front();
  const WindowResult ref = run_wet(st.start, st.geometry, k, st.window);
  const WindowResult floor = run_wet(perturbed(st.start), st.geometry, k, st.window);
  CsvWriter q(opt, "coupled_interval",
              {"knob: coupling interval (s) between Darcy exchanges (porosity map exact, cells 2 d_p, tolerance 1e-8)",
               st.case_text(), coupled_case_text(st), st.window_text(),
               "error: |Q - Q_ref| / Q_ref for the sand rate (method sand) and the water rate (method water); reference: interval 1e-4 s",
               "wall_seconds: CPU seconds of the run (single thread); work_units: Darcy exchanges"});
  rate_rows(q, "", iv.front(), ref, ref);
  for (std::size_t i = 1; i < iv.size(); ++i) {
    k.coupling_interval = iv[i];
    rate_rows(q, "", iv[i], run_wet(st.start, st.geometry, k, st.window), ref);
  }
  rate_rows(q, "chaos_floor_", iv.front(), floor, ref);
  return q.path();
}

/// Porosity-map method x cell size 1 ... 5 d_p (interval 1e-3 s); reference: exact at 1 d_p.
inline std::vector<std::filesystem::path> sweep_porosity_map(const KnobOptions& opt, const BedStudy& st) {
  using coupling::PorosityMethod;
  const std::vector<double> cells = opt.quick ? std::vector<double>{1, 2, 5} : std::vector<double>{1, 1.5, 2, 3, 5};
  const std::vector<PorosityMethod> methods{PorosityMethod::exact, PorosityMethod::subsampled, PorosityMethod::measurement_sphere};
  BedKnobs k;
  k.cell_size = cells.front();
  const WindowResult ref = run_wet(st.start, st.geometry, k, st.window);
  std::vector<std::string> head{"knob: porosity-map method (curves) x Darcy cell size (knob_value, in d_p); interval 1e-3 s",
                                st.case_text(), coupled_case_text(st), st.window_text()};
  auto with = [&](std::string e) {
    auto h = head;
    h.push_back(std::move(e));
    h.push_back("wall_seconds: CPU seconds of the run (single thread); work_units: Darcy cells");
    return h;
  };
  CsvWriter qs(opt, "coupled_porosity_sand", with("error: |Q_s - Q_s,ref| / Q_s,ref sand rate; reference: exact map, cells 1 d_p"));
  CsvWriter qw(opt, "coupled_porosity_water", with("error: |Q_w - Q_w,ref| / Q_w,ref water rate; reference: exact map, cells 1 d_p"));
  for (const auto m : methods)
    for (const double c : cells) {
      k.porosity = m;
      k.cell_size = c;
      const bool is_ref = m == PorosityMethod::exact && c == cells.front();
      const WindowResult r = is_ref ? ref : run_wet(st.start, st.geometry, k, st.window);
      const double nx = std::round(st.geometry.width / (c * st.geometry.d_mean));
      const double ny = std::round(bed_top(st.start) / (c * st.geometry.d_mean));
      qs.row(coupling::name(m), c, relative_error(r.sand_rate, ref.sand_rate), ref.sand_rate, r.wall_seconds, nx * ny);
      qw.row(coupling::name(m), c, relative_error(r.water_rate, ref.water_rate), ref.water_rate, r.wall_seconds, nx * ny);
    }
  return {qs.path(), qw.path()};
}

/// Darcy solver tolerance (relative residual of the warm-started steady solve).
inline std::filesystem::path sweep_darcy_tolerance(const KnobOptions& opt, const BedStudy& st) {
  const std::vector<double> tol = opt.quick ? std::vector<double>{1e-10, 1e-6, 1e-3} : std::vector<double>{1e-10, 1e-8, 1e-6, 1e-4, 1e-3, 1e-2};
  BedKnobs k;
  k.darcy_tolerance = tol.front();
  const WindowResult ref = run_wet(st.start, st.geometry, k, st.window);
  CsvWriter q(opt, "coupled_darcy_tolerance",
              {"knob: relative residual tolerance of the steady Darcy solve (multigrid-CG, warm start), interval 1e-3 s, cells 2 d_p",
               st.case_text(), coupled_case_text(st), st.window_text(),
               "error: |Q - Q_ref| / Q_ref sand (method sand) and water (method water); reference: tolerance 1e-10",
               "wall_seconds: CPU seconds of the run (single thread); work_units: Darcy exchanges"});
  rate_rows(q, "", tol.front(), ref, ref);
  for (std::size_t i = 1; i < tol.size(); ++i) {
    k.darcy_tolerance = tol[i];
    rate_rows(q, "", tol[i], run_wet(st.start, st.geometry, k, st.window), ref);
  }
  return q.path();
}

/// Grain size d at fixed permeability k0, slot (9 mm), box and bed height: the coarse-graining
/// trade-off of Sec. 5.3 (the thesis's 1.5 mm grains stand for clusters of finer sand). Cost falls
/// as about d^-3.5 (grains ~ d^-2, dt ~ d^1.5); the water rate should not move (k0 is fixed), the
/// sand rate moves as the slot holds fewer or more grains (Beverloo's D - k d). Reference: 1.5 mm.
inline std::filesystem::path sweep_grain_size(const KnobOptions& opt, const BedStudy& st) {
  const std::vector<double> sizes = opt.quick ? std::vector<double>{1.5e-3, 2.25e-3} : std::vector<double>{1.0e-3, 1.25e-3, 1.5e-3, 1.8e-3, 2.25e-3};
  const BedKnobs k;  // interval 1e-3 s, exact map, cells 2 d, kn = 1e6 N/m
  const WindowResult ref = run_wet(st.start, st.geometry, k, st.window);
  const double slot = st.geometry.slot * st.geometry.d_mean;
  CsvWriter q(opt, "coupled_grain_size",
              {"knob: mean grain diameter d (m) at fixed k0, slot 9 mm, box and bed height (each size settles its own bed)",
               st.case_text(), coupled_case_text(st), st.window_text(),
               "error: |Q - Q_ref| / Q_ref sand (method sand) and water (method water); reference: d = 1.5 mm (Table 5.1)",
               "wall_seconds: CPU seconds of the run (single thread), settling excluded; work_units: grain-steps"});
  for (const double d : sizes) {
    WindowResult r = ref;
    double grains = static_cast<double>(st.start.size());
    if (d != st.geometry.d_mean) {
      BedGeometry g = st.geometry;
      g.d_mean = d;
      g.slot = slot / d;
      g.rows = static_cast<int>(std::lround(st.geometry.rows * st.geometry.d_mean / d));
      const Bed bed = settled_bed(g);
      grains = static_cast<double>(bed.size());
      r = run_wet(bed, g, k, st.window);
    }
    q.row(std::string("sand"), d, relative_error(r.sand_rate, ref.sand_rate), ref.sand_rate, r.wall_seconds, grains * r.steps);
    q.row(std::string("water"), d, relative_error(r.water_rate, ref.water_rate), ref.water_rate, r.wall_seconds, grains * r.steps);
    std::printf("  grain size %.3g mm: %.0f grains, sand %.4g m^2/s, water %.4g m^2/s, %.3g CPU s\n", 1e3 * d, grains,
                r.sand_rate, r.water_rate, r.wall_seconds);
  }
  return q.path();
}

/// The presets of scene/accuracy.hpp on the short reference case (0.03 s window): sand and water
/// rate errors against preset_reference() (the numbers docs/accuracy-cost.md and tests/accuracy use).
inline std::filesystem::path measure_presets(const KnobOptions& opt, const BedStudy& st) {
  const WindowResult ref = preset_reference_run(st.start, st.geometry);
  const WindowResult floor = run_wet(perturbed(st.start), st.geometry, preset_reference(st.geometry), preset_window());
  CsvWriter q(opt, "presets",
              {"knob: accuracy preset (knob_value: 0 fast, 1 balanced, 2 accurate; scene/accuracy.hpp)", st.case_text(),
               coupled_case_text(st), "window: slot opens at t = 0, run 0.03 s, rates over [0.01, 0.03] s",
               "error: |Q - Q_ref| / Q_ref sand (method sand) and water (method water); reference: safety 0.1, interval 1e-4 s, "
               "exact map, cells 1 d_p, tolerance 1e-10",
               "wall_seconds: CPU seconds of the run (single thread); work_units: time steps"});
  double i = 0.0;
  for (const auto& p : scene::accuracy_presets()) {
    const PresetErrors e = measure_preset(st.start, p, ref, st.geometry);
    q.row(std::string("sand"), i, e.sand, ref.sand_rate, e.run.wall_seconds, e.run.steps);
    q.row(std::string("water"), i, e.water, ref.water_rate, e.run.wall_seconds, e.run.steps);
    i += 1.0;
  }
  q.row("reference_sand", 3, 0.0, ref.sand_rate, ref.wall_seconds, ref.steps);
  q.row("chaos_floor_sand", 3, relative_error(floor.sand_rate, ref.sand_rate), ref.sand_rate, floor.wall_seconds, floor.steps);
  q.row("chaos_floor_water", 3, relative_error(floor.water_rate, ref.water_rate), ref.water_rate, floor.wall_seconds, floor.steps);
  return q.path();
}

}  // namespace sinkhole::accuracy_cost
