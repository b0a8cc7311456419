#include <doctest/doctest.h>

#include <sinkhole/analytical/erosion_ratio.hpp>

#include "helpers.hpp"

#include <cmath>
#include <string>

using namespace sinkhole;
using namespace sinkhole::analytical;
namespace u = sinkhole::units;
using namespace analytical_test;

TEST_CASE("erosion_ratio_is_0_18_ln_of_defect_to_grain_over_the_fit_range") {
  for (double x : {3.1, 5.9, 9.3, 17.9, 53.6}) {
    const auto r = erosion_ratio(mm(x), mm(1.0));
    CHECK(r.ratio == doctest::Approx(0.18 * std::log(x)));
    CHECK_FALSE(r.jammed);
    CHECK_FALSE(r.extrapolated);
  }
  // Lower end of the fit against the measured ratio: 0.21 (Ch. 3) and 0.20 (Ch. 4) at D/d_p = 3.1.
  CHECK(erosion_ratio(mm(3.1), mm(1.0)).ratio == doctest::Approx(0.205).epsilon(0.03));
  // Upper end: the fit gives 0.72 where Ch. 3 measured 0.66 and Ch. 4 0.63 (recorded in docs).
  CHECK(erosion_ratio(mm(53.6), mm(1.0)).ratio == doctest::Approx(0.7166).epsilon(1e-3));
}

TEST_CASE("erosion_ratio_rises_with_defect_size_and_falls_with_grain_size") {
  double previous = 0.0;
  for (double D = 3.0; D <= 9.0; D += 1.0) {
    const double r = erosion_ratio(mm(D), mm(0.96)).ratio;
    CHECK(r > previous);
    previous = r;
  }
  CHECK(erosion_ratio(mm(9.0), mm(0.96)).ratio > erosion_ratio(mm(9.0), mm(1.52)).ratio);
}

TEST_CASE("defect_jams_below_d_over_dp_3_1_without_an_error") {
  CHECK(is_jammed(mm(3.0), mm(1.0)));
  CHECK_FALSE(is_jammed(mm(3.1), mm(1.0)));
  const auto r = erosion_ratio(mm(2.0), mm(1.0));
  CHECK(r.jammed);
  CHECK(r.ratio == 0.0);
  CHECK(r.defect_to_grain == doctest::Approx(2.0));
}

TEST_CASE("erosion_ratio_beyond_53_6_needs_extrapolation") {
  try {
    (void)erosion_ratio(mm(60.0), mm(1.0));
    FAIL("no error beyond the fit range");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("must be <= 53.6") != std::string::npos);
  }
  const auto r = erosion_ratio(mm(60.0), mm(1.0), Extrapolation::allow);
  CHECK(r.extrapolated);
  CHECK(r.ratio == doctest::Approx(0.18 * std::log(60.0)));
  CHECK_THROWS_AS((void)erosion_ratio(mm(0.0), mm(1.0)), Error);
}
