// Neighbour list: equals the brute-force pair search (mono- and polydisperse, open and
// periodic), keeps tangential history across rebuilds, and refuses tunnelling.
#include <doctest/doctest.h>

#include <random>

#include "sinkhole/dem.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;

namespace {

template <int Dim>
void fill_random(System<Dim>& sys, std::size_t n, double r_min, double r_max, const Vec<Dim>& lo,
                 const Vec<Dim>& hi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t k = 0; k < n; ++k) {
    Vec<Dim> x;
    for (int a = 0; a < Dim; ++a) x[a] = lo[a] + (hi[a] - lo[a]) * u(rng);
    sys.add_grain(x, r_min + (r_max - r_min) * u(rng), 2650.0);
  }
}

template <int Dim>
void check_against_brute_force(bool periodic, double r_min, double r_max) {
  const Vec<Dim> lo = Vec<Dim>::Zero();
  const Vec<Dim> hi = Vec<Dim>::Constant(0.02);
  std::array<bool, Dim> per{};
  per.fill(periodic);
  Domain<Dim> dom = periodic ? Domain<Dim>::box(lo, hi, per) : Domain<Dim>{};
  SystemSettings s;
  s.threads = 1;
  System<Dim> sys(table_5_1_law<Dim>(), table_5_1_law<Dim>(), dom, s);
  fill_random<Dim>(sys, Dim == 2 ? 600 : 1500, r_min, r_max, lo, hi, 7u + Dim);
  sys.rebuild();
  const auto listed = sys.neighbor_list().id_pairs(sys.particles());
  const auto brute = brute_force_pairs(sys.particles(), dom, sys.settings().skin);
  CHECK(listed.size() == brute.size());
  CHECK(listed == brute);
}

}  // namespace

TEST_CASE("neighbor_list_equals_brute_force_monodisperse_2d_3d") {
  check_against_brute_force<2>(false, 0.75e-3, 0.75e-3);
  check_against_brute_force<3>(false, 0.75e-3, 0.75e-3);
}

TEST_CASE("neighbor_list_equals_brute_force_polydisperse_2d_3d") {
  check_against_brute_force<2>(false, 0.3e-3, 1.2e-3);
  check_against_brute_force<3>(false, 0.3e-3, 1.2e-3);
}

TEST_CASE("neighbor_list_equals_brute_force_periodic_2d_3d") {
  check_against_brute_force<2>(true, 0.75e-3, 0.75e-3);
  check_against_brute_force<3>(true, 0.75e-3, 0.75e-3);
  check_against_brute_force<3>(true, 0.3e-3, 1.2e-3);
}

TEST_CASE("neighbor_list_sorts_grains_in_cell_order_and_keeps_ids") {
  SystemSettings s;
  s.threads = 1;
  System<3> sys(table_5_1_law<3>(), table_5_1_law<3>(), Domain<3>{}, s);
  fill_random<3>(sys, 500, 0.75e-3, 0.75e-3, Vec<3>::Zero(), Vec<3>::Constant(0.02), 3u);
  std::vector<Vec<3>> before(500);
  for (std::size_t i = 0; i < 500; ++i) before[sys.particles().id[i]] = sys.particles().position[i];
  sys.rebuild();
  const auto& p = sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i) CHECK(p.position[i] == before[p.id[i]]);
  // cell order: vertical coordinate non-decreasing by layer
  for (std::size_t i = 1; i < p.size(); ++i)
    CHECK(std::floor(p.position[i].z() / sys.neighbor_list().cell_size(2) + 1e-12) >=
          std::floor(p.position[i - 1].z() / sys.neighbor_list().cell_size(2)) - 1);
}

TEST_CASE("tangential_history_survives_rebuilds_that_reorder_grains") {
  // Oblique frictional collisions in a small cluster, once with the list rebuilt (and the
  // grains re-sorted) every step and once only when the skin requires it: the histories are
  // carried by id (and flipped when a pair's order swaps), so both runs agree.
  auto run = [](bool rebuild_every_step) {
    SystemSettings s;
    s.threads = 1;
    s.local_damping = 0.0;
    System<3> sys(table_5_1_law<3>(), table_5_1_law<3>(), Domain<3>{}, s);
    const double r = 0.75e-3;
    const Vec<3> d1 = Vec<3>(1.0, 0.6, 0.2).normalized(), d2 = Vec<3>(0.3, -1.0, 0.1).normalized();
    sys.add_grain(Vec<3>::Zero(), r, 2650.0, Vec<3>(0.5, 0.1, 0.0));
    sys.add_grain((2 * r + 5e-6) * d1, r, 2650.0, Vec<3>(-0.5, 0.0, 0.1));
    sys.add_grain((1.8 * r + 5e-6) * d2, 0.8 * r, 2650.0, Vec<3>(0.0, 0.4, 0.0));
    sys.set_time_step(sys.auto_time_step());
    std::size_t contacts = 0;
    for (int k = 0; k < 600; ++k) {
      if (rebuild_every_step) sys.request_rebuild();
      sys.step();
      contacts += sys.contact_count();
    }
    std::vector<Vec<3>> x(3), w(3);
    for (std::size_t i = 0; i < 3; ++i) {
      x[sys.particles().id[i]] = sys.particles().position[i];
      w[sys.particles().id[i]] = sys.particles().spin[i];
    }
    return std::make_tuple(x, w, contacts);
  };
  const auto [xa, wa, ca] = run(false);
  const auto [xb, wb, cb] = run(true);
  CHECK(ca > 20);  // the grains did touch
  CHECK(ca == cb);
  for (int i = 0; i < 3; ++i) {
    CHECK((xa[i] - xb[i]).norm() < 1e-12);
    CHECK((wa[i] - wb[i]).norm() <= 1e-9 * (1.0 + wa[i].norm()));
    CHECK(wa[i].norm() > 0.0);  // friction spun them up
  }
}

TEST_CASE("tunnelling_grain_raises_error_naming_grain_speed_and_step") {
  SystemSettings s;
  s.threads = 1;
  System<3> sys(table_5_1_law<3>(), table_5_1_law<3>(), Domain<3>{}, s);
  sys.add_grain(Vec<3>(0, 0, 0), 0.75e-3, 2650.0);
  const GrainId fast = sys.add_grain(Vec<3>(0.01, 0, 0), 0.75e-3, 2650.0, Vec<3>(0, 0, -5000.0));
  sys.set_time_step(sys.auto_time_step());
  try {
    sys.step();
    FAIL("no error raised");
  } catch (const Error& e) {
    const std::string m = e.what();
    CHECK(m.find("grain id " + std::to_string(fast)) != std::string::npos);
    CHECK(m.find("speed 5000") != std::string::npos);
    CHECK(m.find("time step") != std::string::npos);
  }
}
