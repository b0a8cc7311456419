// orifice-crown-3d (Ch. 4, Run 3D-7T; Sec. 4.3.5): the full 3D pipe with a crown orifice, water
// on a Cartesian<3> grid whose cells inside the pipe are drained (fixed at the elevation head) and
// sealed except behind the orifice (scene/effects.hpp, drain_pipe).
//  - the built-in scene file's grid with a uniform bed (every cell held at n0, no grains): the
//    water entering through the sand surface is the water entering the pipe (Q_w, the flow into
//    the fixed cells) to the solve tolerance, none of it through the sealed pipe wall, and Q_w is
//    finite, positive and converges as h = 3 -> 1.5 -> 0.75 mm;
//  - a shallow, short block of the scene with grains (a few thousand): the first exchange's Q_w
//    is the fixed cells' inflow, and grains that fall into the pipe feel no seepage drag;
//  - an orifice at alpha = 45 deg opens a staircase of faces and balances the same way;
//  - a grid too coarse to open a face in the orifice names darcy.cell_size (a pipe on a 2D
//    Cartesian grid and the slit along a 3D pipe: test_slot_slice.cpp).
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "drained_pipe_bed.hpp"

namespace orifice_crown_3d_test {
using namespace sinkhole;
using drained_pipe::UniformBed;
using drained_pipe::with_key;
using GridContext = drained_pipe::GridContext<3>;
using State = scene::DarcyFlow<>::State<3, Cartesian<3>>;

std::string scene_text() { return drained_pipe::scene_text("orifice-crown-3d"); }
UniformBed uniform_bed(double h, const std::string& text = scene_text()) { return drained_pipe::uniform_bed<3>(text, h); }
}  // namespace orifice_crown_3d_test

TEST_CASE("orifice_crown_3d_uniform_bed_takes_the_surface_inflow_through_the_orifice_only_and_converges") {
  using namespace orifice_crown_3d_test;
  const double hs[] = {0.003, 0.0015, 0.00075};
  std::vector<UniformBed> runs;
  for (double h : hs) {
    const UniformBed u = uniform_bed(h);
    MESSAGE("orifice-crown-3d uniform bed, h = " << h * 1e3 << " mm: " << u.cells << " cells, open faces "
                                                << u.open_area * 1e6 << " mm^2, Q_w = " << u.q_w << " m^3/s, surface inflow "
                                                << u.top_inflow << ", into sealed cells " << u.sealed_inflow);
    // (c) finite and positive, (a) the water balance, (b) the sealed pipe wall
    drained_pipe::check_drains_through_the_defect_only(u);
    // the open faces: the 9 mm square's 81 mm^2 at the crown plus the staircase's side faces
    CHECK(u.open_area >= 81e-6 * (1.0 - 1e-9));
    CHECK(u.open_area < 1.5 * 81e-6);
    runs.push_back(u);
  }
  // (c) grid convergence (observed: +16% from 3 to 1.5 mm, the 3 x 3 cells over the orifice
  // being coarse; -0.04% from 1.5 to 0.75 mm): the second halving changes Q_w by under 2%
  const double d1 = runs[1].q_w / runs[0].q_w - 1.0, d2 = runs[2].q_w / runs[1].q_w - 1.0;
  MESSAGE("Q_w change h -> h/2: " << d1 * 100 << "%, h/2 -> h/4: " << d2 * 100 << "%");
  CHECK(std::abs(d2) < 0.02);
  CHECK(std::abs(d2) < 0.5 * std::abs(d1));
}

TEST_CASE("orifice_crown_3d_an_orifice_at_45_degrees_drains_the_same_way") {
  using namespace orifice_crown_3d_test;
  // the footprint measured in the pipe's tangent frame at alpha = 45 deg: a staircase of
  // horizontal and vertical faces, about D^2 (cos a + sin a) of them
  const UniformBed u = uniform_bed(0.003, with_key(scene_text(), "angle", "\"45 deg\""));
  MESSAGE("alpha = 45 deg, h = 3 mm: open faces " << u.open_area * 1e6 << " mm^2, Q_w = " << u.q_w << " m^3/s");
  drained_pipe::check_drains_through_the_defect_only(u);
  const double projected = 81e-6 * std::sqrt(2.0);
  CHECK(u.open_area > 0.5 * projected);
  CHECK(u.open_area < 2.0 * projected);
}

TEST_CASE("orifice_crown_3d_refuses_a_grid_too_coarse_for_the_orifice") {
  using namespace orifice_crown_3d_test;
  // one 65 mm layer of cells over the 65 mm bed: its centre (32.5 mm up) is above the 25 mm crown,
  // so no cell lies in the pipe and no face can carry the water in
  const scene::Config c = scene::load_scene_config(scene_text(), "orifice-crown-3d.toml");
  const auto g = scene::read_geometry<3>(c);
  GridContext ctx{c, g, g.bed_height};
  State st;
  CHECK_THROWS_WITH_AS(st.build_cartesian(ctx, 0.065), doctest::Contains("darcy.cell_size"), sinkhole::Error);
  // the scene's own 3 mm cells: the whole 9 x 9 mm square at the crown is open
  State fine;
  fine.build_cartesian(ctx, 0.003);
  CHECK(fine.orifice_faces() >= 9);
  CHECK(fine.orifice_area() >= 81e-6 * (1.0 - 1e-9));
}

TEST_CASE("orifice_crown_3d_small_block_with_grains_drains_into_the_pipe_through_the_orifice") {
  using namespace orifice_crown_3d_test;
  // the scene's pipe, orifice, sand and water in a 12 mm slice along the pipe with 7 mm of sand
  // over the crown (a few thousand grains), contacts at 1e5 N/m so that a few ms cost seconds
  const std::string text = drained_pipe::small_block(scene_text(), "12 mm", "60 mm", "65 mm", "32 mm");
  using Block = scene::Scene<3, Cartesian<3>, scene::Gravity, scene::Walls, scene::DarcyFlow<>, scene::Buoyancy,
                             scene::Supply>;
  Block s(scene::load_scene_config(text, "orifice-crown-3d-block.toml"));
  auto& fluid = s.effect<scene::DarcyFlow<>>();
  const auto& r0 = fluid.coupling().last_exchange();
  const auto& flow = fluid.flow();
  MESSAGE("orifice-crown-3d block: " << s.system().size() << " grains, " << flow.size() << " cells, first Q_w = "
                                     << r0.defect_flow << " m^3/s, max pore Re " << r0.max_reynolds << ", porosity "
                                     << r0.porosity_min << " .. " << r0.porosity_max);
  CHECK(fluid.defect_patch() < 0);  // no defect patch: the pipe's cells take the water
  CHECK(r0.defect_flow > 0.0);
  CHECK(r0.defect_flow == doctest::Approx(flow.fixed_inflow()).epsilon(1e-12));
  CHECK(std::abs(-flow.patch_outflow(0) - r0.defect_flow) < 1e-6 * r0.defect_flow);  // darcy.tolerance 1e-10
  CHECK(r0.total_drag.z() < 0.0);  // the seepage pulls the bed down towards the pipe
  s.advance(0.005);
  // grains in the pipe's staircase cells (fixed cells reaching past the pipe's surface): those in
  // the cells behind the orifice are pulled into it, and none sits inside the pipe itself
  const auto& p = s.system().particles();
  const auto& open = fluid.open_cells();
  std::size_t in_pipe_cells = 0, in_open = 0;
  Vec<3> open_drag = Vec<3>::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t c = flow.locate(p.position[i]);
    if (c == darcy::Grid<Cartesian<3>>::npos || !flow.boundary().is_fixed(c)) continue;
    ++in_pipe_cells;
    const Vec<3> fd = fluid.coupling().drag(p, i);
    CHECK(fd.allFinite());
    if (open[c]) {
      ++in_open;
      open_drag += fd;
    }
    CHECK(std::hypot(p.position[i].x() - 0.032, p.position[i].z()) > 0.025 - p.radius[i]);
  }
  MESSAGE("after " << s.time() << " s: " << s.grains_lost() << " grains lost, " << in_pipe_cells
                   << " in pipe cells (" << in_open << " behind the orifice, drag " << open_drag.transpose()
                   << " N), sand " << s.sand_volume() << " m^3");
  if (in_open > 0) CHECK(open_drag.z() < 0.0);
  const auto ledger = s.effect<scene::Supply>().layer->ledger(s.system());
  CHECK(ledger.balanced());
}
