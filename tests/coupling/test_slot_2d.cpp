// slot-2d-14T (Ch. 7, Run 2D-14_T): the built-in scene file on the Polar grid around the pipe,
// (and with darcy.flow_law = "forchheimer": the first exchange is the uniform bed's Forchheimer
// solve, far below Darcy's inflow)
// with softer contacts (kn = ks = 1e5 N/m: overlaps under 0.3% of d at 0.5 m/s) so that one
// coupling interval takes seconds.
//  - the first exchange: the packed bed's porosity map gives the water inflow Q_w of a bed of
//    uniform k0 on the same grid (the bed sits at n0 = 0.40 on average), the slot is the only
//    outflow (mass balance of the solve), and the seepage pulls the bed down towards the pipe;
//  - one interval: grains are lost through the slot only (none inside the pipe remain), the grain
//    ledger closes, and the reservoir falls by exactly the water the slot took (Eq. 3.6).
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <sinkhole/scene/scene.hpp>
#include <sinkhole/scene/schema.hpp>

namespace {
using namespace sinkhole;
using Slot2d = scene::Scene<2, Polar, scene::Gravity, scene::Walls, scene::DarcyFlow<>, scene::Buoyancy, scene::Supply,
                            scene::WaterLevel>;

scene::Config slot_2d_config(bool forchheimer = false) {
  std::ifstream f(SINKHOLE_SOURCE_DIR "/examples/sinkhole-run/scenes/slot-2d-14T.toml");
  REQUIRE(f.good());
  std::stringstream ss;
  ss << f.rdbuf();
  std::string text = ss.str();
  for (const std::string key : {"normal_stiffness = \"1e8 N/m\"", "shear_stiffness = \"1e8 N/m\""}) {
    const auto at = text.find(key);
    REQUIRE(at != std::string::npos);
    text.replace(at, key.size(), key.substr(0, key.find('"')) + "\"1e5 N/m\"");
  }
  if (forchheimer) {
    const std::string key = "interval = \"0.01 s\"";
    const auto at = text.find(key);
    REQUIRE(at != std::string::npos);
    text.insert(at + key.size(), "\nflow_law = \"forchheimer\"");
  }
  return scene::load_scene_config(text, "slot-2d-14T.toml");
}
}  // namespace

TEST_CASE("slot_2d_14T_polar_scene_matches_a_uniform_bed_drains_the_reservoir_and_keeps_the_ledger") {
  Slot2d s(slot_2d_config());
  auto& fluid = s.effect<scene::DarcyFlow<>>();
  const auto& r0 = fluid.coupling().last_exchange();
  const double q0 = r0.defect_flow;

  // the same grid, BCs and solver with a uniform k0 (no grains)
  const auto& grid = fluid.flow().grid();
  darcy::Flow<Polar> uniform(grid, 0.074);
  const auto& slot = fluid.flow().boundary().patch(fluid.defect_patch());
  uniform.boundary().add_head("water", darcy::Side{0, true}, 0.45);
  const double half = std::asin(0.5 * 0.009 / 0.025);
  const auto d_uni = uniform.boundary().add_defect("slot", darcy::Side{0, false}, [&](const Vec<2>& x) {
    return std::abs(std::atan2(x[1], x[0] - 0.06) - 0.5 * constants::pi) < half;
  });
  REQUIRE(uniform.boundary().patch(d_uni).cells.size() == slot.cells.size());
  darcy::SolverOptions o;
  o.tolerance = 1e-12;
  uniform.solve_steady(o);
  const double q_uniform = uniform.patch_outflow(d_uni);
  MESSAGE("slot-2d-14T: " << s.system().size() << " grains, grid " << grid.cells(0) << " x " << grid.cells(1)
                          << ", first exchange Q_w = " << q0 << " m^2/s (uniform k0: " << q_uniform
                          << "), max pore Re " << r0.max_reynolds << ", bed porosity " << r0.porosity_min << " .. "
                          << r0.porosity_max);
  CHECK(q0 > 0.0);
  CHECK(std::abs(q0 / q_uniform - 1.0) < 0.15);
  // the slot takes what the surface gives, to the solve's tolerance (darcy.tolerance 1e-10)
  CHECK(std::abs(fluid.flow().patch_outflow(fluid.defect_patch()) + fluid.flow().patch_outflow(0)) < 1e-6 * q0);
  CHECK(r0.total_drag.y() < 0.0);

  const double level0 = s.water_level();
  CHECK(level0 == doctest::Approx(0.45));
  s.advance(0.0101);  // past the second exchange at t = 0.01 s
  const auto ledger = s.effect<scene::Supply>().layer->ledger(s.system());
  const double lost = s.water_volume();
  MESSAGE("after " << s.time() << " s: " << s.grains_lost() << " grains lost, sand " << s.sand_volume()
                   << " m^2, water " << lost << " m^2, level " << s.water_level() << " m");
  CHECK(s.grains_lost() > 0);
  CHECK(ledger.balanced());
  CHECK(ledger.volume_error() < 1e-12);
  // Eq. 3.6 over the 0.5 m^2 (per m) reservoir: the level fell by the water lost
  CHECK(std::abs((level0 - s.water_level()) * 0.5 - lost) < 1e-9 * lost);
  // nothing stays inside the pipe, and every grain lost left through the slot at the crown
  for (const auto& x : s.system().particles().position) CHECK((x - Vec<2>(0.06, 0.0)).norm() > 0.025);
  for (const auto& e : s.system().erosion_log()) CHECK(std::abs(e.position[0] - 0.06) < 0.0045 + 0.002);
}

TEST_CASE("slot_2d_14T_with_the_forchheimer_law_takes_the_uniform_beds_forchheimer_inflow") {
  Slot2d s(slot_2d_config(true));
  auto& fluid = s.effect<scene::DarcyFlow<>>();
  REQUIRE(fluid.coupling().settings().forchheimer == 1.75);
  const auto& r0 = fluid.coupling().last_exchange();
  const double q0 = r0.defect_flow;
  // the same grid with a uniform k0 and Ergun's b at n0 = 0.40, d = 1.52 mm, under both laws
  darcy::Flow<Polar> uniform(fluid.flow().grid(), 0.074);
  uniform.boundary().add_head("water", darcy::Side{0, true}, 0.45);
  const double half = std::asin(0.5 * 0.009 / 0.025);
  const auto slot = uniform.boundary().add_defect("slot", darcy::Side{0, false}, [&](const Vec<2>& x) {
    return std::abs(std::atan2(x[1], x[0] - 0.06) - 0.5 * constants::pi) < half;
  });
  uniform.set_head(0.45);
  uniform.solve_steady();
  const double q_darcy = uniform.patch_outflow(slot);
  const auto lin = uniform.fields().conductivity;
  const double n0 = coupling::porosity_3d_from_2d(0.212);
  darcy::solve_steady_forchheimer(uniform, lin, std::vector<double>(uniform.size(), darcy::ergun_inertial_coefficient(n0, 1.52e-3)));
  const double q_uniform = uniform.patch_outflow(slot);
  MESSAGE("slot-2d-14T, Forchheimer: first exchange Q_w = " << q0 << " m^2/s in " << r0.flow_passes
                                                           << " passes (uniform bed: " << q_uniform << ", Darcy's law "
                                                           << q_darcy << "), max pore Re " << r0.max_reynolds);
  CHECK(r0.flow_passes > 3);
  CHECK(std::abs(q0 / q_uniform - 1.0) < 0.15);
  CHECK(q0 < 0.3 * q_darcy);
  // the last pass's warm start already meets the preset tolerance (1e-8 relative residual): the
  // slot takes what the surface gives to about 1e-6 of the (8x smaller) inflow
  const auto& f = fluid.flow();
  CHECK(std::abs(f.patch_outflow(fluid.defect_patch()) + f.patch_outflow(0)) < 1e-5 * q0);
}
