// Tests of the import folder (the files `bpmcal import` writes) built from read curves.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "calibration/instrument/import_folder.h"
#include "util/error.h"
#include "util/plot_export.h"

namespace bpm {
namespace {

namespace fs = std::filesystem;

ImportResult TwoCurves(std::size_t n_first) {
  ImportResult r;
  ForceCurve a{"Block, \"one\"", {}, {}, {}, "x.txt"};
  for (std::size_t i = 0; i < n_first; ++i) {
    a.time_s.push_back(0.001 * static_cast<double>(i));
    a.displacement_m.push_back(1e-6 * static_cast<double>(i));
    a.force_N.push_back(i == n_first / 3 ? 50.0 : std::sin(0.01 * static_cast<double>(i)));
  }
  ForceCurve b{"curves", {0.0, 1.0}, {}, {1.0, 2.0}, "x.txt"};
  r.curves = {a, b};
  r.summary.file = "x.txt";
  r.summary.format = "taxt";
  r.summary.tests = {TestInfo{a.name, "g", "mm", "s", "file", static_cast<int>(n_first), 2, 3},
                     TestInfo{b.name, "N", "", "s", "file", 2, 2, 3}};
  return r;
}

const FolderFile& File(const std::vector<FolderFile>& files, const std::string& name) {
  for (const FolderFile& f : files)
    if (f.name == name) return f;
  throw std::runtime_error("no file " + name);
}

TEST(SafeFileStem, KeepsSafeCharactersAndAvoidsReservedNames) {
  EXPECT_EQ(SafeFileStem("Block 1"), "Block_1");
  EXPECT_EQ(SafeFileStem("a/b\\c:d"), "a_b_c_d");
  EXPECT_EQ(SafeFileStem("../../etc"), "etc");
  EXPECT_EQ(SafeFileStem("  "), "test");
  EXPECT_EQ(SafeFileStem("curves"), "curves_test");
  EXPECT_EQ(SafeFileStem("import"), "import_test");
  EXPECT_EQ(SafeFileStem("Probe-2.b"), "Probe-2.b");
}

TEST(BuildImportFolder, FilesCsvQuotingAndPeaks) {
  const auto files = BuildImportFolder(TwoCurves(30), nlohmann::json::object());
  std::vector<std::string> names;
  names.reserve(files.size());
  for (const auto& f : files) names.push_back(f.name);
  std::vector<std::string> expected{"curves.csv", "Block_one.csv", "curves_test.csv",
                                    "import.json", "curves.svg"};
  if (plot::ImageExportAvailable()) expected.insert(expected.end(), {"curves.png", "curves.pdf"});
  EXPECT_EQ(names, expected);
  const std::string& all = File(files, "curves.csv").content;
  EXPECT_NE(all.find("\"Block, \"\"one\"\"\",0.01,1e-05,50\n"), std::string::npos) << all;
  EXPECT_NE(all.find("curves,1,,2\n"), std::string::npos);  // no displacement: empty field
  const auto j = nlohmann::json::parse(File(files, "import.json").content);
  EXPECT_EQ(j["rows"], 32);
  EXPECT_EQ(j["tests"][0]["peak"]["force_N"], 50.0);
  EXPECT_EQ(j["tests"][0]["peak"]["row"], 11);
  EXPECT_TRUE(j["tests"][1]["peak"]["displacement_m"].is_null());
  EXPECT_EQ(j["tests"][1]["file"], "curves_test.csv");
  EXPECT_FALSE(j.contains("manifest"));
}

TEST(BuildImportFolder, CurvesAreInSiWithTheUnitInEachColumnName) {
  const auto files = BuildImportFolder(TwoCurves(30), nlohmann::json::object());
  const std::string& all = File(files, "curves.csv").content;
  EXPECT_EQ(all.substr(0, all.find('\n')), "test,time_s,displacement_m,force_N");
  const std::string& one = File(files, "Block_one.csv").content;
  EXPECT_EQ(one.substr(0, one.find('\n')), "time_s,displacement_m,force_N");
  EXPECT_NE(one.find("\n0.01,1e-05,50\n"), std::string::npos) << one;  // 10 um, not 0.01 mm
  const auto j = nlohmann::json::parse(File(files, "import.json").content);
  EXPECT_EQ(j["output_units"]["displacement"], "m");
  EXPECT_DOUBLE_EQ(j["tests"][0]["peak"]["displacement_m"].get<double>(), 1e-5);
  EXPECT_FALSE(j["tests"][0]["peak"].contains("displacement_mm"));
}

TEST(BuildImportFolder, WarningsAndWindows1252LinesAreRecorded) {
  ImportResult r = TwoCurves(10);
  r.summary.windows1252_lines = {2};
  r.summary.warnings = {"x.txt:2: invalid UTF-8 (byte 0xB0 at byte offset 9): the line decoded"};
  const auto j = nlohmann::json::parse(
      File(BuildImportFolder(r, nlohmann::json::object()), "import.json").content);
  EXPECT_EQ(j["windows1252_lines"], nlohmann::json::array({2}));
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_EQ(j["warnings"][0], r.summary.warnings[0]);
}

TEST(BuildImportFolder, LongCurvesAreDownsampledForThePlotOnlyAndKeepThePeak) {
  const std::size_t n = 100000;
  const auto files = BuildImportFolder(TwoCurves(n), nlohmann::json::object());
  const std::string& csv = File(files, "Block_one.csv").content;
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), n + 1);
  const std::string& svg = File(files, "curves.svg").content;
  // (std::regex recurses per character and overflows the stack on long attributes)
  const auto at = svg.find("points=\"", svg.find("<polyline"));
  ASSERT_NE(at, std::string::npos);
  const std::string pts = svg.substr(at + 8, svg.find('"', at + 8) - at - 8);
  const auto count = std::count(pts.begin(), pts.end(), ' ') + 1;
  EXPECT_LE(count, 4000);
  EXPECT_GE(count, 2000);
  // The 50 N spike is the top of the y range: some point sits at the highest pixel drawn.
  double min_y = 1e9;
  std::istringstream in(pts);
  std::string pair;
  while (in >> pair) min_y = std::min(min_y, std::stod(pair.substr(pair.find(',') + 1)));
  EXPECT_LT(min_y, 60.0);  // plot area starts at y = 34 px; padding puts the peak near it
}

TEST(WriteImportFolder, NewFolderAppearsCompleteAndExistingFileIsRefused) {
  const fs::path base = fs::path(BPMCAL_TEST_TMP) / "import_folder";
  fs::remove_all(base);
  fs::create_directories(base);
  const auto files = BuildImportFolder(TwoCurves(10), nlohmann::json::object());
  WriteImportFolder(files, base / "out");
  for (const auto& f : files) EXPECT_TRUE(fs::exists(base / "out" / f.name)) << f.name;
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(base)) ++entries;
  EXPECT_EQ(entries, 1);                   // no temporary folder left
  WriteImportFolder(files, base / "out");  // an existing folder is updated in place
  std::ofstream(base / "file") << "x";
  try {
    WriteImportFolder(files, base / "file");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kInput);
    EXPECT_NE(std::string(e.what()).find("file: is a regular file; expected a folder"),
              std::string::npos)
        << e.what();
  }
}

TEST(WriteImportFolder, FailedWriteIntoAnExistingFolderRemovesTheFilesItAdded) {
  const fs::path dir = fs::path(BPMCAL_TEST_TMP) / "import_folder_fails";
  fs::remove_all(dir);
  fs::create_directories(dir / "curves.svg" / "in_the_way");  // a late file cannot replace it
  std::ofstream(dir / "Block_one.csv") << "an older import";
  const auto files = BuildImportFolder(TwoCurves(10), nlohmann::json::object());
  try {
    WriteImportFolder(files, dir);
    FAIL() << "curves.svg is a folder: the write should fail";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kIo) << e.what();
  }
  std::set<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.insert(e.path().filename().string());
  // What was there stays (Block_one.csv replaced, as an existing folder is updated in place);
  // curves.csv, curves_test.csv and import.json, which this write added, are gone.
  EXPECT_EQ(left, (std::set<std::string>{"Block_one.csv", "curves.svg"}));
}

}  // namespace
}  // namespace bpm
