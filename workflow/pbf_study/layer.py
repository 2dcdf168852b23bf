"""The stages of one layer (design.md, data flow): floor, dem, bed, cfd, sample,
and render (the layer's pictures, pictures.py).

Each stage is one method that writes its output into `tmp` (staging.Stage
renames it into place) and reads only finished outputs of earlier stages;
the steps of the longer ones are the methods after it. The seeds of the
raking are in seeds.py, the check of the STL floors in surfaces.py, and
what a killed melt restarts from in restart.py.
"""
import csv
import glob
import math
import os
import shutil
import sys

from .bridge import executable as bridge, read_dictionary, read_summary
from .geometry import number
from .pictures import render_layer
from .restart import discard_incomplete_writes, ended_solid, keep_earlier_log, latest_time, solver_times
from .seeds import layer_seeds
from .staging import StageError, clock, remove, run
from .surfaces import check_stl

STAGES = ("floor", "dem", "bed", "cfd", "sample", "render")
GRAVITY = 9.81   # [m/s^2], in.rake's gravity (passed to it)
RESUMABLE = ("cfd",)   # a melt killed after a write continues from that time
# A failure here is a warning: the layer's results stand, the next layers
# run, and the next Allrun tries the stage again.
OPTIONAL = ("render",)
PREPARED = "prepared"  # in cfd.tmp once the case is set up: its end time
SOLVED = "solved"      # in cfd.tmp once the melt has run to its end (and been reconstructed)


def project_file(*parts):
    return os.path.join(os.environ["PBF_ROOT"], *parts)


class Layer:
    def __init__(self, study, geometry, index, directory, previous, report, progress_seconds):
        self.study = study
        self.geometry = geometry
        self.number = index             # 1-based
        self.directory = directory
        self.previous = previous          # the Layer below, or None
        self.report = report              # prints a progress line of a long stage
        self.progress_seconds = progress_seconds

    def path(self, *parts):
        return os.path.join(self.directory, *parts)

    def log(self, stage):
        return self.path("log." + stage)

    def on_ranks(self, command):
        """command on the study's ranks: through its launcher, or as it is on one rank."""
        ranks = self.study["ranks"]
        if ranks == 1:
            return command
        return [word.format(ranks=ranks) for word in self.study["launcher"]] + command

    # ------------------------------------------------------------ floor
    def floor(self, tmp):
        """Layer 1: the flat platform; then the surface the layer below was sampled to."""
        if self.previous is None:
            g = self.geometry
            run([sys.executable, project_file("liggghts-inputs", "meshes", "make_meshes.py"), "floor", tmp,
                 "0", number(g.length), "0", number(g.width), number(g.platform(1))], self.log("floor"))
        else:
            surface = self.previous.path("sample", "floor.stl")
            check_stl(surface)
            shutil.copyfile(surface, tmp)
        check_stl(tmp)

    # -------------------------------------------------------------- dem
    def dem(self, tmp):
        """LIGGGHTS pours the supply and rakes it over the floor: in tmp the
        bed that is melted (also as .vtp), and in tmp/replicate-N the beds
        raked again with other seeds for the bed statistics
        (raking/replicates)."""
        check_stl(self.path("floor.stl"))
        for replicate in range(self.study["raking"]["replicates"]):
            outdir = self.replicate_directory(tmp, replicate)
            log = self.replicate_log("dem", replicate)
            command = ["stdbuf", "-o0", os.environ.get("PBF_LIGGGHTS", "liggghts-pbf"),
                       "-in", project_file("liggghts-inputs", "in.rake"), "-log", "none"]
            for name, value in self.rake_variables(outdir, replicate).items():
                command += ["-var", name, str(value)]
            run(self.on_ranks(command), log)
            if not os.path.isfile(os.path.join(outdir, "particles.dump")):
                raise StageError("LIGGGHTS wrote no particles.dump (log: %s)" % log)
            self.mass_account(outdir)
        # ParaView: this LIGGGHTS build has no VTK dump.
        run([bridge(), "particles-vtp", "--dump", os.path.join(tmp, "particles.dump"),
             "--out", os.path.join(tmp, "particles.vtp")], self.log("dem-vtp"))

    # Rake number `replicate` (0-based) of a layer is kept in <stage>/replicate-N
    # and log.<stage>-replicate-N, N = replicate + 1; the first, the bed that
    # is melted, in <stage>/ and log.<stage> themselves.
    @staticmethod
    def replicate_directory(directory, replicate):
        return directory if replicate == 0 else os.path.join(directory, "replicate-%d" % (replicate + 1))

    def replicate_log(self, stage, replicate):
        return self.log(stage if replicate == 0 else "%s-replicate-%d" % (stage, replicate + 1))

    def rake_variables(self, outdir, replicate=0):
        """in.rake's -var values for this layer's raking number `replicate` (0: the bed that is melted)."""
        s, g = self.study, self.geometry
        powder, supply, raking = s["powder"], s["supply"], s["raking"]
        seed, seed_psd = layer_seeds(powder["seed"], self.number, replicate)
        zplat, zblade = g.platform(self.number), g.blade(self.number)
        return {
            "outdir": outdir,
            "meshtool": project_file("liggghts-inputs", "meshes", "make_meshes.py"),
            "decks": project_file("liggghts-inputs"),
            "floor": self.path("floor.stl"),
            "seed": seed, "seed_psd": seed_psd,
            "xplat_lo": 0, "xplat_hi": number(g.length), "ylo": 0, "yhi": number(g.width),
            "zplat": number(zplat), "zlo": number(g.bottom),
            # The supply is poured onto its floor at the blade's height. The
            # box reaches twice the pour's height above it, where the blade
            # heaps the powder up its face (seen at E 1e9: particles leaving
            # a box 50 um above the pour's top), and at least as high as a
            # particle thrown up at twice the blade's speed rises, (2 v)^2 /
            # 2 g (4.6 mm at 150 mm/s): at gamma 0.98 mJ/m^2 the default
            # study's rakes lost 36-69 of 2400 particles through a top 1.1
            # mm above the blade, and none through one 5 mm above it.
            "zins_lo": number(zblade + 5e-6), "zins_hi": number(zblade + supply["height"]),
            "zhi": number(zblade + max(2 * supply["height"], 2 * raking["bladeSpeed"] ** 2 / GRAVITY)),
            "xsup": supply["length"], "npart": supply["particles"],
            "dosing": supply["dosingFactor"], "packing": supply["layerPacking"],
            "gravity": GRAVITY,
            "vblade": raking["bladeSpeed"], "gap": raking["gap"], "dtfrac": raking["timeStepFraction"],
            "runin": raking["runIn"],
            "dens": powder["density"], "E": powder["youngsModulus"], "nu": powder["poissonsRatio"],
            "rest": powder["restitution"], "fric": powder["friction"], "rfric": powder["rollingFriction"],
            "gamma": powder["surfaceEnergy"], "d50": powder["d50"], "gsd": powder["gsd"],
        }

    # -------------------------------------------------------------- bed
    def bed(self, tmp):
        """The bridge's bed metrics of every raked bed (the melted one in
        tmp, the replicates in tmp/replicate-N), and the melted bed's
        height map as PNG."""
        g = self.geometry
        for replicate in range(self.study["raking"]["replicates"]):
            outdir = self.replicate_directory(tmp, replicate)
            run([bridge(), "bed-metrics",
                 "--dump", os.path.join(self.replicate_directory(self.path("dem"), replicate), "particles.dump"),
                 "--out", outdir, "--window", "0", number(g.length), "0", number(g.width),
                 "--floor-height", number(self.floor_height()), "--blade-height", number(g.blade(self.number)),
                 "--periodic", "y"], self.replicate_log("bed", replicate))
        run([sys.executable, project_file("surface-bridge", "scripts", "plot-height-map"),
             os.path.join(tmp, "height-map-1.csv"), os.path.join(tmp, "height-map.png")], self.log("bed-plot"))

    def floor_height(self):
        """Mean height of the floor under the blade before spreading."""
        if self.previous is None:
            return self.geometry.platform(1)
        return float(self.previous.surface()["meanHeight"])

    def bed_metrics(self, replicate=0):
        with open(os.path.join(self.replicate_directory(self.path("bed"), replicate), "bed-metrics.csv")) as file:
            return next(csv.DictReader(file))

    def mass_account(self, dem=None):
        """in.rake's account of the layer's particles (the MASS line of its log in dem/), checked to close."""
        log = os.path.join(dem or self.path("dem"), "log.liggghts")
        with open(log) as file:
            lines = [line.split() for line in file if line.startswith("MASS: ")]
        if len(lines) != 1 or len(lines[0]) != 13:
            raise StageError("%s: expected one line 'MASS: inserted N platform N runin N supply N past N lost N'" % log)
        words = lines[0]
        account = {name: int(value) for name, value in zip(words[1::2], words[2::2])}
        parts = sum(account[name] for name in ("platform", "runin", "supply", "past", "lost"))
        if parts != account["inserted"] or account["lost"] < 0:
            raise StageError("%s: the particles do not add up: %s" % (log, " ".join(words[1:])))
        return account

    # -------------------------------------------------------------- cfd
    def cfd(self, tmp):
        """Voxelise the bed onto the solid below and melt it. A killed melt
        continues from its last complete write (the solver restarts from
        it, the function objects with their per-track records; the result
        agrees with an uninterrupted melt as far as the melt's sensitivity
        to round-off allows)."""
        prepared = os.path.join(tmp, PREPARED)
        if not os.path.exists(prepared):
            remove(tmp)
            end_time = self.prepare_cfd(tmp)
            # renamed into place, so that a kill cannot leave it empty
            with open(prepared + ".tmp", "w") as file:
                file.write("%r\n" % end_time)
            os.rename(prepared + ".tmp", prepared)
        with open(prepared) as file:
            end_time = float(file.read())
        self.melt(tmp, end_time)

    def prepare_cfd(self, tmp):
        """The case of this layer's melt in tmp, decomposed if ranks > 1; returns its end time."""
        self.voxelise(tmp)
        self.copy_template(tmp)
        self.set_materials_and_laser(tmp)
        end_time = self.set_scan_and_times(tmp)
        os.remove(self.path("log.foamDictionary"))   # the edits went well: nothing to read there
        run(["blockMesh", "-case", tmp], os.path.join(tmp, "log.blockMesh"))
        if self.study["ranks"] > 1:
            self.decompose(tmp)
        return end_time

    def voxelise(self, tmp):
        """The bridge's case of the raked bed on the first floor or on the solid of the layer below."""
        g, melt = self.geometry, self.study["melt"]
        below = (["--floor-height", number(g.platform(1))] if self.previous is None
                 else ["--solid-below", self.previous.path("cfd")])
        band = g.uniform_band(self.number)
        grading = [] if band is None else [
            "--uniform-band", number(band[0]), number(band[1]),
            "--expansion-ratio", str(g.grading["expansionRatio"]), "--max-cell-size", number(g.grading["maxCellSize"])]
        run([bridge(), "voxelise", "--dump", self.path("dem", "particles.dump"), "--out", tmp,
             "--bounds"] + [number(b) for b in g.cfd_bounds(self.number)]
            + ["--cell-size", number(g.cell_size), "--periodic", "y",
               "--temperature", str(melt["initialTemperature"])] + below + grading,
            self.path("log.voxelise"))
        shutil.move(self.path("log.voxelise"), os.path.join(tmp, "log.voxelise"))
        os.rename(os.path.join(tmp, os.path.basename(tmp) + ".foam"), os.path.join(tmp, "cfd.foam"))

    def copy_template(self, tmp):
        """cfdTemplate's constant, system and 0.orig files, except the mesh and the fields the bridge wrote."""
        template = self.study["cfdTemplate"]
        for part in ("constant", "system"):
            for source in glob.glob(os.path.join(template, part, "*")):
                if os.path.isfile(source) and os.path.basename(source) != "blockMeshDict":
                    shutil.copy(source, os.path.join(tmp, part))
        for source in glob.glob(os.path.join(template, "0.orig", "*")):
            if os.path.basename(source) not in ("alpha.metal", "T"):
                shutil.copy(source, os.path.join(tmp, "0"))

    def set_entry(self, tmp, file, entry, value):
        run(["foamDictionary", os.path.join(tmp, file), "-entry", entry, "-set", value],
            self.path("log.foamDictionary"))

    def set_materials_and_laser(self, tmp):
        s, laser = self.study, self.study["laser"]
        self.set_entry(tmp, "0/T", "boundaryField/zMin",
                       "{ type fixedValue; value uniform %s; }" % s["melt"]["initialTemperature"])
        self.set_entry(tmp, "constant/transportProperties", "metal", '{ #include "%s" }' % s["material"])
        self.set_entry(tmp, "constant/transportProperties", "gas", '{ #include "%s" }' % s["gas"])
        self.set_entry(tmp, "constant/heatSourceProperties", "absorptivity", str(laser["absorptivity"]))
        self.set_entry(tmp, "constant/heatSourceProperties", "heatSource", laser["model"])
        # The beam's radius: in the model's coefficients if the template has
        # them, else at the top level, where either model reads it.
        coefficients = laser["model"] + "Coeffs"
        in_template = read_dictionary(os.path.join(tmp, "constant", "heatSourceProperties"))
        self.set_entry(tmp, "constant/heatSourceProperties",
                       coefficients + "/radius" if isinstance(in_template.get(coefficients), dict) else "radius",
                       str(laser["radius"]))

    def set_scan_and_times(self, tmp):
        """The scan path, and the end and write times of the melt; returns the end time."""
        g, laser, melt = self.geometry, self.study["laser"], self.study["melt"]
        first_y = (g.width - (laser["tracks"] - 1) * laser["hatch"]) / 2
        if first_y < 0 or laser["trackStart"] + laser["trackLength"] > g.length:
            raise StageError("system/studyDict: %d tracks at laser/hatch %g m from x = %g m, %g m long, "
                             "do not fit the %g x %g m platform (domain/length, domain/width)"
                             % (laser["tracks"], laser["hatch"], laser["trackStart"], laser["trackLength"],
                                g.length, g.width))
        run([sys.executable, project_file("openfoam-solver", "tools", "makeScanPath"),
             "--start", number(laser["trackStart"]), number(first_y), number(g.platform(self.number)),
             "--length", number(laser["trackLength"]), "--hatch", number(laser["hatch"]),
             "--tracks", str(laser["tracks"]), "--power", str(laser["power"]), "--speed", str(laser["speed"]),
             "--turnaround", str(laser["turnaround"]), "--out", os.path.join(tmp, "constant", "scanPath")],
            self.path("log.makeScanPath"))
        scan_time = (laser["tracks"] * laser["trackLength"] / laser["speed"]
                     + (laser["tracks"] - 1) * laser["turnaround"])
        # The sample stage needs the last time on disk: end on a write time.
        intervals = math.ceil((scan_time + melt["coolingTime"]) / melt["writeInterval"] - 1e-9)
        end_time = intervals * melt["writeInterval"]
        self.set_entry(tmp, "system/controlDict", "endTime", number(end_time))
        self.set_entry(tmp, "system/controlDict", "writeInterval", number(melt["writeInterval"]))
        self.set_entry(tmp, "system/controlDict", "functions/meltPoolDimensions/referenceHeight",
                       number(g.platform(self.number)))
        self.set_entry(tmp, "system/controlDict", "functions/meltPoolDimensions/keyholeLimit",
                       number(self.keyhole_limit()))
        return end_time

    def keyhole_limit(self):
        """The lowest a keyhole may reach: the bottom of the uniform cells
        (mesh/grading/belowFloor under the floor), or, on a uniform mesh,
        one cell above the plate's bottom, which is held at the initial
        temperature."""
        band = self.geometry.uniform_band(self.number)
        return max(band[0], self.geometry.bottom) if band else self.geometry.bottom + self.geometry.cell_size

    def decompose(self, tmp):
        """decomposePar by the studyDict's decomposition into `ranks` subdomains."""
        decomposition = self.study["decomposition"]
        with open(os.path.join(tmp, "system", "decomposeParDict"), "w") as file:
            file.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                       "numberOfSubdomains %d;\nmethod %s;\ncoeffs { n (%d %d %d); }\n"
                       % (self.study["ranks"], decomposition["method"], *decomposition["split"]))
        run(["decomposePar", "-case", tmp], os.path.join(tmp, "log.decomposePar"))

    def melt(self, tmp, end_time):
        """The solver to end_time (once), then OpenFOAM's metal volume at the start and the end."""
        solved = os.path.join(tmp, SOLVED)
        if not os.path.exists(solved):
            self.solve(tmp, end_time)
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

    def solve(self, tmp, end_time):
        """meltPoolFoam from the last complete write (0 at first), reconstructed if decomposed."""
        ranks = self.study["ranks"]
        log = os.path.join(tmp, "log.meltPoolFoam")
        restart = discard_incomplete_writes(tmp, log)
        if restart > 0:
            keep_earlier_log(log)

        def progress(seconds):
            reached = max([restart] + solver_times(log))
            done = (reached - restart) / (end_time - restart)
            left = clock(seconds * (1 - done) / done) if done > 0 else "unknown"
            self.report("t = %.4g of %.4g s (%.1f %%), %s in this run, ~%s left at its pace"
                        % (reached, end_time, 100 * reached / end_time, clock(seconds), left))
        try:
            run(self.on_ranks(["meltPoolFoam", "-case", tmp] + (["-parallel"] if ranks > 1 else [])), log,
                watch=progress, every=self.progress_seconds)
        except StageError:
            with open(log, errors="replace") as file:
                reached = [line.strip() for line in file if "the keyhole reaches" in line]
            if reached:
                g = self.geometry
                entries = ("domain/substrate (the plate, now %g m)" % -g.bottom if g.grading is None else
                           "mesh/grading/belowFloor (the uniform cells under the floor, now %g m) and "
                           "domain/substrate (the plate, now %g m)" % (g.grading["belowFloor"], -g.bottom))
                raise StageError("layer %d's keyhole left the uniform cells (log: %s):\n  %s\nIn system/studyDict "
                                 "deepen %s and run ./Allrun again: the finished layers are kept and this melt "
                                 "starts afresh" % (self.number, log, reached[0], entries))
            raise
        if ranks > 1:
            run(["reconstructPar", "-case", tmp], os.path.join(tmp, "log.reconstructPar"))

    def metal_volumes(self):
        """OpenFOAM's volIntegrate(alpha.metal) at the start and the end of the melt."""
        # postProcess names the directory after the first time it ran at.
        dat = glob.glob(self.path("cfd", "postProcessing", "metalVolume", "*", "volFieldValue*.dat"))
        rows = []
        if dat:
            with open(dat[0]) as file:
                rows = [line.split() for line in file if line.strip() and not line.startswith("#")]
        if len(rows) != 2:
            raise StageError("%s: expected volIntegrate(alpha.metal) at 0 and at the last time (log: %s)"
                             % (dat[0] if dat else "no postProcessing/metalVolume", self.path("cfd", "log.metalVolume")))
        return float(rows[0][-1]), float(rows[1][-1])

    # ----------------------------------------------------------- sample
    def sample(self, tmp):
        """The bridge samples the solidified surface: the next layer's floor, height map, roughness."""
        run([bridge(), "sample", "--case", self.path("cfd"), "--out", tmp], self.log("sample"))
        check_stl(os.path.join(tmp, "floor.stl"))

    def surface(self):
        return read_summary(self.path("sample", "summary"))

    # ----------------------------------------------------------- render
    def render(self, tmp):
        render_layer(self, tmp)
