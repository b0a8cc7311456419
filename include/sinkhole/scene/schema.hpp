#pragma once
// The scene-file schema of sinkhole-run: every key a scene file may hold, with its unit, default
// and valid range. docs/scenes.md is generated from scene_schema() (schema_markdown()).
//
// Geometry (DEM convention: the last axis is vertical, the floor at 0):
//   [box]    a container width (x) x depth (y, 3D only) x height, optionally periodic sideways;
//   [bed]    grains packed layer by layer (dem/packing.hpp) from the floor to bed.height;
//   [pipe]   an optional pipe across the box (2D: a circle; 3D: a cylinder along y) centred on x,
//            its axis pipe.centre_height above the floor (0: the semicircular pipe of Sec. 7.3.2);
//   [defect] a hole in the floor (a slot in 2D, a square or circular orifice in 3D), in the side
//            wall x = 0 (a lateral orifice, Ch. 5) or in the pipe at angle defect.angle (Tables
//            3.2, 4.1) -- closed while packing, opened at t = 0;
//   [water]  the reservoir above the sand (its depth, a constant or falling level), the calibrated
//            conductivity k0 at the bed's porosity, and an optional inlet in the floor whose head
//            rises with time (the jet column);
//   [darcy]  the grid (Cartesian cells of darcy.cell_size over the bed, or in 2D pipe scenes the
//            Polar grid of Eq. 7.14 around the pipe out to darcy.outer_radius) and the coupling
//            interval.
#include <algorithm>
#include <string>
#include <vector>

#include "../core/unit_string.hpp"
#include "accuracy.hpp"
#include "config.hpp"

namespace sinkhole::scene {

namespace dims {
namespace ut = units_text;
inline constexpr ut::Dimension length = ut::length_dim;
inline constexpr ut::Dimension time = ut::time_dim;
inline constexpr ut::Dimension area = ut::length_dim.pow(2);
inline constexpr ut::Dimension velocity = ut::length_dim * ut::time_dim.pow(-1);
inline constexpr ut::Dimension density = ut::mass_dim * ut::length_dim.pow(-3);
inline constexpr ut::Dimension stiffness = ut::mass_dim * ut::time_dim.pow(-2);
inline constexpr ut::Dimension angle = ut::angle_dim;
}  // namespace dims

/// The effect names a scene file may list in `effects`.
inline const std::vector<std::string>& effect_names() {
  static const std::vector<std::string> names{"gravity", "walls", "darcy", "buoyancy", "supply", "water-level"};
  return names;
}

inline Schema scene_schema() {
  const double inf = std::numeric_limits<double>::infinity();
  Schema s;
  auto text_any = [](std::string key, std::string def, std::string what) {
    return text_key(std::move(key), std::move(def), {}, std::move(what));
  };
  // ---- the scene ----
  s.push_back(text_any("name", "", "scene name: the output folder results/<name>/"));
  s.push_back(text_any("description", "-", "one line shown in the run's summary"));
  s.push_back(integer_key("dimension", "", "2 (disks in a slab one diameter thick) or 3 (spheres)", 2, 3));
  s.push_back(text_key("accuracy", "balanced", {"fast", "balanced", "accurate"},
                       "solver-knob preset (scene/accuracy.hpp): the defaults of the keys marked 'preset'"));
  s.push_back(list_key("effects", "gravity,walls", effect_names(),
                       "effects instantiated at compile time; sinkhole-run offers 2D and 3D [gravity, walls], "
                       "3D [gravity, walls, supply], 3D [gravity, walls, darcy, buoyancy], 3D [... , supply] and [... , supply, water-level] on the Cartesian or the axisymmetric grid, 2D [... , supply, water-level] on the Cartesian or (a pipe on the floor) the Polar grid"));
  // ---- box ----
  s.push_back(quantity_key("box.width", dims::length, "", "container extent along x", 0, inf, false));
  s.push_back(quantity_key("box.depth", dims::length, "0 m", "container extent along y (3D; required > 0 there)", 0, inf));
  s.push_back(quantity_key("box.height", dims::length, "", "container height (vertical)", 0, inf, false));
  s.push_back(bool_key("box.periodic", "false", "horizontal sides periodic (no side walls, no wall friction)"));
  s.push_back(bool_key("box.periodic_y", "false", "3D: only the sides y = 0 and y = box.depth periodic (along a pipe's axis: a slice of a long pipe), walls at x = 0 and box.width"));
  s.push_back(bool_key("box.wedge", "false", "3D: simulate the quarter x, y >= 0 of a square box 2 x box.width wide, its sides x = 0 and y = 0 rotationally periodic about the vertical axis through (0, 0) (a 90 deg wedge; the floor orifice on that axis); rates are for the whole box"));
  // ---- bed ----
  s.push_back(quantity_key("bed.height", dims::length, "", "bed top above the floor (packing target)", 0, inf, false));
  s.push_back(quantity_key("bed.diameter", dims::length, "", "grain diameter (mean of the uniform spread)", 0, inf, false));
  s.push_back(number_key("bed.spread", "0", "diameters uniform in d (1 -/+ spread) by number", 0, 0.5));
  s.push_back(quantity_key("bed.density", dims::density, "2650 kg/m^3", "grain density (Table 5.1: 2650; Table 7.1: 2600)", 0, inf, false));
  s.push_back(number_key("bed.porosity", "0.4", "packing target porosity (areal in 2D)", 0, 1, false, false));
  s.push_back(integer_key("bed.seed", "1", "random seed of the packing", 0, 9e15));
  s.push_back(integer_key("bed.settle_steps", "20000", "most steps of the packing's final settling", 0, 1e9));
  // ---- contact (Table 5.1) ----
  s.push_back(quantity_key("contact.normal_stiffness", dims::stiffness, "1e8 N/m", "linear normal stiffness kn (grains and walls)", 0, inf, false));
  s.push_back(quantity_key("contact.shear_stiffness", dims::stiffness, "1e8 N/m", "linear tangential stiffness ks", 0, inf, false));
  s.push_back(number_key("contact.friction", "0.5", "Coulomb friction coefficient (grains, and walls unless contact.wall_friction is set)", 0, 10));
  s.push_back(number_key("contact.wall_friction", "0.5", "Coulomb friction coefficient of grain-wall contacts (Table 5.1's wall friction); unset: contact.friction", 0, 10));
  s.push_back(number_key("contact.local_damping", "0.1", "PFC local damping alpha (Table 5.1)", 0, 1, true, false));
  s.push_back(number_key("contact.time_step_safety", "0.2", "dt = safety sqrt(m_min / k_max) (preset)", 0, 1, false, true));
  s.push_back(quantity_key("contact.skin", dims::length, "0 m", "Verlet skin; 0 = 0.1 d (preset)", 0, inf));
  s.push_back(bool_key("contact.edge_correction", "true", "remove velocity Verlet's energy error on a contact's first and last step (docs/dem.md); false: plain Verlet as PFC and the peers, up to 11% faster on rattling beds"));
  // ---- pipe ----
  s.push_back(quantity_key("pipe.radius", dims::length, "0 m", "outer radius of a pipe across the box, centred on x; 0 = no pipe", 0, inf));
  s.push_back(quantity_key("pipe.centre_height", dims::length, "0 m", "height of the pipe's axis above the floor (0: a semicircular pipe on the floor)", 0, inf));
  // ---- defect ----
  s.push_back(text_key("defect.kind", "none", {"none", "floor", "side", "pipe"},
                       "where the hole is: none, the floor (centred), the side wall x = 0 (lateral orifice), or the pipe"));
  s.push_back(text_key("defect.shape", "slot", {"slot", "square", "circle"}, "slot (2D; in 3D a slit along the whole pipe, defect.kind = \"pipe\"); square or circle (3D)"));
  s.push_back(quantity_key("defect.size", dims::length, "0 m", "slot width, square side or circle diameter", 0, inf));
  s.push_back(quantity_key("defect.height", dims::length, "0 m", "side orifice: centre height above the floor", 0, inf));
  s.push_back(quantity_key("defect.offset", dims::length, "0 m", "floor hole: centre offset along x from the box centre"));
  s.push_back(quantity_key("defect.angle", dims::angle, "90 deg", "pipe defect: position alpha on the pipe (90 deg crown, 0 springline, -90 deg invert)", -3.1415926535897932, 3.1415926535897932));
  // ---- water ----
  s.push_back(quantity_key("water.depth", dims::length, "0 m", "initial water depth above the sand surface", 0, inf));
  s.push_back(quantity_key("water.conductivity", dims::velocity, "0.025 m/s", "k0: hydraulic conductivity at the packed porosity (Ch. 5: 0.025, Sec. 7.3.2: 0.074)", 0, inf, false));
  s.push_back(quantity_key("water.reservoir_area", dims::area, "0 m^2", "plan area of the reservoir (2D: m^2 per m); 0 = the box's", 0, inf));
  s.push_back(quantity_key("water.inlet_head", dims::length, "0 m", "floor inlet: total head above the initial free surface at t = 0 (0 and rate 0: no inlet)"));
  s.push_back(quantity_key("water.inlet_head_rate", dims::velocity, "0 m/s", "rise of the inlet head per second"));
  s.push_back(quantity_key("water.inlet_size", dims::length, "0 m", "inlet width (2D) or side (3D) centred in the floor; 0 = the whole floor", 0, inf));
  // ---- darcy ----
  s.push_back(text_key("darcy.grid", "cartesian", {"cartesian", "polar", "axisymmetric"},
                       "the grid's coordinates: Cartesian cells over the bed, (2D pipe scenes) the Polar grid around the pipe (Eq. 7.14), or (3D, a circular floor orifice) the axisymmetric (r, z) grid about the orifice's axis, r up to box.width in a wedge scene (else half the box)"));
  s.push_back(quantity_key("darcy.cell_size", dims::length, "0 m", "grid cell size (Polar: at the pipe surface, growing 6% per cell outwards); 0 = min(2 d, defect / 3) (preset)", 0, inf));
  s.push_back(quantity_key("darcy.outer_radius", dims::length, "0 m", "Polar: outer radius of the fluid domain (its arc carries the head of the sand surface); 0 = the bed surface. Cells outside the DEM bed keep the packed porosity", 0, inf));
  s.push_back(quantity_key("darcy.interval", dims::time, "0.01 s", "coupling interval (Appendix B: 0.01 s) (preset)", 0, inf, false));
  s.push_back(text_key("darcy.porosity_map", "exact", {"exact", "subsampled", "measurement-sphere"},
                       "porosity map grains -> cells: exact overlap, sub-sampled, or the measurement sphere of Appendix B (preset)"));
  s.push_back(quantity_key("darcy.measurement_radius", dims::length, "0 m", "darcy.porosity_map = \"measurement-sphere\": the radius of the sphere about each cell's centre (Appendix B states none); 0 = the sphere of the cell's volume", 0, inf));
  s.push_back(text_key("darcy.closure", "darcy-consistent", {"darcy-consistent", "ergun-wenyu"},
                       "drag on the grains: the Darcy-consistent seepage force gamma_w i shared by a cell's grains (the validations'), or Ergun / Wen-Yu on the relative velocity q/n - v (Eqs. 5.3-5.6, the thesis's); ergun-wenyu is built in for guo-run4's and slot-2d-14T's combinations (3D [gravity, walls, darcy, buoyancy, supply] on the Cartesian grid, 2D [... , supply, water-level] on the Polar grid) (other closures: a C++ scene, coupling/closures.hpp)"));
  s.push_back(number_key("darcy.tolerance", "1e-10", "relative residual of the steady solve (preset)", 0, 1e-2, false));
  s.push_back(number_key("darcy.max_porosity", "0.9", "upper clamp of the cell porosity in k(e) = k0 f(e)/f(e0) (Sec. 5.2.3; the thesis states none): a looser cell conducts as if at this porosity", 0, 1, false, false));
  s.push_back(text_key("darcy.flow_law", "darcy", {"darcy", "forchheimer"},
                       "water flow law: Darcy's (Eq. 5.1, the thesis) or Forchheimer's |i| = |q|/k + b |q|^2 with Ergun's b (not the thesis; for pore Re >> 10 at a defect)"));
  s.push_back(bool_key("darcy.relative_flux", "false", "darcy-consistent closure: Darcy's law on the flux relative to the grain, f = gamma_w V_p (i - n v_p / k(n)) / (1 - n), so the water damps grain motion (a bed sinks at k (G_s - 1)(1 - n)/n); false: the force of a bed at rest whatever the grains' speed (the validations'). Not with ergun-wenyu (already relative) or the Forchheimer law"));
  s.push_back(number_key("darcy.forchheimer_constant", "1.75", "Ergun's inertial constant c_E in b = c_E (1 - n) / (g n^3 d) (darcy.flow_law = \"forchheimer\")", 0, 10, false));
  // ---- supply ----
  s.push_back(quantity_key("supply.thickness", dims::length, "0 m", "insertion box above the sand surface; 0 = 4 d", 0, inf));
  s.push_back(quantity_key("supply.interval", dims::time, "0 s", "the grains lost over each interval go back in at its end, at once (the thesis replaces its top layer every 10,000 steps, Sec. 5.3); 0 = each grain at once. A checkpoint waits until no lost grain is pending, so with an interval it is taken just after a batch went in", 0, inf));
  // ---- run ----
  s.push_back(quantity_key("run.duration", dims::time, "", "simulated time (sinkhole-run --until overrides)", 0, inf, false));
  s.push_back(quantity_key("run.window_start", dims::time, "-1 s", "averaging window start; < 0 = automatic (second half of the run)"));
  s.push_back(quantity_key("run.window_end", dims::time, "-1 s", "averaging window end; < 0 = the end of the run"));
  s.push_back(integer_key("run.threads", "1", "OpenMP threads (sinkhole-run --threads overrides)", 1, 256));
  s.push_back(quantity_key("run.jam_time", dims::time, "0.2 s", "no grain lost for this long with an open defect: `jammed`", 0, inf, false));
  // ---- output ----
  s.push_back(quantity_key("output.every", dims::time, "0.005 s", "interval of the timeseries.csv rows", 0, inf, false));
  s.push_back(integer_key("output.snapshot_every", "0", "VTK snapshot every N steps; 0 = first and last only", 0, 9e15));
  s.push_back(quantity_key("output.checkpoint_every", dims::time, "0.1 s", "write checkpoint.bin every this much simulated time", 0, inf, false));
  s.push_back(number_key("output.checkpoint_minutes", "5", "also write one at the next sync point after this many wall minutes", 0, inf, false));
  s.push_back(quantity_key("output.sync_every", dims::time, "0.02 s", "sync points (state re-seated from its saved form; see docs/scenes.md)", 0, inf, false));
  return s;
}

/// Reads a scene file: the schema's checks, with the defaults of the preset keys taken from the
/// `accuracy` preset (scene/accuracy.hpp; lengths in grain diameters); keys the file sets win.
inline Config load_scene_config(std::string_view text, const std::string& source) {
  const Config first = parse_config(text, source, scene_schema());
  const auto& preset = accuracy_preset(first.text("accuracy"));
  Schema schema = scene_schema();
  for (const auto& [key, value] : preset_keys(preset, first.si("bed.diameter") * units::si::meter))
    for (auto& spec : schema)
      if (spec.key == key) spec.default_text = value;
  return parse_config(text, source, schema);
}

/// Keys that act only through an effect, written in a scene that does not list it: one message
/// each ("file:line: key 'water.depth' has no effect: ..."), for the caller to warn with. A dry
/// variant of a wet scene (its effects list cut) then runs, but says what it ignores.
inline std::vector<std::string> keys_without_their_effect(const Config& c) {
  auto effects_of = [](const std::string& key) -> std::vector<std::string> {  // any one of them uses it
    if (key == "water.depth") return {"darcy", "buoyancy"};  // buoyancy alone: a still free surface
    if (key == "water.reservoir_area") return {"water-level"};
    if (key.rfind("water.", 0) == 0 || key.rfind("darcy.", 0) == 0) return {"darcy"};
    if (key.rfind("supply.", 0) == 0) return {"supply"};
    return {};
  };
  std::vector<std::string> out;
  for (const auto& key : c.given_keys()) {
    const auto e = effects_of(key);
    if (!e.empty() && std::none_of(e.begin(), e.end(), [&](const std::string& x) { return c.has("effects", x); }))
      out.push_back(c.where(key) + " has no effect: the scene's effects do not include " + detail::join(e, " or "));
  }
  return out;
}

}  // namespace sinkhole::scene
