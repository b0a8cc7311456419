#pragma once
// Geometric overlaps for the porosity map (grains -> cells), as raw SI doubles (light header).
//
//   circle_rect_area      disk ∩ axis-aligned rectangle: EXACT (closed form: the chord length
//                         integrated with the antiderivative of sqrt(R^2 - u^2), split where the
//                         circle crosses the rectangle's horizontal edges)
//   sphere_box_volume     sphere ∩ axis-aligned box: the exact slice area circle_rect_area(z)
//                         integrated over z by Gauss–Legendre (16 points) on every piece between
//                         the slice-kinks (where the slice radius equals the distance to an edge
//                         line or a corner of the box, and the box's z bounds), each piece
//                         cut again at fractions 1/32, 1/4, 1/2, 3/4, 31/32 and each part mapped by
//                         t -> t^2 (3 - 2 t) to smooth the (z - z_k)^(3/2) kinks; about 1e-13
//                         relative on the test cases (tests/coupling/test_overlap.cpp)
//   sphere_cap_volume     the part of a sphere beyond a plane at signed distance h from the centre
//   lens_volume / lens_area   sphere ∩ sphere / disk ∩ disk (exact, the measurement sphere)
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "../core/constants.hpp"

namespace sinkhole::coupling {

namespace detail {
/// Antiderivative of sqrt(R^2 - u^2) for |u| <= R.
inline double sqrt_antiderivative(double u, double R) {
  u = std::clamp(u, -R, R);
  const double s = std::sqrt(std::max(0.0, (R - u) * (R + u)));
  return 0.5 * (u * s + R * R * std::atan2(u, s));  // atan2: accurate where asin(u/R) is not (u ~ R)
}
/// Insertion sort of the first n entries (small, fixed arrays; avoids a g++ 12 false
/// -Warray-bounds on std::sort of a partially used std::array).
template <std::size_t N>
inline void sort_first(std::array<double, N>& a, int n) {
  for (int i = 1; i < n; ++i) {
    const double v = a[static_cast<std::size_t>(i)];
    int j = i - 1;
    while (j >= 0 && a[static_cast<std::size_t>(j)] > v) {
      a[static_cast<std::size_t>(j + 1)] = a[static_cast<std::size_t>(j)];
      --j;
    }
    a[static_cast<std::size_t>(j + 1)] = v;
  }
}
}  // namespace detail

/// Exact area of the disk (centre (cx, cy), radius R) inside [x0, x1] x [y0, y1].
inline double circle_rect_area(double cx, double cy, double R, double x0, double x1, double y0, double y1) {
  if (!(R > 0.0) || x1 <= x0 || y1 <= y0) return 0.0;
  const double xa = std::max(x0, cx - R), xb = std::min(x1, cx + R);
  if (xb <= xa) return 0.0;
  if (y0 >= cy + R || y1 <= cy - R) return 0.0;
  // fully inside
  if (x0 <= cx - R && x1 >= cx + R && y0 <= cy - R && y1 >= cy + R) return constants::pi * R * R;
  // breakpoints in x where the half-chord s(x) equals |y_edge - cy|
  std::array<double, 6> b{};
  int nb = 0;
  b[nb++] = xa;
  for (double ye : {y0, y1}) {
    const double d = std::abs(ye - cy);
    if (d < R) {
      const double w = std::sqrt((R - d) * (R + d));
      for (double u : {cx - w, cx + w})
        if (u > xa && u < xb) b[nb++] = u;
    }
  }
  b[nb++] = xb;
  detail::sort_first(b, nb);
  double area = 0.0;
  for (int k = 0; k + 1 < nb; ++k) {
    const double a = b[k], c = b[k + 1];
    if (c <= a) continue;
    const double m = 0.5 * (a + c);
    const double s = std::sqrt(std::max(0.0, (R - (m - cx)) * (R + (m - cx))));
    const bool top_circle = cy + s < y1;  // the upper bound is the circle, else y1
    const bool bot_circle = cy - s > y0;
    const double top = top_circle ? cy + s : y1;
    const double bot = bot_circle ? cy - s : y0;
    if (top <= bot) continue;
    // integrand = (top_circle ? cy + s : y1) - (bot_circle ? cy - s : y0)
    const double ns = (top_circle ? 1.0 : 0.0) + (bot_circle ? 1.0 : 0.0);
    const double cst = (top_circle ? cy : y1) - (bot_circle ? cy : y0);
    const double int_s = detail::sqrt_antiderivative(c - cx, R) - detail::sqrt_antiderivative(a - cx, R);
    area += ns * int_s + cst * (c - a);
  }
  return area;
}

/// Volume of the part of a sphere of radius R beyond the plane at signed distance h from the
/// centre (h in [-R, R]): pi (R - h)^2 (2 R + h) / 3.
inline double sphere_cap_volume(double R, double h) {
  h = std::clamp(h, -R, R);
  return constants::pi * (R - h) * (R - h) * (2.0 * R + h) / 3.0;
}

/// Volume of the sphere (centre c, radius R) inside the box [lo, hi] (see the header note).
inline double sphere_box_volume(const std::array<double, 3>& c, double R, const std::array<double, 3>& lo,
                                const std::array<double, 3>& hi) {
  if (!(R > 0.0)) return 0.0;
  for (int a = 0; a < 3; ++a)
    if (lo[a] >= c[a] + R || hi[a] <= c[a] - R || hi[a] <= lo[a]) return 0.0;
  bool inside = true;
  int cuts = 0, cut_axis = -1;
  double cut_h = 0.0;
  bool cut_high = false;
  for (int a = 0; a < 3; ++a) {
    const bool l = lo[a] > c[a] - R, h = hi[a] < c[a] + R;
    if (l || h) inside = false;
    if (l) { ++cuts; cut_axis = a; cut_h = c[a] - lo[a]; cut_high = false; }
    if (h) { ++cuts; cut_axis = a; cut_h = hi[a] - c[a]; cut_high = true; }
  }
  const double full = 4.0 / 3.0 * constants::pi * R * R * R;
  if (inside) return full;
  if (cuts == 1) {  // one plane: the sphere minus a cap
    (void)cut_axis;
    (void)cut_high;
    return full - sphere_cap_volume(R, cut_h);
  }
  // z breakpoints: slice radius rho(z) = sqrt(R^2 - (z - cz)^2) equal to an edge or corner distance
  const double za = std::max(lo[2], c[2] - R), zb = std::min(hi[2], c[2] + R);
  std::array<double, 24> b{};
  int nb = 0;
  b[nb++] = za;
  const double dx0 = std::abs(lo[0] - c[0]), dx1 = std::abs(hi[0] - c[0]);
  const double dy0 = std::abs(lo[1] - c[1]), dy1 = std::abs(hi[1] - c[1]);
  const std::array<double, 8> dist = {dx0, dx1, dy0, dy1, std::hypot(dx0, dy0), std::hypot(dx0, dy1),
                                      std::hypot(dx1, dy0), std::hypot(dx1, dy1)};
  for (double d : dist) {
    if (d >= R) continue;
    const double w = std::sqrt((R - d) * (R + d));
    for (double z : {c[2] - w, c[2] + w})
      if (z > za && z < zb) b[nb++] = z;
  }
  b[nb++] = zb;
  detail::sort_first(b, nb);
  // 16-point Gauss–Legendre on [0, 1]
  static constexpr std::array<double, 8> gx = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                                               0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                                               0.9445750230732326, 0.9894009349916499};
  static constexpr std::array<double, 8> gw = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                                               0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                                               0.0622535239386479, 0.0271524594117541};
  double vol = 0.0;
  // each piece is cut again at fractions graded towards both ends (the kinks' neighbourhoods)
  static constexpr std::array<double, 7> frac = {0.0, 1.0 / 32, 1.0 / 4, 0.5, 3.0 / 4, 31.0 / 32, 1.0};
  for (int kk = 0; kk + 1 < nb; ++kk) {
    const double L0 = b[kk + 1] - b[kk];
    if (L0 <= 0.0) continue;
    for (std::size_t sub = 0; sub + 1 < frac.size(); ++sub) {
    const double a = b[kk] + L0 * frac[sub], L = L0 * (frac[sub + 1] - frac[sub]);
    double s = 0.0;
    for (int q = 0; q < 8; ++q)
      for (int sgn = -1; sgn <= 1; sgn += 2) {
        const double t = 0.5 + 0.5 * sgn * gx[q];
        const double phi = t * t * (3.0 - 2.0 * t), dphi = 6.0 * t * (1.0 - t);
        const double z = a + L * phi;
        const double rho2 = (R - (z - c[2])) * (R + (z - c[2]));
        if (rho2 <= 0.0) continue;
        s += 0.5 * gw[q] * dphi * circle_rect_area(c[0], c[1], std::sqrt(rho2), lo[0], hi[0], lo[1], hi[1]);
      }
    vol += s * L;
    }
  }
  return std::min(vol, full);
}

/// Exact volume of the intersection of two spheres (radii r1, r2, centre distance d).
inline double lens_volume(double r1, double r2, double d) {
  if (d >= r1 + r2) return 0.0;
  const double rmin = std::min(r1, r2);
  if (d <= std::abs(r1 - r2)) return 4.0 / 3.0 * constants::pi * rmin * rmin * rmin;
  const double s = r1 + r2 - d;
  return constants::pi * s * s * (d * d + 2.0 * d * (r1 + r2) - 3.0 * (r1 - r2) * (r1 - r2)) / (12.0 * d);
}

/// Exact area of the intersection of two disks (radii r1, r2, centre distance d).
inline double lens_area(double r1, double r2, double d) {
  if (d >= r1 + r2) return 0.0;
  const double rmin = std::min(r1, r2);
  if (d <= std::abs(r1 - r2)) return constants::pi * rmin * rmin;
  const double a1 = std::acos(std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0));
  const double a2 = std::acos(std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0));
  const double k = std::sqrt(std::max(0.0, (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2)));
  return r1 * r1 * a1 + r2 * r2 * a2 - 0.5 * k;
}

}  // namespace sinkhole::coupling
