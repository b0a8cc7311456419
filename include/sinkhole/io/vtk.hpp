#pragma once
// VTK XML writers (ASCII, VTK file format 1.0) that ParaView opens directly:
//  - write_vtp: points with point arrays (PolyData, one vertex per point); write_grains_vtp
//    writes DEM grains with position, radius, velocity, spin, tag and id (in ParaView: Glyph
//    filter, glyph type Sphere, scale by "radius", scale factor 2 -- the sphere source has
//    radius 0.5);
//  - write_vtr: a rectilinear grid (node coordinates along each axis) with cell and point arrays,
//    for Cartesian Darcy grids; rectilinear_nodes_from_centres turns cell centres into nodes;
//  - write_vts: a structured (curvilinear) grid given by its point coordinates, e.g. a polar
//    grid around the pipe, with cell and point arrays.
// 2D data are written with z = 0 (vectors padded with a zero third component). Arrays are
// checked against the point or cell count; a mismatch is a sinkhole::Error naming the array.
// The FieldData "TimeValue" lets ParaView animate a series of snapshots.
//
//   io::write_grains_vtp("results/silo-3d/grains_0010.vtp", sys.particles(), sys.time());
//   io::write_vtr("head.vtr", xs, ys, {0.0}, {io::DataArray::scalar("head", h),
//                                             io::DataArray::vector("q", qx, qy)});
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <string>
#include <utility>
#include <vector>

#include "../core/error.hpp"
#include "../core/vec.hpp"
#include "../dem/particles.hpp"

namespace sinkhole::io {

/// A named array of 1 (scalar) or 3 (vector) components per point or cell, stored flat.
struct DataArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  // size = count * components
  std::string type = "Float64";  // or "Int32", "UInt32", "UInt8" (written as integers)

  std::size_t count() const { return components > 0 ? values.size() / static_cast<std::size_t>(components) : 0; }

  static DataArray scalar(std::string name, std::vector<double> v) { return {std::move(name), 1, std::move(v)}; }
  /// A vector array from two (z = 0) or three component arrays.
  static DataArray vector(std::string name, const std::vector<double>& x, const std::vector<double>& y,
                          const std::vector<double>& z = {}) {
    require(x.size() == y.size() && (z.empty() || z.size() == x.size()),
            "DataArray::vector: components of '" + name + "' differ in length");
    DataArray a{std::move(name), 3, {}};
    a.values.reserve(3 * x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      a.values.push_back(x[i]);
      a.values.push_back(y[i]);
      a.values.push_back(z.empty() ? 0.0 : z[i]);
    }
    return a;
  }
  /// A vector array from Vec<Dim> (2D padded with z = 0).
  template <int Dim>
  static DataArray vector(std::string name, const std::vector<Vec<Dim>>& v) {
    DataArray a{std::move(name), 3, {}};
    a.values.reserve(3 * v.size());
    for (const auto& e : v)
      for (int k = 0; k < 3; ++k) a.values.push_back(k < Dim ? e[k] : 0.0);
    return a;
  }
  template <class T>
  static DataArray integers(std::string name, const std::vector<T>& v, std::string type = "Int32") {
    DataArray a{std::move(name), 1, {}, std::move(type)};
    a.values.assign(v.begin(), v.end());
    return a;
  }
};

namespace detail {
inline std::ofstream open_vtk(const std::string& path) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
    require(!ec, "VTK writer: cannot create directory '" + p.parent_path().string() + "': " + ec.message());
  }
  std::ofstream f(path);
  require(static_cast<bool>(f), "VTK writer: cannot open '" + path + "' for writing");
  f << std::setprecision(10);
  return f;
}

inline void write_array(std::ostream& f, const DataArray& a, std::size_t expected, const char* where) {
  require(a.components == 1 || a.components == 3,
          std::string(where) + ": array '" + a.name + "' must have 1 or 3 components");
  require(a.values.size() == expected * static_cast<std::size_t>(a.components),
          std::string(where) + ": array '" + a.name + "' has " + std::to_string(a.values.size()) +
              " values, expected " + std::to_string(expected * static_cast<std::size_t>(a.components)));
  f << "        <DataArray type=\"" << a.type << "\" Name=\"" << a.name << "\" NumberOfComponents=\"" << a.components
    << "\" format=\"ascii\">\n          ";
  const bool integer = a.type != "Float64" && a.type != "Float32";
  for (std::size_t k = 0; k < a.values.size(); ++k) {
    const double x = a.values[k];
    if (integer) f << static_cast<long long>(std::llround(x));
    else f << (std::isfinite(x) ? x : 0.0);  // ParaView rejects "nan"/"inf" in ASCII
    f << ((k + 1) % 12 == 0 ? "\n          " : " ");
  }
  f << "\n        </DataArray>\n";
}

inline void write_data_block(std::ostream& f, const char* tag, const std::vector<DataArray>& arrays,
                             std::size_t expected, const char* where) {
  if (arrays.empty()) return;
  f << "      <" << tag << ">\n";
  for (const auto& a : arrays) write_array(f, a, expected, where);
  f << "      </" << tag << ">\n";
}

inline void write_time(std::ostream& f, double time) {
  if (!std::isfinite(time)) return;
  f << "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
    << time << "</DataArray>\n    </FieldData>\n";
}

inline void write_points(std::ostream& f, const std::vector<std::array<double, 3>>& pts) {
  f << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n          ";
  for (std::size_t i = 0; i < pts.size(); ++i)
    f << pts[i][0] << ' ' << pts[i][1] << ' ' << pts[i][2] << ((i + 1) % 4 == 0 ? "\n          " : " ");
  f << "\n        </DataArray>\n      </Points>\n";
}

inline void finish(std::ofstream& f, const std::string& path) {
  f.flush();
  require(static_cast<bool>(f), "VTK writer: writing '" + path + "' failed");
}
}  // namespace detail

/// Points with point arrays as VTK PolyData (.vtp), one vertex cell per point.
inline void write_vtp(const std::string& path, const std::vector<std::array<double, 3>>& points,
                      const std::vector<DataArray>& point_data, double time = NAN) {
  auto f = detail::open_vtk(path);
  const std::size_t n = points.size();
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n  <PolyData>\n";
  detail::write_time(f, time);
  f << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
    << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  detail::write_data_block(f, "PointData", point_data, n, "write_vtp");
  detail::write_points(f, points);
  f << "      <Verts>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n          ";
  for (std::size_t i = 0; i < n; ++i) f << i << ((i + 1) % 16 == 0 ? "\n          " : " ");
  f << "\n        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n          ";
  for (std::size_t i = 0; i < n; ++i) f << i + 1 << ((i + 1) % 16 == 0 ? "\n          " : " ");
  f << "\n        </DataArray>\n      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  detail::finish(f, path);
}

/// DEM grains as PolyData: points at the centres; arrays radius, velocity, spin (3 components;
/// 2D: (0, 0, w)), tag (0 original, 1 supplied) and id.
template <int Dim>
void write_grains_vtp(const std::string& path, const dem::Particles<Dim>& p, double time = NAN) {
  const std::size_t n = p.size();
  std::vector<std::array<double, 3>> pts(n);
  std::vector<double> radius(n), tag(n), id(n);
  DataArray vel{"velocity", 3, {}}, spin{"spin", 3, {}};
  vel.values.reserve(3 * n);
  spin.values.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      pts[i][static_cast<std::size_t>(k)] = k < Dim ? p.position[i][k] : 0.0;
      vel.values.push_back(k < Dim ? p.velocity[i][k] : 0.0);
    }
    if constexpr (Dim == 2) {
      spin.values.insert(spin.values.end(), {0.0, 0.0, p.spin[i]});
    } else {
      for (int k = 0; k < 3; ++k) spin.values.push_back(p.spin[i][k]);
    }
    radius[i] = p.radius[i];
    tag[i] = static_cast<double>(p.tag[i]);
    id[i] = static_cast<double>(p.id[i]);
  }
  std::vector<DataArray> arrays;
  arrays.push_back(DataArray::scalar("radius", std::move(radius)));
  arrays.push_back(std::move(vel));
  arrays.push_back(std::move(spin));
  arrays.push_back(DataArray{"tag", 1, std::move(tag), "UInt8"});
  arrays.push_back(DataArray{"id", 1, std::move(id), "UInt32"});
  write_vtp(path, pts, arrays, time);
}

/// Node coordinates along one axis from cell centres: midpoints between centres, the end nodes
/// mirrored about the first and last centre. One centre gives nodes centre -/+ half_width.
inline std::vector<double> rectilinear_nodes_from_centres(const std::vector<double>& centres, double half_width = 0.5) {
  require(!centres.empty(), "rectilinear_nodes_from_centres: no cell centres");
  std::vector<double> nodes(centres.size() + 1);
  if (centres.size() == 1) {
    nodes[0] = centres[0] - half_width;
    nodes[1] = centres[0] + half_width;
    return nodes;
  }
  for (std::size_t i = 1; i < centres.size(); ++i) {
    require(centres[i] > centres[i - 1], "rectilinear_nodes_from_centres: centres must increase");
    nodes[i] = 0.5 * (centres[i - 1] + centres[i]);
  }
  nodes.front() = 2.0 * centres.front() - nodes[1];
  nodes.back() = 2.0 * centres.back() - nodes[centres.size() - 1];
  return nodes;
}

/// A rectilinear grid (.vtr) with nodes x (nx+1), y (ny+1), z (nz+1; {0} for 2D: a single node
/// layer) and arrays per cell (nx ny max(nz,1), x fastest) and per point.
inline void write_vtr(const std::string& path, const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& z, const std::vector<DataArray>& cell_data,
                      const std::vector<DataArray>& point_data = {}, double time = NAN) {
  require(x.size() >= 2 && y.size() >= 2 && !z.empty(),
          "write_vtr: need at least 2 nodes along x and y and 1 along z");
  const std::size_t nx = x.size() - 1, ny = y.size() - 1, nz = z.size() > 1 ? z.size() - 1 : 0;
  const std::size_t cells = nx * ny * std::max<std::size_t>(nz, 1);
  const std::size_t points = x.size() * y.size() * z.size();
  auto f = detail::open_vtk(path);
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"RectilinearGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n  <RectilinearGrid WholeExtent=\"0 "
    << nx << " 0 " << ny << " 0 " << nz << "\">\n";
  detail::write_time(f, time);
  f << "    <Piece Extent=\"0 " << nx << " 0 " << ny << " 0 " << nz << "\">\n";
  detail::write_data_block(f, "PointData", point_data, points, "write_vtr");
  detail::write_data_block(f, "CellData", cell_data, cells, "write_vtr");
  f << "      <Coordinates>\n";
  for (const auto* c : {&x, &y, &z}) {
    f << "        <DataArray type=\"Float64\" format=\"ascii\">\n          ";
    for (double v : *c) f << v << ' ';
    f << "\n        </DataArray>\n";
  }
  f << "      </Coordinates>\n    </Piece>\n  </RectilinearGrid>\n</VTKFile>\n";
  detail::finish(f, path);
}

/// A structured (curvilinear) grid (.vts) with point_dims = {ni, nj, nk} points (nk = 1 for 2D),
/// point coordinates in i-fastest order, and arrays per cell ((ni-1)(nj-1)max(nk-1,1)) and per
/// point. For a polar grid around the pipe: i = radius, j = angle, points (r cos t, r sin t, 0).
inline void write_vts(const std::string& path, std::array<std::size_t, 3> point_dims,
                      const std::vector<std::array<double, 3>>& points, const std::vector<DataArray>& cell_data,
                      const std::vector<DataArray>& point_data = {}, double time = NAN) {
  require(point_dims[0] >= 2 && point_dims[1] >= 2 && point_dims[2] >= 1,
          "write_vts: need at least 2 x 2 x 1 points");
  const std::size_t np = point_dims[0] * point_dims[1] * point_dims[2];
  require(points.size() == np, "write_vts: " + std::to_string(points.size()) + " points given, the dimensions need " +
                                   std::to_string(np));
  const std::size_t ex = point_dims[0] - 1, ey = point_dims[1] - 1, ez = point_dims[2] - 1;
  const std::size_t cells = ex * ey * std::max<std::size_t>(ez, 1);
  auto f = detail::open_vtk(path);
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"StructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n  <StructuredGrid WholeExtent=\"0 "
    << ex << " 0 " << ey << " 0 " << ez << "\">\n";
  detail::write_time(f, time);
  f << "    <Piece Extent=\"0 " << ex << " 0 " << ey << " 0 " << ez << "\">\n";
  detail::write_data_block(f, "PointData", point_data, np, "write_vts");
  detail::write_data_block(f, "CellData", cell_data, cells, "write_vts");
  detail::write_points(f, points);
  f << "    </Piece>\n  </StructuredGrid>\n</VTKFile>\n";
  detail::finish(f, path);
}

}  // namespace sinkhole::io
