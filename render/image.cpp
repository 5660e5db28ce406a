#include "render/image.h"

#include "render/image_codecs.h"

// JPEG and PNG go to libjpeg-turbo and libpng; stb_image, compiled here with internal linkage
// (assimp's draco exports an older copy that would otherwise be called), reads BMP and TGA
// only: its JPEG Huffman tables and 16-bit PNM overflow their buffers (found by fuzzing).
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_BMP
#define STBI_ONLY_TGA
#include <stb_image.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

namespace glissade::render {

namespace {

std::mutex& warningMutex() {
  static std::mutex m;
  return m;
}

std::function<void(const std::string&)>& warningHandler() {
  static std::function<void(const std::string&)> h;
  return h;
}

Image fromStb(stbi_uc* pixels, int w, int h, const std::string& name) {
  if (!pixels)
    throw std::runtime_error(name + ": cannot read as an image (" + stbi_failure_reason() +
                             "); expected JPEG, PNG, BMP or TGA");
  if (w <= 0 || h <= 0) {  // a header without pixels
    stbi_image_free(pixels);
    throw std::runtime_error(name + ": the image has no pixels (" + std::to_string(w) + "x" +
                             std::to_string(h) + ")");
  }
  Image out;
  out.width = w;
  out.height = h;
  out.rgba.assign(pixels, pixels + static_cast<size_t>(w) * h * 4);
  stbi_image_free(pixels);
  return out;
}

// An embedded texture: the image file's bytes, or raw texels when its width and height are set.
Image embeddedImage(const model::Mesh& mesh) {
  const model::EmbeddedTexture& e = *mesh.embedded_texture;
  if (e.width > 0 && e.height > 0) {
    if (e.data.size() != static_cast<size_t>(e.width) * e.height * 4)
      throw std::runtime_error(mesh.texture + ": embedded texels do not match " +
                               std::to_string(e.width) + "x" + std::to_string(e.height));
    return {e.width, e.height, e.data};
  }
  return decodeImage(e.data.data(), e.data.size(), mesh.texture);
}

}  // namespace

Image readImage(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (std::error_code ec; !std::filesystem::is_regular_file(path, ec) || !in)
    throw std::runtime_error(path + ": texture file not found");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  return decodeImage(bytes.data(), bytes.size(), path);
}

Image decodeImage(const std::uint8_t* data, std::size_t size, const std::string& name) {
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error(name + ": image larger than 2 GB");
  if (size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF)
    return decodeJpeg(data, size, name, kMaxTextureSide);
  static const std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size >= 8 && std::equal(data, data + 8, kPng))
    return decodePng(data, size, name, kMaxTextureSide);
  int w = 0, h = 0, n = 0;
  // The header first: a file that claims a huge image is refused before it is allocated.
  if (stbi_info_from_memory(data, static_cast<int>(size), &w, &h, &n) &&
      (w > kMaxTextureSide || h > kMaxTextureSide))
    throw std::runtime_error(tooLarge(name, w, h, kMaxTextureSide));
  stbi_uc* pixels = stbi_load_from_memory(data, static_cast<int>(size), &w, &h, &n, 4);
  return fromStb(pixels, w, h, name);
}

std::shared_ptr<const Image> meshTexture(const model::Mesh& mesh) {
  if (mesh.texture.empty()) return nullptr;
  static std::mutex mutex;
  // A failed texture is cached as nullptr: one warning per file, not one per frame.
  static std::map<std::string, std::shared_ptr<const Image>> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(mesh.texture); it != cache.end()) return it->second;
  }
  std::shared_ptr<const Image> image;
  try {
    image = std::make_shared<const Image>(mesh.embedded_texture ? embeddedImage(mesh)
                                                                : readImage(mesh.texture));
  } catch (const std::exception& e) {
    warn(std::string(e.what()) + "; " + mesh.path + " is drawn in its material colour");
  }
  std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(mesh.texture, image).first->second;
}

void setWarningHandler(std::function<void(const std::string&)> handler) {
  std::lock_guard<std::mutex> lock(warningMutex());
  warningHandler() = std::move(handler);
}

void warn(const std::string& message) {
  std::lock_guard<std::mutex> lock(warningMutex());
  if (warningHandler())
    warningHandler()(message);
  else
    std::cerr << "warning: " << message << "\n";
}

}  // namespace glissade::render
