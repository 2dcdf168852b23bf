"""The pure parts of workflow/pbf_study, each against what it promises:
the studyDict's checks (schema, ranks against the split, the powder
against the platform), which entries may change while a study runs, the staging of a stage's output (renamed into
place only when finished; a resumable stage keeps what a kill left), the
restart bookkeeping of a killed melt (which write it restarts from), the
seeds of the rakes, the table of a layer's stages, and the cell counts
of the geometry. No LIGGGHTS, OpenFOAM or bridge; well under a second."""
import copy
import math
import os
import sys
import tempfile
import unittest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "workflow"))
from pbf_study import layer, restart, seeds, staging, study_dict  # noqa: E402
from pbf_study import study as run_study  # noqa: E402
from pbf_study.geometry import whole_cells  # noqa: E402


def default_entries():
    """A studyDict's entries as the reader returns them (text values), that of cases/studies/two-layer-study."""
    return {
        "material": "\"/m\"", "gas": "\"/g\"", "cfdTemplate": "\"/t\"",
        "layers": "2", "layerThickness": "60e-6", "ranks": "2", "launcher": '"mpirun -np {ranks}"',
        "decomposition": {"method": "simple", "split": "( 2 1 1 )"},
        "domain": {"length": "0.9e-3", "width": "0.5e-3", "substrate": "1.0e-3", "gasAbove": "0.1e-3"},
        "mesh": {"cellSize": "10e-6", "grading": {"belowFloor": "0.8e-3", "aboveBlade": "40e-6",
                                                  "expansionRatio": "1.5", "maxCellSize": "50e-6"}},
        "powder": {"d50": "31.9e-6", "gsd": "1.35", "density": "4490", "youngsModulus": "1e9",
                   "poissonsRatio": "0.33", "restitution": "0.5", "friction": "0.5", "rollingFriction": "0.05",
                   "surfaceEnergy": "0.98e-3", "seed": "32452843"},
        "supply": {"length": "0.5e-3", "height": "0.55e-3", "particles": "2400", "dosingFactor": "1.5",
                   "layerPacking": "0.55"},
        "raking": {"bladeSpeed": "0.15", "gap": "60e-6", "runIn": "0.2e-3", "timeStepFraction": "0.2",
                   "replicates": "3"},
        "laser": {"model": "firstHitGaussian", "power": "360", "speed": "0.6", "radius": "50e-6",
                  "absorptivity": "0.7", "tracks": "4", "hatch": "100e-6", "trackStart": "0.2e-3",
                  "trackLength": "0.5e-3", "turnaround": "1e-4"},
        "melt": {"initialTemperature": "298", "coolingTime": "1e-3", "writeInterval": "5e-4"},
    }


class StudyDictChecks(unittest.TestCase):
    """study_dict._check against SCHEMA: every entry checked, every error names the entry."""

    def check(self, entries):
        return study_dict._check(entries, study_dict.SCHEMA, "system/studyDict")

    def test_the_default_study_passes_with_its_values_converted(self):
        study = self.check(default_entries())
        self.assertEqual(study["layers"], 2)
        self.assertEqual(study["laser"]["power"], 360.0)
        self.assertEqual(study["decomposition"]["split"], [2, 1, 1])
        self.assertEqual(study["launcher"], ["mpirun", "-np", "{ranks}"])
        self.assertEqual(study["mesh"]["grading"]["maxCellSize"], 50e-6)

    def test_a_mistyped_entry_is_named_with_the_intended_one(self):
        entries = default_entries()
        entries["laser"]["powre"] = entries["laser"].pop("power")
        with self.assertRaisesRegex(study_dict.StudyDictError, r"unknown entry laser/powre \(did you mean laser/power\?\)"):
            self.check(entries)

    def test_a_missing_entry_is_named_with_its_meaning(self):
        entries = default_entries()
        del entries["raking"]["gap"]
        with self.assertRaisesRegex(study_dict.StudyDictError, r"missing entry raking/gap \(.+\): add it"):
            self.check(entries)

    def test_a_value_of_the_wrong_kind_is_refused(self):
        for scope, key, value, message in (("", "layers", "two", "positive whole number"),
                                           ("powder", "surfaceEnergy", "0", "positive number"),
                                           ("supply", "dosingFactor", "1.2", ">= 1.5"),
                                           ("laser", "model", "gaussian", "must be one of")):
            entries = default_entries()
            (entries[scope] if scope else entries)[key] = value
            with self.assertRaisesRegex(study_dict.StudyDictError, message, msg=key):
                self.check(entries)

    def test_grading_none_is_a_uniform_mesh(self):
        entries = default_entries()
        entries["mesh"]["grading"] = "none"
        self.assertIsNone(self.check(entries)["mesh"]["grading"])

    def test_too_few_particles_for_the_platform(self):
        entries = default_entries()
        entries["powder"]["gsd"] = "1"     # one size: the mean particle volume is pi/6 d50^3
        entries["supply"]["particles"] = "1500"
        study = self.check(entries)
        fill = math.ceil(1.1e-3 * 0.5e-3 * 60e-6 * 0.55 / (math.pi / 6 * 31.9e-6 ** 3))
        self.assertEqual(study_dict.particles_required(study), (fill, math.ceil(1.5 * fill)))
        with self.assertRaisesRegex(study_dict.StudyDictError, "supply/particles = 1500 is too few"):
            study_dict.check_powder_fits(study, "system/studyDict")
        study["supply"]["particles"] = math.ceil(1.5 * fill)
        study_dict.check_powder_fits(study, "system/studyDict")


class ChangesWhileRunning(unittest.TestCase):
    """study.check_unchanged: a study continues with the values it started
    with, but for the band's depth (any time: each layer has its own) and
    the plate (until a melt has finished: later windows share its bottom)."""

    def record_then(self, change, melted):
        study = {"mesh": {"grading": {"belowFloor": 5e-4}}, "domain": {"substrate": 7e-4}, "layers": 2,
                 "launcher": ["mpirun", "-np", "{ranks}"]}
        with tempfile.TemporaryDirectory() as work:
            self.assertEqual(run_study.check_unchanged(work, study), [])
            changed = copy.deepcopy(study)
            change(changed)
            result = run_study.check_unchanged(work, changed, melted)
            self.assertEqual(run_study.check_unchanged(work, changed, melted), [])   # recorded
            return result

    def test_the_band_may_deepen_after_a_melt(self):
        deeper = lambda s: s["mesh"]["grading"].update(belowFloor=7e-4)
        self.assertEqual(self.record_then(deeper, melted=True), ["mesh/grading/belowFloor"])

    def test_the_plate_may_thicken_only_before_a_melt_has_finished(self):
        thicker = lambda s: s["domain"].update(substrate=9e-4)
        self.assertEqual(self.record_then(thicker, melted=False), ["domain/substrate"])
        with self.assertRaisesRegex(study_dict.StudyDictError, r"domain/substrate\).*only until a layer's melt"):
            self.record_then(thicker, melted=True)

    def test_any_other_change_is_refused(self):
        with self.assertRaisesRegex(study_dict.StudyDictError, r"changed since this study was started \(layers\)"):
            self.record_then(lambda s: s.update(layers=3), melted=False)


class Staging(unittest.TestCase):
    """staging.Stage: an output exists only once its stage has finished."""

    def test_the_output_appears_only_when_the_build_has_finished(self):
        with tempfile.TemporaryDirectory() as work:
            output = os.path.join(work, "dem")

            def build(tmp):
                os.makedirs(tmp)
                self.assertFalse(os.path.exists(output))
                open(os.path.join(tmp, "particles.dump"), "w").close()
            stage = staging.Stage(None, "dem", output, build)
            self.assertFalse(stage.done())
            stage.execute()
            self.assertTrue(stage.done())
            self.assertTrue(os.path.isfile(os.path.join(output, "particles.dump")))
            self.assertFalse(os.path.exists(output + ".tmp"))
            self.assertEqual(list(staging.recorded_times([work])), ["dem"])

    def test_a_failed_stage_leaves_no_output_and_starts_afresh(self):
        with tempfile.TemporaryDirectory() as work:
            output = os.path.join(work, "bed")
            seen = []

            def failing(tmp):
                seen.append(os.path.exists(tmp))
                os.makedirs(tmp)
                raise staging.StageError("bad dump")
            stage = staging.Stage(None, "bed", output, failing)
            for _ in range(2):
                with self.assertRaises(staging.StageError):
                    stage.execute()
            self.assertEqual(seen, [False, False])   # the second run did not see the first's tmp
            self.assertFalse(stage.done())

    def test_a_resumable_stage_continues_in_what_a_kill_left(self):
        with tempfile.TemporaryDirectory() as work:
            output = os.path.join(work, "cfd")
            os.makedirs(output + ".tmp")
            open(os.path.join(output + ".tmp", "0.0005"), "w").close()   # an earlier run's write
            found = []
            staging.Stage(None, "cfd", output, lambda tmp: found.extend(os.listdir(tmp)), resumable=True).execute()
            self.assertEqual(found, ["0.0005"])

    def test_a_resumable_stage_that_failed_starts_afresh(self):
        with tempfile.TemporaryDirectory() as work:
            output = os.path.join(work, "cfd")

            def failing(tmp):
                os.makedirs(tmp, exist_ok=True)
                raise staging.StageError("diverged")
            with self.assertRaises(staging.StageError):
                staging.Stage(None, "cfd", output, failing, resumable=True).execute()
            self.assertTrue(os.path.isfile(os.path.join(output + ".tmp", staging.FAILED)))
            found = []

            def again(tmp):
                found.append(os.path.exists(tmp))
                os.makedirs(tmp)
            staging.Stage(None, "cfd", output, again, resumable=True).execute()
            self.assertEqual(found, [False])

    def test_a_cut_line_of_the_wall_times_is_left_out(self):
        with tempfile.TemporaryDirectory() as work:
            with open(os.path.join(work, "wall-times"), "w") as file:
                file.write("floor 0.5\ndem 790.9\ndem 12.5\nbed")
            self.assertEqual(staging.recorded_times([work]), {"floor": [0.5], "dem": [790.9, 12.5]})


class RestartBookkeeping(unittest.TestCase):
    """restart.discard_incomplete_writes: a write counts once the solver started the step after it."""

    def case(self, work, times, log_lines, processors=0):
        directories = [os.path.join(work, "processor%d" % p) for p in range(processors)] or [work]
        for directory in directories:
            for t in times:
                os.makedirs(os.path.join(directory, t))
        os.makedirs(os.path.join(work, "postProcessing", "energyBalance", "0.001"))
        os.makedirs(os.path.join(work, "postProcessing", "energyBalance", "0"))
        log = os.path.join(work, "log.meltPoolFoam")
        with open(log, "w") as file:
            file.write("".join(line + "\n" for line in log_lines))
        return log

    def test_the_write_the_solver_was_in_is_removed(self):
        for processors in (0, 2):
            with tempfile.TemporaryDirectory() as work:
                log = self.case(work, ["0", "0.0005", "0.001"],
                                ["Time = 0.0004", "Time = 0.0005", "Time = 0.000501", "Time = 0.001"], processors)
                self.assertEqual(restart.discard_incomplete_writes(work, log), 0.0005)
                first = os.path.join(work, "processor0") if processors else work
                self.assertEqual([t for t, _ in restart.time_directories(first)], [0.0, 0.0005])
                self.assertEqual([t for t, _ in restart.time_directories(
                    os.path.join(work, "postProcessing", "energyBalance"))], [0.0])

    def test_an_ended_run_keeps_its_last_write(self):
        with tempfile.TemporaryDirectory() as work:
            log = self.case(work, ["0", "0.0005", "0.001"], ["Time = 0.0005", "Time = 0.001", "End"])
            self.assertEqual(restart.discard_incomplete_writes(work, log), 0.001)

    def test_the_earlier_runs_logs_count_too(self):
        with tempfile.TemporaryDirectory() as work:
            log = self.case(work, ["0", "0.0005"], [])
            with open(log + ".1", "w") as file:
                file.write("Time = 0.0005\nTime = 0.00051\n")
            self.assertEqual(restart.discard_incomplete_writes(work, log), 0.0005)
            restart.keep_earlier_log(log)
            self.assertTrue(os.path.isfile(log + ".2"))

    def test_the_times_of_a_log(self):
        with tempfile.TemporaryDirectory() as work:
            log = os.path.join(work, "log")
            with open(log, "w") as file:
                file.write("Time = 1e-06\n\nTime = 2e-06\nTime = bad line\nAll metal solid at t = 0.004\n")
            self.assertEqual(restart.solver_times(log), [1e-06, 2e-06])
            self.assertTrue(restart.ended_solid(log))
            self.assertEqual(restart.solver_times(os.path.join(work, "missing")), [])


class Seeds(unittest.TestCase):
    def test_every_rake_of_a_study_has_primes_of_its_own(self):
        pairs = [seeds.layer_seeds(32452843, k, r) for k in range(1, 6) for r in range(3)]
        values = [v for pair in pairs for v in pair]
        self.assertEqual(len(values), len(set(values)))
        for v in values:
            self.assertTrue(v > 10000 and all(v % d for d in range(2, int(v ** 0.5) + 1)), v)
        self.assertEqual(seeds.layer_seeds(32452843, 1), seeds.layer_seeds(32452843, 1, 0))


class LayerStages(unittest.TestCase):
    def test_the_stages_in_the_order_of_the_data_flow(self):
        self.assertEqual(layer.STAGES, ("floor", "dem", "bed", "cfd", "sample", "render"))
        outputs = {name: output for name, _, output in layer.STAGE_TABLE}
        self.assertEqual(outputs["floor"], "floor.stl")
        self.assertEqual(outputs["render"], "pictures")
        self.assertTrue(set(layer.RESUMABLE) <= set(layer.STAGES) and set(layer.OPTIONAL) <= set(layer.STAGES))

    def test_the_replicates_beside_the_melted_bed(self):
        self.assertEqual(layer.Layer.replicate_directory("dem", 0), "dem")
        self.assertEqual(layer.Layer.replicate_directory("dem", 2), os.path.join("dem", "replicate-3"))
        one = layer.Layer({"ranks": 1, "launcher": ["mpirun", "-np", "{ranks}"]}, None, 1, "/s/layer-01",
                          None, print, 600)
        self.assertEqual(one.replicate_log("bed", 1), "/s/layer-01/log.bed-replicate-2")
        self.assertEqual(one.on_ranks(["meltPoolFoam"]), ["meltPoolFoam"])
        two = copy.copy(one)
        two.study = {"ranks": 2, "launcher": ["mpirun", "-np", "{ranks}"]}
        self.assertEqual(two.on_ranks(["meltPoolFoam", "-parallel"]), ["mpirun", "-np", "2", "meltPoolFoam", "-parallel"])


class Geometry(unittest.TestCase):
    def test_whole_cells(self):
        self.assertEqual(whole_cells(60e-6, 10e-6, "layerThickness", "f"), 6)
        with self.assertRaisesRegex(Exception, "not a whole number of cells"):
            whole_cells(65e-6, 10e-6, "layerThickness", "f")


if __name__ == "__main__":
    unittest.main()
