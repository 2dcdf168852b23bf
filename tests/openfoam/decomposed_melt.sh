#!/usr/bin/env bash
# A powder layer melted with all the physics of cases/templates/single-layer-melt
# (its constant/ and system/: capillary and Marangoni forces, recoil,
# evaporation, radiation and convection, binary output) on one rank and
# decomposed on two (decomposePar, mpirun -np 2, reconstructPar), as the
# study runs its layers (issue 5, item 5). The two must give the same
# melt-pool figures within 1 %: the ranks solve the same equations, and
# what differs is the order of sums and the preconditioner's blocks, a
# round-off difference (converged to the solvers' 1e-9 tolerances) that a
# decomposition bug (a processor face left out of a smoothing pass, a
# curvature or a reduction) would turn into a different pool.
#
# Reduced from the specification's settings so that it runs in CI: 40
# particles on a 0.4 x 0.2 mm plate (y periodic), 20 um cells, two
# bidirectional 0.2 mm tracks at 120 W (the quick study's power for this
# plate), 0.6 m/s, cooled to 1.2 ms. The two ranks are x slabs cut at
# x = 0.2 mm, the middle of both tracks, so each pool crosses the
# processor boundary. About a minute on one core.
# It solves the pressure on the whole mesh (the template's flowRegion
# removed), and converges the first pressure corrector as well as the last (the
# template's relTol 0.05 leaves a first pressure that depends on GAMG's
# agglomeration, so on the decomposition: 1 and 2 ranks 4-7 % apart in G, R
# and the solidification events). It runs without the template's
# isotropic compression (icAlpha 0; cAlpha 1
# stays) and without its residue clean-up (gatherResidue no): with either
# the melt amplifies round-off so fast that track 1's pool is already
# another realisation, and 1 % would measure the chaos, not the
# decomposition. With icAlpha 1 the largest alpha difference of the two
# decompositions is 2e-9 at 50 us, 1e-4 at 200 us, the whole fraction by
# 400 us (without it 4e-8 at 100 us, 1e-4 at 400 us). With the clean-up
# (its moves are all-or-nothing at alpha 0.5 and the molten temperature),
# one rank against one rank with the power 1e-6 higher: track 1's R -7.3 %,
# cooling rate -4.8 %, track 2's solidification events +16 %; one against
# two ranks within that spread (track 1's R -1.6 %, cooling rate -5.9 %,
# track 2's events +7.1 %). icAlpha is
# OpenFOAM's own compression flux (VoF/alphaEqn.H), and the clean-up's
# moves across processor faces are checked cell by cell by
# verification.residue_gathering; what this test guards, the exchanges of
# the solver and its other models across processor faces, is the same with
# and without them.
# Checks, per track: length, width, depth and peak temperature of the
# melt pool (meltPoolDimensions), number of solidification events and
# mean G, R and cooling rate (solidificationConditions) within 1 %; the
# energy balance closes within 2 % and the metal mass within 1e-6 on both;
# the metal dispersion of the voxelised fields is the same on both (1e-9).
# PBF_KEEP=1 keeps the work directory (its path is printed) to look at.
set -euo pipefail
root=$1 bridge=$2
source "$root/etc/bashrc"
set +u
work=$(mktemp -d)
trap '[ -n "${PBF_KEEP-}" ] && echo "kept $work" || rm -rf "$work"' EXIT
cd "$work"
source "$root/tests/openfoam/template_melt_case.sh"
make_template_melt_case serial "$root" "$bridge"
# The whole-mesh pressure: the flow region's membership is a threshold
# (flowRegion.H), which round-off can tip at a rebuild, and the melt
# amplifies that like any perturbation; solver.flow_region checks the
# region on 1 and 2 ranks against this solve, step by step.
foamDictionary -entry PIMPLE/flowRegion -remove serial/system/fvSolution > /dev/null
cp -r serial decomposed

(cd serial && meltPoolFoam > log.meltPoolFoam 2>&1) || { tail -n 30 serial/log.meltPoolFoam; exit 1; }
(cd decomposed && decomposePar > log.decomposePar 2>&1 \
    && mpirun -np 2 meltPoolFoam -parallel > log.meltPoolFoam 2>&1 \
    && reconstructPar -latestTime > log.reconstructPar 2>&1) \
    || { tail -n 30 decomposed/log.*; exit 1; }
grep -q "^nProcs : 2" decomposed/log.meltPoolFoam || { echo "decomposed run was not on 2 ranks"; exit 1; }

python3 - << 'PY'
import csv, sys
status = 0
def rows(case, fo, name):
    with open("%s/postProcessing/%s/0/%s" % (case, fo, name)) as f:
        return list(csv.DictReader(f))
def check(ok, what):
    global status
    print("%-4s %s" % ("ok" if ok else "FAIL", what))
    status |= not ok
for fo, columns in (("meltPoolDimensions", ("length_m", "width_m", "depth_m", "peakTemperature_K")),
                    ("solidificationConditions", ("events", "G_mean", "R_mean", "coolingRate_mean"))):
    one, two = rows("serial", fo, "tracks.csv"), rows("decomposed", fo, "tracks.csv")
    check(len(one) == len(two) == 2, "%s: %d and %d tracks (2 expected)" % (fo, len(one), len(two)))
    for a, b in zip(one, two):
        for c in columns:
            x, y = float(a[c]), float(b[c])
            check(x > 0 and abs(y / x - 1) <= 0.01,
                  "track %s %-18s 1 rank %.6g  2 ranks %.6g  (%+.2e)" % (a["track"], c, x, y, y / x - 1 if x else float("nan")))
# The fields as voxelised, measured on 1 and 2 ranks: the same figures but
# the order of the sums (1e-9), the detached metal too, which looks for
# metal neighbours across the processor patch and the cyclic y.
one, two = rows("serial", "metalDispersion", "metalDispersion.csv")[0], \
    rows("decomposed", "metalDispersion", "metalDispersion.csv")[0]
for c in ("gasVolume_m3", "interfaceVolume_m3", "metalVolume_m3", "detachedMetal_m3"):
    x, y = float(one[c]), float(two[c])
    check(x > 0 and abs(y / x - 1) <= 1e-9, "start %-18s 1 rank %.10g  2 ranks %.10g" % (c, x, y))
for case in ("serial", "decomposed"):
    last = rows(case, "energyBalance", "energyBalance.csv")[-1]
    check(abs(float(last["relativeImbalance"])) < 0.02, "%s: energy imbalance %s of the absorbed energy" % (case, last["relativeImbalance"]))
    check(abs(float(last["relativeMetalMassChange"])) < 1e-6, "%s: metal mass change %s" % (case, last["relativeMetalMassChange"]))
print("decomposed_melt: all checks passed" if status == 0 else "decomposed_melt: FAILED")
sys.exit(status)
PY
