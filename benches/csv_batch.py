#!/usr/bin/env python3
"""Benchmark (not a test): 1 M rows of Euler xyz degrees -> w,x,y,z CSV, file to file.

rotlab:  rotlab convert --from euler:xyz --to wxyz --format csv - < angles.csv > quats.csv
scipy:   np.loadtxt + Rotation.from_euler("xyz", degrees=True).as_quat(scalar_first=True)
         + np.savetxt("%.17g"), timed in-process (Python start-up not counted against scipy).

Both run ROUNDS times, interleaved, in this one process; the table gives medians, their ratio
and rotlab's peak RSS (getrusage of the child). The outputs are compared so that speed is not
bought with wrong numbers. Needs numpy + scipy and a release build:
    cargo build --release && python3 benches/csv_batch.py [ROWS]
"""
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.spatial.transform import Rotation

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROUNDS = 5


def rotlab_bin() -> str:
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
    path = os.path.join(target, "release", "rotlab")
    if not os.path.exists(path):
        raise SystemExit(f"{path} missing: run `cargo build --release` first")
    return path


def run_rotlab(exe: str, src: str, dst: str) -> tuple[float, float]:
    """Wall seconds and peak RSS (MB) of one rotlab run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    with open(src, "rb") as fin, open(dst, "wb") as fout:
        t0 = time.perf_counter()
        subprocess.run([exe, "convert", "--from", "euler:xyz", "--to", "wxyz", "--format", "csv", "-"],
                       stdin=fin, stdout=fout, check=True)
        dt = time.perf_counter() - t0
    rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss  # KB, max over children so far
    return dt, max(rss, before) / 1024.0


def run_scipy(src: str, dst: str) -> float:
    t0 = time.perf_counter()
    a = np.loadtxt(src, delimiter=",", skiprows=1)
    q = Rotation.from_euler("xyz", a, degrees=True).as_quat(scalar_first=True)
    np.savetxt(dst, q, fmt="%.17g", delimiter=",", header="w,x,y,z", comments="")
    return time.perf_counter() - t0


def main() -> None:
    rows = int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000
    exe = rotlab_bin()
    rng = np.random.default_rng(0)
    angles = rng.uniform(-180.0, 180.0, size=(rows, 3)) * np.array([1.0, 0.5, 1.0])
    with tempfile.TemporaryDirectory() as d:
        src = os.path.join(d, "angles.csv")
        np.savetxt(src, angles, fmt="%.17g", delimiter=",", header="a,b,c", comments="")
        size_mb = os.path.getsize(src) / 1e6
        out_r, out_s = os.path.join(d, "rotlab.csv"), os.path.join(d, "scipy.csv")
        tr, ts, rss = [], [], 0.0
        for _ in range(ROUNDS):
            dt, r = run_rotlab(exe, src, out_r)
            tr.append(dt)
            rss = max(rss, r)
            ts.append(run_scipy(src, out_s))
        a = np.loadtxt(out_r, delimiter=",", skiprows=1)
        b = np.loadtxt(out_s, delimiter=",", skiprows=1)
        b = b * np.sign(b[:, :1] + (b[:, :1] == 0))  # scipy's sign is not canonical
        diff = float(np.max(np.abs(a - b)))
    mr, ms = statistics.median(tr), statistics.median(ts)
    print(f"{rows} rows ({size_mb:.1f} MB of CSV), median of {ROUNDS} interleaved runs")
    print("| pipeline | seconds | rows/s |")
    print("|---|---|---|")
    print(f"| rotlab convert --from euler:xyz --to wxyz --format csv | {mr:.3f} | {rows / mr:,.0f} |")
    print(f"| scipy loadtxt + from_euler + as_quat + savetxt(%.17g) | {ms:.3f} | {rows / ms:,.0f} |")
    print(f"ratio scipy/rotlab: {ms / mr:.1f}x; rotlab max RSS {rss:.1f} MB; max |q_rotlab - q_scipy| = {diff:.1e}")


if __name__ == "__main__":
    main()
