// slot-3d-slice (the thesis's thin 3D slice of Run 2D-14_T, Sec. 7.3.2) and slot-2d-14T on the
// Cartesian grid: a slot on a pipe drains into the pipe's cells in 2D and, as a slit along the
// whole pipe, in 3D (scene/effects.hpp, drain_pipe).
//  - uniform bed (no grains): the 3D slice's grid is the 2D grid extruded along the pipe, so its
//    open faces and Q_w per metre of slot equal the 2D ones to round-off; in both, what enters
//    through the surface enters the pipe and none of it through the sealed pipe wall;
//  - a thin, shallow slice with grains: grains fall through the slit into the pipe and nowhere
//    else, stay inside the slice's period along y, and the reservoir falls by the water lost.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "drained_pipe_bed.hpp"

namespace slot_slice_test {
using namespace sinkhole;
using drained_pipe::with_key;

std::string slice_text() { return drained_pipe::scene_text("slot-3d-slice"); }
// slot-2d-14T's block, sand and slot with its water on the Cartesian grid over the bed
std::string slot_2d_cartesian_text() {
  return with_key(drained_pipe::scene_text("slot-2d-14T"), "grid", "\"cartesian\"");
}
}  // namespace slot_slice_test

TEST_CASE("slot_slice_3d_uniform_bed_drains_per_metre_as_the_2d_scene_on_the_cartesian_grid") {
  using namespace slot_slice_test;
  const double depth = 0.015, h = 0.003;
  const auto u3 = drained_pipe::uniform_bed<3>(slice_text(), h);
  const auto u2 = drained_pipe::uniform_bed<2>(slot_2d_cartesian_text(), h);
  MESSAGE("uniform bed, h = 3 mm: 2D " << u2.cells << " cells, " << u2.open_faces << " open faces of " << u2.open_area * 1e3
                                       << " mm per m, Q_w " << u2.q_w << " m^2/s; 3D slice " << u3.cells << " cells, "
                                       << u3.open_faces << " faces of " << u3.open_area * 1e6 << " mm^2, Q_w " << u3.q_w
                                       << " m^3/s = " << u3.q_w / depth << " m^2/s per m");
  drained_pipe::check_drains_through_the_defect_only(u2);
  drained_pipe::check_drains_through_the_defect_only(u3);
  // the 9 mm slot's faces at the crown (cells of exactly 3 mm over it) plus the staircase's sides
  CHECK(u2.open_area >= 9e-3 * (1.0 - 1e-9));
  CHECK(u2.open_area < 1.5 * 9e-3);
  CHECK(u3.open_faces == u2.open_faces * 5);  // 5 cells of 3 mm along the 15 mm slice
  CHECK(u3.open_area / depth == doctest::Approx(u2.open_area).epsilon(1e-12));
  CHECK(u3.q_w / depth == doctest::Approx(u2.q_w).epsilon(1e-8));
}

TEST_CASE("slot_slice_3d_thin_shallow_slice_loses_grains_through_the_slit_into_the_pipe") {
  using namespace slot_slice_test;
  // the scene's pipe, slit and water in a 6 mm slice (four grains) with 7 mm of sand over the crown
  const std::string text = with_key(drained_pipe::small_block(slice_text(), "6 mm", "40 mm", "60 mm", "32 mm"), "threads", "1");
  using Slice = scene::Scene<3, Cartesian<3>, scene::Gravity, scene::Walls, scene::DarcyFlow<>, scene::Buoyancy,
                             scene::Supply, scene::WaterLevel>;
  Slice s(scene::load_scene_config(text, "slot-3d-slice-thin.toml"));
  auto& fluid = s.effect<scene::DarcyFlow<>>();
  const auto& r0 = fluid.coupling().last_exchange();
  MESSAGE("thin slice: " << s.system().size() << " grains, " << fluid.flow().size() << " cells, first Q_w "
                         << r0.defect_flow << " m^3/s, porosity " << r0.porosity_min << " .. " << r0.porosity_max);
  CHECK(r0.defect_flow > 0.0);
  CHECK(r0.defect_flow == doctest::Approx(fluid.flow().fixed_inflow()).epsilon(1e-12));
  const double level0 = s.water_level();
  s.advance(0.0101);  // past the second exchange
  const auto& p = s.system().particles();
  std::size_t outside = 0, in_pipe = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    outside += p.position[i].y() < 0.0 || p.position[i].y() >= 0.006;
    in_pipe += std::hypot(p.position[i].x() - 0.06, p.position[i].z()) < 0.025 - p.radius[i];
  }
  const double lost = s.water_volume();
  MESSAGE("after " << s.time() << " s: " << s.grains_lost() << " grains lost, sand " << s.sand_volume() << " m^3, water "
                   << lost << " m^3, level " << s.water_level() << " m");
  CHECK(s.grains_lost() > 0);
  CHECK(outside == 0);
  CHECK(in_pipe == 0);
  CHECK(s.effect<scene::Supply>().layer->ledger(s.system()).balanced());
  // Eq. 3.6 over the 7.5e-3 m^2 reservoir
  CHECK(std::abs((level0 - s.water_level()) * 7.5e-3 - lost) < 1e-9 * lost);
}
