#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace glissade::model {

/// The parts of an SRDF that Glissade uses.
struct Srdf {
  std::map<std::string, std::map<std::string, double>> group_states;  ///< state -> joint -> value
  std::vector<std::pair<std::string, std::string>> disabled_collisions;  ///< link pairs
};

/// Parses an SRDF file with tinyxml2. Throws LoadError naming the file, line and element.
Srdf loadSrdf(const std::string& path);

}  // namespace glissade::model
