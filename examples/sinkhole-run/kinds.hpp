#pragma once
// The scene types sinkhole-run instantiates (one translation unit each, run_*.cpp): a scene file's
// `dimension` and `effects` pick one. Only the combinations the built-in scenes use are compiled
// in (each costs a minute of compile time); others need a C++ scene (scene/scene.hpp).
#include <string>
#include <vector>

#include <sinkhole/scene/config.hpp>
#include <sinkhole/scene/run.hpp>

namespace sinkhole::run {

using RunFn = scene::RunSummary (*)(const scene::Config&, const std::string&, scene::RunOptions);

struct Kind {
  int dimension;
  std::vector<std::string> effects;  // as listed in a scene file (sorted on lookup)
  RunFn run;
  std::string grid = "cartesian";    // darcy.grid of the scenes with water
  std::string closure = "darcy-consistent";  // darcy.closure of the scenes with water
};

const std::vector<Kind>& kinds();

}  // namespace sinkhole::run

#define SINKHOLE_RUN_KIND_ON(fn, Dim, Coord, ...)                                                        \
  namespace sinkhole::run {                                                                            \
  scene::RunSummary fn(const scene::Config& c, const std::string& text, scene::RunOptions o) {         \
    return scene::run_scene<scene::Scene<Dim, Coord, __VA_ARGS__>>(c, text, std::move(o));             \
  }                                                                                                    \
  }
#define SINKHOLE_RUN_KIND(fn, Dim, ...) SINKHOLE_RUN_KIND_ON(fn, Dim, Cartesian<Dim>, __VA_ARGS__)
