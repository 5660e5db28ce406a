#pragma once
#include <string>

namespace glissade::io {

/// Writes text to path through a temporary file in the same folder and a rename, so a reader
/// never sees half a file and a failed write leaves the old file as it was.
void writeFileAtomic(const std::string& path, const std::string& text);

}  // namespace glissade::io
