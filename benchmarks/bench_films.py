"""Cost of a speed-step with two oil films against one film, at the same number of DOFs (issue #14).

The rotor is the Jeffcott rotor of ``data/jeffcott_two_journals.toml`` (12 DOFs, films A and B). The one-film
variant keeps film A and puts at B a linear bearing with B's film linearised at the static equilibrium of the
middle speed (so both rotors have the same matrices' size, a similar motion, and the same linear algebra per step;
only the Newton iteration differs: 4 film DOFs against 2). Both sweep the same speeds (2,000-3,500 rev/min: below
the threshold, so the motion is the unbalance orbit in both) for the same revolutions, best of ``--repeat`` runs,
after a warm-up run that compiles.

Printed: one JSON line of figures, then one PASS/FAIL line against the target (two films at most 1.5x one film per
speed-step).

    python benchmarks/bench_films.py            # 64 speeds x 300 revolutions x 128 steps
    python benchmarks/bench_films.py --quick    # a small version (target not assessed)
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import _common

import rotorlib as rl
from rotorlib import stability
from rotorlib.description import LinearBearing
from rotorlib.newmark import _initial_states, integrate_batch

TARGET_RATIO = 1.5


def rotors(speed_rpm: float) -> tuple[rl.Rotor, rl.Rotor]:
    """The two-film Jeffcott rotor and its one-film variant (film B linearised at ``speed_rpm``)."""
    two = rl.load_rotor("data/jeffcott_two_journals.toml")
    m = rl.build_model(two, "lmm", "oil")
    K, C, _ = stability.journal_matrices(m, speed_rpm)
    ix, iy = m.film_dofs()[1]
    d = [ix, iy]
    kb, cb = K[np.ix_(d, d)], C[np.ix_(d, d)]
    b = LinearBearing(node=two.journals[1].node, kxx=kb[0, 0], kxy=kb[0, 1], kyx=kb[1, 0], kyy=kb[1, 1],
                      cxx=cb[0, 0], cxy=cb[0, 1], cyx=cb[1, 0], cyy=cb[1, 1], label="B linearised")
    one = dataclasses.replace(two, journals=two.journals[:1], bearings=(*two.bearings, b))
    return two, one


def time_sweep(rotor: rl.Rotor, speeds: np.ndarray, revolutions: int, repeats: int) -> dict:
    """Best wall time of the sweep (warm), and its mean Newton iterations per step."""
    m = rl.build_model(rotor, "lmm", "oil")
    init = _initial_states(m, speeds, "static", (0.0, 0.0))
    integrate_batch(m, speeds[:2], 2, 128, initial=init[:2], velocities=False)  # compile
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        res = integrate_batch(m, speeds, revolutions, 128, initial=init, velocities=False)
        times.append(time.perf_counter() - t)
    if not np.all(res.status == 0):
        raise SystemExit(f"{rotor.name}: a speed failed: {res.error(int(np.argmax(res.status != 0)))}")
    steps = len(speeds) * revolutions * 128
    return {"best_s": round(min(times), 4), "spread_s": round(max(times) - min(times), 4),
            "ns_per_speed_step": round(min(times) / steps * 1e9, 1),
            "newton_mean": round(float(res.newton_mean.mean()), 3), "n_dof": m.n_dof, "films": len(m.films)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="a small version (target not assessed)")
    ap.add_argument("--repeat", type=int, default=None, help="sweep runs (best kept)")
    opt = ap.parse_args()
    n_speeds, revolutions = (8, 20) if opt.quick else (64, 300)
    repeats = opt.repeat or (1 if opt.quick else 3)
    speeds = np.linspace(2000.0, 3500.0, n_speeds)
    two, one = rotors(float(np.median(speeds)))
    r2 = time_sweep(two, speeds, revolutions, repeats)
    r1 = time_sweep(one, speeds, revolutions, repeats)
    ratio = r2["ns_per_speed_step"] / r1["ns_per_speed_step"]
    print(json.dumps({"two_films": r2, "one_film": r1, "ratio": round(ratio, 3), "speeds": n_speeds,
                      "revolutions": revolutions, "steps_per_rev": 128, "machine": _common.machine_load()}))
    if opt.quick:
        print(f"QUICK: ratio {ratio:.2f} (target <= {TARGET_RATIO} assessed only in the full run)")
    else:
        ok = ratio <= TARGET_RATIO
        print(("PASS" if ok else "FAIL") + f": two films / one film per speed-step {ratio:.2f} (target <= "
              f"{TARGET_RATIO})")


if __name__ == "__main__":
    main()
