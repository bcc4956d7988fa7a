// bpmcal doe plan / analyze end to end through the executable: files written, exit codes.
#include "../support/cli_runner.h"
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "doe/table.h"

namespace {

namespace fs = std::filesystem;

const std::string kData = BPMCAL_SOURCE_DIR "/experiments_data/";

fs::path Dir(const std::string& name) { return bpm::testing::FreshDir("doe_cli_", name); }
using bpm::testing::RunBpmcal;

TEST(DoeCli, PlanWritesTheBoxBehnkenRunTable) {
  const fs::path dir = Dir("plan");
  std::string out;
  ASSERT_EQ(
      RunBpmcal("doe plan --design box-behnken --factor speed:15:25 --factor "
                "shape:arc,scoop,trapezoid --factor angle:60:70 --center 5 --randomize --seed 7 "
                "--out " +
                    (dir / "plan.csv").string(),
                dir, &out),
      0)
      << out;
  const auto t = bpm::doe::ReadCsv((dir / "plan.csv").string());
  EXPECT_EQ(t.rows.size(), 17u);
  EXPECT_GE(t.ColumnIndex("shape_coded"), 0);
  EXPECT_GE(t.ColumnIndex("angle"), 0);
}

TEST(DoeCli, AnalyzeWritesTablesOptimumAndPlots) {
  const fs::path dir = Dir("analyze");
  std::string out;
  ASSERT_EQ(RunBpmcal("doe analyze " + kData +
                          "table4_box_behnken.csv --responses Y1,Y2 "
                          "--goals Y1:min,Y2:max --coding " +
                          kData +
                          "table3_factor_coding.csv "
                          "--compare-anova " +
                          kData + "table5_anova.csv --out " + dir.string(),
                      dir, &out),
            0)
      << out;
  EXPECT_NE(out.find("printed 1.97"), std::string::npos) << out;  // the misprint is reported
  std::ifstream anova_in(dir / "anova.json");
  const auto anova = nlohmann::json::parse(anova_in);
  EXPECT_EQ(anova["responses"].size(), 2u);
  EXPECT_EQ(anova["responses"][0]["published_disagreements"].size(), 2u);
  std::ifstream opt_in(dir / "optimum.json");
  const auto opt = nlohmann::json::parse(opt_in);
  EXPECT_TRUE(opt.contains("continuous"));
  EXPECT_EQ(opt["per_level"].size(), 3u);
  EXPECT_TRUE(fs::exists(dir / "anova.md"));
  for (const char* r : {"Y1", "Y2"}) {
    for (const char* pair : {"X1_X2", "X1_X3", "X2_X3"}) {
      EXPECT_TRUE(fs::exists(dir / (std::string("contour_") + r + "_" + pair + ".svg")))
          << r << pair;
    }
  }
}

// A results table in doe run's layout (NAME_coded beside NAME, no coding table): the plots name
// the discharge factors with their units instead of the bare column names.
TEST(DoeCli, AnalyzePlotsNameDoeRunFactorsWithUnits) {
  const fs::path dir = Dir("analyze_units");
  const auto t4 = bpm::doe::ReadCsv(kData + "table4_box_behnken.csv");
  const char* kSection[] = {"arc", "scoop", "trapezoid"};
  std::ofstream csv(dir / "results.csv");
  csv << "speed_coded,speed,section_coded,section,angle_coded,angle,Y1\n";
  for (std::size_t r = 0; r < t4.rows.size(); ++r) {
    const double a = t4.Number(r, t4.ColumnIndex("X1")), b = t4.Number(r, t4.ColumnIndex("X2")),
                 c = t4.Number(r, t4.ColumnIndex("X3"));
    csv << a << ',' << 20 + 5 * a << ',' << b << ',' << kSection[static_cast<int>(b + 1)] << ','
        << c << ',' << 65 + 5 * c << ',' << t4.rows[r][t4.ColumnIndex("Y1")] << '\n';
  }
  csv.close();
  std::string out;
  ASSERT_EQ(RunBpmcal("doe analyze " + (dir / "results.csv").string() +
                          " --responses Y1 --out " + (dir / "out").string(),
                      dir, &out),
            0)
      << out;
  std::ifstream in(dir / "out" / "contour_Y1_speed_angle.svg");
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg.find(">wheel speed (r/min)</text>"), std::string::npos) << svg.substr(0, 2000);
  EXPECT_NE(svg.find(">rise angle (\u00b0)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">trapezoid</text>"), std::string::npos);  // a panel per section level
}

TEST(DoeCli, ReducedModelIsReported) {
  const fs::path dir = Dir("reduce");
  std::string out;
  ASSERT_EQ(RunBpmcal("doe analyze " + kData +
                          "table4_box_behnken.csv --responses Y1 --reduce --out " + dir.string(),
                      dir, &out),
            0)
      << out;
  std::ifstream in(dir / "anova.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_TRUE(j["responses"][0].contains("reduced"));
  EXPECT_LT(j["responses"][0]["reduced"]["coefficients"].size(), 10u);
}

TEST(DoeCli, BadInputExitsWithTwoAndNamesTheFile) {
  const fs::path dir = Dir("bad");
  std::string out;
  EXPECT_EQ(RunBpmcal("doe analyze " + kData + "table4_box_behnken.csv --responses Y1,Y9 --out " +
                          dir.string(),
                      dir, &out),
            2);
  EXPECT_NE(out.find("table4_box_behnken.csv:1: column 'Y9'"), std::string::npos) << out;
  EXPECT_EQ(RunBpmcal("doe plan --factor a:1:0 --factor b:0:1 --factor c:0:1 --out " +
                          (dir / "p.csv").string(),
                      dir, &out),
            2);
  EXPECT_NE(out.find("LOW must be below HIGH"), std::string::npos) << out;
  EXPECT_EQ(RunBpmcal("doe plan --design latin --factor a:0:1 --out x.csv", dir, &out), 2);
}

}  // namespace
