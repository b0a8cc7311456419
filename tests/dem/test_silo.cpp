// Short variants (default suite) of the silo validation (validation_dem.cpp): a 2D slot and a
// 3D orifice discharge at a steady rate of Beverloo's magnitude; a 3D orifice of 2 d jams, a 2D
// slot of 10 d does not; the Beverloo fit recovers known constants. Small silos, one seed.
#include <doctest/doctest.h>

#include <cmath>

#include "validation_helpers.hpp"
#include "sinkhole/analytical/beverloo.hpp"

using namespace sinkhole;
using namespace sinkhole::validation;

namespace {
double beverloo_3d(double D, const SiloSetup& s, double bulk_density) {
  const auto r = analytical::beverloo_orifice(units::length::from_value(D), units::length::from_value(s.d),
                                              units::density::from_value(s.density), 1.0 - bulk_density / s.density);
  return r.mass_rate.value();
}
}  // namespace

TEST_CASE("beverloo_fit_recovers_exponent_k_and_prefactor_of_exact_rates") {
  const double d = 3e-3;
  for (double beta : {1.5, 2.5}) {
    std::vector<double> D, W;
    for (double o : {5.0, 6.0, 7.0, 8.0, 9.0}) {
      D.push_back(o * d);
      W.push_back(0.7 * std::pow(o * d - 1.4 * d, beta));
    }
    const BeverlooFit f = fit_beverloo(D, W, d);
    CHECK(f.beta == doctest::Approx(beta).epsilon(0.01));
    CHECK(f.k == doctest::Approx(1.4).epsilon(0.01));
    CHECK(f.C == doctest::Approx(0.7).epsilon(0.05));
    const BeverlooFit held = fit_beverloo(D, W, d, 3.0, beta);  // the exponent held at the true one
    CHECK(held.beta == beta);
    CHECK(held.k == doctest::Approx(1.4).epsilon(0.01));
    CHECK(held.C == doctest::Approx(0.7).epsilon(0.05));
    const BeverlooFit off = fit_beverloo(D, W, d, 3.0, beta + 0.5);  // held wrong: a worse fit
    CHECK(off.rms > 10.0 * f.rms + 1e-6);
  }
  CHECK_THROWS_AS(fit_beverloo({1e-2, 2e-2}, {1.0, 2.0}, d), Error);
  CHECK_THROWS_AS(fit_beverloo({1e-2, 2e-2, 3e-2}, {1.0, -2.0, 3.0}, d), Error);
}

TEST_CASE("silo_2d_slot_discharges_steadily_and_a_3d_orifice_of_2_d_jams") {
  SiloSetup s;
  s.width = 24.0;
  s.height = 16.0;
  s.duration = 0.25;
  s.window_start = 0.06;
  s.opening = 10.0;
  const SiloBed<2> bed = pack_silo<2>(s);
  const SiloResult r = discharge_silo(bed, s);
  CHECK_FALSE(r.clogged);
  CHECK(r.steady);
  CHECK(r.rate > 0.0);
  CHECK(r.discharged_grains > 0);
  CHECK(r.mass.back() < r.initial_mass);
  CHECK(r.rate_first_half == doctest::Approx(r.rate_second_half).epsilon(0.3));

  SiloSetup j;
  j.width = 8.0;
  j.height = 6.0;
  j.duration = 0.3;
  j.opening = 2.0;
  const SiloBed<3> bed3 = pack_silo<3>(j);
  const SiloResult jam = discharge_silo(bed3, j);
  CHECK(jam.clogged);
  CHECK(jam.discharged_grains < 20);
}

TEST_CASE("silo_3d_orifice_rate_is_of_beverloo_magnitude") {
  SiloSetup s;
  s.width = 12.0;
  s.height = 8.0;
  s.duration = 0.22;
  s.window_start = 0.06;
  s.opening = 6.0;
  const SiloBed<3> bed = pack_silo<3>(s);
  const SiloResult r = discharge_silo(bed, s);
  REQUIRE_FALSE(r.clogged);
  const double bev = beverloo_3d(s.opening * s.d, s, r.bulk_density);  // C = 0.58, k = 1.5
  MESSAGE("3D D/d = 6: rate " << r.rate << " kg/s, Beverloo " << bev << " kg/s");
  CHECK(r.rate > 0.5 * bev);
  CHECK(r.rate < 1.5 * bev);
}

TEST_CASE("silo_rejects_bad_setups") {
  SiloSetup s;
  s.opening = 30.0;  // wider than the box
  CHECK_THROWS_AS(pack_silo<2>(s), Error);
  s = SiloSetup{};
  s.d = -1.0;
  CHECK_THROWS_AS(pack_silo<3>(s), Error);
  s = SiloSetup{};
  s.duration = 0.0;
  CHECK_THROWS_AS(check_setup(s), Error);
}
