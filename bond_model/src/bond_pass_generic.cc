// The vectorised bond pass at the project's baseline ISA (bond_pass.h).
#define BPM_BOND_PASS_FN RunGeneric
#include "bond_pass_kernel.inc"
