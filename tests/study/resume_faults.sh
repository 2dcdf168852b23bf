#!/usr/bin/env bash
# Resuming a study from what a kill or a fault leaves, on copies of the
# finished run 1 of study.quick (a CTest fixture) with its last stages
# removed, so that each case reruns only a few stages:
#
#     resume_faults.sh kills ROOT BUILD_DIR   (CTest: study.resume_faults)
#   1. killed while the melt's metal volume was being integrated (layer 2's
#      cfd.tmp with the solver finished and a cut-off
#      postProcessing/metalVolume file): the next Allrun integrates afresh
#      and ends with run 1's layers.csv and tracks.csv (a second
#      postProcess would write volFieldValue_0.dat beside the old file);
#   2. a stage's wall time cut off (the disk filled as it was appended: a
#      short write leaves "cfd 40" without its newline, and the next
#      stage's line runs on from it): the next Allrun ends the same way;
#   3. a study started before the studyDict had launcher and decomposition
#      (its parameters-run.json without them), continued with the values
#      its melts ran with (mpirun -np {ranks}, x slabs): the next Allrun
#      ends the same way; with another decomposition it is refused;
#   4. a rank of the solver crashed (SIGSEGV) in layer 2's melt after its
#      0.5 ms write: the same Allrun continues that melt from the write, says so,
#      and finishes; layer 1's results are run 1's, and the crashed layer's
#      metal mass and energy balances close within the study's limits
#      (its figures are another realisation of the melt, as after a kill);
#
#     resume_faults.sh disk ROOT BUILD_DIR    (CTest: study.disk_faults)
#   5. full disk: the copy on a tmpfs with room for little more than it:
#      Allrun stops (exit 1) naming the stage and the full file system, and
#      keeps no half-written output as finished; with the tmpfs made larger
#      the next Allrun redoes only those and ends with run 1's results;
#   6. read-only: the copy on a read-only mount: Allrun stops (exit 1)
#      naming the read-only file system; remounted writable, the next
#      Allrun ends the same way.
#      Mounting needs root (or CAP_SYS_ADMIN): without it, exit 77 (skipped).
set -euo pipefail
mode=$1
root="$(cd "${2:-$(dirname "$0")/../..}" && pwd)"
export PBF_BUILD_DIR="${3:-${PBF_BUILD_DIR:-$root/build}}"
export PBF_ROOT="$root"
once="$PBF_BUILD_DIR/tests/study.quick/once"
[ -f "$once/results/layers.csv" ] || { echo "no finished quick study in $once: run study.quick first"; exit 1; }
work="$(mktemp -d)"
mnt="$work/mnt"
mkdir "$mnt"
cleanup() { umount "$mnt" 2> /dev/null || true; rm -rf "$work"; }
trap cleanup EXIT

# A copy of run 1 without layer 2's sample and results/, in DIR (its
# pictures are kept: rendering again would only make the test slower).
unfinished_copy() {
    cp -r "$once" "$1"
    rm -rf "$1/layer-02/sample" "$1/results"
}

redone() {   # redone LOG: the stages a run ran, "layer k/2 stage running;" each
    grep -o "layer [0-9]/2  [a-z]* *running" "$1" | tr -s ' ' | tr '\n' ';'
}

same_results() {   # same_results DIR WHAT
    for result in layers.csv tracks.csv; do
        cmp "$once/results/$result" "$1/results/$result" || { echo "$2: $result differs from run 1's"; exit 1; }
    done
}

expect_stop() {   # expect_stop LOG WHAT PATTERN...: Allrun failed, its output has every pattern
    local log=$1 what=$2; shift 2
    for pattern in "$@"; do
        grep -qF -- "$pattern" "$log" || { echo "$what: no '$pattern' in:"; cat "$log"; exit 1; }
    done
    echo "$what: stopped:"
    sed -n '/pbf-study: error/,$p' "$log" | head -n 12 | sed 's/^/    /'
}

if [ "$mode" = kills ]; then
    # 1. Killed during the integration of the melt's metal volume.
    unfinished_copy "$work/metal-volume"
    case="$work/metal-volume/layer-02/cfd"
    [ -f "$case/solved" ] || { echo "run 1's layer 2 cfd has no 'solved' marker"; exit 1; }
    mv "$case" "$case.tmp"
    file=$(ls "$case.tmp"/postProcessing/metalVolume/*/volFieldValue.dat)
    head -n "$(grep -c '^#' "$file")" "$file" > "$file.cut"   # the header only: cut off before the rows
    mv "$file.cut" "$file"
    "$work/metal-volume/Allrun" > "$work/metal-volume.log" 2>&1 \
        || { echo "killed metal volume: the study did not continue"; tail -n 30 "$work/metal-volume.log"; exit 1; }
    [ "$(redone "$work/metal-volume.log")" = "layer 2/2 cfd running;layer 2/2 sample running;" ] \
        || { echo "killed metal volume: the rerun ran $(redone "$work/metal-volume.log")"; exit 1; }
    ! grep -q "^Time = " "$case/log.meltPoolFoam.1" 2>/dev/null || { echo "killed metal volume: the melt ran again"; exit 1; }
    same_results "$work/metal-volume" "killed metal volume"
    echo "killed metal volume: the rerun integrated afresh ($(ls "$case"/postProcessing/metalVolume/*/)) and wrote run 1's results"

    # 2. A wall time cut off.
    unfinished_copy "$work/wall-times"
    printf 'cfd 40' >> "$work/wall-times/layer-02/wall-times"
    "$work/wall-times/Allrun" > "$work/wall-times.log" 2>&1 \
        || { echo "cut-off wall time: the study did not continue"; tail -n 30 "$work/wall-times.log"; exit 1; }
    same_results "$work/wall-times" "cut-off wall time"
    echo "cut-off wall time: the rerun redid only $(redone "$work/wall-times.log") and wrote run 1's results"

    # 3. Started before launcher and decomposition were studyDict entries.
    unfinished_copy "$work/before-launcher"
    python3 - "$work/before-launcher/parameters-run.json" << 'PY'
import json, sys
record = json.load(open(sys.argv[1]))
del record["launcher"], record["decomposition"]
json.dump(record, open(sys.argv[1], "w"))
PY
    sed -i 's/^launcher .*/launcher "mpirun -np {ranks}";/' "$work/before-launcher/system/studyDict"
    sed 's/split (2 1 1)/split (1 2 1)/' -i "$work/before-launcher/system/studyDict"
    if "$work/before-launcher/Allrun" > "$work/before-launcher.log" 2>&1 \
        || ! grep -q "changed since this study was started (decomposition/split)" "$work/before-launcher.log"; then
        echo "started before the launcher: another decomposition was not refused"; cat "$work/before-launcher.log"; exit 1
    fi
    sed 's/split (1 2 1)/split (2 1 1)/' -i "$work/before-launcher/system/studyDict"
    "$work/before-launcher/Allrun" > "$work/before-launcher.log" 2>&1 \
        || { echo "started before the launcher: the study did not continue"; tail -n 30 "$work/before-launcher.log"; exit 1; }
    same_results "$work/before-launcher" "started before the launcher"
    echo "started before the launcher: continued with mpirun -np {ranks} on x slabs (another split refused)"

    # 4. The solver crashed after a write.
    unfinished_copy "$work/crash"
    rm -rf "$work/crash/layer-02/cfd"
    case="$work/crash/layer-02/cfd.tmp"
    setsid "$work/crash/Allrun" > "$work/crash.log" 2>&1 &
    leader=$!
    process_tree() { echo "$1"; for child in $(pgrep -P "$1" || true); do process_tree "$child"; done; }
    solver=""
    for _ in $(seq 1200); do
        # The 0.5 ms write is complete once the solver has begun a later step.
        if [ -d "$case/processor0/0.0005" ] && awk '$1 == "Time" && $2 == "=" && $3 + 0 > 0.0005 { found = 1 } END { exit !found }' \
                "$case/log.meltPoolFoam" 2> /dev/null; then
            # One rank of the two (run 1 melts on 2): the launcher ends the other.
            for pid in $(process_tree "$leader"); do
                [ "$(cat "/proc/$pid/comm" 2> /dev/null)" = meltPoolFoam ] && solver=$pid
            done
            break
        fi
        kill -0 "$leader" 2> /dev/null || break
        sleep 0.5
    done
    [ -n "$solver" ] || { kill -KILL $(process_tree "$leader") 2> /dev/null; echo "crash: never saw layer 2's melt past its 0.5 ms write"; cat "$work/crash.log"; exit 1; }
    kill -SEGV "$solver"
    wait "$leader" || { echo "crash: the study did not finish"; tail -n 30 "$work/crash.log"; exit 1; }
    grep -q "meltPoolFoam failed at t = .*; continuing from its write at 0.0005 s" "$work/crash.log" \
        || { echo "crash: no continuation from the 0.5 ms write reported"; cat "$work/crash.log"; exit 1; }
    first=$(awk '$1 == "Time" && $2 == "=" { print $3; exit }' "$work/crash/layer-02/cfd/log.meltPoolFoam")
    python3 -c "import sys; sys.exit(not 0.0005 < float('$first') < 0.0006)" \
        || { echo "crash: the continued run began at t = $first, not just after 0.0005"; exit 1; }
    python3 "$root/tests/study/compare_results.py" "$once/results" "$work/crash/results" --layers 1 > /dev/null \
        || { echo "crash: layer 1's results differ from run 1's"; exit 1; }
    python3 - "$work/crash/results/layers.csv" << 'PY'
import csv, sys
row = [r for r in csv.DictReader(open(sys.argv[1])) if r["layer"] == "2"][0]
mass, energy = float(row["relativeMetalMassChange"]), float(row["relativeEnergyImbalance"])
print("crash: layer 2 continued: relative metal mass change %.2e, energy imbalance %.2e" % (mass, energy))
sys.exit(not (abs(mass) < 5e-3 and abs(energy) < 2e-2))
PY
    echo "crash: $(grep -o 'meltPoolFoam failed at t = [^;]*; continuing from its write at [0-9.e-]* s' "$work/crash.log")"
    exit 0
fi

[ "$mode" = disk ] || { echo "usage: resume_faults.sh kills|disk [ROOT [BUILD_DIR]]"; exit 2; }
if ! mount -t tmpfs -o size=1m tmpfs "$mnt" 2> /dev/null; then
    echo "cannot mount a tmpfs here (needs root or CAP_SYS_ADMIN): skipped"; exit 77
fi
umount "$mnt"

# 5. The full disk.
unfinished_copy "$work/trimmed"
size_kb=$(( $(du -sk "$work/trimmed" | cut -f1) + 256 ))
mount -t tmpfs -o "size=${size_kb}k" tmpfs "$mnt"
cp -r "$work/trimmed" "$mnt/study"
echo "full disk: a tmpfs of $size_kb kB, $(df -k --output=avail "$mnt" | tail -n 1 | tr -d ' ') kB free with the study on it"
if "$mnt/study/Allrun" > "$work/full.log" 2>&1; then
    echo "full disk: Allrun did not stop"; cat "$work/full.log"; exit 1
fi
expect_stop "$work/full.log" "full disk" "stage sample failed" "is full" "run Allrun again"
[ ! -e "$mnt/study/layer-02/sample" ] && [ ! -e "$mnt/study/results" ] \
    || { echo "full disk: a half-written sample or results/ was kept as finished"; exit 1; }
mount -o remount,size=64m "$mnt"
"$mnt/study/Allrun" > "$work/full-2.log" 2>&1 || { echo "full disk: the study did not continue"; tail -n 30 "$work/full-2.log"; exit 1; }
rerun=$(redone "$work/full-2.log")
[ "$rerun" = "layer 2/2 sample running;" ] || { echo "full disk: the retry ran: $rerun"; exit 1; }
same_results "$mnt/study" "full disk"
echo "full disk: with space, the next Allrun redid only $rerun and wrote run 1's results"
umount "$mnt"

# 6. The read-only study directory (root writes to any directory it may
# not, so a read-only bind mount).
cp -r "$work/trimmed" "$work/readonly"
mount --bind "$work/readonly" "$mnt"
mount -o remount,ro,bind "$mnt"
if "$mnt/Allrun" > "$work/readonly.log" 2>&1; then
    echo "read-only: Allrun did not stop"; cat "$work/readonly.log"; exit 1
fi
expect_stop "$work/readonly.log" "read-only" "Read-only file system" "run Allrun again"
mount -o remount,rw,bind "$mnt"
"$mnt/Allrun" > "$work/readonly-2.log" 2>&1 || { echo "read-only: the study did not continue"; tail -n 30 "$work/readonly-2.log"; exit 1; }
same_results "$mnt" "read-only"
echo "read-only: made writable, the next Allrun wrote run 1's results"
