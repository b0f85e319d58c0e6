#!/usr/bin/env python3
"""Times scipy's Rotation.from_euler("xyz", ...).as_quat() on 1 M inputs; prints ns/op.

Compare with `cargo bench --bench math` (euler_to_quat_xyz, reported per 1 M batch).
Needs numpy and scipy (`pip install scipy`).
"""
import time

import numpy as np
from scipy.spatial.transform import Rotation

N = 1_000_000


def main() -> None:
    rng = np.random.default_rng(0)
    angles = rng.uniform(-1.0, 1.0, size=(N, 3)) * np.array([3.1, 1.5, 3.1])
    quats = Rotation.random(N, random_state=1)
    mats = quats.as_matrix()
    best = {}
    for _ in range(5):
        t0 = time.perf_counter()
        Rotation.from_euler("xyz", angles).as_quat()
        t1 = time.perf_counter()
        Rotation.from_matrix(mats).as_euler("xyz")
        t2 = time.perf_counter()
        best["from_euler(xyz).as_quat"] = min(best.get("from_euler(xyz).as_quat", 1e9), t1 - t0)
        best["from_matrix().as_euler(xyz)"] = min(best.get("from_matrix().as_euler(xyz)", 1e9), t2 - t1)
    import scipy

    print(f"scipy {scipy.__version__}, numpy {np.__version__}, N = {N}, best of 5")
    for k, v in best.items():
        print(f"{k:32s} {v * 1e9 / N:8.1f} ns/op  ({v * 1e3:.1f} ms per 1 M)")


if __name__ == "__main__":
    main()
