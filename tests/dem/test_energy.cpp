// Energy bookkeeping: without damping, plain velocity Verlet's energy error shrinks as dt^2;
// with the contact-edge correction (the default, contact_edge_factor in linear_normal.hpp) a
// head-on pair keeps its energy to rounding and a small pack stays far below 1e-3 at the
// default step; with friction, damping and gravity the balance kinetic + elastic + dissipated
// - external work closes; PFC's local damping takes alpha of the unbalanced force against the motion.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>

#include "sinkhole/dem.hpp"
#include "helpers.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;
using namespace dem_test;

namespace {
// With energy tracking System takes the per-contact law; without, the batch kernel (GCC,
// x86-64): at the contact-free instants the errors are measured at, the energy is kinetic.
SystemSettings undamped_settings(bool track) {
  SystemSettings s = undamped();
  s.track_energy = track;
  return s;
}

// Velocity Verlet's energy error in a collision comes from the contact's start and end falling
// inside a step; it depends on the phase of the collision time T_c = pi sqrt(m_eff/kn) against
// dt (aliasing). To measure the order cleanly, the steps are dt = T_c / (M + 1/2), M = 11, 22, 44
// (the worst phase; M = 11 is dt = 0.193 sqrt(m/k), just under the default 0.2), and each
// error is averaged over 16 entry phases (pair) or 16 seeds (pack).
double collision_time(double r_grain) {
  const double m = 2650.0 * sphere_volume(r_grain);
  return constants::pi * std::sqrt(0.5 * m / 1e8);
}

template <int Dim>
LinearLaw<Dim> frictionless(bool edges) {
  LinearLaw<Dim> law = table_5_1_law<Dim>();
  law.tangential.mu = 0.0;
  law.normal.edge_correction = edges;
  return law;
}

double default_step() { return 0.2 * std::sqrt(2650.0 * sphere_volume(r) / 1e8); }  // DESIGN section 5

// Relative energy change of one head-on collision, averaged over entry phases.
template <int Dim>
double pair_error(double dt, bool edges, bool track = true) {
  const int phases = 16;
  double sum = 0.0;
  for (int t = 0; t < phases; ++t) {
    System<Dim> sys(frictionless<Dim>(edges), frictionless<Dim>(edges), Domain<Dim>{}, undamped_settings(track));
    Vec<Dim> x = Vec<Dim>::Zero(), v = Vec<Dim>::Zero();
    x[0] = 2 * r + 0.5 * dt * (3.0 + (t + 0.5) / phases);  // v = 0.5 m/s: contact after 3-4 steps
    v[0] = -0.5;
    sys.add_grain(Vec<Dim>::Zero(), r, 2650.0);
    sys.add_grain(x, r, 2650.0, v);
    sys.set_time_step(dt);
    sys.step();
    const double e0 = sys.energy().balance();
    const auto steps = static_cast<std::size_t>(3.0 * collision_time(r) / dt) + 10;
    sys.run(steps);
    CHECK(sys.contact_count() == 0);
    sum += std::abs(sys.energy().balance() - e0) / e0;
  }
  return sum / phases;
}

// RMS relative energy error over the contact-free instants of a dense periodic gas of
// frictionless grains (tens of collisions), over 16 seeds.
template <int Dim>
double pack_error(double dt, bool edges, bool track = true) {
  double acc = 0.0;
  int count = 0;
  for (unsigned seed = 1; seed <= 16; ++seed) {
    const int side = Dim == 2 ? 5 : 3;
    const double spacing = 2.05 * r;
    std::array<bool, Dim> per{};
    per.fill(true);
    System<Dim> sys(frictionless<Dim>(edges), frictionless<Dim>(edges),
                    Domain<Dim>::box(Vec<Dim>::Zero(), Vec<Dim>::Constant(side * spacing), per),
                    undamped_settings(track));
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::array<int, Dim> c{};
    for (;;) {
      Vec<Dim> x, v;
      for (int a = 0; a < Dim; ++a) {
        x[a] = (c[a] + 0.5) * spacing;
        v[a] = u(rng);
      }
      sys.add_grain(x, r, 2650.0, v);
      int a = 0;
      while (a < Dim && ++c[a] >= side) { c[a] = 0; ++a; }
      if (a == Dim) break;
    }
    sys.set_time_step(dt);
    sys.step();
    const double e0 = sys.energy().balance();
    const auto steps = static_cast<std::size_t>(3e-4 / dt);
    for (std::size_t k = 0; k < steps; ++k) {
      sys.step();
      if (sys.contact_count() == 0) {
        const double e = (sys.energy().balance() - e0) / e0;
        acc += e * e;
        ++count;
      }
    }
  }
  REQUIRE(count > 0);
  return std::sqrt(acc / count);
}

template <class F>
void check_order_two(F error_at, const char* what, int dim) {
  const double tc = collision_time(r);
  const double dts[3] = {tc / 11.5, tc / 22.5, tc / 44.5};
  double e[3];
  for (int k = 0; k < 3; ++k) e[k] = error_at(dts[k]);
  // observed order: least-squares slope of ln(error) against ln(dt) over the three steps (the
  // pack's collision sequence changes with dt, so one pair of steps alone is noisy)
  double mx = 0.0, my = 0.0;
  for (int k = 0; k < 3; ++k) {
    mx += std::log(dts[k]) / 3.0;
    my += std::log(e[k]) / 3.0;
  }
  double sxy = 0.0, sxx = 0.0;
  for (int k = 0; k < 3; ++k) {
    sxy += (std::log(dts[k]) - mx) * (std::log(e[k]) - my);
    sxx += (std::log(dts[k]) - mx) * (std::log(dts[k]) - mx);
  }
  const double order = sxy / sxx;
  MESSAGE(std::string(what), " Dim=", dim, " errors ", e[0], " ", e[1], " ", e[2], " observed order ", order);
  CHECK(std::abs(order - 2.0) < 0.3);  // issue 3: order 2 +/- 0.3
  CHECK(e[1] < e[0]);
  CHECK(e[2] < e[1]);
  // bounded by the entry/exit impulse error of the trapezoidal kick: (omega dt)^2 / 8 each,
  // omega = sqrt(kn / m_eff) (relative-frame energy is at most the total energy)
  const double m = 2650.0 * sphere_volume(r);
  const double wdt = dts[0] * std::sqrt(1e8 / (0.5 * m));
  CHECK(e[0] < 0.25 * wdt * wdt);
}

}  // namespace

TEST_CASE("undamped_bouncing_pair_energy_error_shrinks_as_dt_squared_with_plain_verlet") {
  check_order_two([](double dt) { return pair_error<2>(dt, false); }, "pair", 2);
  check_order_two([](double dt) { return pair_error<3>(dt, false); }, "pair", 3);
}

TEST_CASE("undamped_small_pack_energy_error_shrinks_as_dt_squared_with_plain_verlet") {
  check_order_two([](double dt) { return pack_error<2>(dt, false); }, "pack", 2);
  check_order_two([](double dt) { return pack_error<3>(dt, false); }, "pack", 3);
}

TEST_CASE("plain_verlet_pair_energy_error_at_the_default_step") {
  // phase-averaged, at dt = 0.2 sqrt(m/k) and half of it: below 1e-3 only at half the step;
  // between these steps the error is not monotone: it depends on where the collision time
  // falls between steps (docs/dem.md), e.g. larger at safety 0.15 than at 0.2
  const double e_default = pair_error<3>(default_step(), false);
  const double e_half = pair_error<3>(0.5 * default_step(), false);
  MESSAGE("plain Verlet pair energy error: ", e_default, " at the default step, ", e_half, " at half of it");
  CHECK(e_default > 1e-3);
  CHECK(e_half < 1e-3);
  CHECK(e_half < e_default);
  for (const double safety : {0.05, 0.075, 0.125, 0.15, 0.175, 0.25})
    MESSAGE("safety ", safety, ": plain Verlet pair energy error ", pair_error<3>(safety / 0.2 * default_step(), false));
}

TEST_CASE("with_the_edge_correction_a_head_on_pair_keeps_its_energy_at_any_step") {
  // the corrected step conserves leapfrog's invariant across the contact's start and end, so
  // only rounding is left (plain Verlet: 1e-3 of the energy and more, above); per-contact law
  // (tracked) and batch kernel alike, up to steps (safety 0.7: kn dt^2 / m* = 0.98) where the
  // kernel's flag for a possible last step must reach far into the contact
  for (const double safety : {0.05, 0.1, 0.15, 0.2, 0.25, 0.5, 0.7})
    for (const bool track : {true, false}) {
      const double dt = safety / 0.2 * default_step();
      const double e2 = pair_error<2>(dt, true, track), e3 = pair_error<3>(dt, true, track);
      MESSAGE("safety ", safety, std::string(track ? " (law)" : " (kernel)"), ": corrected pair energy error ", e2, " (2D) ", e3,
              " (3D)");
      CHECK(e2 < 1e-10);
      CHECK(e3 < 1e-10);
    }
}

TEST_CASE("with_the_edge_correction_a_small_pack_stays_below_1e-3_at_the_default_step") {
  // issue 3: below 1e-3 at the default step (plain Verlet: above it, for the pair); what is left
  // comes from the normal turning during a contact and from grains touching several at once,
  // and shrinks with the step (measured: order about 4; asked: half the step < 0.3 x)
  for (const int dim : {2, 3})
    for (const bool track : {true, false}) {
      const auto err = [dim, track](double dt, bool edges) {
        return dim == 2 ? pack_error<2>(dt, edges, track) : pack_error<3>(dt, edges, track);
      };
      const double plain = err(default_step(), false), corrected = err(default_step(), true);
      const double half = err(0.5 * default_step(), true);
      MESSAGE("pack Dim=", dim, std::string(track ? " (law)" : " (kernel)"), " at the default step: plain ", plain, ", corrected ",
              corrected, " (", half, " at half the step)");
      CHECK(corrected < 1e-3);
      CHECK(corrected < 0.1 * plain);
      CHECK(half < 0.3 * corrected);  // order >= 1.74
    }
}

TEST_CASE("energy_balance_closes_with_friction_damping_and_gravity") {
  // Grains poured into a box with friction, dashpots and local damping: the sum of kinetic,
  // elastic, dissipated energy minus the work of gravity stays at its start value.
  SystemSettings s;
  s.threads = 1;
  s.track_energy = true;
  s.local_damping = 0.1;
  auto law = peers_law<2>();
  System<2> sys(law, law, Domain<2>{}, s);
  sys.walls().add_box(Vec<2>(0, 0), Vec<2>(0.012, 0.05), true);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 8; ++j)
      sys.add_grain(Vec<2>(0.001 + i * 1.6e-3 + 1e-5 * u(rng), 0.001 + j * 1.6e-3), r * (1 + 0.02 * u(rng)),
                    2650.0, Vec<2>(0.2 * u(rng), -0.3));
  sys.set_time_step(sys.auto_time_step());
  Gravity<2> g;
  sys.step(g);
  const double e0 = sys.energy().balance();
  sys.run(40000, g);
  const Energy e = sys.energy();
  INFO("friction ", e.dissipated_friction, " viscous ", e.dissipated_viscous, " local ", e.dissipated_local,
       " work ", e.external_work, " kinetic ", e.kinetic());
  CHECK(e.dissipated_friction > 0.0);
  CHECK(e.dissipated_viscous > 0.0);
  CHECK(e.dissipated_local > 0.0);
  CHECK(e.external_work > 0.0);
  // the balance closes to 1% of the energy turned over
  MESSAGE("energy balance error ", (e.balance() - e0) / (e0 + e.external_work), " of the energy turned over");
  CHECK(std::abs(e.balance() - e0) < 0.01 * (e0 + e.external_work));
}

TEST_CASE("pfc_local_damping_takes_alpha_of_the_unbalanced_force_against_the_motion") {
  // PFC's local damping F -= alpha |F| sign(v) (Table 5.1: alpha = 0.1): a grain thrown up under
  // gravity alone decelerates at (1 + alpha) g, reaches v0^2 / (2 (1 + alpha) g), then falls at
  // (1 - alpha) g, and the damping dissipates alpha m g over the whole path. Both code paths: the
  // flat vectorized loop (no energy sums) and the per-grain one (energy tracked).
  const double alpha = 0.3, v0 = 1.0, gv = constants::gravity, dt = 1e-5;
  const double t_apex = v0 / ((1 + alpha) * gv), h = v0 * v0 / (2 * (1 + alpha) * gv), fall = 0.07;
  const double z0 = 0.1;
  for (bool track : {false, true}) {
    SystemSettings s = undamped_settings(track);
    s.local_damping = alpha;
    auto law = table_5_1_law<3>();
    law.normal.kn = law.tangential.ks = 1e3;  // no contact: soft enough for the step below
    System<3> sys(law, law, Domain<3>{}, s);
    sys.add_grain(Vec<3>(0, 0, z0), 7.5e-4, 2650.0, Vec<3>(0, 0, v0));
    sys.set_time_step(dt);
    Gravity<3> g;
    double top = z0;
    const long steps = std::lround((t_apex + fall) / dt);
    for (long k = 0; k < steps; ++k) {
      sys.step(g);
      top = std::max(top, sys.particles().position[0].z());
    }
    const double t = steps * dt - t_apex;  // time since the apex
    const double z = sys.particles().position[0].z(), vz = sys.particles().velocity[0].z();
    INFO("track ", track, ": apex ", top - z0, " m (", h, "), after ", t, " s of fall: z ", z - z0, " (",
         h - 0.5 * (1 - alpha) * gv * t * t, "), v ", vz, " (", -(1 - alpha) * gv * t, ")");
    CHECK(top - z0 == doctest::Approx(h).epsilon(5e-4));
    CHECK(vz == doctest::Approx(-(1 - alpha) * gv * t).epsilon(5e-4));
    CHECK(z - z0 == doctest::Approx(h - 0.5 * (1 - alpha) * gv * t * t).epsilon(5e-4));
    if (track) {
      const double m = sys.particles().mass[0];
      CHECK(sys.energy().dissipated_local == doctest::Approx(alpha * m * gv * (2 * (top - z0) - (z - z0))).epsilon(5e-4));
    }
  }
}
