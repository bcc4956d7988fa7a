#!/usr/bin/env bash
# Which fit should `bpmcal calibrate --data FILE` run by default? Blind uniaxial curves made by
# `bpmcal compress` at hidden bonds (bond radius R_B other than the paper's 2.5 mm, and other
# stiffnesses and strengths), each calibrated from the user's default start (Table 1) twice:
#   default  bpmcal calibrate as shipped (--fit auto: the staged fit of S_n and sigma_c, the
#            other three fixed at Table 1)
#   curve5   --strategy curve --fit all: the whole-curve Levenberg-Marquardt fit of all five
#   staged5  --fit all: the staged fit of all five (the default before --fit auto)
#   +punch   the default with a punch curve of the same hidden block beside the uniaxial one
#            (4 mm probe to 1.5 mm, as the shipped punch curve; the default then fits S_n,
#            sigma_c and tau_c); its RMS and peak columns are the worse of the two curves
# Prints, per case and fit: the adequacy of the fitted set on the whole curve (RMS misfit and peak
# error, % of the measured peak; "yes" when within the 10 % limits), the parameters reported
# determined, S_n R_B^2 and sigma_c over the hidden values (S_n R_B^2 sets the elastic slope), the
# exit code, simulations and wall time. docs/calibration.md, "The default fit", has the table.
#
#   bench/bench_default_fit.sh [CURVE_ITERATIONS] [MAX_DISPLACEMENT_MM]
#       CURVE_ITERATIONS  Levenberg-Marquardt iterations of curve5 (default 4: each is 6 simulations)
#       MAX_DISPLACEMENT_MM  platen travel of the blind curves (default 2.4, as the shipped curve)
#   BPMCAL_BUILD_DIR (default build), BENCH_WORK (default a temporary folder, removed at the end)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BPMCAL_BUILD_DIR:-build}/apps/bpmcal
ITER=${1:-4}
DISP=${2:-2.4}
BLOCK=experiments_data/block_seed1.h5
if [ -n "${BENCH_WORK:-}" ]; then WORK=$BENCH_WORK; mkdir -p "$WORK"; else
  WORK=$(mktemp -d); trap 'rm -rf "$WORK"' EXIT; fi
export BPMCAL_QUIET=1

# name S_n S_t sigma_c tau_c R_B (SI). S_t = S_n/15 and tau_c = 0.8 sigma_c as in Table 1 except
# in sn45, the hidden set of bench_blind_recovery (tau_c/sigma_c 0.6).
CASES=(
  "rb16 9e9 6e8 1.3e5 1.04e5 1.6e-3"
  "rb20 5e9 3.33e8 1.2e5 9.6e4 2.0e-3"
  "rb32 1.5e9 1e8 8e4 6.4e4 3.2e-3"
  "sn45 4.5e9 3e8 1.2e5 7.2e4 2.5e-3"
)

# One row from a calibration's report.json: adequacy, determined, ratios to the hidden values.
row() {  # $1 case, $2 fit label, $3 run folder, $4 exit code, $5 S_n, $6 sigma_c, $7 R_B
  python3 - "$@" <<'EOF'
import json, sys
case, fit, out, rc, sn, sig, rb = sys.argv[1:8]
try:
    j = json.load(open(out + "/report.json"))
except OSError:
    print(f"{case:6} {fit:8} no report (exit {rc})"); sys.exit()
cs = j["adequacy"]["curves"]
c = max(cs, key=lambda x: x["rms_of_peak"])
c = dict(c, peak_error=max((x["peak_error"] for x in cs), key=abs),
         reproduced=all(x["reproduced"] for x in cs))
b = j["bonds"]
sym = {"normal_stiffness_per_area": "S_n", "shear_stiffness_per_area": "S_t",
       "critical_normal_stress": "sigma_c", "critical_shear_stress": "tau_c", "disk_radius": "R_B"}
det = ",".join(sym[p["name"]] for p in j["parameters"] if p["determined"]) or "none"
k = b["normal_stiffness_per_area"] * b["disk_radius"] ** 2 / (float(sn) * float(rb) ** 2)
print(f"{case:6} {fit:8} {100*c['rms_of_peak']:6.1f} {100*c['peak_error']:+7.1f} "
      f"{'yes' if c['reproduced'] else 'no':>5} {det:>24} {k:8.3f} "
      f"{b['critical_normal_stress']/float(sig):8.3f} {rc:>4} {j['evaluations']:5d} "
      f"{j['wall_time_s']:7.0f}")
EOF
}

printf "blind uniaxial curves to %s mm, 1 g noise, block %s, start Table 1; curve5: %s iterations\n" \
  "$DISP" "$BLOCK" "$ITER"
printf "%-6s %-8s %6s %7s %5s %24s %8s %8s %4s %5s %7s\n" case fit "RMS%" "peak%" "ok" \
  determined "SnRB2/h" "sig/h" exit sims "wall_s"
for c in "${CASES[@]}"; do
  read -r name sn st sig tau rb <<<"$c"
  d="$WORK/$name"
  mkdir -p "$d"
  printf "[bonds]\nnormal_stiffness_per_area = %s\nshear_stiffness_per_area = %s\n" "$sn" "$st" >"$d/hidden.toml"
  printf "critical_normal_stress = %s\ncritical_shear_stress = %s\ndisk_radius = %s\n" "$sig" "$tau" "$rb" >>"$d/hidden.toml"
  "$BIN" compress --block "$BLOCK" --bonds "$d/hidden.toml" --method accelerated \
    --speed-factor 1200 --max-displacement "$DISP" --taxt-export "$d/curve.txt" --noise-g 1.0 \
    --noise-seed 1 --out "$d/compress" >/dev/null
  rc=0
  "$BIN" calibrate --data "$d/curve.txt" --block "$BLOCK" --no-profiles --out "$d/default" \
    >"$d/default.log" 2>&1 || rc=$?
  row "$name" default "$d/default" "$rc" "$sn" "$sig" "$rb"
  rc=0
  "$BIN" calibrate --data "$d/curve.txt" --block "$BLOCK" --strategy curve --fit all \
    --max-iterations "$ITER" --no-profiles --out "$d/curve5" >"$d/curve5.log" 2>&1 || rc=$?
  row "$name" curve5 "$d/curve5" "$rc" "$sn" "$sig" "$rb"
  rc=0
  "$BIN" calibrate --data "$d/curve.txt" --block "$BLOCK" --fit all --no-profiles \
    --out "$d/staged5" >"$d/staged5.log" 2>&1 || rc=$?
  row "$name" staged5 "$d/staged5" "$rc" "$sn" "$sig" "$rb"
  "$BIN" compress --block "$BLOCK" --bonds "$d/hidden.toml" --test punch --method accelerated \
    --speed-factor 1200 --max-displacement 1.5 --taxt-export "$d/punch.txt" --noise-g 1.0 \
    --noise-seed 1 --out "$d/compress_punch" >/dev/null
  rc=0
  "$BIN" calibrate --data "$d/curve.txt" --data "punch:$d/punch.txt" --block "$BLOCK" \
    --no-profiles --out "$d/joint" >"$d/joint.log" 2>&1 || rc=$?
  row "$name" +punch "$d/joint" "$rc" "$sn" "$sig" "$rb"
done
