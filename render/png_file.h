#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace glissade::render {

/// An RGBA image, rows from the top.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

/// Reads a PNG (any colour type, converted to 8-bit RGBA). Throws std::runtime_error naming the
/// file and what is wrong.
Image readPng(const std::string& path);
/// readPng, one shared instance per path.
std::shared_ptr<const Image> readPngCached(const std::string& path);

/// Writes RGBA rows from the top as a PNG (libpng), to a temporary name then renamed. Throws
/// std::runtime_error naming the file.
void writePng(const std::string& path, int width, int height,
              const std::vector<std::uint8_t>& rgba);

}  // namespace glissade::render
