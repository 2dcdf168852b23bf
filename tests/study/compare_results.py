#!/usr/bin/python3
"""Compares the results/layers.csv and tracks.csv of two runs of a study.

Usage: compare_results.py RESULTS_A RESULTS_B [RELATIVE_TOLERANCE]

The files must have the same columns and rows; numbers may differ by the
relative tolerance (default 1e-2), anything else must be equal. Why not
byte for byte: a melt resumed from a written time restarts the solver from
the fields on disk, and its first step differs from the uninterrupted
one's in the last digits (~1e-11 relative in the temperature equation's
residual, seen); the melt's flow amplifies any such round-off (a restart
of the quick study at 0.5 ms changed its second track's mean R by 1.3e-4,
layer 2's figures by up to 2.4e-4 and layer 2's mean surface height, 1.8
um, by 1.7e-3), as it does a change of the number of ranks
(tests/openfoam/decomposed_melt.sh, whose 1 % this tolerance is).
Prints the largest difference of each file; exits 1 on any mismatch.
"""
import csv
import os
import sys


def compare(a, b, tolerance):
    with open(a) as fa, open(b) as fb:
        rows_a, rows_b = list(csv.reader(fa)), list(csv.reader(fb))
    problems, largest = [], (0.0, "")
    if len(rows_a) != len(rows_b) or (rows_a and rows_a[0] != rows_b[0]):
        return ["%s and %s: different columns or numbers of rows" % (a, b)], largest
    header = rows_a[0]
    for r, (row_a, row_b) in enumerate(zip(rows_a[1:], rows_b[1:]), start=2):
        for column, x, y in zip(header, row_a, row_b):
            try:
                u, v = float(x), float(y)
            except ValueError:
                if x != y:
                    problems.append("%s line %d, %s: %r against %r" % (os.path.basename(a), r, column, x, y))
                continue
            difference = abs(u - v) / max(abs(u), abs(v)) if u != v else 0.0
            if difference > largest[0]:
                largest = (difference, "line %d, %s: %s against %s" % (r, column, x, y))
            if difference > tolerance:
                problems.append("%s line %d, %s: %s against %s (%.2e)" % (os.path.basename(a), r, column, x, y, difference))
    return problems, largest


def main(argv):
    if len(argv) not in (3, 4):
        print(__doc__)
        return 2
    tolerance = float(argv[3]) if len(argv) == 4 else 1e-2
    status = 0
    for name in ("layers.csv", "tracks.csv"):
        problems, (difference, where) = compare(os.path.join(argv[1], name), os.path.join(argv[2], name), tolerance)
        print("%-4s %s: largest relative difference %.2e%s" % ("FAIL" if problems else "ok", name, difference,
                                                              " (%s)" % where if where else ""))
        for problem in problems:
            print("     " + problem)
        status |= bool(problems)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
