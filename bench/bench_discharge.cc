// Discharge bench (issue 5): the wall time of the paper's discharge case, 20 blocks of the
// shipped block (3 640 bonded spheres) at dt = 2 us, Table 1 bonds, 21 r/min, scoop, 70 deg.
// Prints figures; asserts nothing. The 1-thread run is the baseline of the same invocation.
//
//   bench_discharge quick [SECONDS]   SECONDS simulated (default 0.01 = 5 000 steps) on 1 and on
//                                     2 threads: steps/s, sphere-steps/s, the 2-thread speed-up,
//                                     and the 10-s wall time extrapolated at constant cost
//   bench_discharge full [THREADS]    the paper's 10 s on THREADS (default 2) threads: hours;
//                                     progress on stderr, the wall time at the end
//   bench_discharge fill [SECONDS] [GRAMS] [THREADS]
//                                     the blocks with a loose fill of GRAMS (default 100) for
//                                     SECONDS (default 0.3: the fill created and in the box) on
//                                     THREADS (default 2), beside the blocks alone for the same
//                                     time (the baseline); steps/s and the 10-s wall time
//                                     extrapolated at the fill's cost, against the 2 h target
//
// The quick figure is taken with the blocks laid in the box at t = 0 (--blocks-at-start) while
// they fall (no wheel contacts yet), and the
// extrapolation keeps all 3 640 spheres for 10 s although landed granules leave the scene; both
// are stated beside the figure. Compare figures only within one invocation: the machines are
// shared and noisy.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "discharge/run/discharge_run.h"
#include "paper/defaults.h"

using namespace bpm;

namespace {

DischargeOptions PaperCase(double duration, int threads) {
  DischargeOptions o;
  o.block_file = std::string(BPMCAL_SOURCE_DIR) + "/experiments_data/block_seed1.h5";
  o.bonds = paper::Table1Bonds();
  o.duration = duration;
  o.threads = threads;
  o.write_frames = false;
  o.output_interval = duration / 4;
  o.feed.blocks_at_start = true;  // in play from the first step (the factory waits 0.12 s)
  return o;  // out_dir empty: nothing written
}

struct Timed {
  DischargeSummary summary;
  double wall = 0.0;  // s
  double cpu = 0.0;   // s, process CPU time (all threads)
};

Timed Run(const DischargeOptions& o, bool progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  Timed t;
  t.summary = RunDischarge(o, [&](const DischargeProgress& p) {
    if (progress)
      std::fprintf(stderr, "\r  t = %.3f of %.1f s, %.0f steps/s, about %.0f s left, %d landed, %d broken   ",
                   p.time, p.duration, p.steps_per_second, p.seconds_left, p.landed, p.broken_bonds);
  });
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  if (progress) std::fprintf(stderr, "\n");
  return t;
}

void Print(const char* label, const Timed& t) {
  const double sps = t.summary.steps / t.wall;
  std::printf("%-10s %8lld steps  %8.1f s wall  %8.1f s CPU  %8.1f steps/s  %.3g sphere-steps/s  (%d spheres, %d bonds, %d broken, %d landed)\n",
              label, t.summary.steps, t.wall, t.cpu, sps, sps * t.summary.spheres, t.summary.spheres,
              t.summary.bonds_formed, t.summary.bonds_broken, t.summary.census.landed);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "quick";
  if (what == "quick") {
    const double seconds = argc > 2 ? std::atof(argv[2]) : 0.01;
    const Timed one = Run(PaperCase(seconds, 1), false);
    Print("1 thread", one);
    const Timed two = Run(PaperCase(seconds, 2), false);
    Print("2 threads", two);
    const double steps_10s = 10.0 / PaperCase(seconds, 1).dt;
    const double wall1 = one.wall / one.summary.steps * steps_10s;
    const double wall2 = two.wall / two.summary.steps * steps_10s;
    std::printf("2-thread speed-up (same run): %.2fx in wall time; 2 x CPU(1) / CPU(2) = %.2fx, the speed-up\n"
                "  a second core that nothing else uses would give (the wall figure is only meaningful on an idle machine)\n",
                one.wall / two.wall, 2 * one.cpu / two.cpu);
    std::printf("paper case, 10 s at dt = 2 us (%.0f steps), extrapolated at this cost: %.0f s on 1 thread, "
                "%.0f s on 2 threads = %.1fx the 1800 s target\n",
                steps_10s, wall1, wall2, wall2 / 1800.0);
    std::printf("(measured while the blocks fall, before wheel contacts; all spheres kept for 10 s)\n");
    const bool same = one.summary.bonds_broken == two.summary.bonds_broken &&
                      one.summary.census.in_discharger == two.summary.census.in_discharger &&
                      one.summary.mean_wheel_torque == two.summary.mean_wheel_torque;
    std::printf("1 and 2 threads give the same summary: %s\n", same ? "yes" : "NO");
    return 0;
  }
  if (what == "full") {
    const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
    DischargeOptions o = PaperCase(10.0, threads);
    o.feed.blocks_at_start = false;  // the default scene: blocks created at 0.12 s
    const Timed t = Run(o, true);
    Print(threads == 1 ? "1 thread" : "threads", t);
    std::printf("paper case wall time: %.0f s on %d threads = %.2fx the 1800 s target\n%s", t.wall,
                threads, t.wall / 1800.0, t.summary.BriefReport().c_str());
    return 0;
  }
  if (what == "fill") {
    const double seconds = argc > 2 ? std::atof(argv[2]) : 0.3;
    const double grams = argc > 3 ? std::atof(argv[3]) : 100.0;
    const int threads = argc > 4 ? std::atoi(argv[4]) : 2;
    DischargeOptions base = PaperCase(seconds, threads);
    base.feed.blocks_at_start = false;  // the paper's timeline: blocks created at 0.12 s
    DischargeOptions fill = base;
    fill.feed.fill_mass = 1e-3 * grams;
    const Timed a = Run(base, false);
    Print("blocks", a);
    const Timed b = Run(fill, true);
    Print("fill", b);
    const double steps_10s = 10.0 / base.dt;
    const double wall = b.wall / b.summary.steps * steps_10s;
    std::printf("fill of %.0f g (%d granules) costs %.2fx the blocks alone per step over the first %.2f s;\n"
                "10 s with the fill, extrapolated at this cost: %.0f s on %d threads = %.2fx the 7200 s target\n",
                grams, b.summary.fill_granules, b.wall / a.wall, seconds, wall, threads, wall / 7200.0);
    return 0;
  }
  std::fprintf(stderr, "usage: bench_discharge quick [SECONDS] | full [THREADS] | fill [SECONDS] [GRAMS] [THREADS]\n");
  return 2;
}
