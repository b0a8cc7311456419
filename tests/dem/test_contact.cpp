// Contact laws: restitution of a normal impact, the damping conversions, Hertz scaling, and a
// Hertz impact against its analytical duration and energy.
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

// An undamped, frictionless Hertz impact of two equal spheres, the moving one at v0 onto one at
// rest, at time step safety * sqrt(m / S_max) (S_max = 2 E* sqrt(R* delta_max), the stiffness at
// the analytical largest overlap; System's own time step with reference_stiffness = S_max is
// 0.2 of it). Returns the steps in contact times dt against the analytical duration, and the
// relative change of the energy over the impact.
struct HertzImpact {
  double duration_ratio, energy_error;
};
HertzImpact hertz_impact(double safety, double entry_phase) {
  const double r = 0.75e-3, v0 = 0.5, m = 2650.0 * sphere_volume(r);
  const HertzMindlinMaterial mat = hertz_mindlin_material(7e10, 0.25);  // quartz
  const double m_eff = 0.5 * m, r_eff = 0.5 * r;
  // Johnson, Contact Mechanics, Sec. 11.4: delta_max = (15 m* v0^2 / (16 E* sqrt(R*)))^(2/5),
  // duration 2.9432 delta_max / v0
  const double delta_max = std::pow(15.0 * m_eff * v0 * v0 / (16.0 * mat.effective_modulus * std::sqrt(r_eff)), 0.4);
  const double duration = 2.9432 * delta_max / v0;
  HertzMindlinLaw<3> law;
  law.normal.effective_modulus = mat.effective_modulus;
  law.normal.reference_stiffness = law.normal.stiffness_at(r_eff, delta_max);
  law.tangential.effective_shear_modulus = mat.effective_shear_modulus;
  law.tangential.mu = 0.0;
  SystemSettings s;
  s.local_damping = 0.0;
  s.threads = 1;
  s.track_energy = true;
  System<3, HertzMindlinLaw<3>> sys(law, law, Domain<3>{}, s);
  const double dt = safety * std::sqrt(m / law.normal.reference_stiffness);
  sys.add_grain(Vec<3>::Zero(), r, 2650.0);
  sys.add_grain(Vec<3>(2 * r + v0 * dt * (2.0 + entry_phase), 0, 0), r, 2650.0, Vec<3>(-v0, 0, 0));
  sys.set_time_step(dt);
  sys.step();
  const double e0 = sys.energy().balance();
  std::size_t in_contact = 0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(3.0 * duration / dt) + 10; ++k) {
    sys.step();
    in_contact += sys.contact_count();
  }
  CHECK(sys.contact_count() == 0);
  return {static_cast<double>(in_contact) * dt / duration, std::abs(sys.energy().balance() - e0) / e0};
}

}  // namespace

TEST_CASE("hertz_impact_lasts_the_analytical_duration_and_keeps_its_energy") {
  // duration: to the step's resolution (safety 0.01: about 1/500 of the impact)
  const HertzImpact fine = hertz_impact(0.01, 0.5);
  MESSAGE("Hertz impact at safety 0.01: duration / analytical ", fine.duration_ratio, ", energy error ", fine.energy_error);
  CHECK(fine.duration_ratio == doctest::Approx(1.0).epsilon(5e-3));
  // energy: the force has no kink at the contact's edges (F ~ delta^1.5, against the linear
  // law's jump in slope), so plain velocity Verlet keeps an impact's energy without the linear
  // law's edge correction: below 1e-3 at System's own step (safety 0.2 of sqrt(m / S_max)),
  // and falling as dt^2 below it (observed order: the least-squares slope over seven steps,
  // each error averaged over 32 entry phases, since where the edges fall between steps aliases)
  auto mean_error = [](double safety) {
    double sum = 0.0;
    for (int t = 0; t < 32; ++t) sum += hertz_impact(safety, (t + 0.5) / 32).energy_error;
    return sum / 32;
  };
  const double safeties[7] = {0.2, 0.14, 0.1, 0.07, 0.05, 0.035, 0.025};
  double lx[7], ly[7], mx = 0.0, my = 0.0;
  for (int k = 0; k < 7; ++k) {
    const double e = mean_error(safeties[k]);
    MESSAGE("Hertz impact energy error at safety ", safeties[k], ": ", e);
    if (k == 0) CHECK(e < 1e-3);
    lx[k] = std::log(safeties[k]);
    ly[k] = std::log(e);
    mx += lx[k] / 7;
    my += ly[k] / 7;
  }
  double sxy = 0.0, sxx = 0.0;
  for (int k = 0; k < 7; ++k) {
    sxy += (lx[k] - mx) * (ly[k] - my);
    sxx += (lx[k] - mx) * (lx[k] - mx);
  }
  MESSAGE("observed order ", sxy / sxx);
  CHECK(std::abs(sxy / sxx - 2.0) < 0.3);
}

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
