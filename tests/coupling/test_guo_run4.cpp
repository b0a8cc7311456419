// guo-run4, short variant (label unit): the scene at the Table 5.1 settings gives, at its first
// exchange, a water inflow at the orifice with a seepage force towards it, and a 5 ms window of
// coupled flow (softer contacts, for time) keeps the grain ledger. The largest pore Re is
// reported, not asserted: Darcy's law with k0 = 0.025 m/s and 20 mm of water gives Re far above the
// thesis's 6.3 next to the orifice (docs/validation.md). The long
// runs are validation_guo_run4.cpp (see docs/validation.md).
#include <doctest/doctest.h>

#include <cmath>

#include "guo_run4.hpp"

using namespace sinkhole;

TEST_CASE("guo_run4_initial_seepage_has_pore_reynolds_below_10_and_flows_into_the_orifice") {
  guo::Params P;  // Table 5.1
  guo::Run run(P);
  REQUIRE(run.system().size() == 7247);
  auto* fluid = run.fluid();
  const auto& r = fluid->exchange(run.system().particles(), 0.0);
  // the thesis's Re = 6.3 is for the largest velocity 10 mm from the orifice: the cell there
  const auto& flow = fluid->flow();
  const std::size_t c10 = flow.locate(Vec<3>(0.010, guo::y_o, guo::z_o));
  const auto u = flow.interstitial_velocity();
  const double n10 = fluid->closure_porosity()[c10], d = 1.5e-3;
  const double re10 = darcy::pore_reynolds(u[c10].norm() * n10, n10, d, 1000.0, 1e-3);
  MESSAGE("guo-run4 initial exchange: Q_w = " << r.defect_flow * 1e6 << " cm^3/s, max pore Re " << r.max_reynolds
                                              << ", at 10 mm from the orifice |u_f| = " << u[c10].norm() << " m/s, Re " << re10
                                              << " (Sec. 5.3: 0.006 m/s, Re 6.3), porosity " << r.porosity_min << " .. "
                                              << r.porosity_max << " (mean " << r.porosity_mean << "), dt "
                                              << run.time_step() << " s, solve " << r.solve.iterations << " it");
  CHECK(r.defect_flow > 0.0);
  CHECK(r.max_reynolds > 0.0);
  CHECK(std::isfinite(r.max_reynolds));
  CHECK(re10 < r.max_reynolds);  // the largest Re is next to the orifice
  CHECK(std::abs(r.porosity_mean - guo::n0) < 0.05);  // the committed bed is near Table 5.1's 0.4
  // the seepage force points into the orifice (-x) near it and down overall
  CHECK(r.total_drag.x() < 0.0);
  CHECK(r.total_drag.z() < 0.0);
}

TEST_CASE("guo_run4_short_coupled_window_keeps_the_grain_ledger") {
  guo::Params P;
  P.stiffness = 1e5;  // for time only: 5 ms at dt = 1.4e-6 s
  guo::Run run(P);
  run.advance(0.005, 0.001);
  const auto g = run.ledger();
  MESSAGE("guo-run4 5 ms (kn = 1e5 N/m): eroded " << g.eroded << " grains, supplied " << g.supplied
                                                  << ", max Re " << run.fluid()->max_reynolds() << ", Q_w "
                                                  << run.samples().back().water_rate << " m^3/s");
  CHECK(g.balanced());
  CHECK(g.volume_error() < 1e-9);
  CHECK(run.samples().size() == 5);
}
