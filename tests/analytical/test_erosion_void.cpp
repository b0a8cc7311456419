#include <doctest/doctest.h>

#include <sinkhole/analytical/erosion_void.hpp>
#include <sinkhole/analytical/permeability.hpp>

#include "helpers.hpp"

#include <cmath>
#include <string>

using namespace sinkhole;
using namespace sinkhole::analytical;
namespace u = sinkhole::units;
using namespace analytical_test;

namespace {
constexpr double pi = 3.14159265358979323846;
const auto repose = u::angle::from_value(36.0 * pi / 180.0);

// Run 3D-2T (Table 4.1): medium sand, 9 mm orifice on the crown, sand 150 mm, water layer
// 100 mm, 50 mm pipe, 500 x 300 mm box; k from Kozeny–Carman with rho g.
OrificeErosionInput run_3d_2t() {
  return {mm(0.96), mm(9.0), mm(25.0), mm(150.0), mm(100.0), 0.4, repose, mm(500.0), mm(300.0),
          kozeny_carman(mm(0.96), 0.4)};
}
// Run 2D-1_T (Table 3.2): medium sand, 3 mm slot, h_s = 250 mm, h_w = 400 mm (pipe centre).
SlotErosionInput run_2d_1t() {
  return {mm(0.96), mm(3.0), mm(25.0), mm(250.0), mm(400.0), 0.4, repose, mm(500.0),
          u::hydraulic_conductivity::from_value(9.1e-3)};
}
template <class T>
bool all_finite(const T& tl) {
  for (const auto& s : tl.series)
    if (!std::isfinite(s.time.value()) || !std::isfinite(s.water_rate.value()) || !std::isfinite(s.sand_rate.value()) ||
        !std::isfinite(s.void_height.value()))
      return false;
  return std::isfinite(tl.t_reach.value());
}
}  // namespace

TEST_CASE("full_cone_is_twice_the_printed_half_cone_and_inverts") {
  // ERRATA E5: Eq. 4.2 prints (pi/6) h^3/tan^2(phi) (1-n), half a cone.
  const double h = 0.1, t = std::tan(repose.value());
  const double printed = pi / 6.0 * h * h * h / (t * t) * 0.6;
  CHECK(void_solid_volume_3d(u::length::from_value(h), 0.4, repose).value() == doctest::Approx(2.0 * printed));
  for (auto shape : {VoidShape::cone, VoidShape::truncated}) {
    for (double hv : {0.0, 0.01, 0.1, 0.3}) {
      const auto V = void_solid_volume_3d(u::length::from_value(hv), 0.4, repose, shape, mm(25.0));
      CHECK(void_height_3d(V, 0.4, repose, shape, mm(25.0)).value() == doctest::Approx(hv));
      const auto A = void_solid_area_2d(u::length::from_value(hv), 0.4, repose, shape, mm(25.0));
      CHECK(void_height_2d(A, 0.4, repose, shape, mm(25.0)).value() == doctest::Approx(hv));
    }
  }
  // Eq. 3.7 is the inverse of Eq. 3.5.
  const auto A = u::area::from_value(0.01);
  CHECK(void_height_2d(A, 0.4, repose).value() == doctest::Approx(std::sqrt(0.01 * t / 0.6)));
}

TEST_CASE("truncated_cone_volume_equals_the_integral_of_its_cross_sections") {
  // ERRATA E6: V = (pi h/3)(R1^2 + R1 r_p + r_p^2)(1-n), R1 = r_p + h/tan(phi); checked against
  // a midpoint quadrature of pi R(z)^2 dz, R(z) = r_p + z/tan(phi).
  const double h = 0.12, rp = 0.025, t = std::tan(repose.value());
  double integral = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double z = (i + 0.5) * h / n, R = rp + z / t;
    integral += pi * R * R * h / n;
  }
  CHECK(void_solid_volume_3d(u::length::from_value(h), 0.4, repose, VoidShape::truncated, mm(25.0)).value() ==
        doctest::Approx(integral * 0.6).epsilon(1e-6));
  // r_p -> 0 gives the cone.
  CHECK(void_solid_volume_3d(u::length::from_value(h), 0.4, repose, VoidShape::truncated, mm(0.0)).value() ==
        doctest::Approx(void_solid_volume_3d(u::length::from_value(h), 0.4, repose).value()));
}

TEST_CASE("timeline_3d_run_3d_2t_reaches_the_defect_with_conserved_sand_and_water") {
  const auto in = run_3d_2t();
  const auto tl = erosion_timeline_3d(in);
  CHECK(tl.stop_reason == StopReason::void_reached_defect);
  CHECK(all_finite(tl));
  // Pinned engine value (the experiment's void reached the defect at about 100 s, Sec. 4.3.3,
  // with flows 3-4x above Eq. 4.6, ERRATA E7: recorded in docs).
  CHECK(tl.t_reach.value() == doctest::Approx(153.2).epsilon(0.01));
  const auto& last = tl.series.back();
  const double r_eq = equivalent_radius_3d(mm(9.0)).value();
  CHECK(last.sand_height_above_pipe_centre.value() == doctest::Approx(0.025 + r_eq));
  // Monotone: time and void grow, the water surface falls.
  for (std::size_t i = 1; i < tl.series.size(); ++i) {
    CHECK(tl.series[i].time.value() > tl.series[i - 1].time.value());
    CHECK(tl.series[i].void_height.value() >= tl.series[i - 1].void_height.value());
    CHECK(tl.series[i].water_surface_above_pipe_centre.value() < tl.series[i - 1].water_surface_above_pipe_centre.value());
  }
  // Sand: the eroded solid volume is the void's (Eq. 4.7); water: the drawdown times L W is the
  // water that left (Eq. 4.8), summed over the explicit steps.
  CHECK(last.eroded_solid.value() ==
        doctest::Approx(void_solid_volume_3d(last.void_height, 0.4, repose).value()).epsilon(1e-9));
  double water_out = 0.0, sand_out = 0.0;
  for (std::size_t i = 1; i < tl.series.size(); ++i) {
    const double dt = tl.series[i].time.value() - tl.series[i - 1].time.value();
    water_out += tl.series[i - 1].water_rate.value() * dt;
    sand_out += tl.series[i - 1].sand_rate.value() * dt;
  }
  CHECK(water_out == doctest::Approx((0.25 - last.water_surface_above_pipe_centre.value()) * 0.5 * 0.3).epsilon(1e-9));
  CHECK(sand_out == doctest::Approx(last.eroded_solid.value()).epsilon(1e-9));
  CHECK(tl.series.front().sand_rate.value() == doctest::Approx(tl.ratio * tl.series.front().water_rate.value()));
}

TEST_CASE("timeline_2d_converges_to_the_quadrature_of_its_rate_equation") {
  // With a very long box the drawdown vanishes and h_void obeys dA/dt = q_s(h_void) exactly, so
  // t_reach = int_0^h_stop (dA/dh) / q_s(h) dh (Simpson). Explicit Euler converges to it at first order.
  auto in = run_2d_1t();
  in.box_length = u::length::from_value(1e9);
  const double t = std::tan(repose.value()), n = 0.4, hs0 = 0.25, r = 0.025, k = 9.1e-3, hw = 0.4;
  const double r_open = 3e-3 / (2 * pi), ratio = 0.18 * std::log(3.0 / 0.96);
  const double h_stop = hs0 - r - r_open;
  auto integrand = [&](double h) {
    const double q = 2 * pi * k * (hw - r) / std::log(2 * (hs0 - h - r) / r_open);  // Eq. 3.3
    return 2.0 * (1 - n) * h / t / (ratio * q);                                    // dA/dh / q_s
  };
  const int m = 20000;
  double s = integrand(0.0) + integrand(h_stop);
  for (int i = 1; i < m; ++i) s += (i % 2 ? 4.0 : 2.0) * integrand(i * h_stop / m);
  const double t_exact = s * h_stop / (3.0 * m);
  double previous_error = 0.0;
  for (double dt : {0.4, 0.2, 0.1}) {
    in.time_step = u::time::from_value(dt);
    const auto tl = erosion_timeline_2d(in);
    CHECK(tl.stop_reason == StopReason::void_reached_defect);
    const double error = std::abs(tl.t_reach.value() - t_exact);
    if (previous_error > 0.0) CHECK(previous_error / error == doctest::Approx(2.0).epsilon(0.15));
    previous_error = error;
  }
  CHECK(previous_error / t_exact < 2e-3);
}

TEST_CASE("timeline_2d_run_2d_1t_drains_before_the_void_reaches_the_defect") {
  const auto tl = erosion_timeline_2d(run_2d_1t());
  CHECK(tl.stop_reason == StopReason::drained);
  CHECK(all_finite(tl));
  CHECK(tl.series.back().water_surface_above_pipe_centre.value() == doctest::Approx(0.25));
  CHECK(tl.series.back().void_height.value() > 0.0);
  CHECK(tl.series.back().void_height.value() < 0.25 - 0.025);
}

TEST_CASE("timeline_with_the_exact_2d_form_stops_at_the_inflow_singularity") {
  auto in = run_2d_1t();
  in.form = SlotInflowForm::exact;
  in.box_length = u::length::from_value(1e9);
  const auto tl = erosion_timeline_2d(in);
  CHECK(tl.stop_reason == StopReason::inflow_singularity);
  CHECK(all_finite(tl));
  CHECK(std::string(to_string(tl.stop_reason)) == "inflow-singularity");
}

TEST_CASE("a_truncated_void_takes_longer_to_reach_the_defect") {
  auto in = run_3d_2t();
  const double cone = erosion_timeline_3d(in).t_reach.value();
  in.shape = VoidShape::truncated;
  const auto tl = erosion_timeline_3d(in);
  CHECK(tl.t_reach.value() > cone);
}

TEST_CASE("a_jammed_defect_only_drains_water") {
  auto in = run_3d_2t();
  in.defect_size = mm(2.5);  // D/d_p = 2.6 < 3.1
  const auto tl = erosion_timeline_3d(in);
  CHECK(tl.jammed);
  CHECK(tl.stop_reason == StopReason::drained);
  CHECK(tl.series.back().void_height.value() == 0.0);
  CHECK(tl.series.back().water_surface_above_pipe_centre.value() == doctest::Approx(0.15));
}

TEST_CASE("timeline_rejects_a_state_outside_the_model") {
  auto in = run_3d_2t();
  in.water_layer_above_sand = mm(0.0);
  CHECK_THROWS_WITH_AS((void)erosion_timeline_3d(in), doctest::Contains("water layer h_w above the sand must be > 0"), Error);
  auto in2 = run_2d_1t();
  in2.water_level_above_pipe_centre = mm(200.0);
  CHECK_THROWS_WITH_AS((void)erosion_timeline_2d(in2), doctest::Contains("must be > sand height h_s"), Error);
  auto in3 = run_3d_2t();
  in3.sand_height_above_pipe_centre = mm(30.0);
  CHECK_THROWS_WITH_AS((void)erosion_timeline_3d(in3), doctest::Contains("sand cover h_s - r_pipe must be >"), Error);
  auto in4 = run_3d_2t();
  in4.time_step = u::time::from_value(1e-6);
  CHECK_THROWS_WITH_AS((void)erosion_timeline_3d(in4), doctest::Contains("too small"), Error);
}

TEST_CASE("timelines_over_random_inputs_are_finite_or_a_domain_error") {
  // A fixed-seed sweep over wide ranges (including the exact 2D form, truncated voids, tiny and
  // huge boxes): every call either throws sinkhole::Error or returns finite, monotone series.
  unsigned state = 12345u;
  auto uniform = [&](double lo, double hi) {
    state = state * 1664525u + 1013904223u;
    return lo + (hi - lo) * (state >> 8) / double(1u << 24);
  };
  int finished = 0, rejected = 0;
  for (int i = 0; i < 300; ++i) {
    const double dp = uniform(0.1e-3, 3e-3), D = dp * uniform(1.0, 60.0), rp = uniform(5e-3, 0.3);
    const double hs = rp + uniform(0.0, 0.5), water = uniform(-0.05, 0.4), n = uniform(0.2, 0.6);
    const double box = std::pow(10.0, uniform(-1.5, 2.0));
    const auto k = u::hydraulic_conductivity::from_value(std::pow(10.0, uniform(-5.0, -1.0)));
    const auto phi = u::angle::from_value(uniform(20.0, 45.0) * pi / 180.0);
    const auto shape = i % 3 == 0 ? VoidShape::truncated : VoidShape::cone;
    try {
      if (i % 2 == 0) {
        SlotErosionInput in{u::length::from_value(dp), u::length::from_value(D), u::length::from_value(rp),
                            u::length::from_value(hs), u::length::from_value(hs + water), n, phi,
                            u::length::from_value(box), k, shape};
        if (i % 4 == 0) in.form = SlotInflowForm::exact;
        const auto tl = erosion_timeline_2d(in);
        CHECK(all_finite(tl));
        CHECK(tl.series.back().sand_height_above_pipe_centre.value() >= rp);
      } else {
        const OrificeErosionInput in{u::length::from_value(dp), u::length::from_value(D), u::length::from_value(rp),
                                     u::length::from_value(hs), u::length::from_value(water), n, phi,
                                     u::length::from_value(box), u::length::from_value(box * 0.6), k, shape};
        const auto tl = erosion_timeline_3d(in);
        CHECK(all_finite(tl));
        CHECK(tl.series.back().sand_height_above_pipe_centre.value() >= rp);
      }
      ++finished;
    } catch (const Error&) {
      ++rejected;
    }
  }
  CHECK(finished > 100);
  CHECK(rejected > 10);
}
