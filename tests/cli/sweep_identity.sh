#!/usr/bin/env bash
# The same sweep, byte for byte, whatever runs it: one thread, two threads, two shards merged, and (when
# given an mpiexec) two MPI ranks. Usage: sweep_identity.sh WORKCELL JOB [MPIEXEC]
set -euo pipefail
workcell=$1 job=$2 mpiexec=${3:-}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
args=(sweep "$job" --policies none,binary,remaining,wait,greedy --seeds 1-40)
"$workcell" "${args[@]}" --threads 1 --out "$dir/one" >/dev/null
"$workcell" "${args[@]}" --threads 2 --out "$dir/two" >/dev/null
"$workcell" "${args[@]}" --shard 1/2 --out "$dir/s1" >/dev/null
"$workcell" "${args[@]}" --shard 2/2 --out "$dir/s2" >/dev/null
"$workcell" sweep merge "$dir/s1" "$dir/s2" --out "$dir/merged" >/dev/null
others=(two merged)
if [ -n "$mpiexec" ]; then
  "$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$workcell" "${args[@]}" --threads 1 --out "$dir/mpi" >/dev/null
  others+=(mpi)
fi
for other in "${others[@]}"; do
  for f in episodes.csv summary.json makespan.svg paired.svg; do
    if ! cmp -s "$dir/one/$f" "$dir/$other/$f"; then
      echo "sweep_identity: $other/$f differs from the one-thread run" >&2
      diff "$dir/one/$f" "$dir/$other/$f" | head -5 >&2
      exit 1
    fi
  done
  echo "sweep_identity: $other gives the same files"
done
[ "$(wc -l <"$dir/one/episodes.csv")" -eq 201 ] || { echo "sweep_identity: expected 200 rows" >&2; exit 1; }
