// report.html opened in a real browser: Debian's chromium, headless, renders the report of
// `bpmcal doe analyze` (run through the executable, in a folder whose name has < & > in it) and
// of `bpmcal calibrate` (on the shipped curve cut short, its file named with < & >) to a PNG
// screenshot, which must be a PNG of the window's size and not a blank page: the tables'
// text and the inlined plots leave many dark and coloured pixels. The screenshot is decoded with
// cairo (scripts/setup installs libcairo2-dev). Needs chromium (scripts/setup installs it):
// without it the test fails, as a missing browser is a broken set-up.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#ifdef BPMCAL_TEST_HAVE_CAIRO
#include <cairo.h>
#endif

#include "../support/cli_runner.h"
#include "../support/file_text.h"
#include "../support/short_curve.h"

namespace bpm::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 1200, kHeight = 2000;

bool HaveChromium() { return std::system("command -v chromium > /dev/null 2>&1") == 0; }

std::string Quoted(const fs::path& p) {
  std::string q = "'";
  for (char c : p.string()) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A file:// address: every byte outside the unreserved set percent-encoded.
std::string FileUrl(const fs::path& p) {
  static const char* hex = "0123456789ABCDEF";
  std::string url = "file://";
  for (unsigned char c : fs::absolute(p).string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      url += static_cast<char>(c);
    } else {
      url += '%';
      url += hex[c >> 4];
      url += hex[c & 15];
    }
  }
  return url;
}

// chromium --headless renders the page into png; returns its exit code, the log in *log.
int Screenshot(const fs::path& html, const fs::path& png, std::string* log) {
  const fs::path profile = png.parent_path() / "chromium-profile",
                 out = png.parent_path() / "chromium.log";
  const std::string cmd =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu "
      "--no-first-run --user-data-dir=" +
      Quoted(profile) + " --screenshot=" + Quoted(png) +
      " --window-size=" + std::to_string(kWidth) + "," + std::to_string(kHeight) + " " +
      Quoted(FileUrl(html)) + " > " + Quoted(out) + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(out);
  log->assign(std::istreambuf_iterator<char>(in), {});
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Pixels {
  int width = 0, height = 0;
  long long dark = 0;      // every channel below 100: text, axes, lines
  long long coloured = 0;  // channels apart by more than 60: the plots' colours, verdicts
};

// Decodes the PNG and counts its non-white pixels.
Pixels Count(const fs::path& png) {
  Pixels p;
#ifdef BPMCAL_TEST_HAVE_CAIRO
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    p.width = cairo_image_surface_get_width(s);
    p.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    for (int y = 0; y < p.height; ++y) {
      for (int x = 0; x < p.width; ++x) {
        std::uint32_t v;
        std::memcpy(&v, data + static_cast<std::ptrdiff_t>(y) * stride + 4 * x, 4);
        const int r = v >> 16 & 255, g = v >> 8 & 255, b = v & 255;
        if (r < 100 && g < 100 && b < 100) ++p.dark;
        if (std::max({r, g, b}) - std::min({r, g, b}) > 60) ++p.coloured;
      }
    }
  }
  cairo_surface_destroy(s);
#else
  (void)png;
  ADD_FAILURE() << "this test was built without cairo, which decodes the screenshot: install "
                   "libcairo2-dev (scripts/setup) and configure again";
#endif
  return p;
}

// Renders html and checks the screenshot: a PNG of the window's size that shows a page.
void ExpectRendered(const fs::path& html, const std::string& label) {
  ASSERT_TRUE(fs::is_regular_file(html)) << html;
  const fs::path png = html.parent_path() / "screenshot.png";
  fs::remove(png);
  std::string log;
  ASSERT_EQ(Screenshot(html, png, &log), 0) << label << "\n" << log;
  ASSERT_TRUE(fs::is_regular_file(png)) << label << "\n" << log;
  std::ifstream in(png, std::ios::binary);
  std::string head(8, '\0');
  in.read(head.data(), 8);
  EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8)) << label;
  const Pixels p = Count(png);
  EXPECT_EQ(p.width, kWidth) << label;
  EXPECT_EQ(p.height, kHeight) << label;
  const long long all = static_cast<long long>(kWidth) * kHeight;
  // A blank page has none of either; the reports' first screen has text, tables and plots.
  EXPECT_GT(p.dark, all / 200) << label << ": " << p.dark << " dark pixels of " << all;
  EXPECT_GT(p.coloured, all / 500) << label << ": " << p.coloured << " coloured pixels of " << all;
}

class ReportInBrowser : public ::testing::Test {
 protected:
  // dir_ has a plain name (the CLI runner's log goes there); the report folders have < & >.
  void SetUp() override {
    ASSERT_TRUE(HaveChromium()) << "chromium not found: run scripts/setup (it installs chromium)";
    dir_ = FreshDir("report_browser_",
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  fs::path dir_;
};

TEST_F(ReportInBrowser, DoeAnalysisReportRendersToANonBlankPage) {
  const std::string data = std::string(BPMCAL_SOURCE_DIR) + "/experiments_data/";
  std::string out;
  ASSERT_EQ(RunBpmcal("doe analyze " + data + "table4_box_behnken.csv --responses Y1,Y2 --coding " +
                          data + "table3_factor_coding.csv --goals Y1:min,Y2:max --out " +
                          Quoted(dir_ / "out <&>"),
                      dir_, &out),
            0)
      << out;
  ExpectRendered(dir_ / "out <&>" / "report.html", "doe analyze");
}

// The shipped curve cut at 0.7 mm (past its first fracture), so that the calibration takes
// seconds, saved under a name with < & > in it.
fs::path ShortCurve(const fs::path& dir) {
  return bpm::testing::WriteShortShippedCurve(dir / "short <&> taxt.txt");
}

using bpm::testing::ReadAll;

TEST_F(ReportInBrowser, CalibrationReportRendersToANonBlankPage) {
  const fs::path curve = ShortCurve(dir_), out_dir = dir_ / "cal <&>";
  std::string out;
  // Exit 0 (something determined) or 1 (nothing determined: the outputs are kept); either way
  // the run folder has its report.
  const int code = RunBpmcal("calibrate --data " + Quoted(curve) + " --block " + BPMCAL_SOURCE_DIR +
                                 "/experiments_data/block_seed1.h5 "
                                 "--no-profiles --max-iterations 3 --out " +
                                 Quoted(out_dir),
                             dir_, &out);
  ASSERT_TRUE(code == 0 || code == 1) << out;
  const std::string html = ReadAll(out_dir / "report.html");
  // calibrate passes its command line: recorded, shell-quoted, escaped.
  EXPECT_NE(html.find("bpmcal calibrate --data &apos;" + dir_.string() +
                      "/short &lt;&amp;&gt; taxt.txt&apos;"),
            std::string::npos)
      << html.substr(0, 2000);
  ExpectRendered(out_dir / "report.html", "calibrate");
}

}  // namespace
}  // namespace bpm::testing
