// PNG and PDF beside an SVG plot (util/plot_export.h): rendered from the same SVG, a PNG of the
// SVG's pixel size and a PDF page. Skipped when bpmcal was built without librsvg and cairo.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "util/error.h"
#include "util/plot_export.h"
#include "util/svg_plot.h"

namespace bpm::plot {
namespace {

namespace fs = std::filesystem;

std::string ReadBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Big-endian 32-bit number at offset (PNG's IHDR width and height).
std::uint32_t Be32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(b[at + k]);
  return v;
}

fs::path FreshDir(const std::string& name) {
  const fs::path d = fs::path(BPMCAL_TEST_TMP) / ("plot_export_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Figure Sample() {
  Figure f("Mass flow onto the ground", "Time (s)", "Mass flow (g/s)");
  f.SetSize(640, 360).AddLine("simulation", {0.0, 1.0, 2.0}, {0.0, 3.0, 2.5});
  return f;
}

TEST(PlotExport, PngHasThePngSignatureAndTheSvgsPixelSize) {
  if (!ImageExportAvailable()) GTEST_SKIP() << "built without librsvg/cairo";
  const fs::path png = FreshDir("png") / "mass_flow.png";
  RenderSvgFile(Sample().ToSvg(), png, ImageFormat::kPng);
  const std::string b = ReadBytes(png);
  ASSERT_GE(b.size(), 24u);
  EXPECT_EQ(b.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(b.substr(12, 4), "IHDR");
  EXPECT_EQ(Be32(b, 16), 640u);
  EXPECT_EQ(Be32(b, 20), 360u);
}

TEST(PlotExport, SavePlotFilesWritesSvgPngAndPdfBesideEachOther) {
  if (!ImageExportAvailable()) GTEST_SKIP() << "built without librsvg/cairo";
  const fs::path dir = FreshDir("beside");
  SavePlotFiles(MultiPanel({Sample(), Sample()}).ToSvg(), dir / "fit.svg");
  EXPECT_EQ(ReadBytes(dir / "fit.svg").rfind("<?xml", 0), 0u);
  const std::string png = ReadBytes(dir / "fit.png"), pdf = ReadBytes(dir / "fit.pdf");
  ASSERT_GE(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(Be32(png, 16), 640u);
  EXPECT_EQ(Be32(png, 20), 720u);  // two panels of 360 px
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 480 540 ]"), std::string::npos);  // 640 x 720 px in pt
}

// Run folders are compared byte for byte (a resumed run against an uninterrupted one).
TEST(PlotExport, APdfRenderedTwiceIsTheSameBytes) {
  if (!ImageExportAvailable()) GTEST_SKIP() << "built without librsvg/cairo";
  const fs::path dir = FreshDir("twice");
  RenderSvgFile(Sample().ToSvg(), dir / "a.pdf", ImageFormat::kPdf);
  RenderSvgFile(Sample().ToSvg(), dir / "b.pdf", ImageFormat::kPdf);
  const std::string a = ReadBytes(dir / "a.pdf");
  EXPECT_EQ(a.find("/CreationDate"), std::string::npos);
  EXPECT_TRUE(a == ReadBytes(dir / "b.pdf"));
}

TEST(PlotExport, ANonSvgIsAnIoErrorAndLeavesNoFile) {
  if (!ImageExportAvailable()) GTEST_SKIP() << "built without librsvg/cairo";
  const fs::path png = FreshDir("bad") / "x.png";
  EXPECT_THROW(RenderSvgFile("not an svg", png, ImageFormat::kPng), Error);
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
}  // namespace bpm::plot
