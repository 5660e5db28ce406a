#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/model/mesh.h"

namespace glissade::render {

/// An RGBA image, rows from the top.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

/// Largest texture side taken (OpenGL 4.5 implementations guarantee 16384).
constexpr int kMaxTextureSide = 16384;

/// Reads an image file (JPEG: libjpeg-turbo, PNG: libpng, BMP or TGA: stb_image) as 8-bit RGBA.
/// Throws std::runtime_error naming the file and what is wrong.
Image readImage(const std::string& path);
/// The same from an image file's bytes; `name` is what an error calls it.
Image decodeImage(const std::uint8_t* data, std::size_t size, const std::string& name);

/// The mesh's diffuse texture (its file or the image embedded in the mesh file), one shared
/// instance per texture. A texture that cannot be read is reported once through the warning
/// handler and gives nullptr: the mesh is then drawn in its material colour.
std::shared_ptr<const Image> meshTexture(const model::Mesh& mesh);

/// Where render/'s warnings go (nullptr, the default: "warning: ..." lines on stderr). Thread
/// safe; the handler is called from whichever thread builds a draw list.
void setWarningHandler(std::function<void(const std::string&)> handler);
void warn(const std::string& message);

}  // namespace glissade::render
