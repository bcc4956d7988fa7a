// bpmcal simulate: run a scene file (TOML, docs/scene.md) and write its run folder.
#include <omp.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "bond_model/checkpoint.h"
#include "bond_model/error.h"
#include "bond_model/manifest.h"
#include "bond_model/run_output.h"
#include "bond_model/scene.h"
#include "command.h"
#include "progress.h"

namespace {

void AddSimulateCommand(CLI::App& app) {
  auto scene_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(0);
  auto ckpt_every = std::make_shared<long long>(0);
  auto ckpt_dir = std::make_shared<std::string>();
  auto resume = std::make_shared<std::string>();
  auto* sub = app.add_subcommand("simulate", "Run a DEM scene file (TOML, SI units) and write "
                                             "particles.csv, walls.csv, bonds_broken.csv, run.h5, "
                                             "summary.json");
  sub->add_option("SCENE", *scene_path, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", *out, "Output folder")->required();
  sub->add_option("--threads", *threads, "OpenMP threads (overrides [simulation] threads)");
  sub->add_option("--checkpoint-every", *ckpt_every,
                  "Write a checkpoint every N steps (0: never)");
  sub->add_option("--checkpoint-dir", *ckpt_dir, "Checkpoint folder (default: OUT/checkpoint)");
  sub->add_option("--resume", *resume,
                  "Carry on from the latest checkpoint in this folder (same scene, same --out)")
      ->check(CLI::ExistingDirectory);
  sub->callback([scene_path, out, threads, ckpt_every, ckpt_dir, resume] {
    if (*ckpt_every < 0) bpm::ThrowInput("--checkpoint-every: expected >= 0 steps");
    bpm::Scene scene = bpm::LoadScene(*scene_path);
    if (*threads > 0) scene.options.threads = *threads;
    auto sim = bpm::BuildSimulation(scene);
    const bpm::TimeStepReport ts = sim->TimeStepLimits();
    std::cerr << "simulate: " << scene.particles.size() << " particles, " << scene.walls.size()
              << " walls; " << ts.Report(scene.options.dt) << "\n";
    if (scene.options.dt > ts.recommended)
      std::cerr << "simulate: warning: dt = " << scene.options.dt << " s exceeds the recommended "
                << ts.recommended << " s\n";
    bpm::RunWriterOptions wo;
    wo.out_dir = *out;
    wo.output_interval = scene.output_interval > 0 ? scene.output_interval : scene.duration;
    wo.particles_csv = scene.particles_csv;
    bpm::RunWriter writer(wo);
    bpm::Manifest m;
    std::istringstream args(bpmcal::CommandLine());
    m.command_line.emplace_back("bpmcal");
    for (std::string a; args >> a;) m.command_line.push_back(a);
    for (const auto& f : scene.input_files) m.AddInput(f);
    m.seed = scene.seed;
    m.threads = scene.options.threads > 0 ? scene.options.threads : omp_get_max_threads();
    m.dt = scene.options.dt;
    // Checkpoints: the run key ties them to the scene files (their SHA-256).
    std::string run_key = "simulate";
    for (const auto& in : m.inputs) run_key += ":" + in.sha256;
    bpm::CheckpointFolder checkpoints(ckpt_dir->empty() ? std::filesystem::path(*out) / "checkpoint"
                                                        : std::filesystem::path(*ckpt_dir));
    if (!resume->empty()) {
      const std::filesystem::path from = bpm::CheckpointFolder(*resume).Latest();
      const bpm::CheckpointData c = bpm::CheckpointData::Read(from / "state.h5");
      bpm::CheckRunKey(c, run_key);
      sim->RestoreCheckpoint(c);
      writer.Resume(*sim, c, from);
      std::cerr << "simulate: resumed from " << from.string() << " at t = " << sim->time()
                << " s (step " << sim->step_count() << ")\n";
    } else {
      if (*ckpt_every > 0) checkpoints.Clear();
      writer.Begin(*sim, m);
    }
    bpmcal::Progress progress("simulate");
    const auto start = std::chrono::steady_clock::now();
    sim->RunUntil(scene.duration, [&](const bpm::Simulation& s) {
      writer.MaybeWrite(s);
      if (*ckpt_every > 0 && s.step_count() % *ckpt_every == 0) {
        bpm::CheckpointData c;
        c.PutString("run.key", run_key);
        sim->SaveCheckpoint(&c);
        const std::filesystem::path dir = checkpoints.Begin(s.step_count());
        writer.SaveCheckpoint(&c, dir);
        c.Write(dir / "state.h5");
        checkpoints.Commit();
      }
      if (s.step_count() % 1000 == 0) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        char msg[160];
        std::snprintf(msg, sizeof msg, "t = %.4g s, %.3g steps/s, %d contacts, %d broken bonds",
                      s.time(), s.step_count() / std::max(wall, 1e-9), s.contact_count(),
                      s.broken_bond_count());
        progress.Update(s.time() / scene.duration, msg);
      }
      return true;
    });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    nlohmann::json extra;
    extra["scene"] = *scene_path;
    extra["particle_steps_per_second"] = wall > 0 ? sim->step_count() * sim->particles().size() / wall : 0.0;
    writer.Finish(*sim, extra);
    progress.Done();
    std::cout << "simulate: " << sim->step_count() << " steps to t = " << sim->time() << " s, "
              << sim->broken_bond_count() << " of " << sim->bonds().size() << " bonds broken; "
              << "results in " << *out << "\n";
  });
}

BPMCAL_REGISTER_COMMAND(10, AddSimulateCommand);

}  // namespace
