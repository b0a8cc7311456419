// Contact laws: restitution of a normal impact, the damping conversions, Hertz scaling.
#include <doctest/doctest.h>

#include <cmath>

#include "sinkhole/dem.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;

namespace {

// Two equal grains approach head-on at +-v0 with no gravity; returns the rebound speed ratio.
template <int Dim>
double two_grain_restitution(double e_set) {
  LinearLaw<Dim> law = table_5_1_law<Dim>();
  law.normal.damping = ViscousDamping::restitution(e_set);
  SystemSettings s;
  s.local_damping = 0.0;
  s.threads = 1;
  System<Dim> sys(law, law, Domain<Dim>{}, s);
  const double r = 0.75e-3, v0 = 0.1;
  Vec<Dim> x1 = Vec<Dim>::Zero(), x2 = Vec<Dim>::Zero();
  x1[0] = -r - 1e-5;
  x2[0] = r + 1e-5;
  Vec<Dim> v1 = Vec<Dim>::Zero(), v2 = Vec<Dim>::Zero();
  v1[0] = v0;
  v2[0] = -v0;
  sys.add_grain(x1, r, 2650.0, v1);
  sys.add_grain(x2, r, 2650.0, v2);
  sys.set_time_step(0.02 * sys.stability_limit());
  for (int k = 0; k < 200000; ++k) {
    sys.step();
    const auto& p = sys.particles();
    const double gap = std::abs(p.position[0][0] - p.position[1][0]) - 2 * r;
    if (gap > 2e-5) break;
  }
  const auto& p = sys.particles();
  return std::abs(p.velocity[0][0] - p.velocity[1][0]) / (2 * v0);
}

}  // namespace

TEST_CASE("normal_impact_restitution_equals_set_coefficient_2d_and_3d") {
  for (double e : {0.3, 0.5, 0.8, 0.95}) {
    CHECK(two_grain_restitution<2>(e) == doctest::Approx(e).epsilon(0.01));
    CHECK(two_grain_restitution<3>(e) == doctest::Approx(e).epsilon(0.01));
  }
}

TEST_CASE("peers_damping_rate_is_restitution_one_half") {
  // shared/peers: gamma = 2.81605e6 1/s, kn = 1e8 N/m, d = 1.5 mm, rho = 2650 kg/m^3 -> e = 0.5
  const double m = 2650.0 * sphere_volume(0.75e-3);
  const double e = restitution_for_damping_rate(2.81605e6, 1e8, 0.5 * m);
  CHECK(e == doctest::Approx(0.5).epsilon(1e-3));
  CHECK(damping_rate_for_restitution(e, 1e8, 0.5 * m) == doctest::Approx(2.81605e6).epsilon(1e-6));
}

TEST_CASE("hertz_force_scales_with_overlap_to_the_three_halves") {
  HertzNormal h;
  h.effective_modulus = 1e9;
  ContactKinematics<3> k{};
  k.n = Vec<3>::UnitX();
  k.r_eff = 0.5e-3;
  k.m_eff = 1e-6;
  k.vn = 0.0;
  EnergyTally e;
  double dashpot = 0.0;
  k.overlap = 1e-6;
  const double f1 = h.force<true>(k, 0.0, e, dashpot);
  k.overlap = 4e-6;
  const double f2 = h.force<true>(k, 0.0, e, dashpot);
  CHECK(f2 / f1 == doctest::Approx(8.0).epsilon(1e-12));
  CHECK(f1 == doctest::Approx(4.0 / 3.0 * 1e9 * std::sqrt(0.5e-3) * std::pow(1e-6, 1.5)).epsilon(1e-12));
}
