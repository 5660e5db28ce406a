#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "render/image.h"

namespace glissade::render {

/// JPEG through libjpeg-turbo and PNG through libpng, from a file's bytes, as 8-bit RGBA. Throw
/// std::runtime_error naming `name`; an image wider or taller than max_side is refused from its
/// header, before its pixels are allocated.
/// "NAME: a WxH image; expected at most MAX pixels a side": every decoder's refusal.
std::string tooLarge(const std::string& name, long w, long h, int max_side);

Image decodeJpeg(const std::uint8_t* data, std::size_t size, const std::string& name, int max_side);
Image decodePng(const std::uint8_t* data, std::size_t size, const std::string& name, int max_side);

}  // namespace glissade::render
