#pragma once
// sinkhole::Error: the one exception type the engine throws for bad input, a violated domain
// of validity or a numerical failure. The message says what was wrong and where.
#include <stdexcept>
#include <string>

namespace sinkhole {

class Error : public std::runtime_error {
public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// Throws Error(message) unless `condition` holds. Use for domain checks:
/// `require(r_open < h - r, "r' must be < h_s - r")`.
inline void require(bool condition, const std::string& message) {
  if (!condition) throw Error(message);
}

}  // namespace sinkhole
