"""Benchmark of the explorer of notebook 08 (issue #7): one update takes 1 s or less at the default settings.

One update is what a slider release costs: the state at the default settings (``rotorlib.explorer.compute_state``:
the rig under the first loading condition at 5,000 rev/min, 200 discarded + 100 recorded revolutions at 128 steps per
revolution, regime and named components), then the redraw of the one-speed panels into the existing figure and the
move of the cascade's speed marker (``ExplorerFigure.show_state``), then the render to the PNG the widget shows
(``ExplorerFigure.png``, Agg). It is timed ``--repeats`` times after a warm-up (compiled code loaded, figure made);
printed are the median, best and worst wall times, the median breakdown (integrate, classify, draw, render) and the
CPU time of the process (which load from other jobs does not inflate). With ipywidgets importable, the same update
is also timed through the widget (a speed-slider release: compute, redraw, PNG, Output widget and text panel).

A configuration change (unbalance, phase, clearance, viscosity) first sweeps the cascade of the new configuration:
``compute_cascade`` on the coarse grid (600 to 16,000 rev/min in steps of 100, 155 speeds) and its redraw. Timed cold
(empty sweep cache, in a temporary folder), from the disk cache, and from the explorer's memory (redraw only).

The machine is shared: the load averages before and after and the CPU busy share are printed beside the figures. If
the target is missed, the PASS/FAIL line says whether the CPU time alone would have met it.

    python benchmarks/bench_explorer.py               # 5 repeats after a warm-up, cold + cached cascade
    python benchmarks/bench_explorer.py --repeats 9   # more repeats
    python benchmarks/bench_explorer.py --png out.png # also write the figure of the default state

Printed: one JSON line, then one PASS/FAIL line against the target (median update <= 1 s).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:  # run from a checkout without installing
    sys.path.insert(0, str(REPO))

import matplotlib  # noqa: E402
from _common import machine_load  # noqa: E402  (benchmarks/_common.py, beside this script)

matplotlib.use("Agg")

TARGET_S = 1.0


def stats(values: list[float]) -> dict:
    return {"median": round(statistics.median(values), 3), "best": round(min(values), 3),
            "worst": round(max(values), 3), "all": [round(v, 3) for v in values]}


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=5, help="timed updates after the warm-up (default 5)")
    ap.add_argument("--png", type=Path, help="write the figure of the default state here")
    args = ap.parse_args(argv)

    with tempfile.TemporaryDirectory(prefix="bench-explorer-cache-") as cache_dir:
        # the sweep cache reads ROTORLIB_CACHE when rotorlib.paths is imported: a cold cache of our own
        os.environ["ROTORLIB_CACHE"] = cache_dir
        import rotorlib
        from rotorlib.explorer import CASCADE_SPEEDS, ExplorerSettings, compute_cascade, compute_state
        from rotorlib.explorer_view import ExplorerFigure

        load_before = machine_load()
        rotor = rotorlib.load_rotor(REPO / "data" / "rig.toml")
        settings = ExplorerSettings.default(rotor)

        # warm-up: compiled kernels loaded, one figure made and drawn (a small cascade, not the one timed cold)
        t = time.perf_counter()
        warm_cascade = compute_cascade(rotor, settings, [2000.0, 6000.0], revolutions=16, discard=2, cache=False)
        fig = ExplorerFigure()
        fig.show_cascade(warm_cascade.sweep)
        state = compute_state(rotor, settings)
        fig.show_state(state)
        fig.png()
        warm_up_s = time.perf_counter() - t

        # configuration change, cold: the cascade of the default configuration swept into an empty cache
        t = time.perf_counter()
        cascade = compute_cascade(rotor, settings)
        fig.show_cascade(cascade.sweep, cascade.error)
        fig.show_state(compute_state(rotor, settings))
        fig.png()
        cold_s = time.perf_counter() - t
        assert not cascade.from_cache
        # ... from the disk cache, and from the explorer's memory (only the redraw)
        cached, memory = [], []
        for _ in range(3):
            t = time.perf_counter()
            c = compute_cascade(rotor, settings)
            fig.show_cascade(c.sweep, c.error)
            fig.show_state(compute_state(rotor, settings))
            fig.png()
            cached.append(time.perf_counter() - t)
            assert c.from_cache
            t = time.perf_counter()
            fig.show_cascade(cascade.sweep, cascade.error)
            fig.show_state(compute_state(rotor, settings))
            fig.png()
            memory.append(time.perf_counter() - t)

        # the update: compute, redraw into the existing figure, render
        walls, cpus, parts = [], [], {"integrate": [], "classify": [], "draw": [], "render": []}
        for _ in range(args.repeats):
            c0, t0 = time.process_time(), time.perf_counter()
            state = compute_state(rotor, settings)
            t1 = time.perf_counter()
            fig.show_state(state)
            t2 = time.perf_counter()
            png = fig.png()
            t3 = time.perf_counter()
            cpus.append(time.process_time() - c0)
            walls.append(t3 - t0)
            parts["integrate"].append(state.seconds["integrate"])
            parts["classify"].append(state.seconds["classify"])
            parts["draw"].append(t2 - t1)
            parts["render"].append(t3 - t2)
        assert state.ok, state.error

        # the same update through the widget: a release of the speed slider back at the default speed
        widget = None
        try:
            import ipywidgets  # noqa: F401
        except ImportError:
            widget = {"skipped": "ipywidgets not importable"}
        if widget is None:
            import contextlib
            import io

            from rotorlib.explorer_view import Explorer

            with contextlib.redirect_stdout(io.StringIO()):  # outside a kernel, display() prints reprs
                ex = Explorer(rotor, settings.speed_rpm)
                ws = []
                for _ in range(args.repeats):
                    ex.sliders["speed"].value = int(settings.speed_rpm) + 10
                    t = time.perf_counter()
                    ex.sliders["speed"].value = int(settings.speed_rpm)
                    ws.append(time.perf_counter() - t)
            assert ex.state.ok and ex.cascade_computations == 1
            widget = stats(ws)

        if args.png:
            args.png.write_bytes(png)
        load_after = machine_load()

    update = stats(walls)
    out = {
        "benchmark": "explorer_update",
        "settings": {"speed_rpm": settings.speed_rpm, "configuration": settings.describe(), "discard": 200,
                     "revolutions": 100, "steps_per_rev": 128},
        "regime": state.regime_line(),
        "update_s": update,
        "update_breakdown_median_s": {k: round(statistics.median(v), 4) for k, v in parts.items()},
        "update_cpu_s": stats(cpus),
        "widget_update_s": widget,
        "configuration_change_s": {"cold": round(cold_s, 2), "disk_cache": stats(cached), "memory": stats(memory)},
        "cascade": {"speeds": len(CASCADE_SPEEDS), "step_rpm": 100, "failed_speeds": int((~cascade.sweep.ok).sum()),
                    "sweep_s_cold": round(cascade.seconds, 2)},
        "warm_up_s": round(warm_up_s, 2),
        "png_bytes": len(png),
        "load_before": load_before,
        "load_after": load_after,
        "python": platform.python_version(),
        "matplotlib": matplotlib.__version__,
    }
    print(json.dumps(out))
    load = f"load {load_before['loadavg_1_5_15'][0]:g} -> {load_after['loadavg_1_5_15'][0]:g} on {os.cpu_count()} CPUs"
    line = (f"one update at the default settings: median {update['median']:.3f} s (best {update['best']:.3f}, worst "
            f"{update['worst']:.3f}, {args.repeats} runs; CPU {statistics.median(cpus):.3f} s) vs target "
            f"{TARGET_S:g} s [{load}]")
    if update["median"] <= TARGET_S:
        print(f"PASS: {line}")
        return 0
    why = (" - the CPU time alone meets the target: the miss is the load of other jobs"
           if statistics.median(cpus) <= TARGET_S else "")
    print(f"FAIL: {line}{why}")
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
