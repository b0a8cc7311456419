// Helpers the analytical tests share (one definition, so the unity build can merge the files).
#pragma once

#include <string>

#include <sinkhole/core/error.hpp>
#include <sinkhole/core/units.hpp>

namespace analytical_test {
/// A length given in millimetres.
inline sinkhole::units::length mm(double v) { return sinkhole::units::length::from_value(v * 1e-3); }

/// The message of the sinkhole::Error that f throws, or "no error".
inline std::string error_of(auto f) {
  try {
    f();
  } catch (const sinkhole::Error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace analytical_test
