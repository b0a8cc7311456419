// bench_dem: one DEM step (contacts + integration, gravity) on settled packings, and the
// neighbour rebuild. Args: N, OpenMP threads. Counters: particle_steps_per_s (wall clock),
// bytes_per_grain (grain + neighbour + contact storage / N).
#include <benchmark/benchmark.h>

#include "dem_packing.hpp"

using namespace sinkhole;

template <int Dim>
static void BM_Step(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  auto sys = bench::settled_packing<Dim>(n, threads);
  dem::Gravity<Dim> g;
  const std::size_t builds0 = sys.neighbor_list().build_count();
  for (auto _ : state) {
    sys.step(g);
  }
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["bytes_per_grain"] = sys.bytes_per_grain();
  state.counters["contacts_per_grain"] = static_cast<double>(sys.contact_count()) / static_cast<double>(n);
  state.counters["pairs_per_grain"] =
      static_cast<double>(sys.neighbor_list().pair_count()) / static_cast<double>(n);
  state.counters["rebuilds"] = static_cast<double>(sys.neighbor_list().build_count() - builds0);
}

template <int Dim>
static void BM_Rebuild(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  auto sys = bench::settled_packing<Dim>(n, threads, 50);
  for (auto _ : state) {
    sys.rebuild();
  }
  state.counters["grains_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}

#define SINKHOLE_DEM_ARGS ->Args({1000, 1})->Args({1000, 2})->Args({10000, 1})->Args({10000, 2}) \
    ->Args({100000, 1})->Args({100000, 2})->UseRealTime()->Unit(benchmark::kMicrosecond)

BENCHMARK_TEMPLATE(BM_Step, 2) SINKHOLE_DEM_ARGS;
BENCHMARK_TEMPLATE(BM_Step, 3) SINKHOLE_DEM_ARGS;
BENCHMARK_TEMPLATE(BM_Rebuild, 2) SINKHOLE_DEM_ARGS;
BENCHMARK_TEMPLATE(BM_Rebuild, 3) SINKHOLE_DEM_ARGS;
