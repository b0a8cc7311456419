#pragma once
// Probes: measurement spheres (as PFC's, Fig. 7.6a) and head probes, placed from the scene file
// and written as columns of the run's time series (timeseries.csv).
//
//   [[probe]]                          # a measurement sphere (a circle in 2D)
//   kind = "sphere"
//   name = "above_orifice"
//   centre = ["5 mm", "12.5 mm", "15 mm"]
//   radius = "3 mm"
//   [[probe]]                          # a head probe (the total head of the Darcy cell there)
//   kind = "head"
//   name = "h1"
//   point = ["10 mm", "12.5 mm", "7.5 mm"]
//
// A measurement sphere of radius R reads, at the current state:
//  * porosity n = 1 - (sum of the exact sphere–sphere (disk–disk) overlaps with the grains) / V_s;
//    in 2D the disks' areal voidage (coupling/voidage.hpp converts it if a 3D porosity is wanted);
//  * stress (Love–Weber) sigma = (1/V_s) sum_c f_c (x) l_c over the contacts whose contact point
//    lies inside the sphere, f_c the force on grain i from j, l_c = x_i - x_j (compression
//    positive, N/m^2; in 2D per unit thickness of a slab one grain diameter thick is NOT assumed:
//    N/m, the sum over the disk area). Grain–grain contacts only; the force is the contact law's
//    elastic part (linear normal kn * overlap and the tangential spring -ks xi, capped by the
//    slider as stored), the dashpots are left out;
//  * grain velocity: the solid-volume-weighted mean velocity of the grains whose centre is inside.
// A head probe reads the head of the cell holding its point (NaN outside the grid).
//
// The scene runner's hook (for timeseries.csv): `probes.header()` gives the column names once,
// `probes.measure(sys)`, `probes.measure_heads(flow)` and `probes.values()` each output row.
// Columns: <name>_porosity, <name>_sxx, <name>_syy, [<name>_szz,] <name>_sxy, [<name>_sxz,
// <name>_syz,] <name>_vx, <name>_vy, [<name>_vz,] <name>_grains for a sphere; <name>_head for a
// head probe.
#include <toml.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "../core/error.hpp"
#include "../core/unit_string.hpp"
#include "../core/vec.hpp"
#include "../coupling/overlap.hpp"
#include "../dem/particles.hpp"

namespace sinkhole::scene {

template <int Dim>
struct MeasurementSphere {
  std::string name;
  Vec<Dim> centre = Vec<Dim>::Zero();
  double radius = 0.0;  // m
  void validate() const {
    require(!name.empty(), "probe: a measurement sphere needs a name");
    require(centre.allFinite(), "probe '" + name + "': centre must be finite");
    require(std::isfinite(radius) && radius > 0.0, "probe '" + name + "': radius must be > 0");
  }
};

template <int Dim>
struct HeadProbe {
  std::string name;
  Vec<Dim> point = Vec<Dim>::Zero();
  void validate() const {
    require(!name.empty(), "probe: a head probe needs a name");
    require(point.allFinite(), "probe '" + name + "': point must be finite");
  }
};

template <int Dim>
struct SphereReading {
  double porosity = 1.0;
  Eigen::Matrix<double, Dim, Dim> stress = Eigen::Matrix<double, Dim, Dim>::Zero();  // Pa (2D: N/m)
  Vec<Dim> velocity = Vec<Dim>::Zero();  // m/s
  std::size_t grains = 0;                // centres inside
  std::size_t contacts = 0;              // contact points inside
};

template <int Dim>
class Probes {
public:
  using VecD = Vec<Dim>;

  void add(MeasurementSphere<Dim> s) {
    s.validate();
    check_unique(s.name);
    spheres_.push_back(std::move(s));
    readings_.emplace_back();
  }
  void add(HeadProbe<Dim> h) {
    h.validate();
    check_unique(h.name);
    heads_.push_back(std::move(h));
    head_values_.push_back(std::numeric_limits<double>::quiet_NaN());
  }
  const std::vector<MeasurementSphere<Dim>>& spheres() const { return spheres_; }
  const std::vector<HeadProbe<Dim>>& heads() const { return heads_; }
  const std::vector<SphereReading<Dim>>& readings() const { return readings_; }
  const std::vector<double>& head_values() const { return head_values_; }
  bool empty() const { return spheres_.empty() && heads_.empty(); }

  /// Reads every measurement sphere from the system's grains and contacts.
  template <class System>
  void measure(const System& sys) {
    const auto& p = sys.particles();
    for (std::size_t k = 0; k < spheres_.size(); ++k) readings_[k] = read(spheres_[k], p);
    add_contact_stress(sys);
  }

  /// Reads every head probe from a Darcy flow (the head of the cell holding the point).
  template <class Flow>
  void measure_heads(const Flow& flow) {
    for (std::size_t k = 0; k < heads_.size(); ++k) {
      const std::size_t c = flow.locate(heads_[k].point);
      head_values_[k] = c < flow.size() ? flow.head()[c] : std::numeric_limits<double>::quiet_NaN();
    }
  }

  /// Column names (see the header note).
  std::vector<std::string> header() const {
    static const char* ax = "xyz";
    std::vector<std::string> h;
    for (const auto& s : spheres_) {
      h.push_back(s.name + "_porosity");
      for (int a = 0; a < Dim; ++a) h.push_back(s.name + "_s" + ax[a] + ax[a]);
      for (int a = 0; a < Dim; ++a)
        for (int b = a + 1; b < Dim; ++b) h.push_back(s.name + "_s" + ax[a] + ax[b]);
      for (int a = 0; a < Dim; ++a) h.push_back(s.name + "_v" + ax[a]);
      h.push_back(s.name + "_grains");
    }
    for (const auto& q : heads_) h.push_back(q.name + "_head");
    return h;
  }
  /// The last readings in the order of header().
  std::vector<double> values() const {
    std::vector<double> v;
    for (const auto& r : readings_) {
      v.push_back(r.porosity);
      for (int a = 0; a < Dim; ++a) v.push_back(r.stress(a, a));
      for (int a = 0; a < Dim; ++a)
        for (int b = a + 1; b < Dim; ++b) v.push_back(r.stress(a, b));
      for (int a = 0; a < Dim; ++a) v.push_back(r.velocity[a]);
      v.push_back(static_cast<double>(r.grains));
    }
    for (double h : head_values_) v.push_back(h);
    return v;
  }

private:
  std::vector<MeasurementSphere<Dim>> spheres_;
  std::vector<HeadProbe<Dim>> heads_;
  std::vector<SphereReading<Dim>> readings_;
  std::vector<double> head_values_;

  void check_unique(const std::string& name) const {
    for (const auto& s : spheres_) require(s.name != name, "probe: duplicate name '" + name + "'");
    for (const auto& h : heads_) require(h.name != name, "probe: duplicate name '" + name + "'");
  }

  static double measure_volume(double R) {
    if constexpr (Dim == 3) return 4.0 / 3.0 * constants::pi * R * R * R;
    else return constants::pi * R * R;
  }

  static SphereReading<Dim> read(const MeasurementSphere<Dim>& s, const dem::Particles<Dim>& p) {
    SphereReading<Dim> r;
    double solid = 0.0, wsum = 0.0;
    VecD mom = VecD::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double d = (p.position[i] - s.centre).norm();
      if (d >= s.radius + p.radius[i]) continue;
      if constexpr (Dim == 3) solid += coupling::lens_volume(s.radius, p.radius[i], d);
      else solid += coupling::lens_area(s.radius, p.radius[i], d);
      if (d < s.radius) {
        const double w = dem::sphere_volume(p.radius[i]);
        mom += w * p.velocity[i];
        wsum += w;
        ++r.grains;
      }
    }
    r.porosity = 1.0 - solid / measure_volume(s.radius);
    if (wsum > 0.0) r.velocity = mom / wsum;
    return r;
  }

  // Love–Weber stress from the neighbour list's grain pairs (elastic linear law).
  template <class System>
  void add_contact_stress(const System& sys) {
    if (spheres_.empty()) return;
    const auto& law = sys.law();
    using Law = std::decay_t<decltype(law)>;
    static_assert(requires(const Law& L) { L.normal.kn; },
                  "Probes: the measurement sphere's stress needs a contact law with a linear normal spring (kn)");
    const auto& p = sys.particles();
    const auto& nl = sys.neighbor_list();
    if (nl.offset.size() != p.size() + 1) return;  // no list built yet
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
        const std::size_t j = nl.neighbor[k];
        const VecD l = nl.separation(p.position[i], p.position[j]);  // x_i - x_j
        const double dist = l.norm(), overlap = p.radius[i] + p.radius[j] - dist;
        if (overlap <= 0.0 || dist == 0.0) continue;
        const VecD n = l / dist;
        VecD f = (law.normal.kn * overlap) * n;  // on i, repulsive
        if constexpr (requires(const Law& L) { L.tangential.ks; } &&
                      std::is_same_v<std::decay_t<decltype(nl.history[k].t)>, VecD>)
          f += -law.tangential.ks * (nl.history[k].t - n.dot(nl.history[k].t) * n);
        const VecD xc = p.position[i] - (p.radius[i] - 0.5 * overlap) * n;  // contact point
        for (std::size_t s = 0; s < spheres_.size(); ++s) {
          if ((xc - spheres_[s].centre).squaredNorm() >= spheres_[s].radius * spheres_[s].radius) continue;
          readings_[s].stress += f * l.transpose() / measure_volume(spheres_[s].radius);
          ++readings_[s].contacts;
        }
      }
  }
};

/// Reads the `[[probe]]` array of a scene file (see the header note); `source` names the file in
/// the one-line errors. A file without `probe` gives no probes.
template <int Dim>
Probes<Dim> parse_probes(const toml::value& root, const std::string& source) {
  Probes<Dim> out;
  if (!root.is_table() || !root.contains("probe")) return out;
  const auto& arr = root.at("probe");
  auto where = [&](const toml::value& v, const std::string& key) {
    return source + ":" + std::to_string(v.location().line()) + ": key 'probe." + key + "'";
  };
  require(arr.is_array(), where(arr, "") + ": 'probe' must be an array of tables ([[probe]])");
  for (const auto& t : arr.as_array()) {
    require(t.is_table(), where(t, "") + ": each probe must be a table ([[probe]])");
    auto text = [&](const std::string& key) {
      require(t.contains(key), source + ":" + std::to_string(t.location().line()) + ": probe: missing key 'probe." + key + "'");
      const auto& v = t.at(key);
      require(v.is_string(), where(v, key) + ": expected a text");
      return v.as_string().str;
    };
    auto length = [&](const toml::value& v, const std::string& key) {
      require(v.is_string(), where(v, key) + ": expected a length with a unit, e.g. \"3 mm\"");
      try {
        return units_text::parse_si(v.as_string().str, units_text::length_dim);
      } catch (const Error& e) {
        throw Error(where(v, key) + ": " + e.what());
      }
    };
    auto point = [&](const std::string& key) {
      require(t.contains(key), source + ":" + std::to_string(t.location().line()) + ": probe: missing key 'probe." + key + "'");
      const auto& v = t.at(key);
      require(v.is_array() && v.as_array().size() == static_cast<std::size_t>(Dim),
              where(v, key) + ": expected " + std::to_string(Dim) + " lengths, e.g. [\"1 mm\", ...]");
      Vec<Dim> x;
      for (int a = 0; a < Dim; ++a) x[a] = length(v.as_array()[static_cast<std::size_t>(a)], key);
      return x;
    };
    const std::string kind = text("kind"), name = text("name");
    for (const auto& [key, v] : t.as_table()) {
      const bool known = key == "kind" || key == "name" || (kind == "sphere" && (key == "centre" || key == "radius")) ||
                         (kind == "head" && key == "point");
      require(known, source + ":" + std::to_string(v.location().line()) + ": unknown key 'probe." + key + "' for a " + kind + " probe");
    }
    if (kind == "sphere") {
      require(t.contains("radius"), source + ":" + std::to_string(t.location().line()) + ": probe: missing key 'probe.radius'");
      out.add(MeasurementSphere<Dim>{name, point("centre"), length(t.at("radius"), "radius")});
    } else if (kind == "head") {
      out.add(HeadProbe<Dim>{name, point("point")});
    } else {
      throw Error(where(t.at("kind"), "kind") + ": '" + kind + "' is not one of: sphere, head");
    }
  }
  return out;
}

}  // namespace sinkhole::scene
