#pragma once
// sinkhole::scene -- scenes with compile-time effects, scene files and the runner (docs/scenes.md).
//   scene/accuracy.hpp  fast / balanced / accurate presets of the solver knobs (docs/accuracy-cost.md)
//   scene/probes.hpp    measurement spheres and head probes from a [[probe]] array
//   scene/config.hpp    schema-driven TOML with unit strings; one-line errors naming file:line:key
//   scene/schema.hpp    scene_schema(): every key of a scene file
//   scene/geometry.hpp  SceneGeometry<Dim>: box, bed, defect, water in SI, checked
//   scene/effects.hpp   Gravity, Walls, DarcyFlow<Solver, Closure>, Buoyancy, Supply, WaterLevel
//   scene/scene.hpp     Scene<Dim, Coord, Effects...>: build, step, counters, save / restore
//   scene/run.hpp       run_scene<SceneT>(config, text, options): outputs, sync points, checkpoints
#include "scene/accuracy.hpp"
#include "scene/config.hpp"
#include "scene/effects.hpp"
#include "scene/geometry.hpp"
#include "scene/probes.hpp"
#include "scene/run.hpp"
#include "scene/scene.hpp"
#include "scene/schema.hpp"
