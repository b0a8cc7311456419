// sinkhole-run: runs a coupled DEM-Darcy (or dry DEM) scene from a scene file or a built-in one.
//   sinkhole-run                      the built-in `default` (about a minute on one core)
//   sinkhole-run SCENE.toml           a scene file (keys: docs/scenes.md)
//   sinkhole-run --builtin guo-run4   a built-in reference scene (--list shows them)
//   options: --until TIME ("0.2" s or "200 ms"), --threads N, --out DIR (default results/<name>/),
//            --window T0,T1 (averaging window), --resume DIR (continue a killed run), --quiet,
//            --timing (the DEM step's time per thread and phase), --schema (the key reference)
// Outputs (scene/run.hpp): timeseries.csv, summary.json, VTK snapshots, checkpoint.bin
// (and timing.txt with --timing).
// Bad input (an unreadable scene file, a missing, unknown or ill-typed key, a geometry that does
// not fit): one line on stderr naming the key and its line, exit status 2, nothing written.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <sinkhole/core/unit_string.hpp>
#include <sinkhole/io/checkpoint.hpp>
#include <sinkhole/scene/schema.hpp>

#include "builtin_scenes.hpp"
#include "kinds.hpp"

namespace {

using sinkhole::Error;
using sinkhole::require;
namespace scene = sinkhole::scene;

double parse_time(const std::string& text, const std::string& flag) {
  try {
    std::size_t used = 0;
    const double x = std::stod(text, &used);
    if (used == text.size()) {
      require(std::isfinite(x) && x >= 0.0, flag + ": the time must be >= 0, got '" + text + "'");
      return x;
    }
  } catch (const std::invalid_argument&) {
  } catch (const std::out_of_range&) {
    throw Error(flag + ": '" + text + "' is out of range");
  }
  double x = 0.0;
  try {
    x = sinkhole::units_text::parse_si(text, sinkhole::units_text::time_dim);
  } catch (const Error& e) {
    throw Error(flag + ": " + e.what());
  }
  require(std::isfinite(x) && x >= 0.0, flag + ": the time must be >= 0, got '" + text + "'");
  return x;
}

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(path + ": cannot open the scene file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

const sinkhole::run::Kind& pick(const scene::Config& c) {
  auto want = c.list("effects");
  std::sort(want.begin(), want.end());
  want.erase(std::unique(want.begin(), want.end()), want.end());
  std::string offered, closures;  // closures: those built in for this combination
  for (const auto& k : sinkhole::run::kinds()) {
    auto have = k.effects;
    std::sort(have.begin(), have.end());
    const bool wet = std::find(have.begin(), have.end(), "darcy") != have.end();
    if (k.dimension == c.integer("dimension") && have == want && (!wet || k.grid == c.text("darcy.grid"))) {
      if (!wet || k.closure == c.text("darcy.closure")) return k;
      closures += (closures.empty() ? "" : ", ") + k.closure;
    }
    offered += offered.empty() ? "" : "; ";
    offered += std::to_string(k.dimension) + "D [";
    for (std::size_t i = 0; i < k.effects.size(); ++i) offered += (i ? ", " : "") + k.effects[i];
    offered += "]";
    if (wet) offered += " on a " + k.grid + " grid with the " + k.closure + " closure";
  }
  if (!closures.empty())
    throw Error(c.where("darcy.closure") + ": this combination of effects and grid is built into sinkhole-run with the " +
                closures + " closure only");
  throw Error(c.where("effects") + ": this combination is not built into sinkhole-run; it offers: " + offered);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sinkhole-run: coupled DEM-Darcy scenes of sand washed into a defective pipe (Tang, "
               "Mechanisms of Soil Erosion due to Defective Sewer Pipes). With no argument it runs "
               "the built-in scene 'default'."};
  std::string file, builtin, until, out, window, resume;
  int threads = -1;  // -1: the scene file's run.threads
  bool quiet = false, list = false, schema = false, timing = false;
  app.add_option("scene", file, "scene file (TOML; keys in docs/scenes.md)");
  app.add_option("--builtin", builtin, "a built-in scene (see --list)");
  app.add_option("--until", until, "simulated duration: seconds, or a unit string such as \"200 ms\"");
  app.add_option("--threads", threads, "OpenMP threads (results do not depend on it)");
  app.add_option("--out", out, "folder for the run's files (default results/<name>/)");
  app.add_option("--window", window, "averaging window T0,T1 (seconds or unit strings)");
  app.add_option("--resume", resume, "continue the run whose files are in this folder");
  app.add_flag("--quiet", quiet, "no progress line");
  app.add_flag("--timing", timing, "the DEM step's time per thread and phase: a table on stderr and in timing.txt");
  app.add_flag("--list", list, "list the built-in scenes");
  app.add_flag("--schema", schema, "print the scene-file key reference (markdown)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "sinkhole-run: " << e.what() << '\n';
    return 2;
  }
  if (list) {
    for (const auto& b : sinkhole::run::builtin_scenes()) std::cout << b.name << '\n';
    return 0;
  }
  if (schema) {
    std::cout << scene::schema_markdown(scene::scene_schema());
    return 0;
  }
  scene::Config cfg;
  std::string text;
  scene::RunOptions opt;
  try {
    require(threads == -1 || threads >= 1, "--threads: must be >= 1, got " + std::to_string(threads));
    require(int(!file.empty()) + int(!builtin.empty()) + int(!resume.empty()) <= 1,
            "give one of: a scene file, --builtin NAME, --resume DIR");
    std::string source;
    if (!resume.empty()) {
      opt.resume = true;
      opt.out = resume;
      const auto ck = std::filesystem::path(resume) / "checkpoint.bin";
      require(std::filesystem::exists(ck), "--resume: no checkpoint.bin in '" + resume + "'");
      // the checkpoint holds the scene file's text: read just its header
      auto in = sinkhole::io::load_checkpoint(ck);
      in.section("run");
      in.read(text, "the scene file");
      in.read(source, "the scene file's name");
    } else if (!file.empty()) {
      text = read_text(file);
      source = file;
    } else {
      const std::string name = builtin.empty() ? "default" : builtin;
      const auto* b = sinkhole::run::find_builtin(name);
      if (!b) {
        std::string names;
        for (const auto& s : sinkhole::run::builtin_scenes()) names += (names.empty() ? "" : ", ") + s.name;
        throw Error("--builtin: no built-in scene '" + name + "' (there are: " + names + ")");
      }
      text = b->text;
      source = "builtin:" + name + ".toml";
    }
    cfg = scene::load_scene_config(text, source);
    if (!until.empty()) {
      opt.until = parse_time(until, "--until");
      require(opt.until > 0.0, "--until: the duration must be > 0");
      cfg.set_si("run.duration", opt.until);
    }
    if (threads > 0) cfg.set_si("run.threads", threads);
    if (!window.empty()) {
      const auto comma = window.find(',');
      require(comma != std::string::npos, "--window: expected T0,T1, got '" + window + "'");
      opt.window_start = parse_time(window.substr(0, comma), "--window");
      opt.window_end = parse_time(window.substr(comma + 1), "--window");
      require(opt.window_end > opt.window_start, "--window: T1 must exceed T0");
    }
    if (!opt.resume) opt.out = out.empty() ? std::filesystem::path("results") / cfg.text("name") : std::filesystem::path(out);
    opt.progress = !quiet;
    opt.timing = timing;
    for (const auto& m : scene::keys_without_their_effect(cfg)) std::cerr << "warning: " << m << '\n';
    const auto& kind = pick(cfg);
    const auto s = kind.run(cfg, text, opt);
    std::printf("%s: %s\n", cfg.text("name").c_str(), cfg.text("description").c_str());
    std::printf("  simulated %.4g s in %.1f s wall (%.3g particle-steps/s), %zu grains at the end\n",
                s.simulated_seconds, s.wall_seconds, s.particle_steps_per_s, s.grains);
    std::printf("  window [%.4g, %.4g] s: sand %.4g m^3/s (solid%s), water %.4g m^3/s%s\n", s.t0, s.t1, s.sand_rate,
                s.per_unit_width ? ", per m" : "", s.water_rate, s.per_unit_width ? " per m" : "");
    for (const auto& e : s.events) std::printf("  event %s at t = %.4g s\n", e.name.c_str(), e.t);
    std::printf("  files in %s\n", opt.out.string().c_str());
    return 0;
  } catch (const Error& e) {
    std::cerr << "sinkhole-run: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sinkhole-run: internal error: " << e.what() << '\n';
    return 3;
  }
}
