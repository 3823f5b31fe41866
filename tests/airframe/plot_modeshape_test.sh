#!/bin/sh
# ctest: scripts/plot_vgf.py (--modes, --closeups) and scripts/plot_modeshape.py on a real `whirl flutter` output of
# the export of models/aircraft/tuned-wf.yaml (HR propellers, doublet lattice; two whirl-flutter onsets). The PNGs
# must be PNGs, the V-g-f with close-ups one panel column wider per flutter point; a bad mode range, a point out of
# range and a geometry file of another export are refused with exit 1 and a message naming the problem. Exit 77
# (SKIP_RETURN_CODE) only when /usr/bin/python3 lacks matplotlib or numpy. PNGs are left in OUT_DIR.
# Usage: plot_modeshape_test.sh WHIRL SOURCE_DIR OUT_DIR
set -u
whirl=$1 src=$2 out=$3
. "$src/tests/plot_prelude.sh"
plot_prelude shape matplotlib numpy
mkdir -p "$out"
"$whirl" modes "$src/models/aircraft/tuned-wf.yaml" --out "$work/wf" >"$work/m.log" 2>&1 || { echo "FAIL: whirl modes"; cat "$work/m.log"; exit 1; }
"$whirl" flutter "$work/wf/modal-nastran.yaml" --v-range 28:198:86 --out "$work/fl" >"$work/f.log" 2>&1 || {
    echo "FAIL: whirl flutter"; cat "$work/f.log"; exit 1; }
n=$("$py" -c 'import json,sys; print(sum(p["onset"] for p in json.load(open(sys.argv[1]))["flutter_points"]))' "$work/fl/flutter.json")
[ "$n" -ge 1 ] || { echo "FAIL: no flutter onset in the Tuned WF analysis"; exit 1; }
"$py" "$src/scripts/plot_vgf.py" "$work/fl" --modes 1:24 --closeups --out "$out/vgf_wf_closeups.png" || { echo "FAIL: plot_vgf.py --closeups"; exit 1; }
"$py" "$src/scripts/plot_vgf.py" "$work/fl" --modes 1:24 --highlight --out "$out/vgf_wf.png" || { echo "FAIL: plot_vgf.py --highlight"; exit 1; }
k=1
while [ "$k" -le "$n" ]; do
    "$py" "$src/scripts/plot_modeshape.py" "$work/fl" --geometry "$work/wf/airframe_geometry.json" --point "$k" \
        --out "$out/shape_wf_$k.png" || { echo "FAIL: plot_modeshape.py --point $k"; exit 1; }
    k=$((k + 1))
done
width() { od -An -tu1 -j16 -N4 "$1" | awk '{print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4}'; }
for png in "$out"/vgf_wf_closeups.png "$out"/vgf_wf.png "$out"/shape_wf_*.png; do
    [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || { echo "FAIL: $png is not a PNG"; exit 1; }
done
# figure widths at 120 dpi: 8 in without close-ups, 8 + 2.6 in per close-up (at most 4)
c=$n; [ "$c" -gt 4 ] && c=4
[ "$(width "$out/vgf_wf.png")" -eq 960 ] || { echo "FAIL: vgf_wf.png is $(width "$out/vgf_wf.png") px wide, expected 960"; exit 1; }
want=$(( (800 + 260 * c) * 120 / 100 ))
[ "$(width "$out/vgf_wf_closeups.png")" -eq "$want" ] || {
    echo "FAIL: vgf_wf_closeups.png is $(width "$out/vgf_wf_closeups.png") px wide, expected $want ($c close-ups)"; exit 1; }
refuse() {  # refuse CODE WORD args...: the script must exit CODE and name WORD on stderr
    code=$1 word=$2; shift 2
    "$py" "$@" --out "$work/bad.png" 2>"$work/bad.err"
    rc=$?
    [ "$rc" -eq "$code" ] || { echo "FAIL: exit $rc (expected $code): $*"; cat "$work/bad.err"; exit 1; }
    grep -q -- "$word" "$work/bad.err" || { echo "FAIL: no clear message ($word): $*"; cat "$work/bad.err"; exit 1; }
    [ ! -e "$work/bad.png" ] || { echo "FAIL: a PNG was written: $*"; exit 1; }
}
refuse 1 "within the file's modes 1-24" "$src/scripts/plot_vgf.py" "$work/fl" --modes 25:30
refuse 1 "airframe's modes 7-30 are 1:24" "$src/scripts/plot_vgf.py" "$work/fl" --modes 7:30
refuse 1 "1 <= A <= B" "$src/scripts/plot_vgf.py" "$work/fl" --modes 9:3
refuse 1 "integers" "$src/scripts/plot_vgf.py" "$work/fl" --modes 7-30
refuse 1 "must be in 1.." "$src/scripts/plot_modeshape.py" "$work/fl" --geometry "$work/wf/airframe_geometry.json" --point 99
# another export (20 modes kept: 14 elastic) does not fit the 24-mode flutter model
"$whirl" modes "$src/models/aircraft/tuned-wf.yaml" --modes 20 --out "$work/wf20" >"$work/m20.log" 2>&1 || {
    echo "FAIL: whirl modes --modes 20"; cat "$work/m20.log"; exit 1; }
refuse 1 "not the same model" "$src/scripts/plot_modeshape.py" "$work/fl" --geometry "$work/wf20/airframe_geometry.json" --point 1
echo "OK: $out/vgf_wf_closeups.png and $n mode sketches"
