// The vectorised pair pass at the project's baseline ISA (pair_pass.h).
#define BPM_PAIR_PASS_FN RunGeneric
#include "pair_pass_kernel.inc"
