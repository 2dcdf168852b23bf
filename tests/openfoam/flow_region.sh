#!/usr/bin/env bash
# The flow (metal fraction, momentum, pressure) solved on the flow region
# (fvSolution PIMPLE flowRegion,
# openfoam-solver/src/meltPoolModels/flowRegion) against the whole-mesh
# solve, step by step, on 1 and 2 ranks. The melt of decomposed_melt.sh
# (template_melt_case.sh) runs with the whole-mesh pressure to 0.4 ms (the
# turn-around after track 1: a liquid pool, gas moving over it, solid
# powder and plate); from that state four runs go on for 30 us (about 15
# steps): the whole-mesh pressure and the region, each on 1 rank and on 2
# ranks (two x slabs cut through the pool), the region rebuilt every 4
# steps. Checks at 0.43 ms:
# - region against whole mesh: the largest velocity difference within 1e-3
#   of the largest speed, metal fraction within 1e-4, temperature within
#   1e-4 of its largest value. What differs is the solid beyond the
#   region's margin: in the whole-mesh solve it passes the small flux of
#   its Carman-Kozeny mobility (about 1/800 of the liquid's), in the region
#   none. Measured on the default study's layer: 7.9e-4 m/s of 11 m/s after
#   one step (7e-5), 5.5e-4 with a margin of 8 (docs/performance.md).
# - the region on 2 ranks against 1: no more apart than 3 times the
#   whole-mesh solve's 2 ranks from its 1 (the pressure solver's tolerance,
#   1e-7, leaves differences of order 1e-6 of the largest speed between
#   decompositions; a processor face mishandled by the region would move
#   the flow beside it by far more);
# - outside the region the solid rests: zero velocity in every cell of
#   metal at rest farther than the margin from any cell that can move;
# - the metal volume (the cells are all alike: the sum of the metal
#   fraction) within 1e-9 of its value at 0.4 ms in every run (the
#   whole-mesh solve changes it by -8e-11 in these steps on 1 rank and by
#   -1e-11 on 2, the region by -1.9e-10 and -1e-11).
# PBF_KEEP=1 keeps the work directory (its path is printed) to look at.
set -euo pipefail
root=$1 bridge=$2
source "$root/etc/bashrc"
set +u
work=$(mktemp -d)
trap '[ -n "${PBF_KEEP-}" ] && echo "kept $work" || rm -rf "$work"' EXIT
cd "$work"
source "$root/tests/openfoam/template_melt_case.sh"
make_template_melt_case start "$root" "$bridge"
foamDictionary -entry PIMPLE/flowRegion/margin -value start/system/fvSolution > /dev/null \
    || { echo "the template's fvSolution has no PIMPLE/flowRegion/margin"; exit 1; }
cp -r start wholeMesh
foamDictionary -entry PIMPLE/flowRegion -remove wholeMesh/system/fvSolution > /dev/null
# rebuilt every 4 steps here, so that the runs below rebuild it 3-4 times
foamDictionary -entry PIMPLE/flowRegion/rebuildInterval -set 4 start/system/fvSolution > /dev/null
foamDictionary wholeMesh/system/controlDict -entry endTime -set 4e-4 > /dev/null
(cd wholeMesh && meltPoolFoam > log.warmUp 2>&1) || { tail -n 30 wholeMesh/log.warmUp; exit 1; }

warm=$(foamListTimes -case wholeMesh -latestTime | tail -n 1)
for case in region regionDecomposed wholeMeshDecomposed; do
    cp -r start $case
    cp -r wholeMesh/$warm wholeMesh/postProcessing $case/
done
foamDictionary -entry PIMPLE/flowRegion -remove wholeMeshDecomposed/system/fvSolution > /dev/null
for case in wholeMesh region regionDecomposed wholeMeshDecomposed; do
    foamDictionary $case/system/controlDict -entry endTime -set 4.3e-4 > /dev/null
    foamDictionary $case/system/controlDict -entry writeInterval -set 1e-5 > /dev/null
done
(cd wholeMesh && meltPoolFoam > log.meltPoolFoam 2>&1) || { tail -n 30 wholeMesh/log.meltPoolFoam; exit 1; }
(cd region && meltPoolFoam > log.meltPoolFoam 2>&1) || { tail -n 30 region/log.meltPoolFoam; exit 1; }
for case in regionDecomposed wholeMeshDecomposed; do
    (cd $case && decomposePar -time "0,$warm" > log.decomposePar 2>&1 \
        && mpirun -np 2 meltPoolFoam -parallel > log.meltPoolFoam 2>&1 \
        && reconstructPar -latestTime > log.reconstructPar 2>&1) \
        || { tail -n 30 $case/log.*; exit 1; }
    grep -q "^nProcs : 2" $case/log.meltPoolFoam || { echo "$case: the run was not on 2 ranks"; exit 1; }
done
for case in region regionDecomposed; do
    builds=$(grep -c "^Flow region at" $case/log.meltPoolFoam || true)
    [ "$builds" -ge 3 ] || { echo "$case: the flow region was built $builds times (3 or more expected)"; exit 1; }
    echo "     $case: the flow region built $builds times"
done
for case in wholeMesh wholeMeshDecomposed; do
    grep -q "^Flow region at" $case/log.meltPoolFoam && { echo "$case built a flow region"; exit 1; }
done
margin=$(foamDictionary -entry PIMPLE/flowRegion/margin -value start/system/fvSolution)

/usr/bin/python3 - "$root" "$margin" "$warm" << 'PY'
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(sys.argv[1], "workflow"))
from pbf_study.foam_fields import read_internal_field  # noqa: E402
margin = int(sys.argv[2])
warm = sys.argv[3]
status = 0
def check(ok, what):
    global status
    print("%-4s %s" % ("ok" if ok else "FAIL", what))
    status |= not ok
def field(case, name, time="0.00043"):
    return np.array(read_internal_field("%s/%s/%s" % (case, time, name)))
shape = (15, 10, 20)  # z, y, x: the 20 um lattice of template_melt_case.sh
runs = {case: {name: field(case, name) for name in ("U", "alpha.metal", "T", "liquidFraction")}
        for case in ("wholeMesh", "region", "regionDecomposed", "wholeMeshDecomposed")}
speed = np.linalg.norm(runs["wholeMesh"]["U"], axis=1).max()
check(speed > 0.01, "the flow at 0.43 ms: largest speed %.3g m/s" % speed)
Tmax = runs["wholeMesh"]["T"].max()
def differences(a, b):
    return (np.linalg.norm(runs[a]["U"] - runs[b]["U"], axis=1).max()/speed,
            np.abs(runs[a]["alpha.metal"] - runs[b]["alpha.metal"]).max(),
            np.abs(runs[a]["T"] - runs[b]["T"]).max()/Tmax)
def compare(a, b, label, tolerances):
    for what, d, tol in zip(("velocity (of the largest speed)", "metal fraction", "temperature (of the largest)"),
                            differences(a, b), tolerances):
        check(d <= tol, "%s: %s difference %.2e (%.1e allowed)" % (label, what, d, tol))
compare("wholeMesh", "region", "region, 1 rank, against the whole mesh", (1e-3, 1e-4, 1e-4))
wholeMeshDecomposition = differences("wholeMesh", "wholeMeshDecomposed")
print("     the whole mesh, 2 ranks against 1: velocity %.2e, metal fraction %.2e, temperature %.2e" % wholeMeshDecomposition)
compare("region", "regionDecomposed", "region, 2 ranks, against 1 rank",
        [3*max(d, 1e-12) for d in wholeMeshDecomposition])
for case in ("region", "regionDecomposed"):
    alpha = runs[case]["alpha.metal"].reshape(shape)
    moving = (alpha < 1 - 1e-3) | (runs[case]["liquidFraction"].reshape(shape) > 0)
    near = moving.copy()
    for layer in range(margin):  # grow by a face layer: x and z walls, y periodic
        grown = near.copy()
        for axis in range(3):
            for step in (1, -1):
                shifted = np.roll(near, step, axis=axis)
                if axis != 1:
                    edge = [slice(None)]*3
                    edge[axis] = 0 if step == 1 else -1
                    shifted[tuple(edge)] = False
                grown |= shifted
        near = grown
    far = ~near
    still = np.linalg.norm(runs[case]["U"], axis=1).reshape(shape)[far]
    check(far.sum() > 0 and still.max() == 0,
          "%s: %d cells of metal at rest beyond the margin, largest speed %.3g m/s (0 expected)" % (case, far.sum(), still.max() if far.sum() else float("nan")))
start = field("wholeMesh", "alpha.metal", warm).sum()
for case in runs:
    change = runs[case]["alpha.metal"].sum()/start - 1
    check(abs(change) < 1e-9, "%s: metal volume change from %s s %.2e" % (case, warm, change))
print("flow_region: all checks passed" if status == 0 else "flow_region: FAILED")
sys.exit(status)
PY
