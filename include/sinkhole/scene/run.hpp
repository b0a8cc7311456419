#pragma once
// run_scene<SceneT>(config, options): runs a Scene with the outputs of sinkhole-run, into one
// folder (results/<name>/ or --out):
//   timeseries.csv  one row every output.every: t (s), sand_rate (solid m^3/s over the row's
//                   interval; 2D per m), water_rate (Q_w of the last exchange, m^3/s; 2D per m),
//                   water_level (m), void_depth (sand surface minus the top of the grains over the
//                   defect, m), max_re (largest pore Re of the last exchange), kinetic_energy and
//                   rotational_energy (J), grains, sand_volume and water_volume (cumulative),
//                   original_volume (solid volume of the original grains in the domain: Fig. 5.11);
//                   then the columns of the scene file's [[probe]] tables (scene/probes.hpp:
//                   measurement-sphere porosity, stress, grain velocity; head probes);
//                   numbers with 17 significant digits (a resumed run reproduces it bit for bit)
//   summary.json    sand_rate, water_rate, window, ratio, erosion_angle_deg, max_re, grains,
//                   simulated_seconds, wall_seconds, particle_steps_per_s, events, per_unit_width
//   grains_<step>.vtp (+ flow_<step>.vtr with head, porosity, conductivity, q for a wet scene)
//                   every output.snapshot_every steps, and at the start and the end
//   checkpoint.bin  the whole state (Scene::save) with the scene file's text
// and a progress line on stderr (simulated time, wall time, ETA) every few seconds; with
// RunOptions::timing (sinkhole-run --timing) the DEM step's time per thread and phase
// (dem/step_timing.hpp) as a table on stderr and in timing.txt at the end.
//
// Sync points (every output.sync_every of simulated time, at the first step after it where no
// grain waits for re-insertion): the scene is saved to bytes and rebuilt from them -- the very path
// of --resume. A checkpoint file is those bytes, written at a sync point every
// output.checkpoint_every of simulated time or after output.checkpoint_minutes of wall time. So a
// run killed at any moment and resumed from its last checkpoint repeats the uninterrupted run bit
// for bit (the wall clock decides only whether bytes are written, never the trajectory).
// The averaging window, unless given: the second half of the run, [t_end / 2, t_end].
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "../dem/erosion_angle.hpp"
#include "../io/checkpoint.hpp"
#include "../io/vtk.hpp"
#include "config.hpp"
#include "probes.hpp"
#include "scene.hpp"
#include "schema.hpp"

namespace sinkhole::scene {

struct RunOptions {
  std::filesystem::path out;        // output folder (created when the scene has been built)
  bool progress = true;             // progress line on stderr
  double window_start = -1.0;       // s; < 0: from the scene file or automatic
  double window_end = -1.0;
  bool resume = false;              // continue from out/checkpoint.bin
  double until = -1.0;              // s; >= 0: the duration given on the command line (--until)
  bool timing = false;              // the DEM step's time per thread and phase: timing.txt, stderr
  /// Called after every sync point with the scene time (tests: stop a run at a given point).
  std::function<bool(double)> stop_after_sync;
};

struct RunSummary {
  double sand_rate = 0, water_rate = 0, t0 = 0, t1 = 0, erosion_angle_deg = NAN, max_re = 0;
  bool has_ratio = false;
  double ratio = 0;
  std::size_t grains = 0;
  double simulated_seconds = 0, wall_seconds = 0, particle_steps_per_s = 0;
  std::vector<SceneEvent> events;
  bool per_unit_width = false;
  bool completed = false;
};

namespace detail {

inline std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", x);
  return b;
}

inline std::string summary_json(const RunSummary& s) {
  std::ostringstream o;
  o << "{\n";
  o << "  \"sand_rate\": " << json_number(s.sand_rate) << ",\n";
  o << "  \"water_rate\": " << json_number(s.water_rate) << ",\n";
  o << "  \"window\": [" << json_number(s.t0) << ", " << json_number(s.t1) << "],\n";
  o << "  \"ratio\": " << (s.has_ratio ? json_number(s.ratio) : "null") << ",\n";
  o << "  \"erosion_angle_deg\": " << json_number(s.erosion_angle_deg) << ",\n";
  o << "  \"max_re\": " << json_number(s.max_re) << ",\n";
  o << "  \"grains\": " << s.grains << ",\n";
  o << "  \"simulated_seconds\": " << json_number(s.simulated_seconds) << ",\n";
  o << "  \"wall_seconds\": " << json_number(s.wall_seconds) << ",\n";
  o << "  \"particle_steps_per_s\": " << json_number(s.particle_steps_per_s) << ",\n";
  o << "  \"events\": [";
  for (std::size_t k = 0; k < s.events.size(); ++k)
    o << (k ? ", " : "") << "{\"name\": \"" << s.events[k].name << "\", \"t\": " << json_number(s.events[k].t) << "}";
  o << "],\n";
  o << "  \"per_unit_width\": " << (s.per_unit_width ? "true" : "false") << "\n}\n";
  return o.str();
}

/// Cumulative value at time t from rows (t_k, v_k), linear between rows.
inline double at_time(const std::vector<double>& t, const std::vector<double>& v, double x) {
  if (t.empty()) return 0.0;
  if (x <= t.front()) return v.front();
  if (x >= t.back()) return v.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin());
  const double w = (x - t[k - 1]) / (t[k] - t[k - 1]);
  return v[k - 1] + w * (v[k] - v[k - 1]);
}

}  // namespace detail

/// The erosion angle (Fig. 5.10) of a scene: dem::erosion_angle_deg with the distance from the
/// defect (from its wall for a side defect) over the box's reach.
template <int Dim>
double erosion_angle_deg(const dem::Particles<Dim>& p, const SceneGeometry<Dim>& g) {
  double reach = 0.0;
  for (int a = 0; a < Dim - 1; ++a) reach = std::max(reach, g.place == DefectPlace::side && a == 0 ? g.extent(0) : 0.5 * g.extent(a));
  return dem::erosion_angle_deg<Dim>(p, [&g](const Vec<Dim>& x) { return g.distance_from_defect(x); }, g.diameter, reach,
                                     g.defect_elevation);
}

template <class SceneT>
class Runner {
public:
  static constexpr int Dim = SceneT::dim;

  Runner(Config cfg, RunOptions opt) : cfg_(std::move(cfg)), opt_(std::move(opt)) {}

  RunSummary run(const std::string& config_text) {
    namespace fs = std::filesystem;
    const auto wall0 = Clock::now();
    const fs::path ckpt = opt_.out / "checkpoint.bin";
    if (opt_.resume) {
      io::discard_stale_temporaries(ckpt);
      auto in = io::load_checkpoint(ckpt);
      read_header(in);
      read_probes();
      require(rows_.size() == rows_t_.size() * columns(),
              ckpt.string() + ": its time series has " + std::to_string(rows_t_.empty() ? 0 : rows_.size() / rows_t_.size()) +
                  " columns, this build writes " + std::to_string(columns()) + " (a checkpoint of another version)");
      scene_ = std::make_unique<SceneT>(cfg_, in);
      in.expect_end();
      start_timing();
    } else {
      text_ = config_text;
      read_probes();
      scene_ = std::make_unique<SceneT>(cfg_);  // validation and packing: nothing written before
      start_timing();
      fs::create_directories(opt_.out);
      write_snapshot();
    }
    const double duration = cfg_.si("run.duration");
    const double every = cfg_.si("output.every"), sync = cfg_.si("output.sync_every");
    const double ck_every = cfg_.si("output.checkpoint_every"), ck_wall = 60.0 * cfg_.number("output.checkpoint_minutes");
    const long snap = cfg_.integer("output.snapshot_every");
    const double jam = cfg_.si("run.jam_time");
    const bool open_defect = scene_->geometry().place != DefectPlace::none;
    auto last_write = Clock::now(), last_progress = Clock::now();
    if (!opt_.resume) {
      next_row_ = every;
      next_sync_ = sync;
      next_ck_ = ck_every;
    }
    double& next_row = next_row_;
    double& next_sync = next_sync_;
    double& next_ck = next_ck_;
    const double dt = scene_->system().time_step();
    if (rows_t_.empty()) add_row(0.0);
    std::uint64_t particle_steps = 0;
    bool stopped = false;
    // the ETA from this session's stepping alone (not the packing, nor a resumed run's past)
    const auto loop0 = Clock::now();
    const double loop_t0 = scene_->time();
    const auto eta = [&]() {
      const double done = scene_->time() - loop_t0;
      return done > 0.0 ? seconds_since(loop0) * (duration - scene_->time()) / done : 0.0;
    };
    while (scene_->time() < duration - 0.5 * dt) {
      scene_->step();
      particle_steps += scene_->system().size();
      const double t = scene_->time();
      if (snap > 0 && scene_->steps() % static_cast<std::uint64_t>(snap) == 0) write_snapshot();
      if (t >= next_row - 0.5 * dt) {
        add_row(t - last_row_t_);
        next_row += every;
        check_events(open_defect, jam);
      }
      if (t >= next_sync - 0.5 * dt && scene_->can_sync()) {
        while (next_sync <= t + 0.5 * dt) next_sync += sync;
        const bool write = t >= next_ck - 0.5 * dt ||
                           std::chrono::duration<double>(Clock::now() - last_write).count() >= ck_wall;
        if (t >= next_ck - 0.5 * dt)
          while (next_ck <= t + 0.5 * dt) next_ck += ck_every;
        resync(write ? &ckpt : nullptr, wall_before_ + seconds_since(wall0));
        if (write) last_write = Clock::now();
        if (opt_.stop_after_sync && opt_.stop_after_sync(t)) {
          stopped = true;
          break;
        }
      }
      if (opt_.progress && std::chrono::duration<double>(Clock::now() - last_progress).count() >= 2.0) {
        last_progress = Clock::now();
        progress(duration, seconds_since(wall0), eta());
      }
    }
    if (!stopped) {
      if (last_row_t_ < scene_->time() - 0.5 * dt) add_row(scene_->time() - last_row_t_);
      check_events(open_defect, jam);
      write_snapshot();
      write_timeseries();
    }
    const double wall = seconds_since(wall0);
    RunSummary s = summarise(wall_before_ + wall, particle_steps / std::max(wall, 1e-9));
    s.completed = !stopped;
    if (!stopped) {
      std::ofstream(opt_.out / "summary.json") << detail::summary_json(s);
      if (opt_.progress) progress(duration, wall, 0.0);
    }
    if (opt_.timing) {  // this invocation's steps
      bank_timing();
      const std::string table = timing_.table();
      std::ofstream(opt_.out / "timing.txt") << table;
      std::fputs(table.c_str(), stderr);
    }
    return s;
  }

  SceneT& scene() { return *scene_; }

private:
  using Clock = std::chrono::steady_clock;
  Config cfg_;
  RunOptions opt_;
  std::unique_ptr<SceneT> scene_;
  dem::StepTiming timing_;  // with opt_.timing: the steps of the Systems this run rebuilt
  std::string text_;
  double wall_before_ = 0.0;
  // rows: t, sand rate, water rate, level, void depth, max Re, KE, rot. KE, grains, sand vol, water vol,
  // original grains' vol,
  // then the probes' columns
  static constexpr std::size_t base_columns = 12;
  Probes<Dim> probes_;
  std::vector<double> rows_, rows_t_, rows_sand_, rows_water_;
  double last_row_t_ = 0.0, last_row_sand_ = 0.0;
  double next_row_ = 0.0, next_sync_ = 0.0, next_ck_ = 0.0;  // saved: a resumed run keeps the schedule
  int snapshots_ = 0;

  // The scene file's [[probe]] tables (the text is parsed again: Config keeps only the schema's keys).
  void read_probes() {
    std::istringstream is(text_);
    probes_ = parse_probes<Dim>(toml::parse(is, cfg_.source()), cfg_.source());
    if constexpr (!SceneT::has_darcy)
      for (const auto& h : probes_.heads())
        throw Error(cfg_.source() + ": probe '" + h.name + "': a head probe needs the darcy effect");
  }
  std::size_t columns() const { return base_columns + probes_.header().size(); }

  static double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  void add_row(double interval) {
    auto& s = *scene_;
    const double t = s.time();
    const double sand = s.sand_volume();
    const double rate = interval > 0.0 ? (sand - last_row_sand_) / interval : 0.0;
    const auto e = s.system().energy();
    double re = 0.0;
    if constexpr (SceneT::has_darcy) re = s.template effect<DarcyFlowOf<SceneT>>().coupling().last_exchange().max_reynolds;
    const double row[base_columns] = {t, rate, s.water_rate(), s.water_level(), std::max(0.0, s.surface() - s.column_top()),
                                      re, e.kinetic_translational, e.kinetic_rotational,
                                      static_cast<double>(s.system().size()), sand, s.water_volume(),
                                      s.original_volume()};
    rows_.insert(rows_.end(), row, row + base_columns);
    if (!probes_.empty()) {
      probes_.measure(s.system());
      if constexpr (SceneT::has_darcy) probes_.measure_heads(s.template effect<DarcyFlowOf<SceneT>>().flow());
      const auto v = probes_.values();
      rows_.insert(rows_.end(), v.begin(), v.end());
    }
    rows_t_.push_back(t);
    rows_sand_.push_back(sand);
    rows_water_.push_back(s.water_volume());
    last_row_t_ = t;
    last_row_sand_ = sand;
  }

  void check_events(bool open_defect, double jam) {
    auto& s = *scene_;
    const double t = s.time();
    if (open_defect && s.column_top() <= s.geometry().defect_elevation + 0.5 * s.geometry().defect.size + s.geometry().diameter)
      s.add_event("void-reached-defect", t);
    if (open_defect && t - s.last_loss_time() >= jam) s.add_event("jammed", s.last_loss_time() + jam);
  }

  void write_timeseries() const {
    std::ofstream f(opt_.out / "timeseries.csv");
    f << "t,sand_rate,water_rate,water_level,void_depth,max_re,kinetic_energy,rotational_energy,grains,sand_volume,"
         "water_volume,original_volume";
    for (const auto& h : probes_.header()) f << "," << h;
    f << "\n";
    char b[32];
    const std::size_t ncol = columns();
    for (std::size_t r = 0; r < rows_t_.size(); ++r) {
      for (std::size_t c = 0; c < ncol; ++c) {
        std::snprintf(b, sizeof b, "%.17g", rows_[r * ncol + c]);
        f << (c ? "," : "") << b;
      }
      f << "\n";
    }
  }

  void write_snapshot() {
    auto& s = *scene_;
    char name[64];
    std::snprintf(name, sizeof name, "grains_%09llu.vtp", static_cast<unsigned long long>(s.steps()));
    io::write_grains_vtp((opt_.out / name).string(), s.system().particles(), s.time());
    if constexpr (SceneT::has_darcy) {
      const auto& flow = s.template effect<DarcyFlowOf<SceneT>>().flow();
      const auto& g = flow.grid();
      constexpr int grid_dim = std::decay_t<decltype(g)>::dim;  // native axes (Axisymmetric: r, z)
      std::vector<double> nodes[3];
      for (int a = 0; a < grid_dim; ++a) nodes[a] = g.edges(a);
      if constexpr (grid_dim == 2) nodes[2] = {0.0};
      const auto q = flow.cell_velocity();
      std::vector<double> qc[3];
      for (int a = 0; a < 3; ++a) qc[a].resize(q.size(), 0.0);
      for (std::size_t c = 0; c < q.size(); ++c) for (int a = 0; a < Dim; ++a) qc[a][c] = q[c][a];
      std::snprintf(name, sizeof name, "flow_%09llu.vtr", static_cast<unsigned long long>(s.steps()));
      io::write_vtr((opt_.out / name).string(), nodes[0], nodes[1], nodes[2],
                    {io::DataArray::scalar("head", flow.head()), io::DataArray::scalar("porosity", flow.fields().porosity),
                     io::DataArray::scalar("conductivity", flow.fields().conductivity[0]),
                     io::DataArray::vector("q", qc[0], qc[1], qc[2])},
                    {}, s.time());
    }
    ++snapshots_;
  }

  // ---- sync points and checkpoints ----
  void write_header(io::ArchiveWriter& w, double wall) const {
    w.section("run");
    w.write(text_);
    w.write(cfg_.source());
    w.write(cfg_.si("run.duration"));
    w.write(wall);
    w.write(rows_);
    w.write(rows_t_);
    w.write(rows_sand_);
    w.write(rows_water_);
    w.write(last_row_t_);
    w.write(last_row_sand_);
    w.write(next_row_);
    w.write(next_sync_);
    w.write(next_ck_);
  }
  void read_header(io::ArchiveReader& in) {
    in.section("run");
    in.read(text_, "the scene file");
    std::string source;
    in.read(source, "the scene file's name");
    double duration = 0.0;
    in.read(duration, "the duration");
    in.read(wall_before_, "the wall time");
    in.read(rows_, "the time series");
    in.read(rows_t_, "the time series");
    in.read(rows_sand_, "the time series");
    in.read(rows_water_, "the time series");
    in.read(last_row_t_, "the time series");
    in.read(last_row_sand_, "the time series");
    in.read(next_row_, "the output schedule");
    in.read(next_sync_, "the output schedule");
    in.read(next_ck_, "the output schedule");
    // the scene as saved, with this invocation's --until and --threads
    Config saved = load_scene_config(text_, source);
    saved.set_si("run.duration", opt_.until >= 0.0 ? opt_.until : duration);
    saved.set_si("run.threads", static_cast<double>(cfg_.integer("run.threads")));
    cfg_ = saved;
  }

  void resync(const std::filesystem::path* path, double wall) {
    io::ArchiveWriter w;
    write_header(w, wall);
    scene_->save(w);
    std::string bytes = w.finish();
    if (path) {
      io::write_atomically(*path, bytes);
      write_timeseries();
    }
    io::ArchiveReader in(std::move(bytes), "sync point");
    Config c = cfg_;
    in.section("run");
    {  // skip the header (same values as ours)
      std::string s; double x; std::vector<double> v;
      in.read(s); in.read(s); in.read(x); in.read(x);
      in.read(v); in.read(v); in.read(v); in.read(v);
      for (int k = 0; k < 5; ++k) in.read(x);
    }
    bank_timing();
    scene_.reset();
    scene_ = std::make_unique<SceneT>(c, in);
    in.expect_end();
    start_timing();
  }

  // The System is rebuilt at every sync point: its timing is banked before and restarted after.
  void start_timing() {
    if (opt_.timing) scene_->system().set_time_phases(true);
  }
  void bank_timing() {
    if (!opt_.timing) return;
    timing_ += scene_->system().step_timing();
    scene_->system().reset_step_timing();
  }

  void progress(double duration, double wall, double eta) const {
    const double t = scene_->time();
    std::fprintf(stderr, "%s: t = %.4g / %.4g s, wall %.1f s, ETA %.0f s, %zu grains, %llu lost\n",
                 cfg_.text("name").c_str(), t, duration, wall, std::max(0.0, eta), scene_->system().size(),
                 static_cast<unsigned long long>(scene_->grains_lost()));
  }

  RunSummary summarise(double wall, double psps) const {
    const auto& s = *scene_;
    RunSummary r;
    const double t_end = s.time();
    double t0 = opt_.window_start >= 0 ? opt_.window_start : cfg_.si("run.window_start");
    double t1 = opt_.window_end >= 0 ? opt_.window_end : cfg_.si("run.window_end");
    if (t1 < 0.0 || t1 > t_end) t1 = t_end;
    if (t0 < 0.0) t0 = 0.5 * t1;
    t0 = std::min(t0, t1);
    r.t0 = t0;
    r.t1 = t1;
    if (t1 > t0) {
      r.sand_rate = (detail::at_time(rows_t_, rows_sand_, t1) - detail::at_time(rows_t_, rows_sand_, t0)) / (t1 - t0);
      r.water_rate = (detail::at_time(rows_t_, rows_water_, t1) - detail::at_time(rows_t_, rows_water_, t0)) / (t1 - t0);
    }
    r.has_ratio = r.water_rate > 0.0;
    r.ratio = r.has_ratio ? r.sand_rate / r.water_rate : 0.0;
    r.erosion_angle_deg = erosion_angle_deg<Dim>(s.system().particles(), s.geometry());
    r.max_re = s.max_reynolds();
    r.grains = s.system().size();
    r.simulated_seconds = t_end;
    r.wall_seconds = wall;
    r.particle_steps_per_s = psps;
    r.events = s.events();
    r.per_unit_width = Dim == 2;
    return r;
  }

  template <class S>
  using DarcyFlowOf = typename S::DarcyEffect;
};

/// Runs a scene type with the outputs above.
template <class SceneT>
RunSummary run_scene(const Config& cfg, const std::string& config_text, RunOptions opt) {
  Runner<SceneT> r(cfg, std::move(opt));
  return r.run(config_text);
}

}  // namespace sinkhole::scene
