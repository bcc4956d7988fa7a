// The price of one synchronisation of an OpenMP team on this machine (issue 2's two-thread
// target): a barrier, and a parallel region opened and closed (fork/join), each averaged over
// many repeats, beside a step of the 5000-sphere pour (about 150 us on one core). The engine's
// step opens two parallel regions (the kick and drift; the forces) and waits at one barrier
// inside the second (after the wall pass): 2 fork/joins + 1 barrier is the step's floor of
// synchronisation on several threads.
// Prints figures; asserts nothing.
//
//   bench_omp_sync [THREADS] [REPEATS]      default 2 threads, 200000 repeats
#include <omp.h>

#include <cstdio>
#include <cstdlib>

namespace {

volatile int g_sink = 0;  // written in every region, so that no region is optimised away

}  // namespace

int main(int argc, char** argv) {
  const int threads = argc > 1 ? std::atoi(argv[1]) : 2;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 200000;
  if (threads < 1 || repeats < 1) {
    std::fprintf(stderr, "usage: bench_omp_sync [THREADS >= 1] [REPEATS >= 1]\n");
    return 2;
  }
  // Warm the team up once (the first region creates the threads).
#pragma omp parallel num_threads(threads)
  g_sink = omp_get_thread_num();

  const double t0 = omp_get_wtime();
  for (int k = 0; k < repeats; ++k) {
#pragma omp parallel num_threads(threads)
    g_sink = omp_get_thread_num();
  }
  const double t1 = omp_get_wtime();
#pragma omp parallel num_threads(threads)
  for (int k = 0; k < repeats; ++k) {
#pragma omp barrier
  }
  const double t2 = omp_get_wtime();
  int team = 0;
#pragma omp parallel num_threads(threads)
#pragma omp single
  team = omp_get_num_threads();

  const double fork_join = (t1 - t0) / repeats * 1e6;
  const double barrier = (t2 - t1) / repeats * 1e6;
  std::printf("team of %d threads, %d repeats\n", team, repeats);
  std::printf("fork/join (an empty parallel region): %.2f us\n", fork_join);
  std::printf("barrier:                              %.2f us\n", barrier);
  const double step = 2 * fork_join + barrier;
  std::printf("a step's synchronisation (2 fork/joins + 1 barrier): about %.1f us, %.1f %% of a "
              "150 us pour step on one core (%.1f %% of its ideal 75 us on two)\n",
              step, step / 150.0 * 100, step / 75.0 * 100);
  return 0;
}
