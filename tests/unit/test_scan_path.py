"""workflow/pbf_study/scan_path.py, the one writer (and reader) of
meltPoolFoam's constant/scanPath: the raster makeScanPath writes, every
double with all its digits, read back exactly, the beam's energy, and
malformed lines named. Pure Python, well under a second."""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "workflow"))
from pbf_study.scan_path import (DWELL, MOVE, beam_energy, dwell, format_scan_path, move,  # noqa: E402
                                 raster, read_scan_path, write_scan_path)


class ScanPath(unittest.TestCase):

    def test_bidirectional_raster(self):
        text = format_scan_path(raster((1e-4, 2e-4, 0.0), 1e-3, 360.0, 0.6, hatch=1e-4, tracks=2,
                                       turnaround=1e-4), ["a comment"])
        self.assertEqual(text, "# a comment\n"
                               "1 0.0001 0.0002 0.0 0 0.0\n"
                               "0 0.0011 0.0002 0.0 360.0 0.6\n"
                               "0 0.0011 0.00030000000000000003 0.0 0 1.0\n"
                               "0 0.0001 0.00030000000000000003 0.0 360.0 0.6\n")

    def test_unidirectional_raster_jumps_back_in_the_turnaround(self):
        segments = raster((0.0, 0.0, 0.0), 3.0, 1.0, 1.0, hatch=4.0, tracks=2, turnaround=2.0,
                          unidirectional=True, delay=0.5)
        self.assertEqual(segments, [(DWELL, 0.0, 0.0, 0.0, 0, 0.5), (MOVE, 3.0, 0.0, 0.0, 1.0, 1.0),
                                    (MOVE, 0.0, 4.0, 0.0, 0, 2.5), (MOVE, 3.0, 4.0, 0.0, 1.0, 1.0)])

    def test_written_and_read_back_exactly(self):
        segments = [dwell((1 / 3, 2e-5, -1e-300), 1e-4), move((0.1 + 0.2, 5e-5, 0.0), 0.6, 123.456789),
                    dwell((0.3, 5e-5, 0.0), 3e-4, power=7)]
        with tempfile.TemporaryDirectory() as work:
            file = os.path.join(work, "scanPath")
            write_scan_path(file, segments, ["mode x y z power value"])
            self.assertEqual(read_scan_path(file), [tuple(float(v) for v in s) for s in segments])
            self.assertEqual([type(s[0]) for s in read_scan_path(file)], [int] * 3)

    def test_beam_energy_is_power_times_time(self):
        segments = raster((0.0, 0.0, 0.0), 2e-4, 150.0, 0.5, hatch=1e-4, tracks=3, turnaround=1e-4, delay=1e-4)
        self.assertAlmostEqual(beam_energy(segments), 3 * 150.0 * 2e-4 / 0.5, delta=1e-15)
        self.assertAlmostEqual(beam_energy([dwell((0, 0, 0), 2.0, power=3.0), move((1, 0, 0), 0.5, 4.0),
                                            dwell((1, 0, 0), 1.0, power=5.0)]), 6 + 8 + 5, delta=1e-12)

    def test_bad_input_is_an_error(self):
        with self.assertRaisesRegex(ValueError, "several tracks need a positive --hatch"):
            raster((0, 0, 0), 1.0, 1.0, 1.0, tracks=2, turnaround=1.0)
        with self.assertRaisesRegex(ValueError, "several tracks need a positive --turnaround"):
            raster((0, 0, 0), 1.0, 1.0, 1.0, tracks=2, hatch=1.0)
        with self.assertRaisesRegex(ValueError, "length and speed must be positive"):
            raster((0, 0, 0), 1.0, 1.0, 0.0)
        with self.assertRaisesRegex(ValueError, "not \\(2, 0, 0, 0, 0, 0\\)"):
            format_scan_path([(2, 0, 0, 0, 0, 0)])
        with tempfile.TemporaryDirectory() as work:
            file = os.path.join(work, "scanPath")
            with open(file, "w") as out:
                out.write("# mode x y z power value\n1 0 0 0 0 0\n\n0 1e-4 0 zero 150 0.5\n")
            with self.assertRaisesRegex(ValueError, "scanPath:4: expected `mode x y z power value`.*zero"):
                read_scan_path(file)

    def test_make_scan_path_writes_through_the_module(self):
        arguments = ["--start", "1e-4", "2e-4", "0", "--length", "1e-3", "--hatch", "1e-4", "--tracks", "2",
                     "--power", "360", "--speed", "0.6", "--turnaround", "1e-4"]
        written = subprocess.run([sys.executable, os.path.join(ROOT, "openfoam-solver", "tools", "makeScanPath")]
                                 + arguments, check=True, capture_output=True, text=True).stdout
        self.assertEqual(written, format_scan_path(
            raster((1e-4, 2e-4, 0.0), 1e-3, 360.0, 0.6, hatch=1e-4, tracks=2, turnaround=1e-4),
            ["meltPoolFoam scan path: mode x y z power value",
             "mode 0: move to (x y z) at speed value [m/s]; mode 1: dwell value [s]",
             "written by: makeScanPath " + " ".join(arguments)]))


if __name__ == "__main__":
    unittest.main(verbosity=2)
