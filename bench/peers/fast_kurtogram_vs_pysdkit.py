"""Compare our fast kurtogram with PySDKit 0.5.0's on one 2^20-sample signal.

Called by fast_kurtogram_vs_pysdkit.sh with a scratch directory and the path
of our `fast_kurtogram` example binary. PySDKit removes the signal mean (the
2014 MATLAB behaviour), so ours runs with mean removal too. Ours runs on one
thread (RAYON_NUM_THREADS=1, like single-threaded NumPy) and on all cores.
"""

import json
import os
import resource
import subprocess
import sys
import time

import numpy as np
from pysdkit.utils import fast_kurtogram

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from peers import FS_HZ as FS, test_signal  # noqa: E402  (the signal of bench/peers.py)

NLEVEL = 8
N = 2**20
REPEATS = 5


def run_ours(ours: str, signal_path: str, matrix_path: str, threads):
    """One run of our example binary: (compute seconds, whole-process CPU
    seconds of all threads, file reading and writing included, report)."""
    environment = dict(os.environ)
    environment.pop("RAYON_NUM_THREADS", None)
    if threads is not None:
        environment["RAYON_NUM_THREADS"] = str(threads)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    result = subprocess.run(
        [ours, signal_path, str(FS), str(NLEVEL), "remove-mean", matrix_path],
        check=True,
        capture_output=True,
        text=True,
        env=environment,
    )
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime
    report = json.loads(result.stdout)
    return report["seconds"], cpu, report


def main() -> None:
    work, ours = sys.argv[1], sys.argv[2]
    x = test_signal(N)
    signal_path = f"{work}/signal.npy"
    np.save(signal_path, x)
    settings = {1: "1 thread", None: f"all {os.cpu_count()} cores"}

    # Interleaved runs, so that both sides see the same machine load.
    peer_seconds, peer_cpu = [], []
    ours_seconds = {threads: [] for threads in settings}
    ours_cpu = {threads: [] for threads in settings}
    reports, matrices = {}, {}
    for _ in range(REPEATS):
        start, start_cpu = time.perf_counter(), time.process_time()
        k_peer, info = fast_kurtogram(x, NLEVEL, FS)
        peer_seconds.append(time.perf_counter() - start)
        peer_cpu.append(time.process_time() - start_cpu)
        for threads in settings:
            matrix_path = f"{work}/ours_{threads}.f64"
            seconds, cpu, reports[threads] = run_ours(ours, signal_path, matrix_path, threads)
            ours_seconds[threads].append(seconds)
            ours_cpu[threads].append(cpu)
            matrices[threads] = matrix_path

    print(f"signal: {N} samples, nlevel {NLEVEL}; best of {REPEATS} interleaved runs each")
    print(
        f"PySDKit 0.5.0 fast_kurtogram: {min(peer_seconds):.3f} s wall, "
        f"{min(peer_cpu):.3f} s CPU"
    )
    agree = True
    for threads, label in settings.items():
        report = reports[threads]
        ours_matrix = np.fromfile(matrices[threads], "<f8").reshape(report["rows"], report["columns"])
        difference = float(np.max(np.abs(ours_matrix - k_peer)))
        same_optimum = (report["row"], report["column"]) == (info["row"], info["col"])
        agree = agree and difference < 1e-9 and same_optimum
        wall, cpu = min(ours_seconds[threads]), min(ours_cpu[threads])
        print(
            f"epicyclic-signal FastKurtogram, {label}: {wall:.3f} s wall, "
            f"{cpu:.3f} s CPU (whole process)"
        )
        print(f"  largest cell difference: {difference:.3e} (required < 1e-9)")
        print(
            f"  same optimum: {same_optimum} "
            f"(Kmax {report['kmax']:.6f} vs {info['Kmax']:.6f})"
        )
        print(
            f"  speed ratio: {min(peer_seconds) / wall:.1f}x wall clock, "
            f"{min(peer_cpu) / cpu:.1f}x CPU time"
        )
    if not agree:
        sys.exit("matrices or optima disagree")


if __name__ == "__main__":
    main()
