// What this CPU can run, asked once, and whether the engine's vectorised passes (bond_pass.h,
// pair_pass.h) run on it. Private to bond_model/src.
#pragma once

namespace bpm {

bool CpuHasAvx2();

// True where the CPU has AVX2 and neither the environment (BPMCAL_SCALAR=1, read once) nor
// SetScalarPassesForTesting asked for the scalar laws. Both give bitwise the same results; the
// switch is there to check that.
bool UseAvx2Passes();
void SetScalarPassesForTesting(bool scalar);

}  // namespace bpm
