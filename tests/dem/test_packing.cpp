// Layer-by-layer packing (Sec. 7.3.2): size distributions, determinism, target porosity,
// initial overlaps without explosion, packing above a pipe; the slab measure it relies on.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "sinkhole/dem.hpp"
#include "sinkhole/dem/packing.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;

namespace {
constexpr double d = 1.5e-3;

template <int Dim>
LinearLaw<Dim> soft_law() {
  LinearLaw<Dim> law;
  law.normal.kn = 1e4;  // soft contacts keep the packing short (dt ~ 4e-6 s)
  law.tangential.ks = 1e4;
  law.tangential.mu = 0.5;
  law.normal.damping = ViscousDamping::restitution(0.5);
  return law;
}

// A 2D periodic column of width w and height h (in grain diameters) on a floor.
struct Column2D {
  System<2> sys;
  PackingSpec<2> spec;
  Column2D(double w, double h, double n, std::uint64_t seed, double safety = default_time_step_safety)
      : sys(soft_law<2>(), soft_law<2>(), Domain<2>::box({0, 0}, {w * d, 100 * h * d}, {true, false}),
            [=] { SystemSettings s; s.threads = 1; s.safety = safety; return s; }()) {
    sys.add_wall(Wall<2>::plane({0, 0}, {0, 1}));
    spec.lo = {0, 0};
    spec.hi = {w * d, h * d};
    spec.target_porosity = n;
    spec.seed = seed;
  }
};

double max_overlap_ratio(const System<2>& sys) {
  const auto& p = sys.particles();
  double worst = 0.0;
  const double L = sys.domain().length(0);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      Vec<2> s = p.position[i] - p.position[j];
      s[0] -= L * std::nearbyint(s[0] / L);
      const double ov = p.radius[i] + p.radius[j] - s.norm();
      worst = std::max(worst, ov / (p.radius[i] + p.radius[j]));
    }
  return worst;
}
}  // namespace

TEST_CASE("grain_size_table_is_sampled_by_mass_as_a_sieve_curve") {
  // Fig. 3.2 style: percent passing by mass; half the mass lies below d50 = 1.5 mm.
  auto gsd = GrainSizeDistribution::table({1.0e-3, 1.5e-3, 2.0e-3}, {0.0, 50.0, 100.0});
  CHECK(gsd.diameter_at(50.0) == doctest::Approx(1.5e-3));
  CHECK(gsd.percent_passing(1.5e-3) == doctest::Approx(50.0));
  std::mt19937_64 rng(11);
  double below = 0.0, total = 0.0;
  std::size_t small = 0;
  const int n = 40000;
  for (int k = 0; k < n; ++k) {
    const double x = gsd.sample(rng);
    REQUIRE(x >= 1.0e-3);
    REQUIRE(x <= 2.0e-3);
    const double m = x * x * x;
    total += m;
    if (x < 1.5e-3) { below += m; ++small; }
  }
  CHECK(100.0 * below / total == doctest::Approx(50.0).epsilon(0.03));
  // by number, more than half the grains are small (the mass basis is not the number basis)
  CHECK(static_cast<double>(small) / n > 0.6);
  // the same table by number: half the grains below d50
  auto by_number = GrainSizeDistribution::table({1.0e-3, 1.5e-3, 2.0e-3}, {0.0, 50.0, 100.0}, SizeBasis::number);
  std::mt19937_64 rng2(11);
  std::size_t small2 = 0;
  for (int k = 0; k < n; ++k) small2 += by_number.sample(rng2) < 1.5e-3 ? 1 : 0;
  CHECK(static_cast<double>(small2) / n == doctest::Approx(0.5).epsilon(0.03));
}

TEST_CASE("grain_size_distribution_rejects_malformed_tables") {
  CHECK_THROWS_WITH_AS(GrainSizeDistribution::table({1e-3, 2e-3}, {10.0, 100.0}),
                       doctest::Contains("start at 0"), Error);
  CHECK_THROWS_WITH_AS(GrainSizeDistribution::table({1e-3, 2e-3}, {0.0, 90.0}), doctest::Contains("end at 100"),
                       Error);
  CHECK_THROWS_WITH_AS(GrainSizeDistribution::table({2e-3, 1e-3}, {0.0, 100.0}), doctest::Contains("increase"),
                       Error);
  CHECK_THROWS_WITH_AS(GrainSizeDistribution::table({1e-3, 2e-3, 3e-3}, {0.0, 60.0, 40.0}),
                       doctest::Contains("not decrease"), Error);
  CHECK_THROWS_WITH_AS(GrainSizeDistribution::table({1e-3, 2e-3}, {0.0}), doctest::Contains("percent-passing"),
                       Error);
  CHECK_THROWS_AS(GrainSizeDistribution::uniform(2e-3, 1e-3), Error);
  CHECK_THROWS_AS(GrainSizeDistribution::monodisperse(-1.0), Error);
}

TEST_CASE("uniform_size_distribution_has_the_mean_of_its_bounds") {
  auto gsd = GrainSizeDistribution::uniform(1e-3, 2e-3);
  std::mt19937_64 rng(5);
  double s = 0.0;
  for (int k = 0; k < 20000; ++k) s += gsd.sample(rng);
  CHECK(s / 20000 == doctest::Approx(1.5e-3).epsilon(0.01));
}

TEST_CASE("slab_measure_of_a_grain_sums_to_its_volume_and_area") {
  const double r = 0.7e-3, zc = 0.3e-3;
  // three slabs covering the grain add up to the whole
  CHECK(grain_measure_between<3>(zc, r, -1.0, 0.0) + grain_measure_between<3>(zc, r, 0.0, 0.5e-3) +
            grain_measure_between<3>(zc, r, 0.5e-3, 1.0) ==
        doctest::Approx(sphere_volume(r)).epsilon(1e-12));
  CHECK(grain_measure_between<2>(zc, r, -1.0, 0.0) + grain_measure_between<2>(zc, r, 0.0, 0.5e-3) +
            grain_measure_between<2>(zc, r, 0.5e-3, 1.0) ==
        doctest::Approx(constants::pi * r * r).epsilon(1e-12));
  // a hemisphere
  CHECK(grain_measure_between<3>(0.0, r, 0.0, 1.0) == doctest::Approx(0.5 * sphere_volume(r)));
  CHECK(grain_measure_between<2>(0.0, r, -r, 0.0) == doctest::Approx(0.5 * constants::pi * r * r));
}

TEST_CASE("packing_2d_reaches_the_target_porosity_and_settles") {
  // polydisperse disks (monodisperse ones crystallise); areal porosity
  for (double n : {0.2, 0.26}) {
    Column2D c(12, 12, n, 3);
    // the loose bed (n = 0.26) creeps: kinetic-energy bursts of 1e-9 to 1e-8 J up to 5e4 steps
    // after release, so the first check below the threshold comes after 2e4 to 6e4 steps
    // depending on round-off (the scalar and the batch contact loop); the budget is 2e5
    c.spec.max_settle_steps = 200000;
    const PackingReport r = pack_layers(c.sys, c.spec, GrainSizeDistribution::uniform(0.8 * d, 1.2 * d));
    CAPTURE(n);
    CAPTURE(r.achieved_porosity);
    CAPTURE(r.interior_porosity);
    CHECK(r.settled);
    CHECK(r.layers == 2);  // 18 mm in layers of 5 d_max = 9 mm
    CHECK(r.grains == c.sys.size());
    CHECK(r.lost == 0);
    // the whole bed holds the solid of the target; settling compacts it by little
    CHECK(r.achieved_porosity == doctest::Approx(n).epsilon(0.05));
    CHECK(std::abs(r.interior_porosity - n) < 0.06);
    CHECK(r.surface < c.spec.hi[1] + d);
    CHECK(r.surface > c.spec.hi[1] - 2 * d);
    CHECK(max_overlap_ratio(c.sys) < 0.05);
    CHECK(r.kinetic_energy <= r.kinetic_energy_threshold);
  }
}

TEST_CASE("packing_steps_at_no_more_than_safety_0_2_when_the_run_uses_0_5") {
  // growing grains overlap hard: a scene at safety 0.5 shot a grain out at 53 m/s while packing
  Column2D c(8, 8, 0.2, 7, 0.5);
  const PackingReport r = pack_layers(c.sys, c.spec, GrainSizeDistribution::uniform(0.8 * d, 1.2 * d));
  CHECK(r.settled);
  CHECK(c.sys.time_step() <= default_time_step_safety * c.sys.stability_limit() * (1 + 1e-12));
  CHECK(c.sys.auto_time_step() == doctest::Approx(0.5 * c.sys.stability_limit()));  // the run's own step is kept
}

TEST_CASE("packing_is_deterministic_for_a_seed") {
  Column2D a(8, 8, 0.2, 42), b(8, 8, 0.2, 42), c(8, 8, 0.2, 43);
  const auto gsd = GrainSizeDistribution::uniform(1.2e-3, 1.8e-3);
  pack_layers(a.sys, a.spec, gsd);
  pack_layers(b.sys, b.spec, gsd);
  pack_layers(c.sys, c.spec, gsd);
  REQUIRE(a.sys.size() == b.sys.size());
  bool same = true;
  for (std::size_t i = 0; i < a.sys.size(); ++i)
    same = same && a.sys.particles().position[i] == b.sys.particles().position[i] &&
           a.sys.particles().radius[i] == b.sys.particles().radius[i];
  CHECK(same);
  bool differs = c.sys.size() != a.sys.size();
  for (std::size_t i = 0; !differs && i < a.sys.size(); ++i)
    differs = c.sys.particles().position[i] != a.sys.particles().position[i];
  CHECK(differs);
}

TEST_CASE("packing_with_initial_overlaps_does_not_explode") {
  // full size at once, no placement retries: many grains start overlapping deeply
  Column2D c(10, 6, 0.2, 9);
  c.spec.initial_radius_fraction = 1.0;
  c.spec.placement_attempts = 1;
  c.spec.expansion_stages = 1;
  const PackingReport r = pack_layers(c.sys, c.spec, GrainSizeDistribution::monodisperse(d));
  CHECK(r.settled);
  double top = 0.0;
  for (std::size_t i = 0; i < c.sys.size(); ++i) top = std::max(top, c.sys.particles().position[i][1]);
  CHECK(top < c.spec.hi[1] + 2 * d);  // nothing was thrown out of the bed
  CHECK(max_overlap_ratio(c.sys) < 0.05);
  CHECK(r.achieved_porosity == doctest::Approx(0.2).epsilon(0.08));
}

TEST_CASE("packing_above_a_closed_pipe_keeps_grains_out_of_it") {
  // 2D: a pipe of radius 6 mm centred 8 mm above the floor in a 36 mm wide walled box
  LinearLaw<2> law = soft_law<2>();
  SystemSettings s;
  s.threads = 1;
  System<2> sys(law, law, Domain<2>{}, s);
  sys.walls().add_box({0, 0}, {0.036, 0.2}, true);
  const Vec<2> centre(0.018, 0.008);
  sys.add_wall(Wall<2>::pipe(centre, 6e-3));
  PackingSpec<2> spec;
  spec.lo = {0, 0};
  spec.hi = {0.036, 0.024};
  spec.target_porosity = 0.2;
  spec.seed = 2;
  const PackingReport r = pack_layers(sys, spec, GrainSizeDistribution::monodisperse(d));
  CHECK(r.settled);
  double closest = 1.0;
  for (std::size_t i = 0; i < sys.size(); ++i)
    closest = std::min(closest, (sys.particles().position[i] - centre).norm() - sys.particles().radius[i]);
  CHECK(closest > 6e-3 - 0.05 * d);
  // the free volume excludes the pipe: the bed's porosity is still the target
  CHECK(r.achieved_porosity == doctest::Approx(0.2).epsilon(0.1));
}

TEST_CASE("packing_3d_periodic_column_reaches_the_target_porosity") {
  LinearLaw<3> law = soft_law<3>();
  SystemSettings s;
  s.threads = 1;
  System<3> sys(law, law, Domain<3>::box({0, 0, 0}, {5 * d, 5 * d, 1.0}, {true, true, false}), s);
  sys.add_wall(Wall<3>::plane({0, 0, 0}, {0, 0, 1}));
  PackingSpec<3> spec;
  spec.lo = {0, 0, 0};
  spec.hi = {5 * d, 5 * d, 10 * d};
  spec.target_porosity = 0.4;
  const PackingReport r = pack_layers(sys, spec, GrainSizeDistribution::monodisperse(d));
  CAPTURE(r.achieved_porosity);
  CHECK(r.settled);
  CHECK(r.layers == 2);
  CHECK(r.achieved_porosity == doctest::Approx(0.4).epsilon(0.05));
}

TEST_CASE("packing_rejects_bad_specifications") {
  Column2D c(8, 8, 0.2, 1);
  c.spec.target_porosity = 1.2;
  CHECK_THROWS_WITH_AS(pack_layers(c.sys, c.spec, GrainSizeDistribution::monodisperse(d)),
                       doctest::Contains("target porosity"), Error);
  Column2D e(8, 8, 0.2, 1);
  e.spec.hi[0] = 5 * d;  // does not span the periodic direction
  CHECK_THROWS_WITH_AS(pack_layers(e.sys, e.spec, GrainSizeDistribution::monodisperse(d)),
                       doctest::Contains("periodic direction"), Error);
}
