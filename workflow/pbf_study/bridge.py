"""surface-bridge, the C++ tool between LIGGGHTS and OpenFOAM, and the
OpenFOAM files the workflow reads through it: the bridge and the workflow
share one reader of OpenFOAM's grammar (surface-bridge's foam_dictionary),
so that no file is read two ways."""
import json
import os
import subprocess

from .staging import StageError


def executable():
    build = os.environ.get("PBF_BUILD_DIR")
    if not build:
        raise StageError("PBF_BUILD_DIR is not set: source etc/bashrc first")
    return os.path.join(build, "surface-bridge", "surface-bridge")


def read_dictionary(file):
    """The entries of an OpenFOAM dictionary or field (without its FoamFile
    header) as nested dicts: a sub-dictionary as a dict, any other entry as
    the text of its tokens separated by spaces, numbers as written.

    Comments, #include, $name of an enclosing entry and repeated
    sub-dictionaries (merged) are read as OpenFOAM reads them; what the
    reader does not evaluate (#calc, #eval, regular-expression keywords) is
    a StageError naming the file and line, as is malformed input."""
    bridge = executable()
    try:
        result = subprocess.run([bridge, "foam-dictionary", "--file", file], capture_output=True, text=True)
    except FileNotFoundError:
        raise StageError("%s not found: build the project (etc/build)" % bridge)
    if result.returncode != 0:
        raise StageError(result.stderr.strip().replace("surface-bridge foam-dictionary: error: ", "")
                         or "surface-bridge foam-dictionary exited with %d on %s" % (result.returncode, file))
    return json.loads(result.stdout)


def read_entry(file, name):
    """The text of entry `name` of an OpenFOAM dictionary (read_dictionary's
    text of its tokens), a/b for entry b of sub-dictionary a, as
    `foamDictionary -entry a/b -value` prints it but with every number as
    written; a sub-dictionary is a dict. StageError naming the file if
    there is no such entry."""
    value = read_dictionary(file)
    for part in name.split("/"):
        if not isinstance(value, dict) or part not in value:
            raise StageError("%s: no entry %s" % (file, name))
        value = value[part]
    return value


def read_summary(file):
    """The `key value` lines of a bridge verb's summary (not an OpenFOAM file), values as text."""
    values = {}
    with open(file) as lines:
        for line_number, line in enumerate(lines, 1):
            parts = line.split(None, 1)
            if len(parts) != 2:
                raise StageError("%s:%d: expected `key value`, found '%s': the summary is damaged; remove "
                                 "the stage's directory and rerun Allrun" % (file, line_number, line.rstrip()))
            values[parts[0]] = parts[1].rstrip("\n")
    return values
