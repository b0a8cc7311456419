// The rotationally periodic wedge (dem/neighbor/wedge.hpp), the DEM half of the axisymmetric
// variant: its pair lists equal a brute-force image search, a grain leaving one side comes back
// through the other with its velocity turned, and a wedge evolves exactly as the full circle of
// rotated copies it stands for, with the angular momentum about its axis conserved.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sinkhole/dem.hpp"
#include "helpers.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;
using namespace dem_test;

namespace wedge_test {

using V3 = Vec<3>;

// Grains at random in the sector [0, angle) of radii [r_in, r_out] about the axis (x, y) = (a, b),
// at least `gap` apart (centre distance 2 r + gap; negative: overlapping allowed), speed `speed`.
struct Cloud {
  std::vector<V3> x, v;
  std::vector<double> radius;
};

Cloud cloud(double angle, double r_in, double r_out, double height, std::size_t n, double gap, double speed,
            unsigned seed, double a = 0.0, double b = 0.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Cloud c;
  for (std::size_t tries = 0; c.x.size() < n && tries < 200 * n; ++tries) {
    const double rr = std::sqrt(r_in * r_in + (r_out * r_out - r_in * r_in) * u(rng));
    const double phi = angle * u(rng);
    const V3 x{a + rr * std::cos(phi), b + rr * std::sin(phi), height * u(rng)};
    const double ri = r * (0.7 + 0.3 * u(rng));
    bool ok = true;
    const Wedge w{angle, a, b};
    for (std::size_t k = 0; k < c.x.size() && ok; ++k)
      for (int s = -1; s <= 1; ++s)
        if ((x - w.rotate_point(c.x[k], s)).norm() < ri + c.radius[k] + gap) ok = false;
    if (!ok) continue;
    c.x.push_back(x);
    c.radius.push_back(ri);
    c.v.push_back(speed * V3{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5});
  }
  REQUIRE(c.x.size() == n);
  return c;
}

// Brute force: every (real i, imaged j) with |x_i - R(-angle) x_j| < r_i + r_j + skin.
std::vector<std::pair<GrainId, GrainId>> brute_cross(const Particles<3>& p, const Wedge& w, double skin) {
  std::vector<std::pair<GrainId, GrainId>> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j) {
      const double rc = p.radius[i] + p.radius[j] + skin;
      if ((p.position[i] - w.rotate_point(p.position[j], -1)).squaredNorm() < rc * rc)
        out.emplace_back(p.id[i], p.id[j]);
    }
  std::sort(out.begin(), out.end());
  return out;
}

// Angular momentum about the vertical axis through (a, b).
double angular_momentum_z(const Particles<3>& p, double a, double b) {
  double L = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const V3 u{p.position[i][0] - a, p.position[i][1] - b, 0.0};
    L += p.mass[i] * (u[0] * p.velocity[i][1] - u[1] * p.velocity[i][0]) + p.spin[i][2] / p.inv_inertia[i];
  }
  return L;
}

}  // namespace wedge_test

using namespace wedge_test;

TEST_CASE("wedge_pairs_equal_a_brute_force_image_search_for_60_90_and_120_degree_wedges") {
  for (double deg_angle : {60.0, 90.0, 120.0}) {
    const double angle = deg_angle * deg;
    const double a = 0.003, b = -0.002;  // an axis off the origin
    const auto c = cloud(angle, 0.0, 8e-3, 6e-3, 150, -0.5 * r, 0.0, 5, a, b);
    System<3> sys(table_5_1_law<3>(), table_5_1_law<3>(), Domain<3>::wedge_about(angle, a, b), undamped());
    for (std::size_t k = 0; k < c.x.size(); ++k) sys.add_grain(c.x[k], c.radius[k], 2650.0);
    sys.rebuild();
    const auto& p = sys.particles();
    const auto listed = sys.neighbor_list().cross_id_pairs(p);
    const auto brute = brute_cross(p, Wedge{angle, a, b}, sys.settings().skin);
    INFO("wedge ", deg_angle, " deg: ", listed.size(), " listed, ", brute.size(), " by brute force");
    CHECK(!brute.empty());
    CHECK(listed == brute);
    bool self = false;
    for (const auto& pr : brute) self = self || pr.first == pr.second;
    CHECK(self);  // grains near the axis touch their own images
    // the ordinary pairs are those of an open domain
    CHECK(sys.neighbor_list().id_pairs(p) == brute_force_pairs(p, Domain<3>::open(), sys.settings().skin));
  }
}

TEST_CASE("a_grain_leaving_a_wedge_side_reenters_through_the_other_with_its_velocity_turned") {
  const double angle = 90.0 * deg;
  System<3> sys(table_5_1_law<3>(), table_5_1_law<3>(), Domain<3>::wedge_about(angle, 0.0, 0.0), undamped());
  // at phi = 2 deg, 5 mm from the axis, moving in -y (out through the side phi = 0), spinning
  sys.add_grain(V3{5e-3 * std::cos(2 * deg), 5e-3 * std::sin(2 * deg), 1e-3}, r, 2650.0, V3{0.1, -1.0, 0.0});
  sys.particles().spin[0] = V3{3.0, 0.0, 1.0};
  sys.set_time_step(sys.auto_time_step());
  sys.run(static_cast<std::size_t>(0.5e-3 / sys.time_step()));  // 0.5 mm: across the side
  sys.rebuild();
  const auto& p = sys.particles();
  const double phi = std::atan2(p.position[0][1], p.position[0][0]);
  INFO("phi = ", phi / deg, " deg");
  CHECK(phi > 80.0 * deg);
  CHECK(phi < angle);
  // v = (0.1, -1, 0) turned by +90 deg = (1, 0.1, 0); spin (3, 0, 1) -> (0, 3, 1)
  CHECK(p.velocity[0][0] == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(p.velocity[0][1] == doctest::Approx(0.1).epsilon(1e-12));
  CHECK(p.spin[0][0] == doctest::Approx(0.0).scale(1.0).epsilon(1e-12));
  CHECK(p.spin[0][1] == doctest::Approx(3.0).epsilon(1e-12));
  CHECK(std::hypot(p.position[0][0], p.position[0][1]) == doctest::Approx(std::hypot(5e-3 * std::cos(2 * deg) + 0.05e-3, 5e-3 * std::sin(2 * deg) - 0.5e-3)).epsilon(1e-3));
}

TEST_CASE("a_wedge_evolves_as_the_full_circle_of_its_rotated_copies") {
  // 90 deg wedge of 100 colliding grains (friction on, no damping) vs the full circle of 400:
  // each wedge grain follows one of its four copies; grains stay 3 mm from the axis, where
  // images two wedge angles away (not listed) cannot touch.
  const double angle = 90.0 * deg;
  const auto c = cloud(angle, 3e-3, 9e-3, 6e-3, 100, 0.02 * r, 3.0, 21);
  const std::size_t n = c.x.size();
  const Wedge w{angle, 0.0, 0.0};
  LinearLaw<3> law = table_5_1_law<3>();
  law.normal.kn = law.tangential.ks = 1e5;  // a 30x longer step: the grains cross the sides
  System<3> wedge_sys(law, law, Domain<3>::wedge_about(angle, 0.0, 0.0), undamped());
  System<3> full(law, law, Domain<3>::open(), undamped());
  for (std::size_t k = 0; k < n; ++k) wedge_sys.add_grain(c.x[k], c.radius[k], 2650.0, c.v[k]);
  for (int q = 0; q < 4; ++q)
    for (std::size_t k = 0; k < n; ++k)
      full.add_grain(w.rotate_point(c.x[k], q), c.radius[k], 2650.0, w.rotate_vector(c.v[k], q));
  const double dt = wedge_sys.auto_time_step();
  wedge_sys.set_time_step(dt);
  full.set_time_step(dt);
  std::size_t cross_seen = 0, contacts_seen = 0;  // summed over 200 samples
  for (int block = 0; block < 200; ++block) {
    wedge_sys.run(20);
    full.run(20);
    cross_seen += wedge_sys.neighbor_list().cross_i.size();
    contacts_seen += wedge_sys.contact_count();
  }
  wedge_sys.rebuild();  // every grain back in the sector
  const auto& pw = wedge_sys.particles();
  const auto& pf = full.particles();
  double worst_x = 0.0, worst_v = 0.0;
  for (std::size_t i = 0; i < pw.size(); ++i) {
    const GrainId g = pw.id[i];
    double best = 1.0, best_v = 1.0;
    for (int q = 0; q < 4; ++q) {
      const std::size_t f = pf.index_of(g + static_cast<GrainId>(q * n));
      const int k = w.sector(pf.position[f]);
      const double dx = (pw.position[i] - w.rotate_point(pf.position[f], -k)).norm();
      if (dx < best) {
        best = dx;
        best_v = (pw.velocity[i] - w.rotate_vector(pf.velocity[f], -k)).norm();
      }
    }
    worst_x = std::max(worst_x, best);
    worst_v = std::max(worst_v, best_v);
  }
  INFO("after 4000 steps: worst position gap ", worst_x, " m, velocity gap ", worst_v, " m/s; ", cross_seen,
       " wedge pairs and ", contacts_seen, " contacts in 200 samples");
  CHECK(cross_seen > 100);  // pairs across the sides all along
  CHECK(contacts_seen > 100);
  CHECK(worst_x < 1e-9);        // grains of 0.5-0.75 mm, moving about 1 mm over the run
  CHECK(worst_v < 1e-6);
}

TEST_CASE("a_frictionless_wedge_conserves_angular_momentum_about_its_axis") {
  // Central forces only (mu = 0): with no wall, L_z about the axis is a constant of the motion;
  // an image force turned the wrong way would break it at the first contact across a side.
  const double angle = 60.0 * deg;
  const auto c = cloud(angle, 2e-3, 9e-3, 6e-3, 80, 0.02 * r, 3.0, 8);
  LinearLaw<3> law = table_5_1_law<3>();
  law.normal.kn = law.tangential.ks = 1e5;
  law.tangential.mu = 0.0;
  System<3> sys(law, law, Domain<3>::wedge_about(angle, 0.0, 0.0), undamped());
  for (std::size_t k = 0; k < c.x.size(); ++k) sys.add_grain(c.x[k], c.radius[k], 2650.0, c.v[k]);
  sys.set_time_step(sys.auto_time_step());
  const double L0 = angular_momentum_z(sys.particles(), 0.0, 0.0);
  std::size_t cross_seen = 0;  // wedge pairs summed over 200 samples
  for (int block = 0; block < 200; ++block) {
    sys.run(20);
    cross_seen += sys.neighbor_list().cross_i.size();
  }
  const double L1 = angular_momentum_z(sys.particles(), 0.0, 0.0);
  INFO("L_z ", L0, " -> ", L1, " kg m^2/s; ", cross_seen, " wedge pairs in 200 samples");
  CHECK(cross_seen > 100);
  CHECK(std::abs(L1 - L0) <= 1e-10 * std::abs(L0));
}

TEST_CASE("wedge_domains_refuse_angles_above_120_degrees_and_periodic_horizontals") {
  CHECK_THROWS_WITH_AS(Domain<3>::wedge_about(150.0 * deg, 0.0, 0.0),
                       doctest::Contains("(0, 120] deg"), sinkhole::Error);
  Domain<3> d = Domain<3>::box(V3::Zero(), V3::Constant(0.01), {true, false, false});
  d.wedge = Wedge{90.0 * deg, 0.0, 0.0};
  CHECK_THROWS_WITH_AS(d.validate(), doctest::Contains("periodic in a horizontal direction"), sinkhole::Error);
  CHECK_THROWS_WITH_AS(Domain<2>::wedge_about(90.0 * deg, 0.0, 0.0), doctest::Contains("needs 3D"), sinkhole::Error);
}

TEST_CASE("a_wedge_restored_from_its_saved_contacts_continues_as_the_original") {
  // A checkpoint's path (scene.hpp): the contacts saved by id seed the lists of a fresh system
  // holding the same grains; its rebuild wraps grains that left the wedge and turns their
  // histories. Friction on, so a lost or unturned spring would show in the trajectories.
  const double angle = 90.0 * deg;
  const auto c = cloud(angle, 3e-3, 9e-3, 6e-3, 100, 0.02 * r, 3.0, 21);
  LinearLaw<3> law = table_5_1_law<3>();
  law.normal.kn = law.tangential.ks = 1e5;
  const auto dom = Domain<3>::wedge_about(angle, 0.0, 0.0);
  System<3> a(law, law, dom, undamped());
  for (std::size_t k = 0; k < c.x.size(); ++k) a.add_grain(c.x[k], c.radius[k], 2650.0, c.v[k]);
  a.set_time_step(a.auto_time_step());
  a.run(1500);
  using Saved = NeighborList<3, LinearLaw<3>::History>::SavedContact;
  std::vector<Saved> pairs, cross, walls;
  const auto& nl = a.neighbor_list();
  const auto& pa = a.particles();
  for (std::size_t i = 0; i + 1 < nl.offset.size(); ++i)
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k)
      pairs.push_back({pa.id[i], pa.id[nl.neighbor[k]], nl.history[k]});
  std::size_t springs = 0;
  for (std::size_t k = 0; k < nl.cross_i.size(); ++k) {
    cross.push_back({pa.id[nl.cross_i[k]], pa.id[nl.cross_j[k]], nl.cross_history[k]});
    springs += nl.cross_history[k].t.squaredNorm() > 0.0;
  }
  REQUIRE(springs > 0);  // tangential springs across the sides are in the saved state
  System<3> b(law, law, dom, undamped());
  for (GrainId g = 0; g < pa.id_bound(); ++g) {
    const std::size_t i = pa.index_of(g);
    b.add_grain(pa.position[i], pa.radius[i], 2650.0, pa.velocity[i]);
    b.particles().spin[b.particles().size() - 1] = pa.spin[i];
  }
  b.set_time_step(a.time_step());
  b.neighbor_list_for_restore().seed(b.particles(), pairs, cross, walls);
  b.rebuild();
  a.run(1500);
  b.run(1500);
  a.rebuild();
  b.rebuild();
  double worst = 0.0;
  for (GrainId g = 0; g < pa.id_bound(); ++g)
    worst = std::max(worst, (a.particles().position[a.particles().index_of(g)] -
                             b.particles().position[b.particles().index_of(g)]).norm());
  INFO("worst position gap after 1500 more steps: ", worst, " m (", springs, " springs across the sides saved)");
  CHECK(worst < 1e-12);
}
