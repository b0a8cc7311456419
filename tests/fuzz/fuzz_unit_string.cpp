// libFuzzer target: the unit-string parser (include/sinkhole/core/unit_string.hpp).
// Any input must either parse to a finite SI value with a dimension, or throw sinkhole::Error;
// anything else (another exception, a crash, a sanitizer report, a non-finite value) is a bug.
// Built by scripts/fuzz with clang++ -fsanitize=fuzzer,address,undefined.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include <sinkhole/core/unit_string.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace ut = sinkhole::units_text;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    ut::Parsed p = ut::parse(text);
    if (!std::isfinite(p.si_value)) std::abort();  // the parser promises a finite value
    (void)ut::describe(p.dimension);
    (void)ut::dimension_name(p.dimension);
  } catch (const sinkhole::Error& e) {
    if (std::string_view(e.what()).empty()) std::abort();  // an error always says something
  }
  try {
    double v = ut::parse_si(text, ut::length_dim);
    if (!std::isfinite(v)) std::abort();
  } catch (const sinkhole::Error&) {
  }
  return 0;
}
