#!/usr/bin/python3
"""Our fast path (LsapSolver) side by side with SciPy's linear_sum_assignment, on the cost families
of issue #14.

Each instance is generated here (numpy, seeded) and written to a temp file. Then, in each of ROUNDS
rounds, every instance is timed with scipy.optimize.linear_sum_assignment in this process and at once
by workcell_lsap_timer (our solver and the benchmark's textbook reference) on the same file, and each
side keeps its fastest time over the rounds. Timing the two sides of a row seconds apart, round after
round, makes a slow spell of the shared machine fall on both. Both sides time a solve the same way:
the loop count grows 1, 2, 5, 10, ... until one repeat lasts the minimum repeat time, and the fastest
repeat divided by the loop count is reported. The objectives of SciPy, ours and the reference must
agree within 1e-9 relative; the exit status is 1 when they do not, 2 on bad usage.

    /usr/bin/python3 bench/alloc/lsap_vs_scipy.py [TIMER] [--quick] [--rounds ROUNDS]

TIMER defaults to build/bench/workcell_lsap_timer under the repository. Needs the Debian packages
python3-scipy and python3-numpy (hence /usr/bin/python3, not a virtualenv's python).
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
    from scipy.optimize import linear_sum_assignment
except ImportError as error:  # pragma: no cover - environment problem, not a code path
    sys.exit(f"lsap_vs_scipy.py: {error}; install python3-scipy and python3-numpy and run with /usr/bin/python3")

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RELATIVE_TOLERANCE = 1e-9

# name, cost kind, share of incapable pairs, sizes (workers x tasks); the same as alloc_solve_bench.cpp
FAMILIES = [
    ("real", "real", 0.0, [(4, 4), (10, 10), (30, 30), (100, 100), (300, 300), (1000, 1000)]),
    ("tall", "real", 0.0, [(4, 1), (10, 3), (100, 30), (300, 100), (1000, 300)]),
    ("wide", "real", 0.0, [(4, 10), (4, 100), (30, 100), (100, 300), (300, 1000)]),
    ("tied", "integer", 0.0, [(100, 100), (300, 300), (1000, 1000)]),
    ("incapable", "real", 0.2, [(10, 10), (100, 100), (300, 300), (1000, 1000), (300, 100), (100, 300)]),
]


def make_instance(kind, incapable_share, workers, tasks, seed):
    """workers x tasks costs, +inf where incapable; min(workers, tasks) assignments always exist."""
    rng = np.random.default_rng(seed)
    if kind == "real":
        cost = rng.uniform(5.0, 80.0, size=(workers, tasks))
    else:
        cost = rng.integers(5, 10, size=(workers, tasks)).astype(np.float64)
    if incapable_share > 0:
        capable = rng.random((workers, tasks)) >= incapable_share
        # a hidden matching of the smaller side keeps the problem feasible for SciPy
        k = min(workers, tasks)
        capable[rng.permutation(workers)[:k], rng.permutation(tasks)[:k]] = True
        # and every task keeps at least one capable worker
        for j in np.flatnonzero(~capable.any(axis=0)):
            capable[rng.integers(workers), j] = True
        cost[~capable] = np.inf
    return np.ascontiguousarray(cost, dtype=np.float64)


def write_instance(path, cost):
    """rows, cols as little-endian int64, then the row-major little-endian doubles."""
    with open(path, "wb") as out:
        out.write(np.array(cost.shape, dtype="<i8").tobytes())
        out.write(cost.astype("<f8").tobytes())


def best_seconds_per_call(fn, min_repeat_s, repeats):
    """Fastest seconds per call, timeit-style (the same procedure as workcell_lsap_timer)."""

    def time_loops(loops):
        start = time.perf_counter()
        for _ in range(loops):
            fn()
        return time.perf_counter() - start

    fn()  # warm caches and the allocator
    scale = 1
    while True:
        best = None
        for step in (1, 2, 5):
            loops = step * scale
            best = time_loops(loops)
            if best >= min_repeat_s:
                break
        if best >= min_repeat_s:
            break
        scale *= 10
    for _ in range(repeats - 1):
        best = min(best, time_loops(loops))
    return best / loops


def same_objective(a, b):
    return abs(a - b) <= RELATIVE_TOLERANCE * max(1.0, abs(a), abs(b))


def main():
    parser = argparse.ArgumentParser(description="LsapSolver side by side with scipy.optimize.linear_sum_assignment")
    parser.add_argument(
        "timer",
        nargs="?",
        default=os.path.join(REPO, "build", "bench", "workcell_lsap_timer"),
        help="the workcell_lsap_timer executable (default: %(default)s)",
    )
    parser.add_argument("--quick", action="store_true", help="fewer, shorter repeats (a smoke run, noisier)")
    parser.add_argument("--rounds", type=int, default=3, help="rounds over every instance (default: %(default)s)")
    args = parser.parse_args()
    if args.rounds < 1:
        print("lsap_vs_scipy.py: --rounds must be at least 1", file=sys.stderr)
        return 2
    if not (os.path.isfile(args.timer) and os.access(args.timer, os.X_OK)):
        print(f"lsap_vs_scipy.py: {args.timer}: no such executable; build the target workcell_lsap_timer",
              file=sys.stderr)
        return 2
    min_repeat_s, repeats = (0.01, 2) if args.quick else (0.05, 5)

    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="lsap_vs_scipy.") as folder:
        rows = []  # family, workers, tasks, file, cost, scipy objective
        for index, (family, kind, share, sizes) in enumerate(FAMILIES):
            for workers, tasks in sizes:
                cost = make_instance(kind, share, workers, tasks, seed=[14, index, workers, tasks])
                path = os.path.join(folder, f"{family}_{workers}x{tasks}.bin")
                write_instance(path, cost)
                r, c = linear_sum_assignment(cost)
                rows.append((family, workers, tasks, path, cost, float(cost[r, c].sum())))

        scipy_best = {}  # path -> fastest seconds per call
        timed = {}       # path -> the timer's fields, with the fastest times over the rounds
        for _ in range(args.rounds):
            for family, workers, tasks, path, cost, objective in rows:
                seconds = best_seconds_per_call(lambda: linear_sum_assignment(cost), min_repeat_s, repeats)
                scipy_best[path] = min(seconds, scipy_best.get(path, seconds))
                command = [args.timer, "--min-repeat-time", str(min_repeat_s), "--repeats", str(repeats), path]
                run = subprocess.run(command, capture_output=True, text=True)
                if run.returncode != 0:
                    print(f"lsap_vs_scipy.py: {args.timer} exited with {run.returncode}:\n{run.stderr}", file=sys.stderr)
                    return 1
                for line in run.stdout.splitlines():
                    fields = line.split("\t")
                    if len(fields) != 8:
                        print(f"lsap_vs_scipy.py: unexpected timer line: {line!r}", file=sys.stderr)
                        return 1
                    previous = timed.get(fields[0])
                    if previous is not None:
                        fields[5] = str(min(float(fields[5]), float(previous[5])))
                        fields[7] = str(min(float(fields[7]), float(previous[7])))
                    timed[fields[0]] = fields

    print("ours (lsap) and the textbook reference against scipy.optimize.linear_sum_assignment, "
          f"fastest of {repeats} repeats of >= {min_repeat_s * 1e3:g} ms in each of {args.rounds} round(s)")
    print(f"{'family':<10} {'size':<10} {'scipy us':>12} {'ours us':>12} {'ours/scipy':>10} {'target':>6} "
          f"{'reference us':>12}")
    failures = []
    misses = 0
    for family, workers, tasks, path, _, scipy_objective in rows:
        scipy_seconds = scipy_best[path]
        size = f"{workers}x{tasks}"
        fields = timed.get(path)
        if fields is None:
            failures.append(f"{family} {size}: no line from the timer")
            continue
        _, _, _, status, ours_objective, ours_us, reference_objective, reference_us = fields
        if status != "optimal":
            failures.append(f"{family} {size}: ours returned status {status}, expected optimal")
        if not same_objective(float(ours_objective), scipy_objective):
            failures.append(f"{family} {size}: ours objective {ours_objective}, scipy {scipy_objective!r}")
        if reference_objective == "infeasible" or not same_objective(float(reference_objective), scipy_objective):
            failures.append(f"{family} {size}: reference objective {reference_objective}, scipy {scipy_objective!r}")
        scipy_us = scipy_seconds * 1e6
        ratio = float(ours_us) / scipy_us
        target = 1.5 if family == "tied" else 1.2
        mark = "  MISS" if ratio > target else ""
        misses += ratio > target
        print(f"{family:<10} {size:<10} {scipy_us:>12.2f} {float(ours_us):>12.2f} {ratio:>10.3f} {target:>6.2f} "
              f"{float(reference_us):>12.2f}{mark}")
    print(f"{misses} row(s) over target; {time.perf_counter() - started:.0f} s in all")

    if failures:
        print("objectives disagree:\n  " + "\n  ".join(failures), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
