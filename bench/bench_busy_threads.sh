#!/usr/bin/env bash
# Threads on a busy machine: the discharge's steps/s on 1 and 2 threads, on an idle machine and
# while a competing process (started here: one busy loop) keeps one core busy, each with the
# OpenMP defaults (BPMCAL_OMP_DEFAULTS=1) and with bpmcal's short spin count
# (apps/bpmcal/wait_policy.h). Prints figures; asserts nothing. Compare only within one run.
#
#   bench/bench_busy_threads.sh [SECONDS]     simulated seconds per run (default 0.02: 10 000 steps)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BPMCAL_BUILD_DIR:-build}/apps/bpmcal
SECONDS_SIM=${1:-0.02}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"; [ -n "${LOAD:-}" ] && kill "$LOAD" 2>/dev/null || true' EXIT

# steps/s of one run: steps over the wall seconds of metrics.json
rate() {  # $1 = threads, $2 = env assignment or "", $3 = out name
  env $2 BPMCAL_QUIET=1 "$BIN" discharge --bonds experiments_data/table1_bond_parameters.toml \
    --block experiments_data/block_seed1.h5 --blocks 20 --blocks-at-start --duration "$SECONDS_SIM" \
    --no-frames --snapshots 0 --threads "$1" --out "$WORK/$3" > /dev/null
  awk -F'[:,]' '/"steps"/ {s=$2} /"wall_seconds"/ {w=$2} END {printf "%.0f", s / w}' \
    "$WORK/$3/metrics.json"
}

row() {  # $1 = label
  local d1 d2 s1 s2
  d1=$(rate 1 BPMCAL_OMP_DEFAULTS=1 d1); d2=$(rate 2 BPMCAL_OMP_DEFAULTS=1 d2)
  s1=$(rate 1 "" s1); s2=$(rate 2 "" s2)
  printf "%-22s %10s %10s %8s   %10s %10s %8s\n" "$1" "$d1" "$d2" \
    "$(awk "BEGIN{printf \"%.2fx\", $d2/$d1}")" "$s1" "$s2" "$(awk "BEGIN{printf \"%.2fx\", $s2/$s1}")"
}

printf "steps/s of the 20-block discharge (%s s simulated)\n" "$SECONDS_SIM"
printf "%-22s %10s %10s %8s   %10s %10s %8s\n" "" "default 1t" "default 2t" "2t/1t" \
  "bpmcal 1t" "bpmcal 2t" "2t/1t"
row "idle"
( while :; do :; done ) &
LOAD=$!
row "one core kept busy"
kill "$LOAD"; LOAD=
