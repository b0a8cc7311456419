#pragma once
// Scene<Dim, Coord, Effects...>: a DEM system plus the effects named at compile time
// (effects.hpp), built from a scene file (schema.hpp), with the run's counters (sand and water
// lost, events) and an exact save / restore of the whole state (checkpoints, scene/run.hpp).
//
// For the validations (the coupling engineer's tests) the API is small:
//   using Guo = scene::Scene<3, Cartesian<3>, scene::Gravity, scene::Walls,
//                            scene::DarcyFlow<>, scene::Buoyancy, scene::Supply>;
//   auto cfg = scene::parse_config(toml_text, "guo.toml", scene::scene_schema());
//   Guo s(cfg);                                   // walls, packing, grid, coupling
//   s.advance(0.5);                               // or s.step() per DEM step
//   s.sand_volume(); s.water_volume();            // solid m^3 and water m^3 lost (2D: per m)
//   s.effect<scene::DarcyFlow<>>().coupling();    // the DarcyCoupling (last_exchange(), ...)
//   s.system();                                   // the dem::System (particles, walls, time)
// or run it with the outputs of sinkhole-run: scene::run_scene<Guo>(cfg, options) (run.hpp).
// An effect not listed is not instantiated: Scene<2, Cartesian<2>, Gravity, Walls> holds a
// dem::System and two empty States, no Darcy state (tests/scene checks it).
//
// Steps fold the States' hooks into System::step at compile time. Volumes in 2D are per unit
// thickness: a disk stands for a sphere in a slab one diameter (bed.diameter) thick (DESIGN
// section 3), so its solid volume per metre is V_sphere / d.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "../core/error.hpp"
#include "../dem/packing.hpp"
#include "../dem/system.hpp"
#include "../io/checkpoint.hpp"
#include "config.hpp"
#include "effects.hpp"
#include "geometry.hpp"

namespace sinkhole::scene {

struct SceneEvent {
  std::string name;
  double t = 0.0;
};

template <class... Effects>
struct detail_darcy_of {
  using type = void;
};
template <class E, class... Rest>
struct detail_darcy_of<E, Rest...> {
  using type = std::conditional_t<is_darcy_flow<E>::value, E, typename detail_darcy_of<Rest...>::type>;
};

template <int Dim, class Coord, class... Effects>
class Scene {
  static_assert(Dim == 2 || Dim == 3, "Scene<Dim>: Dim must be 2 or 3");
  static_assert(Coord::space_dim == Dim, "Scene: the coordinates are for another dimension (a 2D scene cannot use "
                                         "an Axisymmetric grid)");

public:
  static constexpr int dim = Dim;
  static constexpr int up = Dim - 1;
  using Law = dem::LinearLaw<Dim>;
  using System = dem::System<Dim, Law>;
  using Context = SetupContext<Dim, System>;
  using States = std::tuple<typename Effects::template State<Dim, Coord>...>;

  template <class E>
  static constexpr bool has = (std::is_same_v<E, Effects> || ...);
  static constexpr bool has_darcy = (is_darcy_flow<Effects>::value || ...);
  static_assert(!has<WaterLevel> || has_darcy, "Scene: WaterLevel needs a DarcyFlow effect");
  /// The DarcyFlow<...> effect listed (void in a dry scene).
  using DarcyEffect = typename detail_darcy_of<Effects...>::type;

  /// Builds the scene: walls, layer-by-layer packing (defect closed), defect opened, effects set up.
  explicit Scene(const Config& cfg) : cfg_(cfg), geo_(read_geometry<Dim>(cfg)), sys_(make_system()) {
    Context ctx = context(0.0);
    each([&](auto& e) { if constexpr (requires { e.setup_walls(ctx); }) e.setup_walls(ctx); });
    pack();
    ctx.surface = surface_;
    each([&](auto& e) { if constexpr (requires { e.open(ctx); }) e.open(ctx); });
    each([&](auto& e) { if constexpr (requires { e.setup(ctx); }) e.setup(ctx); });
    initial_grains_ = sys_.size();
    after_exchange_check(true);
  }

  /// Restores a scene saved by save() (the same scene file): bit for bit the state it had.
  Scene(const Config& cfg, io::ArchiveReader& in) : cfg_(cfg), geo_(read_geometry<Dim>(cfg)), sys_(make_system()) {
    Context ctx = context(0.0);
    each([&](auto& e) { if constexpr (requires { e.setup_walls(ctx); }) e.setup_walls(ctx); });
    each([&](auto& e) { if constexpr (requires { e.open(ctx); }) e.open(ctx); });
    load_core(in);
    each([&](auto& e) { if constexpr (requires { e.load(in); }) e.load(in); });
    ctx.surface = surface_;
    each([&](auto& e) { if constexpr (requires { e.setup(ctx); }) e.setup(ctx); });
    after_exchange_check(true);
  }

  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // ---- stepping ----
  void step() {
    std::apply([&](auto&... e) { sys_.step(e...); }, states_);
    ++steps_;
    after_exchange_check(false);
  }
  /// Steps until time() has advanced by `duration`.
  void advance(double duration) {
    const double t_end = time() + duration;
    while (time() < t_end - 0.5 * sys_.time_step()) step();
  }

  // ---- access ----
  System& system() { return sys_; }
  const System& system() const { return sys_; }
  const Config& config() const { return cfg_; }
  const SceneGeometry<Dim>& geometry() const { return geo_; }
  template <class E>
  auto& effect() {
    static_assert(has<E>, "Scene::effect<E>: E is not one of the scene's effects");
    return std::get<index_of<E>()>(states_);
  }
  template <class E>
  const auto& effect() const {
    static_assert(has<E>, "Scene::effect<E>: E is not one of the scene's effects");
    return std::get<index_of<E>()>(states_);
  }
  double time() const { return sys_.time(); }
  std::uint64_t steps() const { return steps_; }
  double surface() const { return surface_; }
  std::size_t initial_grains() const { return initial_grains_; }

  // ---- the run's counters ----
  /// Solid volume of the grains lost through the defect so far (m^3; 2D: m^3 per m).
  double sand_volume() const { return per_width(eroded_base_ + sys_.eroded_volume()); }
  std::uint64_t grains_lost() const { return eroded_count_base_ + sys_.erosion_log().size(); }
  /// Solid volume of the original (not supplied) grains still in the domain (m^3; 2D per m): over
  /// the initial bed's, the share of Fig. 5.11, constant once only supplied grains leave.
  double original_volume() const {
    const auto& p = sys_.particles();
    double v = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.tag[i] == dem::GrainTag::original && p.inv_mass[i] > 0.0) v += dem::sphere_volume(p.radius[i]);
    return per_width(v);
  }
  /// Water lost through the defect so far (m^3; 2D per m): Q_w of each exchange times its interval.
  double water_volume() const { return water_out_; }
  /// Q_w of the last exchange (m^3/s; 2D per m), 0 in a dry scene.
  double water_rate() const { return q_last_; }
  /// Free surface (m), +inf in a dry scene.
  double water_level() const {
    if constexpr (has_darcy) return darcy_state().coupling().water_level();
    else return std::numeric_limits<double>::infinity();
  }
  double max_reynolds() const { return max_re_; }
  /// Time of the last grain lost (or of the start).
  double last_loss_time() const {
    const auto& log = sys_.erosion_log();
    return log.empty() ? last_loss_base_ : log.back().time;
  }
  const std::vector<SceneEvent>& events() const { return events_; }
  void add_event(const std::string& name, double t) {
    for (const auto& e : events_)
      if (e.name == name) return;
    events_.push_back({name, t});
  }
  bool has_event(const std::string& name) const {
    for (const auto& e : events_)
      if (e.name == name) return true;
    return false;
  }
  /// Highest grain top within the defect's column (for the void depth), or the floor.
  double column_top() const {
    const auto& p = sys_.particles();
    const double reach = 0.5 * geo_.defect.size + geo_.diameter;
    double top = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (geo_.distance_from_defect(p.position[i]) <= reach) top = std::max(top, p.position[i][up] + p.radius[i]);
    return top;
  }
  /// True when a sync point may be taken now (no grain waiting for re-insertion).
  bool can_sync() const {
    if constexpr (has<Supply>) return effect<Supply>().layer->pending() == 0;
    else return true;
  }

  // ---- checkpoint ----
  /// Writes the whole state: grains (all arrays, ids), contact histories by grain id, time,
  /// counters, events, and each effect's own state (the head field, the water level).
  void save(io::ArchiveWriter& w) const {
    require(can_sync(), "Scene::save: grains are waiting for re-insertion (save at a sync point)");
    const auto& p = sys_.particles();
    w.section("scene");
    w.write(static_cast<std::int32_t>(Dim));
    w.write(sys_.time());
    w.write(sys_.time_step());
    w.write(steps_);
    w.write(surface_);
    w.write(static_cast<std::uint64_t>(initial_grains_));
    w.section("grains");
    w.write(static_cast<std::uint64_t>(p.size()));
    w.write(static_cast<std::uint64_t>(p.id_bound()));
    w.write(flatten(p.position));
    w.write(flatten(p.velocity));
    w.write(flatten_spin(p.spin));
    w.write(flatten(p.force));
    w.write(flatten_spin(p.torque));
    w.write(p.radius);
    w.write(p.mass);
    w.write(p.inv_mass);
    w.write(p.inertia);
    w.write(p.inv_inertia);
    w.write(p.id);
    std::vector<std::uint8_t> tags(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) tags[i] = static_cast<std::uint8_t>(p.tag[i]);
    w.write(tags);
    w.section("contacts");
    const auto& nl = sys_.neighbor_list();
    std::vector<std::uint32_t> pa, pb;
    std::vector<double> ph;
    for (std::size_t i = 0; i + 1 < nl.offset.size() && i < p.size(); ++i)
      for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k)
        if (!is_zero(nl.history[k])) {
          pa.push_back(p.id[i]);
          pb.push_back(p.id[nl.neighbor[k]]);
          push_history(ph, nl.history[k]);
        }
    w.write(pa); w.write(pb); w.write(ph);
    std::vector<std::uint32_t> wa, wb;
    std::vector<double> wh;
    for (std::size_t i = 0; i + 1 < nl.wall_offset.size() && i < p.size(); ++i)
      for (std::uint32_t k = nl.wall_offset[i]; k < nl.wall_offset[i + 1]; ++k)
        if (!is_zero(nl.wall_history[k])) {
          wa.push_back(p.id[i]);
          wb.push_back(nl.wall_index[k]);
          push_history(wh, nl.wall_history[k]);
        }
    w.write(wa); w.write(wb); w.write(wh);
    if (geo_.wedge) {  // pairs across the wedge's sides (real grain, imaged grain)
      std::vector<std::uint32_t> ca, cb;
      std::vector<double> ch;
      if constexpr (Dim == 3)
        for (std::size_t k = 0; k < nl.cross_i.size(); ++k)
          if (!is_zero(nl.cross_history[k])) {
            ca.push_back(p.id[nl.cross_i[k]]);
            cb.push_back(p.id[nl.cross_j[k]]);
            push_history(ch, nl.cross_history[k]);
          }
      w.write(ca); w.write(cb); w.write(ch);
    }
    w.section("counters");
    w.write(eroded_base_ + sys_.eroded_volume());
    w.write(grains_lost());
    w.write(last_loss_time());
    w.write(water_out_ + q_last_ * (sys_.time() - t_exchange_));  // up to now, as the level
    w.write(q_last_);
    w.write(max_re_);
    w.write(static_cast<std::uint64_t>(events_.size()));
    for (const auto& e : events_) { w.write(e.name); w.write(e.t); }
    each_const([&](const auto& e) { if constexpr (requires { e.save(w); }) e.save(w); });
  }

private:
  Config cfg_;
  SceneGeometry<Dim> geo_;
  System sys_;
  States states_;
  double surface_ = 0.0;
  std::size_t initial_grains_ = 0;
  std::uint64_t steps_ = 0;
  double eroded_base_ = 0.0, last_loss_base_ = 0.0;
  std::uint64_t eroded_count_base_ = 0;
  double water_out_ = 0.0, q_last_ = 0.0, t_exchange_ = 0.0, max_re_ = 0.0;
  std::size_t exchanges_seen_ = 0;
  std::vector<SceneEvent> events_;

  template <class E, std::size_t I = 0>
  static constexpr std::size_t index_of() {
    using List = std::tuple<Effects...>;
    if constexpr (std::is_same_v<std::tuple_element_t<I, List>, E>) return I;
    else return index_of<E, I + 1>();
  }
  template <std::size_t I = 0>
  static constexpr std::size_t darcy_index() {
    using List = std::tuple<Effects...>;
    if constexpr (is_darcy_flow<std::tuple_element_t<I, List>>::value) return I;
    else return darcy_index<I + 1>();
  }
  auto& darcy_state() { return std::get<darcy_index()>(states_); }
  const auto& darcy_state() const { return std::get<darcy_index()>(states_); }

  template <class F>
  void each(F&& f) { std::apply([&](auto&... e) { (f(e), ...); }, states_); }
  template <class F>
  void each_const(F&& f) const { std::apply([&](const auto&... e) { (f(e), ...); }, states_); }

  Context context(double surface) {
    Context c{cfg_, geo_, sys_};
    c.surface = surface;
    c.buoyancy = has<Buoyancy>;
    c.water_level = has<WaterLevel>;
    c.darcy = has_darcy;
    return c;
  }

  // Volumes as reported: 2D per metre of slot (disks stand in a slab one diameter thick), a
  // wedge scene for the whole box it stands for.
  double per_width(double v) const { return Dim == 2 ? v / geo_.diameter : v * geo_.copies(); }
  static constexpr double packing_stiffness = 1e5;  // N/m, see pack()

  System make_system() const {
    Law law = dem::table_5_1_law<Dim>();
    law.normal.kn = cfg_.si("contact.normal_stiffness");
    law.tangential.ks = cfg_.si("contact.shear_stiffness");
    law.tangential.mu = cfg_.number("contact.friction");
    law.normal.edge_correction = cfg_.flag("contact.edge_correction");
    Law wall_law = law;  // Table 5.1 lists the wall friction apart; unset, it is the grains'
    if (cfg_.given("contact.wall_friction")) wall_law.tangential.mu = cfg_.number("contact.wall_friction");
    dem::SystemSettings s;
    const double skin = cfg_.si("contact.skin");
    s.skin = skin > 0.0 ? skin : 0.1 * geo_.diameter;
    s.local_damping = cfg_.number("contact.local_damping");
    s.safety = cfg_.number("contact.time_step_safety");
    s.threads = static_cast<int>(cfg_.integer("run.threads"));
    dem::Domain<Dim> domain = dem::Domain<Dim>::open();
    if (geo_.periodic || geo_.periodic_y) {
      std::array<bool, Dim> per{};
      for (int a = 0; a < up; ++a) per[a] = geo_.periodic_along(a);
      Vec<Dim> lo = geo_.lo, hi = geo_.hi;
      lo[up] = -geo_.hi[up];
      hi[up] = 2.0 * geo_.hi[up];
      domain = dem::Domain<Dim>::box(lo, hi, per);
    }
    if (geo_.wedge) domain = dem::Domain<Dim>::wedge_about(0.5 * constants::pi, geo_.lo[0], geo_.lo[1]);
    return System(law, wall_law, domain, s);
  }

  void pack() {
    dem::PackingSpec<Dim> spec;
    spec.lo = geo_.lo;
    spec.hi = geo_.hi;
    spec.hi[up] = geo_.bed_height;
    spec.target_porosity = geo_.porosity;
    spec.density = geo_.density;
    spec.seed = static_cast<std::uint64_t>(cfg_.integer("bed.seed"));
    spec.max_settle_steps = static_cast<std::size_t>(cfg_.integer("bed.settle_steps"));
    const auto gsd = geo_.spread > 0.0
                         ? dem::GrainSizeDistribution::uniform(geo_.diameter * (1 - geo_.spread), geo_.diameter * (1 + geo_.spread))
                         : dem::GrainSizeDistribution::monodisperse(geo_.diameter);
    // Pack with contacts no stiffer than packing_stiffness, then stiffen in decades to the scene's
    // law. The packer's step budgets are counts of steps; at Table 5.1's 1e8 N/m (dt 3e-8 s)
    // they left the grains no time to make room while they grew, and dense beds kept overlaps of
    // up to 4% of d -- stored forces of 1e3 N that shot grains out at 100 m/s when a defect
    // opened under them. At 1e5 N/m the same budgets cover 30x the time (overlaps ~1e-8 m).
    // Packing and stiffening step at no more than the default safety 0.2 whatever the run's
    // (PackingSpec::max_time_step_safety: growing grains overlap hard).
    const Law law = sys_.law(), wall_law = sys_.wall_law();
    const double kn = law.normal.kn, ks = law.tangential.ks;
    const double safety = std::min(cfg_.number("contact.time_step_safety"), dem::default_time_step_safety);
    auto with_stiffness = [&](double k) {
      auto soften = [&](Law l) {
        l.normal.kn = std::min(kn, k);
        l.tangential.ks = std::min(ks, k * ks / kn);
        return l;
      };
      sys_.set_law(soften(law));
      sys_.set_wall_law(soften(wall_law));
      if (sys_.size() > 0) sys_.set_time_step(sys_.auto_time_step(safety));
    };
    with_stiffness(packing_stiffness);
    const dem::PackingReport r = dem::pack_layers(sys_, spec, gsd);
    require(sys_.size() > 0, cfg_.source() + ": the packing placed no grain (check [bed] and [box])");
    dem::Gravity<Dim> gravity;
    for (double k = 10.0 * packing_stiffness; k < 10.0 * kn; k *= 10.0) {
      with_stiffness(k);  // 300 steps per decade: the bed's small overlaps re-balance
      sys_.run(300, gravity);
    }
    surface_ = r.surface > 0.0 ? r.surface : r.bed_top;
    sys_.clear_erosion_log();
    sys_.set_time(0.0);
    for (auto& v : sys_.particles().velocity) v.setZero();
    for (auto& w : sys_.particles().spin) w = dem::zero_spin<Dim>();
    sys_.structure_changed();
    sys_.set_time_step(sys_.auto_time_step());
  }

  // After each step: integrate the water lost over the exchange intervals, track Re and events.
  void after_exchange_check(bool initial) {
    if constexpr (has_darcy) {
      const auto& fl = darcy_state().coupling();
      if (initial || fl.exchanges() != exchanges_seen_) {
        const auto& r = fl.last_exchange();
        if (!initial) water_out_ += q_last_ * (r.time - t_exchange_);
        q_last_ = r.defect_flow;
        t_exchange_ = r.time;
        exchanges_seen_ = fl.exchanges();
        max_re_ = std::max(max_re_, r.max_reynolds);
        for (const auto& e : fl.events()) add_event(e.name, e.time);
      }
    } else {
      (void)initial;
    }
  }

  // ---- state helpers ----
  static std::vector<double> flatten(const std::vector<Vec<Dim>>& v) {
    std::vector<double> out;
    out.reserve(v.size() * Dim);
    for (const auto& x : v) for (int a = 0; a < Dim; ++a) out.push_back(x[a]);
    return out;
  }
  static std::vector<double> flatten_spin(const std::vector<dem::Spin<Dim>>& v) {
    if constexpr (Dim == 2) return v;
    else return flatten(v);
  }
  static void unflatten(const std::vector<double>& in, std::vector<Vec<Dim>>& v, const char* what) {
    require(in.size() == v.size() * Dim, std::string("checkpoint: the ") + what + " array has the wrong size");
    for (std::size_t i = 0; i < v.size(); ++i) for (int a = 0; a < Dim; ++a) v[i][a] = in[i * Dim + static_cast<std::size_t>(a)];
  }
  static void unflatten_spin(const std::vector<double>& in, std::vector<dem::Spin<Dim>>& v, const char* what) {
    if constexpr (Dim == 2) {
      require(in.size() == v.size(), std::string("checkpoint: the ") + what + " array has the wrong size");
      v = in;
    } else {
      unflatten(in, v, what);
    }
  }
  // The linear law's history is the tangential spring (a Vec<Dim>); no rolling state.
  using History = typename Law::History;
  static constexpr std::size_t history_doubles = Dim;
  static_assert(std::is_same_v<decltype(History{}.t), Vec<Dim>> && std::is_empty_v<decltype(History{}.r)>,
                "Scene: checkpoints store the tangential spring of the linear law only");
  static bool is_zero(const History& h) { return h.t.isZero(0.0); }
  static void push_history(std::vector<double>& out, const History& h) {
    for (int a = 0; a < Dim; ++a) out.push_back(h.t[a]);
  }
  static History pop_history(const std::vector<double>& in, std::size_t k) {
    History h;
    for (int a = 0; a < Dim; ++a) h.t[a] = in[k * history_doubles + static_cast<std::size_t>(a)];
    return h;
  }

  // Rebuilds and puts the saved contact histories onto the fresh lists (the next step's forced
  // rebuild carries them by id).
  void restore_histories(const std::vector<std::uint32_t>& pa, const std::vector<std::uint32_t>& pb,
                         const std::vector<double>& ph, const std::vector<std::uint32_t>& wa,
                         const std::vector<std::uint32_t>& wb, const std::vector<double>& wh) {
    sys_.rebuild();
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> pairs, walls;
    for (std::size_t k = 0; k < pa.size(); ++k) pairs[{std::min(pa[k], pb[k]), std::max(pa[k], pb[k])}] = k;
    for (std::size_t k = 0; k < wa.size(); ++k) walls[{wa[k], wb[k]}] = k;
    auto& nl = sys_.neighbor_list_for_restore();
    const auto& pp = sys_.particles();
    std::size_t found = 0;
    for (std::size_t i = 0; i + 1 < nl.offset.size(); ++i) {
      for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
        const std::uint32_t a = pp.id[i], b = pp.id[nl.neighbor[k]];
        auto it = pairs.find({std::min(a, b), std::max(a, b)});
        if (it == pairs.end()) continue;
        History h = pop_history(ph, it->second);
        if (pa[it->second] != a) h.flip();  // saved from the other grain's row
        nl.history[k] = h;
        ++found;
      }
      for (std::uint32_t k = nl.wall_offset[i]; k < nl.wall_offset[i + 1]; ++k) {
        auto it = walls.find({pp.id[i], nl.wall_index[k]});
        if (it != walls.end()) {
          nl.wall_history[k] = pop_history(wh, it->second);
          ++found;
        }
      }
    }
    require(found == pa.size() + wa.size(), "checkpoint: " + std::to_string(pa.size() + wa.size() - found) +
                                                " contact histories found no pair after the rebuild");
  }

  void load_core(io::ArchiveReader& in) {
    in.section("scene");
    const auto d = in.read<std::int32_t>("the dimension");
    require(d == Dim, "checkpoint: written by a " + std::to_string(d) + "D scene, this scene is " + std::to_string(Dim) + "D");
    const double t = in.read<double>("the time"), dt = in.read<double>("the time step");
    in.read(steps_, "the step count");
    in.read(surface_, "the sand surface");
    initial_grains_ = static_cast<std::size_t>(in.read<std::uint64_t>("the initial grain count"));
    in.section("grains");
    const auto n = static_cast<std::size_t>(in.read<std::uint64_t>("the grain count"));
    const auto bound = static_cast<dem::GrainId>(in.read<std::uint64_t>("the id bound"));
    std::vector<double> x, v, w, f, tq;
    in.read(x, "positions"); in.read(v, "velocities"); in.read(w, "spins"); in.read(f, "forces"); in.read(tq, "torques");
    auto& p = sys_.particles();
    p.reserve(n);
    for (std::size_t i = 0; i < n; ++i) p.add(Vec<Dim>::Zero(), 1.0, 1.0);
    while (p.id_bound() < bound) {  // ids are never reused: move the next id past the saved ones
      p.add(Vec<Dim>::Zero(), 1.0, 1.0);
      p.remove_at(p.size() - 1);
    }
    unflatten(x, p.position, "position");
    unflatten(v, p.velocity, "velocity");
    unflatten_spin(w, p.spin, "spin");
    unflatten(f, p.force, "force");
    unflatten_spin(tq, p.torque, "torque");
    in.read(p.radius, "radii"); in.read(p.mass, "masses"); in.read(p.inv_mass, "inverse masses");
    in.read(p.inertia, "inertias"); in.read(p.inv_inertia, "inverse inertias"); in.read(p.id, "ids");
    std::vector<std::uint8_t> tags;
    in.read(tags, "tags");
    require(p.radius.size() == n && p.id.size() == n && tags.size() == n, "checkpoint: grain arrays of different sizes");
    for (std::size_t i = 0; i < n; ++i) p.tag[i] = static_cast<dem::GrainTag>(tags[i]);
    in.section("contacts");
    std::vector<std::uint32_t> pa, pb, wa, wb;
    std::vector<double> ph, wh;
    in.read(pa, "contact pairs"); in.read(pb, "contact pairs"); in.read(ph, "contact histories");
    in.read(wa, "wall contacts"); in.read(wb, "wall contacts"); in.read(wh, "wall histories");
    std::vector<std::uint32_t> ca, cb;
    std::vector<double> ch;
    if (geo_.wedge) {
      in.read(ca, "wedge pairs"); in.read(cb, "wedge pairs"); in.read(ch, "wedge histories");
    }
    require(pa.size() == pb.size() && ph.size() == pa.size() * history_doubles && wa.size() == wb.size() &&
                wh.size() == wa.size() * history_doubles && ca.size() == cb.size() && ch.size() == ca.size() * history_doubles,
            "checkpoint: contact arrays of different sizes");
    sys_.structure_changed();
    sys_.set_time(t);
    sys_.set_time_step(dt);
    if (geo_.wedge) {
      // the saved lists as the last build's: the rebuild wraps grains that left the wedge and turns
      // their histories as the uninterrupted run's next build would
      using Saved = typename dem::NeighborList<Dim, History>::SavedContact;
      std::vector<Saved> sp, sc, sw;
      for (std::size_t k = 0; k < pa.size(); ++k) sp.push_back({pa[k], pb[k], pop_history(ph, k)});
      for (std::size_t k = 0; k < ca.size(); ++k) sc.push_back({ca[k], cb[k], pop_history(ch, k)});
      for (std::size_t k = 0; k < wa.size(); ++k) sw.push_back({wa[k], wb[k], pop_history(wh, k)});
      sys_.neighbor_list_for_restore().seed(sys_.particles(), sp, sc, sw);
      sys_.rebuild();
    } else {
      restore_histories(pa, pb, ph, wa, wb, wh);
    }
    sys_.structure_changed();
    in.section("counters");
    in.read(eroded_base_, "the eroded volume");
    in.read(eroded_count_base_, "the eroded count");
    in.read(last_loss_base_, "the last loss time");
    in.read(water_out_, "the water volume");
    in.read(q_last_, "the water rate");
    in.read(max_re_, "the largest Re");
    const auto ne = in.read<std::uint64_t>("the event count");
    for (std::uint64_t k = 0; k < ne; ++k) {
      SceneEvent e;
      in.read(e.name, "an event name");
      in.read(e.t, "an event time");
      events_.push_back(e);
    }
  }
};

}  // namespace sinkhole::scene
