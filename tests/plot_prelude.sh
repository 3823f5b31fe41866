# Sourced by the plot-script tests (tests/*/plot_*_test.sh): the interpreter the plot scripts run with, the skip
# rule of ctest (exit 77, SKIP_RETURN_CODE, only when that interpreter lacks a module) and a work folder removed
# on exit, with matplotlib's cache inside it.
#   . "$src/tests/plot_prelude.sh"
#   plot_prelude NAME MODULE...      sets py and work
py=/usr/bin/python3

plot_prelude() {
    name=$1
    shift
    mods=$(echo "$@" | tr ' ' ',')
    if ! [ -x "$py" ] || ! "$py" -c "import $mods" >/dev/null 2>&1; then
        echo "SKIP: $py lacks one of $* (Debian packages python3-matplotlib python3-numpy python3-h5py)"
        exit 77
    fi
    work=$(mktemp -d "${TMPDIR:-/tmp}/whirl-$name-XXXXXX") || exit 1
    trap 'rm -rf "$work"' EXIT
    export MPLCONFIGDIR="$work/mpl"
}

# true when file $1 exists, is non-empty and starts with the PNG signature
is_png() {
    [ -s "$1" ] && [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]
}
