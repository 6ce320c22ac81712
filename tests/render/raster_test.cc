// The CPU rasteriser of the report PNGs (render/raster.h, font.h, report_chart.h): a line's
// pixels against its geometry, joins blended once, clipping, a label's ink box, PNG readback,
// and a chart's series where its axes put it.
#include "render/raster.h"

#include <gtest/gtest.h>
#include <lodepng.h>

#include <cmath>

#include "render/font.h"
#include "render/png_writer.h"
#include "render/report_chart.h"

namespace ahcsim {
namespace {

constexpr Rgb kWhite{1, 1, 1};
constexpr Rgb kRed{1, 0, 0};

std::array<int, 3> Pixel(const RgbImage& image, int x, int y) {
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * image.width_px + x);
  return {image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]};
}

// How much of red's ink pixel (x, y) holds on white: 0 white .. 1 red (from the green channel).
double RedInk(const RgbImage& image, int x, int y) {
  return 1.0 - Pixel(image, x, y)[1] / 255.0;
}

// The box of non-white pixels; width 0 if none.
PixelRect InkedBox(const RgbImage& image) {
  int x0 = image.width_px, y0 = image.height_px, x1 = -1, y1 = -1;
  for (int y = 0; y < image.height_px; ++y)
    for (int x = 0; x < image.width_px; ++x)
      if (Pixel(image, x, y) != std::array<int, 3>{255, 255, 255})
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  if (x1 < 0) return {0, 0, 0, 0};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

TEST(Raster, HorizontalLineCoversItsRowsWithAOnePixelRamp) {
  Raster r(64, 40, kWhite);
  // 2 px wide on y = 20.5: pixel centres 20.5 (distance 0), 19.5 and 21.5 (distance 1, on the
  // edge: half covered), 18.5 and 22.5 (outside).
  r.Line(10, 20.5f, 50, 20.5f, kRed, 2.0f);
  EXPECT_EQ(Pixel(r.image(), 30, 20), (std::array<int, 3>{255, 0, 0}));
  EXPECT_NEAR(RedInk(r.image(), 30, 19), 0.5, 0.01);
  EXPECT_NEAR(RedInk(r.image(), 30, 21), 0.5, 0.01);
  EXPECT_EQ(RedInk(r.image(), 30, 18), 0.0);
  EXPECT_EQ(RedInk(r.image(), 30, 22), 0.0);
  EXPECT_EQ(RedInk(r.image(), 53, 20), 0.0);  // 3 px beyond the round cap's centre
  EXPECT_EQ(InkedBox(r.image()).y, 19);
  EXPECT_EQ(InkedBox(r.image()).height, 3);
}

TEST(Raster, DiagonalLineInkPerColumnIsItsWidthOverTheCosine) {
  Raster r(64, 64, kWhite);
  r.Line(4, 4, 60, 60, kRed, 2.0f);
  // A 45° line 2 px wide crosses a column over 2·√2 px; anti-aliasing keeps the ink sum, to
  // about a tenth of a pixel (the one-pixel ramp is linear in distance, not exact area).
  for (const int x : {20, 31, 45}) {
    double ink = 0;
    for (int y = 0; y < 64; ++y) ink += RedInk(r.image(), x, y);
    EXPECT_NEAR(ink, 2.0 * std::sqrt(2.0), 0.15) << "column " << x;
  }
}

TEST(Raster, APolylineBlendsEachPixelOnceWhereItsSegmentsOverlap) {
  Raster once(64, 40, kWhite), back_and_forth(64, 40, kWhite);
  once.Line(10, 20.3f, 50, 20.3f, kRed, 1.5f);
  back_and_forth.Polyline({10, 50, 10, 50}, {20.3f, 20.3f, 20.3f, 20.3f}, kRed, 1.5f);
  EXPECT_EQ(once.image().rgb, back_and_forth.image().rgb);
}

TEST(Raster, ClipKeepsDrawingInsideAndFillRectBlendsByAlpha) {
  Raster r(40, 40, kWhite);
  r.SetClip({0, 0, 20, 40});
  r.Line(0, 10.5f, 40, 10.5f, kRed, 1.0f);
  r.ResetClip();
  EXPECT_GT(RedInk(r.image(), 10, 10), 0.99);
  EXPECT_EQ(RedInk(r.image(), 25, 10), 0.0);
  r.FillRect({0, 30, 40, 5}, {0, 0, 0}, 0.5f);
  EXPECT_NEAR(Pixel(r.image(), 5, 32)[0], 127.5, 1.0);
}

TEST(Font, LabelInksInsideItsLineAtTheMeasuredWidth) {
  const Font font(14);
  EXPECT_GT(font.LineHeight(), 14);  // ascender + descender
  EXPECT_LT(font.LineHeight(), 20);
  EXPECT_EQ(font.TextWidth("time [s]"), font.TextWidth("time ") + font.TextWidth("[s]"));
  EXPECT_GT(Font(28).TextWidth("time [s]"), 1.8 * font.TextWidth("time [s]"));
  Raster r(200, 40, kWhite);
  const std::string text = "heave [m] -0.5";
  font.Draw(&r, 10, 8, text, {0, 0, 0});
  const PixelRect ink = InkedBox(r.image()), predicted = font.InkBox(10, 8, text);
  EXPECT_EQ(ink.x, predicted.x);
  EXPECT_EQ(ink.y, predicted.y);
  EXPECT_EQ(ink.width, predicted.width);
  EXPECT_EQ(ink.height, predicted.height);
  EXPECT_GE(ink.y, 8);  // within its line: [top, top + LineHeight)
  EXPECT_LE(ink.y + ink.height, 8 + font.LineHeight());
  EXPECT_GE(ink.x, 10);
  EXPECT_LE(ink.x + ink.width, 10 + font.TextWidth(text) + 1);
}

TEST(Font, MissingFontFileIsARenderErrorNamingIt) {
  try {
    const Font font(12, "/nonexistent/font.ttf");
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/font.ttf"), std::string::npos);
  }
}

TEST(Raster, PngReadsBackTheSamePixelsWithEitherRowFilter) {
  Raster r(37, 23, {0.2f, 0.4f, 0.6f});
  r.Line(0, 0, 37, 23, kRed, 3.0f);
  Font(12).Draw(&r, 2, 2, "Ab1", kWhite);
  for (const PngRowFilter filter : {PngRowFilter::kNone, PngRowFilter::kAdaptive}) {
    const std::vector<std::uint8_t> png = EncodePng(r.image(), filter);
    EXPECT_EQ(png, EncodePng(r.image(), filter));  // deterministic
    std::vector<unsigned char> rgb;
    unsigned w = 0, h = 0;
    ASSERT_EQ(lodepng::decode(rgb, w, h, png, LCT_RGB, 8), 0u);
    EXPECT_EQ(w, 37u);
    EXPECT_EQ(h, 23u);
    EXPECT_EQ(rgb, r.image().rgb);
  }
}

TEST(ReportChart, SeriesLandsWhereTheAxesPutItAndTheTitleAboveThePane) {
  LineChart chart;
  chart.title = "level [m]";
  chart.x_label = "time [s]";
  chart.x_lo = 0, chart.x_hi = 10, chart.y_lo = 0, chart.y_hi = 10;
  chart.x_ticks = chart.y_ticks = 5;
  const Rgb blue{0.16f, 0.5f, 1.0f};
  chart.series = {{"level", blue, {0, 10}, {7.5f, 7.5f}}};
  const ChartFonts fonts = ChartFonts::ForHeight(300);
  Raster r(500, 300, kWhite);
  DrawReportChart(&r, chart, ChartStyle::Report(), {0, 0, 500, 300}, fonts);
  const PixelRect pane = ChartPane(chart, fonts, {0, 0, 500, 300});
  ASSERT_GT(pane.width, 300);
  ASSERT_GT(pane.height, 150);
  // y = 7.5 of 0..10 is a quarter of the pane's height below its top.
  const int x = pane.x + pane.width / 4;  // left of the legend
  const double expected_row = pane.y + 0.25 * pane.height - 0.5;
  int best_row = -1;
  for (int y = pane.y; y < pane.y + pane.height; ++y)
    if (Pixel(r.image(), x, y) == std::array<int, 3>{41, 128, 255}) best_row = y;
  ASSERT_GE(best_row, 0);
  EXPECT_NEAR(best_row, expected_row, 1.0);
  // The title is inked above the pane, and dark pixels are there.
  const PixelRect title = fonts.title.InkBox(0, fonts.text.LineHeight() / 2, chart.title);
  EXPECT_LT(title.y + title.height, pane.y);
  int dark = 0;
  for (int y = 0; y < pane.y; ++y)
    for (int px = 0; px < r.width_px(); ++px) dark += Pixel(r.image(), px, y)[0] < 80;
  EXPECT_GT(dark, 20);
}

}  // namespace
}  // namespace ahcsim
