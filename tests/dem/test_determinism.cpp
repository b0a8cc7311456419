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
System<Dim> agitated_bed(int threads, bool periodic_vertical, bool track_energy) {
  SystemSettings s;
  s.threads = threads;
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

}  // namespace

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
