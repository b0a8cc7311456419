#include <doctest/doctest.h>

#include <sinkhole/analytical/inflow.hpp>
#include <sinkhole/analytical/permeability.hpp>

#include "helpers.hpp"

#include <cmath>
#include <string>

using namespace sinkhole;
using namespace sinkhole::analytical;
namespace u = sinkhole::units;
using namespace analytical_test;

namespace {
const auto k_medium = u::hydraulic_conductivity::from_value(9.1e-3);  // Eq. 3.4, medium sand
}  // namespace

TEST_CASE("eq_2_1_tends_to_eq_3_3_in_the_small_opening_limit") {
  // ERRATA E2: with both heights from the pipe centre the exact solution tends to Eq. 3.3 as
  // r'/(h_s - r) -> 0; the relative gap is O((r'/h)^2), so it falls about 100x per decade
  // of r' (the 1/ln(2h/r') part of the gap makes the first decades slower).
  double previous_gap = 1.0;
  for (double D : {200.0, 20.0, 2.0, 0.2}) {
    const SlotInflow2D s{k_medium, mm(25.0), mm(D), mm(250.0), mm(400.0)};
    const double exact = inflow_2d_exact(s).value(), small = inflow_2d_small_opening(s).value();
    const double gap = std::abs(exact / small - 1.0);
    CAPTURE(D);
    CHECK(gap < previous_gap);
    if (D < 100.0) CHECK(previous_gap / gap == doctest::Approx(100.0).epsilon(0.2));
    previous_gap = gap;
  }
  CHECK(previous_gap < 1e-7);
}

TEST_CASE("eq_3_3_reproduces_run_2d_1_t_and_under_predicts_run_2d_7_t") {
  // Sec. 3.3.3: Run 1_T (D = 3 mm, h_w = 400 mm, h_s = 250 mm) measured about 3,000 ml/(s m);
  // Run 7_T (D = 9 mm, h_w = 450 mm) about 9,000 ml/(s m). Pipe radius 25 mm (ERRATA E3).
  const double q1 = inflow_2d_small_opening({k_medium, mm(25.0), mm(3.0), mm(250.0), mm(400.0)}).value();
  CHECK(q1 == doctest::Approx(3.0e-3).epsilon(0.05));
  CHECK(q1 == doctest::Approx(3.1315e-3).epsilon(1e-3));  // the engine's value
  const double q7 = inflow_2d_small_opening({k_medium, mm(25.0), mm(9.0), mm(250.0), mm(450.0)}).value();
  CHECK(q7 == doctest::Approx(4.227e-3).epsilon(1e-3));  // engine; measured 9e-3 (docs)
}

TEST_CASE("slot_inflow_is_linear_in_k_and_head_and_grows_with_the_defect") {
  const SlotInflow2D base{k_medium, mm(25.0), mm(3.0), mm(250.0), mm(400.0)};
  SlotInflow2D twice_k = base;
  twice_k.conductivity = 2.0 * k_medium;
  CHECK(inflow_2d_exact(twice_k).value() == doctest::Approx(2.0 * inflow_2d_exact(base).value()));
  // Eq. 3.3 is proportional to h_w - r.
  SlotInflow2D higher = base;
  higher.water_level_above_pipe_centre = mm(775.0);  // h_w - r doubles: 375 -> 750 mm
  CHECK(inflow_2d_small_opening(higher).value() == doctest::Approx(2.0 * inflow_2d_small_opening(base).value()));
  double previous = 0.0;
  for (double D = 1.0; D <= 20.0; D += 1.0) {
    SlotInflow2D s = base;
    s.defect_width = mm(D);
    const double q = inflow_2d_exact(s).value();
    CHECK(q > previous);
    previous = q;
  }
}

TEST_CASE("eq_4_6_is_pi_r_over_2_times_eq_4_5_and_pins_run_3d_2_t") {
  // Run 3D-2T: medium sand, D = 9 mm, h_s = 150 mm, water layer 100 mm, pipe 50 mm diameter.
  const OrificeInflow3D o{k_medium, mm(25.0), mm(9.0), mm(150.0), mm(100.0)};
  const double r = equivalent_radius_3d(mm(9.0)).value();
  CHECK(r == doctest::Approx(std::sqrt(2.0 / 3.14159265358979) * 9e-3));
  CHECK(inflow_3d(o).value() == doctest::Approx(0.5 * 3.14159265358979 * r * inflow_3d_per_length(o).value()));
  const double closed = 3.14159265358979 * 3.14159265358979 * 9.1e-3 * r * (0.125 + 0.1) / (2.0 * std::log(2.0 * 0.125 / r));
  CHECK(inflow_3d(o).value() == doctest::Approx(closed));
  // ERRATA E7: as printed it gives about 20 ml/s where Ch. 4 measured about 70 ml/s.
  CHECK(inflow_3d(o).value() == doctest::Approx(2.043e-5).epsilon(2e-3));
  CHECK(70e-6 / inflow_3d(o).value() > 3.0);
}

TEST_CASE("opening_velocity_of_eq_7_13_is_eq_3_3_over_n_d") {
  // Eq. 7.13 uses Ch. 7's datums (cover above the opening, water layer above the sand); shifted
  // to the pipe-centre datum it is Eq. 3.3 divided by the opening area fraction n D.
  const double n = 0.4, cover = 0.2, layer = 0.25, r = 0.025;
  const auto v = opening_water_velocity(u::hydraulic_conductivity::from_value(0.074), n, mm(9.0),
                                        u::length::from_value(cover), u::length::from_value(layer));
  const auto q = inflow_2d_small_opening({u::hydraulic_conductivity::from_value(0.074), u::length::from_value(r), mm(9.0),
                                          u::length::from_value(r + cover), u::length::from_value(r + cover + layer)});
  CHECK(v.value() * n * 9e-3 == doctest::Approx(q.value()));
}

TEST_CASE("inflow_states_the_violated_condition") {
  CHECK(error_of([] { (void)inflow_2d_exact({k_medium, mm(25.0), mm(300.0), mm(60.0), mm(100.0)}); })
            .find("r' = D/(2 pi)") != std::string::npos);
  CHECK(error_of([] { (void)inflow_2d_exact({k_medium, mm(25.0), mm(300.0), mm(60.0), mm(100.0)}); })
            .find("must be < h_s - r") != std::string::npos);
  CHECK(error_of([] { (void)inflow_2d_small_opening({k_medium, mm(25.0), mm(3.0), mm(250.0), mm(200.0)}); })
            .find("must be >= sand height h_s") != std::string::npos);
  CHECK(error_of([] { (void)inflow_3d({k_medium, mm(25.0), mm(9.0), mm(28.0), mm(100.0)}); })
            .find("must be <= h_s - r_pipe") != std::string::npos);
  CHECK(error_of([] { (void)inflow_3d({k_medium, mm(25.0), mm(9.0), mm(150.0), mm(-1.0)}); })
            .find("water layer") != std::string::npos);
}
