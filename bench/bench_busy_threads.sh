#!/usr/bin/env bash
# Threads on a busy machine: the discharge's steps/s on 1 and 2 threads, on an idle machine, while
# a competing process (started here: a busy loop) keeps one core busy, and while two keep both
# busy. Columns: the OpenMP defaults with a fixed team (BPMCAL_OMP_DEFAULTS=1
# BPMCAL_ADAPTIVE_THREADS=0); bpmcal's short spin count (apps/bpmcal/wait_policy.h) with a fixed
# team of 1 and of 2; and bpmcal as it runs by default, 2 threads with the thread governor
# (bond_model/step/thread_governor.h). Prints figures; asserts nothing. Compare within one run.
#
#   bench/bench_busy_threads.sh [SECONDS]   simulated seconds per run (default 0.06: 30 000 steps;
#                                           the governor's first trial comes after about 5 s)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BPMCAL_BUILD_DIR:-build}/apps/bpmcal
SECONDS_SIM=${1:-0.06}
WORK=$(mktemp -d)
LOADS=()
stop_loads() { for p in "${LOADS[@]}"; do kill "$p" 2>/dev/null || true; done; LOADS=(); }
trap 'rm -rf "$WORK"; stop_loads' EXIT

# steps/s of one run: steps over the wall seconds of metrics.json
rate() {  # $1 = threads, $2 = env assignments or "", $3 = out name
  env $2 BPMCAL_QUIET=1 "$BIN" discharge --bonds experiments_data/table1_bond_parameters.toml \
    --block experiments_data/block_seed1.h5 --blocks 20 --blocks-at-start --duration "$SECONDS_SIM" \
    --no-frames --snapshots 0 --threads "$1" --out "$WORK/$3" > /dev/null
  awk -F'[:,]' '/"steps"/ {s=$2} /"wall_seconds"/ {w=$2} END {printf "%.0f", s / w}' \
    "$WORK/$3/metrics.json"
  rm -rf "${WORK:?}/$3"
}

row() {  # $1 = label
  local d2 f1 f2 a2
  d2=$(rate 2 "BPMCAL_OMP_DEFAULTS=1 BPMCAL_ADAPTIVE_THREADS=0" d2)
  f1=$(rate 1 "BPMCAL_ADAPTIVE_THREADS=0" f1)
  f2=$(rate 2 "BPMCAL_ADAPTIVE_THREADS=0" f2)
  a2=$(rate 2 "" a2)
  printf "%-20s %12s %9s %9s %12s %12s\n" "$1" "$d2" "$f1" "$f2" "$a2" \
    "$(awk "BEGIN{printf \"%.2fx\", $a2/$f1}")"
}

printf "steps/s of the 20-block discharge (%s s simulated)\n" "$SECONDS_SIM"
printf "%-20s %12s %9s %9s %12s %12s\n" "" "omp-default" "fixed" "fixed" "governed" "governed 2t"
printf "%-20s %12s %9s %9s %12s %12s\n" "" "2t" "1t" "2t" "2t" "/ fixed 1t"
row "idle"
( while :; do :; done ) &
LOADS+=($!)
row "one core kept busy"
( while :; do :; done ) &
LOADS+=($!)
row "both cores kept busy"
stop_loads
