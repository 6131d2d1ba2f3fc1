"""Cost of a speed-step with two oil films against one film, at the same number of DOFs (issue #14).

The rotor is the Jeffcott rotor of ``data/jeffcott_two_journals.toml`` (films A and B), as its lumped-mass model
(12 DOFs) and as Timoshenko FEMs of 2 x k elements with the shaft's mass (steel, 7,800 kg/m^3) so that every mesh
node has mass (20, 44 and 84 DOFs). The one-film variant of each keeps film A and puts at B a linear bearing: B's
film linearised at the static equilibrium of the middle speed, so that both have the same matrices' size, a similar
motion and the same linear algebra per step; only the Newton iteration differs (4 film DOFs against 2). Both sweep
the same speeds (2,000-3,500 rev/min: below the threshold, so the motion is the unbalance orbit in both) for the
same revolutions, best of ``--repeat`` runs, after a warm-up run that compiles.

Printed: one JSON line of figures, then one PASS/FAIL line per model size against the target (two films at most
1.5x one film per speed-step). Two films take twice the film evaluations of one (each Newton iteration evaluates
every film): where those dominate the step (a small model), the ratio tends to 2. The JSON line gives the share of
the one-film step the evaluations take at their throughput (a tight loop of independent calls), a floor: inside
the Newton iteration each evaluation waits for the one before, so it costs its latency, about twice that.

    python benchmarks/bench_films.py            # 64 speeds x 300 revolutions x 128 steps per size
    python benchmarks/bench_films.py --quick    # a small version (target not assessed)
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

import numba
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import _common

import rotorlib as rl
from rotorlib import film_coefficients
from rotorlib.bearings.compiled import film_force_jac
from rotorlib.description import LinearBearing
from rotorlib.newmark import _initial_states, integrate_batch

TARGET_RATIO = 1.5
MID_SPEED_RPM = 2750.0  # where film B is linearised for the one-film variant (the middle of the swept speeds)


def variants(elements: int | None) -> tuple[rl.LinearModel, rl.LinearModel]:
    """Two-film and one-film models of the Jeffcott rotor: its LMM (None) or an FEM of ``elements`` per section."""
    two = rl.load_rotor("data/jeffcott_two_journals.toml")
    kind = "lmm"
    if elements is not None:
        kind = "fem"
        two = two.replace(sections=tuple(dataclasses.replace(sec, density=7800.0, elements=elements)
                                         for sec in two.sections))
    m = rl.build_model(two, kind, "oil")
    K, C, _ = film_coefficients.journal_matrices(m, MID_SPEED_RPM)
    d = list(m.film_dofs()[1])
    kb, cb = K[np.ix_(d, d)], C[np.ix_(d, d)]
    b = LinearBearing(node=two.journals[1].node, kxx=kb[0, 0], kxy=kb[0, 1], kyx=kb[1, 0], kyy=kb[1, 1],
                      cxx=cb[0, 0], cxy=cb[0, 1], cyx=cb[1, 0], cyy=cb[1, 1], label="B linearised")
    one = dataclasses.replace(two, journals=two.journals[:1], bearings=(*two.bearings, b))
    return m, rl.build_model(one, kind, "oil")


def time_sweep(m: rl.LinearModel, speeds: np.ndarray, revolutions: int, repeats: int) -> dict:
    """Best wall time of the sweep (warm), and its mean Newton iterations per step."""
    init = _initial_states(m, speeds, "static", (0.0, 0.0))
    integrate_batch(m, speeds[:2], 2, 128, initial=init[:2], velocities=False)  # compile
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        res = integrate_batch(m, speeds, revolutions, 128, initial=init, velocities=False)
        times.append(time.perf_counter() - t)
    if not np.all(res.status == 0):
        raise SystemExit(f"{m.rotor.name}: a speed failed: {res.error(int(np.argmax(res.status != 0)))}")
    steps = len(speeds) * revolutions * 128
    return {"best_s": round(min(times), 4), "spread_s": round(max(times) - min(times), 4),
            "ns_per_speed_step": round(min(times) / steps * 1e9, 1),
            "newton_mean": round(float(res.newton_mean.mean()), 3), "n_dof": m.n_dof, "films": len(m.films)}


def film_evaluation_ns(repeats: int = 3) -> float:
    """Time of one compiled film force-and-Jacobian evaluation (ns), at a typical state, best of ``repeats``."""
    @numba.njit
    def loop(n):
        acc = 0.0
        for i in range(n):
            r = film_force_jac(0, 0.3 + 1e-12 * i, -0.4, 0.01, 0.02)
            acc += r[0] + r[5]
        return acc

    loop(10)
    best = np.inf
    for _ in range(repeats):
        t = time.perf_counter()
        loop(1_000_000)
        best = min(best, time.perf_counter() - t)
    return best * 1e3  # 1e6 calls: s -> ns per call


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="a small version (target not assessed)")
    ap.add_argument("--repeat", type=int, default=None, help="sweep runs (best kept)")
    opt = ap.parse_args()
    n_speeds, revolutions = (8, 20) if opt.quick else (64, 300)
    repeats = opt.repeat or (1 if opt.quick else 3)
    speeds = np.linspace(2000.0, 3500.0, n_speeds)
    sizes = (None, 2) if opt.quick else (None, 2, 5, 10)
    eval_ns = film_evaluation_ns()
    rows = []
    for elements in sizes:
        two, one = variants(elements)
        r2 = time_sweep(two, speeds, revolutions, repeats)
        r1 = time_sweep(one, speeds, revolutions, repeats)
        ratio = r2["ns_per_speed_step"] / r1["ns_per_speed_step"]
        # the film evaluations' share of the one-film step (a thread's time per speed-step is the wall time per
        # speed-step times the threads the speeds run on): with share s, two films cost at least 1 + s times one
        share = r1["newton_mean"] * eval_ns / (r1["ns_per_speed_step"] * numba.get_num_threads())
        rows.append({"model": "lmm" if elements is None else f"fem, {elements} elements per section",
                     "n_dof": r1["n_dof"], "two_films": r2, "one_film": r1, "ratio": round(ratio, 3),
                     "film_evaluations_share_of_one_film_step": round(share, 3),
                     "ratio_floor_from_evaluation_throughput": round(1 + share, 3)})
    print(json.dumps({"sizes": rows, "film_evaluation_ns": round(eval_ns, 1), "speeds": n_speeds,
                      "revolutions": revolutions, "steps_per_rev": 128, "threads": numba.get_num_threads(),
                      "machine": _common.machine_load()}))
    for row in rows:
        head = f"{row['model']} ({row['n_dof']} DOFs): two films / one film per speed-step {row['ratio']:.2f}"
        if opt.quick:
            print(f"QUICK: {head} (target <= {TARGET_RATIO} assessed only in the full run)")
        else:
            floor = row["ratio_floor_from_evaluation_throughput"]
            print(("PASS" if row["ratio"] <= TARGET_RATIO else "FAIL") + f": {head} (target <= {TARGET_RATIO}; "
                  f"the film evaluations at their throughput alone: {floor:.2f})")


if __name__ == "__main__":
    main()
