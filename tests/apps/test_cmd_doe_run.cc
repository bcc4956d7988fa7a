// bpmcal doe run through the executable: one discharge per plan row, results.csv with Y1/Y2,
// a second run reruns nothing, bad factor columns exit with 2, a folder in use by another run is
// refused before any row, and two MPI ranks (when mpirun is on PATH) give the same responses as
// one process. Runs are tiny (1 block, 2 ms simulated).
#include "../support/cli_runner.h"
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "doe/table.h"
#include "util/run_folder_lock.h"

namespace {

namespace fs = std::filesystem;

fs::path Dir(const std::string& name) { return bpm::testing::FreshDir("cmd_doe_run_", name); }

int RunBpmcal(const std::string& prefix, const std::string& args, const fs::path& dir,
              std::string* output) {
  // The progress lines are part of what is checked: run with them on whatever the environment.
  return bpm::testing::RunBpmcal("env -u BPMCAL_QUIET " + prefix, args, dir, output);
}

fs::path WritePlan(const fs::path& dir, const std::string& text) {
  fs::path plan = dir / "plan.csv";
  std::ofstream(plan) << text;
  return plan;
}

const char* kPlan =
    "run,std_order,point_type,speed_coded,shape_coded,angle_coded,speed,shape,angle\n"
    "1,1,edge,-1,-1,0,15,arc,65\n"
    "2,2,edge,1,0,0,25,scoop,65\n"
    "3,3,centre,0,1,1,20,trapezoid,70\n";

std::string RunArgs(const fs::path& plan, const fs::path& out) {
  const std::string src = BPMCAL_SOURCE_DIR;
  return "doe run " + plan.string() + " --bonds " + src +
         "/experiments_data/table1_bond_parameters.toml --block " + src +
         "/experiments_data/block_seed1.h5 --blocks 1 --duration 0.002 --threads 1 --seed 5 "
         "--out " +
         out.string();
}

// Response columns (everything after `seed` but the wall time), keyed by run.
std::map<std::string, std::vector<std::string>> Responses(const bpm::doe::CsvTable& t) {
  std::map<std::string, std::vector<std::string>> r;
  const int seed = t.RequireColumn("seed");
  for (std::size_t c = seed; c < t.columns.size(); ++c) {
    if (t.columns[c] == "wall_seconds") continue;
    for (const auto& row : t.rows) r[t.columns[c]].push_back(row[c]);
  }
  return r;
}

TEST(DoeRunCli, RunsEveryRowWritesResultsAndRerunsNothing) {
  const fs::path dir = Dir("resume");
  const fs::path plan = WritePlan(dir, kPlan);
  const fs::path out = dir / "out";
  std::string log;
  ASSERT_EQ(RunBpmcal("", RunArgs(plan, out), dir, &log), 0) << log;
  EXPECT_NE(log.find("3 rows run"), std::string::npos) << log;
  EXPECT_NE(log.find("row 2 of 3: 25 r/min, scoop, 65 deg, seed 6"), std::string::npos) << log;
  const bpm::doe::CsvTable t = bpm::doe::ReadCsv((out / "results.csv").string());
  ASSERT_EQ(t.rows.size(), 3u);
  const int y1 = t.RequireColumn("Y1"), y2 = t.RequireColumn("Y2");
  const int seed = t.RequireColumn("seed");
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_EQ(t.Number(r, seed), 5.0 + r);  // base seed + row index
    EXPECT_TRUE(t.IsNumber(r, y2));
    EXPECT_GE(t.Number(r, y2), 0.0);
    EXPECT_LE(t.Number(r, y2), 100.0);
    // Y1 (CV) is empty when nothing landed in 2 ms, else a number.
    EXPECT_TRUE(t.rows[r][y1].empty() || t.IsNumber(r, y1));
  }
  EXPECT_GE(t.ColumnIndex("bonds_broken"), 0);
  EXPECT_GE(t.ColumnIndex("landed_mass"), 0);

  std::vector<fs::file_time_type> times;
  for (int i = 1; i <= 3; ++i)
    times.push_back(fs::last_write_time(out / "rows" / ("row_00" + std::to_string(i) + ".json")));
  ASSERT_EQ(RunBpmcal("", RunArgs(plan, out), dir, &log), 0) << log;
  EXPECT_NE(log.find("0 rows run, 3 already done"), std::string::npos) << log;
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(fs::last_write_time(out / "rows" / ("row_00" + std::to_string(i) + ".json")),
              times[i - 1]);
  }
  EXPECT_EQ(bpm::doe::ReadCsv((out / "results.csv").string()).rows.size(), 3u);
}

TEST(DoeRunCli, KilledRunCarriesOnWithTheMissingRowOnly) {
  const fs::path dir = Dir("killed");
  const fs::path plan = WritePlan(dir, kPlan);
  const fs::path out = dir / "out";
  std::string log;
  ASSERT_EQ(RunBpmcal("", RunArgs(plan, out), dir, &log), 0) << log;
  fs::remove(out / "rows" / "row_002.json");
  ASSERT_EQ(RunBpmcal("", RunArgs(plan, out), dir, &log), 0) << log;
  EXPECT_NE(log.find("1 rows run, 2 already done"), std::string::npos) << log;
  EXPECT_EQ(bpm::doe::ReadCsv((out / "results.csv").string()).rows.size(), 3u);
}

TEST(DoeRunCli, UnknownFactorColumnExitsWithTwoNamingIt) {
  const fs::path dir = Dir("unknown");
  const fs::path plan = WritePlan(dir,
                                  "run,std_order,point_type,speed_coded,feed_coded,speed,feed\n"
                                  "1,1,edge,-1,-1,15,3\n"
                                  "2,2,edge,1,1,25,5\n");
  std::string log;
  EXPECT_EQ(RunBpmcal("", RunArgs(plan, dir / "out"), dir, &log), 2) << log;
  EXPECT_NE(log.find("feed"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "out" / "results.csv"));
}

TEST(DoeRunCli, FolderInUseByAnotherRunIsRefusedBeforeAnyRow) {
  const fs::path dir = Dir("in_use");
  const fs::path plan = WritePlan(dir, kPlan);
  const fs::path out = dir / "out";
  std::string log;
  {
    const bpm::RunFolderLock held(out, "doe run");  // as another bpmcal writing there would
    EXPECT_EQ(RunBpmcal("", RunArgs(plan, out), dir, &log), 2) << log;
    EXPECT_NE(log.find("is in use by another bpmcal run"), std::string::npos) << log;
    EXPECT_NE(log.find(out.string()), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(out / "plan.csv"));
    EXPECT_FALSE(fs::exists(out / "rows"));
  }
  ASSERT_EQ(RunBpmcal("", RunArgs(plan, out), dir, &log), 0) << log;  // released: free again
  EXPECT_NE(log.find("3 rows run"), std::string::npos) << log;
}

TEST(DoeRunCli, FolderInUseRefusesEveryMpiRankBeforeAnyRow) {
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const fs::path dir = Dir("in_use_mpi");
  const fs::path plan = WritePlan(dir, kPlan);
  const fs::path out = dir / "out";
  const bpm::RunFolderLock held(out, "doe run");
  std::string log;
  EXPECT_NE(RunBpmcal(bpm::testing::kTwoMpiRanks, RunArgs(plan, out), dir, &log), 0) << log;
  EXPECT_NE(log.find("is in use by another bpmcal run"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "plan.csv"));
  EXPECT_FALSE(fs::exists(out / "rows")) << "rank 1 ran rows in a folder in use";
}

TEST(DoeRunCli, TwoMpiRanksGiveTheSameResultsAsOneProcess) {
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const fs::path dir = Dir("mpi");
  const fs::path plan = WritePlan(dir, kPlan);
  std::string log;
  ASSERT_EQ(RunBpmcal("", RunArgs(plan, dir / "one"), dir, &log), 0) << log;
  ASSERT_EQ(RunBpmcal(bpm::testing::kTwoMpiRanks,
                      RunArgs(plan, dir / "two"), dir, &log),
            0)
      << log;
  EXPECT_NE(log.find("[rank 1]"), std::string::npos) << log;
  const auto one = bpm::doe::ReadCsv((dir / "one" / "results.csv").string());
  const auto two = bpm::doe::ReadCsv((dir / "two" / "results.csv").string());
  ASSERT_EQ(two.rows.size(), 3u);
  EXPECT_EQ(one.columns, two.columns);
  EXPECT_EQ(Responses(one), Responses(two));
}

}  // namespace
