// The sample exports shipped in tests/data/instrument/ (see its README.md): every good file is
// read with the expected layout, every bad file fails naming the file, the line and the problem,
// and the synthetic TA.XT curve is exactly what its generator below writes.
//
// Regenerate the synthetic file after a deliberate change of the generator or the writer:
//   BPMCAL_REGENERATE=1 build/tests/test_calibration_instrument_samples
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "calibration/instrument/curve_ops.h"
#include "calibration/instrument/instrument_reader.h"
#include "calibration/instrument/instrument_writer.h"
#include "util/error.h"
#include "../support/file_text.h"

namespace bpm {
namespace {

namespace fs = std::filesystem;

fs::path Sample(const std::string& name) {
  return fs::path(BPMCAL_SOURCE_DIR) / "tests" / "data" / "instrument" / name;
}

using bpm::testing::ReadAll;

// Synthetic uniaxial compression of a block at 5 mm/min (shape only, not a measurement):
// no contact for the first 0.05 mm, a Hertz-like rise F = 20 N (x / 0.55 mm)^1.5 to a fracture
// at x = 0.55 mm, a drop to 6 N within 0.05 mm, then fragments compacting at 15 N/mm; a small
// ripple of 0.03 N stands in for noise. Sampled every 0.1 s for 12 s.
ForceCurve SyntheticBlockCurve() {
  ForceCurve c{"Synthetic block 16x10x8 mm", {}, {}, {}, ""};
  const double speed_mm_s = 5.0 / 60.0;
  for (int i = 0; i <= 120; ++i) {
    const double t = 0.1 * i, d = speed_mm_s * t, x = std::max(0.0, d - 0.05);
    double f = 0.0;
    if (x <= 0.55)
      f = 20.0 * std::pow(x / 0.55, 1.5);
    else if (x <= 0.60)
      f = 20.0 - (20.0 - 6.0) * (x - 0.55) / 0.05;
    else
      f = 6.0 + 15.0 * (x - 0.60);
    if (f > 0.0) f += 0.03 * std::sin(40.0 * t);
    c.time_s.push_back(t);
    c.displacement_m.push_back(d * 1e-3);
    c.force_N.push_back(f);
  }
  return c;
}

const char* kSynthetic = "synthetic_block_compression_taxt.txt";

TEST(InstrumentSamples, SyntheticFileIsWhatItsGeneratorWrites) {
  const std::string text = FormatTaxtExport({SyntheticBlockCurve()});
  if (std::getenv("BPMCAL_REGENERATE")) std::ofstream(Sample(kSynthetic), std::ios::binary) << text;
  EXPECT_EQ(ReadAll(Sample(kSynthetic)), text)
      << "regenerate with BPMCAL_REGENERATE=1 if the change is deliberate";
}

TEST(InstrumentSamples, SyntheticCurveReadsBackWithItsFracture) {
  const ImportResult r = ReadInstrumentFile(Sample(kSynthetic));
  ASSERT_EQ(r.curves.size(), 1u);
  const ForceCurve& c = r.curves[0];
  EXPECT_EQ(c.time_s.size(), 121u);
  const auto brk = FindBreakPeak(c);
  ASSERT_TRUE(brk.has_value());
  EXPECT_NEAR(brk->force_N, 20.0, 0.1);
  EXPECT_NEAR(brk->displacement_m, 0.6e-3, 0.01e-3);
  const ForceCurve trig = ApplyTrigger(c);  // 5 g: contact starts at d = 0.05 mm, t = 0.6 s
  EXPECT_DOUBLE_EQ(trig.time_s.front(), 0.0);
  EXPECT_NEAR(c.time_s.back() - trig.time_s.back(), 0.6, 0.11);
}

struct Good {
  const char* file;
  const char* format;
  std::size_t tests;
  int rows_first;
  const char* name_first;
};

TEST(InstrumentSamples, GoodFilesReadAsExpected) {
  const Good goods[] = {
      {"taxt_single_block_tab.txt", "taxt", 1, 31, "Block 1"},
      {"taxt_three_blocks_semicolon_comma_bom_crlf.txt", "taxt", 3, 12, "Block A"},
      {"bluehill2_compression.csv", "bluehill-2/3", 1, 21, "Block 3"},
      {"bluehill_universal_quoted.csv", "bluehill-universal", 1, 11, "Block 4"},  // Sample ID
      {"taxt_windows1252_metadata.txt", "taxt", 1, 2, "taxt_windows1252_metadata"},
      {kSynthetic, "taxt", 1, 121, "Synthetic block 16x10x8 mm"},
  };
  for (const Good& g : goods) {
    SCOPED_TRACE(g.file);
    const ImportResult r = ReadInstrumentFile(Sample(g.file));
    EXPECT_EQ(r.summary.format, g.format);
    ASSERT_EQ(r.curves.size(), g.tests);
    EXPECT_EQ(r.summary.tests[0].rows, g.rows_first);
    EXPECT_EQ(r.curves[0].name, g.name_first);
    for (const ForceCurve& c : r.curves) EXPECT_GT(FindPeak(c).force_N, 0.0) << c.name;
  }
}

TEST(InstrumentSamples, ThreeBlocksFileHasItsOwnColumnOrderPerTest) {
  const ImportResult r =
      ReadInstrumentFile(Sample("taxt_three_blocks_semicolon_comma_bom_crlf.txt"));
  EXPECT_TRUE(r.summary.had_bom);
  EXPECT_TRUE(r.summary.crlf);
  EXPECT_TRUE(r.summary.decimal_comma);
  EXPECT_EQ(r.summary.tests[1].rows, 9);
  EXPECT_EQ(r.summary.tests[2].rows, 6);
  EXPECT_EQ(r.curves[2].name, "Block C");
  EXPECT_NEAR(r.curves[2].time_s[5], 2.5, 1e-12);  // Block C is Time;Force;Distance
  EXPECT_NEAR(r.curves[2].force_N[5], 9.0 * std::pow(2.5 / 12.0, 1.5), 1e-4);
}

TEST(InstrumentSamples, Windows1252HeaderLinesAreDecodedWithOneWarning) {
  const fs::path path = Sample("taxt_windows1252_metadata.txt");
  const ImportResult r = ReadInstrumentFile(path);
  ASSERT_EQ(r.summary.header_lines.size(), 3u);
  EXPECT_EQ(r.summary.header_lines[1], "Temperature: 25 \u00B0C");
  EXPECT_EQ(r.summary.header_lines[2], "Probe: P/75 \u2013 75 mm platen, \u00B5m-flat");
  EXPECT_EQ(r.summary.windows1252_lines, (std::vector<int>{2, 3}));
  ASSERT_EQ(r.summary.warnings.size(), 1u);
  const std::string& w = r.summary.warnings[0];
  EXPECT_EQ(w.rfind(path.string() + ":2: invalid UTF-8 (byte 0xB0", 0), 0u) << w;
  EXPECT_NE(w.find("lines 2 and 3 were decoded as Windows-1252"), std::string::npos) << w;
}

TEST(InstrumentSamples, FileWithoutUnitsNeedsAndTakesTheOptions) {
  EXPECT_THROW(ReadInstrumentFile(Sample("taxt_no_units.txt")), Error);
  ReaderOptions o;
  o.force_unit = "g";
  o.distance_unit = "mm";
  o.time_unit = "s";
  const ImportResult r = ReadInstrumentFile(Sample("taxt_no_units.txt"), o);
  EXPECT_NEAR(r.curves[0].force_N[3], 410 * kGramForceN, 1e-12);
}

struct Bad {
  const char* file;
  int line;
  const char* keyword;
};

TEST(InstrumentSamples, BadFilesFailWithFileLineAndReason) {
  const Bad bads[] = {
      {"bad_empty.txt", 1, "empty"},
      {"bad_no_header.txt", 2, "no column header"},
      {"bad_unknown_unit.txt", 1, "unknown force unit 'mN'"},
      {"bad_text_in_number.txt", 4, "'n.a.' is not a number"},
      {"bad_nan.txt", 3, "NaN"},
      {"bad_time_backwards.txt", 4, "time goes backwards"},
      {"bad_duplicate_time.txt", 4, "duplicated time"},
      {"bad_single_point.txt", 2, "single data row"},
      {"bad_truncated_last_line.txt", 4, "truncated"},
      {"bad_binary_nul.bin", 3, "NUL byte"},
      {"bad_invalid_utf8_data_row.txt", 5, "invalid UTF-8"},
      {"bad_missing_unit.txt", 1, "--force-unit"},
  };
  for (const Bad& b : bads) {
    SCOPED_TRACE(b.file);
    const fs::path path = Sample(b.file);
    ASSERT_TRUE(fs::exists(path));
    try {
      ReadInstrumentFile(path);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_EQ(e.category(), ErrorCategory::kInput);
      EXPECT_NE(msg.find(path.string() + ":" + std::to_string(b.line) + ":"), std::string::npos)
          << msg;
      EXPECT_NE(msg.find(b.keyword), std::string::npos) << msg;
    }
  }
}

}  // namespace
}  // namespace bpm
