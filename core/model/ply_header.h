#pragma once
#include <string>

namespace glissade::model {

/// Checks a PLY file's header (up to end_header) against the PLY grammar: "ply", one format
/// line, then comment, obj_info, element NAME COUNT and property [list TYPE] TYPE NAME lines.
/// Returns "" when it is well formed, else "LINE: what was expected". assimp 5.2's PLY reader
/// loops forever on some malformed headers (an unknown property type), so loadMesh asks first.
std::string plyHeaderError(const std::string& path);

}  // namespace glissade::model
