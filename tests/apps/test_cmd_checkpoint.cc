// Checkpoint/restart through the executable: a run killed with SIGKILL at a random moment after
// its first checkpoint and resumed with --resume ends with the same output files, byte for byte,
// as the uninterrupted run. Excluded, and only these: summary.json's wall_time_s and
// particle_steps_per_second (simulate), wall_time_s (compress, discharge; and discharge's copy
// of its metrics, discharge/wall_seconds and discharge/timing) and metrics.json's wall_seconds
// and timing (discharge: where the wall time went), which are wall-clock measurements, and
// manifest.json's created_utc (the clock time of the start).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "../support/cli_runner.h"
#include "../support/kill_resume.h"
#include "util/sha256.h"

namespace {

namespace fs = std::filesystem;
using bpm::testing::ExpectSameFolder;

// A bonded 4 x 4 x 4 stack on a floor, crushed and sheared by a descending, sliding platen while a paddle (an STL
// mesh) turns through the side of it: particle, bond, plane and mesh contacts, breakage, moving
// walls, and automatic bond formation after the start.
void WriteCrushScene(const fs::path& dir) {
  std::ofstream s(dir / "scene.toml");
  s << "[simulation]\ndt = 1e-6\nduration = 0.04\noutput_interval = 0.004\n"
       "gravity = [0.0, 0.0, -9.81]\nthreads = 1\n\n"
       "[[material]]\nname = \"urea\"\ndensity = 1320.0\nyoungs_modulus = 8.55e7\n"
       "poisson_ratio = 0.25\n\n"
       "[[material]]\nname = \"steel\"\ndensity = 7800.0\nyoungs_modulus = 2e11\n"
       "poisson_ratio = 0.3\n\n"
       "[[interaction]]\nmaterials = [\"urea\", \"urea\"]\nrestitution = 0.11\n"
       "static_friction = 0.37\nrolling_friction = 0.16\n\n"
       "[[interaction]]\nmaterials = [\"urea\", \"steel\"]\nrestitution = 0.3\n"
       "static_friction = 0.4\nrolling_friction = 0.1\n\n";
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x)
        s << "[[particle]]\nmaterial = \"urea\"\nradius = 1e-3\nposition = [" << 2.0e-3 * x
          << ", " << 2.0e-3 * y << ", " << 1e-3 + 2.0e-3 * z << "]\n\n";
  s << "[[wall]]\ntype = \"plane\"\nname = \"floor\"\nmaterial = \"steel\"\n"
       "point = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n\n"
       "[[wall]]\ntype = \"plane\"\nname = \"platen\"\nmaterial = \"steel\"\n"
       "point = [0.0, 0.0, 0.0082]\nnormal = [0.0, 0.0, -1.0]\nvelocity = [0.03, 0.0, -0.05]\n\n"
       "[[wall]]\ntype = \"mesh\"\nname = \"paddle\"\nmaterial = \"steel\"\nstl = \"paddle.stl\"\n"
       "rotation_axis = [0.0, 0.0, 1.0]\nrotation_point = [0.003, 0.003, 0.0]\nrpm = 60.0\n\n"
       "[bonds]\ncreation_time = 0.002\ncontact_radius_scale = 1.05\n"
       "normal_stiffness_per_area = 3e9\nshear_stiffness_per_area = 2e8\n"
       "critical_normal_stress = 2e4\ncritical_shear_stress = 1.5e4\ndisk_scale = 0.8\n";
  // The paddle: a vertical 4 mm x 8 mm plate (two triangles) at x = 8.5 .. 12.5 mm, sweeping
  // round the stack's centre.
  std::ofstream m(dir / "paddle.stl");
  m << "solid paddle\n";
  auto tri = [&](double ax, double az, double bx, double bz, double cx, double cz) {
    m << " facet normal 0 1 0\n  outer loop\n   vertex " << ax << " 0.003 " << az
      << "\n   vertex " << bx << " 0.003 " << bz << "\n   vertex " << cx << " 0.003 " << cz
      << "\n  endloop\n endfacet\n";
  };
  tri(0.0075, 0.0, 0.0115, 0.0, 0.0115, 0.008);
  tri(0.0075, 0.0, 0.0115, 0.008, 0.0075, 0.008);
  m << "endsolid paddle\n";
}

std::mt19937_64 SeededRng() {
  const std::uint64_t seed = std::random_device{}();
  std::printf("kill-time seed: %llu\n", static_cast<unsigned long long>(seed));
  return std::mt19937_64(seed);
}

// Runs `args` (relative paths, so that the command lines match) to the end in ref/, and killed +
// resumed in cut/; checks that at least one kill landed.
void KillResumeAndCompare(const std::string& name, const std::string& args,
                          const std::string& resume_args, const fs::path& out_rel,
                          const std::function<void(const fs::path&)>& setup,
                          const std::vector<std::pair<std::string, std::set<std::string>>>& json) {
  const fs::path ref = bpm::testing::FreshDir("cmd_checkpoint_", name + "_ref");
  setup(ref);
  double seconds = 0.0;
  ASSERT_EQ(bpm::testing::RunToEnd(args, ref, "ref", &seconds), 0)
      << bpm::testing::ReadAll(ref / "log_ref.txt");
  std::mt19937_64 rng = SeededRng();
  for (int attempt = 0; attempt < 4; ++attempt) {
    const fs::path cut = bpm::testing::FreshDir("cmd_checkpoint_", name + "_cut");
    setup(cut);
    double delay = 0.0;
    // Delay up to a third of the uninterrupted run's time, less at each retry.
    const bool killed = bpm::testing::RunAndKill(args, cut, cut / out_rel / "checkpoint" / "latest",
                                                 seconds / (3.0 * (attempt + 1)), &rng, &delay);
    if (!killed) continue;  // finished before the kill: try again, sooner
    std::printf("killed %.3f s after the first checkpoint (uninterrupted run: %.2f s)\n", delay,
                seconds);
    double resumed_s = 0.0;
    ASSERT_EQ(bpm::testing::RunToEnd(resume_args, cut, "resumed", &resumed_s), 0)
        << bpm::testing::ReadAll(cut / "log_resumed.txt");
    EXPECT_NE(bpm::testing::ReadAll(cut / "log_resumed.txt").find("resumed from"),
              std::string::npos);
    ExpectSameFolder(ref / out_rel, cut / out_rel, {"checkpoint"}, json);
    return;
  }
  FAIL() << "the run always finished before the kill";
}

TEST(CheckpointSimulate, KilledAndResumedRunWritesTheSameFilesAsAnUninterruptedOne) {
  const std::string args = "simulate scene.toml --out run --checkpoint-every 4000";
  KillResumeAndCompare("simulate", args, args + " --resume run/checkpoint", "run",
                       WriteCrushScene,
                       {{"summary.json", {"wall_time_s", "particle_steps_per_second"}},
                        {"manifest.json", {"created_utc"}}});
}

void CopyBlock(const fs::path& dir) {
  fs::copy_file(fs::path(BPMCAL_SOURCE_DIR) / "experiments_data" / "block_seed1.h5",
                dir / "block.h5");
}

TEST(CheckpointCompress, KilledAndResumedRunWritesTheSameFilesAsAnUninterruptedOne) {
  const std::string args =
      "compress --block block.h5 --method accelerated --speed-factor 200 "
      "--max-displacement 0.6 --threads 1 --out out --checkpoint-every 3000";
  KillResumeAndCompare("compress", args, args + " --resume out/checkpoint", "out", CopyBlock,
                       {{"summary.json", {"wall_time_s"}}, {"manifest.json", {"created_utc"}}});
}

TEST(CheckpointCompress, BendRunKilledAndResumedWritesTheSameFilesAsAnUninterruptedOne) {
  // The knife rests while the block settles (10^4 steps) and then descends: a kill in either
  // phase resumes to the same curve.
  const std::string args =
      "compress --block block.h5 --test bend --method accelerated --speed-factor 200 "
      "--max-displacement 0.3 --threads 1 --out out --checkpoint-every 3000";
  KillResumeAndCompare("compress_bend", args, args + " --resume out/checkpoint", "out",
                       CopyBlock,
                       {{"summary.json", {"wall_time_s"}}, {"manifest.json", {"created_utc"}}});
}

void CopyBlockAndBonds(const fs::path& dir) {
  CopyBlock(dir);
  fs::copy_file(fs::path(BPMCAL_SOURCE_DIR) / "experiments_data" / "table1_bond_parameters.toml",
                dir / "bonds.toml");
}

TEST(CheckpointDischarge, KilledAndResumedRunWritesTheSameFilesAsAnUninterruptedOne) {
  const std::string args =
      "discharge --bonds bonds.toml --block block.h5 --blocks 1 --duration 0.02 "
      "--fill-mass 1 --fill-time 0.01 --block-time 0.004 "  // the feed factory at work throughout
      "--output-interval 0.002 --threads 1 --seed 5 --out out --checkpoint-every 1000";
  KillResumeAndCompare("discharge", args, args + " --resume out/checkpoint", "out",
                       CopyBlockAndBonds,
                       {{"summary.json",
                         {"wall_time_s", "discharge/wall_seconds", "discharge/timing"}},
                        {"metrics.json", {"wall_seconds", "timing"}},
                        {"manifest.json", {"created_utc"}}});
}

TEST(CheckpointResume, CheckpointOfAnotherSceneIsRefusedWithExitCode2) {
  const fs::path dir = bpm::testing::FreshDir("cmd_checkpoint_", "other_scene");
  WriteCrushScene(dir);
  double s = 0.0;
  ASSERT_EQ(bpm::testing::RunToEnd("simulate scene.toml --out run --checkpoint-every 20000", dir,
                                   "first", &s),
            0);
  {
    std::ofstream(dir / "scene.toml", std::ios::app) << "\n# changed\n";
  }
  std::string out;
  EXPECT_EQ(bpm::testing::RunBpmcal("simulate " + (dir / "scene.toml").string() + " --out " +
                                        (dir / "run2").string() + " --resume " +
                                        (dir / "run" / "checkpoint").string(),
                                    dir, &out),
            2);
  EXPECT_NE(out.find("made by a different run"), std::string::npos) << out;
}

// One sphere dropped onto a floor: a scene of one file, run to its end with checkpoints.
void WriteDropScene(const fs::path& dir, double duration) {
  std::ofstream s(dir / "drop.toml");
  s << "[simulation]\ndt = 1e-6\nduration = " << duration << "\noutput_interval = 0.001\n"
       "gravity = [0.0, 0.0, -9.81]\nthreads = 1\n\n"
       "[[material]]\nname = \"urea\"\ndensity = 1320.0\nyoungs_modulus = 8.55e7\n"
       "poisson_ratio = 0.25\n\n"
       "[[interaction]]\nmaterials = [\"urea\", \"urea\"]\nrestitution = 0.11\n"
       "static_friction = 0.37\nrolling_friction = 0.16\n\n"
       "[[particle]]\nmaterial = \"urea\"\nradius = 1e-3\nposition = [0.0, 0.0, 1.05e-3]\n\n"
       "[[wall]]\ntype = \"plane\"\nname = \"floor\"\nmaterial = \"urea\"\n"
       "point = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n";
}

TEST(CheckpointResume, RefusedSimulateResumeNamesTheChangedSceneFileWithBothDigests) {
  const fs::path dir = bpm::testing::FreshDir("cmd_checkpoint_", "simulate_fields");
  WriteDropScene(dir, 0.002);
  std::string out;
  ASSERT_EQ(bpm::testing::RunBpmcal("simulate " + (dir / "drop.toml").string() + " --out " +
                                        (dir / "run").string() + " --checkpoint-every 500",
                                    dir, &out),
            0)
      << out;
  const std::string made = bpm::Sha256File(dir / "drop.toml");
  WriteDropScene(dir, 0.003);  // one input changed: the scene's duration
  const std::string now = bpm::Sha256File(dir / "drop.toml");
  ASSERT_NE(made, now);
  EXPECT_EQ(bpm::testing::RunBpmcal("simulate " + (dir / "drop.toml").string() + " --out " +
                                        (dir / "run2").string() + " --resume " +
                                        (dir / "run" / "checkpoint").string(),
                                    dir, &out),
            2);
  EXPECT_NE(out.find("it differs in inputs (checkpoint [\"" + made + "\"], this run [\"" + now +
                     "\"])"),
            std::string::npos)
      << out;
}

TEST(CheckpointResume, RefusedCompressResumeNamesTheChangedOptionWithBothValues) {
  const fs::path dir = bpm::testing::FreshDir("cmd_checkpoint_", "compress_fields");
  CopyBlock(dir);
  const std::string args =
      "compress --block " + (dir / "block.h5").string() +
      " --method accelerated --max-displacement 0.1 --threads 1 --out " + (dir / "out").string() +
      " --checkpoint-every 1000 --speed-factor ";
  std::string out;
  ASSERT_EQ(bpm::testing::RunBpmcal(args + "200", dir, &out), 0) << out;
  EXPECT_EQ(bpm::testing::RunBpmcal(
                args + "300 --resume " + (dir / "out" / "checkpoint").string(), dir, &out),
            2);
  EXPECT_NE(out.find("it differs in speed_factor (checkpoint 200.0, this run 300.0)"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("block ("), std::string::npos) << out;  // equal inputs are not listed
}

}  // namespace
