// bench_darcy: speed of the Darcy grid (issue 4).
//  BM_Triad/<MB>                      STREAM-like triad a = b + s c (24 bytes per element moved)
//  BM_ExplicitB1<Cartesian<D>>/<n>    the explicit Eq. B.1 stencil: cell_updates_per_s, and
//                                     bandwidth_fraction = its byte rate / a triad over the
//                                     same working set measured in the same run
//  BM_Steady<Cartesian<D>>/<n>/<solver>  steady solve to a relative residual of 1e-8 from a
//                                     cold start: us_per_unknown, iterations
//  BM_ExplicitVsSteady<Cartesian<3>>/32  one coupling interval of 0.01 s: explicit B.1 (time per
//                                     step measured, the interval's cost projected, also at the
//                                     thesis's 1e-10 s step) against one steady solve, and the
//                                     head difference after a measured explicit run to steady
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <string>
#include <cmath>
#include <random>
#include <sinkhole/darcy.hpp>

#include "darcy_media.hpp"
#include <vector>

using namespace sinkhole;
using namespace sinkhole::darcy;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
/// CPU time of this thread (s): the one-core cost, unaffected by other jobs on a shared machine.
double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Best-of-10 triad bandwidth (thread CPU time) (bytes/s, STREAM counting 24 B per element) over arrays totalling
/// about `bytes`.
double triad_bandwidth(std::size_t bytes) {
  const std::size_t n = std::max<std::size_t>(bytes / 24, 1024);
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double s = 0.5;
  double best = 1e30;
  for (int rep = 0; rep < 10; ++rep) {
    const double t0 = cpu_now();
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
    best = std::min(best, cpu_now() - t0);
  }
  return 24.0 * static_cast<double>(n) / best;
}

void BM_Triad(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0)) * (1u << 20) / 24;
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 0.5 * c[i];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.counters["bytes_per_s"] =
      benchmark::Counter(24.0 * static_cast<double>(n) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Triad)->Arg(48)->Arg(768)->Unit(benchmark::kMillisecond)->UseRealTime();

using bench::random_porous_medium;

template <int Dim>
Grid<Cartesian<Dim>> box(int n, double size) {
  typename Cartesian<Dim>::Point lo{}, hi{};
  std::array<int, Dim> cells{};
  for (int a = 0; a < Dim; ++a) {
    hi[a] = size;
    cells[a] = n;
  }
  return Grid<Cartesian<Dim>>::uniform({}, lo, hi, cells);
}

/// Guo Run 4-like set-up: water head on top (20 mm above the sand), a lateral orifice (a square
/// defect patch, phi = elevation) on the x = 0 wall near the bottom, other walls impermeable.
template <int Dim>
void orifice_bcs(Flow<Cartesian<Dim>>& flow, double size) {
  flow.boundary().add_head("water", {Dim - 1, true}, size + 0.02);
  flow.boundary().add_defect("orifice", {0, false}, [size](const Vec<Dim>& x) {
    bool in = std::abs(x[Dim - 1] - 0.2 * size) < 0.1 * size;
    if constexpr (Dim == 3) in = in && std::abs(x[1] - 0.5 * size) < 0.1 * size;
    return in;
  });
}

template <int Dim>
StencilSystem<Dim>& sys_scratch() {
  static StencilSystem<Dim> s;
  return s;
}

template <int Dim>
void BM_ExplicitB1(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Flow<Cartesian<Dim>> flow(box<Dim>(n, 0.1));
  random_porous_medium(flow);
  orifice_bcs(flow, 0.1);
  flow.set_head(0.12);
  const double dt = 0.9 * flow.explicit_step_limit();
  // per call: amortises the per-call set-up (E15 limit, B.1 rows of the boundary cells: about 15
  // steps' worth at 100^3); a coupling interval at the E15 step is ~4e8 steps
  const long steps = 400;
  double cpu = 0.0;
  for (auto _ : state) {
    const double t0 = cpu_now();
    flow.step_explicit(dt, steps);
    cpu += cpu_now() - t0;
    benchmark::DoNotOptimize(flow.head().data());
  }
  const double N = static_cast<double>(flow.size());
  // bytes per cell update of a one-step sweep (each array streamed once; stencil neighbours come
  // from cache): read phi, the factor dt/(n beta_f gamma) and Dim conductivities, write phi_new
  // (no source here). advance_explicit sweeps two steps at a time, so the memory traffic per
  // update is about half of this and bandwidth_fraction is an effective figure.
  const double bytes_per_cell = 8.0 * (3 + Dim);
  const double updates = N * steps * static_cast<double>(state.iterations());
  state.counters["cell_updates_per_s"] = updates / cpu;  // per CPU second of this thread
  state.counters["cell_updates_per_wall_s"] = benchmark::Counter(updates, benchmark::Counter::kIsRate);
  state.counters["bytes_per_cell"] = bytes_per_cell;
  // the triad over the same working set, measured now (same run, same machine state)
  const double triad = triad_bandwidth(static_cast<std::size_t>(bytes_per_cell * N));
  state.counters["triad_bytes_per_s"] = triad;
  state.counters["stencil_bytes_per_s"] = updates * bytes_per_cell / cpu;
  // bandwidth_fraction = stencil bytes per s / triad bytes per s (both best-case, one core)
  state.counters["bandwidth_fraction"] = updates * bytes_per_cell / cpu / triad;
}
BENCHMARK_TEMPLATE(BM_ExplicitB1, 2)->Name("BM_ExplicitB1<Cartesian<2>>")->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_ExplicitB1, 3)->Name("BM_ExplicitB1<Cartesian<3>>")->Arg(100)->Arg(160)->Unit(benchmark::kMillisecond)->UseRealTime();

template <int Dim>
void BM_Steady(benchmark::State& state, int n, LinearSolver solver) {
  Flow<Cartesian<Dim>> flow(box<Dim>(n, 0.1));
  random_porous_medium(flow);
  orifice_bcs(flow, 0.1);
  SolverOptions o;
  o.solver = solver;
  o.tolerance = 1e-8;
  o.max_iterations = 20000;
  SolveReport rep;
  double solve_s = 0.0, total_s = 0.0, wall_s = 0.0;
  for (auto _ : state) {
    flow.set_head(0.0);  // cold start
    const double w0 = now(), t0 = cpu_now();
    assemble(flow.grid(), flow.fields(), flow.boundary(), sys_scratch<Dim>());
    const double t1 = cpu_now();
    rep = solve_linear(sys_scratch<Dim>(), flow.fields().head, o);
    const double t2 = cpu_now();
    wall_s += now() - w0;
    total_s += t2 - t0;
    solve_s += t2 - t1;
  }
  const double N = static_cast<double>(flow.size()), it = static_cast<double>(state.iterations());
  // CPU time of the solving thread (one core); the wall time is reported too
  state.counters["us_per_unknown"] = 1e6 * solve_s / it / N;
  state.counters["us_per_unknown_with_assembly"] = 1e6 * total_s / it / N;
  state.counters["us_per_unknown_wall"] = 1e6 * wall_s / it / N;
  state.counters["iterations"] = rep.iterations;
  state.counters["relative_residual"] = rep.relative_residual;
  state.counters["unknowns"] = N;
}
// names: BM_Steady<Cartesian<D>>/<n>/<solver>
void register_steady() {
  for (auto s : {LinearSolver::multigrid_cg, LinearSolver::multigrid, LinearSolver::cg_ichol}) {
    const std::string solver = to_string(s);
    benchmark::RegisterBenchmark(("BM_Steady<Cartesian<2>>/512/" + solver).c_str(),
                                 [s](benchmark::State& st) { BM_Steady<2>(st, 512, s); })
        ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(s == LinearSolver::cg_ichol ? 1 : 3);
    for (int n : {64, 128})
      benchmark::RegisterBenchmark(("BM_Steady<Cartesian<3>>/" + std::to_string(n) + "/" + solver).c_str(),
                                   [s, n](benchmark::State& st) { BM_Steady<3>(st, n, s); })
          ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(s == LinearSolver::cg_ichol || n == 128 ? 1 : 3);
  }
}

void BM_ExplicitVsSteady(benchmark::State& state) {
  // Guo Run 4 scale: k0 = 0.025 m/s, n = 0.4, cells of 1.7 mm (Eq. B.2's step is then the
  // thesis's 1e-10 s; the corrected E15 step in 3D is a third of it)
  const int n = static_cast<int>(state.range(0));
  const double h = 1.7e-3, size = n * h, interval = 0.01;
  Flow<Cartesian<3>> ex(box<3>(n, size));
  random_porous_medium(ex);
  orifice_bcs(ex, size);
  Flow<Cartesian<3>> st = ex;
  ex.set_head(size + 0.02);
  const double dt = ex.explicit_step_limit();
  double step_s = 0.0, steady_s = 0.0, max_diff = 0.0;
  long steps_to_steady = 0;
  for (auto _ : state) {
    // time per explicit step (a measured batch)
    const long batch = 200;
    double t0 = cpu_now();
    ex.step_explicit(0.999 * dt, batch);
    step_s = (cpu_now() - t0) / batch;
    // a measured run to steady state: until the largest change per batch < 1e-12 m
    std::vector<double> prev = ex.head();
    steps_to_steady = batch;
    for (int b = 0; b < 2000; ++b) {
      ex.step_explicit(0.999 * dt, batch);
      steps_to_steady += batch;
      double change = 0;
      for (std::size_t c = 0; c < ex.size(); ++c) change = std::max(change, std::abs(ex.head()[c] - prev[c]));
      prev = ex.head();
      if (change < 1e-12) break;
    }
    // the steady solve of the same problem (conservative FV), cold start
    st.set_head(0.0);
    SolverOptions o;
    o.tolerance = 1e-10;
    t0 = cpu_now();
    st.solve_steady(o);
    steady_s = cpu_now() - t0;
    max_diff = 0;
    for (std::size_t c = 0; c < ex.size(); ++c) max_diff = std::max(max_diff, std::abs(ex.head()[c] - st.head()[c]));
  }
  // times are CPU seconds of this thread (one core)
  state.counters["explicit_step_s"] = step_s;
  state.counters["e15_step_s"] = dt;
  state.counters["steps_per_interval"] = interval / dt;
  state.counters["interval_cost_s_projected"] = step_s * interval / dt;
  state.counters["thesis_steps_per_interval"] = interval / 1e-10;
  state.counters["thesis_interval_cost_s_projected"] = step_s * interval / 1e-10;
  state.counters["steady_solve_s"] = steady_s;
  state.counters["explicit_over_steady"] = step_s * interval / dt / steady_s;
  state.counters["steps_to_steady"] = static_cast<double>(steps_to_steady);
  state.counters["time_to_steady_s"] = static_cast<double>(steps_to_steady) * 0.999 * dt;
  state.counters["max_head_difference_m"] = max_diff;
}
BENCHMARK(BM_ExplicitVsSteady)->Name("BM_ExplicitVsSteady<Cartesian<3>>")->Arg(32)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  register_steady();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
