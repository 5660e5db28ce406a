#include "render/image_codecs.h"

// clang-format off
#include <cstdio>  // jpeglib.h needs FILE and size_t first
#include <jpeglib.h>
// clang-format on
#include <png.h>

#include <csetjmp>
#include <stdexcept>

namespace glissade::render {

namespace {

struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {0};
};

[[noreturn]] void jpegFail(j_common_ptr c) {
  auto* e = reinterpret_cast<JpegError*>(c->err);
  (*c->err->format_message)(c, e->message);
  std::longjmp(e->jump, 1);
}

// libjpeg reports errors by longjmp: this frame holds no object with a destructor past setjmp.
const char* readJpeg(const std::uint8_t* data, std::size_t size, int max_side, Image& out,
                     bool& too_large, JpegError& err) {
  jpeg_decompress_struct cinfo;
  cinfo.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = jpegFail;
  err.mgr.output_message = [](j_common_ptr) {};  // warnings (corrupt data recovered) stay quiet
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&cinfo);
    return err.message;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(&cinfo, TRUE);
  if (cinfo.image_width > static_cast<unsigned>(max_side) ||
      cinfo.image_height > static_cast<unsigned>(max_side)) {
    out.width = static_cast<int>(cinfo.image_width);
    out.height = static_cast<int>(cinfo.image_height);
    too_large = true;
    jpeg_destroy_decompress(&cinfo);
    return "";
  }
  cinfo.out_color_space = JCS_EXT_RGBA;
  jpeg_start_decompress(&cinfo);
  out.width = static_cast<int>(cinfo.output_width);
  out.height = static_cast<int>(cinfo.output_height);
  out.rgba.resize(static_cast<size_t>(out.width) * out.height * 4);
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = out.rgba.data() + static_cast<size_t>(cinfo.output_scanline) * out.width * 4;
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return nullptr;
}

}  // namespace

std::string tooLarge(const std::string& name, long w, long h, int max_side) {
  return name + ": a " + std::to_string(w) + "x" + std::to_string(h) + " image; expected at most " +
         std::to_string(max_side) + " pixels a side";
}

Image decodeJpeg(const std::uint8_t* data, std::size_t size, const std::string& name,
                 int max_side) {
  Image out;
  bool too_large = false;
  JpegError err;
  if (const char* why = readJpeg(data, size, max_side, out, too_large, err))
    throw std::runtime_error(name + ": cannot read as JPEG (" + why + ")");
  if (too_large) throw std::runtime_error(tooLarge(name, out.width, out.height, max_side));
  return out;
}

Image decodePng(const std::uint8_t* data, std::size_t size, const std::string& name, int max_side) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, data, size))
    throw std::runtime_error(name + ": cannot read as PNG (" + img.message + ")");
  if (img.width > static_cast<unsigned>(max_side) || img.height > static_cast<unsigned>(max_side)) {
    const std::string why = tooLarge(name, img.width, img.height, max_side);
    png_image_free(&img);
    throw std::runtime_error(why);
  }
  img.format = PNG_FORMAT_RGBA;
  Image out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.rgba.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgba.data(), 0, nullptr)) {
    const std::string why = img.message;
    png_image_free(&img);
    throw std::runtime_error(name + ": cannot read as PNG (" + why + ")");
  }
  return out;
}

}  // namespace glissade::render
