#include "render/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>

#ifndef AHCSIM_FONT_PATH
#error "AHCSIM_FONT_PATH (the TrueType file of the report fonts) is set by CMakeLists.txt"
#endif

namespace ahcsim {

namespace {

struct FreeTypeLibrary {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~FreeTypeLibrary() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

}  // namespace

std::string Font::DefaultPath() {
  return AHCSIM_FONT_PATH;
}

Font::Font(int pixel_size, const std::string& ttf_path) {
  FreeTypeLibrary ft;
  if (FT_Init_FreeType(&ft.library)) throw RenderError("fonts: FreeType cannot start");
  if (FT_New_Face(ft.library, ttf_path.c_str(), 0, &ft.face) ||
      FT_Set_Pixel_Sizes(ft.face, 0, static_cast<FT_UInt>(std::max(1, pixel_size))))
    throw RenderError(ttf_path + ": cannot read the plot font (Debian package fonts-dejavu-core)");
  const FT_Size_Metrics& m = ft.face->size->metrics;
  ascent_px_ = static_cast<int>(m.ascender >> 6);
  line_height_px_ = static_cast<int>((m.ascender - m.descender) >> 6);
  for (int c = 32; c < 127; ++c) {
    Glyph& g = glyphs_[static_cast<std::size_t>(c - 32)];
    if (FT_Load_Char(ft.face, static_cast<FT_ULong>(c), FT_LOAD_RENDER | FT_LOAD_TARGET_NORMAL))
      continue;  // an empty glyph
    const FT_GlyphSlot slot = ft.face->glyph;
    const FT_Bitmap& b = slot->bitmap;
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.width = static_cast<int>(b.width);
    g.rows = static_cast<int>(b.rows);
    g.advance = static_cast<int>((slot->advance.x + 32) >> 6);  // 26.6 fixed point, rounded
    g.coverage.resize(static_cast<std::size_t>(g.width) * g.rows);
    for (int r = 0; r < g.rows; ++r)
      std::copy_n(b.buffer + static_cast<std::ptrdiff_t>(r) * b.pitch, g.width,
                  g.coverage.begin() + static_cast<std::ptrdiff_t>(r) * g.width);
  }
}

const Font::Glyph& Font::GlyphOf(char c) const {
  const auto u = static_cast<unsigned char>(c);
  return glyphs_[static_cast<std::size_t>((u >= 32 && u < 127 ? u : '?') - 32)];
}

int Font::TextWidth(const std::string& text) const {
  int w = 0;
  for (const char c : text) w += GlyphOf(c).advance;
  return w;
}

void Font::Draw(Raster* raster, int x, int top, const std::string& text, Rgb rgb) const {
  const int baseline = top + ascent_px_;
  for (const char c : text) {
    const Glyph& g = GlyphOf(c);
    for (int r = 0; r < g.rows; ++r)
      for (int col = 0; col < g.width; ++col) {
        const std::uint8_t v = g.coverage[static_cast<std::size_t>(r) * g.width + col];
        if (v) raster->Blend(x + g.left + col, baseline - g.top + r, rgb, v / 255.0f);
      }
    x += g.advance;
  }
}

PixelRect Font::InkBox(int x, int top, const std::string& text) const {
  const int baseline = top + ascent_px_;
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -(1 << 30), y1 = -(1 << 30);
  for (const char c : text) {
    const Glyph& g = GlyphOf(c);
    if (g.width > 0 && g.rows > 0) {
      x0 = std::min(x0, x + g.left), x1 = std::max(x1, x + g.left + g.width);
      y0 = std::min(y0, baseline - g.top), y1 = std::max(y1, baseline - g.top + g.rows);
    }
    x += g.advance;
  }
  if (x1 < x0) return {x, top, 0, 0};
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace ahcsim
