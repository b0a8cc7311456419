// Stability case 11 (issue 8): a defect narrower than three grain diameters jams instead of
// leaking grains through a wall. A 2D bed of 1.5 mm disks (+-5%, seeded) rests on the crown of a
// 50 mm pipe (DEM pipe wall, dem/walls/wall.hpp) between two side walls; the crown carries a slot.
// A 2.5 d slot must jam over several seeds: few grains pass, all in the first half of the run
// (no sustained discharge; DESIGN section 6: 2D disks clog below about 4 d). A 6 d slot, the
// control, discharges. Every grain that enters the pipe does so through the slot (the erosion
// event lies under it) and no grain ever sits outside the box or inside a wall.
// The contact stiffness is 1e4 N/m instead of Table 5.1's 1e8 to keep the run to seconds: jamming
// is set by geometry and friction, and the overlaps stay below 2% of d (checked).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>

#include "sinkhole/dem.hpp"
#include "helpers.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;
using namespace stability_test;

namespace {
constexpr double R = 0.025;      // pipe radius (DESIGN section 6: 25 mm)
constexpr double W = 16 * d;     // box width

struct JamResult {
  std::size_t grains = 0, eroded = 0, eroded_second_half = 0;
  std::size_t outside_slot = 0;  // erosion events not under the slot
  std::size_t misplaced = 0;     // grains outside the box or inside the pipe wall at the end
  double worst_overlap = 0.0;    // largest grain-grain overlap at the end (of d)
  double last_passage = 0.0;     // s after the slot opened
};

JamResult run_slot(double slot_over_d, unsigned seed) {
  LinearLaw<2> law = table_5_1_law<2>();
  law.normal.kn = 1e4;
  law.tangential.ks = 1e4;
  SystemSettings s;
  s.threads = 1;
  System<2> sys(law, law, Domain<2>{}, s);
  const double D = slot_over_d * d;
  const double floor_y = std::sqrt(R * R - 0.25 * W * W);  // the pipe meets the side walls here
  const std::size_t pipe = sys.add_wall(Wall<2>::pipe(Vec<2>(0, 0), R));  // closed while the bed settles
  sys.add_wall(Wall<2>::plane(Vec<2>(-W / 2, 0), Vec<2>(1, 0)));
  sys.add_wall(Wall<2>::plane(Vec<2>(W / 2, 0), Vec<2>(-1, 0)));
  sys.add_wall(Wall<2>::plane(Vec<2>(0, floor_y), Vec<2>(0, 1)));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  const double pitch = 1.12 * d;
  const int per_row = static_cast<int>((W - d) / pitch);
  for (int row = 0; row < 10; ++row)
    for (int col = 0; col < per_row; ++col)
      sys.add_grain(Vec<2>(-W / 2 + 0.6 * d + col * pitch + (row % 2) * 0.3 * d, R + 0.6 * d + row * 1.1 * d),
                    0.5 * d * (1.0 + jitter(rng)), rho_s);
  JamResult res;
  res.grains = sys.size();
  sys.set_time_step(sys.auto_time_step());
  Gravity<2> g;
  sys.run(static_cast<std::size_t>(0.15 / sys.time_step()), g);  // settle on the closed pipe
  sys.walls()[pipe] = Wall<2>::pipe(Vec<2>(0, 0), R, Defect{DefectShape::slot, D}, constants::pi / 2);  // open
  const double t_open = sys.time();
  const auto steps = static_cast<std::size_t>(0.4 / sys.time_step());
  sys.run(steps / 2, g);
  const std::size_t first = sys.erosion_log().size();
  sys.run(steps - steps / 2, g);
  res.eroded = sys.erosion_log().size();
  res.eroded_second_half = res.eroded - first;
  for (const auto& e : sys.erosion_log()) res.last_passage = std::max(res.last_passage, e.time - t_open);
  for (const auto& e : sys.erosion_log())
    if (std::abs(e.position.x()) >= 0.5 * D) ++res.outside_slot;
  const auto& p = sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2>& x = p.position[i];
    if (!x.allFinite() || std::abs(x.x()) >= W / 2 || x.y() <= floor_y || x.norm() <= R) ++res.misplaced;
    for (std::size_t j = i + 1; j < p.size(); ++j)
      res.worst_overlap = std::max(res.worst_overlap, (p.radius[i] + p.radius[j] - (x - p.position[j]).norm()) / d);
  }
  CHECK(sys.size() + res.eroded == res.grains);
  return res;
}
}  // namespace

TEST_CASE("slot_narrower_than_three_grain_diameters_jams_and_no_grain_leaks_through_a_wall") {
  for (unsigned seed : {1u, 2u, 3u}) {
    const JamResult r = run_slot(2.5, seed);
    MESSAGE("2.5 d slot, seed ", seed, ": ", r.eroded, " of ", r.grains, " grains passed (", r.eroded_second_half,
            " in the second half, the last ", r.last_passage, " s after opening), largest overlap ", r.worst_overlap, " d");
    CHECK(r.eroded < r.grains / 10);      // no sustained discharge
    CHECK(r.eroded_second_half == 0);     // what passed, passed before the arch formed
    CHECK(r.outside_slot == 0);
    CHECK(r.misplaced == 0);
    CHECK(r.worst_overlap < 0.02);
  }
  const JamResult wide = run_slot(6.0, 1u);
  MESSAGE("6 d slot (control): ", wide.eroded, " of ", wide.grains, " grains passed (", wide.eroded_second_half,
          " in the second half, the last ", wide.last_passage, " s after opening)");
  CHECK(wide.eroded > wide.grains / 4);  // the control discharges
  CHECK(wide.outside_slot == 0);
  CHECK(wide.misplaced == 0);
}
