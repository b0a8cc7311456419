// bench_scene: the dry silo (a closed 2D silo of about 1,000 disks, and a 3D one of about 2,000
// spheres, Table 5.1 contacts) stepped as a Scene with the effects Gravity and Walls, and as the
// bare dem::System with dem::Gravity on an identical packing (same scene file, same seed). The
// issue's goal: the scene within 3% of the bare DEM step. Counter: particle_steps_per_s.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include <sinkhole/scene.hpp>

using namespace sinkhole;

namespace {

std::string silo_text(int dim) {
  std::string t = "name = \"bench-silo\"\ndimension = " + std::to_string(dim) + "\neffects = [\"gravity\", \"walls\"]\n";
  if (dim == 2)
    t += "[box]\nwidth = \"60 mm\"\nheight = \"80 mm\"\n[bed]\nheight = \"40 mm\"\ndiameter = \"1.5 mm\"\nspread = 0.1\nporosity = 0.2\n";
  else
    t += "[box]\nwidth = \"20 mm\"\ndepth = \"20 mm\"\nheight = \"40 mm\"\n[bed]\nheight = \"20 mm\"\ndiameter = \"1.5 mm\"\nspread = 0.1\n";
  t += "[run]\nduration = \"1 s\"\n";
  return t;
}

template <int Dim>
std::unique_ptr<scene::Scene<Dim, Cartesian<Dim>, scene::Gravity, scene::Walls>> silo() {
  const auto cfg = scene::parse_config(silo_text(Dim), "bench-silo.toml", scene::scene_schema());
  auto s = std::make_unique<scene::Scene<Dim, Cartesian<Dim>, scene::Gravity, scene::Walls>>(cfg);
  s->advance(2000 * s->system().time_step());  // past the first rebuilds
  return s;
}

template <int Dim>
void BM_SceneStep(benchmark::State& state) {
  auto s = silo<Dim>();
  for (auto _ : state) s->step();
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(s->system().size()), benchmark::Counter::kIsIterationInvariantRate);
}

template <int Dim>
void BM_BareDemStep(benchmark::State& state) {
  auto s = silo<Dim>();
  auto& sys = s->system();
  dem::Gravity<Dim> g;
  for (auto _ : state) sys.step(g);
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(sys.size()), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_SceneStep<2>)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_BareDemStep<2>)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_SceneStep<3>)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_BareDemStep<3>)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
