"""The figures of the solidMelting2D comparison (run by ./Allrun, which makes the runs; README.md says what they are).

From the three finished cases (the tutorial, the tutorial with the Lee
rate constant raised, and meltPoolFoam's): the melt front of each (the
liquid fraction integrated along horizontal lines at a quarter, half and
three quarters of the height, i.e. the melted length from the hot wall,
and the melted fraction of the cavity) at the four write times, their
differences, the front's shape at the end time; the solvers' steps, CPU
and wall times; and meltPoolFoam's time-step limits and iterations. The
fields are read through pbf_study.foam_fields; meltPoolFoam's 0/Cy and
0/Cz (postProcess -func writeCellCentres) place the cells. Figures only;
nothing is asserted.
"""
import argparse
import os
import re
import sys

sys.path.insert(0, os.path.join(os.environ["PBF_ROOT"], "workflow"))
from pbf_study.bridge import read_entry  # noqa: E402
from pbf_study.foam_fields import read_internal_field as field  # noqa: E402 (the fields' one reader)

NAMES = ["L(z=H/4) mm", "L(z=H/2) mm", "L(z=3H/4) mm", "melted %"]
ICO = "icoReactingMultiphaseInterFoam"


class Cavity:
    """The tutorial's mesh, uniform in y and z: its cells' rows along z and the spacing."""

    def __init__(self, case):
        cy = field(case + "/0/Cy")
        cz = field(case + "/0/Cz")
        self.n = len(cy)
        self.ys = sorted(set(round(y, 9) for y in cy))
        self.zs = sorted(set(round(z, 9) for z in cz))
        self.dy = (self.ys[-1] - self.ys[0]) / (len(self.ys) - 1)
        self.dz = (self.zs[-1] - self.zs[0]) / (len(self.zs) - 1)
        self.width, self.height = len(self.ys) * self.dy, len(self.zs) * self.dz
        self.row = [self.zs.index(round(z, 9)) for z in cz]

    def melted_lengths(self, f):
        """The melted length [mm] of each row: the liquid fraction integrated along it."""
        per_row = [0.0] * len(self.zs)
        for i in range(self.n):
            per_row[self.row[i]] += f[i] * self.dy * 1e3
        return per_row

    def length_at(self, per_row, q):
        """The melted length at height q*H, linear between the two rows about it."""
        zq = min(max(q * self.height, self.zs[0]), self.zs[-1])
        below = max(k for k in range(len(self.zs) - 1) if self.zs[k] <= zq)
        w = (zq - self.zs[below]) / self.dz
        return (1 - w) * per_row[below] + w * per_row[below + 1]

    def fronts(self, f):
        per_row = self.melted_lengths(f)
        return [self.length_at(per_row, q) for q in (0.25, 0.5, 0.75)] + [100 * sum(f) / self.n]  # uniform cells


def timename(t):
    return "%.6g" % t


def compare(cavity, liquid, end, reference, other, table):
    """The largest relative differences of the fronts and of the melted fraction, other against reference."""
    if table:
        print("  %-7s %-13s %10s %10s %10s %9s" % ("t [s]", "quantity", reference, other, "difference", "rel."))
    worst, worst_melted = 0.0, 0.0
    for t in [end * k / 4 for k in (1, 2, 3, 4)]:
        for name, x, y in zip(NAMES, cavity.fronts(liquid(reference, t)), cavity.fronts(liquid(other, t))):
            rel = (y - x) / x if x > 0 else float("nan")
            if name == "melted %":
                worst_melted = max(worst_melted, abs(rel))
            else:
                worst = max(worst, abs(rel))
            if table:
                print("  %-7s %-13s %10.3f %10.3f %10.3f %8.1f%%" % (timename(t), name, x, y, y - x, 100 * rel))
    return worst, worst_melted


def read_log(case, application):
    with open(os.path.join(case, "log." + application)) as lines:
        return lines.read().splitlines()


def steps_and_times(lines):
    """Time steps, and the last ExecutionTime and ClockTime [s]."""
    last = [line.split() for line in lines if line.startswith("ExecutionTime")][-1]
    return sum(1 for line in lines if line.startswith("Time = ")), float(last[2]), float(last[6])


def per_step(lines, field_name):
    """(solves, linear-solver iterations) a step of `Solving for <field_name>` lines."""
    steps = sum(1 for line in lines if line.startswith("Time = "))
    iterations = [int(line.split()[-1]) for line in lines if "Solving for %s" % field_name in line]
    return len(iterations) / steps, sum(iterations) / steps


def limits(lines):
    """How many steps each time-step limit set, by name."""
    counts = {}
    for line in lines:
        for limit in re.findall(r"limited by ([a-zA-Z ]*)", line):
            limit = " ".join(limit.split())
            counts[limit] = counts.get(limit, 0) + 1
    return ", ".join("%s %d steps" % (limit, counts[limit]) for limit in sorted(counts))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lee-c", required=True, help="the Lee rate constant of the second tutorial run, as set")
    parser.add_argument("tutorial", help="the tutorial's finished case")
    parser.add_argument("tutorial_lee_c", help="the tutorial's finished case with the Lee constant raised")
    parser.add_argument("ours", help="meltPoolFoam's finished case, with 0/Cy and 0/Cz")
    args = parser.parse_args()
    lee_c = args.lee_c
    end = float(read_entry(os.path.join(args.ours, "system", "controlDict"), "endTime"))
    fast = "ico-C" + lee_c
    runs = {"ico": (args.tutorial, "alpha.liquid"), fast: (args.tutorial_lee_c, "alpha.liquid"),
            "ours": (args.ours, "liquidFraction")}
    cavity = Cavity(args.ours)

    def liquid(run, t):
        directory, name = runs[run]
        return field("%s/%s/%s" % (directory, timename(t), name), cavity.n)

    print("solidMelting2D-comparison: gallium melting from the side (Gau and Viskanta 1986),")
    print("  tutorial mesh 1 x 130 x 100 = 13000 cells (8.89 x 6.35 cm, 0.68 x 0.635 mm), 0..%s s" % timename(end))
    print("  (the tutorial runs to 1200 s: shortened), both maxCo 1, maxDeltaT 1 s, PIMPLE 1 x 3 correctors")
    print("  icoReactingMultiphaseInterFoam: tutorial as is (Lee C 40 1/s at 302.78 K, VollerPrakash Cu 1e7),")
    print("    and again with Lee C %s 1/s (%s: closer to melting at the melting point)" % (lee_c, fast))
    print("  meltPoolFoam: mushy range 302.68-302.88 K, darcyConstant 1e7, beta 1.2e-4 1/K, L 8.016e4 J/kg")
    print()

    worst, worst_melted = compare(cavity, liquid, end, "ico", "ours", True)
    print("  (L: melted length from the hot wall, the liquid fraction integrated along the line;")
    print("   ico: alpha.liquid, ours: liquidFraction; cavity width %.2f mm, height %.2f mm)"
          % (cavity.width * 1e3, cavity.height * 1e3))
    print("  largest relative difference of the front: %.1f %% (goal <= 5 %%: %s), of the melted fraction %.1f %%"
          % (100 * worst, "met" if worst <= 0.05 else "NOT met", 100 * worst_melted))
    for reference, other in ((fast, "ours"), ("ico", fast)):
        print("  %s against %s: largest relative difference of the front %.1f %%, of the melted fraction %.1f %%"
              % ((other, reference) + tuple(100 * x for x in compare(cavity, liquid, end, reference, other, False))))
    # The front's shape at the end: its bulges are the convection cells, whose
    # number and heights a single-height comparison is most sensitive to.
    heights = [k / 10 for k in range(11)]
    print("  front at t = %s s, melted length [mm] from the bottom (z/H) to the top:" % timename(end))
    print("  %-9s" % "z/H" + "".join("%6.1f" % q for q in heights))
    for run in runs:
        per_row = cavity.melted_lengths(liquid(run, end))
        print("  %-9s" % run + "".join("%6.1f" % cavity.length_at(per_row, q) for q in heights))

    ico_log, fast_log = read_log(args.tutorial, ICO), read_log(args.tutorial_lee_c, ICO)
    ours_log = read_log(args.ours, "meltPoolFoam")
    print()
    print("  %-32s %8s %12s %12s %14s" % ("solver", "steps", "CPU [s]", "wall [s]", "CPU ms/step"))
    for label, lines in ((ICO, ico_log), ("  the same, Lee C " + lee_c, fast_log), ("meltPoolFoam", ours_log)):
        steps, cpu, wall = steps_and_times(lines)
        print("  %-32s %8d %12.1f %12d %14.2f" % (label, steps, cpu, wall, 1e3 * cpu / steps))
    (_, ico_cpu, ico_wall), (_, fast_cpu, _), (_, ours_cpu, ours_wall) = map(steps_and_times,
                                                                             (ico_log, fast_log, ours_log))
    print("  speed-up ico/ours: CPU %.2fx, wall %.2fx (goal >= 3x: %s); %s/ours: CPU %.2fx"
          % (ico_cpu / ours_cpu, ico_wall / ours_wall, "met" if ico_cpu / ours_cpu >= 3 else "NOT met", fast,
             fast_cpu / ours_cpu))

    passes = [int(line.split()[2]) for line in ours_log if line.startswith("Liquid fraction:")]
    alpha_min = [line.split() for line in ours_log if re.search(r"Min\(alpha.metal\)", line)][-1][-4]

    def solves(lines):
        count, iterations = per_step(lines, "T,")
        return "T %.2f solves, %.1f iterations" % (count, iterations)

    print("  meltPoolFoam: time step limited by: %s" % limits(ours_log))
    print("    liquid-fraction iterations %.2f per step (max %d), %d step(s) not converged, %d warning line(s)"
          % (sum(passes) / len(passes), max(passes),
             sum(1 for line in ours_log if "liquid fraction not converged" in line),
             sum(1 for line in ours_log if "warning" in line.lower())))
    print("    per step: %s; p_rgh %.1f PCG iterations (ico: %.1f, %s)"
          % (solves(ours_log), per_step(ours_log, "p_rgh")[1], per_step(ico_log, "p_rgh")[1], solves(ico_log)))
    print("    min alpha.metal at the end %s" % alpha_min)


if __name__ == "__main__":
    main()
