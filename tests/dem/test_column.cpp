// Short variants (default suite) of the column and heap validation (validation_dem.cpp): a small
// settled column with periodic sides carries sigma_z = rho_s g (1 - n)(h_s - z) (Fig. 7.6a) within
// 10% and closes its energy balance to 1%; a small poured heap with EPSD rolling resistance
// (mu_r = 0.2) stands near 36 deg (coarse: few surface bins on each flank).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "validation_helpers.hpp"

using namespace sinkhole;
using namespace sinkhole::validation;

TEST_CASE("settled_periodic_column_stress_matches_fig_7_6a_and_energy_balance_closes") {
  ColumnSetup c;
  c.side = 4.0;
  c.height = 10.0;
  c.settle_time = 0.25;
  const ColumnResult r = settle_column(c);
  REQUIRE(r.z.size() >= 3);
  for (std::size_t k = 0; k < r.z.size(); ++k) {
    if (r.z[k] > r.surface - 3.0 * c.d) continue;  // the loose surface layer
    INFO("z = " << r.z[k] << " m: sigma " << r.sigma[k] << " Pa, Fig. 7.6a " << r.sigma_theory[k] << " Pa");
    CHECK(std::abs(r.sigma[k] / r.sigma_theory[k] - 1.0) < 0.10);
  }
  CHECK(r.porosity > 0.3);
  CHECK(r.porosity < 0.5);
  // the drop: gravity's work (ledger) equals the potential energy released, and the balance
  // kinetic + elastic + dissipated - work stays within 1% of that work
  REQUIRE(r.external_work > 0.0);
  CHECK(r.external_work == doctest::Approx(r.potential_drop).epsilon(1e-3));
  CHECK(std::abs(r.balance_drift) < 0.01 * r.external_work);
  CHECK(r.dissipated > 0.5 * r.external_work);
}

TEST_CASE("small_poured_heap_with_epsd_rolling_stands_near_36_deg") {
  // a heap of ~250 grains is noisy (one seed's flanks differ by up to 16 deg): the median of
  // three seeds' angles
  std::vector<double> angles;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    HeapSetup h;
    h.base = 18.0;
    h.depth = 3.0;
    h.pour_rate = 300.0;
    h.pour_time = 1.2;
    h.settle_time = 0.3;
    h.mu_r = 0.2;
    h.seed = seed;
    const HeapResult r = pour_heap(h);
    MESSAGE("short heap, seed " << seed << ": " << r.angle << " deg (flanks " << r.left << ", " << r.right << "), "
                                << r.grains << " grains");
    CHECK(r.grains > 100);
    angles.push_back(r.angle);
  }
  std::sort(angles.begin(), angles.end());
  CHECK(angles[1] > 28.0);
  CHECK(angles[1] < 44.0);
}
