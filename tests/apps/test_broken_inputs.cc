// Every broken input of tests/data/broken/ through the real CLI: each row of expected.tsv names a
// file, the bpmcal command that reads it, the exit code (2: bad input) and a substring of the
// message. The run must fail with that code and message and leave no output behind (the --out
// folder absent or empty, nothing else in the scratch folder). See docs/reliability.md.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../support/cli_runner.h"
#include "../support/file_text.h"

namespace {

namespace fs = std::filesystem;

const fs::path kBroken = fs::path(BPMCAL_SOURCE_DIR) / "tests" / "data" / "broken";

struct BrokenCase {
  std::string file;     // relative to tests/data/broken
  std::string reader;   // which reader the file is for (documentation, test name)
  std::string args;     // bpmcal arguments; {file}, {out} and {src} are replaced
  int exit_code = 2;
  std::string message;  // must occur in the output
  int line = 0;         // in expected.tsv
};

// gtest prints the parameter of a failing test with this.
void PrintTo(const BrokenCase& c, std::ostream* os) { *os << c.file; }

std::vector<std::string> SplitTabs(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, '\t');) cells.push_back(cell);
  return cells;
}

std::vector<BrokenCase> LoadCases() {
  std::vector<BrokenCase> cases;
  std::ifstream in(kBroken / "expected.tsv");
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    const auto cells = SplitTabs(line);
    BrokenCase c;
    c.line = lineno;
    if (cells.size() != 5) {
      c.file = "expected.tsv:" + std::to_string(lineno);  // reported by the test as malformed
      cases.push_back(c);
      continue;
    }
    c.file = cells[0];
    c.reader = cells[1];
    c.args = cells[2];
    c.exit_code = std::atoi(cells[3].c_str());
    c.message = cells[4];
    cases.push_back(c);
  }
  return cases;
}

void ReplaceAll(std::string* s, const std::string& from, const std::string& to) {
  for (std::size_t p = s->find(from); p != std::string::npos; p = s->find(from, p + to.size()))
    s->replace(p, from.size(), to);
}

std::string TestName(const BrokenCase& c) {
  std::string n = c.file;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

class BrokenInput : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenInput, FailsWithExitCodeAndMessageAndLeavesNoOutput) {
  const BrokenCase& c = GetParam();
  ASSERT_FALSE(c.reader.empty()) << "malformed row (need 5 tab-separated cells) at " << c.file;
  const fs::path file = kBroken / c.file;
  ASSERT_TRUE(fs::exists(file)) << file;
  const fs::path dir = bpm::testing::FreshDir("broken_", TestName(c));
  const fs::path out = dir / "out";
  std::string args = c.args;
  ReplaceAll(&args, "{file}", file.string());
  ReplaceAll(&args, "{out}", out.string());
  ReplaceAll(&args, "{src}", BPMCAL_SOURCE_DIR);
  std::string output;
  const int code = bpm::testing::RunBpmcal("BPMCAL_QUIET=1 ", args, dir, &output);
  EXPECT_EQ(code, c.exit_code) << "bpmcal " << args << "\n" << output;
  EXPECT_NE(output.find(c.message), std::string::npos)
      << "expected.tsv:" << c.line << ": message should contain '" << c.message << "', got:\n"
      << output;
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << "output left in " << out;
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename(), "log.txt") << "left behind: " << e.path();
}

INSTANTIATE_TEST_SUITE_P(ExpectedTsv, BrokenInput, ::testing::ValuesIn(LoadCases()),
                         [](const ::testing::TestParamInfo<BrokenCase>& info) {
                           return TestName(info.param);
                         });

using bpm::testing::ReadAll;

TEST(BrokenCorpus, HasAtLeastThirtyCasesAndEveryFileIsListedOrNamedByOne) {
  const auto cases = LoadCases();
  EXPECT_GE(cases.size(), 30u);
  std::set<std::string> listed;
  std::string named;  // the text of every listed file: helper files (STL, positions) appear there
  for (const auto& c : cases) {
    listed.insert(c.file);
    if (!fs::is_directory(kBroken / c.file))  // a folder given where a file belongs is a case too
      named += ReadAll(kBroken / c.file);
  }
  for (const auto& e : fs::recursive_directory_iterator(kBroken)) {
    if (!e.is_regular_file() || e.path().filename() == "expected.tsv") continue;
    const std::string rel = fs::relative(e.path(), kBroken).string();
    EXPECT_TRUE(listed.count(rel) || named.find(e.path().filename().string()) != std::string::npos)
        << rel << " is neither in expected.tsv nor named by a file listed there";
  }
}

}  // namespace
