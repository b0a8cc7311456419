// Porosity map grains -> cells: exact overlap, sub-sampling and the measurement sphere
// (Appendix B) against lattices of known porosity; 2D areal voidage -> 3D (Kawaguchi 1998).
#include <doctest/doctest.h>

#include <cmath>

#include <sinkhole/coupling.hpp>
#include <sinkhole/darcy/grid.hpp>

using namespace sinkhole;
using namespace sinkhole::coupling;

namespace {
constexpr double r = 0.75e-3;

// Simple cubic lattice of touching spheres (spacing a = 2r), shifted off the cell faces by an
// arbitrary fraction so that the faces of a grid of spacing 2a cut every sphere, over a periodic box.
dem::Particles<3> cubic_lattice(int m, double a) {
  dem::Particles<3> p;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) p.add(Vec<3>((i + 0.31) * a, (j + 0.17) * a, (k + 0.43) * a), r, 2650.0);
  return p;
}
}  // namespace

TEST_CASE("exact_overlap_of_a_periodic_cubic_lattice_recovers_one_minus_pi_over_6_in_every_cell") {
  const double a = 2 * r;
  const int m = 8;  // 8 spheres per axis -> 4 cells of 2a
  auto p = cubic_lattice(m, a);
  auto grid = darcy::Grid<Cartesian<3>>::uniform(Cartesian<3>{}, {0, 0, 0}, {m * a, m * a, m * a}, {4, 4, 4});
  PorositySettings<3> s;
  s.periodic = {true, true, true};
  PorosityMap<Cartesian<3>> map(grid, s);
  const auto f = map.map(p);
  const double expected = 1.0 - constants::pi / 6.0;
  for (double n : f.porosity) CHECK(n == doctest::Approx(expected).epsilon(1e-11).scale(0));
  // every cell holds 8 centres (by-centre volumes)
  for (double v : f.solid_by_centre) CHECK(v == doctest::Approx(8 * dem::sphere_volume(r)).epsilon(1e-12).scale(0));
  CHECK(f.grains_outside == 0);
}

TEST_CASE("exact_map_on_two_threads_equals_one_thread_bit_for_bit_and_conserves_the_solid") {
  // 512 spheres (above the parallel threshold) of the periodic lattice, some crossing the box's
  // sides (images), plus one outside the grid: the solid is added in grain order whatever the
  // thread count, and the total is the grains' volume
  const double a = 2 * r;
  const int m = 8;
  auto p = cubic_lattice(m, a);
  p.add(Vec<3>(-5 * a, 0.5 * a, 0.5 * a), r, 2650.0);  // outside every cell
  auto grid = darcy::Grid<Cartesian<3>>::uniform(Cartesian<3>{}, {0, 0, 0}, {m * a, m * a, m * a}, {5, 6, 7});
  PorositySettings<3> s;
  s.periodic = {false, true, true};  // x not periodic: the outside grain has no image
  const auto one = PorosityMap<Cartesian<3>>(grid, s).map(p);
  s.threads = 2;
  const auto two = PorosityMap<Cartesian<3>>(grid, s).map(p);
  REQUIRE(one.solid.size() == two.solid.size());
  std::size_t differ = 0;
  double total = 0.0;
  for (std::size_t c = 0; c < one.solid.size(); ++c) {
    differ += one.solid[c] != two.solid[c] || one.porosity[c] != two.porosity[c];
    total += one.solid[c];
  }
  CHECK(differ == 0);
  // x is not periodic: the first layer pokes 0.38 r below x = 0 and loses that cap
  double inside = 0.0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double x = p.position[i][0];
    const double below = std::max(0.0, r - x), above = std::max(0.0, x + r - m * a);
    inside += dem::sphere_volume(r);
    if (below > 0) inside -= sphere_cap_volume(r, r - below);
    if (above > 0) inside -= sphere_cap_volume(r, r - above);
  }
  CHECK(total == doctest::Approx(inside).epsilon(1e-12));
}

TEST_CASE("subsampled_and_measurement_sphere_porosity_compared_with_the_exact_overlap") {
  // 400 grains at scattered (Halton) positions in a periodic 12 x 12 x 12 mm box of 4^3 cells
  // (cells 2 d_p wide): per-cell porosity of each method against the exact overlap
  dem::Particles<3> p;
  auto halton = [](int i, int b) {
    double f = 1, x = 0;
    for (; i > 0; i /= b) { f /= b; x += f * (i % b); }
    return x;
  };
  const double L = 12e-3;
  for (int k = 1; k <= 400; ++k) p.add(Vec<3>(L * halton(k, 2), L * halton(k, 3), L * halton(k, 5)), r, 2650.0);
  auto grid = darcy::Grid<Cartesian<3>>::uniform(Cartesian<3>{}, {0, 0, 0}, {L, L, L}, {4, 4, 4});
  PorositySettings<3> s;
  s.periodic = {true, true, true};
  const auto exact = PorosityMap<Cartesian<3>>(grid, s).map(p).porosity;
  auto max_diff = [&](PorosityMethod m, int samples) {
    s.method = m;
    s.subsamples = samples;
    const auto n = PorosityMap<Cartesian<3>>(grid, s).map(p).porosity;
    double e = 0.0;
    for (std::size_t c = 0; c < n.size(); ++c) e = std::max(e, std::abs(n[c] - exact[c]));
    return e;
  };
  const double e4 = max_diff(PorosityMethod::subsampled, 4);
  const double e8 = max_diff(PorosityMethod::subsampled, 8);
  const double e16 = max_diff(PorosityMethod::subsampled, 16);
  const double ems = max_diff(PorosityMethod::measurement_sphere, 8);
  MESSAGE("max |n - n_exact| per cell: subsampled 4/8/16 per diameter " << e4 << " / " << e8 << " / " << e16
                                                                        << ", measurement sphere " << ems);
  // first order in the lattice spacing d_p / m (cell faces resolved to it; the grain outline is exact)
  CHECK(e16 < 0.6 * e4);
  CHECK(e8 < 0.04);
  CHECK(e16 < 0.02);
  // the measurement sphere smooths over neighbouring cells: a few percent here
  CHECK(ems < 0.1);
}

TEST_CASE("measurement_sphere_recovers_the_cubic_lattice_porosity") {
  const double a = 2 * r;
  const int m = 8;
  auto p = cubic_lattice(m, a);
  auto grid = darcy::Grid<Cartesian<3>>::uniform(Cartesian<3>{}, {0, 0, 0}, {m * a, m * a, m * a}, {4, 4, 4});
  PorositySettings<3> s;
  s.periodic = {true, true, true};
  s.method = PorosityMethod::measurement_sphere;
  const double expected = 1.0 - constants::pi / 6.0;
  for (double n : PorosityMap<Cartesian<3>>(grid, s).map(p).porosity) CHECK(n == doctest::Approx(expected).epsilon(0.01).scale(0));
}

TEST_CASE("a_sphere_inside_a_cell_gives_its_volume_and_a_grid_conserves_the_solid_volume") {
  dem::Particles<3> p;
  p.add(Vec<3>(1.0e-3, 1.1e-3, 0.9e-3), r, 2650.0);    // inside cell (0,0,0)
  p.add(Vec<3>(3.0e-3, 2.95e-3, 3.1e-3), r, 2650.0);   // on the corner of 8 cells
  auto grid = darcy::Grid<Cartesian<3>>::uniform(Cartesian<3>{}, {0, 0, 0}, {6e-3, 6e-3, 6e-3}, {2, 2, 2});
  for (auto method : {PorosityMethod::exact, PorosityMethod::subsampled}) {
    PorositySettings<3> s;
    s.method = method;
    const auto f = PorosityMap<Cartesian<3>>(grid, s).map(p);
    double total = 0.0;
    for (double v : f.solid) total += v;
    CHECK(total == doctest::Approx(2 * dem::sphere_volume(r)).epsilon(method == PorosityMethod::exact ? 1e-12 : 1e-12).scale(0));
    if (method == PorosityMethod::exact) {
      // cell 0 holds the first sphere plus one eighth-ish of the second
      CHECK(f.solid[0] > dem::sphere_volume(r));
    }
  }
}

TEST_CASE("hexagonal_disks_map_to_areal_voidage_0_0931_and_to_the_fcc_porosity_in_3d") {
  // hexagonal lattice of touching disks: rows spacing a sqrt(3)/2, period (a, a sqrt 3) with 2 disks
  const double a = 2 * r, hy = a * std::sqrt(3.0) / 2;
  const int nx = 8, ny = 8;  // ny even -> periodic in y
  dem::Particles<2> p;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) p.add(Vec<2>((i + 0.5 * (j % 2)) * a, j * hy), r, 2650.0);
  auto grid = darcy::Grid<Cartesian<2>>::uniform(Cartesian<2>{}, {0, 0}, {nx * a, ny * hy}, {2, 2});
  PorositySettings<2> s;
  s.periodic = {true, true};
  const auto f = PorosityMap<Cartesian<2>>(grid, s).map(p);
  const double hex = 1.0 - constants::pi / (2.0 * std::sqrt(3.0));
  const double fcc = 1.0 - constants::pi / (3.0 * std::sqrt(2.0));
  for (std::size_t c = 0; c < grid.size(); ++c) {
    CHECK(f.areal_voidage[c] == doctest::Approx(hex).epsilon(1e-11).scale(0));
    CHECK(f.porosity[c] == doctest::Approx(fcc).epsilon(1e-11).scale(0));
  }
}

TEST_CASE("polar_cells_get_the_solid_of_grains_via_the_cartesian_mapping") {
  // a ring of cells around a 25 mm pipe; grains placed anywhere: the solid sums to their area
  auto grid = darcy::Grid<Polar>(Polar(Vec<2>(0, 0)), {darcy::uniform_edges(0.025, 0.040, 6),
                                                       darcy::uniform_edges(0, constants::pi, 12)});
  dem::Particles<2> p;
  for (int k = 0; k < 20; ++k) {
    const double th = 0.2 + 0.13 * k, rr = 0.028 + 0.0004 * (k % 7);
    p.add(Vec<2>(rr * std::cos(th), rr * std::sin(th)), r, 2650.0);
  }
  PorositySettings<2> s;
  s.subsamples = 16;
  const auto f = PorosityMap<Polar>(grid, s).map(p);
  double total = 0.0;
  for (double v : f.solid) total += v;
  CHECK(total == doctest::Approx(20 * constants::pi * r * r).epsilon(1e-12).scale(0));
  CHECK(f.grains_outside == 0);
}

TEST_CASE("axisymmetric_ring_cells_compare_the_solid_with_the_wedge_share_of_the_ring") {
  // spheres at radius 10 mm in a 30-degree wedge: the ring cell's porosity uses V_cell * wedge / 2 pi
  auto grid = darcy::Grid<Axisymmetric>(Axisymmetric(Vec<2>(0, 0)),
                                       {darcy::uniform_edges(0.0, 0.02, 4), darcy::uniform_edges(0.0, 0.01, 2)});
  PorositySettings<2> s;
  s.wedge_angle = constants::pi / 6;
  s.subsamples = 12;
  dem::Particles<3> p;
  p.add(Vec<3>(0.0125 * std::cos(0.1), 0.0125 * std::sin(0.1), 0.0025), r, 2650.0);
  const auto f = PorosityMap<Axisymmetric>(grid, s).map(p);
  const std::size_t c = grid.locate(Vec<3>(0.0125, 0, 0.0025));
  const double share = grid.cell_volume(c) * s.wedge_angle / (2 * constants::pi);
  CHECK(f.porosity[c] == doctest::Approx(1.0 - dem::sphere_volume(r) / share).epsilon(1e-12).scale(0));
}
