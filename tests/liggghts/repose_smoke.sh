#!/usr/bin/env bash
# A tiny quarter-cone pour of liggghts-inputs/in.repose (quarter dish of
# 0.2 mm radius, ~70 particles, ~20 s) with the study's powder at E 1e9:
#   - it ends on the kinetic-energy rule (REPOSE: line, exit 0), not on the
#     failure bound;
#   - the particle account closes: inserted = on the dish + left the box +
#     falling below it;
#   - no particle passes the symmetry walls or the dish: every centre at
#     least 0.99 of its radius from x = 0, y = 0 (the walls are hard at
#     E 1e9 under a pile this small: overlaps ~1e-4 of a radius) and every
#     particle on the dish at least 0.99 of its radius above z = 0;
#   - bad input: rdish 0, vin 0 and a negative massrate stop with an
#     "ERROR: in.repose:" line naming the parameter, exit status non-zero.
set -euo pipefail
root="$(cd "${1:-$(dirname "$0")/../..}" && pwd)"
source "$root/etc/bashrc"
[ -n "${PBF_LIGGGHTS-}" ] || { echo "PBF_LIGGGHTS is not set: run $root/etc/install-dependencies" >&2; exit 1; }
deck="$root/liggghts-inputs/in.repose"
meshtool="$root/liggghts-inputs/meshes/make_funnel.py"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
status=0

run() {   # run LABEL [-var NAME VALUE ...]
    local label=$1; shift
    stdbuf -o0 -e0 "$PBF_LIGGGHTS" -in "$deck" -log none -var outdir "$work/$label" \
        -var meshtool "$meshtool" -var decks "$root/liggghts-inputs" "$@" > "$label.log" 2>&1
}

if ! run pile -var rdish 0.2e-3; then
    tail -n 20 pile.log; echo "FAIL pile: LIGGGHTS failed or did not come to rest"; exit 1
fi
line=$(grep -a '^REPOSE:' pile.log)
echo "$line"
read -r inserted ondish left falling < <(sed -n 's/.*inserted \([0-9]*\), on the dish \([0-9]*\), fell off the dish \([0-9]*\) (left the box) + \([0-9]*\) (falling).*/\1 \2 \3 \4/p' <<< "$line")
if [ -n "$inserted" ] && [ "$inserted" -gt 20 ] && [ "$inserted" -eq $((ondish + left + falling)) ]; then
    echo "PASS account: inserted $inserted = $ondish on the dish + $left left + $falling falling"
else
    echo "FAIL account: '$line'"; status=1
fi
if awk 'NR > 9 { r = $6; if ($3 < 0.99 * r || $4 < 0.99 * r || $5 < 0.99 * r) bad++; n++ }
        END { printf "%s walls and dish: %d of %d particles closer than 0.99 r\n", bad ? "FAIL" : "PASS", bad, n; exit bad > 0 }' pile/particles.dump
then :; else status=1; fi

expect() {   # expect LABEL TEXT [-var NAME VALUE ...]
    local label=$1 text=$2; shift 2
    local rc=0
    run "$label" "$@" || rc=$?
    local first
    first=$(grep -a -m1 'ERROR' "$label.log" || true)
    if [ "$rc" -ne 0 ] && grep -q "$text" <<< "$first"; then
        echo "PASS $label: $first"
    else
        echo "FAIL $label (exit $rc): $first"; status=1
    fi
}
expect rdish "ERROR: in.repose: rdish" -var rdish 0
expect vin "ERROR: in.repose: vin" -var vin 0
expect massrate "ERROR: in.repose: massrate" -var massrate -1e-6
[ "$status" -eq 0 ] && echo "repose_smoke: all checks passed" || echo "repose_smoke: FAILED"
exit "$status"
