#!/bin/sh
# ctest: `whirl aero` on models/dlm-wing.yaml (copied to a temporary folder, so that its Q(k) cache is not written
# into the source tree), then scripts/plot_aero.py (panels with grids; coloured by a mode's pressures); the PNGs
# must exist and be PNGs. Exit 77 (SKIP_RETURN_CODE) only when /usr/bin/python3 lacks matplotlib or numpy.
# Usage: plot_aero_test.sh WHIRL SOURCE_DIR OUT_DIR
set -u
whirl=$1 src=$2 out=$3
. "$src/tests/plot_prelude.sh"
plot_prelude plot matplotlib numpy
mkdir -p "$out"
cp "$src/models/dlm-wing.yaml" "$work/" || exit 1
"$whirl" aero "$work/dlm-wing.yaml" --out "$work/a" >"$work/a.log" 2>&1 || { echo "FAIL: whirl aero"; cat "$work/a.log"; exit 1; }
"$py" "$src/scripts/plot_aero.py" "$work/a" --out "$out/panels_dlm_wing.png" || { echo "FAIL: plot_aero.py"; exit 1; }
"$py" "$src/scripts/plot_aero.py" "$work/a" --out "$out/dcp_dlm_wing.png" --mode 2 --k-index 4 || {
    echo "FAIL: plot_aero.py --mode"; exit 1; }
for png in "$out/panels_dlm_wing.png" "$out/dcp_dlm_wing.png"; do
    [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || { echo "FAIL: $png is not a PNG"; exit 1; }
done
if "$py" "$src/scripts/plot_aero.py" "$work" --out "$work/bad.png" 2>"$work/bad.err"; then
    echo "FAIL: plot_aero.py accepted a folder without boxes.csv"; exit 1
fi
echo "OK: $out/panels_dlm_wing.png $out/dcp_dlm_wing.png"
