#pragma once
// Accuracy-versus-cost rows of guo-run4 itself (issues 5 and 7): contact stiffness and time-step
// safety against the Table 5.1 settings (kn = ks = 1e8 N/m, dt = 0.2 sqrt(m/k)), every run started
// from the same settled 7,247-grain bed (tests/coupling/guo_run4.hpp: the S1 bed of the peers),
// wet (Darcy-consistent drag + buoyancy, water 20 mm above the sand, supply layer), over the
// common window [0, T] after the orifice opens:
//   guo_stiffness   method stiffness_sand / stiffness_water: kn = ks at safety 0.2;
//                   safety0.5_sand / _water: the same stiffnesses at safety 0.5;
//                   chaos_floor_sand / _water: the 1e7 N/m run with one grain moved by 1 nm
//                   (what the window can resolve at all)            (group guo-stiffness)
//   guo_time_step   the safety factor 0.5 ... 0.9 at kn = 1e8 N/m (safety_*) and at 3e7 N/m
//                   (safety_soft_*), the long run's stiffness       (group guo-dt)
//   guo_interval    the coupling interval 3e-4 ... 2.5e-2 s against 1e-4 s at kn = 3e7 N/m, safety
//                   0.5, and the chaos floor at 0.01 s               (group guo-interval)
//   guo_porosity_{sand,water}  porosity map (exact, subsampled, measurement sphere) x Darcy cell
//                   1 ... 5 d_p against the exact map on cells of 1 d_p, and the chaos floor
//                   (group guo-porosity)
//   guo_measurement_radius  Appendix B's measurement sphere by radius (0 = the cell's volume,
//                   1.5 ... 5 mm) on the built-in scene's cells of 1 d_p against the exact map on
//                   the same cells, and the exact map nudged (group guo-radius)
//   guo_tolerance   the Darcy solve's relative residual 1e-4 ... 1e-10 against 1e-12
//                   (group guo-tolerance); both at the long run's kn = 3e7 N/m, safety 0.5,
//                   interval 0.01 s
//   guo_ensemble    the chaos floor as an ensemble: the long run's setting with one grain moved
//                   by 1 nm, five members moving five different grains (ensemble_*), against the
//                   unperturbed run; rows ensemble_spread_*: the relative standard deviation of
//                   all six runs (group guo-ensemble)
// Error: |Q - Q_ref| / Q_ref, Q the sand rate (least-squares slope of the eroded solid volume
// over [T/5, T]) and the mean orifice water inflow; the issue admits a softer or longer step for
// the long guo-run4 run only where the sand rate stays within 5% of the reference here.
// Opt-in (`--only guo`, or one of its groups): about 40 + 30 + 25 + 40 + 15 + 15 + 15 min of one core
// at T = 0.05 s (the 1e8 N/m reference alone is 1.15e6 steps, about 12 min). `--threads N` runs
// each row on N OpenMP threads (bit-identical results within one build).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "analytical_knobs.hpp"
#include "dem_knobs.hpp"
#include "guo_run4.hpp"

namespace sinkhole::accuracy_cost {

struct GuoRow {
  double sand = 0, water = 0, wall = 0, eroded = 0;
  std::size_t steps = 0;
};

inline GuoRow run_guo(const guo::Params& P, double window) {
  guo::Run run(P);
  const auto t0 = std::chrono::steady_clock::now();
  const double every = window / 20;
  run.advance(window, every);
  GuoRow r;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::tie(r.sand, r.water) = run.rates(window / 5, window);
  r.eroded = run.system().eroded_volume();
  r.steps = static_cast<std::size_t>(std::lround(window / run.time_step()));
  std::printf("  guo-run4 kn %.3g N/m, safety %.2g, interval %.3g s, %s map (radius %.3g mm) on %.3g mm cells, tolerance %.0e%s: "
              "sand %.5g m^3/s, water %.5g m^3/s, eroded %.0f grains, %.0f s wall\n",
              P.stiffness, P.safety, P.interval, coupling::name(P.porosity), P.measurement_radius * 1e3, P.cell * 1e3, P.tolerance,
              P.nudge != 0.0 ? " (nudged)" : "", r.sand, r.water, r.eroded / (constants::pi * 1.5e-3 * 1.5e-3 * 1.5e-3 / 6), r.wall);
  std::fflush(stdout);
  return r;
}
inline GuoRow run_guo(double stiffness, double safety, double window, int threads, double nudge = 0.0,
                      double interval = 0.01) {
  guo::Params P;
  P.stiffness = stiffness;
  P.safety = safety;
  P.threads = threads;
  P.nudge = nudge;
  P.interval = interval;
  return run_guo(P, window);
}
/// The long run's setting (kn = 3e7 N/m, safety 0.5, interval 0.01 s; quick: 1e6 N/m).
inline guo::Params guo_long_run(const KnobOptions& opt) {
  guo::Params P;
  P.stiffness = opt.quick ? 1e6 : 3e7;
  P.safety = 0.5;
  P.threads = opt.threads;
  return P;
}

/// The common window and case lines of both guo CSVs.
inline double guo_window(const KnobOptions& opt) { return opt.guo_window > 0 ? opt.guo_window : (opt.quick ? 0.01 : 0.05); }
/// reference: what Q_ref is (e.g. "kn = 1e8 N/m at safety 0.2").
inline std::vector<std::string> guo_comments(const std::string& knob, double window, const std::string& reference) {
  char w[260];
  std::snprintf(w, sizeof w,
                "window: the orifice opens at t = 0, run %.3g s, sand rate = slope of the eroded volume over [%.3g, %.3g] s, "
                "water rate = mean orifice inflow of the samples there", window, window / 5, window);
  const std::string e = "error: |Q - Q_ref| / Q_ref for the sand rate (_sand, solid volume) and the water rate (_water); "
                        "reference: " + reference;
  return {knob,
          "case: guo-run4 (tests/coupling/guo_run4.hpp): the S1 bed of 7,247 grains of 1.5 mm, 10 mm lateral orifice, "
          "water 20 mm above the sand, k0 = 0.025 m/s, DarcyConsistent drag + buoyancy, supply layer, Table 5.1 law",
          w, e, "wall_seconds: wall seconds of the run (threads as given); work_units: time steps"};
}
inline std::string stiffness_at(double k, double safety) {
  char b[80];
  std::snprintf(b, sizeof b, "kn = %.3g N/m at safety %.2g", k, safety);
  return b;
}
/// A sand and a water row of run r against ref.
inline void guo_rows(CsvWriter& q, const std::string& method, double knob, const GuoRow& r, const GuoRow& ref) {
  q.row(method + "_sand", knob, relative_error(r.sand, ref.sand), ref.sand, r.wall, static_cast<double>(r.steps));
  q.row(method + "_water", knob, relative_error(r.water, ref.water), ref.water, r.wall, static_cast<double>(r.steps));
}

/// Stiffness kn = ks at safety 0.2 and 0.5 against Table 5.1, and the chaos floor.
inline std::filesystem::path sweep_guo_stiffness(const KnobOptions& opt) {
  const double window = guo_window(opt);
  const double ref_k = opt.quick ? 1e7 : 1e8;  // quick: a smoke run of the machinery, not the map
  const std::vector<double> soft = opt.quick ? std::vector<double>{1e6} : std::vector<double>{3e7, 1e7, 3e6, 1e6};
  const std::vector<double> big_step = opt.quick ? std::vector<double>{} : std::vector<double>{1e8, 3e7, 1e7, 3e6, 1e6};
  CsvWriter q(opt, "guo_stiffness",
              guo_comments("knob: contact stiffness kn = ks (N/m) at dt = 0.2 sqrt(m/k) (method stiffness_*) and at "
                           "0.5 sqrt(m/k) (safety0.5_*)", window, stiffness_at(ref_k, 0.2)));
  const GuoRow ref = run_guo(ref_k, 0.2, window, opt.threads);
  // the floor: a soft row (1e7 N/m, a third of the reference's cost) against itself nudged
  const double floor_k = opt.quick ? 1e6 : 1e7;
  GuoRow base;
  guo_rows(q, "stiffness", ref_k, ref, ref);
  for (double k : soft) {
    const GuoRow r = run_guo(k, 0.2, window, opt.threads);
    guo_rows(q, "stiffness", k, r, ref);
    if (k == floor_k) base = r;
  }
  for (double k : big_step) guo_rows(q, "safety0.5", k, run_guo(k, 0.5, window, opt.threads), ref);
  guo_rows(q, "chaos_floor", floor_k, run_guo(floor_k, 0.2, window, opt.threads, 1e-9), base);
  return q.path();
}

/// The time-step safety factor at Table 5.1's stiffness and at 3e7 N/m (the long run's stiffness),
/// both against Table 5.1 at safety 0.2: the projection's largest accurate step (issue 5). A step
/// the contact network cannot take is reported, not written as a row.
inline std::filesystem::path sweep_guo_time_step(const KnobOptions& opt) {
  const double window = guo_window(opt);
  const double ref_k = opt.quick ? 1e6 : 1e8;
  const double soft_k = opt.quick ? 1e6 : 3e7;
  const std::vector<double> stiff = opt.quick ? std::vector<double>{0.5} : std::vector<double>{0.5, 0.7, 0.9};
  const std::vector<double> soft = opt.quick ? std::vector<double>{} : std::vector<double>{0.7, 0.9};
  char knob[200];
  std::snprintf(knob, sizeof knob, "knob: time-step safety factor dt / sqrt(m/k) at kn = ks = %.3g N/m (method safety_*) "
                                   "and at %.3g N/m (safety_soft_*)", ref_k, soft_k);
  CsvWriter q(opt, "guo_time_step", guo_comments(knob, window, stiffness_at(ref_k, 0.2)));
  const GuoRow ref = run_guo(ref_k, 0.2, window, opt.threads);
  guo_rows(q, "safety", 0.2, ref, ref);
  const auto row = [&](const std::string& method, double k, double f) {
    try {
      guo_rows(q, method, f, run_guo(k, f, window, opt.threads), ref);
    } catch (const Error& e) {
      std::printf("  guo-run4 kn %.3g N/m, safety %.2g: no result (%s)\n", k, f, e.what());
    }
  };
  for (double f : stiff) row("safety", ref_k, f);
  for (double f : soft) row("safety_soft", soft_k, f);
  return q.path();
}

/// The coupling interval (the thesis: 0.01 s) at the long run's setting (kn = 3e7 N/m, safety 0.5)
/// against the finest interval, 1e-4 s, and the chaos floor at 0.01 s (the same run nudged).
inline std::filesystem::path sweep_guo_interval(const KnobOptions& opt) {
  const double window = guo_window(opt);
  const double k = opt.quick ? 1e6 : 3e7, safety = 0.5;
  const double finest = opt.quick ? 1e-3 : 1e-4;
  const std::vector<double> intervals =
      opt.quick ? std::vector<double>{1e-2} : std::vector<double>{3e-4, 1e-3, 3e-3, 1e-2, 2.5e-2};
  char knob[200];
  std::snprintf(knob, sizeof knob, "knob: coupling interval (s) at kn = ks = %.3g N/m, dt = 0.5 sqrt(m/k); reference: "
                                   "the interval %.3g s (not the stiffness)", k, finest);
  CsvWriter q(opt, "guo_interval", guo_comments(knob, window, "the interval 1e-4 s (quick: 1e-3 s)"));
  const GuoRow ref = run_guo(k, safety, window, opt.threads, 0.0, finest);
  q.row("interval_sand", finest, 0.0, ref.sand, ref.wall, static_cast<double>(ref.steps));
  q.row("interval_water", finest, 0.0, ref.water, ref.wall, static_cast<double>(ref.steps));
  GuoRow at_thesis;
  for (double dt_c : intervals) {
    const GuoRow r = run_guo(k, safety, window, opt.threads, 0.0, dt_c);
    guo_rows(q, "interval", dt_c, r, ref);
    if (dt_c == 1e-2) at_thesis = r;
  }
  if (!opt.quick) guo_rows(q, "chaos_floor", 1e-2, run_guo(k, safety, window, opt.threads, 1e-9, 1e-2), at_thesis);
  return q.path();
}

/// Porosity map x Darcy cell size (1 ... 5 d_p, d_p = 1.5 mm) at the long run's setting against
/// the exact map on cells of 1 d_p; one CSV per rate (the sand and the water rate differ in kind:
/// the cells set the orifice's drained faces, the grains' drag sets the sand).
inline std::vector<std::filesystem::path> sweep_guo_porosity(const KnobOptions& opt) {
  const double window = guo_window(opt), d = 1.5e-3;
  const std::vector<double> cells = opt.quick ? std::vector<double>{1.0, 2.5} : std::vector<double>{1.0, 5.0 / 3.0, 2.5, 10.0 / 3.0, 5.0};
  const std::vector<coupling::PorosityMethod> methods = {coupling::PorosityMethod::exact, coupling::PorosityMethod::subsampled,
                                                         coupling::PorosityMethod::measurement_sphere};
  guo::Params P = guo_long_run(opt);
  char knob[200];
  std::snprintf(knob, sizeof knob, "knob: Darcy cell size (grain diameters, d_p = 1.5 mm) per porosity map at kn = ks = "
                                   "%.3g N/m, dt = 0.5 sqrt(m/k), interval 0.01 s; reference: the exact map on cells of 1 d_p",
                P.stiffness);
  CsvWriter sand(opt, "guo_porosity_sand", guo_comments(knob, window, "the exact map on cells of 1 d_p"));
  CsvWriter water(opt, "guo_porosity_water", guo_comments(knob, window, "the exact map on cells of 1 d_p"));
  P.cell = cells.front() * d;
  const GuoRow ref = run_guo(P, window);
  GuoRow at_default;
  for (auto m : methods)
    for (double c : cells) {
      P.porosity = m;
      P.cell = c * d;
      const bool is_ref = m == coupling::PorosityMethod::exact && c == cells.front();
      const GuoRow r = is_ref ? ref : run_guo(P, window);
      if (m == coupling::PorosityMethod::exact && P.cell == 2.5e-3) at_default = r;
      const std::string name = coupling::name(m);
      sand.row(name, c, relative_error(r.sand, ref.sand), ref.sand, r.wall, static_cast<double>(r.steps));
      water.row(name, c, relative_error(r.water, ref.water), ref.water, r.wall, static_cast<double>(r.steps));
    }
  if (!opt.quick) {  // the default cell (2.5 mm, exact) nudged: what the window resolves
    P = guo_long_run(opt);
    P.nudge = 1e-9;
    const GuoRow r = run_guo(P, window);
    sand.row("chaos_floor", P.cell / d, relative_error(r.sand, at_default.sand), at_default.sand, r.wall,
             static_cast<double>(r.steps));
    water.row("chaos_floor", P.cell / d, relative_error(r.water, at_default.water), at_default.water, r.wall,
              static_cast<double>(r.steps));
  }
  return {sand.path(), water.path()};
}

/// The measurement sphere's radius (Appendix B gives none; darcy.measurement_radius) on the built-in
/// scene's cells of 1 d_p = 1.5 mm at the long run's setting, against the exact map on the same
/// cells; the chaos floor is that reference nudged. Radius 0 is the sphere of the cell's volume
/// (0.93 mm).
inline std::filesystem::path sweep_guo_measurement_radius(const KnobOptions& opt) {
  const double window = guo_window(opt), d = 1.5e-3;
  const std::vector<double> radii = opt.quick ? std::vector<double>{0.0, 3e-3} : std::vector<double>{0.0, 1.5e-3, 2.25e-3, 3e-3, 4e-3, 5e-3};
  const double equal_volume = std::cbrt(3.0 / (4.0 * constants::pi)) * d;  // radius 0's sphere, 0.93 mm
  guo::Params P = guo_long_run(opt);
  P.cell = d;
  char knob[220];
  std::snprintf(knob, sizeof knob, "knob: measurement-sphere radius (mm) on 1.5 mm cells, kn = ks = %.3g N/m, safety 0.5; "
                                   "exact map drawn at %.2f mm", P.stiffness, equal_volume * 1e3);
  CsvWriter q(opt, "guo_measurement_radius", guo_comments(knob, window, "the exact map on the same cells of 1.5 mm"));
  const GuoRow ref = run_guo(P, window);
  guo_rows(q, "exact", equal_volume * 1e3, ref, ref);
  if (!opt.quick) {
    guo::Params nudged = P;
    nudged.nudge = 1e-9;
    guo_rows(q, "chaos_floor", equal_volume * 1e3, run_guo(nudged, window), ref);
  }
  P.porosity = coupling::PorosityMethod::measurement_sphere;
  for (double r : radii) {
    P.measurement_radius = r;
    guo_rows(q, "sphere", (r > 0 ? r : equal_volume) * 1e3, run_guo(P, window), ref);
  }
  return q.path();
}

/// The Darcy solve's tolerance (relative residual of the warm-started multigrid-CG) at the long
/// run's setting against 1e-12.
inline std::filesystem::path sweep_guo_tolerance(const KnobOptions& opt) {
  const double window = guo_window(opt);
  const std::vector<double> tolerances = opt.quick ? std::vector<double>{1e-4} : std::vector<double>{1e-4, 1e-6, 1e-8, 1e-10};
  guo::Params P = guo_long_run(opt);
  char knob[200];
  std::snprintf(knob, sizeof knob, "knob: Darcy solve tolerance (relative residual) at kn = ks = %.3g N/m, dt = 0.5 sqrt(m/k), "
                                   "interval 0.01 s, cells 2.5 mm; reference: 1e-12", P.stiffness);
  CsvWriter q(opt, "guo_tolerance", guo_comments(knob, window, "the tolerance 1e-12"));
  P.tolerance = 1e-12;
  const GuoRow ref = run_guo(P, window);
  guo_rows(q, "tolerance", P.tolerance, ref, ref);
  for (double tol : tolerances) {
    P.tolerance = tol;
    guo_rows(q, "tolerance", tol, run_guo(P, window), ref);
  }
  return q.path();
}

/// The chaos floor as an ensemble at the long run's setting: five runs, each with a different
/// grain moved by 1 nm (at 1/6 ... 5/6 of the grain list), against the unperturbed run, and the
/// relative standard deviation of the six (what one run's sand and water rates are good for).
inline std::filesystem::path sweep_guo_ensemble(const KnobOptions& opt) {
  const double window = guo_window(opt);
  const int members = opt.quick ? 2 : 5;
  guo::Params P = guo_long_run(opt);
  char knob[240];
  std::snprintf(knob, sizeof knob, "knob: ensemble member (grain moved by 1 nm at member/%d of the grain list) at kn = ks = "
                                   "%.3g N/m, dt = 0.5 sqrt(m/k), interval 0.01 s; reference: the unperturbed run",
                members + 1, P.stiffness);
  CsvWriter q(opt, "guo_ensemble", guo_comments(knob, window, "the unperturbed run"));
  const GuoRow ref = run_guo(P, window);
  std::vector<GuoRow> all{ref};
  P.nudge = 1e-9;
  for (int m = 1; m <= members; ++m) {
    P.nudge_at = static_cast<double>(m) / (members + 1);
    all.push_back(run_guo(P, window));
    q.row("ensemble_sand", m, relative_error(all.back().sand, ref.sand), ref.sand, all.back().wall,
          static_cast<double>(all.back().steps));
    q.row("ensemble_water", m, relative_error(all.back().water, ref.water), ref.water, all.back().wall,
          static_cast<double>(all.back().steps));
  }
  auto spread = [&](double GuoRow::*rate) {  // relative standard deviation (n - 1)
    double mean = 0.0, var = 0.0;
    for (const auto& r : all) mean += r.*rate / static_cast<double>(all.size());
    for (const auto& r : all) var += (r.*rate - mean) * (r.*rate - mean) / static_cast<double>(all.size() - 1);
    return std::sqrt(var) / mean;
  };
  double wall = 0.0;
  for (const auto& r : all) wall += r.wall;
  const double n = static_cast<double>(all.size());
  q.row("ensemble_spread_sand", n, spread(&GuoRow::sand), ref.sand, wall, static_cast<double>(ref.steps) * n);
  q.row("ensemble_spread_water", n, spread(&GuoRow::water), ref.water, wall, static_cast<double>(ref.steps) * n);
  std::printf("  ensemble of %zu: sand spread %.3g%%, water spread %.3g%%\n", all.size(), 100 * spread(&GuoRow::sand),
              100 * spread(&GuoRow::water));
  return q.path();
}

}  // namespace sinkhole::accuracy_cost
