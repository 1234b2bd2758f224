"""The arrays are single buffers moved from Rust, so question 1's run
costs barely more from Python than in Rust (the issue: under 10 ms more)."""

import time

import benchdragon
from conftest import ROOT


def test_q1_costs_under_10_ms_more_than_the_rust_call():
    scene = benchdragon.load(ROOT / "scenes" / "q1_coil_in.ron")
    scene.run()  # warm: first-use costs (numpy's C API) are not the call's
    overheads = []
    for _ in range(7):
        start = time.perf_counter()
        result = scene.run()
        overheads.append(time.perf_counter() - start - result.rust_seconds)
    best = min(overheads)
    print(f"q1 overhead over the Rust call: best {best * 1e3:.2f} ms, all {[round(o * 1e3, 2) for o in overheads]} ms")
    # The best of seven: a loaded machine delays some calls, not all.
    assert best < 0.010, overheads
