#pragma once
// sinkhole::coupling -- the DEM–Darcy coupling of Ch. 5 / Appendix B (docs/coupling.md).
//
// API (stable; additions only):
//   closures.hpp      Stokes, White, ErgunWenYu, Gidaspow, DiFelice (VelocityDrag<DragLaw>:
//                     f = c(d, n, |u_r|) u_r, u_r = q/n - v_p), DarcyConsistent (the cell's seepage
//                     force gamma_w i V_cell shared by its grains by volume; exact total)
//   buoyancy.hpp      buoyancy_force<Dim>(V_p, rho_f, g)                            Eq. 5.2
//   overlap.hpp       circle_rect_area (exact), sphere_box_volume (high order), sphere_cap_volume,
//                     lens_volume, lens_area
//   voidage.hpp       porosity_3d_from_2d(n2d, VoidageConversion::kawaguchi_1998 | slab_spheres)
//   porosity_map.hpp  PorosityMap<Coord>(grid, PorositySettings{method, subsamples,
//                     measurement_radius, conversion, periodic, wedge_angle}).map(particles)
//                     -> PorosityField{porosity, areal_voidage, solid_by_centre, solid, ...}
//   water_level.hpp   WaterLevel(WaterLevelSettings{initial_level, sand_surface, area,
//                     sand_porosity, drain_level, datum}); advance(Q, dt, t); events
//                     `water-below-sand`, `drained`                              Eqs. 3.6/4.8
//   darcy_coupling.hpp DarcyCoupling<Coord, Closure>(flow, DarcyCouplingSettings{interval (0.01 s),
//                     law {k0, n0, n_min, n_max}, porosity, interpolation, buoyancy,
//                     pressure_gradient_force, reynolds_limit, solver, top_patch,
//                     track_water_level, water, warn}) -- a DEM effect (pre_force: initial
//                     exchange; add_force: buoyancy + drag; post_step: exchange every interval);
//                     exchange(particles, t) -> ExchangeReport; last_exchange(), events(),
//                     water_level(), max_reynolds(), total_drag(p), seepage_force();
//                     coupling::advance(sys, fluid, duration, effects...)
//   ../dem/supply_layer.hpp  dem::SupplyLayer<Dim>({lo, hi}) (post_step effect: re-inserts eroded
//                     grains at the top tagged `supplied`), GrainLedger
#include "coupling/buoyancy.hpp"
#include "coupling/closures.hpp"
#include "coupling/darcy_coupling.hpp"
#include "coupling/overlap.hpp"
#include "coupling/porosity_map.hpp"
#include "coupling/voidage.hpp"
#include "coupling/water_level.hpp"
#include "dem/supply_layer.hpp"
