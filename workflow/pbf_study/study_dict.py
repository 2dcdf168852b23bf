"""The parameters of a study: <study>/system/studyDict.

The bridge's reader of OpenFOAM files reads it (bridge.read_dictionary):
comments, #include, $name of an enclosing entry, and sub-dictionaries
given again merging with the included ones, as in OpenFOAM, with every
number exactly as written; this module checks every entry against
SCHEMA: a missing, unknown or malformed entry is an error that names the
entry, says what it means, and for a mistyped keyword suggests the
intended one.
"""
import difflib
import math
import os
import shlex
import string

from .bridge import read_dictionary
from .staging import StageError


class StudyDictError(Exception):
    pass


def _number(kind, accept, requirement):
    def convert(text):
        try:
            value = kind(text)
        except ValueError:
            raise ValueError("must be " + requirement) from None
        if not accept(value):
            raise ValueError("must be " + requirement)
        return value
    return convert


def path(text):
    expanded = os.path.expandvars(text.strip('"'))
    if "$" in expanded:
        raise ValueError("names an unset environment variable")
    return expanded


length = _number(float, lambda v: v > 0, "a positive number")
count = _number(int, lambda v: v > 0, "a positive whole number")
non_negative = _number(float, lambda v: v >= 0, "a number >= 0")
fraction = _number(float, lambda v: 0 < v <= 1, "a number in (0, 1]")


def launcher(text):
    """The MPI command template as a list of words, {ranks} still in them."""
    words = shlex.split(text.strip('"'))
    fields = {field for word in words for _, field, _, _ in string.Formatter().parse(word) if field is not None}
    unknown = sorted(fields - {"ranks"})
    if unknown:
        raise ValueError("has the placeholder%s {%s}; the only one is {ranks} (e.g. \"mpirun -np {ranks}\", "
                         "\"srun -n {ranks}\")" % ("s" if len(unknown) > 1 else "", "}, {".join(unknown)))
    if "ranks" not in fields:
        raise ValueError("must say where the number of ranks goes: {ranks} (e.g. \"mpirun -np {ranks}\", "
                         "\"srun -n {ranks}\")")
    return words


def split(text):
    """Three whole numbers in parentheses: subdomains along x, y and z."""
    words = text.split()
    if len(words) != 5 or words[0] != "(" or words[-1] != ")" \
            or not all(w.isdigit() and int(w) > 0 for w in words[1:4]):
        raise ValueError("must be three positive whole numbers in parentheses, e.g. (2 1 1)")
    return [int(w) for w in words[1:4]]


# Debian's OpenFOAM v1912 ships scotch, metis and kahip as stub libraries
# (decomposePar: "This message is from the dummy scotchDecomp stub
# library"): the geometric methods are the ones it has.
DECOMPOSITION_METHODS = ("simple", "hierarchical")


def decomposition_method(text):
    if text in ("scotch", "ptscotch", "metis", "kahip"):
        raise ValueError("is not available: Debian's OpenFOAM v1912 has only a stub library for it; use one of "
                         + ", ".join(DECOMPOSITION_METHODS) + " with decomposition/split")
    return one_of(*DECOMPOSITION_METHODS)(text)


def one_of(*words):
    def convert(text):
        if text not in words:
            raise ValueError("must be one of " + ", ".join(words))
        return text
    return convert


class WordOrDictionary:
    """An entry that is either the one word `word` (read as None) or a
    sub-dictionary of `schema`."""

    def __init__(self, word, schema, meaning):
        self.word, self.schema, self.meaning = word, schema, meaning


# entry: (conversion, meaning); sub-dictionaries nest.
SCHEMA = {
    "material": (path, "material file of the metal (openfoam-solver/materials)"),
    "gas": (path, "material file of the gas"),
    "cfdTemplate": (path, "case whose 0.orig, constant and system every layer's CFD case starts from"),
    "layers": (count, "number of layers"),
    "layerThickness": (length, "platform lowered per layer [m]"),
    "ranks": (count, "MPI ranks of the dem and cfd stages (1: the tools run without the launcher)"),
    "launcher": (launcher, "command that starts an MPI program on {ranks} ranks, e.g. \"mpirun -np {ranks}\", "
                 "\"mpirun -np {ranks} --hostfile hosts\", \"srun -n {ranks}\""),
    "decomposition": {
        "method": (decomposition_method, "how decomposePar splits each CFD mesh: "
                   + " or ".join(DECOMPOSITION_METHODS)),
        "split": (split, "subdomains along x, y and z, e.g. (2 1 1); their product is ranks"),
    },
    "domain": {
        "length": (length, "platform length along x = CFD window [m]"),
        "width": (length, "periodic width along y [m]"),
        "substrate": (length, "solid plate below the first floor in the CFD window [m]"),
        "gasAbove": (length, "gas above the blade height in the CFD window [m]"),
    },
    "mesh": {
        "cellSize": (length, "CFD cell size [m]: of every cell, or of the uniform band if graded"),
        "grading": WordOrDictionary("none", {
            "belowFloor": (non_negative, "depth of uniform cells below each layer's floor (the platform) [m]"),
            "aboveBlade": (non_negative, "height of uniform cells above each layer's blade [m]"),
            "expansionRatio": (_number(float, lambda v: v > 1, "a number above 1"),
                               "largest height ratio of neighbouring graded cells"),
            "maxCellSize": (length, "largest graded cell height [m]"),
        }, "z grading of the CFD mesh beyond the band where metal can melt, move or land: none (uniform "
           "cells throughout) or { belowFloor aboveBlade expansionRatio maxCellSize }"),
    },
    "powder": {
        "d50": (length, "median particle diameter [m]"),
        "gsd": (length, "geometric standard deviation of the log-normal PSD"),
        "density": (length, "particle density [kg/m^3]"),
        "youngsModulus": (length, "Young's modulus in the DEM [Pa]"),
        "poissonsRatio": (fraction, "Poisson's ratio"),
        "restitution": (fraction, "coefficient of restitution"),
        "friction": (non_negative, "sliding friction coefficient"),
        "rollingFriction": (non_negative, "rolling friction coefficient (cdt)"),
        "surfaceEnergy": (length, "JKR surface energy gamma [J/m^2] (calibrated)"),
        "seed": (count, "random seed: the first prime from it on seeds layer 1's raking, the next ones the layers "
                         "above (workflow/pbf_study/seeds.py)"),
    },
    "supply": {
        "length": (length, "length of the powder supply at the platform edge [m]"),
        "height": (length, "height of the supply's insertion block [m]"),
        "particles": (count, "particles poured into the supply per layer"),
        "dosingFactor": (_number(float, lambda v: v >= 1.5, "a number >= 1.5"),
                         "supply powder over the powder that fills the run-in and the platform up to the blade "
                         "(>= 1.5: the surplus the blade pushes past the platform end)"),
        "layerPacking": (fraction, "packing fraction of a full layer, for the dosing"),
    },
    "raking": {
        "bladeSpeed": (length, "blade speed [m/s]"),
        "gap": (length, "blade height above the nominal layer top [m]"),
        "runIn": (length, "blade travel over a flat floor between the supply and the platform [m]"),
        "timeStepFraction": (fraction, "DEM time step as a fraction of the Rayleigh time"),
        "replicates": (count, "rakes of every layer with different seeds, for the bed metrics' mean and "
                       "standard deviation (layers.csv); the first is the bed that is melted"),
    },
    "laser": {
        "model": (one_of("firstHitGaussian", "surfaceGaussian"),
                  "laser model of the melt (heatSource of constant/heatSourceProperties): firstHitGaussian "
                  "absorbs where the beam first meets metal, surfaceGaussian on every surface facing it"),
        "power": (length, "beam power [W]"),
        "speed": (length, "scan speed [m/s]"),
        "radius": (length, "1/e^2 beam radius [m]"),
        "absorptivity": (fraction, "absorbed fraction of the beam power"),
        "tracks": (count, "number of bidirectional tracks"),
        "hatch": (length, "hatch spacing [m]"),
        "trackStart": (non_negative, "x where the first track starts [m]"),
        "trackLength": (length, "track length [m]"),
        "turnaround": (non_negative, "beam-off time between tracks [s]"),
    },
    "melt": {
        "initialTemperature": (length, "temperature of the layer and plate at the start [K]"),
        "coolingTime": (non_negative, "longest time after the scan until the layer is sampled (the melt ends earlier once all metal is solid) [s]"),
        "writeInterval": (length, "CFD write interval [s]"),
    },
}

def _check(entries, schema, file, scope=""):
    values = {}
    for key in entries:
        if key not in schema:
            close = difflib.get_close_matches(key, schema.keys(), n=1)
            hint = " (did you mean %s%s?)" % (scope, close[0]) if close else ""
            raise StudyDictError("%s: unknown entry %s%s%s; the entries of %s are: %s"
                                 % (file, scope, key, hint, scope.rstrip("/") or "the study",
                                    ", ".join(schema)))
    for key, rule in schema.items():
        name = scope + key
        if key not in entries:
            meaning = ("a sub-dictionary" if isinstance(rule, dict)
                       else rule.meaning if isinstance(rule, WordOrDictionary) else rule[1])
            raise StudyDictError("%s: missing entry %s (%s): add it" % (file, name, meaning))
        if isinstance(rule, WordOrDictionary):
            if isinstance(entries[key], dict):
                values[key] = _check(entries[key], rule.schema, file, name + "/")
            elif entries[key] == rule.word:
                values[key] = None
            else:
                raise StudyDictError("%s: entry %s = '%s' (%s) must be %s or a sub-dictionary { %s }"
                                     % (file, name, entries[key], rule.meaning, rule.word,
                                        "; ".join(k + " ..." for k in rule.schema) + ";"))
            continue
        if isinstance(rule, dict):
            if not isinstance(entries[key], dict):
                raise StudyDictError("%s: %s must be a sub-dictionary { ... }" % (file, name))
            values[key] = _check(entries[key], rule, file, name + "/")
            continue
        convert, meaning = rule
        if isinstance(entries[key], dict):
            raise StudyDictError("%s: %s (%s) must be a value, not a sub-dictionary" % (file, name, meaning))
        try:
            values[key] = convert(entries[key])
        except ValueError as error:
            raise StudyDictError("%s: entry %s = '%s' (%s) %s" % (file, name, entries[key], meaning, error))
    return values


def read_study_dict(file):
    """Checked parameters of a study as nested dicts."""
    if not os.path.isfile(file):
        raise StudyDictError("%s does not exist: a study directory needs system/studyDict" % file)
    try:
        entries = read_dictionary(file)
    except StageError as error:
        raise StudyDictError(str(error))
    study = _check(entries, SCHEMA, file)
    subdomains = study["decomposition"]["split"]
    if subdomains[0] * subdomains[1] * subdomains[2] != study["ranks"]:
        raise StudyDictError("%s: decomposition/split (%d %d %d) makes %d subdomains, but ranks is %d: make "
                             "their product equal to ranks"
                             % (file, *subdomains, subdomains[0] * subdomains[1] * subdomains[2], study["ranks"]))
    grading = study["mesh"]["grading"]
    if grading is not None and grading["maxCellSize"] < study["mesh"]["cellSize"]:
        raise StudyDictError("%s: mesh/grading/maxCellSize = %g m is below mesh/cellSize = %g m: the graded cells "
                             "must be at least as large as the uniform ones" % (file, grading["maxCellSize"],
                                                                               study["mesh"]["cellSize"]))
    check_powder_fits(study, file)
    return study


# The mass fractions of in.rake's seven size classes d50 gsd^(0.75 k),
# k = -3..3 (its PSD section and in.pour_settle derive them).
SIZE_CLASS_MASS_FRACTIONS = (0.03040, 0.09990, 0.22353, 0.29234, 0.22353, 0.09990, 0.03040)


def mean_particle_volume(d50, gsd):
    """The number-mean particle volume of in.rake's PSD: 1 / sum(w_k / V_k)."""
    return 1.0 / sum(w / (math.pi / 6 * (d50 * gsd ** (0.75 * k)) ** 3)
                     for k, w in zip(range(-3, 4), SIZE_CLASS_MASS_FRACTIONS))


def particles_required(study):
    """(particles that fill the run-in and the platform up to the blade, dosingFactor times that), as in.rake."""
    supply, powder = study["supply"], study["powder"]
    fill = math.ceil((study["domain"]["length"] + study["raking"]["runIn"]) * study["domain"]["width"]
                     * study["raking"]["gap"] * supply["layerPacking"]
                     / mean_particle_volume(powder["d50"], powder["gsd"]))
    return fill, math.ceil(supply["dosingFactor"] * fill)


def check_powder_fits(study, file):
    """The periodic width holds 15 median diameters; the supply holds the powder for the platform."""
    width, d50 = study["domain"]["width"], study["powder"]["d50"]
    if width < 15 * d50:
        raise StudyDictError("%s: domain/width = %g m is less than 15 powder/d50 = %g m: make the periodic width "
                             "at least %g m (the DEM's and the CFD's)" % (file, width, 15 * d50, 15 * d50))
    fill, required = particles_required(study)
    supply = study["supply"]
    if supply["particles"] < required:
        raise StudyDictError(
            "%s: supply/particles = %d is too few: the run-in (raking/runIn) and the platform (domain/length x "
            "domain/width) filled up to the blade gap at supply/layerPacking %g take %d particles; with "
            "supply/dosingFactor %g the supply needs at least %d particles"
            % (file, supply["particles"], supply["layerPacking"], fill, supply["dosingFactor"], required))
