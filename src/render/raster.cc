#include "render/raster.h"

#include <algorithm>
#include <cmath>

namespace ahcsim {

namespace {

std::uint8_t ToByte(float channel) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(channel, 0.0f, 1.0f) * 255.0f));
}

std::uint8_t Mix(std::uint8_t under, std::uint8_t over, float alpha) {
  return static_cast<std::uint8_t>(std::lround(under + (over - under) * alpha));
}

}  // namespace

Raster::Raster(int width_px, int height_px, Rgb background) {
  image_.Resize(std::max(0, width_px), std::max(0, height_px));
  FillRect({0, 0, width_px, height_px}, background);
  coverage_.assign(static_cast<std::size_t>(image_.width_px) * image_.height_px, 0);
  ResetClip();
}

void Raster::SetClip(PixelRect clip) {
  clip_x0_ = std::clamp(clip.x, 0, image_.width_px);
  clip_y0_ = std::clamp(clip.y, 0, image_.height_px);
  clip_x1_ = std::clamp(clip.x + clip.width, clip_x0_, image_.width_px);
  clip_y1_ = std::clamp(clip.y + clip.height, clip_y0_, image_.height_px);
}

void Raster::FillRect(PixelRect r, Rgb rgb, float alpha) {
  const int x0 = std::max(0, r.x), x1 = std::min(image_.width_px, r.x + r.width);
  const int y0 = std::max(0, r.y), y1 = std::min(image_.height_px, r.y + r.height);
  const std::array<std::uint8_t, 3> c{ToByte(rgb[0]), ToByte(rgb[1]), ToByte(rgb[2])};
  const float a = std::clamp(alpha, 0.0f, 1.0f);
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* p = image_.rgb.data() + 3 * (static_cast<std::size_t>(y) * image_.width_px + x0);
    for (int x = x0; x < x1; ++x, p += 3)
      for (int k = 0; k < 3; ++k) p[k] = a >= 1.0f ? c[k] : Mix(p[k], c[k], a);
  }
}

void Raster::Blend(int x, int y, Rgb rgb, float coverage) {
  if (x < clip_x0_ || y < clip_y0_ || x >= clip_x1_ || y >= clip_y1_ || !(coverage > 0)) return;
  std::uint8_t* p = image_.rgb.data() + 3 * (static_cast<std::size_t>(y) * image_.width_px + x);
  const float a = std::min(coverage, 1.0f);
  for (int k = 0; k < 3; ++k) p[k] = Mix(p[k], ToByte(rgb[k]), a);
}

// Coverage of a pixel whose centre is at distance d from the segment: 1 inside the line, a
// linear ramp over the one pixel straddling its edge, 0 beyond.
void Raster::CoverSegment(float x0, float y0, float x1, float y1, float half_width_px) {
  const float reach = half_width_px + 0.5f;
  // Pixel bounds in float first: a point far off the image must not overflow an int.
  const auto bound = [](float v, int lo, int hi) {
    return static_cast<int>(std::clamp(v, static_cast<float>(lo), static_cast<float>(hi)));
  };
  const int px0 = bound(std::floor(std::min(x0, x1) - reach), clip_x0_, clip_x1_);
  const int px1 = bound(std::ceil(std::max(x0, x1) + reach), clip_x0_ - 1, clip_x1_ - 1);
  const int py0 = bound(std::floor(std::min(y0, y1) - reach), clip_y0_, clip_y1_);
  const int py1 = bound(std::ceil(std::max(y0, y1) + reach), clip_y0_ - 1, clip_y1_ - 1);
  if (px0 > px1 || py0 > py1) return;
  dirty_x0_ = std::min(dirty_x0_, px0), dirty_x1_ = std::max(dirty_x1_, px1);
  dirty_y0_ = std::min(dirty_y0_, py0), dirty_y1_ = std::max(dirty_y1_, py1);
  const float dx = x1 - x0, dy = y1 - y0, length2 = dx * dx + dy * dy;
  for (int py = py0; py <= py1; ++py) {
    const float cy = static_cast<float>(py) + 0.5f;
    std::uint8_t* row = coverage_.data() + static_cast<std::size_t>(py) * image_.width_px;
    for (int px = px0; px <= px1; ++px) {
      const float cx = static_cast<float>(px) + 0.5f;
      const float t =
          length2 > 0 ? std::clamp(((cx - x0) * dx + (cy - y0) * dy) / length2, 0.0f, 1.0f) : 0.0f;
      const float ex = cx - (x0 + t * dx), ey = cy - (y0 + t * dy);
      const float c = std::clamp(reach - std::sqrt(ex * ex + ey * ey), 0.0f, 1.0f);
      const auto level = static_cast<std::uint8_t>(std::lround(c * 255.0f));
      row[px] = std::max(row[px], level);
    }
  }
}

void Raster::FlushCoverage(Rgb rgb) {
  for (int y = dirty_y0_; y <= dirty_y1_; ++y)
    for (int x = dirty_x0_; x <= dirty_x1_; ++x) {
      std::uint8_t& c = coverage_[static_cast<std::size_t>(y) * image_.width_px + x];
      if (c) Blend(x, y, rgb, c / 255.0f);
      c = 0;
    }
  dirty_x0_ = image_.width_px, dirty_y0_ = image_.height_px, dirty_x1_ = dirty_y1_ = -1;
}

void Raster::Polyline(const std::vector<float>& x, const std::vector<float>& y, Rgb rgb,
                      float width_px) {
  dirty_x0_ = image_.width_px, dirty_y0_ = image_.height_px, dirty_x1_ = dirty_y1_ = -1;
  const float half = 0.5f * std::max(width_px, 0.0f);
  const std::size_t n = std::min(x.size(), y.size());
  bool have_previous = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      have_previous = false;
      continue;
    }
    if (have_previous)
      CoverSegment(x[i - 1], y[i - 1], x[i], y[i], half);
    else if (i + 1 >= n || !std::isfinite(x[i + 1]) || !std::isfinite(y[i + 1]))
      CoverSegment(x[i], y[i], x[i], y[i], half);  // a lone point: a dot
    have_previous = true;
  }
  FlushCoverage(rgb);
}

void Raster::Line(float x0, float y0, float x1, float y1, Rgb rgb, float width_px) {
  Polyline({x0, x1}, {y0, y1}, rgb, width_px);
}

}  // namespace ahcsim
