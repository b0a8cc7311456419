// libFuzzer target: the scene-file loader (include/sinkhole/scene/config.hpp: toml11 parse, schema
// walk, unit strings, ranges, defaults) with sinkhole-run's schema (scene/schema.hpp; a local
// schema with every key kind where that header is absent). Any input must either load -- every
// quantity and number then finite and inside its range -- or throw sinkhole::Error with a
// one-line message; anything else (another exception, a crash, a sanitizer report) is a bug.
// Built by scripts/fuzz with clang++ -fsanitize=fuzzer,address,undefined.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include <sinkhole/scene/config.hpp>
#if __has_include(<sinkhole/scene/schema.hpp>)
#include <sinkhole/scene/schema.hpp>
#define SINKHOLE_FUZZ_SCENE_SCHEMA 1
#endif

namespace {
namespace sc = sinkhole::scene;
namespace ut = sinkhole::units_text;

sc::Schema fuzz_schema() {
#ifdef SINKHOLE_FUZZ_SCENE_SCHEMA
  return sc::scene_schema();
#else
  const double inf = std::numeric_limits<double>::infinity();
  return {sc::text_key("name", "", {}, "scene name"),
          sc::integer_key("dimension", "", "2 or 3", 2, 3),
          sc::list_key("effects", "gravity,walls", {"gravity", "walls", "darcy"}, "effects"),
          sc::quantity_key("box.width", ut::length_dim, "", "width", 0, inf, false),
          sc::quantity_key("water.conductivity", ut::length_dim * ut::time_dim.pow(-1), "0.025 m/s", "k0", 0, inf, false),
          sc::number_key("bed.porosity", "0.4", "porosity", 0, 1, false, false),
          sc::bool_key("box.periodic", "false", "periodic"),
          sc::text_key("defect.kind", "none", {"none", "floor", "side"}, "defect")};
#endif
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sc::Schema schema = fuzz_schema();
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const sc::Config c = sc::parse_config(text, "fuzz.toml", schema);
    for (const auto& s : schema) {
      if (s.kind == sc::KeyKind::quantity || s.kind == sc::KeyKind::number) {
        const double v = c.si(s.key);
        if (!std::isfinite(v) || v < s.min || v > s.max) std::abort();  // the loader promises its range
      } else if (s.kind == sc::KeyKind::integer) {
        (void)c.integer(s.key);
      } else if (s.kind == sc::KeyKind::boolean) {
        (void)c.flag(s.key);
      } else if (s.kind == sc::KeyKind::text) {
        (void)c.text(s.key);
      } else {
        (void)c.list(s.key);
      }
      (void)c.where(s.key);
    }
  } catch (const sinkhole::Error& e) {
    const std::string_view m(e.what());
    if (m.empty() || m.find('\n') != std::string_view::npos) std::abort();  // one line, never empty
  }
  return 0;
}
