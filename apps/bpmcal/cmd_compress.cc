// bpmcal compress: the texture-analyser compression test of a saved (or freshly built) block.
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bond_model/io/bond_table.h"
#include "calibration/compression/compression.h"
#include "calibration/compression/compression_config.h"
#include "calibration/compression/compression_report.h"
#include "calibration/compression/synthetic_curve.h"
#include "checkpoint_args.h"
#include "command.h"
#include "config_file.h"
#include "fixture_args.h"
#include "paper/defaults.h"
#include "progress.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/manifest.h"
#include "util/run_folder_lock.h"

namespace {

struct CompressArgs {
  std::string config, bonds, block, out, method;  // method: empty = the config's, else accelerated
  double speed_mm_min = 5.0, speed_factor = 0.0, max_displacement_mm = 0.0;
  int threads = 0;
  std::uint64_t seed = 1;
  bool rate_check = false;
  std::string taxt_export, reference;
  std::string test = "uniaxial";
  bpmcal::FixtureArgs fixtures;  // --probe-diameter, --span
  double noise_g = 0.0;
  std::uint64_t noise_seed = 1;
  bpmcal::CheckpointArgs checkpoint;
};

// --test and its sizes (mm here, SI after): checked before anything is read or run.
bpm::TextureTest TestFromArgs(const CompressArgs& a, const CLI::App* sub) {
  bpm::TextureTest t;
  if (!bpm::TextureTestFromName(a.test, &t.kind))
    bpm::ThrowInput("--test: expected uniaxial, punch or bend, got \"" + a.test + "\"");
  a.fixtures.Check(sub, t.kind == bpm::TextureTestKind::kPunch,
                   t.kind == bpm::TextureTestKind::kBend, [&](const std::string& test) {
                     return "--test " + test + " only (this is --test " + a.test + ")";
                   });
  a.fixtures.ApplyTo(&t);
  return t;
}

void AddCompressCommand(CLI::App& app) {
  auto a = std::make_shared<CompressArgs>();
  auto* sub = app.add_subcommand("compress", "Texture-analyser test of a fertilizer block (TA.XT "
                                             "plus, 5 mm/min): uniaxial compression between "
                                             "plates, a punch or three-point bending; force vs "
                                             "time");
  sub->add_option("--config", a->config,
                  "TOML file: any of these options (key = value, long names without --, at the "
                  "top or under [compress]) and a [compression] table (docs/compression.md)")
      ->check(CLI::ExistingFile);
  sub->add_option("--bonds", a->bonds, "Bond parameters ([bonds] TOML; default: Table 1)")
      ->check(CLI::ExistingFile);
  sub->add_option("--block", a->block, "Block file from `bpmcal block` (default: build one)")
      ->check(CLI::ExistingFile);
  sub->add_option("--seed", a->seed, "Seed of the block built when --block is not given");
  sub->add_option("--method", a->method,
                  "explicit | accelerated | quasistatic (default: the --config file's method, "
                  "else accelerated)");
  sub->add_option("--test", a->test,
                  "uniaxial (between plates, default) | punch (a flat-ended cylinder into the top "
                  "face's middle) | bend (three-point bending on two supports)");
  a->fixtures.AddOptions(sub, "Punch", "Bend");
  sub->add_option("--speed-factor", a->speed_factor, "Accelerated: platen speed multiplier");
  sub->add_option("--max-displacement", a->max_displacement_mm, "End after this platen travel (mm)");
  sub->add_flag("--rate-check", a->rate_check, "Accelerated: also run at half the speed and report "
                                               "the difference (quasi-static check)");
  sub->add_option("--taxt-export", a->taxt_export, "Also write the curve as a TA.XT (Exponent) "
                                                   "text export, labelled SYNTHETIC");
  sub->add_option("--noise-g", a->noise_g, "Export: Gaussian force noise (grams, sd)");
  sub->add_option("--noise-seed", a->noise_seed, "Export: noise seed");
  sub->add_option("--threads", a->threads, "OpenMP threads (0: default)");
  sub->add_option("--reference", a->reference, "Run folder of an earlier compress (e.g. the "
                                               "explicit path): write comparison.json against it")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", a->out, "Output folder (required)");
  a->checkpoint.Add(sub);
  sub->callback([a, sub] {
    if (!a->config.empty())
      bpmcal::ApplyConfigFile(sub, a->config, bpm::kCompressionConfigTables);
    if (a->out.empty())
      bpm::ThrowInput("compress: --out is required (on the command line or in the --config file)");
    bpm::CompressionOptions o = a->config.empty()
                                    ? bpm::CompressionOptions{}
                                    : bpm::ReadCompressionConfig(a->config, bpmcal::ConfigKeysOf(sub));
    // The command line wins over the config file's method; without either: accelerated.
    const std::string method = a->method.empty() && a->config.empty() ? "accelerated" : a->method;
    if (method == "explicit") o.method = bpm::CompressionMethod::kExplicit;
    else if (method == "accelerated") o.method = bpm::CompressionMethod::kAccelerated;
    else if (method == "quasistatic") o.method = bpm::CompressionMethod::kQuasiStatic;
    else if (!method.empty())
      bpm::ThrowInput("--method: expected explicit, accelerated or quasistatic, got " + method);
    if (o.method == bpm::CompressionMethod::kAccelerated && o.speed_factor == 1.0)
      o.speed_factor = bpm::kDefaultSpeedFactor;
    if (a->speed_factor > 0) o.speed_factor = a->speed_factor;
    if (a->max_displacement_mm > 0 && a->max_displacement_mm < 0.01)
      bpm::ThrowInput("compress: --max-displacement " + std::to_string(a->max_displacement_mm) +
                      " mm is less than 1 % of a granule; the option is in mm (2 mm is "
                      "--max-displacement 2): metres typed as mm?");
    if (a->max_displacement_mm > 0) o.max_displacement = a->max_displacement_mm * 1e-3;
    if (a->threads > 0) o.threads = a->threads;
    o.test = TestFromArgs(*a, sub);
    std::string why;
    if (!o.IsValid(&why)) bpm::ThrowInput("compression options: " + why);
    const bpm::BondParameters bonds =
        a->bonds.empty() ? bpm::paper::Table1Bonds() : bpm::ReadBondFile(a->bonds);
    bpm::Block block;
    if (a->block.empty()) {
      bpm::BlockOptions bo;
      bo.seed = a->seed;
      bo.threads = o.threads;
      bpmcal::Progress p("block");
      block = bpm::BuildBlock(bo, [&](double f, const std::string& m) { p.Update(f, m); });
    } else {
      block = bpm::LoadBlock(a->block);
    }
    std::optional<bpm::CompressionResult> reference;
    if (!a->reference.empty()) reference = bpm::ReadCompressionRun(a->reference);
    bpmcal::Progress progress("compress");
    auto report = [&](double f, const bpm::CompressionResult& r) {
      char msg[128];
      std::snprintf(msg, sizeof msg, "d = %.3f mm, F = %.3f N, peak %.3f N",
                    r.displacement_m.empty() ? 0.0 : r.displacement_m.back() * 1e3,
                    r.force_N.empty() ? 0.0 : r.force_N.back(), r.peak_force);
      progress.Update(f, msg);
    };
    const bpm::CheckpointOptions ck = a->checkpoint.Options(a->out, "compress");
    const bpm::RunFolderLock lock(a->out, "compress");
    const bpm::CompressionResult r = bpm::RunCompression(block, bonds, o, report, ck);
    progress.Done();
    std::optional<bpm::CompressionResult> half;
    if (a->rate_check && o.method == bpm::CompressionMethod::kAccelerated) {
      bpm::CompressionOptions o2 = o;
      o2.speed_factor = o.speed_factor / 2;
      bpmcal::Progress p2("compress (half speed)");
      // The half-speed run checkpoints into its own subfolder.
      bpm::CheckpointOptions ck2 = ck;
      ck2.dir = ck.dir / "half_speed";
      ck2.resume_dir.clear();
      if (ck.resuming() && std::filesystem::exists(ck.resume_dir / "half_speed" / "latest"))
        ck2.resume_dir = ck.resume_dir / "half_speed";
      half = bpm::RunCompression(
          block, bonds, o2, [&](double f, const bpm::CompressionResult&) { p2.Update(f, ""); },
          ck2);
    }
    bpm::WriteCompressionOutputs(a->out, block, bonds, o, r, half);
    // manifest.json: enough to rerun (bpmcal rerun). --resume is left out: it does not change
    // the numbers, so a resumed run records the same manifest as an uninterrupted one.
    bpm::Manifest m;
    m.command_line = bpmcal::RecordedCommandLine();
    for (const std::string& f : {a->config, a->bonds, a->block})
      if (!f.empty()) m.AddInput(f);
    m.seed = a->block.empty() ? a->seed : 0;
    m.threads = o.threads > 0 ? o.threads : omp_get_max_threads();
    m.dt = o.dt;
    bpm::WriteTextAtomically(std::filesystem::path(a->out) / "manifest.json",
                             bpm::ManifestToJson(m).dump(2) + "\n");
    if (!a->taxt_export.empty())
      bpm::WriteSyntheticTaxt(a->taxt_export, r, a->noise_g, a->noise_seed,
                              bpm::ShellQuoted(bpmcal::RecordedCommandLine()));
    std::cout << bpm::CompressionBrief(r, half);
    if (reference)
      std::cout << bpm::WriteReferenceComparison(a->out, a->reference, *reference, r);
    std::cout << "compress: results in " << a->out << "\n";
  });
}

BPMCAL_REGISTER_COMMAND(30, AddCompressCommand);

}  // namespace
