"""Stages that write into a temporary path and rename it into place.

A stage's output (a file or a directory) exists only once the stage has
finished, so a study killed at any moment resumes at the first stage whose
output is missing. The temporary path of an unfinished stage is removed
and the stage runs again from its start, which gives the same result as an
uninterrupted run; except in a resumable stage (the melt, which can take
hours), whose temporary directory is kept after a kill, so that its build
continues in it (the solver from its last written time); after a failure
it is kept for inspection (marked FAILED) and the retry starts afresh
(the melt itself first tries again from its last write: cfd.solve).
Each finished stage's wall time is kept beside its output
(<layer>/wall-times) for the estimates of the time left.
"""
import os
import shutil
import subprocess
import time


class StageError(Exception):
    pass


def project_file(*parts):
    """A file of the project (its decks, scripts and tools), under $PBF_ROOT."""
    return os.path.join(os.environ["PBF_ROOT"], *parts)


def remove(path):
    if os.path.isdir(path) and not os.path.islink(path):
        shutil.rmtree(path)
    elif os.path.lexists(path):
        os.remove(path)


def run(command, log, cwd=None, watch=None, every=600, env=None):
    """Runs command (in the environment env, by default this one), its
    output into the file log; StageError with the log's tail if it fails.

    watch, if given, is called every `every` seconds while it runs, with
    the seconds since it started (a progress report for long runs)."""
    with open(log, "w") as out:
        out.write("$ " + " ".join(command) + "\n")
        out.flush()
        try:
            process = subprocess.Popen(command, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, env=env)
        except FileNotFoundError:
            raise StageError("%s not found: source etc/bashrc and build the project (etc/build)" % command[0])
        start = time.monotonic()
        while True:
            try:
                code = process.wait(timeout=every if watch else None)
                break
            except subprocess.TimeoutExpired:
                watch(time.monotonic() - start)
    if code != 0:
        with open(log, errors="replace") as out:
            tail = "".join(out.readlines()[-25:])
        raise StageError("%s exited with %d (log: %s):\n%s" % (os.path.basename(command[0]), code, log, tail))


FAILED = "FAILED"   # in a resumable stage's temporary directory: start afresh
# Free bytes below which a failure is put down to a full disk: the tools'
# own messages about it may be lost (their logs are on that disk too).
NEARLY_FULL = 1 << 20


def full_disk(path):
    """What to do if the file system holding path is (nearly) full, else ''."""
    try:
        free = shutil.disk_usage(path).free
    except OSError:
        return ""
    if free >= NEARLY_FULL:
        return ""
    return ("the file system of %s is full (%d bytes free): free space there (or move the study) and "
            "run Allrun again" % (path, free))


class Stage:
    """One step of one layer: name, its output path, and the function that writes it.

    A resumable stage's build is given its temporary directory as the
    interrupted run left it (or none), and continues what it finds there."""

    def __init__(self, layer, name, output, build, resumable=False):
        self.layer = layer
        self.name = name
        self.output = output
        self.build = build
        self.resumable = resumable

    def done(self):
        return os.path.lexists(self.output)

    def execute(self):
        temporary = self.output + ".tmp"
        if not self.resumable or os.path.exists(os.path.join(temporary, FAILED)):
            remove(temporary)
        start = time.monotonic()
        try:
            self.build(temporary)
        except BaseException as error:
            if self.resumable and os.path.isdir(temporary) and not isinstance(error, KeyboardInterrupt):
                with open(os.path.join(temporary, FAILED), "w") as marker:
                    marker.write("%s\n" % error)
            raise
        os.rename(temporary, self.output)
        seconds = time.monotonic() - start
        with open(os.path.join(os.path.dirname(self.output), "wall-times"), "a") as times:
            times.write("%s %.1f\n" % (self.name, seconds))
        return seconds


def recorded_times(layer_directories):
    """Wall times of the finished stages, by stage name. A line cut short
    (the file is appended to after each stage; on a full disk the write
    can be short) is left out: the times are for estimates and
    wall-times.csv only."""
    times = {}
    for directory in layer_directories:
        try:
            with open(os.path.join(directory, "wall-times")) as file:
                for line in file:
                    try:
                        name, seconds = line.split()
                        times.setdefault(name, []).append(float(seconds))
                    except ValueError:
                        pass
        except FileNotFoundError:
            pass
    return times


def clock(seconds):
    seconds = int(round(seconds))
    return "%d:%02d:%02d" % (seconds // 3600, seconds // 60 % 60, seconds % 60)
