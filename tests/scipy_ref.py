#!/usr/bin/env python3
"""scipy reference values for tests/math/scipy_live.rs (scipy.spatial.transform.Rotation).

Reads one JSON request on stdin, writes one JSON answer on stdout. Every case is computed by
scipy as an engineer would call it; the Rust side compares rotlab with it. Requests:
  {"op": "from_matrix", "matrices": [[9 row-major], ...]}             -> {"xyzw": [[4], ...]}
  {"op": "as_euler", "seqs": ["xyz", ...], "xyzw": [[4], ...]}        -> {"deg": {"xyz": [[3], ...], ...}}
  {"op": "mean", "xyzw": [[4], ...], "weights": [..] | null}           -> {"xyzw": [4]}
  {"op": "align", "a": [[3], ...], "b": [[3], ...], "weights": .. }    -> {"xyzw": [4], "rssd": r}
  {"op": "inv_apply", "xyzw": [[4], ...], "v": [[3], ...]}             -> {"inv": [[4]], "applied": [[3]]}
"""
import json
import sys
import warnings

import numpy as np
from scipy.spatial.transform import Rotation


def main() -> None:
    req = json.load(sys.stdin)
    op = req["op"]
    if op == "from_matrix":
        m = np.array(req["matrices"], dtype=float).reshape(-1, 3, 3)
        out = {"xyzw": Rotation.from_matrix(m).as_quat().tolist()}
    elif op == "as_euler":
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # gimbal-lock warnings
            r = Rotation.from_quat(np.array(req["xyzw"], dtype=float))
            out = {"deg": {seq: r.as_euler(seq, degrees=True).tolist() for seq in req["seqs"]}}
    elif op == "mean":
        r = Rotation.from_quat(np.array(req["xyzw"], dtype=float))
        w = req.get("weights")
        out = {"xyzw": r.mean(weights=None if w is None else np.array(w)).as_quat().tolist()}
    elif op == "align":
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            w = req.get("weights")
            r, rssd = Rotation.align_vectors(
                np.array(req["a"], dtype=float), np.array(req["b"], dtype=float),
                weights=None if w is None else np.array(w))
        out = {"xyzw": r.as_quat().tolist(), "rssd": float(rssd)}
    elif op == "inv_apply":
        r = Rotation.from_quat(np.array(req["xyzw"], dtype=float))
        out = {"inv": r.inv().as_quat().tolist(), "applied": r.apply(np.array(req["v"], dtype=float)).tolist()}
    else:
        raise SystemExit(f"unknown op {op!r}")
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
