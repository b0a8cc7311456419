// Stability case 12 (issue 8) and the non-finite guards of a run:
//  12  the water level falls below the sand surface and on to the defect: the coupled DEM-Darcy
//      run (coupling::DarcyCoupling with WaterLevel, Eqs. 3.6 / 4.8) records `water-below-sand`
//      then `drained`, keeps the water balance, and carries on cleanly after the last event;
//  1 vs 2 threads: a coupled run with enough grains for the threaded DEM loops gives bit-identical
//      grains, heads and water level;
//  NaN  a non-finite velocity or force is caught at the next step, naming the step, the grain
//      and the quantity (dem/system.hpp); a non-finite head is refused naming the patch.
// The contact stiffness is 1e4 N/m (not Table 5.1's 1e8) to keep the run to seconds; the test
// is about the water level and the guards, not the contact mechanics.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "sinkhole/coupling.hpp"
#include "sinkhole/darcy/flow.hpp"
#include "sinkhole/dem.hpp"
#include "helpers.hpp"

using namespace sinkhole;
using namespace stability_test;

namespace {

std::string error_text(auto&& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}
}  // namespace

TEST_CASE("water_level_falling_below_the_sand_and_to_the_defect_ends_the_coupled_run_cleanly") {
  // 2D: a 20 mm wide walled box, 1.5 mm disks to about 11 mm, a Darcy grid over the sand
  // [0, 20] x [0, 12] mm, water 8 mm above the sand in a narrow reservoir (plan width 4 mm, so that
  // it empties in a fraction of a second), draining through a 5 mm defect in the middle of the
  // floor (pressure zero: phi = elevation, Sec. 7.3.2). The phreatic level approaches the defect
  // only asymptotically (the flow is proportional to the head above it), so `drained` is the
  // level reaching one grain diameter above the defect, the model's resolution.
  const double Lx = 0.02, sand = 0.012, level0 = 0.020, area = 4e-3;
  dem::LinearLaw<2> law = dem::table_5_1_law<2>();
  law.normal.kn = 1e4;
  law.tangential.ks = 1e4;
  dem::SystemSettings ss;
  ss.threads = 1;
  dem::System<2> sys(law, law, dem::Domain<2>{}, ss);
  sys.walls().add_box(Vec<2>(0, 0), Vec<2>(Lx, 0.05), true);
  const double pitch = 1.05 * d;
  for (int row = 0; row < 7; ++row)
    for (int col = 0; col < 12; ++col)
      sys.add_grain(Vec<2>(0.6 * d + col * pitch + (row % 2) * 0.25 * d, 0.55 * d + row * 1.02 * d), 0.5 * d, rho_s);
  sys.set_time_step(sys.auto_time_step());

  darcy::Flow<Cartesian<2>> flow(darcy::Grid<Cartesian<2>>::uniform(Cartesian<2>{}, {0, 0}, {Lx, sand}, {5, 4}));
  const auto top = flow.boundary().add_head("water", darcy::Side{1, true}, level0);
  flow.boundary().add_defect("defect", darcy::Side{1, false},
                             [&](const Vec<2>& x) { return std::abs(x.x() - 0.5 * Lx) < 2.5e-3; });
  coupling::DarcyCoupling<Cartesian<2>>::Settings cs;
  cs.interval = 0.01;
  cs.law = {0.025, 0.4};
  cs.top_patch = top;
  cs.track_water_level = true;
  cs.water.initial_level = level0;
  cs.water.sand_surface = sand;
  cs.water.area = area;
  cs.water.sand_porosity = 0.4;
  cs.water.drain_level = d;
  std::vector<std::string> warnings;
  cs.warn = [&](const std::string& w) { warnings.push_back(w); };
  coupling::DarcyCoupling<Cartesian<2>> fluid(flow, cs);
  dem::Gravity<2> g;

  double last_level = level0, worst_balance = 0.0;
  bool monotone = true, finite = true;
  int after = 0;
  while (sys.time() < 3.0 && after < 10) {  // stop 10 intervals after `drained`
    coupling::advance(sys, fluid, cs.interval, g);
    const auto& r = fluid.last_exchange();
    monotone = monotone && r.water_level <= last_level;
    finite = finite && std::isfinite(r.water_level) && std::isfinite(r.defect_flow) && r.solve.converged;
    worst_balance = std::max(worst_balance, r.water_balance_error);
    last_level = r.water_level;
    if (fluid.water().drained()) ++after;
  }
  const auto& ev = fluid.events();
  std::string names;
  for (const auto& e : ev) names += e.name + " at " + std::to_string(e.time) + " s; ";
  MESSAGE("water level: events ", names, "level ", fluid.water().level(), " m after ", sys.time(), " s, ",
          fluid.exchanges(), " exchanges, outflow ", fluid.water().outflow_volume(), " m^2, worst balance error ",
          worst_balance, ", ", warnings.size(), " warnings");
  REQUIRE(ev.size() == 2);
  CHECK(ev[0].name == "water-below-sand");
  CHECK(ev[1].name == "drained");
  CHECK(ev[0].time > 0.0);
  CHECK(ev[1].time > ev[0].time);
  CHECK(ev[1].time < sys.time());
  CHECK(after == 10);  // ran on after the event without an error
  CHECK(fluid.water().level() == doctest::Approx(cs.water.drain_level));
  CHECK(monotone);
  CHECK(finite);
  CHECK(worst_balance < 1e-9);
  // outflow = the water stored above the drain level at the start (reservoir + pores)
  const double stored0 = area * (level0 - sand) + 0.4 * area * (sand - d);
  CHECK(fluid.water().outflow_volume() == doctest::Approx(stored0).epsilon(1e-9));
  for (std::size_t i = 0; i < sys.size(); ++i) {
    const auto& x = sys.particles().position[i];
    CHECK(x.allFinite());
    CHECK(x.y() > 0.0);
  }
}

TEST_CASE("non_finite_velocity_or_force_is_caught_at_the_next_step_naming_step_grain_and_quantity") {
  auto make = [] {
    dem::SystemSettings s;
    s.threads = 1;
    dem::System<3> sys(dem::table_5_1_law<3>(), dem::table_5_1_law<3>(), dem::Domain<3>{}, s);
    for (int i = 0; i < 5; ++i) sys.add_grain(Vec<3>(0.004 * i, 0, 0), 0.75e-3, rho_s);
    sys.set_time_step(sys.auto_time_step());
    return sys;
  };
  dem::Gravity<3> g;
  {  // a velocity turned NaN between steps
    auto sys = make();
    sys.run(10, g);
    const dem::GrainId id = sys.particles().id[2];
    sys.particles().velocity[2] = Vec<3>(std::nan(""), 0, 0);
    const std::string msg = error_text([&] { sys.step(g); });
    INFO(msg);
    CHECK(msg.find("non-finite velocity") != std::string::npos);
    CHECK(msg.find("grain id " + std::to_string(id) + " ") != std::string::npos);
    CHECK(msg.find("at step 11 ") != std::string::npos);
  }
  {  // an effect's force going infinite at step 7
    auto sys = make();
    const dem::GrainId id = sys.particles().id[3];
    auto bad = dem::force_function<3>([&](const dem::Particles<3>& p, std::size_t i) {
      return (p.id[i] == id && sys.step_count() == 6) ? Vec<3>(0, 0, std::numeric_limits<double>::infinity())
                                                     : Vec<3>::Zero();
    });
    const std::string msg = error_text([&] { sys.run(20, g, bad); });
    INFO(msg);
    CHECK(msg.find("non-finite force") != std::string::npos);
    CHECK(msg.find("grain id " + std::to_string(id) + " ") != std::string::npos);
    CHECK(msg.find("at step 7 ") != std::string::npos);
    CHECK(sys.step_count() == 7);  // stopped there
  }
  {  // a head patch level that is not finite is refused naming the patch
    darcy::Flow<Cartesian<2>> flow(darcy::Grid<Cartesian<2>>::uniform(Cartesian<2>{}, {0, 0}, {1, 1}, {4, 4}));
    const auto top = flow.boundary().add_head("water", darcy::Side{1, true}, 1.0);
    const std::string msg = error_text([&] { flow.boundary().set_level(top, std::nan("")); });
    CHECK(msg.find("'water'") != std::string::npos);
    CHECK(msg.find("not finite") != std::string::npos);
  }
}

TEST_CASE("coupled_run_with_1_and_2_threads_is_bit_identical") {
  // 2D bed of 544 disks (above the DEM's 512-grain threshold for threading) in a 50 mm box,
  // Darcy-consistent drag and buoyancy, a falling water level draining through a floor defect;
  // 0.012 s with exchanges every 4 ms. Positions, velocities, spins, heads and the water level must
  // agree to the bit.
  auto run = [](int threads) {
    const double Lx = 0.05, sand = 0.014;
    dem::LinearLaw<2> law = dem::table_5_1_law<2>();
    law.normal.kn = 1e4;
    law.tangential.ks = 1e4;
    dem::SystemSettings ss;
    ss.threads = threads;
    dem::System<2> sys(law, law, dem::Domain<2>{}, ss);
    sys.walls().add_box(Vec<2>(0, 0), Vec<2>(Lx, 0.05), true);
    for (int row = 0; row < 17; ++row)
      for (int col = 0; col < 32; ++col)
        sys.add_grain(Vec<2>(0.6 * d + col * 1.02 * d + (row % 2) * 0.25 * d, 0.55 * d + row * 1.02 * d),
                      0.5 * d * (1.0 + 0.04 * std::sin(1.3 * (row * 32 + col))), rho_s);
    sys.set_time_step(sys.auto_time_step());
    darcy::Flow<Cartesian<2>> flow(darcy::Grid<Cartesian<2>>::uniform(Cartesian<2>{}, {0, 0}, {Lx, 0.03}, {10, 6}));
    const auto top = flow.boundary().add_head("water", darcy::Side{1, true}, 0.04);
    flow.boundary().add_defect("defect", darcy::Side{1, false},
                               [&](const Vec<2>& x) { return std::abs(x.x() - 0.5 * Lx) < 3e-3; });
    coupling::DarcyCoupling<Cartesian<2>>::Settings cs;
    cs.interval = 0.004;
    cs.law = {0.025, 0.4};
    cs.top_patch = top;
    cs.track_water_level = true;
    cs.water.initial_level = 0.04;
    cs.water.sand_surface = sand;
    cs.water.area = 0.01;
    cs.warn = [](const std::string&) {};
    coupling::DarcyCoupling<Cartesian<2>> fluid(flow, cs);
    dem::Gravity<2> g;
    coupling::advance(sys, fluid, 0.012, g);
    struct Out {
      std::vector<double> state;
      std::size_t steps;
    } out{{}, sys.step_count()};
    const auto& p = sys.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      out.state.push_back(static_cast<double>(p.id[i]));
      for (int a = 0; a < 2; ++a) out.state.push_back(p.position[i][a]);
      for (int a = 0; a < 2; ++a) out.state.push_back(p.velocity[i][a]);
      out.state.push_back(p.spin[i]);
    }
    for (double h : flow.head()) out.state.push_back(h);
    out.state.push_back(fluid.water().level());
    out.state.push_back(fluid.water().outflow_volume());
    return out;
  };
  const auto one = run(1), two = run(2);
  REQUIRE(one.state.size() == two.state.size());
  CHECK(one.steps == two.steps);
  std::size_t differing = 0;
  for (std::size_t k = 0; k < one.state.size(); ++k)
    if (std::memcmp(&one.state[k], &two.state[k], sizeof(double)) != 0) ++differing;
  MESSAGE("1 vs 2 threads: ", one.steps, " steps, ", one.state.size(), " values compared, ", differing, " differ");
  CHECK(differing == 0);
}
