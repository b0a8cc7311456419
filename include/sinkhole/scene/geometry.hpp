#pragma once
// SceneGeometry<Dim>: the scene file's geometry, bed and water keys in SI doubles, checked for
// consistency (a defect larger than the box, a box smaller than one grain, ...) with messages that
// name the key and its line. Shared by every effect's setup.
#include <algorithm>
#include <cmath>
#include <string>

#include "../core/constants.hpp"
#include "../core/error.hpp"
#include "../core/vec.hpp"
#include "../dem/walls/wall.hpp"
#include "config.hpp"

namespace sinkhole::scene {

enum class DefectPlace { none, floor, side, pipe };

template <int Dim>
struct SceneGeometry {
  using VecD = Vec<Dim>;
  static constexpr int up = Dim - 1;
  VecD lo = VecD::Zero(), hi = VecD::Zero();  // the container
  bool periodic = false;                      // every horizontal side periodic (no side walls)
  bool periodic_y = false;                    // 3D: only the sides y = 0, depth (along the pipe)
  bool wedge = false;                         // 3D: the quarter x, y >= 0 of a 2 width square box,
                                              // its sides x = 0, y = 0 rotationally periodic
  double bed_height = 0, diameter = 0, spread = 0, density = 0, porosity = 0;
  DefectPlace place = DefectPlace::none;
  dem::Defect defect{};
  VecD defect_centre = VecD::Zero();          // on the wall's plane (pipe: on its surface)
  double defect_elevation = 0;                // vertical coordinate of the defect's centre
  double pipe_radius = 0;                     // 0: no pipe
  VecD pipe_centre = VecD::Zero();            // on the pipe's axis (3D: the axis is along y)
  double defect_angle = 0;                    // pipe defect: alpha (rad; pi/2 = crown)
  double water_depth = 0;
  double inlet_head = 0, inlet_rate = 0, inlet_size = 0;

  double extent(int a) const { return hi[a] - lo[a]; }
  /// Plan area of the container (2D: its width, m^2 per m; a wedge: the whole square box).
  double plan_area() const {
    double a = wedge ? 4.0 : 1.0;
    for (int k = 0; k < up; ++k) a *= extent(k);
    return a;
  }
  /// What the simulated grains stand for: 4 quarters in a wedge scene, else 1.
  double copies() const { return wedge ? 4.0 : 1.0; }
  bool has_inlet() const { return inlet_head != 0.0 || inlet_rate != 0.0; }
  bool has_pipe() const { return pipe_radius > 0.0; }
  /// Whether horizontal axis a (< up) is periodic.
  bool periodic_along(int a) const { return periodic || (periodic_y && a == 1); }
  /// Horizontal distance of x from the defect's axis (floor) or from its wall (side, x).
  double distance_from_defect(const VecD& x) const {
    if (place == DefectPlace::side) return x[0] - lo[0];
    double d2 = 0.0;
    for (int k = 0; k < up; ++k) d2 += (x[k] - defect_centre[k]) * (x[k] - defect_centre[k]);
    return std::sqrt(d2);
  }
};

template <int Dim>
SceneGeometry<Dim> read_geometry(const Config& c) {
  SceneGeometry<Dim> g;
  constexpr int up = Dim - 1;
  const double W = c.si("box.width"), D = c.si("box.depth"), H = c.si("box.height");
  if constexpr (Dim == 3) require(D > 0.0, c.where("box.depth") + ": a 3D box needs a depth > 0");
  g.hi[0] = W;
  if constexpr (Dim == 3) g.hi[1] = D;
  g.hi[up] = H;
  g.periodic = c.flag("box.periodic");
  g.wedge = c.flag("box.wedge");
  g.periodic_y = c.flag("box.periodic_y");
  if (g.periodic_y) {
    require(Dim == 3, c.where("box.periodic_y") + ": only a 3D box has sides along y");
    require(!g.periodic, c.where("box.periodic_y") + ": box.periodic already makes every side periodic");
  }
  if (g.wedge) {
    require(Dim == 3, c.where("box.wedge") + ": a rotationally periodic wedge is a 3D scene");
    require(!g.periodic && !g.periodic_y, c.where("box.wedge") + ": a wedge scene cannot also be periodic (box.periodic)");
    require(std::abs(W - D) <= 1e-9 * W, c.where("box.depth") + ": a wedge scene's quarter box is square (box.depth = box.width)");
  }
  g.bed_height = c.si("bed.height");
  g.diameter = c.si("bed.diameter");
  g.spread = c.number("bed.spread");
  g.density = c.si("bed.density");
  g.porosity = c.number("bed.porosity");
  const double d_max = g.diameter * (1.0 + g.spread);
  for (int k = 0; k < up; ++k)
    require(g.extent(k) >= 3.0 * d_max, c.where(k == 0 ? "box.width" : "box.depth") +
                                            ": the box must be at least three grain diameters wide");
  require(g.bed_height >= 2.0 * d_max, c.where("bed.height") + ": the bed must be at least two grain diameters high");
  require(g.bed_height < H, c.where("bed.height") + ": the bed must be lower than box.height");
  // what the run would cost, before packing: refuse beds and time steps beyond reach
  const double d_min = g.diameter * (1.0 - g.spread);
  double bed = g.bed_height;
  for (int k = 0; k < up; ++k) bed *= g.extent(k);
  const double v_grain = Dim == 3 ? constants::pi / 6.0 * d_min * d_min * d_min : constants::pi / 4.0 * d_min * d_min;
  const double grains = bed * (1.0 - g.porosity) / v_grain;
  require(grains <= 2e6, c.where("box.width") + ": the bed would hold about " + std::to_string(std::lround(grains)) +
                             " grains (at most 2,000,000)");
  const double m_min = g.density * constants::pi / 6.0 * d_min * d_min * d_min;
  const double dt = c.number("contact.time_step_safety") *
                    std::sqrt(m_min / std::max(c.si("contact.normal_stiffness"), c.si("contact.shear_stiffness")));
  const double steps = c.si("run.duration") / dt;
  require(steps <= 1e10, c.where("contact.normal_stiffness") + ": the time step would be " + std::to_string(dt) +
                             " s, " + std::to_string(steps) + " steps for run.duration (at most 1e10)");

  g.pipe_radius = c.si("pipe.radius");
  if (g.has_pipe()) {
    const double R = g.pipe_radius, hc = c.si("pipe.centre_height");
    for (int k = 0; k < up; ++k) g.pipe_centre[k] = 0.5 * (g.lo[k] + g.hi[k]);
    g.pipe_centre[up] = hc;
    require(2.0 * R + 6.0 * d_max <= W, c.where("pipe.radius") + ": the pipe and three grain diameters on each side must fit in box.width");
    require(hc + R + 2.0 * d_max <= g.bed_height,
            c.where("pipe.centre_height") + ": the pipe's top must lie at least two grain diameters below bed.height");
  }
  const std::string kind = c.text("defect.kind"), shape = c.text("defect.shape");
  g.place = kind == "floor"  ? DefectPlace::floor
            : kind == "side" ? DefectPlace::side
            : kind == "pipe" ? DefectPlace::pipe
                             : DefectPlace::none;
  if (g.place == DefectPlace::pipe) require(g.has_pipe(), c.where("defect.kind") + ": a pipe defect needs a pipe (pipe.radius > 0)");
  if (g.wedge)
    require(g.place != DefectPlace::side && g.place != DefectPlace::pipe && !g.has_pipe(),
            c.where("box.wedge") + ": a wedge scene is axisymmetric: its defect is a floor orifice on the axis, no pipe");
  if (g.place != DefectPlace::none) {
    const double size = c.si("defect.size");
    require(size > 0.0, c.where("defect.size") + ": an open defect needs a size > 0");
    if constexpr (Dim == 2)
      require(shape == "slot", c.where("defect.shape") + ": a 2D defect is a slot");
    else  // a 3D slot: a slit along the whole pipe (the thesis's slice of a 2D run, Sec. 7.3.2)
      require(shape != "slot" || g.place == DefectPlace::pipe,
              c.where("defect.shape") + ": a 3D orifice in a wall is a square or a circle (a slot is a slit along a pipe)");
    g.defect = dem::Defect{shape == "slot" ? dem::DefectShape::slot
                                           : shape == "square" ? dem::DefectShape::square : dem::DefectShape::circle,
                           size};
    if (g.place == DefectPlace::floor && g.wedge) {  // on the wedge's axis, the box's corner (0, 0)
      require(c.si("defect.offset") == 0.0, c.where("defect.offset") + ": a wedge scene's orifice lies on its axis");
      require(shape == "circle", c.where("defect.shape") + ": a wedge scene's orifice is a circle about its axis");
      require(0.5 * size < std::min(W, D), c.where("defect.size") + ": the orifice's radius must be smaller than box.width");
      g.defect_elevation = 0.0;
    } else if (g.place == DefectPlace::floor) {
      for (int k = 0; k < up; ++k) g.defect_centre[k] = 0.5 * (g.lo[k] + g.hi[k]);
      g.defect_centre[0] += c.si("defect.offset");
      for (int k = 0; k < up; ++k)
        require(g.defect_centre[k] - 0.5 * size > g.lo[k] && g.defect_centre[k] + 0.5 * size < g.hi[k],
                c.where("defect.size") + ": the floor hole (with defect.offset) does not fit in the box");
      g.defect_elevation = 0.0;
    } else if (g.place == DefectPlace::pipe) {
      const double R = g.pipe_radius, alpha = c.si("defect.angle");
      require(size < 2.0 * R, c.where("defect.size") + ": the defect is wider than the pipe's diameter");
      g.defect_angle = alpha;
      g.defect_centre = g.pipe_centre;
      g.defect_centre[0] += R * std::cos(alpha);
      g.defect_centre[up] += R * std::sin(alpha);
      require(g.defect_centre[up] > 0.0, c.where("defect.angle") + ": the defect lies below the floor");
      g.defect_elevation = g.defect_centre[up];
    } else {
      require(!g.periodic, c.where("defect.kind") + ": a side orifice needs side walls (box.periodic = false)");
      const double h = c.si("defect.height");
      g.defect_centre[0] = 0.0;
      if constexpr (Dim == 3) g.defect_centre[1] = 0.5 * D;
      g.defect_centre[up] = h;
      require(h - 0.5 * size >= 0.0 && h + 0.5 * size <= g.bed_height,
              c.where("defect.height") + ": the side orifice must lie between the floor and the bed top");
      if constexpr (Dim == 3) require(size < D, c.where("defect.size") + ": the side orifice is wider than the box");
      g.defect_elevation = h;
    }
  }
  g.water_depth = c.si("water.depth");
  g.inlet_head = c.si("water.inlet_head");
  g.inlet_rate = c.si("water.inlet_head_rate");
  g.inlet_size = c.si("water.inlet_size");
  for (int k = 0; k < up; ++k)
    require(g.inlet_size <= g.extent(k), c.where("water.inlet_size") + ": the inlet is wider than the box");
  return g;
}

}  // namespace sinkhole::scene
