#!/usr/bin/env bash
# The cost per step of two bpmcal binaries on one saved discharge state, the baseline in the same
# run: each binary resumes the checkpoint, runs STEPS steps on one thread and is stopped at the
# checkpoint it writes there. Prints the process CPU time (user + system, which a busy machine
# disturbs far less than wall time) and the wall time of each run, alternating the binaries REPS
# times, and whether the two binaries' states after STEPS steps are byte-identical.
#
#   bench/bench_checkpoint_steps.sh CHECKPOINT STEPS BASE_BIN NEW_BIN [REPS] [-- FLAGS...]
#
# CHECKPOINT is a discharge checkpoint folder (its `latest` names the step; STEPS must divide that
# step); FLAGS are the discharge flags of the run that wrote it (default: scripts/discharge-study's
# fill100_compliant case, the default scene with the compliant brush and a 100 g fill). Asserts
# nothing; compare figures only within one invocation.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 4 ] || { sed -n 2,14p "$0"; exit 2; }
CK=$1 STEPS=$2 BASE=$3 NEW=$4
shift 4
REPS=2
if [ $# -gt 0 ] && [ "$1" != "--" ]; then REPS=$1; shift; fi
[ "${1:-}" = "--" ] && shift
FLAGS=("$@")
[ ${#FLAGS[@]} -gt 0 ] || FLAGS=(--speed 21 --section scoop --angle 70 --duration 10 --no-frames
  --snapshots 6 --brush compliant --fill-mass 100)
start=$(sed -E 's/step_0*//' "$CK/latest")
[ $((start % STEPS)) -eq 0 ] || { echo "STEPS ($STEPS) must divide the checkpoint's step ($start)" >&2; exit 2; }
target=$(printf 'step_%012d' $((start + STEPS)))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tck=$(getconf CLK_TCK)

# One run: prints "CPU WALL" in seconds; leaves the state at $2/checkpoint/$target.
run() {
  BPMCAL_ADAPTIVE_THREADS=0 "$1" discharge --bonds experiments_data/table1_bond_parameters.toml \
    --block experiments_data/block_seed1.h5 "${FLAGS[@]}" --threads 1 --checkpoint-every "$STEPS" \
    --resume "$CK" --out "$2" > "$2.log" 2>&1 &
  local pid=$! t0 t1 st
  t0=$(date +%s.%N)
  while ! grep -qs "$target" "$2/checkpoint/latest"; do
    kill -0 $pid 2>/dev/null || { echo "the run of $1 ended early: $(tail -c 300 "$2.log")" >&2; exit 1; }
    sleep 0.1
  done
  read -r -a st < /proc/$pid/stat
  t1=$(date +%s.%N)
  kill $pid; wait $pid 2>/dev/null || true
  awk -v u="${st[13]}" -v s="${st[14]}" -v k="$tck" -v a="$t0" -v b="$t1" \
    'BEGIN{printf "%.2f %.2f\n", (u + s) / k, b - a}'
}

echo "checkpoint $CK at step $start, $STEPS steps on 1 thread, $REPS repetitions"
printf '%-5s %-4s %10s %10s\n' rep bin "CPU s" "wall s"
sum_base=0 sum_new=0
for r in $(seq 1 "$REPS"); do
  for which in base new; do
    bin=$BASE; [ $which = new ] && bin=$NEW
    rm -rf "$work/$which"
    read -r cpu wall < <(run "$bin" "$work/$which")
    printf '%-5s %-4s %10s %10s\n' "$r" "$which" "$cpu" "$wall"
    if [ $which = base ]; then sum_base=$(awk -v a="$sum_base" -v b="$cpu" 'BEGIN{print a+b}')
    else sum_new=$(awk -v a="$sum_new" -v b="$cpu" 'BEGIN{print a+b}'); fi
  done
done
awk -v a="$sum_base" -v b="$sum_new" -v n="$STEPS" -v r="$REPS" 'BEGIN{
  printf "mean CPU per 1000 steps: base %.3f s, new %.3f s; new/base %.3f\n", 1000*a/(n*r), 1000*b/(n*r), b/a }'
if cmp -s "$work/base/checkpoint/$target/state.h5" "$work/new/checkpoint/$target/state.h5"; then
  echo "states after $STEPS steps: byte-identical"
else
  echo "states after $STEPS steps: differ"
fi
