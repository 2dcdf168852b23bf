"""meltPoolFoam's scan path (constant/scanPath): the one writer and reader of
its format for all the project's Python (openfoam-solver/tools/makeScanPath,
the workflow's cfd stage, the benchmarks, the verification checkers and
tests). The solver reads it (openfoam-solver/src/meltPoolModels/scanPath/
scanPath.H, which defines the format): one segment a line,

    mode  x  y  z  power  value

mode 0 (MOVE): in a straight line from the previous point to (x y z) at
speed `value` [m/s] with beam power `power` [W]; mode 1 (DWELL): at
(x y z) for `value` seconds with beam power `power`. The first line fixes
the start; `#` lines and blank lines are comments.

Numbers are written with repr, so that every double is written with all
its digits (and an int, such as a beam-off power of 0, as an int).
"""

MOVE, DWELL = 0, 1


def dwell(point, seconds, power=0):
    """A segment: the beam at `point` for `seconds`, with `power` (off by default)."""
    return (DWELL,) + tuple(point) + (power, seconds)


def move(point, speed, power=0):
    """A segment: the beam in a straight line to `point` at `speed` [m/s], with `power`."""
    return (MOVE,) + tuple(point) + (power, speed)


def raster(start, length, power, speed, hatch=0.0, tracks=1, turnaround=0.0, unidirectional=False,
           delay=0.0):
    """The segments of a raster of tracks along x, side by side in y at the
    hatch spacing, every other one back unless `unidirectional`: the beam
    off for `delay` at `start`, then each track at `power` and `speed`,
    and between two tracks the beam off while it moves to the next track's
    start in the `turnaround` time. ValueError if the arguments make no path."""
    if length <= 0 or speed <= 0 or power < 0 or tracks < 1 or turnaround < 0 or delay < 0:
        raise ValueError("length and speed must be positive, power, turnaround and delay non-negative, "
                         "tracks >= 1")
    if tracks > 1 and hatch <= 0:
        raise ValueError("several tracks need a positive --hatch")
    if tracks > 1 and turnaround <= 0:
        raise ValueError("several tracks need a positive --turnaround (the beam-off time between them)")
    x0, y0, z0 = start
    segments = [dwell((x0, y0, z0), delay)]
    for track in range(tracks):
        backwards = track % 2 == 1 and not unidirectional
        y = y0 + track * hatch
        xs, xe = (x0 + length, x0) if backwards else (x0, x0 + length)
        if track > 0:
            # Beam off while it moves to the next track's start in the turn-around time.
            previous_end = (x0 if (track - 1) % 2 == 1 and not unidirectional else x0 + length, y - hatch)
            jump = ((xs - previous_end[0]) ** 2 + hatch ** 2) ** 0.5
            segments.append(move((xs, y, z0), jump / turnaround))
        segments.append(move((xe, y, z0), speed, power))
    return segments


def _number(value):
    return str(value) if isinstance(value, int) else repr(float(value))


def format_scan_path(segments, comments=()):
    """The text of a scan-path file: a `# ` line for each comment, then one line a segment."""
    lines = ["# " + comment for comment in comments]
    for segment in segments:
        if len(segment) != 6 or segment[0] not in (MOVE, DWELL):
            raise ValueError("a scan-path segment is (mode 0 or 1, x, y, z, power, value), not %r" % (segment,))
        lines.append(" ".join([str(segment[0])] + [_number(v) for v in segment[1:]]))
    return "\n".join(lines) + "\n"


def write_scan_path(file, segments, comments=()):
    """Writes the segments (and comment lines) to `file` (constant/scanPath)."""
    with open(file, "w") as out:
        out.write(format_scan_path(segments, comments))


def read_scan_path(file):
    """The segments of a scan-path file, as (mode, x, y, z, power, value)
    with mode an int and the rest floats; ValueError naming the file and
    line of a line that is not six numbers with mode 0 or 1."""
    segments = []
    with open(file) as lines:
        for number, line in enumerate(lines, 1):
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            words = line.split()
            try:
                values = [float(word) for word in words]
            except ValueError:
                values = []
            if len(values) != 6 or values[0] not in (MOVE, DWELL):
                raise ValueError("%s:%d: expected `mode x y z power value` with mode 0 or 1, found '%s'"
                                 % (file, number, line.rstrip()))
            segments.append((int(values[0]),) + tuple(values[1:]))
    return segments


def beam_energy(segments):
    """The energy the beam emits along the path [J]: power times the time of each segment."""
    energy, previous = 0.0, None
    for mode, x, y, z, power, value in segments:
        point = (x, y, z)
        if previous is not None:
            length = sum((a - b) ** 2 for a, b in zip(point, previous)) ** 0.5
            energy += power * (length / value if mode == MOVE else value)
        elif mode == DWELL:
            energy += power * value
        previous = point
    return energy
