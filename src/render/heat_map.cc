#include "render/heat_map.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "render/font.h"
#include "render/png_writer.h"
#include "render/raster.h"

namespace ahcsim {

namespace {

constexpr int kMargin_px = 20;
constexpr int kPanelGap_px = 50;
constexpr int kCellGap_px = 2;
constexpr int kSwatch_px = 18;
constexpr Rgb kInk{0.1f, 0.1f, 0.12f};

// Draws on the CPU raster with text in two sizes (render/font.h).
class Painter {
 public:
  Painter(Raster* raster, const Font* normal, const Font* big)
      : raster_(raster), normal_(normal), big_(big) {}
  int width() const { return raster_->width_px(); }
  int height() const { return raster_->height_px(); }
  int TextWidth(const std::string& text, bool big = false) const {
    return (big ? big_ : normal_)->TextWidth(text);
  }
  int LineHeight(bool big = false) const { return (big ? big_ : normal_)->LineHeight(); }
  void Fill(int x, int top, int w, int h, Rgb rgb) const { raster_->FillRect({x, top, w, h}, rgb); }
  // Text centred in the box, on the box's colour.
  void Label(int x, int top, int w, int h, const std::string& text, Rgb bg,
             bool big = false) const {
    Fill(x, top, w, h, bg);
    const Font& font = big ? *big_ : *normal_;
    font.Draw(raster_, x + (w - font.TextWidth(text)) / 2, top + (h - font.LineHeight()) / 2, text,
              kInk);
  }
  // Text starting at x, on white.
  void Text(int x, int top, const std::string& text, bool big = false) const {
    const int w = TextWidth(text, big) + 4;
    Label(x, top, w, LineHeight(big) + 4, text, {1, 1, 1}, big);
  }

 private:
  Raster* raster_;
  const Font *normal_, *big_;
};

// Splits `text` at spaces into lines no wider than `width_px`.
std::vector<std::string> Wrap(const Painter& p, const std::string& text, int width_px) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start <= text.size()) {
    auto end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && p.TextWidth(longer) > width_px) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
    start = end + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

void DrawPanel(const Painter& p, const HeatMap& map, const HeatMapPanel& panel, int x, int top,
               int w, int h) {
  const int line = p.LineHeight() + 8;
  int y_label_w = p.TextWidth(map.y_title);
  for (const auto& l : panel.y_labels) y_label_w = std::max(y_label_w, p.TextWidth(l));
  y_label_w += 12;
  p.Text(x + y_label_w, top, panel.title);
  p.Text(x, top + line, map.y_title);
  const int grid_x = x + y_label_w, grid_top = top + 2 * line;
  const int grid_w = w - y_label_w, grid_h = h - 4 * line;
  const int cols = static_cast<int>(panel.x_labels.size());
  const int rows = static_cast<int>(panel.y_labels.size());
  if (cols == 0 || rows == 0 || grid_w < cols || grid_h < rows) return;
  const double cell_w = static_cast<double>(grid_w) / cols,
               cell_h = static_cast<double>(grid_h) / rows;
  for (int r = 0; r < rows; ++r) {
    const int cell_top = grid_top + static_cast<int>((rows - 1 - r) * cell_h);
    p.Label(x, cell_top, y_label_w - 8, static_cast<int>(cell_h),
            panel.y_labels[static_cast<std::size_t>(r)], {1, 1, 1});
    for (int c = 0; c < cols; ++c) {
      const HeatMapCell& cell = panel.cells[static_cast<std::size_t>(r * cols + c)];
      const int cx = grid_x + static_cast<int>(c * cell_w);
      p.Label(cx + kCellGap_px, cell_top + kCellGap_px, static_cast<int>(cell_w) - 2 * kCellGap_px,
              static_cast<int>(cell_h) - 2 * kCellGap_px, cell.text, cell.rgb);
    }
  }
  for (int c = 0; c < cols; ++c)
    p.Label(grid_x + static_cast<int>(c * cell_w), grid_top + grid_h + 2, static_cast<int>(cell_w),
            line, panel.x_labels[static_cast<std::size_t>(c)], {1, 1, 1});
  p.Label(grid_x, grid_top + grid_h + line + 2, grid_w, line, map.x_title, {1, 1, 1});
}

}  // namespace

RgbImage RenderHeatMap(const HeatMap& map, HeatMapSize size) {
  for (const auto& panel : map.panels)
    if (panel.cells.size() != panel.x_labels.size() * panel.y_labels.size())
      throw RenderError("heat map: panel \"" + panel.title + "\" has " +
                        std::to_string(panel.cells.size()) + " cells for " +
                        std::to_string(panel.x_labels.size()) + " x " +
                        std::to_string(panel.y_labels.size()) + " labels");
  Raster raster(size.width_px, size.height_px, {1, 1, 1});
  // 18 and 26 px at 720 px tall, as mjr_label's 150 % fonts.
  const int text_px =
      std::clamp(static_cast<int>(std::lround(18.0 * size.height_px / 720.0)), 9, 36);
  const Font normal(text_px), big(text_px * 3 / 2);
  const Painter p(&raster, &normal, &big);

  const int line = p.LineHeight() + 8;
  const int title_h = p.LineHeight(true) + 16;
  p.Label(0, kMargin_px / 2, p.width(), title_h, map.title, {1, 1, 1}, true);
  std::vector<std::string> notes;
  for (const auto& note : map.notes)
    for (auto& l : Wrap(p, note, p.width() - 2 * kMargin_px)) notes.push_back(std::move(l));
  const int bottom_h = line * (1 + static_cast<int>(notes.size())) + kMargin_px;
  const int panels_top = kMargin_px / 2 + title_h + 8;
  const int panels_h = p.height() - panels_top - bottom_h;
  const int n = static_cast<int>(map.panels.size());
  if (n > 0) {
    const int panel_w = (p.width() - 2 * kMargin_px - (n - 1) * kPanelGap_px) / n;
    for (int i = 0; i < n; ++i)
      DrawPanel(p, map, map.panels[static_cast<std::size_t>(i)],
                kMargin_px + i * (panel_w + kPanelGap_px), panels_top, panel_w, panels_h);
  }
  int x = kMargin_px, top = p.height() - bottom_h + 4;
  for (const auto& [rgb, text] : map.legend) {
    p.Fill(x, top + (line - kSwatch_px) / 2, kSwatch_px, kSwatch_px, rgb);
    x += kSwatch_px + 6;
    p.Text(x, top + 2, text);
    x += p.TextWidth(text) + 30;
  }
  for (const auto& note : notes) {
    top += line;
    p.Text(kMargin_px, top + 2, note);
  }
  return std::move(raster.image());
}

void WriteHeatMapPng(const HeatMap& map, const std::string& path, HeatMapSize size) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) throw RenderError(parent.string() + ": cannot create folder: " + ec.message());
  WritePng(path, RenderHeatMap(map, size));
}

}  // namespace ahcsim
