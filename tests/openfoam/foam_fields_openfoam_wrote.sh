#!/usr/bin/env bash
# workflow/pbf_study/foam_fields.py (the Python reader of OpenFOAM fields)
# on fields OpenFOAM wrote: ascii and binary, uniform and nonuniform,
# scalar and vector, decomposed (foam_fields_openfoam_wrote.py says what).
#     foam_fields_openfoam_wrote.sh PROJECT_ROOT BUILD_DIR
set -euo pipefail
export PBF_ROOT=$1 PBF_BUILD_DIR=$2
source "$PBF_ROOT/etc/bashrc"
exec python3 "$PBF_ROOT/tests/openfoam/foam_fields_openfoam_wrote.py"
