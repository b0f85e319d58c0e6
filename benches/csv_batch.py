#!/usr/bin/env python3
"""Benchmark (not a test): 1 M rows of Euler xyz degrees -> w,x,y,z CSV, file to file.

rotlab:  rotlab convert --from euler:xyz --to wxyz --format csv - < angles.csv > quats.csv
scipy:   np.loadtxt + Rotation.from_euler("xyz", degrees=True).as_quat(scalar_first=True)
         + np.savetxt("%.17g"), timed in-process (Python start-up not counted against scipy).

Both run ROUNDS times, interleaved, in this one process; the table gives medians, their ratio
and rotlab's peak RSS (getrusage of the child). The outputs are compared so that speed is not
bought with wrong numbers. Needs numpy + scipy and a release build:
    cargo build --release && python3 benches/csv_batch.py [ROWS]

    python3 benches/csv_batch.py --hostile   # streams 10 M lines, a 100 MB line, binary garbage
                                             # and CRLF into `convert -`: RSS, rows, exit code
"""
import os
import re
import threading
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


class PeakRss:
    """Polls /proc/PID/status VmHWM (the exec'd process's own peak RSS) while it runs: the
    rusage of a child would include the pre-exec peak of this forked Python process."""

    def __init__(self, pid: int):
        self.pid, self.peak_kb, self.done = pid, 0, False
        self.thread = threading.Thread(target=self._poll)
        self.thread.start()

    def _poll(self) -> None:
        while not self.done:
            try:
                with open(f"/proc/{self.pid}/status") as f:
                    m = re.search(r"VmHWM:\s+(\d+) kB", f.read())
                if m:
                    self.peak_kb = max(self.peak_kb, int(m.group(1)))
            except OSError:
                return
            time.sleep(0.005)

    def stop_mb(self) -> float:
        self.done = True
        self.thread.join()
        return self.peak_kb / 1024.0


def run_rotlab(exe: str, src: str, dst: str) -> tuple[float, float]:
    """Wall seconds and peak RSS (MB) of one rotlab run."""
    with open(src, "rb") as fin, open(dst, "wb") as fout:
        t0 = time.perf_counter()
        p = subprocess.Popen([exe, "convert", "--from", "euler:xyz", "--to", "wxyz", "--format", "csv", "-"],
                             stdin=fin, stdout=fout)
        rss = PeakRss(p.pid)
        code = p.wait()
        dt = time.perf_counter() - t0
        peak = rss.stop_mb()
    if code != 0:
        raise SystemExit(f"rotlab exited {code}")
    return dt, peak


def run_scipy(src: str, dst: str) -> float:
    t0 = time.perf_counter()
    a = np.loadtxt(src, delimiter=",", skiprows=1)
    q = Rotation.from_euler("xyz", a, degrees=True).as_quat(scalar_first=True)
    np.savetxt(dst, q, fmt="%.17g", delimiter=",", header="w,x,y,z", comments="")
    return time.perf_counter() - t0


def hostile(exe: str) -> None:
    """Feeds generated streams through a pipe (never held in memory here) and reports rotlab's
    peak RSS, its output rows and exit code for each."""
    import random

    def ten_million_lines(w):
        chunk = b"".join(b"%d,%d,%d\n" % (i % 360, i % 89, -(i % 180)) for i in range(100_000))
        for _ in range(100):
            w.write(chunk)

    def huge_line(w):
        w.write(b"1,2,3\n")
        block = b"1," * (1 << 19)
        for _ in range(100):  # 100 MiB without a newline
            w.write(block)
        w.write(b"\n4,5,6\n")

    def garbage(w):
        rnd = random.Random(0)
        for _ in range(200):
            w.write(bytes(rnd.getrandbits(8) for _ in range(50_000)))

    def crlf(w):
        w.write(b"a,b,c\r\n" + b"10,20,30\r\n" * 1_000_000)

    cases = [("10 M lines", ten_million_lines), ("a 100 MB line", huge_line), ("10 MB of binary garbage", garbage),
             ("1 M CRLF lines", crlf)]
    print("| input | seconds | rows out | exit | max RSS MB |")
    print("|---|---|---|---|---|")
    for name, gen in cases:
        t0 = time.perf_counter()
        p = subprocess.Popen([exe, "convert", "--from", "euler:xyz", "--to", "wxyz", "--format", "csv", "-"],
                             stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)

        rows = [0]

        def count():
            for block in iter(lambda: p.stdout.read(1 << 20), b""):
                rows[0] += block.count(b"\n")

        t = threading.Thread(target=count)
        t.start()
        rss = PeakRss(p.pid)
        try:
            gen(p.stdin)
        finally:
            p.stdin.close()
        t.join()
        code = p.wait()
        dt = time.perf_counter() - t0
        print(f"| {name} | {dt:.2f} | {rows[0] - 1} | {code} | {rss.stop_mb():.1f} |")


def main() -> None:
    if len(sys.argv) > 1 and sys.argv[1] == "--hostile":
        hostile(rotlab_bin())
        return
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
