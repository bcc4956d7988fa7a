// What this CPU can run, asked once: picks the builds of the vectorised passes (bond_pass.h,
// pair_pass.h). Private to bond_model/src.
#pragma once

namespace bpm {

bool CpuHasAvx2();

}  // namespace bpm
