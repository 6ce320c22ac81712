#include "render/png_writer.h"

#include <lodepng.h>
#include <zlib.h>

#include <cstdlib>
#include <stdexcept>

#include "io/atomic_file.h"

namespace ahcsim {

namespace {

constexpr int kZlibLevel = 6;

// lodepng's custom_zlib hook: the whole zlib stream of the filtered rows, in a malloc'd buffer
// that lodepng frees.
unsigned ZlibCompress(unsigned char** out, std::size_t* out_size, const unsigned char* in,
                      std::size_t in_size, const LodePNGCompressSettings*) {
  uLongf size = compressBound(static_cast<uLong>(in_size));
  *out = static_cast<unsigned char*>(std::malloc(size));
  if (!*out) return 83;  // lodepng's "memory allocation failed"
  if (compress2(*out, &size, in, static_cast<uLong>(in_size), kZlibLevel) != Z_OK) return 111;
  *out_size = size;
  return 0;
}

}  // namespace

std::vector<std::uint8_t> EncodePng(const RgbImage& image, PngRowFilter filter) {
  lodepng::State state;
  state.info_raw.colortype = state.info_png.color.colortype = LCT_RGB;
  state.info_raw.bitdepth = state.info_png.color.bitdepth = 8;
  state.encoder.auto_convert = 0;  // RGB as given: no palette search over every pixel
  state.encoder.filter_strategy = filter == PngRowFilter::kNone ? LFS_ZERO : LFS_MINSUM;
  state.encoder.zlibsettings.custom_zlib = ZlibCompress;
  std::vector<unsigned char> png;
  const unsigned error = lodepng::encode(png, image.rgb, static_cast<unsigned>(image.width_px),
                                         static_cast<unsigned>(image.height_px), state);
  if (error) throw RenderError(std::string("PNG encoder: ") + lodepng_error_text(error));
  return png;
}

void WritePng(const std::string& path, const RgbImage& image, PngRowFilter filter) {
  const std::vector<std::uint8_t> png = EncodePng(image, filter);
  try {
    WriteFileAtomically(path, std::string(png.begin(), png.end()));
  } catch (const std::runtime_error& e) {
    throw RenderError(e.what());
  }
}

}  // namespace ahcsim
