// Short variant (default suite) of the jamming validation (validation_dem.cpp): one seed, small
// silos. A 2D slot of 10 d keeps flowing; jam statistics count seeds correctly.
#include <doctest/doctest.h>

#include "validation_helpers.hpp"

using namespace sinkhole;
using namespace sinkhole::validation;

TEST_CASE("jam_statistics_2d_slot_of_10_d_sustains_discharge") {
  SiloSetup s;
  s.width = 20.0;
  s.height = 14.0;
  s.duration = 0.2;
  std::vector<SiloBed<2>> beds;
  beds.push_back(pack_silo<2>(s));
  const JamStatistics j = jam_statistics(beds, s, 10.0);
  REQUIRE(j.sustained.size() == 1);
  CHECK(j.sustained_count() == 1);
  CHECK(j.median_sustained());
  CHECK(j.discharged[0] >= 50);
}
