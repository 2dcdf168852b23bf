#!/usr/bin/python3
"""Physical checks of a finished study directory (tests/study/quick_study.sh).

1. Every layer finished: results/layers.csv has a row per layer.
2. Particle volume in = voxelised volume: the spheres of each layer's
   dump inside the CFD window (cut by the window's x ends, its top and layer
   1's floor; y is periodic), integrated here from the dump independently of
   the bridge, against the particle volume the bridge put into the case
   (1e-6: the bridge is exact, the quadrature ~1e-9 where a plane cuts); and OpenFOAM's integral of the initial
   alpha.metal against that particle volume plus the solid below, within
   1 % (the bridge removes metal where a particle overlaps the solid below
   and reports it; more than 1 % would mean particles sunk into the floor).
3. The solid below layer k is what layer k-1 left: its volume plus the
   residue the bridge did not pass on (metal away from every surface in
   cells that held none at the start of layer k-1's melt,
   residueBelowVolume) equals the integral of layer k-1's final
   alpha.metal (1e-6: the same field summed by the bridge and by OpenFOAM,
   clamped to [0, 1]).
4. The melt conserves metal: final against initial integral within 0.5 %.
5. The sample holds the melted layer's metal: its metal volume (the alpha
   sum the next layer starts from) against OpenFOAM's final integral (1e-6);
   the volume under the sampled top surface is that plus the pores under
   unmelted particles it covers, reported with them (not a conservation
   figure: the next layer's solid is the field, cell for cell).
6. Layer k >= 2 was raked on layer k-1's solidified surface: its floor.stl is
   that surface, byte for byte, and LIGGGHTS read it.
7. The detached metal the melt created (metalDispersion) is a fraction of
   this layer's powder: the function object's last change in m^3 over the
   particle volume the bridge reported (1e-6: the CSV's 10 digits), so it
   read constant/voxeliseSummary as results/ reads it.
8. Every layer was raked bedReplicates times on the same floor with
   seeds of its own (the -var seed of each log.dem*, all different in the
   study), each rake's mass account closes, and the bed metrics' mean and
   sample standard deviation in layers.csv are those of the replicates'
   bed-metrics.csv (1e-12: the same numbers, re-averaged here).
"""
import csv
import glob
import os
import re
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow"))
from pbf_study.bridge import read_dictionary  # noqa: E402


def particle_rows(dump):
    """The particles of a LIGGGHTS dump's last snapshot, each a dict by column name."""
    with open(dump) as file:
        lines = file.read().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    names = lines[start].split()[2:]
    return [dict(zip(names, map(float, line.split()))) for line in lines[start + 1:] if line.strip()]


def spheres(dump):
    return [(r["x"], r["z"], r["radius"]) for r in particle_rows(dump)]


def disc_inside(rho, x, length):
    """Area of discs of radius rho centred at x inside the strip 0 <= x <= length."""
    import numpy as np

    def beyond(d):   # segment of the disc beyond a line at signed distance d from its centre
        d = np.clip(d / np.maximum(rho, 1e-300), -1.0, 1.0)
        return rho ** 2 * (np.arccos(d) - d * np.sqrt(1.0 - d * d))
    return np.pi * rho ** 2 - beyond(x) - beyond(length - x)


def window_volume(particles, length, floor, top):
    """Sphere volume inside 0 <= x <= length, floor <= z <= top (floor None: no floor),
    integrated over z with z = zc + r sin(theta), which makes the integrand smooth;
    20,000 points give ~1e-12 of a sphere."""
    import numpy as np
    theta = np.linspace(-np.pi / 2, np.pi / 2, 20001)
    total = 0.0
    for x, zc, r in particles:
        z = zc + r * np.sin(theta)
        rho = r * np.cos(theta)
        keep = (z <= top) & (z >= (floor if floor is not None else -np.inf))
        integrand = np.where(keep, disc_inside(rho, x, length), 0.0) * r * np.cos(theta)
        total += np.trapz(integrand, theta)
    return total


def check_replicates(layer, row, check, failures):
    """Check 8 for one layer; returns the seeds of its rakes."""
    n = int(row["bedReplicates"])
    names = [""] + ["replicate-%d" % (r + 1) for r in range(1, n)]
    seeds, beds = [], []
    for name in names:
        log = open(os.path.join(layer, "log.dem" + ("-" + name if name else "")), errors="replace").readline()
        seeds.append(int(re.search(r"-var seed (\d+)", log).group(1)))
        if os.path.abspath(os.path.join(layer, "floor.stl")) not in log:
            print("%s %s: not raked on the layer's floor.stl: %s" % (os.path.basename(layer), name or "dem", log))
            failures.append("%s %s floor" % (layer, name or "dem"))
        with open(os.path.join(layer, "dem", name, "log.liggghts")) as file:
            words = [line.split() for line in file if line.startswith("MASS: ")][0]
        account = {key: int(value) for key, value in zip(words[1::2], words[2::2])}
        parts = sum(account[key] for key in ("platform", "runin", "supply", "past", "lost"))
        print("%s %s: seed %d, mass account %s, parts %d" % (os.path.basename(layer), name or "(melted bed)",
                                                              seeds[-1], " ".join(words[1:]), parts))
        if parts != account["inserted"]:
            failures.append("%s %s mass account" % (layer, name or "dem"))
        with open(os.path.join(layer, "bed", name, "bed-metrics.csv")) as file:
            beds.append(next(csv.DictReader(file)))
    for metric, column in (("coverage", "coverage"), ("packingFraction", "packingFraction"),
                           ("meanBedHeight_m", "meanBedHeight")):
        values = [float(bed[metric]) for bed in beds]
        unit = "_m" if metric.endswith("_m") else ""
        check("%s: mean %s over %d rakes" % (os.path.basename(layer), metric, n),
              float(row[column + "_mean" + unit]), statistics.mean(values), 1e-12)
        if n > 1:
            print("%s: %s of the %d rakes: %s, std %.4g (layers.csv %s)" % (
                os.path.basename(layer), metric, n, " ".join("%.4g" % v for v in values),
                statistics.stdev(values), row[column + "_std" + unit]))
            check("%s: std %s over %d rakes" % (os.path.basename(layer), metric, n),
                  float(row[column + "_std" + unit]), statistics.stdev(values), 1e-12)
    return seeds


def main(study, layers):
    failures = []

    def check(what, value, reference, tolerance):
        error = value / reference - 1 if reference else value
        ok = abs(error) <= tolerance
        print("%-62s %.6e vs %.6e  %+.2e (tolerance %.0e)  %s"
              % (what, value, reference, error, tolerance, "ok" if ok else "FAILED"))
        if not ok:
            failures.append(what)

    with open(os.path.join(study, "results", "layers.csv")) as file:
        rows = list(csv.DictReader(file))
    if len(rows) != layers:
        print("results/layers.csv has %d rows, expected %d layers" % (len(rows), layers))
        return 1
    previous = None
    seeds = []
    for row in rows:
        k = int(row["layer"])
        layer = os.path.join(study, "layer-%02d" % k)
        summary = read_dictionary(os.path.join(layer, "cfd", "constant", "voxeliseSummary"))
        bounds = [float(v) for v in summary["bounds"].strip("()").split()]
        inside = window_volume(spheres(os.path.join(layer, "dem", "particles.dump")), bounds[1],
                               float(row["platformHeight_m"]) if k == 1 else None, bounds[5])
        particles = float(row["voxelisedParticleVolume_m3"])
        check("layer %d: particle volume in window (dump) vs bridge" % k, particles, inside, 1e-6)
        below = float(row["solidBelowVolume_m3"]) if k > 1 else \
            (bounds[1] - bounds[0]) * (bounds[3] - bounds[2]) * (float(row["platformHeight_m"]) - bounds[4])
        check("layer %d: initial alpha integral vs particles + solid below" % k,
              float(row["metalVolumeIn_m3"]), particles + below, 1e-2)
        if previous is not None:
            # the residue of the layer below is not passed on
            check("layer %d: solid below + residue dropped vs layer %d final alpha integral" % (k, k - 1),
                  float(row["solidBelowVolume_m3"]) + float(row["residueBelowVolume_m3"]),
                  float(previous["metalVolumeOut_m3"]), 1e-6)
            floor = open(os.path.join(layer, "floor.stl"), "rb").read()
            surface = open(os.path.join(study, "layer-%02d" % (k - 1), "sample", "floor.stl"), "rb").read()
            log = open(os.path.join(layer, "log.dem"), errors="replace").read()
            raked_on_surface = floor == surface and ("platform floor " + os.path.abspath(os.path.join(layer, "floor.stl"))) in log
            print("layer %d: raked on layer %d's sampled surface: %s" % (k, k - 1, raked_on_surface))
            if not raked_on_surface:
                failures.append("layer %d floor" % k)
        check("layer %d: final vs initial alpha integral" % k,
              float(row["metalVolumeOut_m3"]), float(row["metalVolumeIn_m3"]), 5e-3)
        check("layer %d: sampled metal volume vs final alpha integral" % k,
              float(row["sampledMetalVolume_m3"]), float(row["metalVolumeOut_m3"]), 1e-6)
        print("layer %d: volume under the sampled top surface %.6e m^3 = metal %+.2f %% (covered pores)"
              % (k, float(row["sampledSolidVolume_m3"]),
                 100 * (float(row["sampledSolidVolume_m3"]) / float(row["metalVolumeOut_m3"]) - 1)))
        dispersion = sorted(glob.glob(os.path.join(layer, "cfd", "postProcessing", "metalDispersion", "*",
                                                   "metalDispersion.csv")),
                            key=lambda f: float(os.path.basename(os.path.dirname(f))))
        with open(dispersion[-1]) as file:
            created = float(list(csv.DictReader(file))[-1]["detachedMetalChange_m3"])
        print("layer %d: detached metal created %.4g m^3 = %+.1f %% of the powder"
              % (k, created, 100 * float(row["detachedMetalCreatedFraction"])))
        check("layer %d: detached metal created / powder volume" % k,
              float(row["detachedMetalCreatedFraction"]) * particles, created, 1e-6)
        seeds += check_replicates(layer, row, check, failures)
        previous = row
    if len(set(seeds)) != len(seeds):
        print("the rakes of the study share seeds: %s" % seeds)
        failures.append("seeds")
    if failures:
        print("FAILED: " + ", ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], int(sys.argv[2])))
