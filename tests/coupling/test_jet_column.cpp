// jet-column, short variant (label unit): a 256-grain bed with periodic sides lifts at Terzaghi's
// critical gradient i_c = (G_s - 1)(1 - n) within 5% under the Darcy-consistent closure (bisection
// on a held inlet head, see jet_column.hpp). The long variant is validation_jet_column.cpp.
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

#include "jet_column.hpp"

namespace {
void report(const char* what, const jet::Result& R) {
  std::ostringstream os;
  os << what << ": " << R.grains << " grains, bed " << R.bed_height * 1e3 << " mm, n = " << R.porosity
     << ", G_s = " << R.Gs << ": i_c = " << R.i_c << ", lift between i = " << R.i_below << " and " << R.i_above << " (i_lift / i_c = " << R.i_lift / R.i_c << "); trials (dh/dh_c, rise um, drag/W'):";
  for (const auto& t : R.trials) os << " (" << t.dh / R.dh_c << ", " << t.rise * 1e6 << ", " << t.drag_over_weight << ")";
  MESSAGE(os.str());
}
}  // namespace

TEST_CASE("jet_column_bed_lifts_at_terzaghis_critical_gradient_within_5_percent") {
  const jet::Params P;  // 4 x 4 x 8 BCC cells, kn = 1e3 N/m, holds of 0.1 s
  const auto R = jet::run(P);
  report("jet-column", R);
  REQUIRE(R.i_above > 0.0);  // bracketed: no lift at the lowest inlet head, lift at the highest
  CHECK(std::abs(R.i_lift / R.i_c - 1.0) < 0.05);
  CHECK(R.i_below <= R.i_above);
  CHECK(R.i_above - R.i_below < 0.02 * R.i_c);
}
