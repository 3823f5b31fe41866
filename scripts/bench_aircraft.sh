#!/usr/bin/env bash
# Runtime of the thesis' aircraft studies (models/aircraft/study-tuned-wf.yaml, study-tuned-btf.yaml); a
# benchmark, not a test. Runs, in fresh folders, with --jobs JOBS (default 2) and without plots:
#   1. Tuned WF from nothing (its 10 TM sets x 25 speeds identified, then 18 flutter analyses with the
#      doublet-lattice wing and HTP);
#   2. Tuned WF again into the same folder (every TM point reused: the "TM sets cached" case);
#   3. Tuned BTF with the TM points of run 1 copied in (the two studies share case names and settings);
# and prints the wall times against the goal of 10 min per study with its TM sets cached, as ratios.
#   bash scripts/bench_aircraft.sh [WHIRL] [JOBS]
set -euo pipefail
cd "$(dirname "$0")/.."
WHIRL=$(readlink -f "${1:-build/app/whirl}")
JOBS=${2:-2}
T=$(mktemp -d /tmp/whirl-bench-aircraft-XXXXXX)
trap 'rm -rf "$T"' EXIT
run() {  # label, study, folder
  local t0 t1
  t0=$(date +%s.%N)
  "$WHIRL" run "$2" --out "$3" --jobs "$JOBS" --no-plots --json > "$3.json" 2> "$3.log"
  t1=$(date +%s.%N)
  python3 - "$1" "$t0" "$t1" "$3.json" <<'PY'
import json, sys
label, t0, t1, f = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
j = json.load(open(f))
computed = sum(q["computed"] for q in j["tm_quality"])
reused = sum(q["reused"] for q in j["tm_quality"])
wall = t1 - t0
print(f"{label:34s} {wall:8.1f} s  ({len(j['analyses'])} analyses; TM points computed {computed}, reused {reused}); "
      f"wall / 10 min = {wall / 600:.3f}")
PY
}
echo "$("$WHIRL" --version 2>/dev/null | head -1), jobs $JOBS, $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
run "Tuned WF, TM sets identified" models/aircraft/study-tuned-wf.yaml "$T/wf"
run "Tuned WF, TM sets cached" models/aircraft/study-tuned-wf.yaml "$T/wf"
mkdir -p "$T/btf/tm" && cp -r "$T/wf/tm/points" "$T/btf/tm/"
run "Tuned BTF, TM points of WF reused" models/aircraft/study-tuned-btf.yaml "$T/btf"
