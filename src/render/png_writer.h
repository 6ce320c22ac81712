// PNG encoding (RGB, 8 bits per channel): lodepng writes the file's chunks and zlib (level 6)
// deflates the pixel rows, about 3.5× faster than lodepng's own deflate at a smaller file for
// the report charts. The encoder is deterministic: the same pixels give the same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/image.h"

namespace ahcsim {

// Row filters before deflate. kNone suits charts and heat maps (flat colours: deflate finds the
// repeats itself, and lodepng's per-row filter choice would cost 2× the deflate); kAdaptive
// (lodepng's minimum-sum choice per row) suits rendered scenes, whose shading it turns into
// small differences.
enum class PngRowFilter { kNone, kAdaptive };

std::vector<std::uint8_t> EncodePng(
    const RgbImage& image,
    PngRowFilter filter = PngRowFilter::kNone);  // throws RenderError
// Writes atomically ("<path>.partial", then rename). Throws RenderError.
void WritePng(const std::string& path, const RgbImage& image,
              PngRowFilter filter = PngRowFilter::kNone);

}  // namespace ahcsim
