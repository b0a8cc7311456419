#pragma once
// Short number formatting for domain-error messages ("D/d_p = 60 must be <= 53.6").
#include <cstdio>
#include <string>

namespace sinkhole::analytical::detail {

inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace sinkhole::analytical::detail
