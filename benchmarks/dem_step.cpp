// bench_dem: one DEM step (contacts + integration, gravity) on settled packings, the same in a
// 90 deg rotationally periodic wedge (BM_StepWedge: the serial loop over the pairs across its
// sides), and the neighbour rebuild. Args: N, OpenMP threads. Counters: particle_steps_per_s (wall clock),
// particle_steps_per_cpu_s (per CPU second of the whole process, all threads: on a loaded
// machine the wall figure measures the load, this one the code), bytes_per_grain (grain +
// neighbour + contact storage / N), contact_change (the contact count's relative change over the
// timed steps), imbalance and waiting (the step's per-thread timing, dem/step_timing.hpp: the
// busiest thread's work over the mean's, minus 1, and the share of the threads' time in the
// contact region spent waiting). The label names the contact kernel's instruction set (kernel_isa.hpp;
// SINKHOLE_KERNEL_ISA picks one).
#include <benchmark/benchmark.h>

#include <ctime>
#include <string>

#include "dem_packing.hpp"

using namespace sinkhole;

namespace {
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

template <int Dim, bool Wedge = false, bool Balance = true>
static void BM_Step(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  auto sys = bench::settled_packing<Dim>(n, threads, Wedge);
  auto settings = sys.settings();
  settings.time_phases = true;  // a dozen clock reads a thread and step (step_timing.hpp)
  settings.balance_threads = Balance;
  sys.set_settings(settings);
  dem::Gravity<Dim> g;
  sys.step(g);  // the rebuild set_settings asks for, outside the timed loop
  sys.reset_step_timing();
  const std::size_t builds0 = sys.neighbor_list().build_count();
  const auto contacts0 = static_cast<double>(sys.contact_count());
  const double cpu0 = process_cpu_seconds();
  for (auto _ : state) {
    sys.step(g);
  }
  const double cpu = process_cpu_seconds() - cpu0;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["particle_steps_per_cpu_s"] =
      static_cast<double>(n) * static_cast<double>(state.iterations()) / cpu;
  state.counters["bytes_per_grain"] = sys.bytes_per_grain();
  state.SetLabel(std::string("kernel ") + dem::kernel_isa_name(sys.kernel_isa()));
  state.counters["contacts_per_grain"] = static_cast<double>(sys.contact_count()) / static_cast<double>(n);
  // relative change of the contact count over the timed steps: ~0 for a settled state
  state.counters["contact_change"] = static_cast<double>(sys.contact_count()) / contacts0 - 1.0;
  state.counters["pairs_per_grain"] =
      static_cast<double>(sys.neighbor_list().pair_count()) / static_cast<double>(n);
  const dem::StepTiming& timing = sys.step_timing();
  state.counters["imbalance"] = timing.imbalance();  // the busiest thread's work / the mean's - 1
  state.counters["waiting"] = timing.wait_share();   // the threads' share of the region spent waiting
  state.counters["rebuilds"] = static_cast<double>(sys.neighbor_list().build_count() - builds0);
  if constexpr (Wedge)
    state.counters["wedge_pairs_per_grain"] =
        static_cast<double>(sys.neighbor_list().cross_i.size()) / static_cast<double>(n);
}
template <int Dim>
static void BM_StepWedge(benchmark::State& state) {
  BM_Step<Dim, true>(state);
}

// The threads' shares fixed and equal (SystemSettings::balance_threads off): what the balancing
// of thread_balance.hpp gains, or costs, against it.
template <int Dim>
static void BM_StepFixedShares(benchmark::State& state) {
  BM_Step<Dim, false, false>(state);
}

template <int Dim>
static void BM_Rebuild(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  auto sys = bench::settled_packing<Dim>(n, threads);
  const double cpu0 = process_cpu_seconds();
  for (auto _ : state) {
    sys.rebuild();
  }
  const double cpu = process_cpu_seconds() - cpu0;
  state.counters["grains_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["grains_per_cpu_s"] = static_cast<double>(n) * static_cast<double>(state.iterations()) / cpu;
}

#define SINKHOLE_DEM_ARGS ->Args({1000, 1})->Args({1000, 2})->Args({10000, 1})->Args({10000, 2}) \
    ->Args({100000, 1})->Args({100000, 2})->UseRealTime()->Unit(benchmark::kMicrosecond)

BENCHMARK_TEMPLATE(BM_Step, 2) SINKHOLE_DEM_ARGS;
BENCHMARK_TEMPLATE(BM_Step, 3) SINKHOLE_DEM_ARGS;
BENCHMARK_TEMPLATE(BM_StepFixedShares, 3)->Args({10000, 2})->Args({100000, 2})->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_StepWedge, 3)->Args({10000, 1})->Args({10000, 2})->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_Rebuild, 2) SINKHOLE_DEM_ARGS;
BENCHMARK_TEMPLATE(BM_Rebuild, 3) SINKHOLE_DEM_ARGS;
