#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace glissade::render {

/// Writes RGBA rows from the top as a PNG (libpng), to a temporary name then renamed. Throws
/// std::runtime_error naming the file.
void writePng(const std::string& path, int width, int height,
              const std::vector<std::uint8_t>& rgba);

}  // namespace glissade::render
