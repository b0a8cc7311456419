// Volume balances of a coupled run with erosion, a supply layer and a falling reservoir, checked
// at every coupling interval (0.01 s, Appendix B):
//  * grains: in domain + eroded = initial + supplied (counts exact, solid volumes to 1e-9);
//  * water: the steady Darcy solve conserves mass (top inflow = defect outflow), and the defect
//    outflow of each interval equals the reservoir drop plus the change in pore water (Eqs. 3.6 /
//    4.8), to 1e-9 relative -- across the moment the level falls below the sand surface.
#include <doctest/doctest.h>

#include <cmath>

#include "bed.hpp"

using namespace sinkhole;

TEST_CASE("grain_and_water_volumes_close_to_1e_9_per_coupling_interval") {
  const int m = 6, layers = 8;
  const double L = m * bed::a, H = layers * bed::a, D = 6e-3;  // floor orifice of 4 d_p
  auto law = dem::table_5_1_law<3>();
  law.normal.kn = law.tangential.ks = 1e3;  // soft: the balances do not depend on the stiffness
  dem::SystemSettings ss;
  ss.threads = 1;
  dem::System<3> sys(law, law, dem::Domain<3>::box({0, 0, 0}, {L, L, 3 * H}, {true, true, false}), ss);
  const Vec<3> centre(0.5 * L, 0.5 * L, 0.0);
  sys.add_wall(dem::Wall<3>::floor_with_orifice(0.0, centre, {dem::DefectShape::circle, D}));
  bed::bcc(m, layers, [&](const Vec<3>& x) { sys.add_grain(x, bed::r, bed::rho_s); });
  sys.set_time_step(sys.auto_time_step());
  dem::SupplyLayer<3> supply(Vec<3>(0, 0, H + 0.5e-3), Vec<3>(L, L, H + 4e-3));
  supply.start(sys);

  // Darcy: [0, L]^2 x [0, H], the reservoir on top (plan area L^2, level 3 mm above the sand at
  // the start), the orifice's floor faces at zero pressure (datum z = 0)
  darcy::Flow<Cartesian<3>> flow(darcy::Grid<Cartesian<3>>::uniform(Cartesian<3>{}, {0, 0, 0}, {L, L, H}, {6, 6, 8}));
  const auto top = flow.boundary().add_head("water", darcy::Side{2, true}, H + 3e-3);
  const auto defect = flow.boundary().add_defect(
      "orifice", darcy::Side{2, false}, [&](const Vec<3>& x) { return (x - centre).head<2>().norm() < 0.5 * D; }, 0.0);
  coupling::DarcyCoupling<Cartesian<3>>::Settings cs;
  cs.law = {0.025, 0.4};
  cs.porosity.periodic = {true, true, false};
  cs.solver.tolerance = 1e-13;
  cs.top_patch = top;
  cs.track_water_level = true;
  cs.water.initial_level = H + 3e-3;
  cs.water.sand_surface = H;
  cs.water.area = L * L;
  cs.water.sand_porosity = 0.4;
  cs.water.drain_level = 0.0;
  cs.warn = [](const std::string&) {};
  coupling::DarcyCoupling<Cartesian<3>> fluid(flow, cs);
  dem::Gravity<3> gravity;

  const auto& wl = fluid.water();
  const double stored0 = wl.stored(cs.water.initial_level, cs.water.drain_level);
  double outflow = 0.0, q_prev = 0.0, worst_grain = 0.0, worst_water = 0.0, worst_solve = 0.0;
  std::size_t intervals = 0, seen = 0;
  bool crossed = false;
  while (sys.time() < 0.3) {
    sys.step(gravity, supply, fluid);
    if (fluid.exchanges() == seen) continue;
    seen = fluid.exchanges();
    const auto& r = fluid.last_exchange();
    // grains
    const auto g = supply.ledger(sys);
    CHECK(g.balanced());
    worst_grain = std::max(worst_grain, g.volume_error());
    // the steady solve: what enters at the top leaves at the defect
    const double q_top = -flow.patch_outflow(top), q_def = flow.patch_outflow(defect);
    REQUIRE(q_def > 0.0);
    worst_solve = std::max(worst_solve, std::abs(q_top - q_def) / q_def);
    // the reservoir: sum of Q dt over the intervals = stored(initial) - stored(now)
    if (r.index > 0) {
      outflow += q_prev * r.interval;
      const double step_volume = q_prev * r.interval;
      worst_water = std::max(worst_water, std::abs(outflow - (stored0 - wl.stored(wl.level(), cs.water.drain_level))) / step_volume);
      CHECK(r.water_balance_error < 1e-9);
      ++intervals;
    }
    q_prev = q_def;
    crossed = crossed || wl.below_sand();
  }
  const auto g = supply.ledger(sys);
  MESSAGE(intervals << " intervals: " << g.eroded << " grains eroded, " << g.supplied << " supplied, " << supply.pending()
                    << " pending; water level " << (wl.level() - H) * 1e3 << " mm above the sand, outflow "
                    << outflow * 1e9 << " mm^3; worst relative errors: grains " << worst_grain << ", solve " << worst_solve
                    << ", reservoir (per interval's outflow) " << worst_water);
  CHECK(intervals >= 25);
  CHECK(g.eroded > 0);       // the orifice did erode ...
  CHECK(g.supplied > 0);     // ... and the supply layer re-inserted
  CHECK(crossed);            // the level reached the sand surface (pore-water storage exercised)
  CHECK(worst_grain < 1e-9);
  CHECK(worst_solve < 1e-9);
  CHECK(worst_water < 1e-9);
}
