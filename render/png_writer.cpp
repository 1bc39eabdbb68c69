#include "render/png_writer.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/common/atomic_file.hpp"

namespace felis::render {

namespace {

// libpng reports through these instead of printing to stderr; the message ends up in our error.
void store_png_error(png_structp png, png_const_charp message) {
  auto* text = static_cast<std::string*>(png_get_error_ptr(png));
  if (text != nullptr) *text = message;
  png_longjmp(png, 1);
}
void ignore_png_warning(png_structp, png_const_charp) {}

// Writes with libpng's setjmp error handling; returns an empty string on success.
std::string write_png_file(const Image& image, std::FILE* file, const PngOptions& options) {
  std::string libpng_message;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &libpng_message, store_png_error,
                                            ignore_png_warning);
  if (png == nullptr) return "png_create_write_struct failed";
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return "png_create_info_struct failed";
  }
  std::vector<std::uint8_t> rgb_row;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return "libpng error while writing: " + libpng_message;
  }
  png_init_io(png, file);
  png_set_compression_level(png, options.compression_level);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8,
               options.keep_alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  rgb_row.resize(static_cast<std::size_t>(image.width) * 3);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* source = image.rgba.data() + image.offset(0, y);
    if (options.keep_alpha) {
      png_write_row(png, const_cast<png_bytep>(source));
    } else {
      for (int x = 0; x < image.width; ++x) {
        std::memcpy(&rgb_row[static_cast<std::size_t>(x) * 3], source + 4 * x, 3);
      }
      png_write_row(png, rgb_row.data());
    }
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return {};
}

}  // namespace

void write_png(const Image& image, const std::string& path, const PngOptions& options) {
  if (image.empty() || image.rgba.size() != image.offset(0, image.height)) {
    throw std::runtime_error("write_png " + path + ": image is empty or its size is inconsistent");
  }
  PendingFile pending(path);
  std::FILE* file = std::fopen(pending.temporary().c_str(), "wb");
  if (file == nullptr) {
    throw std::runtime_error("write_png: cannot open " + pending.temporary().string() + ": " +
                             std::strerror(errno));
  }
  std::string error = write_png_file(image, file, options);
  if (std::fclose(file) != 0 && error.empty()) error = std::strerror(errno);
  if (!error.empty()) throw std::runtime_error("write_png " + path + ": " + error);
  pending.commit();
}

}  // namespace felis::render
