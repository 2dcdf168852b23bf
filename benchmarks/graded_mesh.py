"""The graded mesh against the uniform one (benchmarks/graded-mesh; run that script, it sets up the environment).

From a saved raked bed of the default study (layer 1's finished dem stage,
as benchmarks/layer-cost takes it), layer 1's case is made twice as the
workflow makes it (pbf_study.layer.Layer.prepare_cfd), on one rank: once
with the studyDict's mesh/grading and once with `grading none` (10 um
cells throughout). Both melt the same single-track window: the beam off
for --delay, on along track 1 for --track, then off for at most --cooling
(the template's stopWhenSolid ends it once all metal is solid). They run
one after the other in this one invocation, so that the machine's load
falls on both alike.

Prints, per mesh: cells, steps, CPU seconds a step (each step's
ExecutionTime difference) and in all; and the figures the issue compares,
uniform, graded and their difference: the track's largest pool length,
width and depth and its peak temperature (meltPoolDimensions'
tracks.csv), the mean G and R of its solidification events
(solidificationConditions' tracks.csv), and the energy balance at the end
(energyBalance.csv: absorbed energy, enthalpy change, relative
imbalance). Figures only; nothing is asserted.
"""
import argparse
import csv
import glob
import os
import shutil
import tempfile

from layer_cost import build_environment, cells, make_layer, melt, saved_bed


def prepare(bed, directory, uniform_mesh, span):
    """Layer 1's case on one rank, graded or uniform, with the window's scan path and times."""
    os.makedirs(directory)
    os.symlink(os.path.join(bed, "layer-01", "dem"), os.path.join(directory, "dem"))
    layer = make_layer(directory, ranks=1, uniform_mesh=uniform_mesh)
    case = os.path.join(directory, "cfd")
    layer.prepare_cfd(case)
    laser, g = layer.study["laser"], layer.geometry
    x0, y0, z = laser["trackStart"], (g.width - (laser["tracks"] - 1) * laser["hatch"]) / 2, g.platform(1)
    with open(os.path.join(case, "constant", "scanPath"), "w") as file:
        file.write("# graded-mesh: beam off, track 1, beam off (scanPath.H's format)\n# mode x y z power value\n"
                   "1 %r %r %r 0 %r\n" % (x0, y0, z, span["delay"]) +
                   "0 %r %r %r %r %r\n" % (x0 + span["track"] * laser["speed"], y0, z, laser["power"], laser["speed"]) +
                   "1 %r %r %r 0 %r\n" % (x0 + span["track"] * laser["speed"], y0, z, span["cooling"]))
    end = span["delay"] + span["track"] + span["cooling"]
    layer.set_entry(case, "system/controlDict", "endTime", repr(end))
    layer.set_entry(case, "system/controlDict", "writeInterval", repr(end))
    return case


def last_row(case, function, file):
    found = sorted(glob.glob(os.path.join(case, "postProcessing", function, "*", file)))
    if not found:
        raise SystemExit("graded-mesh: %s wrote no %s in %s" % (function, file, case))
    with open(found[-1]) as rows:
        return list(csv.DictReader(rows))[-1]


def figures(case):
    pool = last_row(case, "meltPoolDimensions", "tracks.csv")
    solid = last_row(case, "solidificationConditions", "tracks.csv")
    energy = last_row(case, "energyBalance", "energyBalance.csv")
    return [("pool length [um]", 1e6 * float(pool["length_m"])),
            ("pool width [um]", 1e6 * float(pool["width_m"])),
            ("pool depth [um]", 1e6 * float(pool["depth_m"])),
            ("peak temperature [K]", float(pool["peakTemperature_K"])),
            ("solidification events", float(solid["events"])),
            ("mean G [K/m]", float(solid["G_mean"])),
            ("mean R [m/s]", float(solid["R_mean"])),
            ("end time [us]", 1e6 * float(energy["time"])),
            ("absorbed energy [J]", float(energy["absorbedEnergy_J"])),
            ("enthalpy change [J]", float(energy["enthalpyChange_J"])),
            ("relative imbalance", float(energy["relativeImbalance"]))]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bed", required=True, help="study directory whose layer-01/dem and floor.stl are finished "
                        "(only read)")
    parser.add_argument("--build", default=os.environ["PBF_BUILD_DIR"], help="build directory of the solver")
    parser.add_argument("--delay", type=float, default=2e-6, help="beam off before the track [s]")
    parser.add_argument("--track", type=float, default=30e-6, help="beam on along track 1 [s]")
    parser.add_argument("--cooling", type=float, default=60e-6, help="beam off after it, at most [s]")
    parser.add_argument("--keep", help="keep the cases in this new directory (default: removed)")
    args = parser.parse_args()
    bed = saved_bed(os.path.abspath(args.bed))
    environment = build_environment(args.build)
    span = {"delay": args.delay, "track": args.track, "cooling": args.cooling}
    work = args.keep or tempfile.mkdtemp(prefix="graded-mesh-")
    if args.keep:
        os.makedirs(work)
    results = {}
    try:
        for name, uniform_mesh in (("uniform", True), ("graded", False)):
            case = prepare(bed, os.path.join(work, name), uniform_mesh, span)
            steps, cpu = melt(case, environment)
            per_step = sum(s["cpu"] for s in steps) / len(steps)
            results[name] = (cells(case), len(steps), per_step, cpu, figures(case))
            print("%s: %d cells, %d steps, CPU %.3f s a step (%.0f s in all)" % ((name,) + results[name][:4]),
                  flush=True)
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)
    (uc, us, up, _, uf), (gc, gs, gp, _, gf) = results["uniform"], results["graded"]
    print("\ncells: uniform %d, graded %d (%.3f); steps %d, %d; CPU a step %.3f, %.3f s (%.3f)"
          % (uc, gc, gc / uc, us, gs, up, gp, gp / up))
    print("\n| | uniform | graded | difference |\n|---|---|---|---|")
    for (name, u), (_, g) in zip(uf, gf):
        difference = "%+.2f %%" % (100 * (g / u - 1)) if u else "%+.3g" % (g - u)
        print("| %s | %.6g | %.6g | %s |" % (name, u, g, difference))


if __name__ == "__main__":
    main()
