#!/usr/bin/env bash
# One shard of a benchdragon sweep per Slurm array task; see docs/cluster.md.
#
# Submit with the sweep in the environment (sbatch passes it on: its
# default is --export=ALL) and the array numbered 1..N, the shard numbers:
#
#   export SCENE=$PWD/scenes/q2_collision.ron OUT=$PWD/results SHARDS=8
#   export SETS="--set path.pitch=0.40:0.60:0.001"
#   sbatch --array=1-$SHARDS docs/cluster/sweep.sbatch
#
# Then, when every task has finished, merge:
#   benchdragon sweep-merge results/q2_collision-sweep
#
# Every task runs with --resume: a task that is requeued or rerun by hand
# (sbatch --array=5 ...) continues from the points its shard file already
# holds, and a task whose shard is complete does nothing.
#SBATCH --job-name=benchdragon-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --output=benchdragon-sweep-%A_%a.log
set -euo pipefail
: "${SCENE:?SCENE: the scene file (an absolute path the nodes can read)}"
: "${SETS:?SETS: the --set arguments, e.g. --set path.pitch=0.40:0.60:0.01}"
: "${OUT:?OUT: the output folder (on a file system every node shares)}"
: "${SHARDS:?SHARDS: N, the number of array tasks (--array=1-N)}"
BENCHDRAGON="${BENCHDRAGON:-benchdragon}"
# rayon uses the cores Slurm gave the task.
export RAYON_NUM_THREADS="${SLURM_CPUS_PER_TASK:-1}"
# SETS holds several words (--set FIELD=VALUES ...): split on purpose.
# shellcheck disable=SC2086
exec "$BENCHDRAGON" sweep "$SCENE" $SETS --out "$OUT" --shard "env/$SHARDS" --resume --quiet
