// Engine checkpoint/restart in process: a simulation restored from a checkpoint taken at step N
// and stepped on is bitwise identical to the one that was never interrupted (particles, bonds,
// breakage log, wall loads, neighbour-list builds), also when the two use different thread
// counts; a checkpoint of another scene is refused.
#include <gtest/gtest.h>

#include <filesystem>

#include "bond_model/io/checkpoint.h"
#include "bond_model/step/simulation.h"
#include "util/error.h"
#include "util/run_key.h"

namespace bpm {
namespace {

// 8 x 8 x 10 = 640 spheres (above kParallelMin, so the parallel paths run), slightly
// overlapping, bonded in pairs along x, falling onto a plane while a square mesh paddle turns
// through them.
std::unique_ptr<Simulation> Scene(int threads) {
  MaterialTable materials;
  materials.AddMaterial({"glass", 2500.0, 1e7, 0.3});
  materials.SetInteraction({"glass", "glass", 0.5, 0.5, 0.1, RollingModel::kTypeA});
  SimulationOptions options;
  options.dt = 1e-5;
  options.threads = threads;
  options.bonds.disk_radius = 0.5e-3;
  options.bonds.critical_normal_stress = 100.0;
  options.bonds.critical_shear_stress = 100.0;
  auto sim = std::make_unique<Simulation>(materials, options);
  for (int z = 0; z < 10; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        ParticleSpec s;
        s.radius = 1e-3;
        s.position = Vec3(1.98e-3 * x + 1e-5 * z, 1.98e-3 * y, 1.05e-3 + 1.98e-3 * z);
        s.velocity = Vec3(0.0, 0.01 * (x % 3), -0.05);
        sim->AddParticle(s);
      }
  for (int k = 0; k + 1 < sim->particles().size(); k += 2) sim->AddBond(k, k + 1);
  Wall floor;
  floor.name = "floor";
  sim->AddWall(floor);
  auto paddle = std::make_shared<TriMesh>();
  // 9.5 to 13.5 mm from the stack's vertical centre line: it clips the corners as it turns.
  paddle->vertices = {Vec3(0.0165, 0.007, 0.0), Vec3(0.0205, 0.007, 0.0),
                      Vec3(0.0205, 0.007, 0.02), Vec3(0.0165, 0.007, 0.02)};
  paddle->triangles = {{0, 1, 2}, {0, 2, 3}};
  Wall mesh;
  mesh.name = "paddle";
  mesh.type = WallType::kMesh;
  mesh.mesh = paddle;
  mesh.motion.rotation_axis = Vec3::UnitZ();
  mesh.motion.rotation_point = Vec3(0.007, 0.007, 0.0);
  mesh.motion.angular_speed = 20.0;
  sim->AddWall(mesh);
  return sim;
}

void Advance(Simulation* sim, int steps) {
  for (int k = 0; k < steps; ++k) sim->Step();
}

void ExpectSameState(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.step_count(), b.step_count());
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.neighbor_builds(), b.neighbor_builds());
  EXPECT_EQ(a.contact_count(), b.contact_count());
  const Particles &p = a.particles(), &q = b.particles();
  int differ = 0;
  for (int i = 0; i < p.size(); ++i)
    differ += !(p.x[i] == q.x[i] && p.v[i] == q.v[i] && p.w[i] == q.w[i] && p.f[i] == q.f[i]);
  EXPECT_EQ(differ, 0) << "spheres whose state differs";
  ASSERT_EQ(a.bonds().size(), b.bonds().size());
  for (std::size_t k = 0; k < a.bonds().size(); ++k) {
    EXPECT_EQ(a.bonds()[k].broken, b.bonds()[k].broken);
    EXPECT_EQ(a.bonds()[k].shear_force, b.bonds()[k].shear_force);
  }
  ASSERT_EQ(a.breakage_log().size(), b.breakage_log().size());
  for (std::size_t k = 0; k < a.breakage_log().size(); ++k)
    EXPECT_EQ(a.breakage_log()[k].sigma, b.breakage_log()[k].sigma);
  for (std::size_t w = 0; w < a.wall_loads().size(); ++w) {
    EXPECT_EQ(a.wall_loads()[w].force, b.wall_loads()[w].force);
    EXPECT_EQ(a.wall_loads()[w].torque, b.wall_loads()[w].torque);
  }
}

TEST(SimulationCheckpoint, RestoredRunIsBitwiseIdenticalToTheUninterruptedOne) {
  const std::filesystem::path file =
      std::filesystem::path(BPMCAL_TEST_TMP) / "simulation_checkpoint_state.h5";
  std::filesystem::create_directories(file.parent_path());  // it may run first in a fresh build
  auto ref = Scene(2);
  Advance(ref.get(), 300);
  ASSERT_GT(ref->contact_count(), 20);  // histories to carry over
  CheckpointData saved;
  ref->SaveCheckpoint(&saved);
  saved.Write(file);
  Advance(ref.get(), 500);
  ASSERT_GT(ref->breakage_log().size(), 0u);  // and breaks bonds after the checkpoint

  auto resumed = Scene(1);  // another thread count: results must not depend on it
  resumed->RestoreCheckpoint(CheckpointData::Read(file));
  EXPECT_EQ(resumed->step_count(), 300);
  Advance(resumed.get(), 500);
  ExpectSameState(*ref, *resumed);
}

TEST(SimulationCheckpoint, CheckpointOfAnotherSceneIsRefused) {
  auto a = Scene(1);
  Advance(a.get(), 5);
  CheckpointData c;
  a->SaveCheckpoint(&c);
  MaterialTable materials;
  materials.AddMaterial({"glass", 2500.0, 1e7, 0.3});
  materials.SetInteraction({"glass", "glass", 0.5, 0.5, 0.1, RollingModel::kTypeA});
  Simulation other(materials, a->options());
  other.AddParticle(ParticleSpec{});
  try {
    other.RestoreCheckpoint(c);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kInput);
    EXPECT_NE(std::string(e.what()).find("number of particles"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bpm

namespace bpm {
namespace {

std::string RefusalOf(const CheckpointData& c, const RunKey& ours) {
  try {
    CheckRunKey(c, ours.Digest(), ours.fields().dump());
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kInput);
    return e.what();
  }
  return "";
}

TEST(RunKeyCheck, ARefusedResumeNamesTheInputsThatDifferWithBothValues) {
  const RunKey made = RunKey("discharge").Add("speed_rpm", 21).Add("dt", 2e-6).Add("seed", 1);
  CheckpointData c;
  c.PutString("run.key", made.Digest());
  c.PutString("run.key_fields", made.fields().dump());
  EXPECT_EQ(RefusalOf(c, made), "");  // the same run resumes
  const RunKey now =
      RunKey("discharge").Add("speed_rpm", 25).Add("dt", 2e-6).Add("seed", 1).Add("brush", 8);
  const std::string msg = RefusalOf(c, now);
  EXPECT_NE(msg.find("it differs in brush (checkpoint absent, this run 8); "
                     "speed_rpm (checkpoint 21, this run 25)"),
            std::string::npos)
      << msg;
  EXPECT_EQ(msg.find("dt ("), std::string::npos) << msg;  // equal fields are not listed
}

TEST(RunKeyCheck, ACheckpointWithoutItsFieldsIsRefusedSayingWhichIsNotKnown) {
  CheckpointData c;
  c.PutString("run.key", RunKey("discharge").Add("speed_rpm", 21).Digest());
  const std::string msg = RefusalOf(c, RunKey("discharge").Add("speed_rpm", 25));
  EXPECT_NE(msg.find("older than the list of its inputs"), std::string::npos) << msg;
}

}  // namespace
}  // namespace bpm
