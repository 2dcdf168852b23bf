#!/usr/bin/env bash
# The bridge's reader of OpenFOAM files on fields that OpenFOAM itself wrote
# in binary: a 4 x 3 x 2 mesh with the patches of the bridge's cases (patch,
# cyclic, wall), fields with the patch conditions the studies' fields carry
# (fixedValue, zeroGradient, cyclic, calculated, inletOutlet,
# fixedFluxPressure, noSlip) and nonuniform values on the patches, written
# in ascii at 17 digits (with comments that hold the keywords) and converted
# to binary by foamFormatConvert. Checks, for each field, that the bridge
# (foam-dictionary) reads every cell and patch value exactly as written, and
# that voxelise --solid-below reads the binary alpha.metal of that case.
set -euo pipefail
bridge=$1
source "$(dirname "$0")/../../etc/bashrc"
set +u
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
mkdir -p case/system case/constant case/0.001

header() {   # header CLASS OBJECT
    printf 'FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n    object %s;\n}\n' "$1" "$2"
}
{
    header dictionary blockMeshDict
    cat <<'EOF'
vertices ((0 0 0) (4e-5 0 0) (4e-5 3e-5 0) (0 3e-5 0) (0 0 2e-5) (4e-5 0 2e-5) (4e-5 3e-5 2e-5) (0 3e-5 2e-5));
blocks (hex (0 1 2 3 4 5 6 7) (4 3 2) simpleGrading (1 1 1));
boundary
(
    xMin { type patch; faces ((0 4 7 3)); }
    xMax { type patch; faces ((2 6 5 1)); }
    yMin { type cyclic; neighbourPatch yMax; faces ((1 5 4 0)); }
    yMax { type cyclic; neighbourPatch yMin; faces ((3 7 6 2)); }
    zMin { type wall; faces ((0 3 2 1)); }
    zMax { type patch; faces ((4 5 6 7)); }
);
EOF
} > case/system/blockMeshDict
{
    header dictionary controlDict
    printf 'application meltPoolFoam;\nstartFrom latestTime;\nendTime 1;\ndeltaT 1;\nwriteControl timeStep;\n'
    printf 'writeInterval 1;\nwriteFormat binary;\nwritePrecision 17;\nwriteCompression off;\n'
} > case/system/controlDict
{
    header dictionary fvSchemes
    printf 'ddtSchemes {}\ngradSchemes {}\ndivSchemes {}\nlaplacianSchemes {}\ninterpolationSchemes {}\nsnGradSchemes {}\n'
} > case/system/fvSchemes
{ header dictionary fvSolution; } > case/system/fvSolution
blockMesh -case case > log.blockMesh 2>&1 || { cat log.blockMesh; exit 1; }

# The ascii fields and the values they hold (values.json), at 17 digits.
python3 - case/0.001 <<'PY'
import json, random, sys
random.seed(15)
faces = {"xMin": 6, "xMax": 6, "yMin": 8, "yMax": 8, "zMin": 12, "zMax": 12}
cells = 24
def scalars(n): return [random.uniform(-1, 1) * 10 ** random.randint(-12, 4) for _ in range(n)]
def vectors(n): return [scalars(3) for _ in range(n)]
def text(v): return "(%s)" % " ".join(map(text, v)) if isinstance(v, list) else repr(v)
def nonuniform(kind, v): return "nonuniform List<%s> %d%s" % (kind, len(v), text(v))
fields = {
    "alpha.metal": ("volScalarField", "scalar", {
        "xMin": {"type": "zeroGradient"}, "xMax": {"type": "zeroGradient"},
        "yMin": {"type": "cyclic"}, "yMax": {"type": "cyclic"},
        "zMin": {"type": "zeroGradient"},
        "zMax": {"type": "inletOutlet", "inletValue": "uniform 0", "value": scalars(faces["zMax"])}}),
    "T": ("volScalarField", "scalar", {
        "xMin": {"type": "fixedValue", "value": scalars(faces["xMin"])}, "xMax": {"type": "zeroGradient"},
        "yMin": {"type": "cyclic"}, "yMax": {"type": "cyclic"},
        "zMin": {"type": "fixedValue", "value": "uniform 298"},
        "zMax": {"type": "calculated", "value": scalars(faces["zMax"])}}),
    "p_rgh": ("volScalarField", "scalar", {
        "xMin": {"type": "fixedFluxPressure", "gradient": scalars(6), "value": scalars(6)},
        "xMax": {"type": "fixedFluxPressure", "gradient": "uniform 0", "value": "uniform 0"},
        "yMin": {"type": "cyclic"}, "yMax": {"type": "cyclic"},
        "zMin": {"type": "fixedFluxPressure", "gradient": scalars(12), "value": scalars(12)},
        "zMax": {"type": "calculated", "value": scalars(12)}}),
    "U": ("volVectorField", "vector", {
        "xMin": {"type": "noSlip"}, "xMax": {"type": "noSlip"},
        "yMin": {"type": "cyclic"}, "yMax": {"type": "cyclic"},
        "zMin": {"type": "noSlip"}, "zMax": {"type": "fixedValue", "value": vectors(12)}}),
}
expected = {}
for name, (cls, kind, patches) in fields.items():
    internal = vectors(cells) if kind == "vector" else scalars(cells)
    if name == "alpha.metal":
        internal = [min(1.0, abs(v)) for v in internal]
    lines = ["FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n    object %s;\n}" % (cls, name),
             "// internalField uniform 7;  (a comment that holds the keyword)",
             "dimensions [0 0 0 0 0 0 0];",
             "/* boundaryField { zMin { type fixedValue; value uniform 1; } } */",
             "internalField %s;" % nonuniform(kind, internal), "boundaryField\n{"]
    expected[name] = {"internalField": internal, "boundaryField": {}}
    for patch, entries in patches.items():
        body = " ".join("%s %s;" % (k, nonuniform(kind, v) if isinstance(v, list) else v) for k, v in entries.items())
        lines.append("    %s { %s }" % (patch, body))
        expected[name]["boundaryField"][patch] = entries
    lines.append("}")
    open("%s/%s" % (sys.argv[1], name), "w").write("\n".join(lines) + "\n")
json.dump(expected, open("values.json", "w"))
PY

foamFormatConvert -case case -time 0.001 > log.foamFormatConvert 2>&1 || { cat log.foamFormatConvert; exit 1; }

python3 - "$bridge" case/0.001 <<'PY'
import json, os, subprocess, sys
sys.path.insert(0, os.path.join(os.environ["PBF_ROOT"], "workflow"))
from pbf_study.foam_fields import parse_internal_field
from pbf_study.staging import StageError
bridge, directory = sys.argv[1:]
expected = json.load(open("values.json"))

def values(text):
    """Numbers of a list the bridge printed (nonuniform List<T> N(...)), vectors as lists."""
    if not text.startswith("nonuniform "):
        raise SystemExit("FAIL not a nonuniform list: " + text[:200])
    try:
        return [list(v) if isinstance(v, tuple) else v for v in parse_internal_field(text)]
    except StageError as error:
        raise SystemExit("FAIL %s" % error)

failures = 0
for name, fields in expected.items():
    raw = open("%s/%s" % (directory, name), "rb").read()
    if b"format      binary;" not in raw:
        raise SystemExit("FAIL %s: foamFormatConvert did not write it in binary" % name)
    read = subprocess.run([bridge, "foam-dictionary", "--file", "%s/%s" % (directory, name)],
                          capture_output=True, text=True)
    if read.returncode:
        print("FAIL %s: %s" % (name, read.stderr.strip())); failures += 1; continue
    entries = json.loads(read.stdout)
    checked = 0
    problems = []
    if values(entries["internalField"]) != fields["internalField"]:
        problems.append("internalField")
    checked += len(fields["internalField"])
    for patch, wanted in fields["boundaryField"].items():
        got = entries["boundaryField"][patch]
        for key, value in wanted.items():
            if isinstance(value, list):
                ok = values(got.get(key, "")) == value
                checked += len(value)
            else:
                ok = got.get(key) == value
            if not ok:
                problems.append("%s/%s" % (patch, key))
    if problems:
        print("FAIL %s: differs from what was written in %s" % (name, ", ".join(problems))); failures += 1
    else:
        print("ok   %s: binary, %d values exact (internalField and %d patches: %s)" % (
            name, checked, len(fields["boundaryField"]),
            ", ".join(sorted({p["type"] for p in fields["boundaryField"].values()}))))
sys.exit(failures)
PY

# The bridge's own use: voxelise --solid-below reads the binary alpha.metal
# of the latest time and writes it into the new case's 0/alpha.metal (ascii).
# It also reads what the melt started from (0/), to drop the residue the
# melt left: here the same field, so nothing is dropped.
cp -r case/0.001 case/0
printf 'bounds (0 4e-5 0 3e-5 0 2e-5);\ncellSize 1e-05;\n' > case/constant/voxeliseSummary
printf 'ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n0\nITEM: BOX BOUNDS pp pp pp\n0 4e-5\n0 3e-5\n0 2e-5\nITEM: ATOMS id type x y z radius\n' > empty.dump
"$bridge" voxelise --dump empty.dump --out next --bounds 0 4e-5 0 3e-5 0 4e-5 --cell-size 1e-5 \
    --periodic y --solid-below case > log.voxelise 2>&1 || { cat log.voxelise; exit 1; }
python3 - "$bridge" <<'PY'
import json, os, subprocess, sys
sys.path.insert(0, os.path.join(os.environ["PBF_ROOT"], "workflow"))
from pbf_study.foam_fields import parse_internal_field
from pbf_study.staging import StageError
read = subprocess.run([sys.argv[1], "foam-dictionary", "--file", "next/0/alpha.metal"],
                      capture_output=True, text=True, check=True)
internal = json.loads(read.stdout)["internalField"]
try:
    written = parse_internal_field(internal, "next/0/alpha.metal", 48) if internal.startswith("nonuniform") else []
except StageError:
    written = []
wanted = json.load(open("values.json"))["alpha.metal"]["internalField"]
ok = written[:24] == wanted and written[24:] == [0.0] * 24
print("%-4s voxelise --solid-below: the binary alpha.metal's 24 cells carried over %s, 24 empty cells above"
      % ("ok" if ok else "FAIL", "exactly" if ok else "with differences: %s" % internal[:200]))
sys.exit(0 if ok else 1)
PY
