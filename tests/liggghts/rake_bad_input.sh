#!/usr/bin/env bash
# Bad input to liggghts-inputs/in.rake: LIGGGHTS stops with a non-zero exit
# status, and the FIRST "ERROR" line is the deck's own (or model jkr's) and
# names the parameter or the file, so that LIGGGHTS' insert/pack and mesh
# errors, which name neither, are never what the user sees first:
#   a PSD that gives no particles: npart 0, d50 <= 0, gsd < 1, particles
#   larger than the supply block; a platform floor STL that does not exist,
#   is empty, is garbage, has no triangles, does not cover the platform, or
#   lies above the blade; gamma 0, E < 0; a periodic width below 15 d50;
#   a supply that does not hold dosing (1.5) times the powder of the
#   run-in and the platform (the error says how many particles it needs),
#   a dosing factor below 1.5, no run-in, a supply poured from below its
#   floor, a contact curvature outside (0, 60] deg.
# Each run stops before the first time step (about a second).
set -euo pipefail
root="$(cd "${1:-$(dirname "$0")/../..}" && pwd)"
source "$root/etc/bashrc"
[ -n "${PBF_LIGGGHTS-}" ] || { echo "PBF_LIGGGHTS is not set: run $root/etc/install-dependencies" >&2; exit 1; }
meshtool="$root/liggghts-inputs/meshes/make_meshes.py"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"

# floors: the deck's platform is x 0..1e-3, y 0..0.5e-3 at z = 0, blade
# bottom at 60 um
: > empty.stl
echo "this is not a mesh" > garbage.stl
printf 'solid nothing\nendsolid nothing\n' > no_triangles.stl
python3 "$meshtool" floor half.stl 0 0.5e-3 0 0.5e-3 0 > /dev/null
python3 "$meshtool" floor high.stl 0 1e-3 0 0.5e-3 80e-6 > /dev/null
python3 "$meshtool" floor good.stl 0 1e-3 0 0.5e-3 0 > /dev/null

status=0
# expect LABEL 'TEXT THE FIRST ERROR LINE MUST CONTAIN' [-var NAME VALUE ...]
expect() {
    local label=$1 text=$2
    shift 2
    local rc=0
    # stdbuf: Error::one aborts without flushing stdout
    stdbuf -o0 -e0 "$PBF_LIGGGHTS" -in "$root/liggghts-inputs/in.rake" -log none \
        -var outdir "$work/$label" -var meshtool "$meshtool" -var decks "$root/liggghts-inputs" "$@" > "$label.log" 2>&1 || rc=$?
    local line
    line=$(grep -m1 'ERROR' "$label.log" || true)
    if [ "$rc" -ne 0 ] && grep -q "$text" <<< "$line"
    then
        echo "ok    $label: exit $rc, $line"
    else
        echo "FAIL  $label: exit $rc, expected the first ERROR line to contain '$text'; got: ${line:-none}"
        tail -n 5 "$label.log"
        status=1
    fi
}

expect npart_zero       'ERROR: in.rake: npart = 0'                 -var npart 0
expect d50_zero         'ERROR: in.rake: d50 = 0'                   -var d50 0
expect gsd_below_one    'ERROR: in.rake: gsd = 0.5'                 -var gsd 0.5
# (wide enough for 15 of these d50, with a supply shorter than the largest)
expect psd_too_large    'ERROR: in.rake: the PSD (d50 = 2e-4 m'     -var d50 2e-4 -var yhi 3.5e-3 -var xsup 0.3e-3
expect supply_too_low   'ERROR: in.rake: the PSD .*zins_hi - zins_lo' -var zins_hi 0.05e-3
expect floor_missing    "floor $work/missing.stl .*does not exist"  -var floor "$work/missing.stl"
expect floor_empty      "floor $work/empty.stl .*the file is empty" -var floor "$work/empty.stl"
expect floor_garbage    "floor $work/garbage.stl .*not an STL file" -var floor "$work/garbage.stl"
expect floor_no_triangles "floor $work/no_triangles.stl .*no triangles" -var floor "$work/no_triangles.stl"
expect floor_too_small  "floor $work/half.stl .*does not cover the platform" -var floor "$work/half.stl"
expect floor_above_gap  "floor $work/high.stl .*not strictly between" -var floor "$work/high.stl"
expect gamma_zero       'ERROR: in.rake: gamma = 0 J/m^2'           -var gamma 0 -var floor "$work/good.stl"
expect E_negative       'ERROR: in.rake: E = -1e9 Pa'               -var E -1e9
# the deck's default platform, run-in and width (1.0 + 0.2 mm x 0.5 mm, gap
# 60 um) at packing 0.55 take 1738 particles: dosing 1.5 needs 2607
expect width_narrow     'ERROR: in.rake: the periodic width yhi - ylo = 0.0003 m is less than 15 d50 = 0.0004785 m' -var yhi 0.3e-3
expect supply_too_small 'ERROR: in.rake: npart = 2000 particles are too few.*takes 1738 particles.*needs npart >= 2607' -var npart 2000
expect dosing_below     'ERROR: in.rake: dosing = 1.2'              -var dosing 1.2
expect runin_zero       'ERROR: in.rake: runin = 0 m'               -var runin 0
expect pour_below_floor 'ERROR: in.rake: zins_lo = 3e-5 m'           -var zins_lo 3e-5
expect curvature_large  'ERROR: in.rake: curvature = 90 deg'        -var curvature 90
[ "$status" -eq 0 ] && echo "rake_bad_input: all checks passed" || echo "rake_bad_input: FAILED"
exit "$status"
