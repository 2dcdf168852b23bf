"""Runs a study: every stage of every layer, in order, skipping finished ones."""
import functools
import json
import os
import sys
import time

from .geometry import Geometry
from .layer import OPTIONAL, RESUMABLE, STAGE_TABLE, STAGES, Layer
from .results import summary, write_results
from .staging import FAILED, Stage, StageError, clock, full_disk, recorded_times
from .study_dict import StudyDictError, read_study_dict

PARAMETERS_RUN = "parameters-run.json"   # the parameters the finished stages were run with
PROGRESS_SECONDS = 600   # a line on a running melt's progress this often (PBF_PROGRESS_SECONDS)


# Entries that may change while a study runs, with when: each layer has a
# uniform band of its own, so the band's depth may change for the layers
# not yet melted (a keyhole that left it stops the melt and names it); the
# plate's thickness, only until a melt has finished, since every later
# window starts on the solid of the one below, whose bottom it must share.
CHANGEABLE = {
    "mesh/grading/belowFloor": lambda melted: True,
    "domain/substrate": lambda melted: not melted,
}


def check_unchanged(directory, study, melted=False):
    """A study continues only with the parameters it was started with, but
    for CHANGEABLE entries (melted: whether a layer's melt has finished).
    Returns the entries that changed (and are recorded as the new values)."""
    record = os.path.join(directory, PARAMETERS_RUN)
    changed = []
    if os.path.exists(record):
        with open(record) as file:
            before = _with_launcher(json.load(file))
        changed = sorted(_differences(before, study))
        refused = [entry for entry in changed if not CHANGEABLE.get(entry, lambda melted: False)(melted)]
        if refused:
            late = [entry for entry in refused if entry in CHANGEABLE]
            raise StudyDictError(
                "%s: changed since this study was started (%s): its finished layers were run with the "
                "old values; run ./Allclean to start again, or restore the old values%s"
                % (os.path.join(directory, "system", "studyDict"), ", ".join(refused),
                   "" if not late else " (%s may change only until a layer's melt has finished: every "
                   "later window starts on the solid of the one below, with its bottom)" % ", ".join(late)))
    if changed or not os.path.exists(record):
        with open(record + ".tmp", "w") as file:
            json.dump(study, file, indent=1, sort_keys=True)
        os.rename(record + ".tmp", record)
    return changed


def _with_launcher(before):
    """The parameters of a study started before the studyDict had launcher
    and decomposition: its melts ran as `mpirun -np {ranks}` on x slabs, so
    these values continue it. (Its DEM ran on one rank; the layers it has
    still to rake run on `ranks`: another realisation of the same powder.)"""
    if "launcher" in before:
        return before
    return dict(before, launcher=["mpirun", "-np", "{ranks}"],
                decomposition={"method": "simple", "split": [before["ranks"], 1, 1]})


def _differences(a, b, scope=""):
    for key in set(a) | set(b):
        if isinstance(a.get(key), dict) and isinstance(b.get(key), dict):
            yield from _differences(a[key], b[key], scope + key + "/")
        elif a.get(key) != b.get(key):
            yield scope + key


def run_study(directory, out=sys.stdout):
    directory = os.path.abspath(directory)
    study_dict = os.path.join(directory, "system", "studyDict")
    study = read_study_dict(study_dict)
    geometry = Geometry(study, study_dict)
    layer_directories = [os.path.join(directory, "layer-%02d" % k) for k in range(1, study["layers"] + 1)]
    if check_unchanged(directory, study, any(os.path.isdir(os.path.join(d, "cfd")) for d in layer_directories)):
        # A melt under way was set up with the old mesh: it starts afresh.
        for d in layer_directories:
            if os.path.isdir(os.path.join(d, "cfd.tmp")):
                with open(os.path.join(d, "cfd.tmp", FAILED), "w") as marker:
                    marker.write("system/studyDict's mesh changed: this melt starts afresh\n")

    layers, previous = [], None
    for k, layer_directory in enumerate(layer_directories, 1):
        os.makedirs(layer_directory, exist_ok=True)

        def report(text, k=k):
            print("layer %d/%d  cfd    %s" % (k, study["layers"], text), file=out, flush=True)
        previous = Layer(study, geometry, k, layer_directory, previous, report,
                         float(os.environ.get("PBF_PROGRESS_SECONDS", PROGRESS_SECONDS)))
        layers.append(previous)
    stages = [Stage(layer, name, layer.path(output), functools.partial(build, layer),
                    resumable=(name in RESUMABLE))
              for layer in layers for name, build, output in STAGE_TABLE]

    started = time.monotonic()
    results_written = None
    warnings = []
    for index, stage in enumerate(stages):
        label = "layer %d/%d  %-6s" % (stage.layer.number, len(layers), stage.name)
        if stage.done():
            continue
        print("%s running ..." % label, file=out, flush=True)
        try:
            seconds = stage.execute()
        except Exception as error:
            if stage.name not in OPTIONAL:
                if not isinstance(error, (StageError, StudyDictError, OSError)):
                    raise
                disk = full_disk(directory)
                raise StageError("layer %d, stage %s failed: %s\n%sFinished stages are kept; the unfinished "
                                 "output is in %s.tmp; run Allrun again to retry from this stage."
                                 % (stage.layer.number, stage.name, error, disk + "\n" if disk else "",
                                    stage.output))
            # Whatever went wrong making pictures, the study's results stand.
            warnings.append("layer %d, stage %s failed (the layer's results are kept; run Allrun again to "
                            "retry it): %s" % (stage.layer.number, stage.name, error))
            print("%s FAILED, the study goes on: %s" % (label, error), file=out, flush=True)
        else:
            times = recorded_times([layer.directory for layer in layers])
            left = [s for s in stages[index + 1:] if not s.done()]
            known = [sum(times[s.name]) / len(times[s.name]) for s in left if s.name in times]
            estimate = clock(sum(known)) + ("" if len(known) == len(left) else " + unknown")
            print("%s done in %s  (elapsed %s, left ~%s)" % (label, clock(seconds),
                  clock(time.monotonic() - started), estimate if left else "0:00:00"), file=out, flush=True)
        if stage.name == STAGES[-1]:
            results_written = write_results(directory, [l for l in layers if os.path.isdir(l.path("sample"))])
    if results_written is None:
        results_written = write_results(directory, layers)
    print("\nResults in %s:\n%s" % (os.path.join(directory, "results"), summary(*results_written)), file=out)
    return warnings


def main(argv):
    if len(argv) > 2 or (len(argv) == 2 and argv[1] in ("-h", "--help")):
        print("usage: pbf-study [STUDY_DIRECTORY]\n" + __doc__)
        return 0 if len(argv) == 2 else 2
    directory = argv[1] if len(argv) == 2 else "."
    try:
        warnings = run_study(directory)
    except (StageError, StudyDictError) as error:
        print("pbf-study: error: %s" % error, file=sys.stderr)
        return 1
    except OSError as error:
        # Outside a stage: the study's own records and results/ (a full
        # disk, a read-only study directory).
        print("pbf-study: error: %s\n%s" % (error, full_disk(directory) or "The finished stages are kept: make "
              "the study directory writable (or free what the error names) and run Allrun again."),
              file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("pbf-study: interrupted; run Allrun again to continue from the unfinished stage", file=sys.stderr)
        return 130
    # Missing pictures do not make a finished study fail (exit 0): its
    # results are complete; the warnings are repeated here, last, to be seen.
    for warning in warnings:
        print("pbf-study: warning: %s" % warning, file=sys.stderr)
    return 0
