#!/usr/bin/env bash
# Bad input to meltPoolFoam stops it with an OpenFOAM FatalError that names
# the dictionary, entry, file or time, a non-zero exit, and (for a run that
# diverges) the last good time still on disk. The messages are matched as
# grep regular expressions.
#     solver_bad_input.sh PROJECT_ROOT BUILD_DIR
set -uo pipefail
export PBF_ROOT=$1 PBF_BUILD_DIR=$2
source "$PBF_ROOT/etc/bashrc" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# fresh NAME CASE: a clean, meshed copy of a verification case.
fresh() {
    rm -rf "$work/$1"
    cp -r "$PBF_ROOT/cases/verification/$2" "$work/$1"
    (cd "$work/$1" && ./Allclean && cp -r 0.orig 0 && blockMesh \
        && { [ ! -f system/setFieldsDict ] || setFields; } \
        && { [ ! -f system/setAlphaFieldDict ] || setAlphaField; }) \
        > "$work/$1.prepare.log" 2>&1 || { echo "FAIL $1: could not prepare the case"; tail "$work/$1.prepare.log"; }
}

# expect_fatal NAME TEXT: meltPoolFoam in $work/NAME must fail and say TEXT.
expect_fatal() {
    local log="$work/$1/log.meltPoolFoam"
    if (cd "$work/$1" && meltPoolFoam > "$log" 2>&1); then
        echo "FAIL $1: exit status 0"; failures=$((failures + 1)); return 1
    fi
    if ! grep -q "FOAM FATAL" "$log" || ! grep -q -- "$2" "$log"; then
        echo "FAIL $1: no FatalError saying '$2':"; tail -n 20 "$log"; failures=$((failures + 1)); return 1
    fi
    echo "ok   $1: $(grep -m1 -- "$2" "$log" | sed 's/^ *//')"
}

fresh missing-entry stefan-melting
foamDictionary -entry metal/latentHeat -remove "$work/missing-entry/constant/transportProperties" > /dev/null
expect_fatal missing-entry "latentHeat"

fresh malformed-path laser-track
printf '1 0.15e-3 0 0 0 0\n0 0.65e-3 0 zero 150 0.5\n' > "$work/malformed-path/constant/scanPath"
expect_fatal malformed-path "line 2"

fresh path-outside laser-track
printf '1 0.15e-3 0 0 0 0\n0 1.65e-3 0 0 150 0.5\n' > "$work/path-outside/constant/scanPath"
expect_fatal path-outside "outside the mesh"

fresh missing-path laser-track
rm "$work/missing-path/constant/scanPath"
expect_fatal missing-path "Cannot open scan-path file"

fresh unknown-courant-cells laser-track
foamDictionary -entry courantCells -add gas "$work/unknown-courant-cells/system/controlDict" > /dev/null
expect_fatal unknown-courant-cells "courantCells gas: expected all"

fresh flow-region-margin laser-track
foamDictionary -entry PIMPLE/flowRegion -add "{ margin 0; }" "$work/flow-region-margin/system/fvSolution" > /dev/null
expect_fatal flow-region-margin "flowRegion: margin 0 and rebuildInterval 100 must both be at least 1"

# The laser: an unknown model, a missing absorptivity, an unknown absorption model, a beam direction
# off the mesh axes and a mesh that is not a Cartesian lattice for the column-marching model.
fresh unknown-laser laser-track
foamDictionary -entry heatSource -set surfaceGauss "$work/unknown-laser/constant/heatSourceProperties" > /dev/null
expect_fatal unknown-laser "Unknown heatSource type surfaceGauss"

fresh missing-absorptivity laser-track
foamDictionary -entry absorptivity -remove "$work/missing-absorptivity/constant/heatSourceProperties" > /dev/null
expect_fatal missing-absorptivity "Entry 'absorptivity' not found in dictionary .*heatSourceProperties"
fresh unknown-absorption laser-track
foamDictionary -entry absorption -set fresnel "$work/unknown-absorption/constant/heatSourceProperties" > /dev/null
expect_fatal unknown-absorption "Unknown absorption type fresnel"

# firstHitGaussian on the laser-track case: its coefficients under the new name.
first_hit() {
    local dict="$work/$1/constant/heatSourceProperties"
    sed -i 's/surfaceGaussian/firstHitGaussian/' "$dict"
}
fresh oblique-beam laser-track
first_hit oblique-beam
foamDictionary -entry firstHitGaussianCoeffs/direction -set "(0.1 0 -1)" "$work/oblique-beam/constant/heatSourceProperties" > /dev/null
expect_fatal oblique-beam "Entry 'direction' .* in .*heatSourceProperties.* must lie along an axis of the mesh"

# The beam's columns on a mesh that is not a Cartesian lattice (turned 5
# degrees about z: its cells are not axis-aligned; graded cells are fine).
rm -rf "$work/rotated-laser"
cp -r "$PBF_ROOT/cases/verification/laser-track" "$work/rotated-laser"
first_hit rotated-laser
(cd "$work/rotated-laser" && ./Allclean && cp -r 0.orig 0 && blockMesh && transformPoints -rollPitchYaw '(0 0 5)' \
    && setFields) > "$work/rotated-laser.prepare.log" 2>&1 \
    || { echo "FAIL rotated-laser: could not prepare the case"; tail "$work/rotated-laser.prepare.log"; }
expect_fatal rotated-laser "Entry 'heatSource firstHitGaussian' in .*heatSourceProperties.* needs a Cartesian lattice mesh"

# override_metal NAME ENTRY...: repeat entries after the material file's
# #include in the metal's sub-dictionary (the later entry wins).
override_metal() {
    local dict="$work/$1/constant/transportProperties"
    shift
    sed -i "s|^\(metal *{ *#include \"[^\"]*\"\)|\1 $*|" "$dict"
    grep -q "^metal.*$1" "$dict" || echo "FAIL could not override the metal in $dict"
}

# Surface tension: a table that does not reach down to the solidus (checked
# at the start), and one that a liquid surface outgrows (checked each step).
fresh sigma-from-above static-droplet
override_metal sigma-from-above "surfaceTension table ((2100 1.5) (4000 1.1));"
expect_fatal sigma-from-above "Entry 'surfaceTension' in .* covers 2100 .. 4000 K"

fresh sigma-too-short static-droplet
override_metal sigma-too-short "surfaceTension table ((1990 1.53) (2050 1.52));"
expect_fatal sigma-too-short "K at time .* above the range 1990 .. 2050 K of entry 'surfaceTension'"

# The mixture's own surface tension must stay 0 (it would count twice).
fresh sigma-twice static-droplet
foamDictionary -entry sigma -set 1.5 "$work/sigma-twice/constant/transportProperties" > /dev/null
expect_fatal sigma-twice "Entry 'sigma' of .* must be 0"

# The height-function curvature on a mesh that is not a Cartesian lattice
# (the top's x0 edge moved in by the depth: slanted cells), and an unknown
# curvature method.
rm -rf "$work/slanted-mesh"
cp -r "$PBF_ROOT/cases/verification/static-droplet" "$work/slanted-mesh"
sed -i 's/(0 0 \$width) (\$width 0 \$width) (\$width \$depth \$width) (0 \$depth \$width)/($depth 0 $width) ($width 0 $width) ($width $depth $width) ($depth $depth $width)/' \
    "$work/slanted-mesh/system/blockMeshDict"
(cd "$work/slanted-mesh" && ./Allclean && cp -r 0.orig 0 && blockMesh && setAlphaField) > "$work/slanted-mesh.prepare.log" 2>&1 \
    || { echo "FAIL slanted-mesh: could not prepare the case"; tail "$work/slanted-mesh.prepare.log"; }
expect_fatal slanted-mesh "Entry 'curvature heightFunction' in .*surfaceProperties.* needs a Cartesian lattice mesh"

fresh unknown-curvature static-droplet
foamDictionary -entry forces/surfaceTension/curvature -set heightFunktion "$work/unknown-curvature/constant/surfaceProperties" > /dev/null
expect_fatal unknown-curvature "Unknown curvature type heightFunktion"

# Evaporation constants: negative, out of range, missing.
fresh negative-recoil recoil-pressure
override_metal negative-recoil "recoilCoefficient -0.54;"
expect_fatal negative-recoil "Entry 'recoilCoefficient' is -0.54"

fresh evaporation-above-one recoil-pressure
override_metal evaporation-above-one "evaporationCoefficient 1.2;"
expect_fatal evaporation-above-one "Entry 'evaporationCoefficient' is 1.2 .* must be in (0, 1]"

# The heat losses' view of the surroundings must be a mesh axis.
fresh oblique-view laser-track
foamDictionary -entry heatLosses/visibleFrom -add "(0 1 1)" "$work/oblique-view/constant/surfaceProperties" > /dev/null
expect_fatal oblique-view "Entry 'visibleFrom' .* in .*surfaceProperties.* must lie along an axis of the mesh"

fresh missing-vaporisation laser-track
foamDictionary -entry metal/latentHeatVaporisation -remove "$work/missing-vaporisation/constant/transportProperties" > /dev/null
expect_fatal missing-vaporisation "Entry 'latentHeatVaporisation' not found"

# A keyhole below the bottom of the uniform cells: the study sets
# keyholeLimit there. Here the limit lies above the plate's surface, under
# a referenceHeight above it, so the first gas cell over the molten surface
# is a cavity past the limit.
fresh keyhole-limit laser-track
foamDictionary -entry functions/meltPoolDimensions/referenceHeight -set 2e-5 "$work/keyhole-limit/system/controlDict" > /dev/null
foamDictionary -entry functions/meltPoolDimensions/keyholeLimit -set 1e-5 "$work/keyhole-limit/system/controlDict" > /dev/null
expect_fatal keyhole-limit "the keyhole reaches z = .* m below referenceHeight 2e-05, past keyholeLimit 1e-05 m"

# A run whose temperature runs away: stops at the first bad step, and the
# last time on disk is a good one.
fresh diverging laser-track
foamDictionary -entry maxTemperature -set 2500 "$work/diverging/system/controlDict" > /dev/null
foamDictionary -entry writeControl -set timeStep "$work/diverging/system/controlDict" > /dev/null
foamDictionary -entry writeInterval -set 1 "$work/diverging/system/controlDict" > /dev/null
if expect_fatal diverging "Temperature out of bounds at time"; then
    last=$(cd "$work/diverging" && foamListTimes -latestTime 2>/dev/null | tail -n 1)
    peak=$(python3 - "$work/diverging/$last/T" <<'PY'
import os, sys
sys.path.insert(0, os.path.join(os.environ["PBF_ROOT"], "workflow"))
from pbf_study.foam_fields import read_internal_field
print(max(read_internal_field(sys.argv[1])))
PY
)
    if [ -n "$last" ] && [ "$last" != 0 ] && awk -v p="$peak" 'BEGIN {exit !(p < 2500)}'; then
        echo "ok   diverging: last time on disk $last has peak T $peak K < maxTemperature 2500 K"
    else
        echo "FAIL diverging: last time on disk '$last', peak T '$peak'"; failures=$((failures + 1))
    fi
fi

echo "$failures failure(s)"
[ "$failures" -eq 0 ]
