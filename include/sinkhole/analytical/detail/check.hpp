#pragma once
// Domain checks for the analytical models that cost nothing when they pass: the message (and
// any number formatting in it) is only built on failure. Messages state the violated condition
// ("D/d_p = 60 must be <= 53.6").
#include <cstdio>
#include <string>

#include "../../core/error.hpp"

namespace sinkhole::analytical::detail {

inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// Throws Error(message) unless `ok`.
inline void check(bool ok, const char* message) {
  if (!ok) [[unlikely]]
    throw Error(message);
}

/// Throws Error(message()) unless `ok`; `message` is a callable building the text.
template <class MessageFn>
requires requires(MessageFn f) { std::string(f()); }
inline void check(bool ok, MessageFn&& message) {
  if (!ok) [[unlikely]]
    throw Error(std::string(message()));
}

}  // namespace sinkhole::analytical::detail
