"""Benchmark: knotasp from-curve on smoothed random walks of 10^3, 10^4 and 10^5 points.

    python bench/curve_bench.py

and `knotasp draw` (the layout, its check by reading the curve back, and the
picture) for random states of 6 and 12 crossings.

In process, best of 3, wall-clock seconds: reading the curve as a crossing state
(the grid of candidate pairs, the intersection tests, the layers and types), against
the naive test of every pair of segments in numpy (one row of pairs at a time), up to
10^4 points.
"""

from __future__ import annotations

import time

import numpy as np

from knotasp.drawing.curve import state_from_curve


def smooth_walk(n: int, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    w = np.cumsum(rng.normal(size=(n + 8, 3)), axis=0)
    k = np.ones(9) / 9
    return np.stack([np.convolve(w[:, i], k, mode="valid") for i in range(3)], axis=1)


def naive_crossings(p: np.ndarray) -> int:
    """Proper crossings by testing every pair of non-adjacent segments."""
    a0, a1 = p[:-1, :2], p[1:, :2]
    total = 0
    for i in range(len(a0) - 2):
        b0, b1 = a0[i + 2:], a1[i + 2:]
        def orient(p0, p1, q):
            return (p1[..., 0] - p0[..., 0]) * (q[..., 1] - p0[..., 1]) - \
                   (p1[..., 1] - p0[..., 1]) * (q[..., 0] - p0[..., 0])
        o1, o2 = orient(a0[i], a1[i], b0), orient(a0[i], a1[i], b1)
        o3, o4 = orient(b0, b1, a0[i]), orient(b0, b1, a1[i])
        total += int(((o1 * o2 < 0) & (o3 * o4 < 0)).sum())
    return total


def best(f, *a, runs=3):
    t = []
    for _ in range(runs):
        t0 = time.perf_counter()
        out = f(*a)
        t.append(time.perf_counter() - t0)
    return min(t), out


def draw_table():
    import statistics
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from network_bench import random_state

    from knotasp.drawing.layout import geometry
    from knotasp.drawing.picture import draw_state, save
    import io
    print("\n| state | layout + check s | picture (PNG) s |")
    print("|---|---|---|")
    for n in (6, 12):
        for seed in (1, 2, 3):
            s = random_state(n, seed)
            t, g = best(geometry, s)
            t0 = time.perf_counter()
            save(draw_state(g), io.BytesIO(), "png")
            tp = time.perf_counter() - t0
            print(f"| random {n}, seed {seed} ({g.method}) | {t:.3f} | {tp:.3f} |", flush=True)
    # the orthogonal layout against Tutte's (the layout used without spherogram), on
    # the same 20 random states (seeds 1-20) of each size, one run each
    print("\n| crossings | layout | mean s | max s | layouts used | smallest crossing "
          "angle: median, min |")
    print("|---|---|---|---|---|---|")
    for n in (6, 12, 16):
        for layout in ("auto", "tutte"):
            times, angles, used = [], [], {}
            for seed in range(1, 21):
                state = random_state(n, seed)
                t0 = time.perf_counter()
                g = geometry(state, layout=layout)
                times.append(time.perf_counter() - t0)
                angles.append(g.min_angle)
                used[g.method] = used.get(g.method, 0) + 1
            name = "orthogonal" if layout == "auto" else "Tutte"
            print(f"| {n} | {name} | {statistics.mean(times):.3f} | {max(times):.3f} | "
                  f"{', '.join(f'{k} {v}' for k, v in sorted(used.items()))} | "
                  f"{statistics.median(angles):.0f}°, {min(angles):.0f}° |", flush=True)


if __name__ == "__main__":
    print("| points | crossings | from-curve s | naive pairs s | naive / from-curve |")
    print("|---|---|---|---|---|")
    for n in (1000, 10000, 100000):
        p = smooth_walk(n)
        t, s = best(state_from_curve, p)
        if n <= 10000:
            tn, c = best(naive_crossings, p, runs=1)
            assert c == s.n, (c, s.n)
            print(f"| {n} | {s.n} | {t:.3f} | {tn:.2f} | {tn / t:.0f} |", flush=True)
        else:
            print(f"| {n} | {s.n} | {t:.3f} | - | - |", flush=True)
    draw_table()
