"""Time paper 003's rate-coded cycle (eqs 2-5) with scipy.sparse, on the CSR that the
Rust engine exports, and check it reproduces the Rust cycle.

    cargo run --release -p animat-brain --example export_rate_csr -- /tmp/rate_csr.json
    python benchmarks/bench_rate_numpy.py /tmp/rate_csr.json

The export holds the network after 13 warm-up cycles ("before") and 39 cycles later
("after"). The script runs the same 39 cycles from "before" with one scipy CSR
mat-vec per projection, compares every area's activity with "after", and reports the
best of 7 timings of 39 cycles and of one cycle. Needs numpy and scipy. Compare with
`cargo bench -p animat-brain --bench rate` (rate/paper003/39_cycles).
"""

from __future__ import annotations

import json
import math
import sys
import time

import numpy as np
import scipy.sparse as sp


def load(state):
    areas = []
    for a in state["areas"]:
        p = a["params"]
        areas.append(
            dict(
                name=a["name"],
                role=a["role"],
                g=np.float32(p["g"]),
                fire=np.float32(p["fire_threshold"]),
                vdep=np.float32(p["vdep_threshold"]),
                omega=np.float32(p["persistence"]),
                s=np.array(a["activity"], dtype=np.float32),
            )
        )
    projections = []
    for p in state["projections"]:
        c = p["synapses"]
        n_post = len(c["start"]) - 1
        n_pre = len(areas[p["from"]]["s"])
        w = sp.csr_matrix(
            (
                np.array(c["weight"], dtype=np.float32),
                np.array(c["pre"], dtype=np.int32),
                np.array(c["start"], dtype=np.int32),
            ),
            shape=(n_post, n_pre),
        )
        projections.append(
            dict(
                w=w,
                pre=p["from"],
                post=p["to"],
                phi=np.float32(p["persistence"]),
                vd=p["voltage_dependent"],
                i=np.array(p["input"], dtype=np.float32),
            )
        )
    return areas, projections, state["cycle"], state["cycles_per_input"]


def cycle(areas, projections, n, period):
    tr = np.float32(math.sin((n % period) * math.pi / period))
    for a in areas:
        if a["role"] == "theta":
            a["s"][:] = tr
    for p in projections:
        fresh = p["w"] @ areas[p["pre"]]["s"]
        if p["phi"] >= 1:
            p["i"] = fresh
        else:
            p["i"] = p["phi"] * fresh + (1 - p["phi"]) * p["i"]
    new = []
    for k, a in enumerate(areas):
        if a["role"] != "neural":
            new.append(a["s"])
            continue
        vi = np.zeros_like(a["s"])
        vd = np.zeros_like(a["s"])
        for p in projections:
            if p["post"] == k:
                if p["vd"]:
                    vd += p["i"]
                else:
                    vi += p["i"]
        post = vi + np.where(vi >= a["vdep"], vi * vd, 0)
        x = np.tanh(a["g"] * (post + a["omega"] * a["s"]))
        new.append(np.where(x < a["fire"], 0, x).astype(np.float32))
    for a, s in zip(areas, new, strict=False):
        a["s"] = s


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "/tmp/rate_csr.json"
    data = json.load(open(path))
    cycles = data["cycles"]
    areas, projections, n0, period = load(data["before"])
    synapses = sum(p["w"].nnz for p in projections)
    print(f"{len(areas)} areas, {sum(len(a['s']) for a in areas)} neurons, {synapses} synapses")

    for k in range(cycles):
        cycle(areas, projections, n0 + k, period)
    worst = 0.0
    for a, b in zip(areas, data["after"]["areas"], strict=False):
        diff = np.abs(a["s"] - np.array(b["activity"], dtype=np.float32))
        worst = max(worst, float(np.max(diff)))
    print(f"max |numpy - rust| activity after {cycles} cycles: {worst:.2e}")

    def timed(reps):
        best = float("inf")
        for _ in range(7):
            state = load(data["before"])
            t = time.perf_counter()
            for k in range(reps):
                cycle(state[0], state[1], n0 + k, period)
            best = min(best, time.perf_counter() - t)
        return best

    print(f"one cycle: {timed(1) * 1e6:.0f} us (best of 7)")
    print(f"{cycles} cycles: {timed(cycles) * 1e3:.2f} ms (best of 7)")


if __name__ == "__main__":
    main()
