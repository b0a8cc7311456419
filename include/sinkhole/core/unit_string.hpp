#pragma once
// Light (Boost-free) parser for quantities written as text: "0.96 mm", "9.1e-3 m/s", "36 deg",
// "2650 kg/m^3", "1e-3 Pa s", "10 kN/m^3", "60 ml/s", "3000 ml/(s m)".
//
// Grammar: <number> [<unit expression>]. A unit expression is a product of factors separated
// by spaces, '*' or '.'; '/' divides by the single factor that follows it (write "ml/(s m)" to
// divide by a product); a factor is a unit symbol or a parenthesised expression, optionally
// raised to an integer power ("m^3", "s^-1", "m3" is not accepted). The result is the value in
// SI base units and the dimension (exponents of length, mass, time, plane angle).
// Scene files use this header directly; core/units.hpp turns the result into a typed quantity.
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

#include "error.hpp"

namespace sinkhole::units_text {

/// Exponents of length, mass, time and plane angle.
struct Dimension {
  std::array<int, 4> exponent{};
  friend constexpr bool operator==(const Dimension&, const Dimension&) = default;
  constexpr Dimension operator*(const Dimension& o) const {
    Dimension r;
    for (int i = 0; i < 4; ++i) r.exponent[i] = exponent[i] + o.exponent[i];
    return r;
  }
  constexpr Dimension pow(int p) const {
    Dimension r;
    for (int i = 0; i < 4; ++i) r.exponent[i] = exponent[i] * p;
    return r;
  }
};

inline constexpr Dimension dimensionless{};
inline constexpr Dimension length_dim{{1, 0, 0, 0}};
inline constexpr Dimension mass_dim{{0, 1, 0, 0}};
inline constexpr Dimension time_dim{{0, 0, 1, 0}};
inline constexpr Dimension angle_dim{{0, 0, 0, 1}};

/// A value in SI units with its dimension.
struct Parsed {
  double si_value = 0.0;
  Dimension dimension{};
};

/// "m s^-1" style description of a dimension, for messages.
inline std::string describe(const Dimension& d) {
  static constexpr const char* symbol[4] = {"m", "kg", "s", "rad"};
  std::string out;
  for (int i = 0; i < 4; ++i) {
    if (d.exponent[i] == 0) continue;
    if (!out.empty()) out += ' ';
    out += symbol[i];
    if (d.exponent[i] != 1) out += '^' + std::to_string(d.exponent[i]);
  }
  return out.empty() ? "dimensionless" : out;
}

/// A readable name for the dimensions the thesis uses ("a velocity"), else the SI description.
inline std::string dimension_name(const Dimension& d) {
  struct Named { Dimension dim; const char* name; };
  static constexpr Named names[] = {
      {{{0, 0, 0, 0}}, "a dimensionless number"},
      {{{1, 0, 0, 0}}, "a length"},
      {{{2, 0, 0, 0}}, "an area"},
      {{{3, 0, 0, 0}}, "a volume"},
      {{{0, 1, 0, 0}}, "a mass"},
      {{{0, 0, 1, 0}}, "a time"},
      {{{0, 0, 0, 1}}, "an angle"},
      {{{1, 0, -1, 0}}, "a velocity (or hydraulic conductivity)"},
      {{{1, 0, -2, 0}}, "an acceleration"},
      {{{-3, 1, 0, 0}}, "a density"},
      {{{-1, 1, -1, 0}}, "a dynamic viscosity"},
      {{{-1, 1, -2, 0}}, "a pressure"},
      {{{-2, 1, -2, 0}}, "a unit weight"},
      {{{1, 1, -2, 0}}, "a force"},
      {{{0, 1, -2, 0}}, "a stiffness"},
      {{{0, 1, -1, 0}}, "a mass rate"},
      {{{3, 0, -1, 0}}, "a volumetric flow"},
      {{{2, 0, -1, 0}}, "a flow per unit width"},
      {{{1, -1, 2, 0}}, "a compressibility"},
  };
  for (const auto& n : names)
    if (n.dim == d) return n.name;
  return "a quantity in " + describe(d);
}

namespace detail {

struct UnitSymbol { std::string_view symbol; double scale; Dimension dim; };

inline constexpr Dimension force_dim{{1, 1, -2, 0}};
inline constexpr Dimension pressure_dim{{-1, 1, -2, 0}};
inline constexpr Dimension volume_dim{{3, 0, 0, 0}};
inline constexpr Dimension energy_dim{{2, 1, -2, 0}};

inline constexpr UnitSymbol unit_table[] = {
    {"m", 1.0, length_dim},        {"km", 1e3, length_dim},     {"cm", 1e-2, length_dim},
    {"mm", 1e-3, length_dim},      {"um", 1e-6, length_dim},    {"µm", 1e-6, length_dim},
    {"s", 1.0, time_dim},          {"ms", 1e-3, time_dim},      {"us", 1e-6, time_dim},
    {"µs", 1e-6, time_dim},        {"ns", 1e-9, time_dim},      {"min", 60.0, time_dim},
    {"h", 3600.0, time_dim},       {"kg", 1.0, mass_dim},       {"g", 1e-3, mass_dim},
    {"mg", 1e-6, mass_dim},        {"t", 1e3, mass_dim},        {"N", 1.0, force_dim},
    {"kN", 1e3, force_dim},        {"Pa", 1.0, pressure_dim},   {"kPa", 1e3, pressure_dim},
    {"MPa", 1e6, pressure_dim},    {"GPa", 1e9, pressure_dim},  {"bar", 1e5, pressure_dim},
    {"L", 1e-3, volume_dim},       {"l", 1e-3, volume_dim},     {"ml", 1e-6, volume_dim},
    {"mL", 1e-6, volume_dim},      {"J", 1.0, energy_dim},      {"rad", 1.0, angle_dim},
    {"deg", 3.14159265358979323846 / 180.0, angle_dim},         {"°", 3.14159265358979323846 / 180.0, angle_dim},
};

class UnitExpressionParser {
public:
  UnitExpressionParser(std::string_view expr, std::string_view whole) : s_(expr), whole_(whole) {}

  Parsed parse() {
    Parsed r = product();
    skip_space();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(s_.substr(pos_, 1)) + "'");
    return r;
  }

private:
  std::string_view s_, whole_;
  std::size_t pos_ = 0;
  int depth_ = 0;

  [[noreturn]] void fail(const std::string& why) const {
    throw Error("cannot read quantity '" + std::string(whole_) + "': " + why);
  }
  void skip_space() {
    while (pos_ < s_.size() && s_[pos_] == ' ') ++pos_;
  }
  bool at_end() const { return pos_ >= s_.size(); }

  Parsed product() {
    Parsed r{1.0, dimensionless};
    bool first = true;
    for (;;) {
      skip_space();
      if (at_end() || s_[pos_] == ')') {
        if (first) fail("a unit is missing");
        return r;
      }
      bool divide = false;
      if (s_[pos_] == '/') { divide = true; ++pos_; skip_space(); }
      else if (s_[pos_] == '*' || s_[pos_] == '.') {
        if (first) fail("a unit is missing before '" + std::string(1, s_[pos_]) + "'");
        ++pos_; skip_space();
      }
      Parsed f = factor();
      if (divide) { r.si_value /= f.si_value; r.dimension = r.dimension * f.dimension.pow(-1); }
      else { r.si_value *= f.si_value; r.dimension = r.dimension * f.dimension; }
      for (int e : r.dimension.exponent)
        if (e < -64 || e > 64) fail("a unit exponent is out of range (-64 to 64)");
      first = false;
    }
  }

  Parsed factor() {
    Parsed base;
    if (!at_end() && s_[pos_] == '(') {
      ++pos_;
      if (++depth_ > 16) fail("parentheses nested deeper than 16 levels");
      base = product();
      --depth_;
      if (at_end() || s_[pos_] != ')') fail("missing ')'");
      ++pos_;
    } else if (!at_end() && s_[pos_] == '1') {
      ++pos_;  // "1/Pa"
      base = {1.0, dimensionless};
    } else {
      base = symbol();
    }
    if (!at_end() && s_[pos_] == '^') {
      ++pos_;
      int p = 0;
      auto [ptr, ec] = std::from_chars(s_.data() + pos_ + (!at_end() && s_[pos_] == '+' ? 1 : 0),
                                       s_.data() + s_.size(), p);
      if (ec != std::errc{}) fail("an integer exponent must follow '^'");
      if (p < -64 || p > 64) fail("the exponent " + std::to_string(p) + " is out of range (-64 to 64)");
      pos_ = static_cast<std::size_t>(ptr - s_.data());
      base.si_value = std::pow(base.si_value, p);
      base.dimension = base.dimension.pow(p);
    }
    return base;
  }

  Parsed symbol() {
    std::size_t start = pos_;
    while (pos_ < s_.size()) {
      unsigned char c = static_cast<unsigned char>(s_[pos_]);
      if (std::isalpha(c) || c >= 0x80) ++pos_;
      else break;
    }
    std::string_view sym = s_.substr(start, pos_ - start);
    if (sym.empty()) fail("expected a unit symbol at '" + std::string(s_.substr(start)) + "'");
    for (const auto& u : unit_table)
      if (u.symbol == sym) return {u.scale, u.dim};
    fail("unknown unit '" + std::string(sym) +
         "' (known: m mm cm um km s ms min h kg g N kN Pa kPa MPa L ml J deg rad)");
  }
};

}  // namespace detail

/// Parses "<number> [unit]" into an SI value and its dimension. Throws Error on a missing
/// number, an unknown unit or a malformed expression. A bare number is dimensionless.
inline Parsed parse(std::string_view text) {
  std::size_t b = 0, e = text.size();
  while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
  std::string_view t = text.substr(b, e - b);
  double value = 0.0;
  const char* first = t.data();
  if (!t.empty() && t.front() == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, t.data() + t.size(), value);
  if (ec == std::errc::result_out_of_range)
    throw Error("cannot read quantity '" + std::string(text) + "': the number is out of range");
  if (ec != std::errc{} || t.empty())
    throw Error("cannot read quantity '" + std::string(text) + "': a number is missing");
  if (!std::isfinite(value))
    throw Error("cannot read quantity '" + std::string(text) + "': the number is not finite");
  std::string_view rest = t.substr(static_cast<std::size_t>(ptr - t.data()));
  std::size_t k = 0;
  while (k < rest.size() && rest[k] == ' ') ++k;
  rest = rest.substr(k);
  if (rest.empty()) return {value, dimensionless};
  Parsed unit = detail::UnitExpressionParser(rest, text).parse();
  double si = value * unit.si_value;
  if (!std::isfinite(si))
    throw Error("cannot read quantity '" + std::string(text) + "': the value overflows in SI units");
  return {si, unit.dimension};
}

/// Parses and checks the dimension; `what` names the expected quantity in the message.
inline double parse_si(std::string_view text, const Dimension& expected) {
  Parsed p = parse(text);
  if (!(p.dimension == expected))
    throw Error("cannot read quantity '" + std::string(text) + "': expected " +
                dimension_name(expected) + " (" + describe(expected) + ") but got " +
                dimension_name(p.dimension) + " (" + describe(p.dimension) + ")");
  return p.si_value;
}

}  // namespace sinkhole::units_text
