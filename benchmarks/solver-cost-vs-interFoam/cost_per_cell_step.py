"""The figures of the solver-cost benchmark (run by ./Allrun, which makes the runs; README.md says what they are).

From the runs' logs in the scratch directory Allrun made: the CPU time
(OpenFOAM's ExecutionTime) per cell and time step of each run, between the
end of the first step and the end of the step before the last, so that
start-up and the final write are left out; their medians and ratios
against interFoam's; the temperature equation's cost (the difference of
the two solvers' frozen-flow costs) and one pass of the liquid-fraction
loop ((11 passes - 1 pass)/10); and, to show that the runs compared have
the same physics, the T solves, liquid-fraction iterations, temperature
bounds, warnings and last-step Courant numbers of meltPoolFoam's runs.
Figures only; nothing is asserted.
"""
import argparse
import glob
import os
import re
import shutil
import statistics
import sys

sys.path.insert(0, os.path.join(os.environ["PBF_ROOT"], "workflow"))
from pbf_study.bridge import read_dictionary  # noqa: E402

FLOW_RUNS = ("interFoam", "meltPoolFoam", "allPhysics")
FROZEN_RUNS = ("frozen.interFoam", "frozen.meltPoolFoam", "frozen.forced")
LABELS = {"interFoam": "interFoam", "meltPoolFoam": "meltPoolFoam",
          "allPhysics": "meltPoolFoam, all surface physics",
          "frozen.interFoam": "interFoam, frozenFlow (alpha only)",
          "frozen.meltPoolFoam": "meltPoolFoam, frozenFlow (alpha + T)",
          "frozen.forced": "  the same, 11 T passes a step"}


def read_lines(file):
    with open(file) as lines:
        return lines.read().splitlines()


def solver_log(directory):
    """The lines of the log of the solver that ran in directory (Allrun's runApplication)."""
    (log,) = [name for name in (os.path.join(directory, "log." + application)
                                for application in ("interFoam", "meltPoolFoam")) if os.path.isfile(name)]
    return read_lines(log)


def cells(base):
    """The number of cells blockMesh made (its log's nCells)."""
    for line in read_lines(os.path.join(base, "log.blockMesh")):
        words = line.split()
        if words[:1] == ["nCells:"]:
            return int(words[1])
    sys.exit("%s: no nCells line" % os.path.join(base, "log.blockMesh"))


def cost_per_cell_step(lines, n_cells):
    """CPU seconds a cell and step, between the first step's ExecutionTime and the one before the last."""
    times = [float(line.split()[2]) for line in lines if line.startswith("ExecutionTime =")]
    if len(times) < 3:
        return float("nan")
    return (times[-2] - times[0]) / (len(times) - 2) / n_cells


def spread(values):
    return max(values) - min(values)


def last_courant(lines):
    """The max Courant number of the last step, as the log prints it."""
    return [line for line in lines if line.startswith("Courant Number mean")][-1].split()[-1]


def temperature_bounds(line):
    """(min, max) of a `... T min/max A / B` line."""
    low, high = line.split("T min/max ")[1].split(" / ")[:2]
    return float(low), float(high)


def liquid_fraction_iterations(lines):
    return [int(line.split()[2]) for line in lines if line.startswith("Liquid fraction:")]


def first_run_figures(lines):
    """meltPoolFoam's first flow run: T solves a step, iterations a solve, liquid-fraction iterations,
    the last T bounds, warning lines."""
    steps = sum(1 for line in lines if line.startswith("Time = "))
    solves = [int(line.split()[-1]) for line in lines if "Solving for T," in line]
    passes = liquid_fraction_iterations(lines)
    bounds = [line for line in lines if "T min/max" in line][-1]
    warnings = sum(1 for line in lines if "warning" in line.lower())
    return (len(solves) / steps, sum(solves) / len(solves), sum(passes) / len(passes), max(passes),
            re.sub(r".*T min/max ", "", bounds), warnings)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scratch", help="the directory of Allrun's runs (base/, interFoam.1/, ...)")
    args = parser.parse_args()
    scratch = args.scratch
    base = os.path.join(scratch, "base")
    settings = read_dictionary(os.path.join(base, "system", "runSettings"))
    n_cells = cells(base)
    steps = int(settings["steps"])
    repeats = len(glob.glob(os.path.join(scratch, "interFoam.*")))
    runs = {name: [solver_log(os.path.join(scratch, "%s.%d" % (name, i))) for i in range(1, repeats + 1)]
            for name in FLOW_RUNS + FROZEN_RUNS}
    costs = {name: [cost_per_cell_step(lines, n_cells) for lines in logs] for name, logs in runs.items()}
    medians = {name: statistics.median(values) for name, values in costs.items()}

    print("solver-cost-vs-interFoam: 3-D dam break, %d cells (%s x %s x %s, 1 cm), open top"
          % (n_cells, settings["nx"], settings["ny"], settings["nz"]))
    print("  %d steps of fixed deltaT %s s (adjustTimeStep no) from rest, laminar," % (steps, settings["deltaT"]))
    print("  PIMPLE 1 outer x 3 pressure correctors, no momentum predictor (damBreak tutorial settings)")
    print("  %d alternating runs each; CPU time (ExecutionTime) per cell-step, steps 2..%d" % (repeats, steps - 1))
    print("  interFoam:    %s" % shutil.which("interFoam"))
    print("  meltPoolFoam: %s" % shutil.which("meltPoolFoam"))
    print()
    print("  %-36s %s" % ("run", "us per cell-step (each run)"))
    for name in FLOW_RUNS + FROZEN_RUNS:
        print("  %-36s %s" % (LABELS[name], " ".join("%.4f" % (1e6 * cost) for cost in costs[name])))
    print()
    inter, ours, everything = medians["interFoam"], medians["meltPoolFoam"], medians["allPhysics"]
    frozen_inter, frozen_ours, forced = (medians[name] for name in FROZEN_RUNS)
    temperature = frozen_ours - frozen_inter
    one_pass = (forced - frozen_ours) / 10
    print("  median interFoam:     %.4f us per cell-step" % (1e6 * inter))
    print("  median meltPoolFoam:  %.4f us per cell-step" % (1e6 * ours))
    print("  ratio meltPoolFoam/interFoam: %.3f  (goal <= 1.3: %s)"
          % (ours / inter, "met" if ours / inter <= 1.3 else "NOT met"))
    print("  median all physics:   %.4f us per cell-step" % (1e6 * everything))
    print("  ratio all physics/interFoam: %.3f  (goal <= 2: %s)"
          % (everything / inter, "met" if everything / inter <= 2 else "NOT met"))
    print("  temperature equation (frozen-flow difference): %.4f us per cell-step = %.1f %% of meltPoolFoam, "
          "%.1f %% of interFoam" % (1e6 * temperature, 100 * temperature / ours, 100 * temperature / inter))
    print("    (spread max - min of the frozen-flow runs: interFoam %.4f, meltPoolFoam %.4f us per cell-step)"
          % (1e6 * spread(costs["frozen.interFoam"]), 1e6 * spread(costs["frozen.meltPoolFoam"])))
    print("  one pass of the liquid-fraction loop (T matrix + solve + update, (11 passes - 1)/10): %.4f us per "
          "cell-step = %.1f %% of meltPoolFoam" % (1e6 * one_pass, 100 * one_pass / ours))
    print("  rest of the overhead (ours - interFoam - frozen-flow T difference): %.4f us per cell-step"
          % (1e6 * (ours - inter - temperature)))

    first = runs["meltPoolFoam"][0]
    solves, iterations, passes, most_passes, bounds, warnings = first_run_figures(first)
    print("  meltPoolFoam run 1: %.2f T solve(s) per step, %.2f PBiCGStab iterations per solve," % (solves, iterations))
    print("    liquid-fraction iterations per step %.2f (max %d), T min/max at the end %s, %d warning line(s)"
          % (passes, most_passes, bounds, warnings))
    # Every meltPoolFoam run but the forced one: the liquid fraction must
    # have stayed 1 (one iteration a step), else the comparison is not of
    # the same physics.
    ours_logs = runs["meltPoolFoam"] + runs["allPhysics"] + runs["frozen.meltPoolFoam"]
    bounds = [temperature_bounds(line) for lines in ours_logs for line in lines if "T min/max" in line]
    print("  all meltPoolFoam runs (flow and frozen): max %d liquid-fraction iteration(s) a step, T %.1f .. %.1f K, "
          "%d warning(s)" % (max(max(liquid_fraction_iterations(lines)) for lines in ours_logs),
                             min(low for low, _ in bounds), max(high for _, high in bounds),
                             sum(1 for lines in ours_logs for line in lines if "FOAM Warning" in line)))
    print("  last-step max Courant number: interFoam %s, meltPoolFoam %s, all physics %s (same flow expected)"
          % (last_courant(runs["interFoam"][0]), last_courant(first), last_courant(runs["allPhysics"][0])))


if __name__ == "__main__":
    main()
