#!/usr/bin/env python3
"""Our kernels beside peer tools, on the very same problems.

Three kernels, each run by the release binary `epicyclic` and by a peer
library, interleaved (ours, peer, ours, peer, ...) so that both see the same
machine load, with the median of the repeats reported:

* ring modes: the 50 lowest modes of the default ring finite element model
  (`epicyclic ring-modes --modes 50`) against SciPy's `eigsh` in shift-invert
  mode (the same negative shift as ours, which="LM", k=50) on the stiffness
  and mass matrices that `ring-modes --export-matrices` writes, factorised
  by SuperLU (SciPy's default) and, when scikit-sparse is installed, by
  CHOLMOD; the 50 frequencies are compared with ours;
* fast kurtogram: `epicyclic kurtogram --nlevel 8 --remove-mean` against
  PySDKit's `fast_kurtogram` on 2^20 samples; the matrices and optima are
  compared;
* Lempel-Ziv complexity: `epicyclic indicators` (LZ76 count of the
  median-binarised signal) against antropy's `lziv_complexity` on the same
  10^6 binarised samples; the counts are compared.

Our times are those of the whole process (reading the input, writing the
output) unless a row says otherwise; the peers' are those of the library call
alone, on data already in memory. bench/README.md says how to install the
peers.

usage: python bench/peers.py [--binary target/release/epicyclic] [--repeats 3]
"""

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
RING_MODES = 50
KURTOGRAM_SAMPLES = 2**20
KURTOGRAM_LEVELS = 8
LZ_SAMPLES = 10**6
FS_HZ = 20_000.0
FREQUENCY_TOLERANCE = 1e-10
MATRIX_TOLERANCE = 1e-9


def load_average() -> str:
    """The 1, 5 and 15 minute load averages as `uptime` prints them."""
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def run_ours(binary: Path, arguments: list) -> tuple:
    """One run of the release binary: (wall seconds, parsed JSON stdout)."""
    start = time.perf_counter()
    result = subprocess.run(
        [str(binary), "--quiet", *arguments],
        check=True,
        capture_output=True,
        text=True,
    )
    seconds = time.perf_counter() - start
    return seconds, json.loads(result.stdout)


def timed(function, *arguments, **keywords) -> tuple:
    """(wall seconds, result) of one call."""
    start = time.perf_counter()
    result = function(*arguments, **keywords)
    return time.perf_counter() - start, result


def test_signal(samples: int) -> np.ndarray:
    """Gaussian noise plus decaying 4 kHz bursts every 10 ms (seeded)."""
    rng = np.random.default_rng(20070101)
    x = rng.normal(scale=0.5, size=samples)
    t = np.arange(400) / FS_HZ
    burst = np.exp(-800.0 * t) * np.sin(2 * np.pi * 4000.0 * t)
    for start in range(0, samples - burst.size, 200):
        x[start : start + burst.size] += burst
    return x


class Table:
    """Rows of (kernel, ours, peer, peer seconds) with medians."""

    def __init__(self):
        self.rows = []

    def add(self, kernel: str, ours: list, peer: str, theirs: list) -> None:
        """Adds a row from the repeated timings of both sides."""
        self.rows.append((kernel, statistics.median(ours), peer, statistics.median(theirs)))

    def print(self) -> None:
        """Prints the table as Markdown."""
        print("| kernel | ours (s) | peer | peer (s) | peer / ours |")
        print("|---|---:|---|---:|---:|")
        for kernel, ours, peer, theirs in self.rows:
            print(
                f"| {kernel} | {ours:.3f} | {peer} | {theirs:.3f} | {theirs / ours:.2f} |"
            )


def frequencies_hz(eigenvalues: np.ndarray) -> np.ndarray:
    """f = sqrt(max(lambda, 0)) / (2 pi), ascending."""
    return np.sort(np.sqrt(np.maximum(eigenvalues, 0.0)) / (2.0 * np.pi))


def ring_modes(binary: Path, work: Path, repeats: int, table: Table, failures: list) -> None:
    """SciPy eigsh (SuperLU; CHOLMOD when available) against `ring-modes`."""
    import scipy
    import scipy.io
    import scipy.sparse.linalg as sla

    try:
        from sksparse.cholmod import cholesky
    except ImportError as error:
        cholesky = None
        print(f"CHOLMOD (scikit-sparse) not available: {error}")

    export = work / "ring-export"
    _, summary = run_ours(
        binary,
        ["ring-modes", "--modes", str(RING_MODES), "--export-matrices", "--out", str(export), "--json"],
    )
    ours_hz = np.array([m["frequency_hz"] for m in summary["modes"]])
    stiffness = scipy.io.mmread(export / "stiffness.mtx").tocsc()
    mass = scipy.io.mmread(export / "mass.mtx").tocsc()
    dof = stiffness.shape[0]
    if dof != summary["dof"] or mass.shape[0] != dof:
        sys.exit(f"exported matrices of order {dof} for {summary['dof']} DOF")
    print(f"ring: {dof} DOF, K and M with {stiffness.nnz} stored entries each (both triangles)")
    # the shift of ours: -1e-6 max(diag K) / max(diag M)
    sigma = -1e-6 * stiffness.diagonal().max() / mass.diagonal().max()

    def eigsh_superlu():
        return sla.eigsh(stiffness, k=RING_MODES, M=mass, sigma=sigma, which="LM")[0]

    solves = []

    def eigsh_cholmod():
        factor = cholesky((stiffness - sigma * mass).tocsc())

        def solve(b):
            solves.append(1)
            return factor(b)

        inverse = sla.LinearOperator((dof, dof), matvec=solve, dtype=np.float64)
        return sla.eigsh(
            stiffness, k=RING_MODES, M=mass, sigma=sigma, which="LM", OPinv=inverse
        )[0]

    peers = {"SciPy eigsh + SuperLU": eigsh_superlu}
    # the factorisation alone, as each eigsh above does it
    factorisations = {"SuperLU": lambda: sla.splu((stiffness - sigma * mass).tocsc())}
    if cholesky is not None:
        peers["SciPy eigsh + CHOLMOD"] = eigsh_cholmod
        factorisations["CHOLMOD"] = lambda: cholesky((stiffness - sigma * mass).tocsc())
    ours_wall, ours_eigen = [], []
    peer_seconds = {name: [] for name in peers}
    factor_seconds = {name: [] for name in factorisations}
    peer_hz = {}
    for run in range(repeats):
        seconds, report = run_ours(
            binary,
            ["ring-modes", "--modes", str(RING_MODES), "--out", str(work / f"ring-{run}"), "--json"],
        )
        ours_wall.append(seconds)
        ours_eigen.append(report["eigen_time_s"])
        for name, solve in peers.items():
            seconds, eigenvalues = timed(solve)
            peer_seconds[name].append(seconds)
            peer_hz[name] = frequencies_hz(eigenvalues)
        for name, factorise in factorisations.items():
            factor_seconds[name].append(timed(factorise)[0])
    print(
        f"ring-modes whole process (mesh, assembly, eigensolve, run folder): "
        f"median {statistics.median(ours_wall):.3f} s; runs "
        + ", ".join(f"{s:.2f}" for s in ours_wall)
        + f"; ours {report['lanczos_steps']} Lanczos vectors"
    )
    print(
        "  factorisation of K - sigma M alone (median): "
        + ", ".join(f"{name} {statistics.median(t):.3f} s" for name, t in factor_seconds.items())
    )
    if solves:
        print(f"  ARPACK applied (K - sigma M)^-1 {len(solves) // repeats} times per eigsh call (CHOLMOD run)")
    for name in peers:
        relative = np.abs(peer_hz[name] - ours_hz) / ours_hz
        worst = int(np.argmax(relative))
        agree = relative[worst] <= FREQUENCY_TOLERANCE
        print(
            f"  {name}: largest relative frequency difference {relative[worst]:.2e} "
            f"(mode {worst + 1}, {ours_hz[worst]:.6f} Hz; required <= {FREQUENCY_TOLERANCE:.0e}); "
            f"median over the 50 modes {np.median(relative):.2e}"
        )
        if not agree:
            failures.append(f"ring frequencies differ from {name}")
        table.add(
            f"ring modes, {RING_MODES} of {dof} DOF: eigensolve (ours: factorisation + block Lanczos, "
            "eigen_time_s of the summary)",
            ours_eigen,
            f"{name} (factorisation + ARPACK)",
            peer_seconds[name],
        )
    print(f"  first and last frequencies, ours: {ours_hz[0]:.9f} Hz ... {ours_hz[-1]:.9f} Hz")


def kurtogram(binary: Path, work: Path, repeats: int, table: Table, failures: list) -> None:
    """PySDKit's fast kurtogram against `epicyclic kurtogram`."""
    try:
        from pysdkit.utils import fast_kurtogram
    except ImportError as error:
        print(f"PySDKit not available, kurtogram skipped: {error}")
        return

    x = test_signal(KURTOGRAM_SAMPLES)
    signal = work / "kurtogram_signal.npy"
    np.save(signal, x)
    common = ["kurtogram", "--input", str(signal), "--fs", str(FS_HZ)]
    common += ["--nlevel", str(KURTOGRAM_LEVELS), "--remove-mean", "--json"]
    ours_seconds, peer_seconds = [], []
    for _ in range(repeats):
        seconds, summary = run_ours(binary, common)
        ours_seconds.append(seconds)
        seconds, (matrix, info) = timed(fast_kurtogram, x, KURTOGRAM_LEVELS, FS_HZ)
        peer_seconds.append(seconds)
    folder = work / "kurtogram"
    _, summary = run_ours(binary, [*common, "--out", str(folder)])
    ours_matrix = np.load(folder / "kurtogram.npy")
    if ours_matrix.shape != matrix.shape:
        failures.append(f"kurtogram shapes {ours_matrix.shape} and {matrix.shape}")
        return
    difference = float(np.max(np.abs(ours_matrix - matrix)))
    same_optimum = (summary["row"], summary["column"]) == (int(info["row"]), int(info["col"]))
    print(
        f"kurtogram: {KURTOGRAM_SAMPLES} samples, nlevel {KURTOGRAM_LEVELS}, matrix {matrix.shape}; "
        f"largest cell difference {difference:.2e} (required < {MATRIX_TOLERANCE:.0e}); "
        f"same optimum: {same_optimum} (row {summary['row']}, column {summary['column']}; "
        f"Kmax {summary['kmax']:.12f} vs {float(info['Kmax']):.12f}; "
        f"fc {summary['center_frequency_hz']} Hz vs {float(info['fc'])} Hz)"
    )
    if difference >= MATRIX_TOLERANCE or not same_optimum:
        failures.append("kurtogram matrices or optima differ")
    table.add(
        f"fast kurtogram, 2^20 samples, nlevel {KURTOGRAM_LEVELS} (ours: whole process)",
        ours_seconds,
        "PySDKit fast_kurtogram",
        peer_seconds,
    )


def lempel_ziv(binary: Path, work: Path, repeats: int, table: Table, failures: list) -> None:
    """antropy's Lempel-Ziv complexity against `epicyclic indicators`."""
    try:
        from antropy import lziv_complexity
    except ImportError as error:
        print(f"antropy not available, Lempel-Ziv skipped: {error}")
        return

    x = test_signal(LZ_SAMPLES)
    signal = work / "lz_signal.npy"
    np.save(signal, x)
    # the binarisation of ours: 1 above the median, else 0 (a boolean array,
    # which antropy casts to uint32 for its kernel)
    bits = x > np.median(x)
    # the first call compiles antropy's kernel (numba); not timed
    lziv_complexity(bits[:64])
    ours_seconds, peer_seconds = [], []
    for _ in range(repeats):
        seconds, summary = run_ours(binary, ["indicators", "--input", str(signal), "--json"])
        ours_seconds.append(seconds)
        seconds, count = timed(lziv_complexity, bits)
        peer_seconds.append(seconds)
    # antropy's normalisation, count / (n / log2 n), without running its
    # kernel once more
    normalised = int(count) * np.log2(LZ_SAMPLES) / LZ_SAMPLES
    print(
        f"Lempel-Ziv: {LZ_SAMPLES} median-binarised samples; count ours {summary['lempel_ziv_count']}, "
        f"antropy {int(count)}; normalised ours {summary['lempel_ziv']:.12f}, "
        f"antropy's formula {normalised:.12f}"
    )
    if summary["lempel_ziv_count"] != int(count):
        failures.append("Lempel-Ziv counts differ")
    table.add(
        "Lempel-Ziv (LZ76) count, 10^6 binarised samples (ours: whole `indicators` process, "
        "every indicator)",
        ours_seconds,
        "antropy lziv_complexity (numba, compiled beforehand)",
        peer_seconds,
    )


def versions() -> str:
    """Versions of the Python side."""
    names = ["numpy", "scipy", "pysdkit", "antropy", "scikit-sparse", "numba"]
    found = []
    from importlib import metadata

    for name in names:
        try:
            found.append(f"{name} {metadata.version(name)}")
        except metadata.PackageNotFoundError:
            found.append(f"{name} (not installed)")
    return ", ".join(found)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", type=Path, default=ROOT / "target" / "release" / "epicyclic")
    parser.add_argument("--repeats", type=int, default=3)
    arguments = parser.parse_args()
    if arguments.repeats < 1:
        sys.exit("--repeats must be at least 1")
    if not arguments.binary.is_file():
        sys.exit(f"{arguments.binary} not found: cargo build --release -p epicyclic-cli")

    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, {platform.platform()}")
    print(f"Python {platform.python_version()}: {versions()}")
    print(f"load average at start: {load_average()}")
    table, failures = Table(), []
    with tempfile.TemporaryDirectory(prefix="epicyclic-peers-") as scratch:
        work = Path(scratch)
        for kernel in (ring_modes, kurtogram, lempel_ziv):
            kernel(arguments.binary, work, arguments.repeats, table, failures)
            print(f"load average after {kernel.__name__}: {load_average()}")
    print(f"\nmedians of {arguments.repeats} interleaved runs each:\n")
    table.print()
    if failures:
        sys.exit("disagreement: " + "; ".join(failures))


if __name__ == "__main__":
    main()
