// Rolling resistance against the inclined-plane solution: a sphere (a disk in 2D, which carries a
// sphere's inertia) on a plane tilted by theta, with friction enough not to slip (tan theta < 3.5 mu).
// A fully mobilised rolling torque M = mu_r R F_n (Ai et al. 2011; the wall contact's R* = R)
// holds it while tan theta <= mu_r; above, it rolls at a = g (sin theta - mu_r cos theta) / 1.4
// (m a = m g sin theta - f, (2/5) m R a = f R - mu_r R m g cos theta). No rolling law: g sin theta / 1.4.
// Rolling without slip, the torque dissipates mu_r m g cos(theta) per metre, and the ledger closes.
#include <doctest/doctest.h>

#include <cmath>

#include "sinkhole/dem.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;

namespace {

constexpr double radius = 0.75e-3, density = 2650.0, kn = 1e5, mu = 0.5, mu_r = 0.2;

struct Roll {
  double acceleration;  // along the slope, from the velocity change over [t1, t2] (m/s^2)
  double travel;        // distance along the slope by t2 (m)
  double friction_work; // dissipated by sliding and by the rolling torque's plastic part (J)
  double work, drift;   // gravity's work and the energy balance's change over the run (J)
};

// The plane is the floor; gravity is tilted by theta instead. The grain starts at rest at its
// equilibrium overlap m g cos(theta) / kn, so there is no bounce.
template <int Dim, class Rolling>
Roll roll_down(double theta, Rolling rolling) {
  using Law = ContactLaw<Dim, LinearNormal, LinearTangential<Dim>, Rolling>;
  Law law;
  law.normal.kn = kn;
  law.normal.damping = ViscousDamping::restitution(0.5);
  law.tangential.ks = kn;
  law.tangential.mu = mu;
  law.rolling = rolling;
  SystemSettings s;
  s.local_damping = 0.0;  // PFC's local damping would resist the steady roll itself
  s.threads = 1;
  s.track_energy = true;
  System<Dim, Law> sys(law, law, Domain<Dim>{}, s);
  const Vec<Dim> up = Vec<Dim>::Unit(vertical_axis<Dim>), down_slope = Vec<Dim>::Unit(0);
  sys.add_wall(Wall<Dim>::plane(Vec<Dim>::Zero(), up));
  const double m = density * sphere_volume(radius);
  const double g = constants::gravity;
  sys.add_grain((radius - m * g * std::cos(theta) / kn) * up, radius, density);
  sys.set_time_step(sys.auto_time_step());
  Gravity<Dim> gravity(g * (std::sin(theta) * down_slope - std::cos(theta) * up));
  const double t1 = 0.02, t2 = 0.12;
  auto run_to = [&](double t) { sys.run(static_cast<std::size_t>(std::llround((t - sys.time()) / sys.time_step())), gravity); };
  sys.step(gravity);
  const double e0 = sys.energy().balance(), x0 = sys.particles().position[0].dot(down_slope);
  run_to(t1);
  const double v1 = sys.particles().velocity[0].dot(down_slope), time1 = sys.time();
  run_to(t2);
  const double v2 = sys.particles().velocity[0].dot(down_slope);
  const Energy e = sys.energy();
  return {(v2 - v1) / (sys.time() - time1), sys.particles().position[0].dot(down_slope) - x0, e.dissipated_friction,
          e.external_work, e.balance() - e0};
}

template <int Dim>
void check_inclined_plane() {
  const double g = constants::gravity;
  const double below = std::atan(0.8 * mu_r), above = std::atan(1.25 * mu_r);
  INFO("dimension " << Dim);
  {  // EPSD (type C) below the threshold: held by its rolling spring, no creep
    const Roll r = roll_down<Dim>(below, EpsdRolling<Dim>{mu_r});
    CHECK(std::abs(r.travel) < 1e-3 * radius);
    CHECK(std::abs(r.acceleration) < 1e-3 * g);
  }
  {  // no rolling law at the same slope: it rolls off at g sin(theta) / 1.4
    const Roll r = roll_down<Dim>(below, NoRolling<Dim>{});
    CHECK(r.acceleration == doctest::Approx(g * std::sin(below) / 1.4).epsilon(1e-3));
  }
  const double a_above = g * (std::sin(above) - mu_r * std::cos(above)) / 1.4;
  {  // EPSD above the threshold: the capped torque, so the analytical acceleration; rolling
     // without slip, all the friction work is the torque's: mu_r R F_n times the rotation s / R
    const Roll r = roll_down<Dim>(above, EpsdRolling<Dim>{mu_r});
    CHECK(r.acceleration == doctest::Approx(a_above).epsilon(1e-3));
    const double m = density * sphere_volume(radius);
    CHECK(r.friction_work == doctest::Approx(mu_r * m * g * std::cos(above) * r.travel).epsilon(0.01));
    CHECK(std::abs(r.drift) < 1e-3 * r.work);
  }
  {  // the constant-torque law (type A) rolling: the same torque, the same acceleration
    const Roll r = roll_down<Dim>(above, ConstantTorqueRolling<Dim>{mu_r});
    CHECK(r.acceleration == doctest::Approx(a_above).epsilon(1e-3));
  }
}

}  // namespace

TEST_CASE("rolling_resistance_holds_a_grain_on_a_slope_below_atan_mu_r_and_rolls_it_at_the_analytical_rate_above") {
  check_inclined_plane<2>();
  check_inclined_plane<3>();
}
