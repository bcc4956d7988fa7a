// OpenMP threads that wait at a barrier spin first (libgomp: about 300 000 rounds before they
// sleep). On a machine where another program keeps a core busy, a spinning thread takes the time
// slice its partner needs to reach the barrier, and a 2-thread run becomes many times slower
// than a 1-thread one. libgomp reads its spin count once, as it loads, so bpmcal sets a short
// one by running itself again with GOMP_SPINCOUNT set: before anything else, and only when the
// user has set neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT (theirs win) nor BPMCAL_OMP_DEFAULTS
// (keeps the OpenMP defaults). docs/benchmarks.md, "Measuring on a loaded machine", has the
// figures that chose the count.
#pragma once

namespace bpmcal {

inline constexpr const char* kGompSpinCount = "1000";

// Re-executes this program with GOMP_SPINCOUNT = kGompSpinCount where that applies (see above);
// returns only when it does not apply or the re-execution failed (the run then carries on with
// the defaults).
void PreferYieldingOmpWait(char** argv);

}  // namespace bpmcal
