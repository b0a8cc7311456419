// sinkhole_peer: the sinkhole side of benchmarks/peers (side by side with LIGGGHTS and LAMMPS).
// Reads a scene file (benchmarks/peers/scenes/*.toml) and a LAMMPS data file (the shared start
// state, decompressed), runs the timed steps with the same physics as the peers' input scripts,
// and prints the lines benchmarks/peers/run parses, in the peers' own format:
//   Loop time of <s> on <threads> procs for <steps> steps with <grains> atoms
//   PEER_RESULT kinetic_energy <J> bed_top <m> atoms <grains left>
// and for a scene with an orifice the samples "<step> <time> <grains> <KE> <top> <discharged kg>".
//
// Usage: sinkhole_peer --scene scenes/s1.toml --data s1_packed.data [--steps N] [--threads P]
//                      [--every K] [--timing]
// --timing prints where the steps' time went, per thread and phase (dem/step_timing.hpp), after
// the loop time.
// Physics (the peers' README): linear springs kn = kt, Coulomb mu for grains and walls, normal and
// tangential dashpots gamma * m_eff, gravity along the last axis, velocity Verlet, Verlet skin
// with a rebuild when a grain has moved more than skin/2 (checked every step). No PFC local
// damping (SystemSettings::local_damping = 0): the peers have none.
#include <toml.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "sinkhole/core/error.hpp"
#include "sinkhole/core/unit_string.hpp"
#include "sinkhole/dem/system.hpp"
#include "sinkhole/io/lammps_data.hpp"

namespace {

using sinkhole::Error;
using sinkhole::require;
namespace ut = sinkhole::units_text;
namespace dem = sinkhole::dem;

struct Scene {
  std::string name;
  int dimension = 3;
  long steps = 0;
  double dt = 0;
  std::string walls;  // "box", "hopper" or "floor" (periodic sides)
  double kn = 0, kt = 0, mu = 0, gamma = 0, skin = 0, g = 0;
  double orifice_side = 0;
  long sample_every = 0;
};

double quantity(const toml::value& table, const std::string& key, const ut::Dimension& dim,
                const std::string& where) {
  const auto& v = toml::find(table, key);
  require(v.is_string(), where + ": '" + key + "' must be a quantity with a unit, e.g. \"1e8 N/m\"");
  try {
    return ut::parse_si(v.as_string().str, dim);
  } catch (const Error& e) {
    throw Error(where + ": '" + key + "': " + e.what());
  }
}

Scene read_scene(const std::string& path) {
  const auto root = toml::parse(path);
  Scene s;
  s.name = toml::find<std::string>(root, "name");
  s.dimension = toml::find<int>(root, "dimension");
  require(s.dimension == 2 || s.dimension == 3, path + ": dimension must be 2 or 3");
  s.steps = toml::find<long>(root, "steps");
  s.dt = quantity(root, "time_step", ut::time_dim, path);
  s.walls = toml::find<std::string>(root, "walls");
  require(s.walls == "box" || s.walls == "hopper" || s.walls == "floor",
          path + ": walls must be \"box\", \"hopper\" or \"floor\"");
  const auto& c = toml::find(root, "contact");
  const ut::Dimension stiffness{{0, 1, -2, 0}};  // N/m = kg s^-2
  const ut::Dimension rate{{0, 0, -1, 0}};
  s.kn = quantity(c, "normal_stiffness", stiffness, path + " [contact]");
  s.kt = quantity(c, "tangential_stiffness", stiffness, path + " [contact]");
  s.mu = toml::find<double>(c, "friction");
  s.gamma = quantity(c, "damping_rate", rate, path + " [contact]");
  s.skin = quantity(toml::find(root, "neighbour"), "skin", ut::length_dim, path + " [neighbour]");
  s.g = quantity(toml::find(root, "gravity"), "acceleration", ut::Dimension{{1, 0, -2, 0}},
                 path + " [gravity]");
  if (s.walls == "hopper") {
    const auto& o = toml::find(root, "orifice");
    require(toml::find<std::string>(o, "shape") == "square", path + ": only a square orifice");
    s.orifice_side = quantity(o, "side", ut::length_dim, path + " [orifice]");
    const auto& d = toml::find(root, "discharge");
    s.sample_every = toml::find<long>(d, "sample_every");
  }
  return s;
}

struct Options {
  std::string scene, data;
  long steps = -1;
  int threads = 1;
  long every = -1;
  bool timing = false;
};

Options parse_args(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      require(i + 1 < argc, "option " + a + " needs a value");
      return argv[++i];
    };
    if (a == "--scene") o.scene = value();
    else if (a == "--data") o.data = value();
    else if (a == "--steps") o.steps = std::stol(value());
    else if (a == "--threads") o.threads = std::stoi(value());
    else if (a == "--every") o.every = std::stol(value());
    else if (a == "--timing") o.timing = true;
    else throw Error("unknown option '" + a + "' (see the header of sinkhole_peer.cpp)");
  }
  require(!o.scene.empty() && !o.data.empty(), "usage: sinkhole_peer --scene FILE.toml --data FILE.data "
                                               "[--steps N] [--threads P] [--every K] [--timing]");
  require(o.threads >= 1, "--threads must be at least 1");
  return o;
}

template <int Dim>
int run(const Scene& s, const Options& o) {
  using VecD = sinkhole::Vec<Dim>;
  constexpr int up = dem::vertical_axis<Dim>;
  const auto data = sinkhole::io::read_lammps_data_file(o.data);
  if constexpr (Dim == 2)
    for (std::size_t i = 0; i < data.size(); ++i)
      require(data.z[i] == 0.0 && data.vz[i] == 0.0 && data.wx[i] == 0.0 && data.wy[i] == 0.0,
              o.data + ": a 2D scene needs z = 0, vz = 0 and spin about z only (atom id " +
                  std::to_string(data.id[i]) + ")");

  auto law = dem::peers_law<Dim>(s.gamma);
  law.normal.kn = s.kn;
  law.tangential.ks = s.kt;
  law.tangential.mu = s.mu;
  dem::SystemSettings settings;
  settings.skin = s.skin;
  settings.local_damping = 0.0;
  settings.integrator = dem::Integrator::velocity_verlet;
  settings.threads = o.threads;
  settings.time_phases = o.timing;
  // "floor": periodic along the horizontal axes over the data box (as `boundary p p f`)
  const bool periodic_sides = s.walls == "floor";
  const double hi[3] = {data.xhi, data.yhi, data.zhi};
  VecD box_hi;
  for (int k = 0; k < Dim; ++k) box_hi[k] = hi[k];
  std::array<bool, Dim> periodic{};
  for (int k = 0; k < Dim - 1; ++k) periodic[k] = periodic_sides;
  if (periodic_sides)
    require(data.xlo == 0.0 && data.ylo == 0.0 && data.zlo == 0.0, o.data + ": a floor scene needs the box to start at 0");
  dem::System<Dim> sys(law, law, periodic_sides ? dem::Domain<Dim>::box(VecD::Zero(), box_hi, periodic) : dem::Domain<Dim>::open(),
                       settings);

  sys.particles().reserve(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    VecD x, v;
    if constexpr (Dim == 3) {
      x = VecD(data.x[i], data.y[i], data.z[i]);
      v = VecD(data.vx[i], data.vy[i], data.vz[i]);
    } else {
      x = VecD(data.x[i], data.y[i]);
      v = VecD(data.vx[i], data.vy[i]);
    }
    sys.add_grain(x, 0.5 * data.diameter[i], data.density[i], v);
    auto& spin = sys.particles().spin.back();
    if constexpr (Dim == 3) spin = VecD(data.wx[i], data.wy[i], data.wz[i]);
    else spin = data.wz[i];
  }

  // Walls as in the peers' scripts: side planes at 0 and the data box's upper bound (not with
  // periodic sides), floor at 0.
  for (int k = 0; k < Dim - 1 && !periodic_sides; ++k) {
    sys.add_wall(dem::Wall<Dim>::plane(VecD::Zero(), VecD::Unit(k)));
    VecD p = VecD::Zero();
    p[k] = hi[k];
    sys.add_wall(dem::Wall<Dim>::plane(p, -VecD::Unit(k)));
  }
  if (s.walls == "box" || periodic_sides) {
    sys.add_wall(dem::Wall<Dim>::plane(VecD::Zero(), VecD::Unit(up)));
  } else {
    if constexpr (Dim == 3) {
      const VecD centre(0.5 * data.xhi, 0.5 * data.yhi, 0.0);
      auto floor = dem::Wall<3>::floor_with_orifice(
          0.0, centre, dem::Defect{dem::DefectShape::square, s.orifice_side});
      // A grain leaves (is eroded) when its centre crosses the floor plane through the hole. The
      // floor is a half-space outside the hole, so a grain must not linger below it (it would be
      // pushed back up through the plane); the peers' zero-thickness floors let grains fall on to
      // z = -10 mm instead.
      sys.add_wall(floor);
    } else {
      throw Error("the hopper scene is 3D only");
    }
  }
  sys.set_time_step(s.dt);
  dem::Gravity<Dim> gravity(-s.g * VecD::Unit(up));

  const long steps = o.steps >= 0 ? o.steps : s.steps;
  const bool hopper = s.walls == "hopper";
  const long every = o.every > 0 ? o.every : (s.sample_every > 0 ? s.sample_every : steps);
  double mass0 = 0.0;
  for (double m : sys.particles().mass) mass0 += m;

  auto top = [&] {
    double t = -1e300;
    for (const auto& x : sys.particles().position) t = std::max(t, x[up]);
    return t;
  };
  auto sample = [&](long step) {
    double above = 0.0;
    const auto& p = sys.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.position[i][up] > 0.0) above += p.mass[i];
    std::printf("%ld %.10g %zu %.10g %.10g %.10g\n", step, step * s.dt, p.size(),
                sys.energy().kinetic_translational, top(), mass0 - above);
  };

  const auto t0 = std::chrono::steady_clock::now();
  if (hopper) {
    sample(0);
    for (long k = 1; k <= steps; ++k) {
      sys.step(gravity);
      if (k % every == 0 || k == steps) sample(k);
    }
  } else {
    sys.run(static_cast<std::size_t>(steps), gravity);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("Loop time of %.6g on %d procs for %ld steps with %zu atoms\n", seconds, sys.threads(),
              steps, data.size());
  if (o.timing) std::printf("%s", sys.step_timing().table().c_str());
  std::printf("neighbour builds %zu, pairs in list %zu, contacts %zu\n",
              sys.neighbor_list().build_count(), sys.neighbor_list().pair_count(), sys.contact_count());
  std::printf("contact kernel %s\n", dem::kernel_isa_name(sys.kernel_isa()));
  std::printf("PEER_RESULT kinetic_energy %.15g bed_top %.15g atoms %zu\n",
              sys.energy().kinetic_translational, top(), sys.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse_args(argc, argv);
    const Scene s = read_scene(o.scene);
    return s.dimension == 3 ? run<3>(s, o) : run<2>(s, o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sinkhole_peer: %s\n", e.what());
    return 2;
  }
}
