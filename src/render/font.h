// Anti-aliased text for the CPU rasteriser: a TrueType face (DejaVu Sans from Debian's
// fonts-dejavu-core, found at configure time) rendered by FreeType at one pixel size, its
// printable ASCII glyphs cached. Bytes outside 32..126 draw as '?'.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/raster.h"

namespace ahcsim {

class Font {
 public:
  // `pixel_size` is the em height in pixels. Throws RenderError when the font file cannot be
  // read (the message names it).
  explicit Font(int pixel_size, const std::string& ttf_path = DefaultPath());
  static std::string DefaultPath();

  int Ascent() const { return ascent_px_; }  // baseline below the top of a line
  int LineHeight() const { return line_height_px_; }
  int TextWidth(const std::string& text) const;
  // Draws `text` with the top of its line at `top` and its left edge at `x`.
  void Draw(Raster* raster, int x, int top, const std::string& text, Rgb rgb) const;
  // The pixel box the glyphs of `text` would ink (empty for blank text), for tests and layout.
  PixelRect InkBox(int x, int top, const std::string& text) const;

 private:
  struct Glyph {
    int left = 0, top = 0, width = 0, rows = 0, advance = 0;  // px; top above the baseline
    std::vector<std::uint8_t> coverage;                       // rows × width
  };
  const Glyph& GlyphOf(char c) const;
  std::array<Glyph, 95> glyphs_;
  int ascent_px_ = 0, line_height_px_ = 0;
};

}  // namespace ahcsim
