// `bpmcal import` end to end: exit codes, the folder it writes for a good export, and that a bad
// export leaves nothing behind.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "util/run_folder_lock.h"
#include "../support/file_text.h"

namespace {

namespace fs = std::filesystem;

fs::path Tmp() {
  fs::path dir = fs::path(BPMCAL_TEST_TMP) / "cmd_import";
  fs::create_directories(dir);
  return dir;
}

fs::path Sample(const std::string& name) {
  return fs::path(BPMCAL_SOURCE_DIR) / "tests" / "data" / "instrument" / name;
}

using bpm::testing::ReadAll;

struct RunResult {
  int exit_code;
  std::string output;  // stdout and stderr
};

RunResult Import(const std::string& args, const std::string& tag) {
  const fs::path log = Tmp() / (tag + ".log");
  const std::string cmd =
      std::string("\"") + BPMCAL_BINARY + "\" import " + args + " > \"" + log.string() + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadAll(log)};
}

// Quoted for the shell (built with += : GCC 12 warns a false -Wrestrict on "\"" + string).
std::string Q(const fs::path& p) {
  std::string q = "\"";
  q += p.string();
  q += '"';
  return q;
}

// No folder and no temporary sibling of it.
void ExpectNothingWritten(const fs::path& out) {
  EXPECT_FALSE(fs::exists(out)) << out;
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().rfind(out.filename().string() + ".tmp", 0),
              std::string::npos)
        << e.path();
}

TEST(CmdImport, GoodMultiTestExportWritesTheFolder) {
  const fs::path out = Tmp() / "good_three";
  fs::remove_all(out);
  const RunResult r =
      Import(Q(Sample("taxt_three_blocks_semicolon_comma_bom_crlf.txt")) + " --out " + Q(out),
             "good_three");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f :
       {"curves.csv", "import.json", "curves.svg", "Block_A.csv", "Block_B.csv", "Block_C.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string csv = ReadAll(out / "curves.csv");
  EXPECT_EQ(csv.rfind("test,time_s,displacement_m,force_N\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 12 + 9 + 6);
  const auto j = nlohmann::json::parse(ReadAll(out / "import.json"));
  EXPECT_EQ(j["format"], "taxt");
  EXPECT_EQ(j["test_count"], 3);
  EXPECT_EQ(j["rows"], 27);
  EXPECT_EQ(j["decimal_comma"], true);
  EXPECT_EQ(j["tests"][2]["name"], "Block C");
  EXPECT_EQ(j["tests"][2]["file"], "Block_C.csv");
  EXPECT_GT(j["tests"][0]["peak"]["force_N"].get<double>(), 0.0);
  EXPECT_EQ(j["tests"][0]["units_in_file"]["force"], "N");
  EXPECT_TRUE(j.contains("manifest"));
  const std::string svg = ReadAll(out / "curves.svg");
  for (const char* name : {">Block A</text>", ">Block B</text>", ">Block C</text>"})
    EXPECT_NE(svg.find(name), std::string::npos) << name;
}

TEST(CmdImport, BluehillExportIsFlippedAndSaysSo) {
  const fs::path out = Tmp() / "bluehill";
  fs::remove_all(out);
  const RunResult r =
      Import(Q(Sample("bluehill2_compression.csv")) + " --out " + Q(out), "bluehill");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tension positive"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(ReadAll(out / "import.json"));
  EXPECT_EQ(j["sign_flipped"], true);
  EXPECT_EQ(j["format"], "bluehill-2/3");
}

TEST(CmdImport, BadExportExitsTwoAndWritesNothing) {
  const fs::path out = Tmp() / "bad_text";
  fs::remove_all(out);
  const RunResult r = Import(Q(Sample("bad_text_in_number.txt")) + " --out " + Q(out), "bad_text");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad_text_in_number.txt:4:"), std::string::npos) << r.output;
  ExpectNothingWritten(out);
}

TEST(CmdImport, MissingUnitNeedsTheOption) {
  const fs::path out = Tmp() / "no_units";
  fs::remove_all(out);
  const RunResult bad = Import(Q(Sample("taxt_no_units.txt")) + " --out " + Q(out), "no_units_bad");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--force-unit"), std::string::npos) << bad.output;
  ExpectNothingWritten(out);
  const RunResult good = Import(Q(Sample("taxt_no_units.txt")) + " --out " + Q(out) +
                                    " --force-unit g --distance-unit mm --time-unit s",
                                "no_units_good");
  EXPECT_EQ(good.exit_code, 0) << good.output;
  const auto j = nlohmann::json::parse(ReadAll(out / "import.json"));
  EXPECT_EQ(j["tests"][0]["units_in_file"]["from"], "options");
}

TEST(CmdImport, UnknownUnitOptionExitsTwo) {
  const fs::path out = Tmp() / "bad_unit_option";
  fs::remove_all(out);
  const RunResult r =
      Import(Q(Sample("taxt_no_units.txt")) + " --out " + Q(out) + " --force-unit stone",
             "bad_unit_option");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("stone"), std::string::npos) << r.output;
  ExpectNothingWritten(out);
}

TEST(CmdImport, UnknownFormatOptionExitsTwo) {
  const fs::path out = Tmp() / "bad_format_option";
  fs::remove_all(out);
  const RunResult r =
      Import(Q(Sample("taxt_single_block_tab.txt")) + " --out " + Q(out) + " --format exponent",
             "bad_format_option");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  ExpectNothingWritten(out);
}

TEST(CmdImport, MissingInputFileExitsTwo) {
  const fs::path out = Tmp() / "missing_input";
  fs::remove_all(out);
  const RunResult r = Import(Q(Tmp() / "nope.txt") + " --out " + Q(out), "missing_input");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  ExpectNothingWritten(out);
}

TEST(CmdImport, OutputPathThatIsAFileExitsTwoSaysSoAndKeepsIt) {
  const fs::path out = Tmp() / "a_file";
  std::ofstream(out) << "keep me";
  const RunResult r = Import(Q(Sample("taxt_single_block_tab.txt")) + " --out " + Q(out), "a_file");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("a_file: is a regular file; expected a folder"), std::string::npos)
      << r.output;
  EXPECT_EQ(ReadAll(out), "keep me");
}

TEST(CmdImport, DirectoryGivenAsTheExportIsNamedADirectory) {
  const fs::path in = Tmp() / "export_folder";
  fs::create_directories(in);
  const fs::path out = Tmp() / "from_a_folder";
  fs::remove_all(out);
  const RunResult r = Import(Q(in) + " --out " + Q(out), "from_a_folder");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("export_folder: is a directory"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("no such file"), std::string::npos) << r.output;
  ExpectNothingWritten(out);
}

TEST(CmdImport, Windows1252MetadataIsImportedWithOneWarning) {
  const fs::path out = Tmp() / "windows1252";
  fs::remove_all(out);
  const RunResult r =
      Import(Q(Sample("taxt_windows1252_metadata.txt")) + " --out " + Q(out), "windows1252");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::size_t warnings = 0;
  for (std::size_t at = r.output.find("warning:"); at != std::string::npos;
       at = r.output.find("warning:", at + 1))
    ++warnings;
  EXPECT_EQ(warnings, 1u) << r.output;
  EXPECT_NE(r.output.find("taxt_windows1252_metadata.txt:2: invalid UTF-8 (byte 0xB0"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("decoded as Windows-1252"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(ReadAll(out / "import.json"));
  EXPECT_EQ(j["header_lines"][1], "Temperature: 25 \u00B0C");
  EXPECT_EQ(j["windows1252_lines"], nlohmann::json::array({2, 3}));
  EXPECT_EQ(j["warnings"].size(), 1u);
}

TEST(CmdImport, InvalidByteInADataRowExitsTwoNamingTheLine) {
  const fs::path out = Tmp() / "latin1_data";
  fs::remove_all(out);
  const RunResult r =
      Import(Q(Sample("bad_invalid_utf8_data_row.txt")) + " --out " + Q(out), "latin1_data");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad_invalid_utf8_data_row.txt:5: encoding: invalid UTF-8"),
            std::string::npos)
      << r.output;
  ExpectNothingWritten(out);
}

TEST(CmdImport, BluehillTestIsNamedAfterItsSampleId) {
  const fs::path out = Tmp() / "sample_id";
  fs::remove_all(out);
  const RunResult r =
      Import(Q(Sample("bluehill_universal_quoted.csv")) + " --out " + Q(out), "sample_id");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "Block_4.csv")) << r.output;
  const auto j = nlohmann::json::parse(ReadAll(out / "import.json"));
  EXPECT_EQ(j["tests"][0]["name"], "Block 4");
  EXPECT_EQ(ReadAll(out / "curves.csv").find("bluehill_universal_quoted"), std::string::npos);
}

TEST(CmdImport, ImportJsonRecordsTheCommandLineAsGiven) {
  const fs::path out = Tmp() / "command line";  // a space: recorded as one argument
  fs::remove_all(out);
  const RunResult r = Import(
      Q(Sample("taxt_single_block_tab.txt")) + " --out " + Q(out) + " --sign keep", "command_line");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(ReadAll(out / "import.json"));
  const std::vector<std::string> expected = {
      "bpmcal", "import", Sample("taxt_single_block_tab.txt").string(), "--out", out.string(),
      "--sign", "keep"};
  EXPECT_EQ(j["manifest"]["command_line"].get<std::vector<std::string>>(), expected);
}

TEST(CmdImport, FolderInUseByAnotherRunIsRefusedAndLeftAlone) {
  const fs::path out = Tmp() / "in_use";
  fs::remove_all(out);
  fs::create_directories(out);
  std::ofstream(out / "curves.csv") << "the other run's";
  {
    const bpm::RunFolderLock held(out, "discharge");  // as another bpmcal writing there would
    const RunResult r =
        Import(Q(Sample("taxt_single_block_tab.txt")) + " --out " + Q(out), "in_use");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("is in use by another bpmcal run"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
    EXPECT_EQ(ReadAll(out / "curves.csv"), "the other run's");
    EXPECT_FALSE(fs::exists(out / "import.json"));
  }
  const RunResult after =
      Import(Q(Sample("taxt_single_block_tab.txt")) + " --out " + Q(out), "in_use_after");
  EXPECT_EQ(after.exit_code, 0) << after.output;  // released: free again
}

}  // namespace
