#!/usr/bin/env bash
# LIGGGHTS accepts the solidified surface `surface-bridge sample` writes as
# the floor of the next raking: a rough surface (caps up to 40 um high,
# tests/tools/make_sampled_floor.sh) over the 0.4 x 0.48 mm platform of
# rake_smoke.sh, sampled at the default triangle budget, is raked over with
# rake_smoke.sh's checks (no particle lost before the blade moves, none
# below the floor surface under it, the bed scraped and at rest). The blade
# and the run-in floor are at the surface's highest point (zplat), so the
# blade clears the floor by the full gap and cannot squeeze a particle into
# it: a particle below the surface has gone through it.
#     rake_on_sampled_floor.sh PROJECT_ROOT SURFACE_BRIDGE
set -euo pipefail
root=$1 bridge=$2
source "$root/etc/bashrc"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bash "$root/tests/tools/make_sampled_floor.sh" "$bridge" "$work" 0.4e-3 0.48e-3
grep -E "^(meanHeight|maxHeight|Sa|stlTriangles) " "$work/sample/summary"
bash "$root/tests/liggghts/rake_smoke.sh" "$root" "$bridge" "$work/sample/floor.stl" \
    "$(awk '$1 == "maxHeight" {print $2}' "$work/sample/summary")"
