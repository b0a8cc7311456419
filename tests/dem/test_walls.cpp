// Walls: planes, the pipe with a slot/orifice, the orifice plane; erosion through defects.
// (Frictional impacts and the incline: test_wall_friction.cpp.)
#include <doctest/doctest.h>

#include <cmath>

#include "sinkhole/dem.hpp"
#include "helpers.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;
using namespace dem_test;

TEST_CASE("pipe_gap_is_radial_distance_outside_the_defect") {
  const Wall<2> pipe = Wall<2>::pipe(Vec<2>(0, 0), 0.025, Defect{DefectShape::slot, 0.004}, 90 * deg);
  Vec<2> n;
  // at the springline (0 deg), far from the crown slot
  CHECK(pipe.gap(Vec<2>(0.026, 0.0), n) == doctest::Approx(0.001));
  CHECK(n.x() == doctest::Approx(1.0));
  // straight above the crown slot centre: nearest solid points are the slot's two edges
  const double edge_x = 0.002, edge_y = std::sqrt(0.025 * 0.025 - 0.002 * 0.002);
  const double g = pipe.gap(Vec<2>(0.0, 0.0255), n);
  CHECK(g == doctest::Approx(std::hypot(edge_x, 0.0255 - edge_y)));
  CHECK(pipe.passed(Vec<2>(0.0, 0.0249)));
  CHECK_FALSE(pipe.passed(Vec<2>(0.0, 0.0251)));
}

TEST_CASE("grain_resting_on_pipe_away_from_defect_is_not_eroded") {
  System<2> sys(table_5_1_law<2>(), table_5_1_law<2>(), Domain<2>{}, SystemSettings{});
  sys.add_wall(Wall<2>::pipe(Vec<2>(0, 0), 0.025, Defect{DefectShape::slot, 0.004}, 0.0));  // slot at springline
  sys.add_grain(Vec<2>(0.0, 0.025 + r + 1e-6), r, 2650.0);  // on the crown
  sys.set_time_step(sys.auto_time_step());
  Gravity<2> g;
  sys.run(20000, g);
  CHECK(sys.erosion_log().empty());
  CHECK(sys.size() == 1);
  CHECK(sys.particles().position[0].y() == doctest::Approx(0.025 + r).epsilon(1e-4));
}

TEST_CASE("grain_falling_through_crown_slot_is_counted_as_eroded_2d") {
  System<2> sys(table_5_1_law<2>(), table_5_1_law<2>(), Domain<2>{}, SystemSettings{});
  sys.add_wall(Wall<2>::pipe(Vec<2>(0, 0), 0.025, Defect{DefectShape::slot, 4 * r}, 90 * deg));
  const GrainId id = sys.add_grain(Vec<2>(0.0, 0.025 + 2 * r), r, 2650.0, Vec<2>(0.0, -0.5));
  sys.set_time_step(sys.auto_time_step());
  Gravity<2> g;
  for (int k = 0; k < 200000 && sys.size() > 0; ++k) sys.step(g);
  REQUIRE(sys.erosion_log().size() == 1);
  const auto& e = sys.erosion_log()[0];
  CHECK(e.id == id);
  CHECK(e.tag == GrainTag::original);
  CHECK(e.volume == doctest::Approx(sphere_volume(r)));
  CHECK(e.time > 0.0);
  CHECK(sys.size() == 0);
}

TEST_CASE("grain_through_square_and_circular_orifices_on_3d_pipe_is_eroded") {
  for (DefectShape shape : {DefectShape::square, DefectShape::circle}) {
    for (double alpha : {90.0, 45.0}) {
      System<3> sys(table_5_1_law<3>(), table_5_1_law<3>(), Domain<3>{}, SystemSettings{});
      const double R = 0.025;
      sys.add_wall(Wall<3>::pipe(Vec<3>(0, 0.01, 0), R, Defect{shape, 4 * r}, alpha * deg));
      const Vec<3> dir(std::cos(alpha * deg), 0.0, std::sin(alpha * deg));
      const Vec<3> x0 = Vec<3>(0, 0.01, 0) + (R + 2 * r) * dir;
      sys.add_grain(x0, r, 2650.0, -0.5 * dir);
      sys.set_time_step(sys.auto_time_step());
      for (int k = 0; k < 100000 && sys.size() > 0; ++k) sys.step();
      CHECK(sys.erosion_log().size() == 1);
    }
  }
}

TEST_CASE("grain_too_big_for_orifice_rests_on_its_rim") {
  System<3> sys(table_5_1_law<3>(), table_5_1_law<3>(), Domain<3>{}, SystemSettings{});
  sys.add_wall(Wall<3>::floor_with_orifice(0.0, Vec<3>(0, 0, 0), Defect{DefectShape::circle, 1.2 * r}));
  sys.add_grain(Vec<3>(0.0, 0.0, r), r, 2650.0);
  sys.set_time_step(sys.auto_time_step());
  Gravity<3> g;
  sys.run(30000, g);
  CHECK(sys.erosion_log().empty());
  // rests on the rim circle of radius 0.6 r: centre height sqrt(r^2 - (0.6 r)^2) = 0.8 r
  CHECK(sys.particles().position[0].z() == doctest::Approx(0.8 * r).epsilon(1e-3));
}

TEST_CASE("grain_through_floor_slot_and_lateral_orifice_is_eroded") {
  {
    System<2> sys(table_5_1_law<2>(), table_5_1_law<2>(), Domain<2>{}, SystemSettings{});
    sys.add_wall(Wall<2>::floor_with_orifice(0.0, Vec<2>(0, 0), Defect{DefectShape::slot, 3 * r}));
    sys.add_grain(Vec<2>(0.0, 2 * r), r, 2650.0, Vec<2>(0.0, -1.0));
    sys.add_grain(Vec<2>(5 * r, r), r, 2650.0);  // on the floor beside the slot
    sys.set_time_step(sys.auto_time_step());
    Gravity<2> g;
    for (int k = 0; k < 100000 && sys.erosion_log().empty(); ++k) sys.step(g);
    sys.run(1000, g);
    CHECK(sys.erosion_log().size() == 1);
    CHECK(sys.size() == 1);
  }
  {
    // Lateral square orifice in the wall x = 0 (grains at x > 0), Ch. 5 Fig. 5.1
    System<3> sys(table_5_1_law<3>(), table_5_1_law<3>(), Domain<3>{}, SystemSettings{});
    sys.add_wall(Wall<3>::plane_with_orifice(Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(0, 0, 0.005),
                                             Defect{DefectShape::square, 4 * r}, Vec<3>(0, 1, 0)));
    sys.add_grain(Vec<3>(2 * r, 0.0, 0.005), r, 2650.0, Vec<3>(-1.0, 0, 0));
    sys.add_grain(Vec<3>(2 * r, 0.0, 0.010), r, 2650.0, Vec<3>(-1.0, 0, 0));  // hits the wall
    sys.set_time_step(sys.auto_time_step());
    sys.run(60000);
    CHECK(sys.erosion_log().size() == 1);
    REQUIRE(sys.size() == 1);
    CHECK(sys.particles().velocity[0].x() > 0.0);  // bounced
  }
}

TEST_CASE("erosion_handler_can_recycle_the_grain") {
  System<2> sys(table_5_1_law<2>(), table_5_1_law<2>(), Domain<2>{}, SystemSettings{});
  sys.add_wall(Wall<2>::floor_with_orifice(0.0, Vec<2>(0, 0), Defect{DefectShape::slot, 3 * r}));
  sys.add_grain(Vec<2>(0.0, 2 * r), r, 2650.0, Vec<2>(0.0, -1.0));
  int recycled = 0;
  sys.set_erosion_handler([&](const ErosionEvent<2>&, Particles<2>& p, std::size_t i) {
    ++recycled;
    p.position[i] = Vec<2>(0.0, 0.01);
    p.velocity[i].setZero();
    p.tag[i] = GrainTag::supplied;
    return ErosionAction::keep;
  });
  sys.set_time_step(sys.auto_time_step());
  Gravity<2> g;
  for (int k = 0; k < 100000 && recycled == 0; ++k) sys.step(g);
  CHECK(recycled == 1);
  CHECK(sys.size() == 1);
  CHECK(sys.particles().tag[0] == GrainTag::supplied);
  CHECK(sys.erosion_log().size() == 1);
}
