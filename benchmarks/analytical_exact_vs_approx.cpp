// Time per call of analytical models 6–9 and 11 and of their exact-versus-approximate pairs
// (the first rows of docs/accuracy-cost.md): Lambert W0 vs Taylor t0 (Eq. 7.8 vs 7.11),
// Eq. 6.24 quadrature vs 6.25, Nedderman–Tüzün series vs tolerance, Ch. 8 closed form vs
// Gauss–Legendre point count, and the drag closures (the coupling's hot loop).
// Run: build/<dir>/benchmarks/bench_analytical --benchmark_filter='Partb' --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include <sinkhole/analytical/drag.hpp>
#include <sinkhole/analytical/free_fall_arch.hpp>
#include <sinkhole/analytical/jet_onset.hpp>
#include <sinkhole/analytical/kinematic_velocity.hpp>
#include <sinkhole/analytical/lambert_w.hpp>
#include <sinkhole/analytical/stokes_discharge.hpp>

namespace {
namespace a = sinkhole::analytical;
namespace u = sinkhole::units;

// ---- Lambert W0 and the Stokes fall time (Ch. 7) ---------------------------------------
void BM_Partb_LambertW0(benchmark::State& state) {
  std::vector<double> xs;
  for (double x = -0.3678; x < 1e6; x = x < 1 ? x + 0.05 : x * 3) xs.push_back(x);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(a::lambert_w0(xs[i]));
    i = (i + 1) % xs.size();
  }
}
BENCHMARK(BM_Partb_LambertW0);

// P = k_s s0 / v_f as 10^(arg/2): arg -8 -> 1e-4, 0 -> 1, 4 -> 100.
void BM_Partb_StokesT0Exact(benchmark::State& state) {
  double P = std::pow(10.0, state.range(0) / 2.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(P);
    benchmark::DoNotOptimize(a::stokes_fall_time_exact(P));
  }
}
BENCHMARK(BM_Partb_StokesT0Exact)->Arg(-8)->Arg(-2)->Arg(0)->Arg(4);

void BM_Partb_StokesT0Taylor(benchmark::State& state) {
  double P = std::pow(10.0, state.range(0) / 2.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(P);
    benchmark::DoNotOptimize(a::stokes_fall_time_taylor(P));
  }
}
BENCHMARK(BM_Partb_StokesT0Taylor)->Arg(-8)->Arg(-2)->Arg(0)->Arg(4);

void BM_Partb_StokesDischarge(benchmark::State& state) {
  a::StokesDischargeParams p;
  p.grain_diameter = u::length::from_value(0.97e-3);
  p.opening_width = u::length::from_value(3e-3);
  p.arch_height = u::length::from_value(1e-3);
  const auto vf = u::velocity::from_value(0.05);
  for (auto _ : state) benchmark::DoNotOptimize(a::stokes_discharge(p, vf));
}
BENCHMARK(BM_Partb_StokesDischarge);

// ---- Free-fall arch (Ch. 6), Table 6.1 first row ------------------------------------------
a::FreeFallArchParams arch_row1() {
  a::FreeFallArchParams p;
  p.grain_diameter = u::length::from_value(2.27e-3);
  p.opening_width = u::length::from_value(25e-3);
  p.porosity = 0.35;
  p.friction_angle = 25.3 * u::deg;
  return p;
}

void BM_Partb_FreeFallArch(benchmark::State& state) {
  const auto p = arch_row1();
  for (auto _ : state) benchmark::DoNotOptimize(a::free_fall_arch(p));
}
BENCHMARK(BM_Partb_FreeFallArch);

// Eq. 6.24 with relative tolerance 10^-arg.
void BM_Partb_ArchEq624(benchmark::State& state) {
  const auto r = a::free_fall_arch(arch_row1());
  const double tol = std::pow(10.0, -static_cast<double>(state.range(0)));
  std::size_t evals = 0;
  for (auto _ : state) {
    const auto q = a::arch_detail::discharge_integral(r.R.value(), r.D0.value(), r.theta.value(), 0.35, 9.81, tol);
    evals = q.evaluations;
    benchmark::DoNotOptimize(q.value);
  }
  state.counters["evaluations"] = static_cast<double>(evals);
}
BENCHMARK(BM_Partb_ArchEq624)->DenseRange(2, 12, 2);

void BM_Partb_ArchEq625(benchmark::State& state) {
  const auto r = a::free_fall_arch(arch_row1());
  double s0 = r.s0.value();
  for (auto _ : state) {
    benchmark::DoNotOptimize(s0);
    benchmark::DoNotOptimize(a::arch_detail::discharge_approx(s0, r.D0.value(), 0.35, 9.81));
  }
}
BENCHMARK(BM_Partb_ArchEq625);

// ---- Nedderman–Tüzün series (Sec. 4.3.4): args = (geometry, y/D, -log10 tol) -------------
void BM_Partb_KinematicVelocity(benchmark::State& state) {
  const auto g = state.range(0) == 0 ? a::BinGeometry::plane : a::BinGeometry::axisymmetric;
  const double D = 0.01, W = 0.1;
  const a::KinematicVelocityParams p{g, u::length::from_value(D), u::length::from_value(W),
                                     u::velocity::from_value(0.01),
                                     a::default_kinematic_constant(g, u::length::from_value(1.5e-3))};
  const auto x = u::length::from_value(0.004), y = u::length::from_value(state.range(1) * D);
  const double tol = std::pow(10.0, -static_cast<double>(state.range(2)));
  int terms = 0;
  for (auto _ : state) {
    const auto r = a::kinematic_velocity(p, x, y, tol);
    terms = r.terms;
    benchmark::DoNotOptimize(r.v);
  }
  state.counters["terms"] = terms;
}
BENCHMARK(BM_Partb_KinematicVelocity)->ArgsProduct({{0, 1}, {1, 10}, {3, 6, 9, 12}});

// ---- Jet onset (Ch. 8), Table 8.1 base case ---------------------------------------------
a::JetOnsetParams jet_base() {
  a::JetOnsetParams p;
  p.grain_diameter = u::length::from_value(0.9e-3);
  p.inlet_width = u::length::from_value(0.62e-3);
  p.bed_height = u::length::from_value(0.3);
  p.friction_angle = 35.0 * u::deg;
  return p;
}

void BM_Partb_JetClosedForm(benchmark::State& state) {
  const auto m = a::jet_detail::make_model(jet_base());
  double lambda = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lambda);
    benchmark::DoNotOptimize(m.velocity_closed(lambda));
  }
}
BENCHMARK(BM_Partb_JetClosedForm);

void BM_Partb_JetQuadrature(benchmark::State& state) {
  const auto m = a::jet_detail::make_model(jet_base());
  const auto rule = a::quadrature::gauss_legendre_rule(static_cast<int>(state.range(0)));
  double lambda = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lambda);
    benchmark::DoNotOptimize(m.velocity_quadrature(lambda, rule));
  }
}
BENCHMARK(BM_Partb_JetQuadrature)->RangeMultiplier(4)->Range(4, 1024);

void BM_Partb_JetOnset(benchmark::State& state) {
  const auto p = jet_base();
  for (auto _ : state) benchmark::DoNotOptimize(a::jet_onset(p));
}
BENCHMARK(BM_Partb_JetOnset);

// ---- Drag closures: one call per grain in the coupling's loop -----------------------------
template <a::drag::Closure C>
void BM_Partb_Drag(benchmark::State& state) {
  std::vector<double> speed(1024), porosity(1024);
  for (int i = 0; i < 1024; ++i) {
    speed[static_cast<std::size_t>(i)] = 1e-4 * (1 + i % 97);
    porosity[static_cast<std::size_t>(i)] = 0.35 + 0.5 * (i % 89) / 89.0;
  }
  double sum = 0.0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < speed.size(); ++i)
      sum += a::drag::coefficient<C>(1.5e-3, porosity[i], speed[i], 1000.0, 1e-3);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(speed.size()));
}
BENCHMARK_TEMPLATE(BM_Partb_Drag, a::drag::Closure::stokes);
BENCHMARK_TEMPLATE(BM_Partb_Drag, a::drag::Closure::white);
BENCHMARK_TEMPLATE(BM_Partb_Drag, a::drag::Closure::ergun_wen_yu);
BENCHMARK_TEMPLATE(BM_Partb_Drag, a::drag::Closure::gidaspow);
BENCHMARK_TEMPLATE(BM_Partb_Drag, a::drag::Closure::di_felice);

}  // namespace
