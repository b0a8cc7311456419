#include <doctest/doctest.h>

#include <sinkhole/coupling/overlap.hpp>
#include <sinkhole/coupling/voidage.hpp>

using namespace sinkhole;
using namespace sinkhole::coupling;

TEST_CASE("sphere_fully_inside_a_cell_overlaps_with_its_whole_volume") {
  const double R = 0.75e-3;
  const double v = sphere_box_volume({1e-3, 1e-3, 1e-3}, R, {0, 0, 0}, {3e-3, 3e-3, 3e-3});
  CHECK(v == doctest::Approx(4.0 / 3.0 * constants::pi * R * R * R).epsilon(1e-14).scale(0));
  CHECK(circle_rect_area(1e-3, 1e-3, R, 0, 3e-3, 0, 3e-3) == doctest::Approx(constants::pi * R * R).epsilon(1e-14).scale(0));
}

TEST_CASE("circle_rect_area_matches_the_circular_segment_and_quadrant") {
  const double R = 1.0;
  // half-plane cut at x = 0.3: segment area R^2 acos(h/R) - h sqrt(R^2 - h^2)
  const double h = 0.3;
  const double seg = std::acos(h) - h * std::sqrt(1 - h * h);
  CHECK(circle_rect_area(0, 0, R, 0.3, 5, -5, 5) == doctest::Approx(seg).epsilon(1e-13).scale(0));
  CHECK(circle_rect_area(0, 0, R, 0, 5, 0, 5) == doctest::Approx(constants::pi / 4).epsilon(1e-13).scale(0));
  // a rectangle inside the disk: its own area
  CHECK(circle_rect_area(0, 0, R, -0.3, 0.4, -0.2, 0.5) == doctest::Approx(0.7 * 0.7).epsilon(1e-13).scale(0));
}

TEST_CASE("sphere_box_volume_matches_caps_octants_and_partitions_of_unity") {
  const double R = 1.0, full = 4.0 / 3.0 * constants::pi;
  // octant: 1/8
  CHECK(sphere_box_volume({0, 0, 0}, R, {0, 0, 0}, {2, 2, 2}) == doctest::Approx(full / 8).epsilon(1e-11).scale(0));
  // a slab |z| < 0.5 cut in z only (two planes, the general path): full - 2 caps
  const double slab = full - 2 * sphere_cap_volume(R, 0.5);
  CHECK(sphere_box_volume({0, 0, 0}, R, {-2, -2, -0.5}, {2, 2, 0.5}) == doctest::Approx(slab).epsilon(1e-11).scale(0));
  // the same slab along x
  CHECK(sphere_box_volume({0, 0, 0}, R, {-0.5, -2, -2}, {0.5, 2, 2}) == doctest::Approx(slab).epsilon(1e-11).scale(0));
  // partition of unity: the sphere split by the planes of a grid of spacing 0.7 offset randomly
  const double cx = 0.123, cy = -0.217, cz = 0.311;
  double sum = 0.0;
  for (int i = -3; i < 3; ++i)
    for (int j = -3; j < 3; ++j)
      for (int k = -3; k < 3; ++k)
        sum += sphere_box_volume({cx, cy, cz}, R, {0.7 * i, 0.7 * j, 0.7 * k}, {0.7 * (i + 1), 0.7 * (j + 1), 0.7 * (k + 1)});
  CHECK(sum == doctest::Approx(full).epsilon(1e-11).scale(0));
}

TEST_CASE("lens_volume_and_area_limits") {
  CHECK(lens_volume(1, 1, 2) == 0.0);
  CHECK(lens_volume(1, 0.5, 0.2) == doctest::Approx(4.0 / 3.0 * constants::pi * 0.125));
  // two unit spheres at distance 1: 5 pi / 12
  CHECK(lens_volume(1, 1, 1) == doctest::Approx(5.0 * constants::pi / 12.0).epsilon(1e-13).scale(0));
  // two unit disks at distance 1: 2 pi / 3 - sqrt(3) / 2
  CHECK(lens_area(1, 1, 1) == doctest::Approx(2 * constants::pi / 3 - std::sqrt(3.0) / 2).epsilon(1e-13).scale(0));
}

TEST_CASE("kawaguchi_1998_maps_hexagonal_disks_to_fcc_spheres") {
  const double hex2d = 1.0 - constants::pi / (2.0 * std::sqrt(3.0));
  const double fcc = 1.0 - constants::pi / (3.0 * std::sqrt(2.0));
  CHECK(porosity_3d_from_2d(hex2d) == doctest::Approx(fcc).epsilon(1e-12).scale(0));
  CHECK(porosity_3d_from_2d(1.0) == doctest::Approx(1.0));
  CHECK(porosity_3d_from_2d(hex2d, VoidageConversion::slab_spheres) == doctest::Approx(1 - 2.0 / 3.0 * (1 - hex2d)));
}

TEST_CASE("sphere_box_volume_converges_where_a_box_corner_cuts_the_sphere") {
  // a vertical column of four quadrants around an off-centre corner: the four parts sum to the sphere
  const double full = 4.0 / 3.0 * constants::pi;
  const std::array<double, 3> c = {0.1, 0.2, 0.0};
  double sum = 0.0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      sum += sphere_box_volume(c, 1.0, {i ? 0.0 : -2.0, j ? 0.0 : -2.0, -2.0}, {i ? 2.0 : 0.0, j ? 2.0 : 0.0, 2.0});
  CHECK(sum == doctest::Approx(full).epsilon(1e-13).scale(0));
  // the corner piece itself against the same integral with the box cut at z = 0 (two halves)
  const double q = sphere_box_volume(c, 1.0, {0, 0, -2}, {2, 2, 2});
  const double h = sphere_box_volume(c, 1.0, {0, 0, 0}, {2, 2, 2});
  CHECK(q == doctest::Approx(2.0 * h).epsilon(1e-13).scale(0));
}
