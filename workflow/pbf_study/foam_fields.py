"""The values of OpenFOAM fields, for every Python of the project (the
workflow, the verification checkers, the benchmarks and the tests).

A field file is read by surface-bridge's reader of OpenFOAM files
(bridge.read_dictionary: `surface-bridge foam-dictionary`), the one the
bridge itself reads fields with, so that no file is read two ways: ascii
and binary (the header's format and arch), comments, #include and $name as
OpenFOAM reads them. This module only turns the internalField entry that
reader prints into numbers:

    uniform 300                       -> [300.0] * cells
    uniform (0 0 1)                   -> [(0.0, 0.0, 1.0)] * cells
    nonuniform List<scalar> N(...)    -> N floats
    nonuniform List<vector> N((...))  -> N 3-tuples of floats

(symmTensor and tensor fields as 6- and 9-tuples), each number exactly the
double the file holds (ascii as written, binary bit for bit). A decomposed
case's processor*/ directories are read in processor order (processor0,
processor1, ..., processor10), their cells one after another.

Anything else (a field without an internalField, a list of the wrong
length or kind, a uniform field whose number of cells is not given) is a
StageError naming the file.

The tables function objects write (postProcessing/*/*.dat) are not
OpenFOAM files; read_vector_rows reads those whose rows are a time and a
vector (volFieldValue of a vector field, momentum). docs/openfoam-reader.md
says more.
"""
import glob
import os
import re

from .bridge import read_dictionary
from .staging import StageError

# The components of an element of a field, by the element type of its List<T>.
COMPONENTS = {"scalar": 1, "vector": 3, "sphericalTensor": 1, "symmTensor": 6, "tensor": 9}


def _numbers(text, file):
    try:
        return list(map(float, text.replace("(", " ").replace(")", " ").split()))
    except ValueError:
        raise StageError("%s: internalField holds '%s', not numbers" % (file, text[:80]))


def _elements(numbers, components):
    if components == 1:
        return numbers
    return list(zip(*[iter(numbers)] * components))   # consecutive groups of `components`


def parse_internal_field(text, file="(field)", cells=None):
    """The values of the text of an internalField entry as the bridge prints
    it (see the module's docstring); `cells` is the number of cells, needed
    for a uniform value (repeated that many times) and checked against a
    nonuniform list's length if given."""
    words = text.split(None, 1)
    if len(words) == 2 and words[0] == "uniform":
        if cells is None:
            raise StageError("%s: internalField is uniform (%s): the number of cells must be given "
                             "to read it as a list" % (file, words[1]))
        numbers = _numbers(words[1], file)
        if len(numbers) not in (1, 3, 6, 9):
            raise StageError("%s: internalField uniform %s is not a scalar, vector or tensor" % (file, words[1]))
        return [numbers[0] if len(numbers) == 1 else tuple(numbers)] * cells
    match = re.fullmatch(r"nonuniform\s+List<(\w+)>\s*(.*)", text, re.S)
    if not match or match.group(1) not in COMPONENTS:
        raise StageError("%s: internalField '%s' is neither uniform nor a nonuniform List of scalars, "
                         "vectors or tensors" % (file, text[:80]))
    components = COMPONENTS[match.group(1)]
    body = match.group(2)
    count = re.match(r"(\d+)\s*\(", body)
    if not count or not body.rstrip().endswith(")"):
        raise StageError("%s: internalField nonuniform List<%s> is not N(...): '%s'"
                         % (file, match.group(1), body[:80]))
    numbers = _numbers(body[count.end() - 1:], file)
    size = int(count.group(1))
    if len(numbers) != size * components:
        raise StageError("%s: internalField List<%s> %d holds %d numbers, not %d"
                         % (file, match.group(1), size, len(numbers), size * components))
    if cells is not None and size != cells:
        raise StageError("%s: internalField has %d values, the mesh %d cells" % (file, size, cells))
    return _elements(numbers, components)


def read_internal_field(file, cells=None):
    """The cell values of a vol*Field file: a list of floats (scalars) or of
    tuples (vectors, tensors). A uniform field needs `cells`, the number of
    cells, and gives its value that many times; for a nonuniform one,
    `cells`, if given, is checked."""
    entries = read_dictionary(file)
    if "internalField" not in entries:
        raise StageError("%s: no internalField entry (not a volume field)" % file)
    return parse_internal_field(entries["internalField"], file, cells)


def uniform_value(file):
    """The value of a field whose internalField is uniform: a float, or a tuple."""
    entries = read_dictionary(file)
    text = entries.get("internalField", "")
    if not text.startswith("uniform "):
        raise StageError("%s: internalField is not uniform (%s)" % (file, text[:40] or "missing"))
    return parse_internal_field(text, file, 1)[0]


def processor_directories(case):
    """The processor*/ directories of a decomposed case, in processor order."""
    found = [d for d in glob.glob(os.path.join(case, "processor*"))
             if re.fullmatch(r"processor\d+", os.path.basename(d)) and os.path.isdir(d)]
    return sorted(found, key=lambda d: int(os.path.basename(d)[len("processor"):]))


def read_decomposed_field(case, time, name, cells=None):
    """The cell values of field `name` at time directory `time` of a
    decomposed case: every processor's cells in processor order, one after
    another (each processor's own cell order). `cells`, a list of each
    processor's number of cells, is needed only if a processor's field is
    uniform."""
    processors = processor_directories(case)
    if not processors:
        raise StageError("%s: no processor directories (the case is not decomposed)" % case)
    if cells is not None and len(cells) != len(processors):
        raise StageError("%s: %d processor directories, %d numbers of cells given"
                         % (case, len(processors), len(cells)))
    values = []
    for rank, processor in enumerate(processors):
        values += read_internal_field(os.path.join(processor, time, name),
                                      None if cells is None else cells[rank])
    return values


def read_vector_rows(file):
    """The rows of a function object's table (postProcessing/<name>/<time>/
    <file>.dat: volFieldValue, momentum, ...) whose first column is the time
    and whose first parenthesised group is a vector, as (time, (x, y, z));
    `#` lines and blank lines are skipped. ValueError naming the file and
    line of a row that is not so."""
    rows = []
    with open(file) as lines:
        for number, line in enumerate(lines, 1):
            if line.startswith("#") or not line.strip():
                continue
            vector = re.search(r"\(([^)]*)\)", line)
            try:
                time = float(line.split(None, 1)[0])
                components = tuple(float(v) for v in vector.group(1).split())
            except (AttributeError, ValueError):
                components = ()
            if len(components) != 3:
                raise ValueError("%s:%d: expected `time (x y z) ...`, found '%s'" % (file, number, line.rstrip()))
            rows.append((time, components))
    return rows
