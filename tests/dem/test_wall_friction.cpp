// Frictional wall contacts (Table 5.1: kn = ks = 1e8 N/m, mu = 0.5): oblique and grazing
// impacts never gain kinetic energy (a LAMMPS wall bug once gained up to 34% near 76 deg at
// mu = 0.5), on a plane, on the pipe and on a fixed grain, in 2D and 3D; a block on an incline
// slides if and only if tan(angle) > mu, and then with a = g (sin - mu cos).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "sinkhole/dem.hpp"
#include "helpers.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;
using namespace dem_test;

namespace {
constexpr double rho = 2650.0;


double kinetic(const Particles<2>& p, std::size_t i) {
  return 0.5 * p.mass[i] * p.velocity[i].squaredNorm() + 0.5 * p.inertia[i] * p.spin[i] * p.spin[i];
}
double kinetic(const Particles<3>& p, std::size_t i) {
  return 0.5 * p.mass[i] * p.velocity[i].squaredNorm() + 0.5 * p.inertia[i] * p.spin[i].squaredNorm();
}

enum class Target { plane, pipe, fixed_grain };

// A grain hits the target at `angle` from the surface normal with speed 1 m/s (and, if `spin`,
// a back-spin of 1/r rad/s); returns KE_after / KE_before - 1 once it has left the contact.
// The incidence plane is x-z (3D: tilted by 30 deg about the normal, so that the tangential
// motion is not along an axis).
template <int Dim>
double impact_energy_gain(Target target, double angle, bool spin) {
  using VecD = Vec<Dim>;
  System<Dim> sys(table_5_1_law<Dim>(), table_5_1_law<Dim>(), Domain<Dim>{}, undamped());
  constexpr int up = Dim - 1;
  VecD t = VecD::Zero();  // unit tangent of the incidence plane
  t[0] = 1.0;
  if constexpr (Dim == 3) t = VecD(std::cos(30 * deg), std::sin(30 * deg), 0.0);
  const VecD n = VecD::Unit(up);
  const double R_pipe = 0.025;
  VecD contact_point = VecD::Zero();  // where the grain would touch the target
  switch (target) {
    case Target::plane:
      sys.add_wall(Wall<Dim>::plane(VecD::Zero(), n));
      break;
    case Target::pipe:  // the crown of a defect-free pipe (3D: axis along y)
      sys.add_wall(Wall<Dim>::pipe(VecD::Zero(), R_pipe));
      contact_point[up] = R_pipe;
      break;
    case Target::fixed_grain: {
      VecD c = VecD::Zero();
      c[up] = -r;
      sys.add_grain(c, r, rho);
      sys.particles().fix(0);
      break;
    }
  }
  const VecD dir = std::cos(angle) * (-n) + std::sin(angle) * t;  // velocity direction
  const double gap = 2e-6;                                         // m, along -dir before contact
  const VecD x0 = contact_point + r * n - (gap / std::max(std::cos(angle), 0.05)) * dir;
  const std::size_t k0 = sys.size();
  sys.add_grain(x0, r, rho, dir);
  auto& p = sys.particles();
  if (spin) {
    if constexpr (Dim == 2) p.spin[k0] = 1.0 / r;
    else p.spin[k0] = (1.0 / r) * cross3(n, t);
  }
  sys.set_time_step(sys.auto_time_step());
  const std::size_t i = p.index_of(static_cast<GrainId>(k0));
  const double e0 = kinetic(p, i);
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    sys.step();
    const std::size_t j = p.index_of(static_cast<GrainId>(k0));
    const VecD& x = p.position[j];
    double normal_gap = x[up] - r;  // plane
    if (target == Target::pipe) normal_gap = std::hypot(x[0], x[up]) - R_pipe - r;
    if (target == Target::fixed_grain) normal_gap = (x + r * n).norm() - 2 * r;
    if (normal_gap < 0.0) touched = true;
    if (touched && normal_gap > 1e-6) return kinetic(p, j) / e0 - 1.0;
  }
  FAIL("the grain never left the contact");
  return 0.0;
}

template <int Dim>
void check_no_energy_gain(Target target, const char* name) {
  for (bool spin : {false, true})
    for (double a : {0.0, 15.0, 30.0, 45.0, 60.0, 70.0, 74.0, 76.0, 78.0, 80.0, 85.0, 88.0}) {
      const double gain = impact_energy_gain<Dim>(target, a * deg, spin);
      INFO(name, " Dim=", Dim, " angle ", a, " deg, spin ", spin, ": relative KE change ", gain);
      CHECK(gain < 1e-3);
    }
}

// A rotation-locked grain (infinite moment of inertia: a block, since a free sphere would
// roll) at rest on a plane tilted by `angle`, dashpots e = 0.5; returns its displacement along
// the slope after `time` seconds. Neither the slide criterion nor the acceleration depends on
// the stiffness: kn = ks = 1e6 N/m gives a 10x longer step than Table 5.1's 1e8.
template <int Dim>
double block_slide(double angle, double time) {
  using VecD = Vec<Dim>;
  LinearLaw<Dim> law = table_5_1_law<Dim>();
  law.normal.kn = law.tangential.ks = 1e6;
  law.normal.damping = ViscousDamping::restitution(0.5);
  law.tangential.damping = ViscousDamping::restitution(0.5);
  System<Dim> sys(law, law, Domain<Dim>{}, undamped());
  constexpr int up = Dim - 1;
  VecD down_slope = VecD::Zero();  // horizontal direction of descent
  down_slope[0] = 1.0;
  if constexpr (Dim == 3) down_slope = VecD(1.0, 1.0, 0.0).normalized();  // a diagonal slope
  const VecD n = std::cos(angle) * VecD::Unit(up) - std::sin(angle) * down_slope;
  const VecD s = std::cos(angle) * down_slope + std::sin(angle) * VecD::Unit(up);  // up-slope
  sys.add_wall(Wall<Dim>::plane(VecD::Zero(), n));
  const double m = rho * sphere_volume(r);
  const double overlap = m * constants::gravity * std::cos(angle) / law.normal.kn;  // at rest
  const VecD x0 = (r - overlap) * n;
  sys.add_grain(x0, r, rho);
  auto& p = sys.particles();
  p.inv_inertia[0] = 0.0;
  sys.set_time_step(sys.auto_time_step());
  Gravity<Dim> g;
  const auto steps = static_cast<std::size_t>(time / sys.time_step());
  sys.run(steps, g);
  return -(p.position[0] - x0).dot(s);
}

template <int Dim>
void check_incline() {
  const double mu = 0.5, time = 4e-3;
  for (double ratio : {0.5, 0.9, 0.97, 1.03, 1.1, 1.5, 2.0}) {  // tan(angle) / mu
    const double angle = std::atan(ratio * mu);
    const double d = block_slide<Dim>(angle, time);
    INFO("Dim=", Dim, " tan(angle)/mu = ", ratio, ": slid ", d, " m in ", time, " s");
    if (ratio < 1.0) {
      CHECK(std::abs(d) < 1e-9);  // elastic creep of the spring only (~1e-13 m)
    } else {
      const double a = constants::gravity * (std::sin(angle) - mu * std::cos(angle));
      CHECK(d > 1e-7);
      CHECK(d == doctest::Approx(0.5 * a * time * time).epsilon(0.03));
    }
  }
}

}  // namespace

TEST_CASE("oblique_and_grazing_impacts_on_a_frictional_plane_never_gain_energy") {
  check_no_energy_gain<2>(Target::plane, "plane");
  check_no_energy_gain<3>(Target::plane, "plane");
}

TEST_CASE("oblique_and_grazing_impacts_on_the_pipe_and_a_fixed_grain_never_gain_energy") {
  check_no_energy_gain<2>(Target::pipe, "pipe");
  check_no_energy_gain<3>(Target::pipe, "pipe");
  check_no_energy_gain<2>(Target::fixed_grain, "fixed grain");
  check_no_energy_gain<3>(Target::fixed_grain, "fixed grain");
}

TEST_CASE("block_on_incline_slides_iff_tan_angle_exceeds_mu_2d_and_3d") {
  check_incline<2>();
  check_incline<3>();
}
