// SupplyLayer (Fig. 5.2): lost grains re-inserted into the top box without overlap; a grain that
// finds no room waits retry_steps steps before the box is tried again; with an interval, the
// grains lost over each interval go in together at its end.
#include <doctest/doctest.h>

#include <cstddef>
#include <vector>

#include <sinkhole/dem/erosion.hpp>
#include <sinkhole/dem/supply_layer.hpp>

using namespace sinkhole;

namespace supply_test {

struct NoWall {
  double gap(const Vec<2>&, Vec<2>&) const { return 1.0; }
};

// The part of a System the supply layer uses: grains, the erosion log, the step counter, the time.
struct Bed {
  dem::Particles<2> p;
  std::vector<dem::ErosionEvent<2>> log;
  std::vector<NoWall> no_walls;
  std::size_t steps = 0;
  double t = 0.0;
  const dem::Particles<2>& particles() const { return p; }
  double time() const { return t; }
  const std::vector<dem::ErosionEvent<2>>& erosion_log() const { return log; }
  const std::vector<NoWall>& walls() const { return no_walls; }
  std::size_t step_count() const { return steps; }
  void add_grain(const Vec<2>& x, double r, double rho, const Vec<2>& v, dem::GrainTag t) { p.add(x, r, rho, v, t); }
  void lose(double r, double rho) {
    dem::ErosionEvent<2> e;
    e.radius = r;
    e.volume = dem::sphere_volume(r);
    e.mass = rho * e.volume;
    log.push_back(e);
  }
};

constexpr double grain_r = 0.5e-3, grain_rho = 2650.0;

}  // namespace supply_test
using supply_test::Bed;
using supply_test::grain_r;
using supply_test::grain_rho;

TEST_CASE("supplied_grains_fill_a_crowded_box_without_overlap_and_the_rest_wait") {
  // a box of 10 x 2 diameters with a row of grains along its floor; 40 grains lost at once: at
  // most about 10 x 2 fit, the others stay pending, and no two grains overlap
  Bed bed;
  for (int i = 0; i < 10; ++i) bed.p.add(Vec<2>((2 * i + 1) * grain_r, grain_r), grain_r, grain_rho);
  dem::SupplyLayer<2> supply(Vec<2>(0, 0), Vec<2>(20 * grain_r, 4 * grain_r));
  supply.start(bed);
  for (int k = 0; k < 40; ++k) bed.lose(grain_r, grain_rho);
  bed.steps = 1;
  supply.post_step(bed);
  const std::size_t inserted = bed.p.size() - 10;
  CHECK(inserted >= 5);
  CHECK(inserted <= 10);  // one row fits above the floor row
  CHECK(inserted + supply.pending() == 40);
  for (std::size_t j = 10; j < bed.p.size(); ++j)  // each supplied grain against every other
    for (std::size_t i = 0; i < j; ++i) {
      const double rs = bed.p.radius[i] + bed.p.radius[j];
      CHECK((bed.p.position[i] - bed.p.position[j]).squaredNorm() >= rs * rs);
    }
  const auto ledger = supply.ledger(bed);
  CHECK(ledger.eroded == 40);
  CHECK(ledger.supplied == inserted);
}

TEST_CASE("a_grain_that_found_no_room_waits_retry_steps_before_the_box_is_tried_again") {
  // the box holds one grain and it is taken; the lost grain waits. The blocker leaves at once,
  // but the grain is inserted only retry_steps (here 10) steps after the failed try.
  Bed bed;
  bed.p.add(Vec<2>(grain_r, grain_r), grain_r, grain_rho);
  dem::SupplySettings<2> set;
  set.lo = Vec<2>(0, 0);
  set.hi = Vec<2>(2 * grain_r, 2 * grain_r);
  set.retry_steps = 10;
  dem::SupplyLayer<2> supply(set);
  supply.start(bed);
  bed.lose(grain_r, grain_rho);
  bed.steps = 1;
  supply.post_step(bed);
  REQUIRE(supply.pending() == 1);
  bed.p.position[0] = Vec<2>(1.0, 1.0);  // the blocker moves away
  for (bed.steps = 2; bed.steps <= 10; ++bed.steps) supply.post_step(bed);
  CHECK(supply.pending() == 1);
  bed.steps = 11;
  supply.post_step(bed);
  CHECK(supply.pending() == 0);
  CHECK(bed.p.size() == 2);
  CHECK(bed.p.tag[1] == dem::GrainTag::supplied);
}

TEST_CASE("with_an_interval_the_grains_lost_over_it_go_in_together_at_its_end") {
  // interval 10 ms: a grain lost between 3 and 4 ms waits until 10 ms; two lost by 11 and 18 ms go in
  // together at 20 ms, not before
  Bed bed;
  dem::SupplySettings<2> set;
  set.lo = Vec<2>(0, 0);
  set.hi = Vec<2>(20 * grain_r, 4 * grain_r);
  set.interval = 0.01;
  dem::SupplyLayer<2> supply(set);
  supply.start(bed);
  auto step_to = [&](double t) {
    bed.t = t;
    ++bed.steps;
    supply.post_step(bed);
  };
  step_to(0.003);
  bed.lose(grain_r, grain_rho);
  step_to(0.004);
  CHECK(supply.pending() == 1);
  step_to(0.0099);
  CHECK(supply.pending() == 1);
  step_to(0.0101);
  CHECK(supply.pending() == 0);
  CHECK(bed.p.size() == 1);
  bed.lose(grain_r, grain_rho);
  step_to(0.011);
  bed.lose(grain_r, grain_rho);
  step_to(0.018);
  step_to(0.0199);
  CHECK(supply.pending() == 2);
  step_to(0.0201);
  CHECK(supply.pending() == 0);
  CHECK(bed.p.size() == 3);
  dem::SupplySettings<2> bad = set;
  bad.interval = -1.0;
  CHECK_THROWS_WITH_AS(dem::SupplyLayer<2>{bad}, doctest::Contains("interval"), Error);
}
