// Tests of the instrument export reader (TA.XT plus / Exponent, Instron Bluehill 2/3 and
// Universal): every supported variant is built here, written to BPMCAL_TEST_TMP and read back;
// every bad file must fail with kInput naming the file, the line and what went wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "calibration/instrument/instrument_reader.h"
#include "calibration/instrument/instrument_units.h"
#include "util/error.h"

namespace bpm {
namespace {

namespace fs = std::filesystem;

fs::path TmpDir() {
  fs::path dir = fs::path(BPMCAL_TEST_TMP) / "instrument_reader";
  fs::create_directories(dir);
  return dir;
}

fs::path WriteFile(const std::string& name, const std::string& bytes) {
  fs::path path = TmpDir() / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

ImportResult Read(const std::string& name, const std::string& bytes,
                  const ReaderOptions& options = {}) {
  return ReadInstrumentFile(WriteFile(name, bytes), options);
}

// The read must fail with kInput, and the message must name the file, the line and `keyword`.
void ExpectInputError(const std::string& name, const std::string& bytes, int line,
                      const std::string& keyword, const ReaderOptions& options = {}) {
  const fs::path path = WriteFile(name, bytes);
  try {
    ReadInstrumentFile(path, options);
    FAIL() << name << ": expected bpm::Error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.category(), ErrorCategory::kInput) << msg;
    EXPECT_NE(msg.find(path.string() + ":" + std::to_string(line) + ":"), std::string::npos)
        << "want line " << line << " in: " << msg;
    EXPECT_NE(msg.find(keyword), std::string::npos) << "want '" << keyword << "' in: " << msg;
  }
}

bool HasNote(const ImportSummary& s, const std::string& text) {
  for (const auto& n : s.notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

constexpr double kTol = 1e-12;

const std::string kTaxtHeader =
    "Exponent export\n"
    "Project:\tfertilizer blocks\n"
    "Test speed:\t5 mm/min\n"
    "\n";

// ---- TA.XT plus: good files ----------------------------------------------------------------

TEST(TaxtReader, SingleTabTestInGramsIsConvertedToSi) {
  const auto r = Read("taxt_single.txt", kTaxtHeader +
                                             "Force (g)\tDistance (mm)\tTime (sec)\n"
                                             "0\t0\t0\n"
                                             "100\t0.5\t0.01\n"
                                             "250.5\t1.25\t0.02\n");
  ASSERT_EQ(r.curves.size(), 1u);
  const ForceCurve& c = r.curves[0];
  EXPECT_EQ(c.name, "taxt_single");
  ASSERT_EQ(c.time_s.size(), 3u);
  EXPECT_NEAR(c.force_N[1], 100 * 9.80665e-3, kTol);
  EXPECT_NEAR(c.force_N[2], 250.5 * 9.80665e-3, kTol);
  EXPECT_NEAR(c.displacement_m[2], 1.25e-3, kTol);
  EXPECT_NEAR(c.time_s[2], 0.02, kTol);
  EXPECT_EQ(r.summary.format, "taxt");
  EXPECT_EQ(r.summary.delimiter, "tab");
  EXPECT_EQ(r.summary.header_line, 5);
  EXPECT_EQ(r.summary.tests[0].force_unit, "g");
  EXPECT_EQ(r.summary.tests[0].rows, 3);
  EXPECT_EQ(r.summary.tests[0].first_line, 6);
  EXPECT_EQ(r.summary.tests[0].last_line, 8);
  EXPECT_EQ(r.summary.header_lines.size(), 3u);
  EXPECT_FALSE(r.summary.sign_flipped);
  EXPECT_NE(c.source_file.find("taxt_single.txt"), std::string::npos);
}

TEST(TaxtReader, ColumnsInAnyOrderCommaSeparated) {
  const auto r =
      Read("taxt_order.csv", "Time (sec),Force (N),Distance (mm)\n0.0,1.5,0.1\n0.5,2.5,0.2\n");
  const ForceCurve& c = r.curves.at(0);
  EXPECT_EQ(r.summary.delimiter, "comma");
  EXPECT_NEAR(c.time_s[1], 0.5, kTol);
  EXPECT_NEAR(c.force_N[1], 2.5, kTol);
  EXPECT_NEAR(c.displacement_m[1], 0.2e-3, kTol);
}

TEST(TaxtReader, SemicolonWithDecimalComma) {
  const auto r =
      Read("taxt_semicolon.txt", "Force (kg);Time (sec);Distance (mm)\n0,5;0,0;0\n1,25;0,1;0,02\n");
  const ForceCurve& c = r.curves.at(0);
  EXPECT_EQ(r.summary.delimiter, "semicolon");
  EXPECT_TRUE(r.summary.decimal_comma);
  EXPECT_NEAR(c.force_N[1], 1.25 * 9.80665, 1e-12);
  EXPECT_NEAR(c.time_s[1], 0.1, kTol);
  EXPECT_NEAR(c.displacement_m[1], 0.02e-3, kTol);
}

TEST(TaxtReader, TabWithDecimalComma) {
  const auto r = Read("taxt_tab_comma.txt",
                      "Force (g)\tDistance (mm)\tTime (sec)\n"
                      "1,5\t0,25\t0,01\n2,5\t0,5\t0,02\n");
  EXPECT_TRUE(r.summary.decimal_comma);
  EXPECT_NEAR(r.curves[0].force_N[0], 1.5 * kGramForceN, kTol);
}

TEST(TaxtReader, SeveralTestsSideBySideUnderTheirNames) {
  const auto r =
      Read("taxt_multi.txt",
           kTaxtHeader +
               "Block 1\t\t\tBlock 2\t\t\n"
               "Force (g)\tDistance (mm)\tTime (sec)\tForce (N)\tDistance (mm)\tTime (sec)\n"
               "1\t0.1\t0.0\t0.5\t0.0\t0.0\n"
               "2\t0.2\t0.1\t0.7\t0.1\t0.2\n"
               "3\t0.3\t0.2\t\t\t\n");
  ASSERT_EQ(r.curves.size(), 2u);
  EXPECT_EQ(r.curves[0].name, "Block 1");
  EXPECT_EQ(r.curves[1].name, "Block 2");
  EXPECT_EQ(r.curves[0].time_s.size(), 3u);
  EXPECT_EQ(r.curves[1].time_s.size(), 2u);
  EXPECT_NEAR(r.curves[0].force_N[2], 3 * kGramForceN, kTol);
  EXPECT_NEAR(r.curves[1].force_N[1], 0.7, kTol);
  EXPECT_EQ(r.summary.tests[1].force_unit, "N");
}

TEST(TaxtReader, ShorterTestMayLeaveItsTrailingFieldsOut) {
  const auto r = Read("taxt_multi_short.txt",
                      "A\t\t\tB\t\t\n"
                      "Force (g)\tDistance (mm)\tTime (sec)\tForce (g)\tDistance (mm)\tTime (sec)\n"
                      "1\t0.1\t0.0\t5\t0.0\t0.0\n"
                      "2\t0.2\t0.1\t6\t0.1\t0.2\n"
                      "3\t0.3\t0.2\n");
  EXPECT_EQ(r.curves[0].time_s.size(), 3u);
  EXPECT_EQ(r.curves[1].time_s.size(), 2u);
}

TEST(TaxtReader, MultiTestWithoutNameRowGetsNumberedNames) {
  const auto r =
      Read("unnamed.txt", "Force (g)\tTime (sec)\tForce (g)\tTime (sec)\n1\t0\t2\t0\n3\t1\t4\t1\n");
  ASSERT_EQ(r.curves.size(), 2u);
  EXPECT_EQ(r.curves[0].name, "unnamed_1");
  EXPECT_EQ(r.curves[1].name, "unnamed_2");
  EXPECT_TRUE(r.curves[0].displacement_m.empty());
  EXPECT_TRUE(HasNote(r.summary, "no row of test names"));
}

TEST(TaxtReader, DuplicateTestNamesAreMadeUnique) {
  const auto r = Read("dup_names.txt",
                      "X\t\tX\t\nForce (g)\tTime (sec)\tForce (g)\tTime (sec)\n"
                      "1\t0\t2\t0\n3\t1\t4\t1\n");
  EXPECT_EQ(r.curves[0].name, "X");
  EXPECT_EQ(r.curves[1].name, "X #2");
  EXPECT_TRUE(HasNote(r.summary, "duplicate test name"));
}

TEST(TaxtReader, Utf8BomAndCrlfLineEnds) {
  const auto r = Read("bom_crlf.txt",
                      "\xEF\xBB\xBFHeader line\r\n\r\n"
                      "Force (g)\tDistance (mm)\tTime (sec)\r\n"
                      "1\t0\t0\r\n2\t0.1\t0.1\r\n");
  EXPECT_TRUE(r.summary.had_bom);
  EXPECT_TRUE(r.summary.crlf);
  EXPECT_EQ(r.summary.header_line, 3);
  EXPECT_EQ(r.curves[0].time_s.size(), 2u);
  EXPECT_NEAR(r.curves[0].time_s[1], 0.1, kTol);
}

TEST(TaxtReader, BareCarriageReturnLineEnds) {
  const auto r = Read("cr.txt", "Force (g)\tTime (sec)\r1\t0\r2\t0.1\r");
  EXPECT_EQ(r.curves[0].time_s.size(), 2u);
}

TEST(TaxtReader, ForceUnitsPoundOunceKilogramNewton) {
  struct Case {
    const char* unit;
    double factor;
  };
  for (const Case& c : {Case{"lb", 4.4482216152605}, Case{"oz", 0.27801385095378},
                        Case{"kg", 9.80665}, Case{"N", 1.0}, Case{"g", 9.80665e-3}}) {
    const auto r = Read(std::string("unit_") + c.unit + ".txt",
                        std::string("Force (") + c.unit + ")\tTime (sec)\n2\t0\n3\t1\n");
    EXPECT_NEAR(r.curves[0].force_N[1], 3 * c.factor, 1e-12) << c.unit;
  }
}

TEST(TaxtReader, UnitlessColumnsTakeTheGivenUnits) {
  ReaderOptions o;
  o.force_unit = "N";
  o.distance_unit = "m";
  o.time_unit = "ms";
  const auto r = Read("unitless.txt", "Force\tDistance\tTime\n1\t0.001\t0\n2\t0.002\t500\n", o);
  EXPECT_NEAR(r.curves[0].time_s[1], 0.5, kTol);
  EXPECT_NEAR(r.curves[0].displacement_m[1], 0.002, kTol);
  EXPECT_EQ(r.summary.tests[0].units_from, "options");
}

TEST(TaxtReader, TimeInMinutesFromOption) {
  ReaderOptions o;
  o.time_unit = "min";
  const auto r = Read("minutes.txt", "Force (g)\tTime\n1\t0\n2\t0.5\n", o);
  EXPECT_NEAR(r.curves[0].time_s[1], 30.0, kTol);
}

TEST(TaxtReader, OptionAgreeingWithTheFileIsAccepted) {
  ReaderOptions o;
  o.force_unit = "gf";
  const auto r = Read("agree.txt", "Force (g)\tTime (sec)\n1\t0\n2\t1\n", o);
  EXPECT_EQ(r.summary.tests[0].units_from, "file");
}

TEST(TaxtReader, UnknownColumnsAreIgnoredAndNoted) {
  const auto r = Read("extra_col.txt", "Force (g)\tStress (kPa)\tTime (sec)\n1\t9\t0\n2\t9\t1\n");
  EXPECT_EQ(r.curves[0].force_N.size(), 2u);
  EXPECT_TRUE(HasNote(r.summary, "'Stress (kPa)' is not read"));
}

TEST(TaxtReader, TextBelowTheTableIsNotedNotRead) {
  const auto r = Read("footer.txt", "Force (g)\tTime (sec)\n1\t0\n2\t1\n\nEnd of export\n");
  EXPECT_EQ(r.curves[0].force_N.size(), 2u);
  EXPECT_TRUE(HasNote(r.summary, "not read"));
}

TEST(TaxtReader, SignFlipOptionNegatesForceAndDistance) {
  ReaderOptions o;
  o.sign = ForceSign::kFlip;
  const auto r =
      Read("flip.txt", "Force (N)\tDistance (mm)\tTime (sec)\n-1\t-1\t0\n-2\t-2\t1\n", o);
  EXPECT_NEAR(r.curves[0].force_N[1], 2.0, kTol);
  EXPECT_NEAR(r.curves[0].displacement_m[1], 2e-3, kTol);
  EXPECT_TRUE(r.summary.sign_flipped);
}

TEST(TaxtReader, MostlyNegativeForceIsWarnedAbout) {
  const auto r = Read("negative.txt", "Force (N)\tTime (sec)\n-1\t0\n-2\t1\n");
  EXPECT_TRUE(HasNote(r.summary, "mostly negative"));
}

// ---- Instron Bluehill ----------------------------------------------------------------------

TEST(BluehillReader, Version2CompressionNegativeIsFlippedAndSaid) {
  const auto r = Read("bluehill2.csv",
                      "Specimen : Specimen label,Block 7\n"
                      "Sample : Rate,5 mm/min\n"
                      "\n"
                      "Time,Extension,Load\n"
                      "(sec),(mm),(N)\n"
                      "0.000,0.000,0.000\n"
                      "0.100,-0.0083,-1.25\n"
                      "0.200,-0.0167,-3.50\n");
  ASSERT_EQ(r.curves.size(), 1u);
  const ForceCurve& c = r.curves[0];
  EXPECT_EQ(r.summary.format, "bluehill-2/3");
  EXPECT_EQ(c.name, "Block 7");
  EXPECT_NEAR(c.force_N[2], 3.5, kTol);
  EXPECT_NEAR(c.displacement_m[2], 0.0167e-3, kTol);
  EXPECT_TRUE(r.summary.sign_flipped);
  EXPECT_TRUE(HasNote(r.summary, "tension positive"));
  EXPECT_EQ(r.summary.header_line, 4);
}

TEST(BluehillReader, CompressiveLoadColumnIsKeptPositive) {
  const auto r = Read("bluehill_compressive.csv",
                      "Time,Compressive extension,Compressive load\n(s),(mm),(kN)\n"
                      "0,0,0\n1,0.1,0.002\n");
  EXPECT_NEAR(r.curves[0].force_N[1], 2.0, 1e-12);
  EXPECT_FALSE(r.summary.sign_flipped);
}

TEST(BluehillReader, KeepOptionLeavesBluehillSignsAlone) {
  ReaderOptions o;
  o.sign = ForceSign::kKeep;
  const auto r =
      Read("bluehill_keep.csv", "Time,Extension,Load\n(sec),(mm),(N)\n0,0,0\n1,-1,-2\n", o);
  EXPECT_NEAR(r.curves[0].force_N[1], -2.0, kTol);
}

TEST(BluehillReader, UniversalInlineUnitsQuotedThousands) {
  const auto r = Read("universal.csv",
                      "\"Results Table 1\"\n"
                      "\"Raw Data\"\n"
                      "\"Time (s)\",\"Displacement (mm)\",\"Force (N)\"\n"
                      "\"0.000\",\"0.000\",\"0.5\"\n"
                      "\"0.500\",\"0.042\",\"1,234.5\"\n"
                      "\"1.000\",\"0.083\",\"12,345,678\"\n");
  EXPECT_EQ(r.summary.format, "bluehill-universal");
  EXPECT_NEAR(r.curves[0].force_N[1], 1234.5, kTol);
  EXPECT_NEAR(r.curves[0].force_N[2], 12345678.0, 1e-6);
  EXPECT_FALSE(r.summary.sign_flipped);
}

TEST(BluehillReader, UniversalTestIsNamedAfterItsSampleId) {
  for (const char* line :
       {"\"Sample ID\",\"B-17 dry\"", "Sample ID:,B-17 dry", "Sample ID: B-17 dry"}) {
    SCOPED_TRACE(line);
    const auto r =
        Read("universal_id.csv", std::string(line) +
                                     "\n\"Raw Data\"\n"
                                     "\"Time (s)\",\"Displacement (mm)\",\"Force (N)\"\n"
                                     "\"0.0\",\"0.0\",\"0.5\"\n\"0.5\",\"0.04\",\"1.5\"\n");
    EXPECT_EQ(r.summary.format, "bluehill-universal");
    EXPECT_EQ(r.curves[0].name, "B-17 dry");
    EXPECT_EQ(r.summary.tests[0].name, "B-17 dry");
  }
}

TEST(BluehillReader, SampleIdComesBeforeTheSpecimenLabel) {
  const auto r = Read("bluehill2_id.csv",
                      "Specimen : Specimen label,Block 7\n"
                      "Sample : Sample ID,Batch 12\n"
                      "\n"
                      "Time,Extension,Load\n(sec),(mm),(N)\n0,0,0\n1,-0.1,-2\n");
  EXPECT_EQ(r.curves[0].name, "Batch 12");
}

TEST(BluehillReader, WithoutASampleIdTheTestIsNamedAfterTheFile) {
  const auto r = Read("universal_no_id.csv",
                      "\"Operator\",\"A. N. Other\"\n\"Raw Data\"\n"
                      "\"Time (s)\",\"Displacement (mm)\",\"Force (N)\"\n"
                      "\"0.0\",\"0.0\",\"0.5\"\n\"0.5\",\"0.04\",\"1.5\"\n");
  EXPECT_EQ(r.curves[0].name, "universal_no_id");
}

TEST(BluehillReader, FormatOptionTaxtRejectsABluehillUnitsRow) {
  ReaderOptions o;
  o.format = InstrumentFormat::kTaxt;
  ExpectInputError("bluehill_as_taxt.csv", "Time,Extension,Load\n(sec),(mm),(N)\n0,0,0\n1,1,1\n", 2,
                   "Bluehill 2/3 units row", o);
}

// ---- Bad files: each names the file, the line and what was expected -------------------------

TEST(InstrumentReaderErrors, EmptyFile) { ExpectInputError("empty.txt", "", 1, "empty"); }

TEST(InstrumentReaderErrors, WhitespaceOnlyFileIsEmpty) {
  ExpectInputError("blank.txt", "\n  \r\n\t\n", 1, "empty");
}

TEST(InstrumentReaderErrors, DataWithoutHeader) {
  ExpectInputError("no_header.txt", "Some title\n1\t2\t3\n4\t5\t6\n", 2, "no column header");
}

TEST(InstrumentReaderErrors, NoHeaderAndNoData) {
  ExpectInputError("prose.txt", "just some text\nand more\n", 1, "no column header row");
}

TEST(InstrumentReaderErrors, UnknownForceUnit) {
  ExpectInputError("bad_unit.txt", "Hdr\nForce (mN)\tTime (sec)\n1\t0\n2\t1\n", 2,
                   "unknown force unit 'mN'");
}

TEST(InstrumentReaderErrors, UnknownTimeUnit) {
  ExpectInputError("bad_time_unit.txt", "Force (g)\tTime (fortnight)\n1\t0\n2\t1\n", 1,
                   "unknown time unit");
}

TEST(InstrumentReaderErrors, MissingUnitWithoutOption) {
  ExpectInputError("no_unit.txt", "Force\tTime (sec)\n1\t0\n2\t1\n", 1, "--force-unit");
}

TEST(InstrumentReaderErrors, OptionContradictsTheFile) {
  ReaderOptions o;
  o.force_unit = "N";
  ExpectInputError("conflict.txt", "Force (g)\tTime (sec)\n1\t0\n2\t1\n", 1,
                   "expected them to agree", o);
}

TEST(InstrumentReaderErrors, UnknownUnitOptionIsRejected) {
  ReaderOptions o;
  o.force_unit = "stone";
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("--force-unit"), std::string::npos);
  EXPECT_THROW(ParseInstrumentText("Force\tTime (sec)\n1\t0\n2\t1\n", "x.txt", o), Error);
}

TEST(InstrumentReaderErrors, TextInANumber) {
  ExpectInputError("text_number.txt",
                   "Force (g)\tDistance (mm)\tTime (sec)\n1\t0\t0\n"
                   "2\tabc\t0.1\n",
                   3, "column 2 'Distance (mm)': 'abc' is not a number");
}

TEST(InstrumentReaderErrors, NaNValue) {
  ExpectInputError("nan.txt", "Force (g)\tTime (sec)\n1\t0\nNaN\t0.1\n2\t0.2\n", 3, "NaN");
}

TEST(InstrumentReaderErrors, InfinityValue) {
  ExpectInputError("inf.txt", "Force (g)\tTime (sec)\n1\t0\n-inf\t0.1\n", 3, "infinity");
}

TEST(InstrumentReaderErrors, TimeGoingBackwards) {
  ExpectInputError("backwards.txt", "Force (g)\tTime (sec)\n1\t0\n2\t0.2\n3\t0.1\n", 4,
                   "time goes backwards");
}

TEST(InstrumentReaderErrors, DuplicatedTime) {
  ExpectInputError("dup_time.txt", "Force (g)\tTime (sec)\n1\t0\n2\t0.1\n3\t0.1\n", 4,
                   "duplicated time 0.1 (also on line 3)");
}

TEST(InstrumentReaderErrors, SinglePoint) {
  ExpectInputError("single.txt", "Hdr\nForce (g)\tTime (sec)\n1\t0\n", 3, "single data row");
}

TEST(InstrumentReaderErrors, HeaderWithoutData) {
  ExpectInputError("header_only.txt", "Force (g)\tTime (sec)\n", 2, "no data rows");
}

TEST(InstrumentReaderErrors, TruncatedLastLine) {
  ExpectInputError("truncated.txt",
                   "Force (g)\tDistance (mm)\tTime (sec)\n1\t0\t0\n2\t0.1\t0.1\n3\t0.2", 4,
                   "truncated");
}

TEST(InstrumentReaderErrors, EmptyCellInsideATest) {
  ExpectInputError("hole.txt", "Force (g)\tDistance (mm)\tTime (sec)\n1\t0\t0\n2\t\t0.1\n", 3,
                   "empty value");
}

TEST(InstrumentReaderErrors, TestResumingAfterItsEnd) {
  ExpectInputError("resume.txt",
                   "Force (g)\tTime (sec)\tForce (g)\tTime (sec)\n1\t0\t1\t0\n2\t1\t\t\n"
                   "3\t2\t5\t2\n",
                   4, "has values again");
}

TEST(InstrumentReaderErrors, ValueBeyondTheHeader) {
  ExpectInputError("extra_field.txt", "Force (g)\tTime (sec)\n1\t0\n2\t1\t99\n", 3,
                   "beyond the header");
}

TEST(InstrumentReaderErrors, DataAfterABlankLine) {
  ExpectInputError("gap.txt", "Force (g)\tTime (sec)\n1\t0\n2\t1\n\n3\t2\n", 5,
                   "data after the blank line");
}

TEST(InstrumentReaderErrors, MixedDecimalSeparators) {
  ExpectInputError("mixed_decimal.txt", "Force (g)\tTime (sec)\n1,5\t0\n2.5\t1\n", 3,
                   "mixed decimal separators");
}

TEST(InstrumentReaderErrors, TestWithoutTimeColumn) {
  ExpectInputError("no_time.txt",
                   "Force (g)\tTime (sec)\tForce (g)\tDistance (mm)\n1\t0\t1\t0\n2\t1\t2\t1\n", 1,
                   "no Time column");
}

TEST(InstrumentReaderErrors, BinaryFileWithNulBytes) {
  ExpectInputError("binary.bin", std::string("Force (g)\tTime (sec)\n1\t0\n\x01\x00\x02\x03", 28),
                   3, "NUL byte");
}

TEST(InstrumentReaderErrors, InvalidUtf8InADataRow) {
  ExpectInputError("latin1_data.txt",
                   "Header\nForce (g)\tTime (sec)\n1\t0\n2\xB0"
                   "\t1\n",
                   4, "invalid UTF-8 (byte 0xB0 at byte offset 33) in a data row");
}

TEST(InstrumentReaderEncoding, Windows1252LineAboveTheTableIsReadWithAWarning) {
  const auto r = Read("latin1.txt",
                      "Header\nTemperature \xB0"
                      "C\nForce (g)\tTime (sec)\n1\t0\n2\t1\n");
  EXPECT_EQ(r.summary.header_lines[1], "Temperature \u00B0C");
  EXPECT_EQ(r.summary.windows1252_lines, std::vector<int>{2});
  ASSERT_EQ(r.summary.warnings.size(), 1u);
  EXPECT_NE(r.summary.warnings[0].find("latin1.txt:2: invalid UTF-8 (byte 0xB0 at byte offset 19): "
                                       "the line was decoded as Windows-1252"),
            std::string::npos)
      << r.summary.warnings[0];
}

TEST(InstrumentReaderEncoding, Windows1252HeaderRowNamesItsColumnInUtf8) {
  const auto r = Read("latin1_header.txt",
                      "Force (g)\tTime (sec)\tTemperature (\xB0"
                      "C)\n1\t0\t20\n2\t1\t20\n");
  EXPECT_TRUE(HasNote(r.summary, "column 3 'Temperature (\u00B0C)' is not read"));
  EXPECT_EQ(r.summary.warnings.size(), 1u);
}

TEST(InstrumentReaderErrors, Utf16IsRejectedWithAHint) {
  ExpectInputError("utf16.txt",
                   std::string("\xFF\xFE"
                               "F\0o\0",
                               6),
                   1, "UTF-16");
}

TEST(InstrumentReaderErrors, MissingFile) {
  const fs::path path = TmpDir() / "does_not_exist.txt";
  try {
    ReadInstrumentFile(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kInput);
    EXPECT_NE(std::string(e.what()).find("does_not_exist.txt"), std::string::npos);
  }
}

TEST(InstrumentReaderErrors, DirectoryIsNamedAsADirectory) {
  const fs::path dir = TmpDir() / "an_export_folder";
  fs::create_directories(dir);
  try {
    ReadInstrumentFile(dir);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kInput);
    EXPECT_NE(std::string(e.what()).find("an_export_folder: is a directory; expected an "
                                         "instrument text export file"),
              std::string::npos)
        << e.what();
  }
}

TEST(InstrumentReaderErrors, MultiTestErrorNamesTheTest) {
  ExpectInputError("multi_bad.txt",
                   "A\t\tB\t\nForce (g)\tTime (sec)\tForce (g)\tTime (sec)\n1\t0\t1\t0\n"
                   "2\t1\tx\t1\n",
                   4, "column 3 'Force (g)' of test 'B'");
}

TEST(InstrumentOptions, FormatAndSignNames) {
  EXPECT_EQ(ParseInstrumentFormat("TAXT"), InstrumentFormat::kTaxt);
  EXPECT_EQ(ParseInstrumentFormat("bluehill"), InstrumentFormat::kBluehill);
  EXPECT_FALSE(ParseInstrumentFormat("exponent"));
  EXPECT_EQ(ParseForceSign("flip"), ForceSign::kFlip);
  EXPECT_FALSE(ParseForceSign("up"));
}

}  // namespace
}  // namespace bpm
