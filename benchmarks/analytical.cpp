// Time per call of the analytical models 1-5 and 10 (Kozeny–Carman, Guo 2013b inflow, q_s/q_w,
// Beverloo, erosion-void timelines, dimensionless checks). Inputs are the thesis's base cases.
#include <benchmark/benchmark.h>

#include <sinkhole/analytical/beverloo.hpp>
#include <sinkhole/analytical/dimensionless.hpp>
#include <sinkhole/analytical/erosion_ratio.hpp>
#include <sinkhole/analytical/erosion_void.hpp>
#include <sinkhole/analytical/inflow.hpp>
#include <sinkhole/analytical/permeability.hpp>

namespace {
namespace a = sinkhole::analytical;
namespace u = sinkhole::units;

u::length mm(double v) { return u::length::from_value(v * 1e-3); }
const auto k_medium = u::hydraulic_conductivity::from_value(9.1e-3);
const auto repose = u::angle::from_value(36.0 * 3.14159265358979323846 / 180.0);

void BM_kozeny_carman(benchmark::State& state) {
  auto d = mm(0.96);
  double n = 0.4;
  for (auto _ : state) {
    benchmark::DoNotOptimize(d);
    benchmark::DoNotOptimize(n);
    benchmark::DoNotOptimize(a::kozeny_carman(d, n));
  }
}
BENCHMARK(BM_kozeny_carman);

void BM_permeability_at_porosity(benchmark::State& state) {
  double n = 0.45;
  for (auto _ : state) {
    benchmark::DoNotOptimize(n);
    benchmark::DoNotOptimize(a::permeability_at_porosity(k_medium, 0.4, n));
  }
}
BENCHMARK(BM_permeability_at_porosity);

void BM_inflow_2d_exact(benchmark::State& state) {
  a::SlotInflow2D in{k_medium, mm(25.0), mm(3.0), mm(250.0), mm(400.0)};
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);
    benchmark::DoNotOptimize(a::inflow_2d_exact(in));
  }
}
BENCHMARK(BM_inflow_2d_exact);

void BM_inflow_2d_small_opening(benchmark::State& state) {
  a::SlotInflow2D in{k_medium, mm(25.0), mm(3.0), mm(250.0), mm(400.0)};
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);
    benchmark::DoNotOptimize(a::inflow_2d_small_opening(in));
  }
}
BENCHMARK(BM_inflow_2d_small_opening);

void BM_inflow_3d(benchmark::State& state) {
  a::OrificeInflow3D in{k_medium, mm(25.0), mm(9.0), mm(150.0), mm(100.0)};
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);
    benchmark::DoNotOptimize(a::inflow_3d(in));
  }
}
BENCHMARK(BM_inflow_3d);

void BM_opening_water_velocity(benchmark::State& state) {
  auto cover = mm(200.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(cover);
    benchmark::DoNotOptimize(a::opening_water_velocity(k_medium, 0.4, mm(9.0), cover, mm(250.0)));
  }
}
BENCHMARK(BM_opening_water_velocity);

void BM_erosion_ratio(benchmark::State& state) {
  auto D = mm(9.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(D);
    benchmark::DoNotOptimize(a::erosion_ratio(D, mm(0.96)));
  }
}
BENCHMARK(BM_erosion_ratio);

void BM_beverloo_orifice(benchmark::State& state) {
  auto W0 = mm(10.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(W0);
    benchmark::DoNotOptimize(a::beverloo_orifice(W0, mm(1.5), u::density::from_value(2650.0), 0.4, {0.264, 2.5}));
  }
}
BENCHMARK(BM_beverloo_orifice);

void BM_beverloo_slot(benchmark::State& state) {
  auto W0 = mm(9.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(W0);
    benchmark::DoNotOptimize(a::beverloo_slot(W0, mm(0.96), u::density::from_value(2600.0), 0.4));
  }
}
BENCHMARK(BM_beverloo_slot);

// Whole timelines (about 250-470 explicit steps with the automatic step).
void BM_erosion_timeline_2d(benchmark::State& state) {
  const a::SlotErosionInput in{mm(0.96), mm(3.0), mm(25.0), mm(250.0), mm(400.0), 0.4, repose, mm(500.0), k_medium};
  for (auto _ : state) {
    auto tl = a::erosion_timeline_2d(in);
    benchmark::DoNotOptimize(tl.t_reach);
  }
}
BENCHMARK(BM_erosion_timeline_2d)->Unit(benchmark::kMicrosecond);

void BM_erosion_timeline_3d(benchmark::State& state) {
  const a::OrificeErosionInput in{mm(0.96), mm(9.0), mm(25.0), mm(150.0), mm(100.0), 0.4, repose,
                                  mm(500.0), mm(300.0), a::kozeny_carman(mm(0.96), 0.4)};
  for (auto _ : state) {
    auto tl = a::erosion_timeline_3d(in);
    benchmark::DoNotOptimize(tl.t_reach);
  }
}
BENCHMARK(BM_erosion_timeline_3d)->Unit(benchmark::kMicrosecond);

void BM_pore_reynolds_number(benchmark::State& state) {
  auto v = u::velocity::from_value(0.006);
  for (auto _ : state) {
    benchmark::DoNotOptimize(v);
    benchmark::DoNotOptimize(a::pore_reynolds_number(v, mm(1.5), 0.4));
  }
}
BENCHMARK(BM_pore_reynolds_number);

void BM_darcy_stable_step_3d(benchmark::State& state) {
  const std::array<u::length, 3> h{mm(1.5), mm(1.5), mm(1.5)};
  for (auto _ : state) {
    benchmark::DoNotOptimize(h);
    benchmark::DoNotOptimize(a::darcy_stable_step<3>(0.4, k_medium, h));
  }
}
BENCHMARK(BM_darcy_stable_step_3d);
}  // namespace
