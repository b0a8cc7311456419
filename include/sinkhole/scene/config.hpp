#pragma once
// Scene files: TOML with unit strings, read against a schema.
//
// A Schema lists every key a scene file may hold (dotted: "grains.diameter"), its kind
// (a quantity of a given dimension written as a unit string, a dimensionless number, an
// integer, a boolean, a text from a set of choices, a list of such texts), its default (none:
// required), its valid range and a one-line description. One table drives three things: the
// loader's checks, the defaults, and the key reference in docs/scenes.md (schema_markdown()).
//
// Every problem is a sinkhole::Error of one line that names the file, the line and the key:
//   "guo.toml:12: key 'grains.diameter': cannot read quantity '1.5 m/s': expected a length ..."
//   "guo.toml:3: unknown key 'grain.diameter'"
//   "guo.toml: missing key 'grains.diameter' (a length, e.g. \"1.5 mm\")"
#include <toml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "../core/error.hpp"
#include "../core/unit_string.hpp"

namespace sinkhole::scene {

enum class KeyKind { quantity, number, integer, boolean, text, text_list };

struct KeySpec {
  std::string key;
  KeyKind kind = KeyKind::number;
  units_text::Dimension dimension{};  // quantities only
  std::string default_text;           // as written in a file ("1.5 mm", "0.4", "true"); empty: required
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true, max_inclusive = true;
  std::vector<std::string> choices;   // text and text_list
  std::string description;
  bool required() const { return default_text.empty(); }
};

using Schema = std::vector<KeySpec>;

// ---- schema builders (read like a table) ----
inline KeySpec quantity_key(std::string key, units_text::Dimension dim, std::string def, std::string what,
                            double min = -std::numeric_limits<double>::infinity(),
                            double max = std::numeric_limits<double>::infinity(), bool min_inclusive = true) {
  KeySpec s;
  s.key = std::move(key); s.kind = KeyKind::quantity; s.dimension = dim; s.default_text = std::move(def);
  s.min = min; s.max = max; s.min_inclusive = min_inclusive; s.description = std::move(what);
  return s;
}
inline KeySpec number_key(std::string key, std::string def, std::string what, double min, double max,
                          bool min_inclusive = true, bool max_inclusive = true) {
  KeySpec s;
  s.key = std::move(key); s.kind = KeyKind::number; s.default_text = std::move(def);
  s.min = min; s.max = max; s.min_inclusive = min_inclusive; s.max_inclusive = max_inclusive;
  s.description = std::move(what);
  return s;
}
inline KeySpec integer_key(std::string key, std::string def, std::string what, double min, double max) {
  KeySpec s;
  s.key = std::move(key); s.kind = KeyKind::integer; s.default_text = std::move(def);
  s.min = min; s.max = max; s.description = std::move(what);
  return s;
}
inline KeySpec bool_key(std::string key, std::string def, std::string what) {
  KeySpec s;
  s.key = std::move(key); s.kind = KeyKind::boolean; s.default_text = std::move(def);
  s.description = std::move(what);
  return s;
}
inline KeySpec text_key(std::string key, std::string def, std::vector<std::string> choices, std::string what) {
  KeySpec s;
  s.key = std::move(key); s.kind = KeyKind::text; s.default_text = std::move(def);
  s.choices = std::move(choices); s.description = std::move(what);
  return s;
}
inline KeySpec list_key(std::string key, std::string def, std::vector<std::string> choices, std::string what) {
  KeySpec s;
  s.key = std::move(key); s.kind = KeyKind::text_list; s.default_text = std::move(def);
  s.choices = std::move(choices); s.description = std::move(what);
  return s;
}

/// One value read from a file or a default.
struct Value {
  double number = 0.0;  // SI for quantities
  std::string text;
  std::vector<std::string> list;
  bool given = false;   // written in the file (not a default)
  int line = 0;         // where it was written (0: default)
};

/// The typed contents of a scene file. Accessors throw Error for keys not in the schema.
class Config {
public:
  Config() = default;
  Config(std::string source, std::map<std::string, Value> values, const Schema& schema)
      : source_(std::move(source)), values_(std::move(values)) {
    for (const auto& s : schema) kinds_[s.key] = s.kind;
  }
  const std::string& source() const { return source_; }
  double si(const std::string& key) const { return get(key, KeyKind::quantity, KeyKind::number).number; }
  double number(const std::string& key) const { return si(key); }
  long integer(const std::string& key) const { return std::lround(get(key, KeyKind::integer, KeyKind::integer).number); }
  bool flag(const std::string& key) const { return get(key, KeyKind::boolean, KeyKind::boolean).number != 0.0; }
  const std::string& text(const std::string& key) const { return get(key, KeyKind::text, KeyKind::text).text; }
  const std::vector<std::string>& list(const std::string& key) const {
    return get(key, KeyKind::text_list, KeyKind::text_list).list;
  }
  bool has(const std::string& key, const std::string& item) const {
    for (const auto& s : list(key)) if (s == item) return true;
    return false;
  }
  bool given(const std::string& key) const { return find(key).given; }
  /// The keys written in the file (or overridden), in key order.
  std::vector<std::string> given_keys() const {
    std::vector<std::string> k;
    for (const auto& [key, v] : values_) if (v.given) k.push_back(key);
    return k;
  }
  int line(const std::string& key) const { return find(key).line; }
  /// "file:line: key 'k'" for messages about a value that read fine but does not fit the scene.
  std::string where(const std::string& key) const {
    const Value& v = find(key);
    return source_ + (v.line > 0 ? ":" + std::to_string(v.line) : "") + ": key '" + key + "'";
  }
  /// Overrides a value (command-line options such as --until); marks it given.
  void set_si(const std::string& key, double v) { auto& x = find_mut(key); x.number = v; x.given = true; }
  void set_text(const std::string& key, const std::string& v) { auto& x = find_mut(key); x.text = v; x.given = true; }

private:
  std::string source_;
  std::map<std::string, Value> values_;
  std::map<std::string, KeyKind> kinds_;

  const Value& find(const std::string& key) const {
    auto it = values_.find(key);
    if (it == values_.end()) throw Error("internal error: scene key '" + key + "' is not in the schema");
    return it->second;
  }
  Value& find_mut(const std::string& key) { return const_cast<Value&>(find(key)); }
  const Value& get(const std::string& key, KeyKind a, KeyKind b) const {
    const Value& v = find(key);
    KeyKind k = kinds_.at(key);
    if (k != a && k != b) throw Error("internal error: scene key '" + key + "' read as the wrong kind");
    return v;
  }
};

namespace detail {

inline std::string kind_name(const KeySpec& s) {
  switch (s.kind) {
    case KeyKind::quantity: return units_text::dimension_name(s.dimension);
    case KeyKind::number: return "a number";
    case KeyKind::integer: return "an integer";
    case KeyKind::boolean: return "true or false";
    case KeyKind::text: return "a text";
    case KeyKind::text_list: return "a list of texts";
  }
  return {};
}

inline std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

inline std::string format_number(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

inline std::string range_text(const KeySpec& s) {
  bool lo = std::isfinite(s.min), hi = std::isfinite(s.max);
  if (!lo && !hi) return {};
  std::string unit = s.kind == KeyKind::quantity ? " " + units_text::describe(s.dimension) : "";
  if (lo && hi)
    return std::string(s.min_inclusive ? "[" : "(") + format_number(s.min) + ", " + format_number(s.max) +
           (s.max_inclusive ? "]" : ")") + unit;
  if (lo) return std::string(s.min_inclusive ? ">= " : "> ") + format_number(s.min) + unit;
  return std::string(s.max_inclusive ? "<= " : "< ") + format_number(s.max) + unit;
}

inline void check_choice(const KeySpec& s, const std::string& item, const std::string& where) {
  if (s.choices.empty()) return;
  for (const auto& c : s.choices) if (c == item) return;
  throw Error(where + ": '" + item + "' is not one of: " + join(s.choices, ", "));
}

inline void check_range(const KeySpec& s, double x, const std::string& where) {
  bool ok = std::isfinite(x) && (s.min_inclusive ? x >= s.min : x > s.min) &&
            (s.max_inclusive ? x <= s.max : x < s.max);
  if (!ok) throw Error(where + ": " + format_number(x) + " is outside the valid range " + range_text(s));
}

/// Converts text written in a file (or a default) to a Value, checking kind, unit and range.
inline Value convert_text(const KeySpec& s, const std::string& text, const std::string& where) {
  Value v;
  try {
    switch (s.kind) {
      case KeyKind::quantity: v.number = units_text::parse_si(text, s.dimension); break;
      case KeyKind::number: v.number = units_text::parse_si(text, units_text::dimensionless); break;
      case KeyKind::integer: {
        v.number = units_text::parse_si(text, units_text::dimensionless);
        if (v.number != std::floor(v.number) || std::fabs(v.number) > 9e15)
          throw Error("expected an integer, got '" + text + "'");
        break;
      }
      case KeyKind::boolean:
        if (text != "true" && text != "false") throw Error("expected true or false, got '" + text + "'");
        v.number = text == "true" ? 1.0 : 0.0;
        break;
      case KeyKind::text: check_choice(s, text, where); v.text = text; break;
      case KeyKind::text_list: {
        std::string item;
        std::istringstream is(text);
        while (std::getline(is, item, ',')) {
          check_choice(s, item, where);
          v.list.push_back(item);
        }
        break;
      }
    }
  } catch (const Error& e) {
    std::string msg = e.what();
    if (msg.rfind(where, 0) == 0) throw;
    throw Error(where + ": " + msg);
  }
  if (s.kind == KeyKind::quantity || s.kind == KeyKind::number || s.kind == KeyKind::integer)
    check_range(s, v.number, where);
  return v;
}

/// Reads one TOML value against its spec; the unit string is required for quantities.
inline Value convert_toml(const KeySpec& s, const toml::value& t, const std::string& where) {
  auto wrong = [&](const char* got) {
    return Error(where + ": expected " + kind_name(s) +
                 (s.kind == KeyKind::quantity ? " written with its unit, e.g. \"" + (s.default_text.empty() ? std::string("1 ") + units_text::describe(s.dimension) : s.default_text) + "\"" : "") +
                 ", got " + got);
  };
  switch (s.kind) {
    case KeyKind::quantity:
      if (t.is_string()) return convert_text(s, t.as_string().str, where);
      if (t.is_integer() || t.is_floating()) {
        if (s.dimension == units_text::dimensionless)
          return convert_text(s, t.is_integer() ? std::to_string(t.as_integer()) : format_number(t.as_floating()), where);
        throw wrong("a bare number (the unit is missing)");
      }
      throw wrong("another type");
    case KeyKind::number:
    case KeyKind::integer: {
      Value v;
      if (t.is_integer()) v.number = static_cast<double>(t.as_integer());
      else if (t.is_floating() && s.kind == KeyKind::number) v.number = t.as_floating();
      else if (t.is_string()) return convert_text(s, t.as_string().str, where);
      else throw wrong(t.is_floating() ? "a non-integer number" : "another type");
      check_range(s, v.number, where);
      return v;
    }
    case KeyKind::boolean: {
      if (!t.is_boolean()) throw wrong("another type");
      Value v;
      v.number = t.as_boolean() ? 1.0 : 0.0;
      return v;
    }
    case KeyKind::text:
      if (!t.is_string()) throw wrong("another type");
      return convert_text(s, t.as_string().str, where);
    case KeyKind::text_list: {
      if (!t.is_array()) throw wrong("another type (write [\"a\", \"b\"])");
      Value v;
      for (const auto& item : t.as_array()) {
        if (!item.is_string()) throw wrong("a list holding a non-text");
        check_choice(s, item.as_string().str, where);
        v.list.push_back(item.as_string().str);
      }
      return v;
    }
  }
  throw wrong("another type");
}

inline int line_of(const toml::value& v) {
  auto loc = v.location();
  return static_cast<int>(loc.line());
}

inline void walk(const toml::value& table, const std::string& prefix, const std::map<std::string, const KeySpec*>& specs,
                 const std::string& source, std::map<std::string, Value>& out) {
  for (const auto& [name, value] : table.as_table()) {
    if (prefix.empty() && name == "probe") continue;  // [[probe]] tables: scene/probes.hpp reads them
    std::string key = prefix.empty() ? name : prefix + "." + name;
    int line = line_of(value);
    std::string where = source + ":" + std::to_string(line) + ": key '" + key + "'";
    auto it = specs.find(key);
    if (it == specs.end()) {
      if (value.is_table()) {
        bool is_prefix = false;
        for (const auto& [k, s] : specs)
          if (k.rfind(key + ".", 0) == 0) { is_prefix = true; break; }
        if (is_prefix) { walk(value, key, specs, source, out); continue; }
        throw Error(source + ":" + std::to_string(line) + ": unknown table [" + key + "]");
      }
      throw Error(source + ":" + std::to_string(line) + ": unknown key '" + key + "'");
    }
    Value v = convert_toml(*it->second, value, where);
    v.given = true;
    v.line = line;
    out[key] = std::move(v);
  }
}

/// Byte offset of the first invalid UTF-8 sequence in `s` (overlong forms, surrogates and code
/// points above U+10FFFF count as invalid), or npos when `s` is valid UTF-8.
inline std::size_t invalid_utf8_at(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || i + len > s.size()) return i;
    std::uint32_t cp = len == 1 ? c : len == 2 ? (c & 0x1Fu) : len == 3 ? (c & 0x0Fu) : (c & 0x07u);
    for (std::size_t j = 1; j < len; ++j) {
      const auto cc = static_cast<unsigned char>(s[i + j]);
      if ((cc >> 6) != 0x2) return i;
      cp = (cp << 6) | (cc & 0x3Fu);
    }
    const std::uint32_t least[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < least[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
    i += len;
  }
  return std::string_view::npos;
}

}  // namespace detail

/// Parses TOML text (named `source` in messages) against the schema; fills defaults.
inline Config parse_config(std::string_view toml_text, const std::string& source, const Schema& schema) {
  std::map<std::string, const KeySpec*> specs;
  for (const auto& s : schema) specs[s.key] = &s;
  // TOML text is UTF-8. Checked here, before toml11: Debian's toml11 3.7.1 reports invalid UTF-8
  // inside a literal string by rewinding with an iterator into another buffer (a heap overflow
  // found by tests/fuzz/fuzz_scene_config).
  if (const auto bad = detail::invalid_utf8_at(toml_text); bad != std::string_view::npos) {
    const auto head = toml_text.substr(0, bad);
    const auto line = 1 + std::count(head.begin(), head.end(), '\n');
    const auto col = bad - (head.rfind('\n') == std::string_view::npos ? 0 : head.rfind('\n') + 1) + 1;
    throw Error(source + ":" + std::to_string(line) + ": not valid TOML: invalid UTF-8 byte at column " +
                std::to_string(col));
  }
  toml::value root;
  try {
    std::istringstream is{std::string(toml_text)};
    root = toml::parse(is, source);
  } catch (const toml::exception& e) {
    std::string first = e.what();
    // toml11 messages span several lines; keep the first, stripped of its "[error]" tag.
    if (auto nl = first.find('\n'); nl != std::string::npos) first = first.substr(0, nl);
    if (first.rfind("[error] ", 0) == 0) first = first.substr(8);
    throw Error(source + ":" + std::to_string(e.location().line()) + ": not valid TOML: " + first);
  } catch (const std::exception& e) {
    throw Error(source + ": not valid TOML: " + e.what());
  }
  std::map<std::string, Value> values;
  detail::walk(root, "", specs, source, values);
  for (const auto& s : schema) {
    if (values.count(s.key)) continue;
    if (s.required())
      throw Error(source + ": missing key '" + s.key + "' (" + detail::kind_name(s) + ": " + s.description + ")");
    values[s.key] = detail::convert_text(s, s.default_text, source + ": default of key '" + s.key + "'");
  }
  return Config(source, std::move(values), schema);
}

/// The key reference as a markdown table (docs/scenes.md is generated from it).
inline std::string schema_markdown(const Schema& schema) {
  std::string md = "| key | kind / unit | default | valid | meaning |\n|---|---|---|---|---|\n";
  for (const auto& s : schema) {
    std::string kind = detail::kind_name(s);
    if (s.kind == KeyKind::quantity) kind += " (" + units_text::describe(s.dimension) + ")";
    std::string valid = detail::range_text(s);
    if (!s.choices.empty()) valid = detail::join(s.choices, ", ");
    md += "| `" + s.key + "` | " + kind + " | " + (s.required() ? "required" : "`" + s.default_text + "`") + " | " +
          valid + " | " + s.description + " |\n";
  }
  return md;
}

}  // namespace sinkhole::scene
