// jet-column, long variant (label validation): a wider, taller bed (1,008 grains over 6 x 6 x 14
// BCC cells), stiffer contacts (kn = 1e4 N/m), longer holds and a finer bracket than
// test_jet_column.cpp.
#include <doctest/doctest.h>

#include <cmath>

#include "jet_column.hpp"

TEST_CASE("jet_column_long_bed_lifts_at_terzaghis_critical_gradient_within_5_percent") {
  jet::Params P;
  P.m = 6;
  P.layers = 14;
  P.stiffness = 1e4;
  P.settle = 0.3;
  P.hold = 0.15;
  P.tolerance = 0.005;
  P.interval = 0.002;
  P.lift_fraction = 0.05;
  P.cells_across = 3;
  const auto R = jet::run(P);
  MESSAGE("jet-column (long): " << R.grains << " grains, bed " << R.bed_height * 1e3 << " mm, n = " << R.porosity
                                << ": i_c = " << R.i_c << ", i_lift = " << R.i_lift << " (ratio " << R.i_lift / R.i_c
                                << ")");
  REQUIRE(R.i_above > 0.0);
  CHECK(std::abs(R.i_lift / R.i_c - 1.0) < 0.05);
}
