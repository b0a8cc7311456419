// bench_coupling: one coupled step of guo-run4 (tests/coupling/guo_run4.hpp: 7,247 grains of
// 1.5 mm, Table 5.1 contacts, 12 x 10 x 12 Darcy cells), broken into its parts:
//   dem_step        one DEM step with gravity, supply layer and the frozen fluid force (the
//                   coupling's add_force) -- 232,000 of them per 0.01 s coupling interval at
//                   dt = 0.2 sqrt(m/k) = 4.3e-8 s;
//   dem_step_dry    the same without the fluid (the dry scene); both on 1 and 2 threads;
//   porosity_map    grains -> cells (exact sphere–box overlap), on the harness's 2.5 mm cells and
//                   on the built-in scene's 1.5 mm (cell_um);
//   porosity_map_sphere  the same by Appendix B's measurement sphere, radius in um (0: the sphere
//                   of the cell's volume; 3000 and 5000: darcy.measurement_radius of the
//                   guo-run4 study in docs/validation.md);
//   darcy_solve     steady solve, cold (uniform head) and warm (the last head, the loop's case);
//   drag            buoyancy + drag of every grain from the frozen fields (/1: on the relative flux);
//   exchange        the whole exchange (porosity, k, solve, fields, drag check), 1 and 2 threads
//                   (the exact porosity map's overlaps run on the scene's threads).
// Counters: projected_3s_h = the wall time for 3.0 s simulated from this part's time per call
// (dem_step: 3.0 / dt calls; exchange: 300 calls); the sum of the two is the projection.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <tuple>

#include "guo_run4.hpp"

using namespace sinkhole;

namespace {
guo::Run& scene(bool wet, int threads = 1, bool relative_flux = false, double cell = guo::Params{}.cell) {
  static std::map<std::tuple<bool, int, bool, double>, std::unique_ptr<guo::Run>> runs;
  auto& r = runs[{wet, threads, relative_flux, cell}];
  if (!r) {
    guo::Params P;
    P.wet = wet;
    P.threads = threads;
    P.relative_flux = relative_flux;
    P.cell = cell;
    r = std::make_unique<guo::Run>(P);
    if (wet) r->fluid()->exchange(r->system().particles(), 0.0);
    for (int i = 0; i < 20; ++i) r->step();  // neighbour list built, first forces
  }
  return *r;
}

void dem_step(benchmark::State& st, bool wet) {
  auto& run = scene(wet, static_cast<int>(st.range(0)));
  for (auto _ : st) run.step();
  st.counters["dt_s"] = run.time_step();
  st.counters["grains"] = static_cast<double>(run.system().size());
  st.counters["particle_steps_per_s"] = benchmark::Counter(static_cast<double>(run.system().size()), benchmark::Counter::kIsIterationInvariantRate);
  // (seconds per call) x (3.0 / dt calls) / 3600: an inverted rate of 3600 dt / 3.0 per call
  st.counters["projected_3s_h"] = benchmark::Counter(3600.0 * run.time_step() / 3.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
void BM_dem_step(benchmark::State& st) { dem_step(st, true); }
void BM_dem_step_dry(benchmark::State& st) { dem_step(st, false); }

double cell_of(const benchmark::State& st) { return 1e-6 * static_cast<double>(st.range(0)); }

void BM_porosity_map(benchmark::State& st) {
  auto& run = scene(true, 1, false, cell_of(st));
  const auto& map = run.fluid()->porosity_map();
  coupling::PorosityField f;
  for (auto _ : st) {
    map.map(run.system().particles(), f);
    benchmark::DoNotOptimize(f.porosity.data());
  }
}

void BM_porosity_map_sphere(benchmark::State& st) {
  auto& run = scene(true, 1, false, cell_of(st));
  auto settings = run.fluid()->settings().porosity;
  settings.method = coupling::PorosityMethod::measurement_sphere;
  settings.measurement_radius = 1e-6 * static_cast<double>(st.range(1));
  const coupling::PorosityMap<Cartesian<3>> map(run.fluid()->flow().grid(), settings);
  coupling::PorosityField f;
  for (auto _ : st) {
    map.map(run.system().particles(), f);
    benchmark::DoNotOptimize(f.porosity.data());
  }
  st.counters["cells"] = static_cast<double>(f.porosity.size());
}

void BM_darcy_solve(benchmark::State& st) {
  auto& run = scene(true);
  auto& flow = run.fluid()->flow();
  const bool cold = st.range(0) == 0;
  const auto head = flow.head();
  int it = 0;
  for (auto _ : st) {
    st.PauseTiming();
    if (cold) flow.set_head(0.0);
    else {
      auto h = head;
      for (std::size_t c = 0; c < h.size(); ++c) h[c] *= 1.0 + 1e-3 * std::sin(0.37 * static_cast<double>(c));  // a nearby field
      flow.set_head(h);
    }
    st.ResumeTiming();
    it = flow.solve_steady(run.fluid()->settings().solver).iterations;
  }
  flow.set_head(head);
  st.counters["iterations"] = it;
  st.counters["cells"] = static_cast<double>(flow.size());
}

void BM_drag(benchmark::State& st) {  // arg 1: on the relative flux (the water damps the grains)
  auto& run = scene(true, 1, st.range(0) != 0);
  const auto& p = run.system().particles();
  const auto* fluid = run.fluid();
  for (auto _ : st) {
    Vec<3> s = Vec<3>::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) s += fluid->fluid_force(p, i);
    benchmark::DoNotOptimize(s);
  }
}

void BM_exchange(benchmark::State& st) {
  auto& run = scene(true, static_cast<int>(st.range(0)));
  auto* fluid = run.fluid();
  coupling::PhaseTimes sum;
  for (auto _ : st) {
    const auto& r = fluid->exchange(run.system().particles(), run.system().time());
    sum.porosity += r.seconds.porosity, sum.permeability += r.seconds.permeability, sum.solve += r.seconds.solve;
    sum.fields += r.seconds.fields, sum.drag += r.seconds.drag;
  }
  const double n = static_cast<double>(st.iterations());
  st.counters["porosity_ms"] = 1e3 * sum.porosity / n;
  st.counters["permeability_ms"] = 1e3 * sum.permeability / n;
  st.counters["solve_ms"] = 1e3 * sum.solve / n;
  st.counters["fields_ms"] = 1e3 * sum.fields / n;
  st.counters["drag_ms"] = 1e3 * sum.drag / n;
  st.counters["projected_3s_h"] = benchmark::Counter(3600.0 / 300.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
}  // namespace

BENCHMARK(BM_dem_step)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_dem_step_dry)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_porosity_map)->ArgName("cell_um")->Arg(2500)->Arg(1500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_porosity_map_sphere)->ArgNames({"cell_um", "radius_um"})->ArgsProduct({{2500, 1500}, {0, 3000, 5000}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_darcy_solve)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_drag)->ArgName("relative_flux")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_exchange)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
