// Texture files through stb_image (decodeImage: JPEG, PNG, BMP or TGA by content):
// an image of the size it says, or an error naming it; never a crash or a huge allocation.
#include <stdexcept>

#include "fuzz_support.h"
#include "render/image.h"

using namespace glissade;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const render::Image im = render::decodeImage(data, size, "fuzz_input");
    if (im.width <= 0 || im.height <= 0 || im.width > render::kMaxTextureSide ||
        im.height > render::kMaxTextureSide)
      fuzz::finding("impossible image size accepted", "fuzz_input");
    if (im.rgba.size() != static_cast<size_t>(im.width) * im.height * 4)
      fuzz::finding("pixels do not match the size", "fuzz_input");
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind("fuzz_input: ", 0) != 0)
      fuzz::finding("error does not name the file", e.what());
  }
  return 0;
}
