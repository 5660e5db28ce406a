#pragma once
#include <sstream>
#include <string>

namespace glissade::io {

/// A number for a message: `digits` significant digits, no trailing zeros.
inline std::string fmt(double v, int digits = 3) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace glissade::io
