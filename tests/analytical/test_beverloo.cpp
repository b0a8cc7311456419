#include <doctest/doctest.h>

#include <sinkhole/analytical/beverloo.hpp>

#include "helpers.hpp"

#include <cmath>
#include <string>

using namespace sinkhole;
using namespace sinkhole::analytical;
namespace u = sinkhole::units;
using namespace analytical_test;

namespace {
const auto quartz = u::density::from_value(2650.0);
}  // namespace

TEST_CASE("beverloo_dry_rate_of_eq_5_8_is_the_thesis_0_3e_5_as_a_bulk_volume_rate") {
  // Eq. 5.8 with C = 0.264, k = 2.5, W0 = 10 mm, d_p = 1.5 mm, grain density 2650 kg/m^3,
  // n = 0.4 (Table 5.1). Sec. 5.4.2 reports 0.3e-5 m^3/s dry; ERRATA E14: that is the bulk-volume
  // rate (one significant digit); the solid-volume rate would round to 0.2e-5.
  const auto r = beverloo_orifice(mm(10.0), mm(1.5), quartz, 0.4, {0.264, 2.5});
  CHECK(r.bulk_volume_rate.value() >= 0.25e-5);
  CHECK(r.bulk_volume_rate.value() < 0.35e-5);
  CHECK(r.solid_volume_rate.value() < 0.25e-5);
  // The engine's own values.
  CHECK(r.mass_rate.value() == doctest::Approx(4.060e-3).epsilon(1e-3));
  CHECK(r.bulk_volume_rate.value() == doctest::Approx(2.554e-6).epsilon(1e-3));
  // Mass = bulk rate * bulk density = solid rate * grain density.
  CHECK(r.mass_rate.value() == doctest::Approx(r.bulk_volume_rate.value() * 2650.0 * 0.6));
  CHECK(r.mass_rate.value() == doctest::Approx(r.solid_volume_rate.value() * 2650.0));
  CHECK(r.in_stated_range);  // 0.4 mm < 1.5 mm < 10/6 mm
}

TEST_CASE("beverloo_scales_with_opening_to_2_5_in_3d_and_1_5_in_2d") {
  const BeverlooConstants no_edge{0.58, 0.0};
  const double m3 = beverloo_orifice(mm(10.0), mm(1.0), quartz, 0.4, no_edge).mass_rate.value();
  const double m3x2 = beverloo_orifice(mm(20.0), mm(1.0), quartz, 0.4, no_edge).mass_rate.value();
  CHECK(m3x2 / m3 == doctest::Approx(std::pow(2.0, 2.5)));
  const double m2 = beverloo_slot(mm(10.0), mm(1.0), quartz, 0.4, no_edge).mass_rate.value();
  const double m2x2 = beverloo_slot(mm(20.0), mm(1.0), quartz, 0.4, no_edge).mass_rate.value();
  CHECK(m2x2 / m2 == doctest::Approx(std::pow(2.0, 1.5)));
  // With the edge correction the effective opening is W0 - k d_p.
  const double with_edge = beverloo_orifice(mm(10.0), mm(1.0), quartz, 0.4).mass_rate.value();
  CHECK(with_edge == doctest::Approx(beverloo_orifice(mm(8.5), mm(1.0), quartz, 0.4, no_edge).mass_rate.value()));
}

TEST_CASE("beverloo_slot_rate_is_per_unit_width_with_named_volume_rates") {
  const auto r = beverloo_slot(mm(9.0), mm(0.96), quartz, 0.4);
  const double expected = 0.58 * 2650.0 * 0.6 * std::sqrt(9.81) * std::pow(9e-3 - 1.5 * 0.96e-3, 1.5);
  CHECK(r.mass_rate.value() == doctest::Approx(expected));
  CHECK(r.bulk_volume_rate.value() == doctest::Approx(expected / (2650.0 * 0.6)));
  CHECK(r.solid_volume_rate.value() == doctest::Approx(expected / 2650.0));
}

TEST_CASE("beverloo_rejects_an_opening_closed_by_the_edge_correction") {
  try {
    (void)beverloo_orifice(mm(3.0), mm(2.0), quartz, 0.4);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("must be > k d_p") != std::string::npos);
  }
  CHECK_THROWS_AS((void)beverloo_slot(mm(3.0), mm(1.0), quartz, 1.2), Error);
  CHECK_FALSE(beverloo_orifice(mm(3.0), mm(1.0), quartz, 0.4).in_stated_range);  // d_p > W0/6
}
