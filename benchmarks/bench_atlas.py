"""Throughput of a parameter atlas (rotorlib.atlas.Study): a 2-worker local Dask cluster against one process.

Throughput is speed-steps per second: Newmark steps integrated (discarded revolutions included), summed over the
grid points, over the wall time from the first task submitted to the last chunk file written (the reduction to
regimes inside the tasks and the client's writes included). Every chunk runs its numba kernel single-threaded, in
the one-process reference as on each worker, so that the two workers use the two cores without oversubscription:

    scaling efficiency = throughput(2 workers) / (2 x throughput(1 process)).

Runs alternate between the set-ups (so that a change of load from other users of the machine hits all of them)
and each uses a fresh study folder (nothing is skipped). The cluster is started once and warmed up (imports, numba
caches) before timing; a cold run, in which the study starts and stops its own cluster, is reported apart.

The machine may be shared: before each round the script waits (up to ``--max-wait`` s) until the CPU time used by
other processes is below ``--quiet`` cores, and it reports, for every run, the cores other processes used meanwhile
(all busy CPU time, steal included, minus this process tree's). A control set-up, two plain processes without Dask
each running half the grid, shows what the machine itself allows (two vCPUs need not scale as two cores).

    python benchmarks/bench_atlas.py [--speeds 40] [--phases 4] [--repeat 5] [--chunk-speeds N]
    python benchmarks/bench_atlas.py --quick     # CI: 12 speeds x 2 phases, 32 + 16 revolutions, ~15 s

Prints figures, one JSON line and PASS/FAIL against an efficiency of 0.8: best 2-worker over best 1-process
throughput (others' load only slows runs down); pairs of runs both undisturbed (others under ``--clean`` cores)
give a second estimate.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import contextlib
import json
import multiprocessing
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import rotorlib as rl
from rotorlib import atlas, atlas_cluster

TARGET = 0.8


def _warm() -> str:
    """Import rotorlib and run one tiny chunk in this process (numba's caches loaded, BLAS initialised)."""
    from rotorlib import load_rotor
    from rotorlib.atlas import Study, _run_chunk

    s = Study(load_rotor("data/rig.toml"), [3000.0], phase_deg=0.0, revolutions=24, discard=0, steps_per_rev=32)
    _run_chunk(s._specs[s.chunks[0].key])  # the task alone: nothing is written
    return str(Path(atlas.__file__).parent)


def _load() -> str:
    return "load average " + ", ".join(f"{x:.2f}" for x in os.getloadavg())


def _busy() -> tuple[float, float]:
    """(busy CPU seconds of the machine, steal included; CPU seconds of this process and its children)."""
    import psutil

    t = psutil.cpu_times()
    busy = t.user + t.nice + t.system + t.irq + t.softirq + getattr(t, "steal", 0.0)
    me = psutil.Process()
    own = 0.0
    for p in [me, *me.children(recursive=True)]:
        with contextlib.suppress(psutil.Error):
            c = p.cpu_times()
            own += c.user + c.system
    return busy, own


class Foreign:
    """Cores used by other processes between enter and exit."""

    def __enter__(self) -> Foreign:
        self.t, (self.busy, self.own) = time.perf_counter(), _busy()
        return self

    def __exit__(self, *exc: object) -> None:
        busy, own = _busy()
        self.cores = max(0.0, (busy - self.busy) - (own - self.own)) / (time.perf_counter() - self.t)


def _wait_quiet(limit: float, max_wait: float) -> float:
    """Wait until other processes use less than ``limit`` cores over 2 s (at most ``max_wait`` s); the last value."""
    t0 = time.perf_counter()
    while True:
        with Foreign() as f:
            time.sleep(2.0)
        if f.cores < limit or time.perf_counter() - t0 > max_wait:
            return f.cores


def _task_cpu(study: atlas.Study) -> float:
    """CPU seconds the chunks' tasks took, from the chunk files (a figure little changed by other users)."""
    total = 0.0
    for c in study.chunks:
        with np.load(study.chunk_path(c)) as z:
            total += json.loads(str(z["meta"]))["worker"]["cpu_seconds"]
    return total


def _half(args: tuple[list[float], list[float], dict]) -> float:
    """Control: one plain process runs a synchronous study of some phases; returns its compute seconds."""
    speeds, phases, settings = args
    from rotorlib import load_rotor
    from rotorlib.atlas import Study

    with tempfile.TemporaryDirectory() as d:
        return Study(load_rotor("data/rig.toml"), speeds, phase_deg=phases, folder=d, **settings).run(
            scheduler="synchronous", progress=False).seconds


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--speeds", type=int, default=40)
    ap.add_argument("--phases", type=int, default=4)
    ap.add_argument("--revolutions", type=int, default=100)
    ap.add_argument("--discard", type=int, default=100)
    ap.add_argument("--steps-per-rev", type=int, default=128)
    ap.add_argument("--chunk-speeds", type=int, default=None)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--no-cold", action="store_true", help="skip the run that starts its own cluster")
    ap.add_argument("--no-control", action="store_true", help="skip the two plain processes")
    ap.add_argument("--quiet", type=float, default=0.15, help="wait until other processes use fewer cores")
    ap.add_argument("--max-wait", type=float, default=60.0, help="longest wait for a quiet machine (s)")
    ap.add_argument("--quick", action="store_true", help="a small grid; prints QUICK instead of PASS/FAIL")
    ap.add_argument("--clean", type=float, default=0.1, help="a run is undisturbed if others used fewer cores")
    a = ap.parse_args()
    if a.quick:  # the target applies to the full grid only: this checks that the script and the cluster work
        a.speeds, a.phases, a.revolutions, a.discard, a.repeat, a.max_wait = 12, 2, 32, 16, 2, 5.0

    from distributed import Client

    rig = rl.load_rotor("data/rig.toml")
    speeds = np.linspace(1000.0, 15000.0, a.speeds)
    phases = np.linspace(0.0, 180.0, a.phases)

    def study(folder: str) -> atlas.Study:
        return atlas.Study(rig, speeds, phase_deg=phases, revolutions=a.revolutions, discard=a.discard,
                           steps_per_rev=a.steps_per_rev, chunk_speeds=a.chunk_speeds, folder=folder)

    probe = study("unused")  # the chunking only: a Study writes nothing before run()
    steps = a.speeds * a.phases * (a.revolutions + a.discard) * a.steps_per_rev
    print(f"grid: {a.speeds} speeds x {a.phases} phases, {a.revolutions} + {a.discard} revolutions at "
          f"{a.steps_per_rev} steps/rev = {steps:.3g} speed-steps in {len(probe.chunks)} chunks of "
          f"<= {max(c.speeds.stop - c.speeds.start for c in probe.chunks)} speeds")
    print("numba: every chunk single-threaded (numba.set_num_threads(1) in the task; workers also get "
          "NUMBA_NUM_THREADS=1); efficiency = throughput_2workers / (2 x throughput_1process)")
    print(f"before: {_load()} on {os.cpu_count()} CPUs")

    settings = {"revolutions": a.revolutions, "discard": a.discard, "steps_per_rev": a.steps_per_rev,
                "chunk_speeds": a.chunk_speeds}
    halves = [(speeds.tolist(), phases[i::2].tolist(), settings) for i in range(2)]
    _warm()
    one: list[float] = []
    two: list[float] = []
    ctl: list[float] = []
    foreign: list[dict[str, float]] = []
    cpu: list[float] = []
    spawn = multiprocessing.get_context("spawn")
    with atlas_cluster.local_cluster(2) as cluster, Client(cluster, set_as_default=False) as client, \
            concurrent.futures.ProcessPoolExecutor(2, mp_context=spawn, initializer=_warm) as pool:
        paths = client.run(_warm)
        print(f"workers import rotorlib from {sorted(set(paths.values()))}")
        if not a.no_control:
            list(pool.map(time.sleep, [1.0, 1.0]))  # both control processes started and warmed up
        for r in range(a.repeat):
            quiet = _wait_quiet(a.quiet, a.max_wait)
            with tempfile.TemporaryDirectory() as d1, tempfile.TemporaryDirectory() as d2:
                s1, s2 = study(d1), study(d2)
                with Foreign() as f1:
                    rep1 = s1.run(scheduler="synchronous", progress=False)
                with Foreign() as f2:
                    rep2 = s2.run(scheduler=client, progress=False)
                cpu.append(_task_cpu(s2) / _task_cpu(s1))
            assert rep1.speed_steps == rep2.speed_steps == steps
            one.append(rep1.throughput)
            two.append(rep2.throughput)
            line = (f"repeat {r + 1} (others {quiet:.2f} cores before): 1 process {rep1.seconds:5.2f} s "
                    f"{rep1.throughput / 1e6:.3f} M speed-steps/s [others {f1.cores:.2f}], 2 workers "
                    f"{rep2.seconds:5.2f} s {rep2.throughput / 1e6:.3f} M/s [others {f2.cores:.2f}]")
            foreign.append({"before": quiet, "one": f1.cores, "two": f2.cores})
            if not a.no_control:
                with Foreign() as f3:
                    t = time.perf_counter()
                    list(pool.map(_half, halves))
                    ctl.append(steps / (time.perf_counter() - t))
                foreign[-1]["control"] = f3.cores
                line += f", 2 plain processes {ctl[-1] / 1e6:.3f} M/s [others {f3.cores:.2f}]"
            print(line)
    cold = None
    if not a.no_cold:
        with tempfile.TemporaryDirectory() as d:
            t = time.perf_counter()
            rep = study(d).run(scheduler="local", n_workers=2, progress=False)
            cold = {"wall_s": time.perf_counter() - t, "startup_s": rep.startup_seconds, "compute_s": rep.seconds,
                    "throughput": rep.throughput}
        print(f"cold run (the study starts and stops its own 2-worker cluster): {cold['wall_s']:.2f} s wall, of "
              f"which {cold['startup_s']:.2f} s start-up; compute {cold['throughput'] / 1e6:.3f} M speed-steps/s "
              "(first tasks include the workers' imports)")

    def spread(v: list[float]) -> float:
        return (max(v) - min(v)) / max(v)

    # Other users' load can only slow a run down: the best run of each set-up is the best estimate of its
    # undisturbed throughput. Pairs run back to back, both undisturbed, give a second estimate.
    eff = max(two) / (2 * max(one))
    eff_median = statistics.median(two) / (2 * statistics.median(one))
    pairs = [t / (2 * o) for o, t, f in zip(one, two, foreign, strict=True) if max(f["one"], f["two"]) < a.clean]
    print(f"1 process : best {max(one) / 1e6:.3f} M speed-steps/s, spread {100 * spread(one):.1f} % over "
          f"{a.repeat} runs")
    print(f"2 workers : best {max(two) / 1e6:.3f} M speed-steps/s, spread {100 * spread(two):.1f} %")
    print(f"scaling efficiency on 2 workers: {eff:.3f} (best over best), {eff_median:.3f} (median over median)")
    if pairs:
        print(f"  pairs run back to back with others < {a.clean} cores: {len(pairs)}, efficiency "
              f"{min(pairs):.3f} .. {max(pairs):.3f}, median {statistics.median(pairs):.3f}")
    else:
        print(f"  no pair ran with others < {a.clean} cores: the machine was busy throughout")
    print(f"CPU time of the tasks on the 2 workers / in one process: {min(cpu):.3f} .. {max(cpu):.3f} (Dask and "
          "two processes running at once cost this much per task)")
    eff_ctl = None
    if ctl:
        eff_ctl = max(ctl) / (2 * max(one))
        print(f"control, 2 plain processes without Dask: best {max(ctl) / 1e6:.3f} M speed-steps/s, efficiency "
              f"{eff_ctl:.3f} (what the machine allows)")
    print(f"after: {_load()}")
    out = {"bench": "atlas", "speeds": a.speeds, "phases": a.phases, "revolutions": a.revolutions,
           "discard": a.discard, "steps_per_rev": a.steps_per_rev, "chunks": len(probe.chunks),
           "speed_steps": steps, "throughput_1proc": max(one), "throughput_2workers": max(two),
           "throughput_1proc_all": one, "throughput_2workers_all": two, "efficiency": eff,
           "efficiency_median": eff_median, "efficiency_undisturbed_pairs": pairs,
           "throughput_control_all": ctl, "efficiency_control": eff_ctl,
           "quick": a.quick, "foreign_cores": foreign, "task_cpu_ratio": cpu, "cold": cold,
           "loadavg": os.getloadavg(), "target": TARGET}
    print(json.dumps(out))
    if a.quick:
        print(f"QUICK: scaling efficiency {eff:.3f} on a small grid (the {TARGET} target applies to the full one)")
        return 0
    ok = eff >= TARGET
    print(f"{'PASS' if ok else 'FAIL'}: scaling efficiency {eff:.3f} {'>=' if ok else '<'} {TARGET}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
