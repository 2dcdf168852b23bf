#!/usr/bin/env bash
# The bridge's reader of OpenFOAM files against OpenFOAM's own: every
# dictionary and initial field of the project's cases and studies that the
# bridge reads, and a hand-edited dictionary with what trips a text search
# (keywords and braces in comments, #include, $name, repeated
# sub-dictionaries, patterns), is read twice by the bridge: as written, and
# as OpenFOAM's `foamDictionary -expand -precision 17` writes it back (with
# its includes, variables and merges resolved by OpenFOAM). The two must
# give the same entries, numbers equal as numbers. Files the bridge refuses
# (#eval, #{ code #}, $FOAM_CASE) are listed, and must be refused with a
# file:line message.
set -euo pipefail
bridge=$1
root="$(cd "$(dirname "$0")/../.." && pwd)"
source "$root/etc/bashrc"
set +u
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

mkdir -p "$work/edited/materials"
cat > "$work/edited/materials/metal" <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object metal; }
rho     4500;   // rho 1; {
Cp      600;
EOF
cat > "$work/edited/studyDict" <<'EOF'
FoamFile
{
    version 2.0;
    format  ascii;   // format binary;
    class   dictionary;
    object  studyDict;
}
// power 1; { a hand-edited file: braces and keywords in comments
/* laser { power 2; }
   } */
power   360;
laser
{
    power   $power;     // from the enclosing dictionary
    speed   0.6;
    path    "a // b; { c }";
    #include "materials/metal"
}
laser { speed 0.75; }   // merged: power stays
hatch   1.234567890123456789e-4;
list    (1 2.5 $power);
boundaryField
{
    ".*"        { type zeroGradient; }
    "(yMin|yMax)" { type cyclic; }
    zMin        { type fixedValue; value uniform 298; }
}
EOF

python3 - "$bridge" "$root" "$work" <<'PY'
import glob, json, os, subprocess, sys
bridge, root, work = sys.argv[1:]

def bridge_read(file):
    run = subprocess.run([bridge, "foam-dictionary", "--file", file], capture_output=True, text=True)
    return (json.loads(run.stdout), None) if run.returncode == 0 else (None, run.stderr.strip())

def same(a, b, where):
    """Differences between two readings: dicts by keys, values token by token."""
    if isinstance(a, dict) != isinstance(b, dict):
        return ["%s: a dictionary in one reading only" % where]
    if isinstance(a, dict):
        problems = ["%s: keys %s against %s" % (where, sorted(a), sorted(b))] if sorted(a) != sorted(b) else []
        return problems + [p for k in a if k in b for p in same(a[k], b[k], where + "/" + k)]
    # foamDictionary spaces lists as "( 1 2 )", the bridge as "(1 2)" inside List<scalar>.
    ta, tb = (v.replace("(", " ( ").replace(")", " ) ").split() for v in (a, b))
    def equal(x, y):
        try:
            return float(x) == float(y)
        except ValueError:
            return x == y
    if len(ta) != len(tb) or not all(equal(x, y) for x, y in zip(ta, tb)):
        return ["%s: '%s' against OpenFOAM's '%s'" % (where, a[:120], b[:120])]
    return []

files = [os.path.join(work, "edited", "studyDict")]
for pattern in ("cases/*/system/*", "cases/*/constant/*", "cases/*/0.orig/*",
                "cases/verification/*/system/*", "cases/verification/*/constant/*",
                "cases/verification/*/0.orig/*", "openfoam-solver/materials/*"):
    files += sorted(f for f in glob.glob(os.path.join(root, pattern))
                    if os.path.isfile(f) and not f.endswith(".md") and b"FoamFile" in open(f, "rb").read(4096))
compared, refused, failures = 0, [], 0
for file in files:
    name = os.path.relpath(file, root) if file.startswith(root) else os.path.relpath(file, work)
    ours, error = bridge_read(file)
    if error:
        if ":" not in error.split(" error: ", 1)[-1].split(" ", 1)[0]:
            print("FAIL %s: refused without file:line: %s" % (name, error)); failures += 1
        refused.append("%s (%s)" % (name, error.split(": ", 3)[-1][:60]))
        continue
    expanded = os.path.join(work, "expanded")
    with open(expanded, "w") as out:
        run = subprocess.run(["foamDictionary", "-expand", "-precision", "17", file], stdout=out,
                             stderr=subprocess.PIPE, text=True)
    if run.returncode:
        print("FAIL %s: the bridge reads it, OpenFOAM does not: %s" % (name, run.stderr.strip()[-300:]))
        failures += 1
        continue
    theirs, error = bridge_read(expanded)
    if error:
        print("FAIL %s: OpenFOAM's expanded form not read: %s" % (name, error)); failures += 1
        continue
    problems = same(ours, theirs, name)
    compared += 1
    if problems:
        failures += 1
        print("FAIL " + "\n     ".join(problems[:5]))
edited = bridge_read(files[0])[0]
laser = edited.get("laser", {})
if (laser.get("power"), laser.get("speed"), laser.get("rho"), edited.get("hatch")) \
        != ("360", "0.75", "4500", "1.234567890123456789e-4"):
    print("FAIL the hand-edited dictionary read as %s" % edited); failures += 1
print("ok   %d files read alike by the bridge and by foamDictionary -expand, %d failure(s)" % (compared, failures))
print("     refused with file:line (%d): %s" % (len(refused), "; ".join(refused)))
sys.exit(1 if failures or compared < 40 else 0)
PY
