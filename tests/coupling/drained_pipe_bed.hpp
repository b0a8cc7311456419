#pragma once
// Helpers of the drained-pipe tests (test_orifice_crown_3d.cpp, test_slot_slice.cpp): a built-in
// scene's text with keys replaced, and the scene's Cartesian grid (scene/effects.hpp,
// build_cartesian + drain_pipe) over a uniform bed -- every cell held at n0, no grains -- solved
// steady at 1e-12, with its water balance and the flow into the sealed pipe wall.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <sinkhole/darcy/stencil.hpp>
#include <sinkhole/scene/scene.hpp>
#include <sinkhole/scene/schema.hpp>

namespace drained_pipe {
using namespace sinkhole;

/// The text of examples/sinkhole-run/scenes/NAME.toml.
inline std::string scene_text(const std::string& name) {
  std::ifstream f(SINKHOLE_SOURCE_DIR "/examples/sinkhole-run/scenes/" + name + ".toml");
  REQUIRE(f.good());
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}
/// Replaces `key = value` (the first line starting with key) by `key = replacement`.
inline std::string with_key(std::string text, const std::string& key, const std::string& value) {
  const auto at = text.find("\n" + key + " = ");
  REQUIRE(at != std::string::npos);
  const auto end = text.find('\n', at + 1);
  text.replace(at + 1, end - at - 1, key + " = " + value);
  return text;
}

/// The scene as a small block: box.depth and box.height replaced, bed.height (now bed_was)
/// lowered to bed, contacts at 1e5 N/m (so that a few ms cost seconds). Values are TOML strings.
inline std::string small_block(std::string text, const std::string& depth, const std::string& box_height,
                               const std::string& bed_was, const std::string& bed) {
  text = with_key(text, "depth", "\"" + depth + "\"");
  text = with_key(text, "height", "\"" + box_height + "\"");  // [box] height: the first `height` key
  const std::string old_bed = "\nheight = \"" + bed_was + "\"";
  REQUIRE(text.find(old_bed) != std::string::npos);
  text.replace(text.find(old_bed), old_bed.size(), "\nheight = \"" + bed + "\"");
  text = with_key(text, "normal_stiffness", "\"1e5 N/m\"");
  return with_key(text, "shear_stiffness", "\"1e5 N/m\"");
}

/// What build_cartesian reads from the setup context.
template <int Dim>
struct GridContext {
  const scene::Config& config;
  const scene::SceneGeometry<Dim>& geometry;
  double surface;
};

struct UniformBed {
  double q_w = 0.0, top_inflow = 0.0, sealed_inflow = 0.0, open_area = 0.0, imbalance = 0.0;
  std::size_t cells = 0, open_faces = 0;
};

/// The scene's grid at cell size h over a flat surface at bed.height, every cell at n0.
template <int Dim>
UniformBed uniform_bed(const std::string& text, double h) {
  using State = scene::DarcyFlow<>::State<Dim, Cartesian<Dim>>;
  using Coupling = coupling::DarcyCoupling<Cartesian<Dim>, coupling::DarcyConsistent>;
  const scene::Config c = scene::load_scene_config(text, "scene.toml");
  const auto g = scene::read_geometry<Dim>(c);
  GridContext<Dim> ctx{c, g, g.bed_height};
  State st;
  st.build_cartesian(ctx, h);
  auto& flow = st.flow();
  const darcy::PatchId top = 0;  // build_cartesian's first patch: the sand surface
  flow.boundary().set_level(top, g.bed_height + g.water_depth);
  flow.set_head(g.bed_height + g.water_depth);
  typename Coupling::Settings s;
  s.law = darcy::PorosityLaw{c.si("water.conductivity"), g.porosity};
  s.far_field.assign(flow.size(), 1);
  s.sealed = st.sealed_cells();
  s.open = st.open_cells();
  s.excluded = st.excluded_fraction();
  s.top_patch = top;
  s.solver.tolerance = 1e-12;
  s.reynolds_diameter = g.diameter;
  Coupling fluid(flow, s);
  dem::Particles<Dim> none;
  const auto& r = fluid.exchange(none, 0.0);
  REQUIRE(r.solve.converged);
  UniformBed u;
  u.q_w = r.defect_flow;
  u.top_inflow = -flow.patch_outflow(top);
  u.open_area = st.orifice_area();
  u.open_faces = st.orifice_faces();
  u.cells = flow.size();
  u.imbalance = flow.mass_balance().imbalance();
  // flow from free cells into the sealed (non-orifice) pipe cells
  const auto& gr = flow.grid();
  const auto& bc = flow.boundary();
  const auto& phi = flow.head();
  for (std::size_t k = 0; k < gr.size(); ++k)
    for (int a = 0; a < Dim; ++a) {
      if (gr.index_along(k, a) + 1 >= gr.cells(a)) continue;
      const std::size_t nb = k + gr.stride(a);
      if (bc.is_fixed(k) == bc.is_fixed(nb)) continue;
      const std::size_t pipe = bc.is_fixed(k) ? k : nb, sand = pipe == k ? nb : k;
      if (!st.sealed_cells()[pipe]) continue;
      u.sealed_inflow += darcy::face_transmissibility(gr, flow.fields(), k, a) * (phi[sand] - phi[pipe]);
    }
  return u;
}

/// Q_w finite and positive; what enters through the sand surface enters the pipe (the water
/// balance); none of it through the sealed pipe wall.
inline void check_drains_through_the_defect_only(const UniformBed& u) {
  REQUIRE(std::isfinite(u.q_w));
  CHECK(u.q_w > 0.0);
  CHECK(std::abs(u.top_inflow - u.q_w) < 1e-8 * u.q_w);
  CHECK(std::abs(u.imbalance) < 1e-8 * u.q_w);
  CHECK(std::abs(u.sealed_inflow) < 1e-6 * u.q_w);
}

}  // namespace drained_pipe
