#!/usr/bin/env bash
# The cluster path for real (CTest: study.slurm; docs/cluster-slurm.md):
# etc/slurm/study.sbatch submitted with `sbatch --wait -n 2` to a one-node
# Slurm on this machine (etc/slurm/start-one-node-cluster starts it, or
# finds it running), on the quick study, with the launcher study.sbatch
# documents for a cluster, `srun -n {ranks}`: Open MPI's ranks started by
# Slurm (its PMIx), not by mpirun. Its results must be study.quick's
# mpirun run's within the 1 % of the decomposed test
# (tests/openfoam/decomposed_melt.sh; compare_results.py's default).
#
# Cheap: not the whole study again, but its second layer. The job runs the
# quick study in a copy of study.quick's finished run 1 (its fixture) with
# all of layer 2 removed, so that it rakes (LIGGGHTS on 2 ranks), measures,
# voxelises, melts (decomposePar, meltPoolFoam on 2 ranks, reconstructPar),
# samples and renders layer 2 again, on layer 1's surface, and writes
# results/ again: every stage of the loop, the two MPI ones through srun.
# Layer 2 is the layer to compare: with the same ranks and decomposition a
# melt is repeatable digit for digit (study.quick's run 3 redoes layer 2's
# melt and compares with cmp), so any difference is the launch's.
# The copy's parameters-run.json is removed: it records the launcher
# (mpirun) and the study refuses to continue with another; the launcher
# is the one parameter that changes, and what the test checks is that it
# does not change the results.
#
# Usage: slurm_study.sh ROOT BUILD_DIR. Exit 77 (skipped) when no Slurm is
# running and this user cannot start one (not root).
set -euo pipefail
root="$(cd "${1:-$(dirname "$0")/../..}" && pwd)"
export PBF_BUILD_DIR="${2:-${PBF_BUILD_DIR:-$root/build}}"
export PBF_ROOT="$root"
once="$PBF_BUILD_DIR/tests/study.quick/once"
[ -f "$once/results/layers.csv" ] || { echo "no finished quick study in $once: run study.quick first"; exit 1; }

SECONDS=0
if [ "$(id -u)" -eq 0 ]; then
    "$root/etc/slurm/start-one-node-cluster"
elif ! "$root/etc/slurm/start-one-node-cluster" --status; then
    echo "no Slurm running and not root: cannot start one (etc/slurm/start-one-node-cluster needs root)"
    exit 77
fi
echo "one-node Slurm up: ${SECONDS} s"

# The job's run stays for a look afterwards (the next run removes it).
work="$PBF_BUILD_DIR/tests/study.slurm"
rm -rf "$work"
mkdir -p "$work"
job_name="pbf-slurm-test-$$"
# A test killed at its timeout leaves no job behind.
trap 'scancel --name="$job_name" 2> /dev/null || true' EXIT
study="$work/quick-study"
cp -r "$once" "$study"
rm -rf "$study/layer-02" "$study/results" "$study/parameters-run.json"
sed -i 's/^launcher .*/launcher "srun -n {ranks}";/' "$study/system/studyDict"
grep -q '^launcher "srun -n {ranks}";$' "$study/system/studyDict" || { echo "could not set the launcher"; exit 1; }

SECONDS=0
cd "$work"
# (--time: a job that hangs ends within the test's timeout; the environment,
# PBF_ROOT and PBF_BUILD_DIR with it, goes with the job: sbatch's --export=ALL)
status=0
sbatch --wait -n 2 --time=25 --job-name="$job_name" --output="$work/slurm-%j.log" \
    "$root/etc/slurm/study.sbatch" "$study" > "$work/sbatch.out" 2>&1 || status=$?
cat "$work/sbatch.out"
job=$(awk '/^Submitted batch job/ { print $4 }' "$work/sbatch.out")
log="$work/slurm-$job.log"
[ "$status" -eq 0 ] || { echo "job $job failed (sbatch --wait: exit $status)"; tail -n 40 "$log" 2>/dev/null; exit 1; }
echo "job $job: ${SECONDS} s"
head -n 1 "$log"
grep -q "^study.sbatch: job $job on $(hostname -s), 2 tasks" "$log" || { echo "the job's log does not show 2 tasks on this node"; head -n 3 "$log"; exit 1; }
# Only layer 2 was run, every stage of it.
redone=$(grep -o "layer [0-9]/2  [a-z]* *running" "$log" | tr -s ' ' | tr '\n' ';')
[ "$redone" = "layer 2/2 floor running;layer 2/2 dem running;layer 2/2 bed running;layer 2/2 cfd running;layer 2/2 sample running;layer 2/2 render running;" ] \
    || { echo "the job ran: $redone"; tail -n 20 "$log"; exit 1; }
# Raked and melted on 2 ranks started by srun.
layer="$study/layer-02"
head -n 1 "$layer/log.dem" | grep -q '^\$ srun -n 2 stdbuf -o0 ' \
    && grep -qE "(2 by 1 by 1|1 by 2 by 1|1 by 1 by 2) MPI processor grid" "$layer/log.dem" \
    && head -n 1 "$layer/cfd/log.meltPoolFoam" | grep -q '^\$ srun -n 2 meltPoolFoam .* -parallel$' \
    && grep -q "^nProcs *: 2$" "$layer/cfd/log.meltPoolFoam" \
    || { echo "layer 2: dem or cfd did not run on 2 ranks through srun"; head -n 1 "$layer/log.dem" "$layer/cfd/log.meltPoolFoam"; exit 1; }
echo "layer 2's dem and cfd: 2 ranks through srun -n 2"
# (Not check_study.py: its check that each layer was raked on its own
# floor.stl reads the path in log.dem, which in the copied layer 1 is run
# 1's. The figures below are what it checks on run 1.)
# Against the mpirun run, all rows (layer 1's are its own, copied).
/usr/bin/python3 "$root/tests/study/compare_results.py" "$once/results" "$study/results"
for result in layers.csv tracks.csv; do
    if cmp -s "$once/results/$result" "$study/results/$result"; then
        echo "$result: identical to the mpirun run's"
    else
        echo "$result: within 1 % of the mpirun run's, not identical"
    fi
done
