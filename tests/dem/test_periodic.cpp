// Periodic boundaries in any direction (and any combination), down to boxes only two
// neighbour cutoffs long: the pair list equals the brute-force minimum-image search, grains
// wrap, and two grains touching across a periodic side repel each other.
#include <doctest/doctest.h>

#include <random>
#include <string>

#include "sinkhole/dem.hpp"
#include "helpers.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;
using namespace dem_test;

namespace {

template <int Dim>
Domain<Dim> periodic_box(double length, unsigned mask) {
  std::array<bool, Dim> per{};
  for (int a = 0; a < Dim; ++a) per[a] = (mask >> a) & 1u;
  return Domain<Dim>::box(Vec<Dim>::Zero(), Vec<Dim>::Constant(length), per);
}

template <int Dim>
void check_pairs(double length, unsigned mask, std::size_t n) {
  SystemSettings s;
  s.threads = 1;
  const Domain<Dim> dom = periodic_box<Dim>(length, mask);
  System<Dim> sys(table_5_1_law<Dim>(), table_5_1_law<Dim>(), dom, s);
  std::mt19937_64 rng(11 + mask + Dim);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t k = 0; k < n; ++k) {
    Vec<Dim> x;
    for (int a = 0; a < Dim; ++a) x[a] = length * u(rng);
    sys.add_grain(x, r * (0.6 + 0.4 * u(rng)), 2650.0);
  }
  sys.rebuild();
  const auto listed = sys.neighbor_list().id_pairs(sys.particles());
  const auto brute = brute_force_pairs(sys.particles(), dom, sys.settings().skin);
  INFO("Dim=", Dim, " periodic mask ", mask, " box ", length, " m, ", n, " grains");
  CHECK(listed.size() == brute.size());
  CHECK(listed == brute);
  CHECK(!brute.empty());
}

// Two grains overlapping by 1e-3 r across the periodic side of axis `axis`: they repel along it.
template <int Dim>
void check_contact_across(int axis) {
  const double length = 0.01;
  SystemSettings s;
  s.threads = 1;
  s.local_damping = 0.0;
  System<Dim> sys(table_5_1_law<Dim>(), table_5_1_law<Dim>(), periodic_box<Dim>(length, 1u << axis), s);
  Vec<Dim> a = Vec<Dim>::Constant(0.005), b = a;
  a[axis] = 0.9995 * r;             // just above lo
  b[axis] = length - 0.9995 * r;    // just below hi: distance 1.999 r across the side
  const GrainId ia = sys.add_grain(a, r, 2650.0);
  const GrainId ib = sys.add_grain(b, r, 2650.0);
  sys.set_time_step(sys.auto_time_step());
  for (int k = 0; k < 400; ++k) sys.step();
  const auto& p = sys.particles();
  const Vec<Dim> va = p.velocity[p.index_of(ia)], vb = p.velocity[p.index_of(ib)];
  INFO("Dim=", Dim, " axis ", axis);
  CHECK(va[axis] > 1.0);  // pushed up from lo (elastic: about 2.4 m/s)
  CHECK(vb[axis] < -1.0);
  CHECK(va[axis] == doctest::Approx(-vb[axis]).epsilon(1e-9));  // momentum conserved
  CHECK(sys.contact_count() == 0);
}

// A grain crossing a periodic side comes back in at the other side and keeps its velocity.
template <int Dim>
void check_wrap(int axis) {
  const double length = 0.01;
  SystemSettings s;
  s.threads = 1;
  System<Dim> sys(table_5_1_law<Dim>(), table_5_1_law<Dim>(), periodic_box<Dim>(length, 1u << axis), s);
  Vec<Dim> x = Vec<Dim>::Constant(0.005), v = Vec<Dim>::Zero();
  x[axis] = length - 0.1 * r;
  v[axis] = 1.0;
  sys.add_grain(x, r, 2650.0, v);
  sys.set_time_step(sys.auto_time_step());
  const auto steps = static_cast<std::size_t>(r / sys.time_step());  // moves r
  sys.run(steps);
  sys.rebuild();  // wraps
  const auto& p = sys.particles();
  INFO("Dim=", Dim, " axis ", axis, " x = ", p.position[0][axis]);
  CHECK(p.position[0][axis] >= 0.0);
  CHECK(p.position[0][axis] < 0.9 * r + 1e-9);
  CHECK(p.velocity[0][axis] == doctest::Approx(1.0));
}

}  // namespace

TEST_CASE("neighbor_list_equals_brute_force_for_every_combination_of_periodic_axes") {
  for (unsigned mask = 1; mask < 4; ++mask) check_pairs<2>(0.012, mask, 120);
  for (unsigned mask = 1; mask < 8; ++mask) check_pairs<3>(0.008, mask, 300);
}

TEST_CASE("short_periodic_boxes_of_two_cutoffs_list_each_pair_once") {
  // cutoff = 2 r_max + skin = 1.65 mm: boxes of 2.1 (two cells) and 3.5 cutoffs
  const double cutoff = 2 * r + SystemSettings{}.skin;
  for (double f : {2.1, 3.5}) {
    for (unsigned mask = 1; mask < 4; ++mask) check_pairs<2>(f * cutoff, mask, 8);
    for (unsigned mask = 1; mask < 8; ++mask) check_pairs<3>(f * cutoff, mask, 16);
  }
}

TEST_CASE("periodic_box_shorter_than_two_cutoffs_is_refused") {
  SystemSettings s;
  s.threads = 1;
  const double cutoff = 2 * r + s.skin;
  System<3> sys(table_5_1_law<3>(), table_5_1_law<3>(), periodic_box<3>(1.9 * cutoff, 1u), s);
  sys.add_grain(Vec<3>::Constant(0.5 * cutoff), r, 2650.0);
  CHECK_THROWS_WITH_AS(sys.rebuild(), doctest::Contains("at least 2 cutoffs"), Error);
}

TEST_CASE("grains_touch_and_wrap_across_each_periodic_axis_2d_3d") {
  for (int axis = 0; axis < 2; ++axis) {
    check_contact_across<2>(axis);
    check_wrap<2>(axis);
  }
  for (int axis = 0; axis < 3; ++axis) {
    check_contact_across<3>(axis);
    check_wrap<3>(axis);
  }
}
