// Stability case 13 (issue 8): the analytical models at the edges of their domains give a finite
// value or a clear sinkhole::Error naming the condition, never NaN or inf:
//   - Guo inflow (Eq. 2.1, 3.3, 4.5-4.6) as the drain circle r' -> h_s - r;
//   - the free-fall arch (Ch. 6) as theta -> 90 deg - phi (the right side of Eq. 6.20 -> 0);
//   - the Stokes discharge (Ch. 7) as P -> 0 and P -> infinity;
//   - the jet onset (Ch. 8) as the wedge position lambda -> 1;
//   - Kozeny-Carman / porosity scaling (Eq. 3.4, Sec. 5.2.3) as n -> 0 and n -> 1.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include <sinkhole/analytical/free_fall_arch.hpp>
#include <sinkhole/analytical/inflow.hpp>
#include <sinkhole/analytical/jet_onset.hpp>
#include <sinkhole/analytical/permeability.hpp>
#include <sinkhole/analytical/stokes_discharge.hpp>

using namespace sinkhole;
using namespace sinkhole::analytical;

namespace {
units::length m(double v) { return units::length::from_value(v); }
units::hydraulic_conductivity kc(double v) { return units::hydraulic_conductivity::from_value(v); }

/// Runs f; a finite result passes, an Error must contain `needle`; anything else fails.
template <class F>
void finite_or_error(F f, const std::string& needle) {
  try {
    const double v = f();
    CHECK(std::isfinite(v));
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find(needle) != std::string::npos);
  }
}
}  // namespace

TEST_CASE("guo_inflow_is_finite_or_refused_as_the_drain_circle_reaches_the_sand_surface") {
  const double r = 0.025, hs = 0.3, h = hs - r;
  for (double hw : {hs, hs + 1e-9, 0.5, 10.0})
    for (int j = 1; j <= 17; ++j) {
      for (double sign : {-1.0, 1.0}) {
        const double r_open = h * (1.0 + sign * std::pow(10.0, -j));
        const double D = 2.0 * constants::pi * r_open;
        INFO("h_w = ", hw, " r'/(h_s - r) - 1 = ", sign * std::pow(10.0, -j));
        SlotInflow2D in{kc(1e-2), m(r), m(D), m(hs), m(hw)};
        finite_or_error([&] { return inflow_2d_exact(in).value(); }, "r'");
        finite_or_error([&] { return inflow_2d_small_opening(in).value(); }, "r'");
        // Just inside the domain the flow is positive (it diverges like 1/arccosh, but stays finite).
        if (sign < 0 && j <= 12) CHECK(inflow_2d_exact(in).value() > 0.0);
      }
    }
  // Every ulp around r' = h_s - r (where arccosh(h/r') = 0 and the bracket is 0 for h_w = h_s).
  double D = 2.0 * constants::pi * h;
  for (int i = 0; i < 8; ++i) D = std::nextafter(D, 0.0);
  for (int i = 0; i < 16; ++i, D = std::nextafter(D, 1.0)) {
    SlotInflow2D in{kc(1e-2), m(r), m(D), m(hs), m(hs)};
    finite_or_error([&] { return inflow_2d_exact(in).value(); }, "r'");
  }
  // 3D orifice: r = sqrt(2/pi) D up to the cover h_s - r_pipe (ln 2 there), and beyond.
  const double rp = 0.076;
  for (double f : {0.5, 0.9, 0.999999, 1.0, 1.000001, 2.0}) {
    const double cover = 0.3 - rp, D3 = f * cover / std::sqrt(2.0 / constants::pi);
    OrificeInflow3D in{kc(1e-2), m(rp), m(D3), m(0.3), m(0.2)};
    INFO("r / cover = ", f);
    finite_or_error([&] { return inflow_3d(in).value(); }, "must be <= h_s - r_pipe");
  }
  // Eq. 7.13 as D/(2 pi) -> h_s: ln(4 pi h_s / D) -> ln 2.
  for (double f : {0.5, 1.0, 1.0 + 1e-12, 3.0})
    finite_or_error([&] { return opening_water_velocity(kc(0.074), 0.4, m(2 * constants::pi * 0.1 * f), m(0.1), m(0.0)).value(); },
                    "must be <= sand cover");
}

TEST_CASE("free_fall_arch_is_finite_or_no_arch_as_theta_approaches_90_deg_minus_phi") {
  // Sweep the friction angle and the opening: the roots of Eq. 6.20 have theta < 90 deg - phi
  // (its right side cot(theta + phi) must stay positive), every output is finite, and the
  // "no arch" result carries a reason and zero flow.
  int arches = 0, no_arch = 0;
  for (double phi_deg = 1.0; phi_deg < 90.0; phi_deg += 4.0)
    for (double ratio : {1.0, 2.0, 3.5, 3.6, 5.0, 8.0, 20.0, 60.0, 200.0})
      for (double n : {0.0, 0.4, 0.9}) {
        FreeFallArchParams p;
        p.grain_diameter = m(2.27e-3);
        p.opening_width = m(ratio * 2.27e-3);
        p.porosity = n;
        p.friction_angle = phi_deg * units::deg;
        INFO("phi = ", phi_deg, " deg, D/d = ", ratio, ", n = ", n);
        const FreeFallArch a = free_fall_arch(p);
        if (!a.arch) {
          ++no_arch;
          CHECK(!a.reason.empty());
          CHECK(a.q_integral.value() == 0.0);
          CHECK(a.q_approx.value() == 0.0);
          continue;
        }
        ++arches;
        const double theta = a.theta.value(), phi = phi_deg * constants::pi / 180.0;
        CHECK(std::isfinite(theta));
        CHECK(theta > 0.0);
        CHECK(theta <= 0.5 * constants::pi - phi + 1e-9);
        CHECK(std::isfinite(a.M));
        CHECK(a.M > 2.0);
        CHECK(std::isfinite(a.R.value()));
        CHECK(std::isfinite(a.s0.value()));
        CHECK(a.s0.value() >= 0.0);
        CHECK(std::isfinite(a.q_integral.value()));
        CHECK(a.q_integral.value() >= 0.0);
        CHECK(std::isfinite(a.q_approx.value()));
      }
  MESSAGE("arches ", arches, ", no-arch results ", no_arch);
  CHECK(arches > 0);
  CHECK(no_arch > 0);
  FreeFallArchParams bad;
  bad.grain_diameter = m(2e-3);
  bad.opening_width = m(2e-2);
  bad.friction_angle = 90.0 * units::deg;
  CHECK_THROWS_WITH_AS(free_fall_arch(bad), doctest::Contains("friction angle"), Error);
}

TEST_CASE("stokes_fall_time_is_finite_from_p_0_to_p_huge") {
  double prev = -1.0;
  for (double P : {0.0, std::numeric_limits<double>::denorm_min(), 1e-300, 1e-100, 1e-20, 1e-10, 1e-6, 1e-3, 0.2,
                   1.0, 10.0, 1e3, 1e6, 1e10, 1e20, 1e100, 1e300, std::numeric_limits<double>::max()}) {
    INFO("P = ", P);
    const double tau = stokes_fall_time_exact(P);
    REQUIRE(std::isfinite(tau));
    CHECK(tau >= prev);  // monotone in P
    prev = tau;
    if (P > 0.0 && P < 1e-6) CHECK(tau == doctest::Approx(std::sqrt(2.0 * P)).epsilon(1e-3));  // Eq. 7.11 limit
    if (P >= 1e-3 && P <= 1e10) CHECK(tau - 1.0 + std::exp(-tau) == doctest::Approx(P).epsilon(1e-9));  // Eq. 7.6
    if (P >= 1e3) CHECK(tau == doctest::Approx(P + 1.0).epsilon(1e-12));  // P -> infinity
    CHECK(std::isfinite(stokes_fall_time_taylor(P)));
  }
  CHECK_THROWS_WITH_AS(stokes_fall_time_exact(std::numeric_limits<double>::infinity()), doctest::Contains("P"), Error);
  CHECK_THROWS_WITH_AS(stokes_fall_time_exact(-1e-300), doctest::Contains("P"), Error);
  CHECK_THROWS_AS(stokes_fall_time_exact(std::nan("")), Error);
}

TEST_CASE("stokes_discharge_is_finite_or_refused_at_extreme_water_velocities") {
  StokesDischargeParams p;
  p.grain_diameter = m(1.52e-3);
  p.opening_width = m(9e-3);
  p.arch_height = m(5e-3);
  for (double vf : {1e-300, 1e-30, 1e-9, 1e-3, 1.0, 1e3, 1e30, 1e300}) {
    INFO("v_f0 = ", vf);
    try {
      const auto r = stokes_discharge(p, vf * units::m_per_s);
      CHECK(std::isfinite(r.P));
      CHECK(std::isfinite(r.t0_exact.value()));
      CHECK(std::isfinite(r.sand_velocity.value()));
      CHECK(r.sand_velocity.value() <= vf);  // a grain never outruns the water (Eq. 7.5)
      CHECK(std::isfinite(r.sand_flow.value()));
      CHECK(std::isfinite(r.water_flow.value()));
    } catch (const Error& e) {
      CHECK(std::string(e.what()).find("P") != std::string::npos);  // P overflowed: named
    }
  }
  p.arch_height = m(0.0);  // P = 0: the grain starts at the opening
  const auto r0 = stokes_discharge(p, 0.1 * units::m_per_s);
  CHECK(r0.t0_exact.value() == 0.0);
  CHECK(r0.sand_flow.value() == 0.0);
}

TEST_CASE("jet_onset_is_finite_as_lambda_approaches_1") {
  JetOnsetParams p;
  p.grain_diameter = m(0.9e-3);
  p.inlet_width = m(0.62e-3);
  p.bed_height = m(0.1);
  p.friction_angle = 36.0 * units::deg;
  const double v1 = jet_velocity_closed_form(p, 1.0).value();
  REQUIRE(std::isfinite(v1));
  CHECK(v1 > 0.0);
  double prev = 0.0;
  for (int j = 1; j <= 16; ++j) {
    const double lambda = 1.0 - std::pow(10.0, -j);
    INFO("lambda = 1 - 1e-", j);
    const double v = jet_velocity_closed_form(p, lambda).value();
    REQUIRE(std::isfinite(v));
    if (j > 1) CHECK(v >= prev * (1 - 1e-12));  // V rises towards lambda = 1 (ERRATA E25)
    prev = v;
    finite_or_error([&] { return jet_velocity_quadrature(p, lambda).value(); }, "lambda");
  }
  CHECK(prev == doctest::Approx(v1).epsilon(1e-6));  // the limit is continuous
  const double almost = std::nextafter(1.0, 0.0);
  CHECK(std::isfinite(jet_velocity_closed_form(p, almost).value()));
  finite_or_error([&] { return jet_velocity_quadrature(p, almost).value(); }, "lambda");
  CHECK_THROWS_WITH_AS(jet_velocity_quadrature(p, 1.0), doctest::Contains("lambda"), Error);
  CHECK_THROWS_WITH_AS(jet_velocity_closed_form(p, 1.0 + 1e-15), doctest::Contains("lambda"), Error);
  const auto onset = jet_onset(p);
  CHECK(std::isfinite(onset.critical_velocity.value()));
  CHECK(std::isfinite(onset.reynolds));
  CHECK(std::isfinite(onset.froude));
}

TEST_CASE("permeability_is_finite_or_refused_as_porosity_approaches_0_and_1") {
  for (double n : {0.0, std::numeric_limits<double>::denorm_min(), 1e-300, 1e-12, 1e-6, 0.4, 1.0 - 1e-12,
                   std::nextafter(1.0, 0.0), 1.0}) {
    INFO("n = ", n);
    finite_or_error([&] { return kozeny_carman(m(1e-3), n).value(); }, "porosity");
    finite_or_error([&] { return permeability_at_porosity(kc(0.025), 0.4, n).value(); }, "porosity");
  }
}
