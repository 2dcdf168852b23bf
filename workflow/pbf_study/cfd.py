"""Stage cfd: the bridge voxelises the raked bed onto the solid below into
a case (foam_case.py makes it the layer's melt from the cfdTemplate), and
meltPoolFoam melts it, on the study's ranks. A killed melt continues from
its last complete write (restart.py)."""
import glob
import os
import shutil

from . import foam_case
from .bridge import executable as bridge
from .geometry import number
from .restart import discard_incomplete_writes, ended_solid, keep_earlier_log, latest_time, solver_times
from .staging import StageError, clock, remove, run

PREPARED = "prepared"  # in cfd.tmp once the case is set up: its end time
SOLVED = "solved"      # in cfd.tmp once the melt has run to its end (and been reconstructed)


def melt_layer(layer, tmp):
    """Voxelise the bed onto the solid below and melt it. A killed melt
    continues from its last complete write (the solver restarts from
    it, the function objects with their per-track records; the result
    agrees with an uninterrupted melt as far as the melt's sensitivity
    to round-off allows)."""
    prepared = os.path.join(tmp, PREPARED)
    if not os.path.exists(prepared):
        remove(tmp)
        end_time = prepare(layer, tmp)
        # renamed into place, so that a kill cannot leave it empty
        with open(prepared + ".tmp", "w") as file:
            file.write("%r\n" % end_time)
        os.rename(prepared + ".tmp", prepared)
    with open(prepared) as file:
        end_time = float(file.read())
    melt(layer, tmp, end_time)


def prepare(layer, tmp):
    """The case of this layer's melt in tmp, decomposed if ranks > 1; returns its end time."""
    voxelise(layer, tmp)
    end_time = foam_case.configure(layer, tmp)
    run(["blockMesh", "-case", tmp], os.path.join(tmp, "log.blockMesh"))
    if layer.study["ranks"] > 1:
        foam_case.decompose(layer, tmp)
    return end_time


def voxelise(layer, tmp):
    """The bridge's case of the raked bed on the first floor or on the solid of the layer below."""
    g, melt = layer.geometry, layer.study["melt"]
    below = (["--floor-height", number(g.platform(1))] if layer.previous is None
             else ["--solid-below", layer.previous.path("cfd")])
    band = g.uniform_band(layer.number)
    grading = [] if band is None else [
        "--uniform-band", number(band[0]), number(band[1]),
        "--expansion-ratio", str(g.grading["expansionRatio"]), "--max-cell-size", number(g.grading["maxCellSize"])]
    run([bridge(), "voxelise", "--dump", layer.path("dem", "particles.dump"), "--out", tmp,
         "--bounds"] + [number(b) for b in g.cfd_bounds(layer.number)]
        + ["--cell-size", number(g.cell_size), "--periodic", "y",
           "--temperature", str(melt["initialTemperature"])] + below + grading,
        layer.path("log.voxelise"))
    shutil.move(layer.path("log.voxelise"), os.path.join(tmp, "log.voxelise"))
    os.rename(os.path.join(tmp, os.path.basename(tmp) + ".foam"), os.path.join(tmp, "cfd.foam"))


def melt(layer, tmp, end_time):
    """The solver to end_time (once), then OpenFOAM's metal volume at the start and the end."""
    solved = os.path.join(tmp, SOLVED)
    if not os.path.exists(solved):
        solve(layer, tmp, end_time)
        open(solved, "w").close()
    for processor in glob.glob(os.path.join(tmp, "processor*")):
        shutil.rmtree(processor)
    reached = float(os.path.basename(latest_time(tmp)))
    log = os.path.join(tmp, "log.meltPoolFoam")
    if reached < end_time * (1 - 1e-6) and not ended_solid(log):
        raise StageError("meltPoolFoam stopped at t = %g s before endTime %g s (log: %s)"
                         % (reached, end_time, log))
    # A killed earlier postProcess left its file, which this one would
    # keep and write beside (volFieldValue_0.dat): start it afresh.
    remove(os.path.join(tmp, "postProcessing", "metalVolume"))
    run(["postProcess", "-case", tmp, "-func", "metalVolume", "-time",
         "0," + os.path.basename(latest_time(tmp))], os.path.join(tmp, "log.metalVolume"))


def solve(layer, tmp, end_time):
    """meltPoolFoam from the last complete write (0 at first), reconstructed if decomposed.

    A run that fails after it has written a time past the one it started
    from is started again from that write, in this Allrun: a failure a
    restart may get past (the default study's first layer stopped at
    1.18 ms on a floating-point trap in one step that its 1.0 ms write did
    not reproduce) costs the melt since the last write, not the whole
    melt. A failure before the next write stops the stage, as does the
    keyhole leaving the uniform cells (only a new mesh gets past that)."""
    ranks = layer.study["ranks"]
    log = os.path.join(tmp, "log.meltPoolFoam")
    restart = discard_incomplete_writes(tmp, log)
    while True:
        if restart > 0 and os.path.exists(log):
            keep_earlier_log(log)
        try:
            run_solver(layer, tmp, log, restart, end_time)
            break
        except StageError as failure:
            keyhole_check(layer, log)
            failed_at = max([restart] + solver_times(log))
            written = discard_incomplete_writes(tmp, log)
            if written <= restart:
                raise
            layer.report("meltPoolFoam failed at t = %.6g s; continuing from its write at %.6g s (%s)"
                         % (failed_at, written, str(failure).splitlines()[0]))
            restart = written
    if ranks > 1:
        run(["reconstructPar", "-case", tmp], os.path.join(tmp, "log.reconstructPar"))


def run_solver(layer, tmp, log, restart, end_time):
    """One run of meltPoolFoam from `restart`, with progress lines."""
    def progress(seconds):
        reached = max([restart] + solver_times(log))
        done = (reached - restart) / (end_time - restart)
        left = clock(seconds * (1 - done) / done) if done > 0 else "unknown"
        layer.report("t = %.4g of %.4g s (%.1f %%), %s in this run, ~%s left at its pace"
                     % (reached, end_time, 100 * reached / end_time, clock(seconds), left))
    parallel = ["-parallel"] if layer.study["ranks"] > 1 else []
    run(layer.on_ranks(["meltPoolFoam", "-case", tmp] + parallel), log,
        watch=progress, every=layer.progress_seconds)


def keyhole_check(layer, log):
    """A StageError naming the studyDict entries to deepen if the solver
    stopped because the keyhole left the uniform cells."""
    with open(log, errors="replace") as file:
        reached = [line.strip() for line in file if "the keyhole reaches" in line]
    if not reached:
        return
    g = layer.geometry
    band = g.uniform_band(layer.number)
    if band is not None and band[0] > g.bottom:
        advice = ("deepen mesh/grading/belowFloor (the uniform cells under the floor, now %g m) and run "
                  "./Allrun again: the finished layers are kept and this melt starts afresh"
                  % g.grading["belowFloor"])
    elif layer.previous is None:
        advice = ("thicken domain/substrate (the plate, now %g m)%s and run ./Allrun again: this melt "
                  "starts afresh" % (-g.bottom, "" if band is None else " and deepen mesh/grading/belowFloor"))
    else:
        advice = ("thicken domain/substrate (the plate, now %g m): the uniform cells reach the plate's bottom, "
                  "which every layer's window shares with the one below, so the study starts again "
                  "(./Allclean, then ./Allrun)" % -g.bottom)
    raise StageError("layer %d's keyhole left the uniform cells (log: %s):\n  %s\nIn system/studyDict %s"
                     % (layer.number, log, reached[0], advice))


def metal_volumes(layer):
    """OpenFOAM's volIntegrate(alpha.metal) at the start and the end of the melt."""
    # postProcess names the directory after the first time it ran at.
    dat = glob.glob(layer.path("cfd", "postProcessing", "metalVolume", "*", "volFieldValue*.dat"))
    rows = []
    if dat:
        with open(dat[0]) as file:
            rows = [line.split() for line in file if line.strip() and not line.startswith("#")]
    if len(rows) != 2:
        raise StageError("%s: expected volIntegrate(alpha.metal) at 0 and at the last time (log: %s)"
                         % (dat[0] if dat else "no postProcessing/metalVolume", layer.path("cfd", "log.metalVolume")))
    return float(rows[0][-1]), float(rows[1][-1])
