#!/bin/sh
# ctest: whirl modes --json on the reference propeller for 8 speeds 0..200 rad/s, then
# scripts/plot_campbell.py; the PNG must exist and be non-empty. Exit 77 (ctest SKIP_RETURN_CODE)
# only when /usr/bin/python3 lacks matplotlib or numpy.
# Usage: plot_campbell_test.sh WHIRL SOURCE_DIR OUT_PNG
set -u
whirl=$1 src=$2 png=$3
. "$src/tests/plot_prelude.sh"
plot_prelude campbell matplotlib numpy
"$whirl" modes "$src/models/propeller.yaml" --omega 0,28.57,57.14,85.71,114.29,142.86,171.43,200 \
    --modes 6 --json >"$work/campbell.json" 2>"$work/whirl.log" || {
    echo "FAIL: whirl modes exited $?"; cat "$work/whirl.log"; exit 1; }
rm -f "$png"
"$py" "$src/scripts/plot_campbell.py" "$work/campbell.json" --out "$png" || {
    echo "FAIL: plot_campbell.py (file argument) exited $?"; exit 1; }
[ -s "$png" ] || { echo "FAIL: $png missing or empty"; exit 1; }
# the PNG signature
[ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || { echo "FAIL: $png is not a PNG"; exit 1; }
# the same from stdin
"$py" "$src/scripts/plot_campbell.py" --out "$work/stdin.png" <"$work/campbell.json" || {
    echo "FAIL: plot_campbell.py (stdin) exited $?"; exit 1; }
[ -s "$work/stdin.png" ] || { echo "FAIL: PNG from stdin missing or empty"; exit 1; }
# bad input: a clear error, exit != 0
if echo '{"not": "campbell"}' | "$py" "$src/scripts/plot_campbell.py" --out "$work/bad.png" 2>"$work/bad.err"; then
    echo "FAIL: plot_campbell.py accepted JSON without 'campbell'"; exit 1
fi
grep -q campbell "$work/bad.err" || { echo "FAIL: no clear message for bad JSON:"; cat "$work/bad.err"; exit 1; }
echo "OK: $png ($(wc -c <"$png") bytes)"
