#!/usr/bin/env bash
# The graded mesh (surface-bridge voxelise --uniform-band) as blockMesh
# builds it is the lattice the bridge voxelised on, its uniform band is the
# uniform mesh's cells, and it holds the uniform mesh's metal.
#
# 300 non-overlapping spheres of 20-45 um on a floor at 0 in a window from
# -150 to 300 um, voxelised once on uniform 10 um cells and once graded
# (uniform from -60 to 200 um; 1.5 expansion, at most 40 um cells). Asserted:
# checkMesh passes; every cell's centre and volume (OpenFOAM's
# writeCellCentres, writeCellVolumes) are those of its lattice cell in the
# bridge's zNodes, in the bridge's cell order (1e-9 of a cell); the band's
# cells are the uniform mesh's (centres within 1e-12 m) with the uniform
# mesh's alpha.metal to the digit; the graded cells are all metal below the
# floor and all gas above the spheres; and OpenFOAM's volIntegrate of
# alpha.metal on both meshes agrees to 1e-12 (round-off: the band and the
# pure cells carry the same metal exactly).
set -euo pipefail
bridge=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# The Python below reads the files through this bridge (pbf_study.bridge).
export PBF_BUILD_DIR=$(cd "$(dirname "$bridge")/.." && pwd)
source "$here/../../etc/bashrc"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 "$here/../tools/make_sphere_pack.py" --out "$work/pack.dump" --count 300 \
    --box 25e-6 575e-6 0 300e-6 25e-6 150e-6 --periodic-y --seed 5 > /dev/null
common=(--dump "$work/pack.dump" --bounds 0 600e-6 0 300e-6 -150e-6 300e-6 --floor-height 0 --periodic y)
"$bridge" voxelise "${common[@]}" --out "$work/uniform" > /dev/null
"$bridge" voxelise "${common[@]}" --out "$work/graded" \
    --uniform-band -60e-6 200e-6 --expansion-ratio 1.5 --max-cell-size 40e-6 > /dev/null

for mesh in uniform graded; do
    (
        cd "$work/$mesh"
        blockMesh > log.blockMesh 2>&1 || { cat log.blockMesh; exit 1; }
        checkMesh > log.checkMesh 2>&1 || { cat log.checkMesh; exit 1; }
        grep -q '^Mesh OK' log.checkMesh || { cat log.checkMesh; echo "$mesh: checkMesh did not pass"; exit 1; }
        postProcess -func writeCellCentres > log.centres 2>&1 || { cat log.centres; exit 1; }
        postProcess -func writeCellVolumes > log.volumes 2>&1 || { cat log.volumes; exit 1; }
        postProcess -func metalVolume > log.metalVolume 2>&1 || { cat log.metalVolume; exit 1; }
    )
done

python3 - "$work" <<'PY'
import os
import sys

sys.path.insert(0, os.path.join(os.environ["PBF_ROOT"], "workflow"))
from pbf_study.bridge import read_dictionary  # noqa: E402
from pbf_study.foam_fields import read_internal_field  # noqa: E402

work = sys.argv[1]
h = 10e-6


def internal_field(case, name):
    return read_internal_field(os.path.join(work, case, "0", name))


def summary_list(case, key):
    return [float(v) for v in read_dictionary(os.path.join(work, case, "constant", "voxeliseSummary"))[key]
            .strip("()").split()]


def integral(case):
    rows = [line.split() for line in open(os.path.join(work, case, "postProcessing", "metalVolume", "0",
                                                       "volFieldValue.dat")) if not line.startswith("#")]
    return float(rows[-1][1])


nx, ny = 60, 30
z = summary_list("graded", "zNodes")
failures = []
for case, nodes in (("uniform", [-150e-6 + k * h for k in range(46)]), ("graded", z)):
    cx, cy, cz, volume = (internal_field(case, n) for n in ("Cx", "Cy", "Cz", "V"))
    nz = len(nodes) - 1
    if len(cz) != nx * ny * nz:
        failures.append("%s: %d cells, the lattice has %d x %d x %d" % (case, len(cz), nx, ny, nz))
        continue
    worst = 0.0
    for cell in range(len(cz)):
        i, j, k = cell % nx, (cell // nx) % ny, cell // (nx * ny)
        dz = nodes[k + 1] - nodes[k]
        worst = max(worst, abs(cx[cell] - (i + 0.5) * h) / h, abs(cy[cell] - (j + 0.5) * h) / h,
                    abs(cz[cell] - 0.5 * (nodes[k] + nodes[k + 1])) / dz, abs(volume[cell] / (h * h * dz) - 1))
    print("%s: %d x %d x %d cells; largest deviation of a centre or volume from its lattice cell: %.2e of the "
          "cell" % (case, nx, ny, nz, worst))
    if worst > 1e-9:
        failures.append("%s: a cell is off its lattice cell by %.2e of a cell" % (case, worst))

graded_z = internal_field("graded", "Cz")
uniform_z = internal_field("uniform", "Cz")
alpha_u, alpha_g = internal_field("uniform", "alpha.metal"), internal_field("graded", "alpha.metal")
layer = nx * ny
band = [k for k in range(len(z) - 1) if -60e-6 - 1e-12 <= z[k] and z[k + 1] <= 200e-6 + 1e-12]
if len(band) != 26 or any(abs(z[k + 1] - z[k] - h) > 1e-15 for k in band):
    failures.append("the band from -60 to 200 um is not 26 cells of 10 um: %d layers" % len(band))
band_error, pure_error = 0.0, 0.0
for k in range(len(z) - 1):
    ku = round((z[k] + 150e-6) / h)
    for cell in range(layer):
        if k in band:
            band_error = max(band_error, abs(graded_z[k * layer + cell] - uniform_z[ku * layer + cell]))
            if alpha_g[k * layer + cell] != alpha_u[ku * layer + cell]:
                failures.append("band layer %d, cell %d: alpha.metal %r, uniform %r"
                                % (k, cell, alpha_g[k * layer + cell], alpha_u[ku * layer + cell]))
                break
        else:
            pure_error = max(pure_error, abs(alpha_g[k * layer + cell] - (1.0 if z[k] < 0 else 0.0)))
print("band: %d layers of 10 um, centres within %.1e m of the uniform mesh's, alpha.metal equal; graded cells' "
      "alpha.metal off pure by %.1e" % (len(band), band_error, pure_error))
if band_error > 1e-12 or pure_error != 0.0:
    failures.append("band centres off by %.1e m or graded cells not pure (%.1e)" % (band_error, pure_error))

vu, vg = integral("uniform"), integral("graded")
print("volIntegrate(alpha.metal): uniform %.17g, graded %.17g m^3, relative difference %.1e (tolerance 1e-12)"
      % (vu, vg, vg / vu - 1))
if abs(vg / vu - 1) > 1e-12:
    failures.append("the graded mesh's metal volume differs by %.1e" % (vg / vu - 1))
print("\n".join(failures) or "graded lattice: all checks passed")
sys.exit(1 if failures else 0)
PY
