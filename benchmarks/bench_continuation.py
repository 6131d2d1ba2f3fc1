"""Benchmark of continuation (issue #16): the rig's synchronous branch with its multipliers, beside the cascade.

The branch: the rig (``data/rig.toml``) under the first loading condition, its synchronous orbit shot at 600 rev/min
(:func:`rotorlib.periodic_orbit`, 128 steps per revolution) and continued to 15,000 rev/min in steps of at most
100 rev/min (:func:`rotorlib.continue_branch`), every orbit with its Floquet multipliers, every bifurcation located.
The brute-force cascade beside it: the paper's protocol, :func:`rotorlib.sweep` of the same range every 100 rev/min,
each speed from its static equilibrium, 200 discarded and 100 recorded revolutions at 128 steps per revolution,
``cache=False``, and its regimes (:meth:`rotorlib.Sweep.regimes`).

What each tells: the branch gives the orbit, its stability (how fast a disturbance grows or decays, per revolution)
and where and how it changes (fold, period doubling, Neimark-Sacker), to a fraction of a rev/min; the cascade gives
the motion a start from the static equilibrium settles on at each grid speed, and so where that motion changes,
to within a grid step, without saying whether another motion coexists.

Printed: one JSON line of figures, then one PASS/FAIL line against the target of issue #16 (the branch with its
multipliers in 10 s or less on the 2-core machine). README.md in this folder says what each figure means.

    python benchmarks/bench_continuation.py            # the branch (best of 3) and the cascade (~1 min)
    python benchmarks/bench_continuation.py --quick    # 600 to 3,500 rev/min, 64 steps/rev (CI; no verdict)
"""

from __future__ import annotations

import argparse
import datetime
import json
import resource
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:  # run from a checkout without installing
    sys.path.insert(0, str(REPO))

import numba  # noqa: E402
from _common import machine_load  # noqa: E402  (benchmarks/_common.py, beside this script)

import rotorlib as rl  # noqa: E402
from rotorlib.landmarks import landmarks  # noqa: E402
from rotorlib.paper.rig import loading_condition  # noqa: E402

TARGET_WALL_S = 10.0
FULL = {"start": 600.0, "stop": 15000.0, "step": 100.0, "steps_per_rev": 128}
QUICK = {"start": 600.0, "stop": 3500.0, "step": 100.0, "steps_per_rev": 64}


def cpu_s() -> float:
    """User + system CPU time of this process, all threads (s)."""
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def rig() -> rl.Rotor:
    return loading_condition(rl.load_rotor(REPO / "data" / "rig.toml"), 1)


def time_branch(cfg: dict, repeats: int) -> dict:
    """The branch from the start's shooting to its end, ``repeats`` times (compiled code loaded first)."""
    r = rig()
    warm = rl.periodic_orbit(r, 1000.0, steps_per_rev=32)
    rl.continue_branch(warm, 1100.0, step=100.0)  # every kernel the branch uses, compiled or loaded here
    walls, cpus = [], []
    for _ in range(repeats):
        c, t = cpu_s(), time.perf_counter()
        start = rl.periodic_orbit(r, cfg["start"], steps_per_rev=cfg["steps_per_rev"])
        b = rl.continue_branch(start, cfg["stop"], step=cfg["step"])
        walls.append(time.perf_counter() - t)
        cpus.append(cpu_s() - c)
    return {"walls": walls, "cpus": cpus, "n_orbits": len(b.orbits), "end": b.end,
            "events": [[e.kind, round(e.value, 1)] for e in b.events], "unstable_stretches_rpm": unstable(b),
            "shooting_iterations_mean": round(float(np.mean([o.iterations for o in b.orbits])), 2)}


def unstable(b: rl.Branch) -> list[list[float]]:
    """Each unstable stretch, its ends at the located bifurcations (or the branch's ends), rev/min."""
    n, out = len(b.orbits), []
    for first, stop, stable in b.segments():
        if stable:
            continue
        last = n - 1 if stop == n else stop - 2  # a stretch before the end shares its next (stable) point
        lo = next((e.value for e in b.events if e.after == first - 1), b.values[first])
        hi = next((e.value for e in reversed(b.events) if e.after == last), b.values[last])
        out.append([round(float(lo), 1), round(float(hi), 1)])
    return out


def time_cascade(cfg: dict) -> dict:
    """The paper's cascade of the same range and grid, and what its regimes say."""
    r = rig()
    speeds = np.arange(cfg["start"], cfg["stop"] + 1, cfg["step"])
    rl.sweep(r, [2000.0, 6000.0], discard=2, revolutions=16, steps_per_rev=64, cache=False, progress=False)
    c, t = cpu_s(), time.perf_counter()
    s = rl.sweep(r, speeds, cache=False, progress=False)
    wall, cpu = time.perf_counter() - t, cpu_s() - c
    regimes = s.regimes()
    kinds = [g.kind for g in regimes]
    changes = [[round(float(speeds[i + 1])), f"{kinds[i]} -> {kinds[i + 1]}"]
               for i in range(len(kinds) - 1) if kinds[i] != kinds[i + 1]]
    lm = landmarks(s.speeds_rpm, regimes)
    return {"wall_s": round(wall, 3), "cpu_s": round(cpu, 3), "n_speeds": len(speeds),
            "regime_changes": changes, "whirl_onset_rpm": lm.whirl_onset_rpm, "first_whip_rpm": lm.first_whip_rpm,
            "speed_steps": len(speeds) * (s.discard + s.revolutions) * 128}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="a small version for CI (target not assessed)")
    ap.add_argument("--repeat", type=int, default=None, help="branch runs (best and spread reported)")
    ap.add_argument("--no-cascade", action="store_true", help="time the branch only")
    opt = ap.parse_args()
    cfg = QUICK if opt.quick else FULL
    repeats = opt.repeat or (1 if opt.quick else 3)
    load_start = machine_load()
    br = time_branch(cfg, repeats)
    cas = None if opt.no_cascade else time_cascade(cfg)
    wall = min(br["walls"])
    result = {
        "benchmark": "continuation-quick" if opt.quick else "continuation",
        "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
        "range_rpm": [cfg["start"], cfg["stop"]], "max_step_rpm": cfg["step"], "steps_per_rev": cfg["steps_per_rev"],
        "branch_wall_s": round(wall, 3), "branch_wall_s_runs": [round(w, 3) for w in br["walls"]],
        "branch_cpu_s_runs": [round(c, 3) for c in br["cpus"]],
        "branch_orbits": br["n_orbits"], "branch_end": br["end"], "branch_events": br["events"],
        "branch_unstable_stretches_rpm": br["unstable_stretches_rpm"],
        "shooting_iterations_mean": br["shooting_iterations_mean"],
        "threads": numba.get_num_threads(),
        "load_start": load_start, "load_end": machine_load(),
    }
    if cas is not None:
        result |= {"cascade_" + k: v for k, v in cas.items()}
        result["cascade_over_branch_wall"] = round(cas["wall_s"] / wall, 1)
    print(json.dumps(result))
    verdict = wall <= TARGET_WALL_S and br["end"] == "range"
    line = (f"branch {cfg['start']:.0f}-{cfg['stop']:.0f} rev/min: {br['n_orbits']} orbits with multipliers, "
            f"{len(br['events'])} events in {wall:.2f} s (target <= {TARGET_WALL_S:.0f} s)")
    if cas is not None:
        line += (f"; cascade of {cas['n_speeds']} speeds {cas['wall_s']:.2f} s, {len(cas['regime_changes'])} "
                 "regime changes")
    if opt.quick:
        print(f"QUICK: {line}")
    else:
        print(f"{'PASS' if verdict else 'FAIL'}: {line}")


if __name__ == "__main__":
    main()
