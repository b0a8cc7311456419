// Grain volume balance: grains in the domain + eroded = initial + supplied, exactly (the same
// multiset of grain volumes on both sides), in 2D (pipe with a crown slot) and 3D (pipe with a
// crown square orifice), with eroded grains partly recycled by the erosion handler and fresh
// grains supplied during the run.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "sinkhole/dem.hpp"
#include "helpers.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;
using namespace dem_test;

namespace {
constexpr double R = 0.025;  // pipe radius (m)

template <int Dim>
void check_volume_balance() {
  using VecD = Vec<Dim>;
  constexpr int up = Dim - 1;
  // Soft contacts (kn = ks = 1e5 N/m) give a 30x longer step; the balance does not depend on it.
  LinearLaw<Dim> law = table_5_1_law<Dim>();
  law.normal.kn = law.tangential.ks = 1e5;
  law.normal.damping = law.tangential.damping = ViscousDamping::restitution(0.5);
  SystemSettings s;
  s.threads = 1;
  System<Dim> sys(law, law, Domain<Dim>{}, s);
  const double d_defect = 7e-3;  // 7 to 12 grain diameters: no jamming
  const Defect defect{Dim == 2 ? DefectShape::slot : DefectShape::square, d_defect};
  sys.add_wall(Wall<Dim>::pipe(VecD::Zero(), R, defect, 90 * deg));
  const double half_width = 5e-3;  // side walls around the crown
  VecD lo = VecD::Constant(-half_width), hi = VecD::Constant(half_width);
  lo[up] = 0.0;
  hi[up] = 0.1;
  sys.walls().add_box(lo, hi, true);

  std::mt19937_64 rng(5 + Dim);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto add = [&](VecD x, GrainTag tag) {
    const double radius = 0.3e-3 + 0.2e-3 * u(rng);  // polydisperse
    VecD v = VecD::Zero();
    v[up] = -1.0;
    sys.add_grain(x, radius, 2650.0, v, tag);
    return sphere_volume(radius);
  };
  std::vector<double> initial, supplied;
  // the initial grains on a lattice of 1.2 mm (8 per row), 5 rows (2D) or one 8 x 8 layer (3D)
  for (int k = 0; k < (Dim == 2 ? 40 : 64); ++k) {
    VecD x;
    x[0] = -4.2e-3 + 1.2e-3 * (k % 8);
    if constexpr (Dim == 3) x[1] = -4.2e-3 + 1.2e-3 * ((k / 8) % 8);
    x[up] = R + 1.5e-3 + 1.2e-3 * (Dim == 2 ? k / 8 : 0);
    initial.push_back(add(x, GrainTag::original));
  }
  int recycled = 0;
  sys.set_erosion_handler([&](const ErosionEvent<Dim>& e, Particles<Dim>& p, std::size_t i) {
    if (recycled >= 8) return ErosionAction::remove;
    ++recycled;  // back on top, as a supplied grain
    supplied.push_back(e.volume);
    p.position[i] = VecD::Zero();
    p.position[i][up] = R + 0.02 + 1.2e-3 * recycled;  // above everything else
    p.velocity[i].setZero();
    p.tag[i] = GrainTag::supplied;
    return ErosionAction::keep;
  });
  sys.set_time_step(sys.auto_time_step());
  Gravity<Dim> g;
  const std::size_t steps = 60000;
  for (std::size_t k = 0; k < steps; ++k) {
    if (k % 5000 == 2500) {  // fresh grains from the supply
      VecD x = VecD::Zero();
      x[0] = 3e-3 * (2 * u(rng) - 1);
      x[up] = R + 0.01;
      supplied.push_back(add(x, GrainTag::supplied));
    }
    sys.step(g);
  }
  const auto& p = sys.particles();
  std::vector<double> left, right = initial;
  for (std::size_t i = 0; i < p.size(); ++i) left.push_back(sphere_volume(p.radius[i]));
  for (const auto& e : sys.erosion_log()) left.push_back(e.volume);
  right.insert(right.end(), supplied.begin(), supplied.end());
  std::sort(left.begin(), left.end());
  std::sort(right.begin(), right.end());
  INFO("Dim=", Dim, ": ", p.size(), " in the domain, ", sys.erosion_log().size(), " eroded (", recycled,
       " recycled), ", initial.size(), " initial, ", supplied.size(), " supplied");
  CHECK(sys.erosion_log().size() > static_cast<std::size_t>(recycled));  // some removed for good
  CHECK(recycled == 8);
  CHECK(left.size() == right.size());
  CHECK(left == right);  // the same volumes, bit for bit
  double vl = 0.0, vr = 0.0;
  for (double v : left) vl += v;
  for (double v : right) vr += v;
  CHECK(vl == vr);
  CHECK(sys.eroded_volume() > 0.0);
  // every supplied grain carries its tag; the originals in the domain are a subset of the start
  std::size_t supplied_in_domain = 0;
  for (std::size_t i = 0; i < p.size(); ++i) supplied_in_domain += p.tag[i] == GrainTag::supplied;
  std::size_t supplied_eroded_for_good = 0;
  for (std::size_t k = 0; k < sys.erosion_log().size(); ++k)
    supplied_eroded_for_good += sys.erosion_log()[k].tag == GrainTag::supplied;
  CHECK(supplied_in_domain <= supplied.size());
  CHECK(supplied_in_domain + supplied_eroded_for_good >= supplied.size());
}

}  // namespace

TEST_CASE("grain_volume_balance_is_exact_with_erosion_recycling_and_supply_2d") { check_volume_balance<2>(); }
TEST_CASE("grain_volume_balance_is_exact_with_erosion_recycling_and_supply_3d") { check_volume_balance<3>(); }
