// 1 and 2 OpenMP threads give bit-identical trajectories (coloured slabs, fixed-order sums);
// also 3 and 4 threads, more than the cores here: a slab waits for the lower-colour slabs of
// other threads that share its grains, including across a periodic vertical side.
#include <doctest/doctest.h>

#include <cstring>
#include <random>

#include "sinkhole/dem.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;

namespace {

template <int Dim>
System<Dim> agitated_bed(int threads, bool periodic_vertical, bool track_energy, double skin = 0.15e-3,
                         bool one_region_step = true, bool time_phases = false) {
  SystemSettings s;
  s.time_phases = time_phases;
  s.threads = threads;
  s.skin = skin;
  s.one_region_step = one_region_step;
  s.track_energy = track_energy;  // without: the batched contact loop of an AVX-512 build
  const double r = 0.75e-3;
  const int side = Dim == 2 ? 40 : 12;
  const double spacing = 2.05 * r;
  Vec<Dim> lo = Vec<Dim>::Zero(), hi = Vec<Dim>::Constant(side * spacing);
  std::array<bool, Dim> per{};
  per.fill(true);
  per[Dim - 1] = periodic_vertical;
  auto law = peers_law<Dim>();
  System<Dim> sys(law, law, Domain<Dim>::box(lo, hi, per), s);
  if (!periodic_vertical) sys.add_wall(Wall<Dim>::plane(Vec<Dim>::Zero(), Vec<Dim>::Unit(Dim - 1)));
  std::mt19937_64 rng(1234);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int layers = Dim == 2 ? 30 : 12;
  std::array<int, Dim> c{};
  for (int l = 0; l < layers; ++l) {
    c.fill(0);
    for (;;) {
      Vec<Dim> x, v;
      for (int a = 0; a < Dim - 1; ++a) x[a] = (c[a] + 0.5) * spacing + 0.02 * r * u(rng);
      x[Dim - 1] = (l + 0.5) * spacing + 0.02 * r * u(rng);
      for (int a = 0; a < Dim; ++a) v[a] = 0.3 * u(rng);
      sys.add_grain(x, r * (1.0 + 0.1 * u(rng)), 2650.0, v);
      int a = 0;
      while (a < Dim - 1 && ++c[a] >= side) { c[a] = 0; ++a; }
      if (a == Dim - 1) break;
    }
  }
  sys.set_time_step(sys.auto_time_step());
  return sys;
}

template <class V>
bool bit_equal(const std::vector<V>& a, const std::vector<V>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(V)) == 0;
}

template <int Dim>
void check_one_vs_two_threads(bool periodic_vertical, bool track_energy = true, int threads = 2) {
  auto s1 = agitated_bed<Dim>(1, periodic_vertical, track_energy);
  auto s2 = agitated_bed<Dim>(threads, periodic_vertical, track_energy);
  REQUIRE(s1.size() > 1000);  // above the serial threshold: the parallel path runs
  Gravity<Dim> g;
  for (int k = 0; k < 150; ++k) {
    if (k % 40 == 39) {  // re-sort the grains now and then
      s1.request_rebuild();
      s2.request_rebuild();
    }
    s1.step(g);
    s2.step(g);
  }
  CHECK(s1.neighbor_list().build_count() > 1);  // rebuilds (re-sorting) happened
  CHECK(s1.contact_count() > 100);
  CHECK(bit_equal(s1.particles().id, s2.particles().id));
  CHECK(bit_equal(s1.particles().position, s2.particles().position));
  CHECK(bit_equal(s1.particles().velocity, s2.particles().velocity));
  CHECK(bit_equal(s1.particles().spin, s2.particles().spin));
  CHECK(bit_equal(s1.particles().force, s2.particles().force));
  if (!track_energy) return;
  const Energy e1 = s1.energy(), e2 = s2.energy();
  CHECK(e1.dissipated_friction == e2.dissipated_friction);
  CHECK(e1.dissipated_local == e2.dissipated_local);
  CHECK(e1.elastic_tangential == e2.elastic_tangential);
}

// An effect with a pre_force hook that does nothing and says whether it has work: with work,
// System runs the drift in a parallel region of its own, then the contacts and the kick in one;
// without, all three in one (System::forces_and_kick).
struct IdleHook {
  bool work = true;
  int calls = 0;
  template <class S>
  void pre_force(S&) { ++calls; }
  bool needs_pre_force() const { return work; }
};

template <int Dim>
void check_one_region_step_matches_separate_phases() {
  const double skin = 5e-5;  // small: the drift asks for rebuilds inside the one-region step
  auto separate = agitated_bed<Dim>(2, false, false, skin, false);  // four regions per step
  auto drift_apart = agitated_bed<Dim>(2, false, false, skin);
  auto one_region = agitated_bed<Dim>(2, false, false, skin);
  Gravity<Dim> g;
  IdleHook busy, idle, idle2;
  idle.work = idle2.work = false;
  const int steps = 150;
  for (int k = 0; k < steps; ++k) {
    separate.step(g, idle2);
    drift_apart.step(g, busy);
    one_region.step(g, idle);
  }
  CHECK(busy.calls == steps + 1);  // and once for the start state's forces
  CHECK(idle.calls < steps / 2);   // the start state, and where the drift asked for a rebuild
  CHECK(one_region.neighbor_list().build_count() > 5);
  for (const auto* s : {&drift_apart, &one_region}) {
    CHECK(bit_equal(separate.particles().id, s->particles().id));
    CHECK(bit_equal(separate.particles().position, s->particles().position));
    CHECK(bit_equal(separate.particles().velocity, s->particles().velocity));
    CHECK(bit_equal(separate.particles().spin, s->particles().spin));
    CHECK(bit_equal(separate.particles().force, s->particles().force));
  }
}

// Timing the phases (dem/step_timing.hpp) reads clocks only: the same bits; and its books add
// up -- each thread's phases sum to the contact regions' wall time, the regions and the
// rebuilds fit inside the steps, and a thread works in every step.
template <int Dim>
void check_phase_timing(int threads) {
  auto plain = agitated_bed<Dim>(threads, false, false);
  auto timed = agitated_bed<Dim>(threads, false, false, 0.15e-3, true, true);
  Gravity<Dim> g;
  const int steps = 120;
  for (int k = 0; k < steps; ++k) {
    if (k % 40 == 39) {
      plain.request_rebuild();
      timed.request_rebuild();
    }
    plain.step(g);
    timed.step(g);
  }
  CHECK(bit_equal(plain.particles().position, timed.particles().position));
  CHECK(bit_equal(plain.particles().velocity, timed.particles().velocity));
  CHECK(plain.step_timing().steps == 0);  // off by default: nothing booked
  CHECK(plain.step_timing().threads.empty());
  const StepTiming& t = timed.step_timing();
  CHECK(t.steps == static_cast<std::size_t>(steps));
  REQUIRE(t.threads.size() == static_cast<std::size_t>(threads));
  CHECK(t.region_seconds > 0.0);
  CHECK(t.neighbour_seconds > 0.0);  // the requested rebuilds
  CHECK(t.region_seconds + t.neighbour_seconds <= t.step_seconds);
  for (const auto& th : t.threads) {
    double sum = 0.0;
    for (const double s : th.seconds) {
      CHECK(s >= 0.0);
      sum += s;
    }
    CHECK(sum == doctest::Approx(t.region_seconds).epsilon(1e-9));
    CHECK(th.seconds[phase_pairs] > 0.0);
    CHECK(th.seconds[phase_drift] > 0.0);  // the one-region step drifts inside the region
  }
  CHECK(t.imbalance() >= 0.0);
  CHECK(t.wait_share() >= 0.0);
  CHECK(t.wait_share() < 1.0);
  if (threads == 1) {
    CHECK(t.imbalance() == 0.0);
    CHECK(t.threads[0].seconds[phase_colour_wait] < 0.1 * t.threads[0].seconds[phase_pairs]);  // no one to wait for
  }
  const std::string table = t.table();
  for (const char* name : step_phase_names) CHECK(table.find(name) != std::string::npos);
  timed.reset_step_timing();
  CHECK(timed.step_timing().steps == 0);
}

}  // namespace

TEST_CASE("phase_timing_leaves_the_bits_alone_and_its_books_add_up") {
  check_phase_timing<3>(2);
  check_phase_timing<3>(1);
  check_phase_timing<2>(2);
}
TEST_CASE("a_step_in_one_parallel_region_gives_the_bits_of_the_separate_phases") {
  check_one_region_step_matches_separate_phases<3>();
  check_one_region_step_matches_separate_phases<2>();
}
TEST_CASE("one_and_two_threads_give_bit_identical_trajectories_3d") { check_one_vs_two_threads<3>(false); }
TEST_CASE("one_and_two_threads_give_bit_identical_trajectories_2d") { check_one_vs_two_threads<2>(false); }
TEST_CASE("one_and_two_threads_bit_identical_with_periodic_vertical_side") { check_one_vs_two_threads<3>(true); }
TEST_CASE("one_and_two_threads_bit_identical_without_energy_tracking") {
  check_one_vs_two_threads<3>(false, false);
  check_one_vs_two_threads<2>(false, false);
}
TEST_CASE("one_and_three_or_four_threads_bit_identical_while_slabs_wait_across_threads") {
  check_one_vs_two_threads<3>(true, false, 3);
  check_one_vs_two_threads<3>(false, true, 4);
  check_one_vs_two_threads<2>(false, false, 3);
}
