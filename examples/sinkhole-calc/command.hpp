#pragma once
// sinkhole-calc's small command framework: each subcommand lives in its own cmd_*.cpp, declares
// its flags (unit strings, parsed lazily with the flag's name in every error message) and a run
// function that fills an Output (printed as a table or, with --json, as one JSON object).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cmath>
#include <functional>
#include <optional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <sinkhole/core/error.hpp>
#include <sinkhole/core/units.hpp>

namespace sinkhole::calc {

/// Ordered results: numbers in SI with their unit, booleans, short texts.
class Output {
public:
  void add(const std::string& key, double si_value, const std::string& unit) {
    require(std::isfinite(si_value), "internal error: result '" + key + "' is not finite");
    rows_.push_back({key, Kind::number, si_value, {}, unit});
  }
  void add_bool(const std::string& key, bool v) { rows_.push_back({key, Kind::boolean, v ? 1.0 : 0.0, {}, "bool"}); }
  void add_text(const std::string& key, const std::string& v) { rows_.push_back({key, Kind::text, 0.0, v, "text"}); }

  void print(std::ostream& os, bool json) const {
    if (json) print_json(os);
    else print_table(os);
  }

private:
  enum class Kind { number, boolean, text };
  struct Row { std::string key; Kind kind; double value; std::string text; std::string unit; };
  std::vector<Row> rows_;

  static std::string number(double v, const char* fmt) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
  }
  static std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + '"';
  }
  std::string value_text(const Row& r, bool json) const {
    switch (r.kind) {
      case Kind::number: return number(r.value, json ? "%.17g" : "%.6g");
      case Kind::boolean: return r.value != 0.0 ? "true" : "false";
      case Kind::text: return json ? quoted(r.text) : r.text;
    }
    return {};
  }
  void print_json(std::ostream& os) const {
    os << '{';
    for (const auto& r : rows_) os << quoted(r.key) << ": " << value_text(r, true) << ", ";
    os << "\"units\": {";
    for (std::size_t i = 0; i < rows_.size(); ++i)
      os << (i ? ", " : "") << quoted(rows_[i].key) << ": " << quoted(rows_[i].unit);
    os << "}}\n";
  }
  void print_table(std::ostream& os) const {
    std::size_t w = 0;
    for (const auto& r : rows_) w = std::max(w, r.key.size());
    for (const auto& r : rows_) {
      std::string unit = (r.kind == Kind::number && r.unit != "1") ? " " + r.unit : "";
      os << "  " << r.key << std::string(w - r.key.size() + 2, ' ') << value_text(r, false) << unit << '\n';
    }
  }
};

/// A flag holding a unit string ("0.96 mm"), parsed to quantity Q on use.
template <class Q>
class QuantityFlag {
public:
  explicit QuantityFlag(std::string name) : name_(std::move(name)) {}
  Q operator()() const {
    try {
      return units::parse<Q>(text_);
    } catch (const Error& e) {
      throw Error(name_ + ": " + e.what());
    }
  }
  double si() const { return (*this)().value(); }
  bool given() const { return given_; }
  std::string& text() { return text_; }
  bool& given_ref() { return given_; }

private:
  std::string name_, text_;
  bool given_ = false;
};

/// One subcommand: its CLI11 app, its flags and what it runs.
class Subcommand {
public:
  explicit Subcommand(CLI::App* app) : app_(app) {}

  /// A flag taking a unit string. An empty default makes the flag required. `range` states the
  /// validity range for --help (the model itself checks it).
  template <class Q>
  QuantityFlag<Q>& quantity(const std::string& name, const std::string& what, const std::string& unit,
                            const std::string& default_text = "", const std::string& range = "") {
    auto flag = std::make_shared<QuantityFlag<Q>>(name);
    flag->text() = default_text;
    auto* opt = app_->add_option(name, flag->text(), help(what, unit, range));
    opt->type_name("\"VALUE UNIT\"");
    if (default_text.empty()) opt->required();
    else opt->default_str(default_text);
    opt->each([f = flag.get()](const std::string&) { f->given_ref() = true; });
    holders_.push_back(flag);
    return *flag;
  }

  /// A dimensionless number flag (porosity, sphericity, ...).
  double& number(const std::string& name, const std::string& what, std::optional<double> default_value,
                 const std::string& range = "") {
    auto value = std::make_shared<double>(default_value.value_or(0.0));
    auto* opt = app_->add_option(name, *value, help(what, "dimensionless", range));
    if (!default_value) opt->required();
    else opt->default_val(*default_value);
    holders_.push_back(value);
    return *value;
  }

  CLI::App& app() { return *app_; }
  std::function<void(Output&)> run;

private:
  static std::string help(const std::string& what, const std::string& unit, const std::string& range) {
    std::string h = what + " [" + unit;
    if (!range.empty()) h += "; valid " + range;
    return h + "]";
  }
  CLI::App* app_;
  std::vector<std::shared_ptr<void>> holders_;
};

struct Registration {
  std::string name, description;
  void (*setup)(Subcommand&);
};

inline std::vector<Registration>& registry() {
  static std::vector<Registration> r;
  return r;
}

inline bool register_command(std::string name, std::string description, void (*setup)(Subcommand&)) {
  registry().push_back({std::move(name), std::move(description), setup});
  return true;
}

}  // namespace sinkhole::calc

/// Registers a subcommand from its own translation unit: SINKHOLE_CALC_COMMAND(ratio, "...", setup)
#define SINKHOLE_CALC_COMMAND(ident, name, description, setup) \
  [[maybe_unused]] static const bool sinkhole_calc_registered_##ident =   \
      ::sinkhole::calc::register_command(name, description, setup)
