// bpmcal simulate: run a scene file (TOML, docs/scene.md) and write its run folder.
#include <omp.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "bond_model/io/checkpoint.h"
#include "bond_model/io/run_output.h"
#include "bond_model/io/scene.h"
#include "bond_model/step/run_loop.h"
#include "checkpoint_args.h"
#include "command.h"
#include "progress.h"
#include "util/run_folder_lock.h"
#include "util/error.h"
#include "util/manifest.h"
#include "util/run_key.h"

namespace {

void AddSimulateCommand(CLI::App& app) {
  auto scene_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(0);
  auto ckpt = std::make_shared<bpmcal::CheckpointArgs>();
  auto* sub = app.add_subcommand("simulate", "Run a DEM scene file (TOML, SI units) and write "
                                             "particles.csv, walls.csv, broken_bonds.csv, run.h5, "
                                             "summary.json");
  sub->add_option("SCENE", *scene_path, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", *out, "Output folder")->required();
  sub->add_option("--threads", *threads, "OpenMP threads (overrides [simulation] threads)");
  ckpt->Add(sub);
  sub->callback([scene_path, out, threads, ckpt] {
    const bpm::CheckpointOptions ck = ckpt->Options(*out, "simulate");
    bpm::Scene scene = bpm::LoadScene(*scene_path);
    if (*threads > 0) scene.options.threads = *threads;
    auto sim = bpm::BuildSimulation(scene);
    const bpm::RunFolderLock lock(*out, "simulate");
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
    m.command_line = bpmcal::RecordedCommandLine();
    for (const auto& f : scene.input_files) m.AddInput(f);
    m.seed = scene.seed;
    m.threads = scene.options.threads > 0 ? scene.options.threads : omp_get_max_threads();
    m.dt = scene.options.dt;
    // Checkpoints: the run key ties them to the scene files (their SHA-256), which hold every
    // setting of the run.
    nlohmann::json scene_files = nlohmann::json::array();
    for (const auto& in : m.inputs) scene_files.push_back(in.sha256);
    const bpm::RunKey key = bpm::RunKey("simulate").Add("inputs", scene_files);
    bpm::RunLoopOptions lo;
    lo.run_key = key.Digest();
    lo.run_key_fields = key.fields().dump();  // a refused resume names the inputs that differ
    lo.checkpoint = ck;
    lo.total_steps = std::llround(scene.duration / scene.options.dt);
    bpmcal::Progress progress("simulate");
    bpm::RunLoopHooks hooks;
    hooks.begin = [&] { writer.Begin(*sim, m); };
    hooks.save = [&](bpm::CheckpointData* c, const std::filesystem::path& dir) {
      writer.SaveCheckpoint(c, dir);
    };
    hooks.restore = [&](const bpm::CheckpointData& c, const std::filesystem::path& from) {
      writer.Resume(*sim, c, from);
    };
    hooks.after_step = [&] {
      writer.MaybeWrite(*sim);
      return true;
    };
    hooks.progress = [&](const bpm::RunLoopProgress& p) {
      char msg[160];
      std::snprintf(msg, sizeof msg, "t = %.4g s, %.3g steps/s, %d contacts, %d broken bonds",
                    sim->time(), p.steps_per_second, sim->contact_count(),
                    sim->broken_bond_count());
      progress.Update(static_cast<double>(p.steps) / std::max(p.total_steps, 1LL), msg);
    };
    const auto start = std::chrono::steady_clock::now();
    bpm::RunLoop loop(sim.get(), lo, std::move(hooks));
    loop.Start();
    loop.Run();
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
