// orifice-crown-axisym (Ch. 4, Sec. 4.3.5): the built-in scene file shrunk to a 15 mm quarter
// block with soft contacts (kn = ks = 1e5 N/m), so that one coupling interval takes seconds.
//  - the wedge DEM: every grain lies in the 90 deg sector about the orifice's axis (up to the
//    half skin it may move between wraps), and the
//    porosity map over the axisymmetric cells (each holds a quarter annulus of grains) gives the
//    grains' porosity;
//  - the first exchange: the bed's Q_w lies within the Dirichlet and Thomson bounds that a
//    uniform bed's heads and flows put on it, and the orifice takes what the surface gives;
//  - one interval: grains leave through the orifice only, the ledger closes, and the reported
//    sand volume is the whole orifice's (four quarters).
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <sinkhole/scene/scene.hpp>
#include <sinkhole/scene/schema.hpp>

namespace orifice_axisym_test {
using namespace sinkhole;
using Axisym3d = scene::Scene<3, Axisymmetric, scene::Gravity, scene::Walls, scene::DarcyFlow<>, scene::Buoyancy,
                              scene::Supply>;

scene::Config small_config() {
  std::ifstream f(SINKHOLE_SOURCE_DIR "/examples/sinkhole-run/scenes/orifice-crown-axisym.toml");
  REQUIRE(f.good());
  std::stringstream ss;
  ss << f.rdbuf();
  std::string text = ss.str();
  auto set = [&](const std::string& key, const std::string& from, const std::string& to) {
    const std::string line = key + " = \"" + from + "\"";
    const auto at = text.find(line);
    REQUIRE(at != std::string::npos);
    text.replace(at, line.size(), key + " = \"" + to + "\"");
  };
  set("width", "30 mm", "15 mm");
  set("depth", "30 mm", "15 mm");
  set("height", "55 mm", "28 mm");
  set("height", "40 mm", "16 mm");  // [bed]
  set("normal_stiffness", "1e6 N/m", "1e5 N/m");
  set("shear_stiffness", "1e6 N/m", "1e5 N/m");
  return scene::load_scene_config(text, "orifice-crown-axisym.toml");
}
}  // namespace orifice_axisym_test

TEST_CASE("orifice_crown_axisym_wedge_scene_matches_a_uniform_bed_and_loses_grains_through_the_orifice_only") {
  using namespace orifice_axisym_test;
  Axisym3d s(small_config());
  const auto& p = s.system().particles();
  // grains are wrapped into the sector at neighbour rebuilds, so one may lie beyond a side
  // (the planes y = 0 and x = 0) by what it has moved since: at most half the skin
  const double beyond = 0.5 * s.system().settings().skin + 1e-12;
  for (const auto& x : p.position) {
    REQUIRE(x[0] >= -beyond);
    REQUIRE(x[1] >= -beyond);
  }
  auto& fluid = s.effect<scene::DarcyFlow<>>();
  const auto& r0 = fluid.coupling().last_exchange();
  const double q0 = r0.defect_flow;

  // The map's porosity over the grid (volume-weighted) is the grains' solid volume in the quarter
  // cylinder the grid covers: each ring cell holds a quarter of its annulus (a full revolution's
  // volume would read 0.85). The small block packs looser than bed.porosity (0.47: walls 10 d apart).
  const auto& grid = fluid.flow().grid();
  const auto& n = fluid.flow().fields().porosity;
  double pore = 0.0, total = 0.0;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    pore += n[c] * grid.cell_volume(c);
    total += grid.cell_volume(c);
  }
  const double n_map = pore / total;
  const double r_out = grid.edges(0).back(), top = grid.edges(1).back();
  double solid = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::hypot(p.position[i][0], p.position[i][1]) < r_out && p.position[i][2] < top)
      solid += dem::sphere_volume(p.radius[i]);
  const double n_grains = 1.0 - solid / (0.25 * total);
  CHECK(n_map == doctest::Approx(n_grains).epsilon(0.03));

  // The same grid and BCs with a uniform bed: its heads and flows bound the bed's Q_w from above
  // (Dirichlet: Q dPhi^2 <= the bed's dissipation of the uniform heads) and from below (Thomson:
  // dPhi / Q <= the bed's dissipation of the uniform flows per unit flow).
  darcy::Flow<Axisymmetric> uniform(grid, 0.074);
  const auto& orifice = fluid.flow().boundary().patch(fluid.defect_patch());
  const double head = fluid.flow().boundary().patch(0).level;
  uniform.boundary().add_head("water", darcy::Side{1, true}, head);
  const auto d_uni = uniform.boundary().add_defect("orifice", darcy::Side{1, false}, [&](const Vec<3>& x) {
    return std::hypot(x[0], x[1]) < 0.5 * 10.155e-3;
  });
  REQUIRE(uniform.boundary().patch(d_uni).cells.size() == orifice.cells.size());
  darcy::SolverOptions o;
  o.tolerance = 1e-12;
  uniform.solve_steady(o);
  const double q_uniform = uniform.patch_outflow(d_uni);
  const auto& fu = uniform.fields();
  const auto& fb = fluid.flow().fields();
  double dirichlet = 0.0, thomson = 0.0;
  auto add_face = [&](double dphi, double t_uniform, double t_bed) {
    dirichlet += t_bed * dphi * dphi;
    const double j = t_uniform * dphi / q_uniform;
    thomson += j * j / t_bed;
  };
  for (std::size_t c = 0; c < grid.size(); ++c)
    for (int a = 0; a < 2; ++a)
      if (grid.index_along(c, a) + 1 < grid.cells(a)) {
        const std::size_t nb = c + grid.stride(a);
        add_face(fu.head[c] - fu.head[nb], darcy::face_transmissibility(grid, fu, c, a),
                 darcy::face_transmissibility(grid, fb, c, a));
      }
  for (const auto& [patch, value] : {std::pair{darcy::PatchId{0}, head}, std::pair{d_uni, 0.0}}) {
    const auto& pt = uniform.boundary().patch(patch);
    for (std::size_t c : pt.cells)
      add_face(fu.head[c] - value, darcy::boundary_conductance(grid, fu, c, pt.side),
               darcy::boundary_conductance(grid, fb, c, pt.side));
  }
  const double q_upper = dirichlet / (head * head), q_lower = head / thomson;
  MESSAGE("orifice-crown-axisym (small): " << s.system().size() << " grains in the wedge, grid " << grid.cells(0)
                                           << " x " << grid.cells(1) << ", first exchange Q_w = " << q0
                                           << " m^3/s (bounds " << q_lower << " .. " << q_upper << "; uniform k0 "
                                           << q_uniform << "), porosity " << n_map
                                           << " (grains: " << n_grains << "; cells " << r0.porosity_min << " .. "
                                           << r0.porosity_max << "), max pore Re " << r0.max_reynolds);
  CHECK(q0 > 0.0);
  CHECK(q0 >= q_lower * (1.0 - 1e-6));
  CHECK(q0 <= q_upper * (1.0 + 1e-6));
  CHECK(std::abs(fluid.flow().patch_outflow(fluid.defect_patch()) + fluid.flow().patch_outflow(0)) < 1e-6 * q0);
  CHECK(r0.total_drag.z() < 0.0);

  s.advance(0.0101);
  const auto ledger = s.effect<scene::Supply>().layer->ledger(s.system());
  MESSAGE("after " << s.time() << " s: " << s.grains_lost() << " grains lost, sand " << s.sand_volume() << " m^3");
  CHECK(s.grains_lost() > 0);
  CHECK(ledger.balanced());
  CHECK(ledger.volume_error() < 1e-12);
  CHECK(s.sand_volume() == doctest::Approx(4.0 * s.system().eroded_volume()).epsilon(1e-12));
  for (const auto& e : s.system().erosion_log()) CHECK(std::hypot(e.position[0], e.position[1]) < 0.5 * 10.155e-3 + 1e-9);
}
