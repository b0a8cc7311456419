// Stability cases 1-5 (issue 8) on the DEM core (include/sinkhole/dem/):
//   1  very stiff contacts (kn = 1e10 N/m) with the automatic step: a settling column stays
//      bounded and gains no energy;
//   2  0.1 mm and 5 mm grains in one packing (50:1): the neighbour list equals brute force; the
//      cost of the single-level cell list is reported;
//   3  a time step above sqrt(m_min/k_max) is refused with the limit in the message;
//   4  a grain that would tunnel through a wall or the pipe in one step: an error naming it;
//   5  a packing generated with initial overlaps is resolved by the generator; in a raw system
//      the speeds stay below the stored elastic energy's bound.
// Case 11 (jamming) is test_dem_jamming.cpp.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "sinkhole/dem.hpp"
#include "sinkhole/dem/packing.hpp"
#include "helpers.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;
using namespace stability_test;

namespace {
constexpr double g_acc = 9.81;

template <int Dim>
double max_speed(const System<Dim>& sys) {
  double v = 0.0;
  for (std::size_t i = 0; i < sys.size(); ++i) v = std::max(v, sys.particles().velocity[i].norm());
  return v;
}

template <int Dim>
std::string error_of_steps(System<Dim>& sys, int steps) {
  Gravity<Dim> g;
  try {
    sys.run(static_cast<std::size_t>(steps), g);
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}
}  // namespace

TEST_CASE("stiff_contacts_kn_1e10_settling_column_is_bounded_without_energy_gain") {
  // A 2D column of 5 mm disks, 3 wide and 10 high, touching, released at rest 1 um above a floor,
  // kn = ks = 1e10 N/m, dt = 0.2 sqrt(m/k) (automatic); it lands and rings. Velocity Verlet
  // conserves a modified energy, so the measured total E = kinetic + elastic + gravitational may
  // exceed its start value only by the oscillation of the contact energy, at most (omega dt)^2 / 4
  // of it: omega dt <= 0.2 sqrt(7) ~ 0.53 for the stiffest (tangential, with rotation) mode gives
  // 0.07 -- the test allows 0.1 of the largest kinetic + elastic energy seen. An instability grows
  // without bound. With local damping 0.1 the energy falls below the start.
  const double r = 2.5e-3, gap = 1e-6, pitch = 2 * r + 5e-6;
  const double W = 2 * r + 2 * pitch + 3e-5;
  for (double damping : {0.1, 0.0}) {
    LinearLaw<2> law = table_5_1_law<2>();
    law.normal.kn = 1e10;
    law.tangential.ks = 1e10;
    SystemSettings s;
    s.local_damping = damping;
    s.track_energy = true;
    s.threads = 1;
    System<2> sys(law, law, Domain<2>{}, s);
    sys.walls().add_box(Vec<2>(0.0, 0.0), Vec<2>(W, 0.2), true);
    for (int row = 0; row < 10; ++row)
      for (int col = 0; col < 3; ++col)
        sys.add_grain(Vec<2>(r + 1e-5 + pitch * col + (row % 2) * 5e-6, r + gap + row * 2 * r), r, rho_s);
    sys.set_time_step(sys.auto_time_step());
    INFO("local damping ", damping, ", dt = ", sys.time_step(), " s");
    CHECK(sys.time_step() == doctest::Approx(0.2 * std::sqrt(sys.min_movable_mass() / 1e10)));
    System<2> soft(table_5_1_law<2>(), table_5_1_law<2>());
    soft.add_grain(Vec<2>::Zero(), r, rho_s);
    CHECK(sys.time_step() == doctest::Approx(0.1 * soft.auto_time_step()));  // dt ~ 1/sqrt(kn)
    Gravity<2> g;
    const double m = sys.min_movable_mass();
    double pe_min = 0.0;  // every grain on the floor: the lowest gravitational energy there is
    for (std::size_t i = 0; i < sys.size(); ++i) pe_min += m * g_acc * r;
    const double e0 = g.potential_energy(sys.particles());  // at rest, no contact
    const double v_bound = std::sqrt(2.0 * (e0 - pe_min) / m);  // all energy in one grain
    double worst_excess = -1e300, largest_mech = 0.0, largest_elastic = 0.0, vmax = 0.0;
    const int chunks = 500, per_chunk = 100;  // 5e4 steps, 1.3 ms: it lands at 0.45 ms
    for (int chunk = 0; chunk < chunks; ++chunk) {
      sys.run(per_chunk, g);
      const Energy e = sys.energy();
      const double total = e.mechanical() + g.potential_energy(sys.particles());
      REQUIRE(std::isfinite(total));
      worst_excess = std::max(worst_excess, total - e0);
      largest_mech = std::max(largest_mech, e.mechanical());
      largest_elastic = std::max(largest_elastic, e.elastic());
      vmax = std::max(vmax, max_speed(sys));
    }
    const double e_end = sys.energy().mechanical() + g.potential_energy(sys.particles());
    MESSAGE("damping ", damping, ": energy above the start at most ", worst_excess, " J, at the end ", e_end - e0,
            " J (largest kinetic + elastic ", largest_mech, " J, largest elastic ", largest_elastic,
            " J), largest speed ", vmax, " m/s (bound ", v_bound, ")");
    CHECK(largest_elastic > 0.0);  // the stiff contacts were loaded
    CHECK(worst_excess <= 0.1 * largest_mech);
    CHECK(vmax <= v_bound);
    for (std::size_t i = 0; i < sys.size(); ++i) {
      const auto& x = sys.particles().position[i];
      CHECK(x.allFinite());
      CHECK(x.y() > 0.0);  // nothing went through the floor or the sides
      CHECK(x.x() > 0.0);
      CHECK(x.x() < W);
    }
    if (damping > 0.0) CHECK(e_end < e0);  // dissipated
  }
}

TEST_CASE("size_ratio_50_neighbour_list_equals_brute_force_and_its_cost_is_reported") {
  // 0.1 mm and 5 mm grains (d ratio 50) in a 2D box and a 3D box, placed at random (overlaps do
  // not matter for the search). The cell side follows the largest grain (2 r_max + skin), so the
  // small grains crowd into few cells: the candidate count per grain and the build time are
  // reported against a monodisperse packing of small grains.
  auto run = [](auto dim_tag, double r_large, std::size_t n_large, std::size_t n_small, double box) {
    constexpr int Dim = decltype(dim_tag)::value;
    SystemSettings s;
    s.threads = 1;
    s.skin = 0.02e-3;
    System<Dim> sys(table_5_1_law<Dim>(), table_5_1_law<Dim>(), Domain<Dim>{}, s);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, box);
    for (std::size_t k = 0; k < n_large + n_small; ++k) {
      Vec<Dim> x;
      for (int a = 0; a < Dim; ++a) x[a] = u(rng);
      sys.add_grain(x, k < n_large ? r_large : 0.05e-3, rho_s);
    }
    const auto t0 = std::chrono::steady_clock::now();
    sys.rebuild();
    const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto listed = sys.neighbor_list().id_pairs(sys.particles());
    const auto brute = brute_force_pairs(sys.particles(), Domain<Dim>{}, s.skin);
    CHECK(listed.size() == brute.size());
    CHECK(listed == brute);
    const double grains_per_cell =
        static_cast<double>(sys.size()) / static_cast<double>(std::max<std::size_t>(1, sys.neighbor_list().cell_count()));
    MESSAGE(Dim, "D, r_large = ", r_large, " m: ", sys.size(), " grains, ", sys.neighbor_list().cell_count(),
            " cells (", grains_per_cell, " grains per cell), ", listed.size(), " pairs, build ", build_s * 1e3, " ms");
    return std::pair{build_s, grains_per_cell};
  };
  using D2 = std::integral_constant<int, 2>;
  using D3 = std::integral_constant<int, 3>;
  const auto [t_mono2, c_mono2] = run(D2{}, 0.05e-3, 0, 6000, 0.02);
  const auto [t_mix2, c_mix2] = run(D2{}, 2.5e-3, 8, 6000, 0.02);
  const auto [t_mono3, c_mono3] = run(D3{}, 0.05e-3, 0, 6000, 0.01);
  const auto [t_mix3, c_mix3] = run(D3{}, 2.5e-3, 4, 6000, 0.01);
  MESSAGE("50:1 mixture vs monodisperse small grains: grains per cell x", c_mix2 / c_mono2, " (2D), x",
          c_mix3 / c_mono3, " (3D); build time x", t_mix2 / t_mono2, " (2D), x", t_mix3 / t_mono3,
          " (3D): the single-level cell list degrades; a multilevel grid is the known fix");
  CHECK(c_mix2 > 10.0 * c_mono2);  // the degradation is real (and reported)
}

TEST_CASE("time_step_above_the_stability_limit_is_refused_with_the_limit") {
  System<3> sys(table_5_1_law<3>(), table_5_1_law<3>());
  sys.add_grain(Vec<3>(0, 0, 0), 0.75e-3, rho_s);
  const double limit = sys.stability_limit();
  CHECK(limit == doctest::Approx(std::sqrt(sys.min_movable_mass() / 1e8)));
  std::string msg;
  try {
    sys.set_time_step(1.01 * limit);
  } catch (const Error& e) {
    msg = e.what();
  }
  CHECK(msg.find("exceeds the stability limit") != std::string::npos);
  std::ostringstream lim;
  lim << limit;
  CHECK(msg.find(lim.str()) != std::string::npos);
  CHECK_NOTHROW(sys.set_time_step(0.2 * limit));
  // A lighter grain added later lowers the limit: the next step re-checks and refuses.
  sys.set_time_step(0.9 * limit);
  sys.add_grain(Vec<3>(0.01, 0, 0), 0.3e-3, rho_s);
  const std::string later = error_of_steps(sys, 1);
  CHECK(later.find("exceeds the stability limit") != std::string::npos);
  // Non-finite and negative steps are refused too.
  CHECK_THROWS_AS(sys.set_time_step(std::nan("")), Error);
  CHECK_THROWS_AS(sys.set_time_step(-1e-6), Error);
  CHECK_THROWS_AS(sys.set_time_step(std::numeric_limits<double>::infinity()), Error);
}

TEST_CASE("grain_tunnelling_through_a_wall_or_the_pipe_is_an_error_naming_it") {
  // A grain whose step would carry it across the whole wall contact zone (3 r in one step) is
  // stopped at that step with an error naming it, its speed and the time step, before it
  // reaches the other side; a grain moving at an ordinary speed bounces off.
  {  // through a plane wall (2D)
    SystemSettings s;
    s.threads = 1;
    System<2> sys(table_5_1_law<2>(), table_5_1_law<2>(), Domain<2>{}, s);
    sys.add_wall(Wall<2>::plane(Vec<2>(0, 0), Vec<2>(0, 1)));
    const double r = 0.75e-3;
    sys.add_grain(Vec<2>(0.01, 0.01), r, rho_s);
    const GrainId fast = sys.add_grain(Vec<2>(0.0, 1.2 * r), r, rho_s);
    sys.set_time_step(sys.auto_time_step());
    const double v = 3.0 * r / sys.time_step();
    sys.particles().velocity[sys.particles().size() - 1] = Vec<2>(0.0, -v);
    sys.structure_changed();
    const std::string msg = error_of_steps(sys, 1);
    INFO(msg);
    CHECK(msg.find("grain id " + std::to_string(fast) + " ") != std::string::npos);
    CHECK(msg.find("at step 1 ") != std::string::npos);
    CHECK(msg.find("m/s") != std::string::npos);
    CHECK(msg.find("time step") != std::string::npos);
  }
  {  // through the pipe wall (3D), away from the defect
    SystemSettings s;
    s.threads = 1;
    System<3> sys(table_5_1_law<3>(), table_5_1_law<3>(), Domain<3>{}, s);
    sys.add_wall(Wall<3>::pipe(Vec<3>(0, 0, 0), 0.025, Defect{DefectShape::square, 0.01}, constants::pi / 2));
    const double r = 0.75e-3;
    const GrainId fast = sys.add_grain(Vec<3>(0.025 + 1.2 * r, 0.0, 0.0), r, rho_s);
    sys.set_time_step(sys.auto_time_step());
    sys.particles().velocity[0] = Vec<3>(-3.0 * r / sys.time_step(), 0.0, 0.0);
    sys.structure_changed();
    const std::string msg = error_of_steps(sys, 1);
    INFO(msg);
    CHECK(msg.find("grain id " + std::to_string(fast) + " ") != std::string::npos);
    CHECK(msg.find("time step") != std::string::npos);
    CHECK(sys.particles().position[0].allFinite());
  }
  {  // an ordinary speed: it bounces off the pipe and never reaches the inside
    SystemSettings s;
    s.threads = 1;
    System<2> sys(table_5_1_law<2>(), table_5_1_law<2>(), Domain<2>{}, s);
    sys.add_wall(Wall<2>::pipe(Vec<2>(0, 0), 0.025));
    sys.add_grain(Vec<2>(0.0, 0.0262), 0.75e-3, rho_s, Vec<2>(0.0, -1.0));
    sys.set_time_step(sys.auto_time_step());
    CHECK(error_of_steps(sys, 2000).empty());
    CHECK(sys.particles().position[0].norm() > 0.025);
  }
}

TEST_CASE("initial_overlaps_are_resolved_by_the_packing_and_bounded_by_energy_in_a_raw_system") {
  // (a) A packing generated with deep initial overlaps (full size at once, one placement try),
  // with the Table 5.1 law (kn = 1e8 N/m): the generator's speed cap and damping resolve them --
  // nothing is thrown out, speeds stay under the cap, the largest overlap left is below 5% of d.
  {
    const double d = 1.5e-3;
    SystemSettings s;
    s.threads = 1;
    System<2> sys(table_5_1_law<2>(), table_5_1_law<2>(), Domain<2>::box({0, 0}, {10 * d, 100 * d}, {true, false}), s);
    sys.add_wall(Wall<2>::plane({0, 0}, {0, 1}));
    PackingSpec<2> spec;
    spec.lo = {0, 0};
    spec.hi = {10 * d, 5 * d};
    spec.target_porosity = 0.2;
    spec.seed = 5;
    spec.initial_radius_fraction = 1.0;
    spec.placement_attempts = 1;
    spec.expansion_stages = 1;
    const PackingReport rep = pack_layers(sys, spec, GrainSizeDistribution::monodisperse(d));
    double worst = 0.0, top = 0.0;
    const auto& p = sys.particles();
    const double L = 10 * d;
    for (std::size_t i = 0; i < p.size(); ++i) {
      top = std::max(top, p.position[i].y());
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        Vec<2> sep = p.position[i] - p.position[j];
        sep[0] -= L * std::nearbyint(sep[0] / L);
        worst = std::max(worst, (p.radius[i] + p.radius[j] - sep.norm()) / (p.radius[i] + p.radius[j]));
      }
    }
    MESSAGE("packing with initial overlaps: ", rep.grains, " grains, ", rep.steps, " steps, settled ", rep.settled,
            ", largest overlap ", worst, " d, top ", top / d, " d");
    CHECK(worst < 0.05);
    CHECK(top < spec.hi[1] + 2 * d);  // nothing thrown out of the bed
    CHECK(max_speed(sys) <= spec.max_speed_froude * std::sqrt(g_acc * d));
  }
  // (b) The same overlaps handed to a plain System with no cap: the stored elastic energy E_el
  // bounds any speed by sqrt(2 E_el / m_min) -- the step creates no energy -- and every state is
  // finite (or the skin guard refuses the step, naming the grain).
  {
    SystemSettings s;
    s.threads = 1;
    s.track_energy = true;
    System<2> sys(table_5_1_law<2>(), table_5_1_law<2>(), Domain<2>{}, s);
    const double r = 0.75e-3, pitch = 1.6 * r;
    sys.walls().add_box(Vec<2>(-0.05, -0.05), Vec<2>(0.05, 0.05));
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j) sys.add_grain(Vec<2>(i * pitch, j * pitch), r, rho_s);
    sys.set_time_step(sys.auto_time_step());
    Gravity<2> none(Vec<2>::Zero());
    sys.run(1, none);
    const double e_el = sys.energy().elastic();
    REQUIRE(e_el > 0.0);
    const double v_bound = std::sqrt(2.0 * (e_el + sys.energy().kinetic()) / sys.min_movable_mass());
    double vmax = 0.0;
    std::string refused;
    for (int k = 0; k < 2000 && refused.empty(); ++k) {
      refused = error_of_steps(sys, 1);
      vmax = std::max(vmax, max_speed(sys));
    }
    MESSAGE("raw overlaps: elastic energy ", e_el, " J, speed bound ", v_bound, " m/s, largest speed ", vmax,
            " m/s", refused.empty() ? std::string() : ", refused: " + refused);
    if (!refused.empty()) CHECK(refused.find("grain id") != std::string::npos);
    CHECK(std::isfinite(vmax));
    CHECK(vmax <= v_bound);
    CHECK(vmax > 0.0);
  }
}
