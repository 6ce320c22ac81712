// A small CPU rasteriser on an RgbImage, for the report PNGs (charts, heat maps) so that they
// need no OpenGL: filled rectangles, anti-aliased thick polylines and alpha blending. Pixel
// (x, y) covers [x, x+1) × [y, y+1), y down from the top; drawing outside the image is clipped.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "render/image.h"

namespace ahcsim {

using Rgb = std::array<float, 3>;  // each channel in [0, 1]

struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;  // top-left corner, y down
};

class Raster {
 public:
  Raster(int width_px, int height_px, Rgb background);
  int width_px() const { return image_.width_px; }
  int height_px() const { return image_.height_px; }
  const RgbImage& image() const { return image_; }
  RgbImage& image() { return image_; }

  // Blends `rgb` over the rectangle with opacity `alpha` in [0, 1].
  void FillRect(PixelRect r, Rgb rgb, float alpha = 1.0f);
  // Blends `rgb` over pixel (x, y) with opacity `coverage` in [0, 1]; clipped.
  void Blend(int x, int y, Rgb rgb, float coverage);
  // A polyline through (x_i, y_i) in pixel coordinates (continuous: the centre of pixel (0, 0)
  // is (0.5, 0.5)), `width_px` wide with round joins, anti-aliased over one pixel. Each pixel is
  // blended once, with the largest coverage of any segment, so joins do not darken. Points with
  // a non-finite coordinate break the line.
  void Polyline(const std::vector<float>& x, const std::vector<float>& y, Rgb rgb, float width_px);
  void Line(float x0, float y0, float x1, float y1, Rgb rgb, float width_px);
  // Drawing (Blend, Polyline, Line) is limited to `clip` (within the image) until ResetClip.
  void SetClip(PixelRect clip);
  void ResetClip() { SetClip({0, 0, width_px(), height_px()}); }

 private:
  void CoverSegment(float x0, float y0, float x1, float y1, float half_width_px);
  void FlushCoverage(Rgb rgb);
  RgbImage image_;
  int clip_x0_ = 0, clip_y0_ = 0, clip_x1_ = 0, clip_y1_ = 0;  // [x0, x1) × [y0, y1)
  std::vector<std::uint8_t> coverage_;  // per pixel, 0..255, for the polyline being drawn
  int dirty_x0_ = 0, dirty_y0_ = 0, dirty_x1_ = -1, dirty_y1_ = -1;
};

}  // namespace ahcsim
