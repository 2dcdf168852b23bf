# Sourced by solver tests: make_template_melt_case DIR ROOT BRIDGE makes in DIR
# the reduced powder-layer melt of cases/templates/single-layer-melt that
# decomposed_melt.sh describes (40 particles on a 0.4 x 0.2 mm plate, y
# periodic, 20 um cells, two bidirectional 0.2 mm tracks at 120 W and
# 0.6 m/s to 1.2 ms, writes every 0.4 ms; both pressure correctors
# converged, icAlpha 0, no residue clean-up), with a decomposeParDict of two
# x slabs cut at x = 0.2 mm, the middle of both tracks, and its mesh.
make_template_melt_case() {
    local dir=$1 root=$2 bridge=$3
    local settings="$root/cases/templates/single-layer-melt"
    python3 "$root/tests/tools/make_sphere_pack.py" --out "$dir.pack.dump" --count 40 \
        --box 20e-6 380e-6 0 200e-6 10e-6 40e-6 --periodic-y --seed 11 > /dev/null
    "$bridge" voxelise --dump "$dir.pack.dump" --out "$dir" --bounds 0 400e-6 0 200e-6 -200e-6 100e-6 \
        --cell-size 2e-5 --floor-height 0 --periodic y --temperature 298 > "$dir.log.voxelise"
    cp -r "$settings/constant" "$settings/system" "$dir/"
    cp "$settings/0.orig/U" "$settings/0.orig/p_rgh" "$dir/0/"
    foamDictionary -entry 'solvers/"alpha.metal.*"/icAlpha' -set 0 "$dir/system/fvSolution" > /dev/null
    foamDictionary -entry 'solvers/"alpha.metal.*"/gatherResidue' -set no "$dir/system/fvSolution" > /dev/null
    foamDictionary -entry solvers/p_rgh/relTol -set 0 "$dir/system/fvSolution" > /dev/null
    foamDictionary -entry boundaryField/zMin -set "{ type fixedValue; value uniform 298; }" "$dir/0/T" > /dev/null
    "$root/openfoam-solver/tools/makeScanPath" --start 100e-6 50e-6 0 --length 200e-6 --hatch 100e-6 \
        --tracks 2 --power 120 --speed 0.6 --turnaround 1e-4 --out "$dir/constant/scanPath" > /dev/null
    foamDictionary "$dir/system/controlDict" -entry endTime -set 1.2e-3 > /dev/null
    foamDictionary "$dir/system/controlDict" -entry writeInterval -set 4e-4 > /dev/null
    cat > "$dir/system/decomposeParDict" << 'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (2 1 1); }
DICT
    (cd "$dir" && blockMesh > log.blockMesh 2>&1) || { tail -n 20 "$dir/log.blockMesh"; return 1; }
}
