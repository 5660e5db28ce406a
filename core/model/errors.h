#pragma once
#include <stdexcept>
#include <string>

namespace glissade {

/// A file could not be loaded. The message names the file, the element and what was expected.
class LoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace glissade
