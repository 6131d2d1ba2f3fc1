"""Benchmark of the speed sweep (issue #4): the paper's cascade, against a plain one-speed-at-a-time baseline.

The cascade: the rig (``data/rig.toml``) under the first loading condition, 600 to 15,000 rev/min in steps of 50
(289 speeds), each from its static equilibrium, 200 discarded and 100 recorded revolutions at 128 steps per
revolution, journal and disc DOFs recorded (``rotorlib.sweeps.sweep`` defaults), sweep cache off (``cache=False``) so
that the computation is what is timed.

Printed: one JSON line of figures, then one PASS/FAIL line against the targets of issue #4 (full cascade in 10 s or
less on the 2-core machine, 1.5 GB or less peak memory, 100x or more faster than the baseline). README.md in this
folder says what each figure means.

    python benchmarks/bench_cascade.py                  # the full cascade (about a minute with the baseline)
    python benchmarks/bench_cascade.py --quick          # a small version for CI (well under a minute)
    python benchmarks/bench_cascade.py --compare-numpy  # also: numpy vectorised across speeds vs the numba kernel

Internal: ``--compile-probe`` is the subprocess that times the first call in a given numba cache folder.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:  # run from a checkout without installing
    sys.path.insert(0, str(REPO))

import numba  # noqa: E402
from _common import machine_load  # noqa: E402  (benchmarks/_common.py, beside this script)

import rotorlib as rl  # noqa: E402
import rotorlib.newmark as nm  # noqa: E402
from rotorlib.bearings.short import capone_jacobian  # noqa: E402
from rotorlib.paper.rig import loading_condition  # noqa: E402
from rotorlib.reference import integrate_ivp  # noqa: E402
from rotorlib.sweeps import sweep  # noqa: E402

TARGET_WALL_S = 10.0
TARGET_RSS_MB = 1500.0
TARGET_SPEEDUP = 100.0
C = 0.3e-3  # rig clearance (m), for errors in units of c

FULL = {"speeds": np.arange(600.0, 15001.0, 50.0), "discard": 200, "revolutions": 100, "steps_per_rev": 128}
QUICK = {"speeds": np.linspace(600.0, 15000.0, 12).round(), "discard": 20, "revolutions": 20, "steps_per_rev": 128}
# the probe: enough to compile (or load) every kernel a sweep uses, too little to take time itself
PROBE = {"speeds": [2000.0, 6000.0], "discard": 2, "revolutions": 16, "steps_per_rev": 64}

# Baseline: LSODA switches to BDF when the problem is stiff, and it is: the graphite bearing (2e8 N/m on 23 g)
# gives a ~15 kHz mode, so explicit methods are held to tiny steps (DOP853 at rtol 1e-6: 0.07 s per revolution at
# 12,600 rev/min, 1.4 s at 600; LSODA 0.005-0.011 s). rtol 1e-4 (atol 1e-7 c) is the loosest tolerance at which
# LSODA is still more accurate than Newmark at 128 steps per revolution against a tight DOP853 reference (this
# script measures both errors in full mode); 1e-6 is reported beside it.
BASELINE = {"method": "LSODA", "rtol": 1e-4, "atol": 1e-7}
BASELINE_TIGHT = {"method": "LSODA", "rtol": 1e-6, "atol": 1e-9}


def rig() -> rl.Rotor:
    return loading_condition(rl.load_rotor(REPO / "data" / "rig.toml"), 1)


def peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # kB on Linux


def cpu_s() -> float:
    """User + system CPU time of this process, all threads (s): less sensitive than wall time to others' load."""
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


# ------------------------------------------------------------------------------------------------------------------
# compile time: the first call in a fresh numba cache folder, then in the same (now warm) folder
# ------------------------------------------------------------------------------------------------------------------


def compile_probe() -> None:
    """Subprocess body: time the first and the second probe sweep in this process; print JSON."""
    t0 = time.perf_counter()
    r = rig()
    t1 = time.perf_counter()
    sweep(r, cache=False, progress=False, **_sweep_kwargs(PROBE))
    t2 = time.perf_counter()
    sweep(r, cache=False, progress=False, **_sweep_kwargs(PROBE))
    t3 = time.perf_counter()
    print(json.dumps({"load_rotor_s": t1 - t0, "first_s": t2 - t1, "second_s": t3 - t2}))


def compile_times() -> dict:
    """First-call times in subprocesses: compile (fresh NUMBA_CACHE_DIR) and load (same folder, warm)."""
    with tempfile.TemporaryDirectory(prefix="numba-cache-") as folder:
        env = os.environ | {"NUMBA_CACHE_DIR": folder}
        runs = []
        for _ in range(2):
            t = time.perf_counter()
            p = subprocess.run([sys.executable, __file__, "--compile-probe"], env=env, capture_output=True,
                               text=True, check=True)
            runs.append(json.loads(p.stdout.strip().splitlines()[-1]) | {"process_s": time.perf_counter() - t})
    fresh, warm = runs
    return {
        # the first call less the second: what compiling (or loading the compiled code) adds
        "compile_s": round(fresh["first_s"] - fresh["second_s"], 3),
        "cached_load_s": round(warm["first_s"] - warm["second_s"], 3),
        "probe_first_call_s": [round(fresh["first_s"], 3), round(warm["first_s"], 3)],
        "probe_process_s": [round(fresh["process_s"], 2), round(warm["process_s"], 2)],
    }


# ------------------------------------------------------------------------------------------------------------------
# the sweep and the baseline
# ------------------------------------------------------------------------------------------------------------------


def _sweep_kwargs(cfg: dict) -> dict:
    return {"speeds_rpm": cfg["speeds"], "discard": cfg["discard"], "revolutions": cfg["revolutions"],
            "steps_per_rev": cfg["steps_per_rev"]}


def time_sweep(cfg: dict, repeats: int) -> dict:
    r = rig()
    sweep(r, cache=False, progress=False, **_sweep_kwargs(PROBE))  # compiled code loaded (or compiled) here
    rss_before = peak_rss_mb()
    walls, cpus = [], []
    for _ in range(repeats):
        c, t = cpu_s(), time.perf_counter()
        s = sweep(r, cache=False, progress=False, **_sweep_kwargs(cfg))
        walls.append(time.perf_counter() - t)
        cpus.append(cpu_s() - c)
        n_failed = int((~s.ok).sum())
        result_mb = s.q.nbytes / 2**20
        del s
    steps = len(cfg["speeds"]) * (cfg["discard"] + cfg["revolutions"]) * cfg["steps_per_rev"]
    return {"walls": walls, "cpus": cpus, "speed_steps": steps, "n_failed": n_failed, "result_mb": result_mb,
            "rss_before_mb": rss_before, "peak_rss_mb": peak_rss_mb()}


def time_baseline(cfg: dict, speeds: list[float], revolutions: int, settings: dict, repeats: int = 1) -> dict:
    """integrate_ivp at each speed (same equations, same static-equilibrium start) over ``revolutions``.

    Each speed is run ``repeats`` times and its best time kept, as the sweep's best run is: best against best.
    """
    r = rig()
    dofs = ("x5", "y5", "x3", "y3", "x4", "y4")
    integrate_ivp(r, 3000.0, revolutions=1, samples_per_rev=16, **settings)  # compiled right-hand side loaded
    total = cfg["discard"] + cfg["revolutions"]
    discard = min(cfg["discard"], revolutions - 1)
    per_speed, per_speed_cpu = [], []
    for s in speeds:
        best = best_cpu = np.inf
        for _ in range(repeats):
            c, t = cpu_s(), time.perf_counter()
            integrate_ivp(r, s, revolutions=revolutions - discard, samples_per_rev=cfg["steps_per_rev"],
                          discard=discard, dofs=dofs, **settings)
            best = min(best, time.perf_counter() - t)
            best_cpu = min(best_cpu, cpu_s() - c)
        per_speed.append(best * total / revolutions)  # scaled to the cascade's revolutions
        per_speed_cpu.append(best_cpu * total / revolutions)
    mean = float(np.mean(per_speed))
    return {"s_per_speed": mean, "per_speed_s": [round(x, 3) for x in per_speed],
            "scaled_s": mean * len(cfg["speeds"]), "revolutions_run": revolutions,
            "cpu_scaled_s": float(np.mean(per_speed_cpu)) * len(cfg["speeds"])}


def baseline_accuracy(speeds: list[float], revolutions: int = 4) -> dict:
    """Largest journal/disc difference (units of c) to DOP853 at rtol 1e-11 over the first revolutions."""
    r = rig()
    dofs = ("x5", "y5", "x3", "y3", "x4", "y4")
    out = {}
    for s in speeds:
        ref = integrate_ivp(r, s, revolutions, 128, dofs=dofs, method="DOP853", rtol=1e-11, atol=1e-13).q
        e = {"newmark_128": np.max(np.abs(nm.integrate(r, s, revolutions, 128, dofs=dofs).q - ref)) / C}
        for st in (BASELINE, BASELINE_TIGHT):
            q = integrate_ivp(r, s, revolutions, 128, dofs=dofs, **st).q
            e[f"{st['method']}_rtol{st['rtol']:g}"] = np.max(np.abs(q - ref)) / C
        out[f"{s:g}"] = {k: float(f"{v:.2e}") for k, v in e.items()}
    return out


# ------------------------------------------------------------------------------------------------------------------
# vectorised across speeds (numpy) vs compiled and parallel over speeds (numba)
# ------------------------------------------------------------------------------------------------------------------

KERNEL_ARGS = ("P wc ws wg Q state0 g_init dtau coef n_steps n_skip rec_idx fdofs rho kinds e_contact e_wall out_u "
               "out_v status fail_step fail_value fail_film newton_total").split()


def kernel_arguments(speeds: np.ndarray, revolutions: int, steps_per_rev: int) -> dict:
    """The exact arguments integrate_batch hands to the numba kernel (captured, the kernel not run)."""
    r = rig()
    m = rl.build_model(r, "lmm", "oil")
    init = nm._initial_states(m, speeds, "static", (0.0, 0.0))
    captured = {}
    real = nm._kernel
    nm._kernel = lambda *a: captured.update(zip(KERNEL_ARGS, a, strict=True))
    try:
        nm.integrate_batch(m, speeds, revolutions, steps_per_rev, 0, ("x5", "y5", "x3", "y3", "x4", "y4"),
                           None, init)
    finally:
        nm._kernel = real
    return captured


def numpy_kernel(P, wc, ws, wg, Q, state0, g_init, dtau, coef, n_steps, n_skip, rec_idx, fdofs, rho, kinds,
                 e_contact, e_wall, out_u, out_v, status, fail_step, fail_value, fail_film, newton_total):
    """The numba kernel's step, written in numpy: every operation vectorised across the speeds.

    Same scheme, same predictor and the same damped Newton iteration on the journal (Capone force and Jacobian for
    all speeds in one call of ``rotorlib.bearings.short.capone_jacobian``). Per-speed failures are not handled
    (none occur in the benchmark's sweeps; the function stops if one does).
    """
    n = P.shape[1]
    has_journal = kinds.shape[0] == 1  # the rig's one film (rho = 1)
    jx, jy = fdofs[0]
    a0, a1, a2, a3, a4, a5 = coef
    use_acc = a5 != 0.0
    width = 3 * n if use_acc else 2 * n
    Pt = np.ascontiguousarray(np.swapaxes(P[:, :, :width], 1, 2))  # (S, width, n): un = st @ Pt, one matmul
    J = np.array([jx, jy])
    Qj = Q[:, J, :]  # (S, 2, 2) journal rows of Q
    st = state0.copy()
    g = g_init.copy()
    p = g.copy()
    if n_skip == 0:
        out_u[:, 0] = st[:, rec_idx]
        out_v[:, 0] = st[:, n + rec_idx]
    c_old, s_old = 1.0, 0.0
    tol, maxit = nm.NEWTON_TOL, nm.NEWTON_MAXITER
    for k in range(1, n_steps + 1):
        tau = k * dtau
        c_t, s_t = np.cos(tau), np.sin(tau)
        cc, ss = c_t + a3 * c_old, s_t + a3 * s_old
        c_old, s_old = c_t, s_t
        un = np.matmul(st[:, None, :width], Pt)[:, 0]
        un += wc * cc + ws * ss + (1.0 + a3) * wg + a3 * np.einsum("sij,sj->si", Q, g)
        if has_journal:
            h = -a1 * st[:, J] - a4 * st[:, n + J] - a5 * st[:, 2 * n + J]
            e = 2.0 * g - p
            p = g
            zl = un[:, J]
            z = zl + np.einsum("sij,sj->si", Qj, e)
            far = np.einsum("si,si->s", z, z) >= 0.99
            if far.any():
                zf = st[far][:, J] + dtau * st[far][:, n + J]
                ez = np.einsum("si,si->s", zf, zf)
                zf[ez >= 0.999] *= (0.999 / np.sqrt(ez[ez >= 0.999]))[:, None]
                z[far] = zf
            z, g, its = _numpy_newton(zl, Qj, h, a1, z, tol, maxit)
            newton_total += its
            ez2 = np.einsum("si,si->s", z, z)
            if np.any(ez2 >= e_contact * e_contact):
                raise RuntimeError(f"contact at step {k}: the numpy comparison handles no failures")
            un += np.einsum("sij,sj->si", Q, g)
        du = un - st[:, :n]
        vel = a1 * du - a4 * st[:, n:2 * n] - a5 * st[:, 2 * n:]
        if use_acc:
            st[:, 2 * n:] = a0 * du - a2 * st[:, n:2 * n] - a3 * st[:, 2 * n:]
        st[:, n:2 * n] = vel
        st[:, :n] = un
        if k >= n_skip:
            out_u[:, k - n_skip] = st[:, rec_idx]
            out_v[:, k - n_skip] = st[:, n + rec_idx]


def _numpy_newton(zl, Qj, h, a1, z, tol, maxit):
    """``z = zl + Qj f(z, a1 z + h)`` for every speed at once; the kernel's damped Newton, masked per speed."""
    S = z.shape[0]
    z = z.copy()
    z_out = np.empty_like(z)
    f_out = np.empty_like(z)
    its = np.zeros(S, dtype=np.int64)
    o = np.zeros_like(z)
    step = np.zeros_like(z)
    r_old = np.full(S, np.inf)
    lam = np.ones(S)
    todo = np.arange(S)
    for it in range(1, maxit + 1):
        zt = z[todo]
        f, Jac = capone_jacobian(zt[:, 0], zt[:, 1], a1 * zt[:, 0] + h[todo, 0], a1 * zt[:, 1] + h[todo, 1])
        Qt = Qj[todo]
        r = zt - zl[todo] - np.einsum("sij,sj->si", Qt, f)
        rn = np.abs(r).sum(axis=1)
        if not np.all(np.isfinite(rn)):
            raise RuntimeError("non-finite residual: the numpy comparison handles no failures")
        back = (rn > r_old[todo]) & (rn > tol) & (lam[todo] > 1e-6)  # overshot: take half of the last step
        if back.any():
            b = todo[back]
            lam[b] *= 0.5
            z[b] = o[b] - lam[b, None] * step[b]
        fwd = ~back
        t = todo[fwd]
        D = Jac[fwd][:, :, :2] + a1 * Jac[fwd][:, :, 2:]
        M = np.eye(2) - np.einsum("sij,sjk->sik", Qt[fwd], D)
        rf = r[fwd]
        det = M[:, 0, 0] * M[:, 1, 1] - M[:, 0, 1] * M[:, 1, 0]
        s = np.stack([(M[:, 1, 1] * rf[:, 0] - M[:, 0, 1] * rf[:, 1]) / det,
                      (M[:, 0, 0] * rf[:, 1] - M[:, 1, 0] * rf[:, 0]) / det], axis=1)
        conv = np.abs(s).sum(axis=1) < tol
        c = t[conv]
        z_out[c] = z[c] - s[conv]
        f_out[c] = f[fwd][conv]
        its[c] = it
        go = t[~conv]
        sg = s[~conv]
        o[go] = z[go]
        step[go] = sg
        r_old[go] = rn[fwd][~conv]
        lam[go] = 1.0
        nz = z[go] - sg
        out = np.einsum("si,si->s", nz, nz) >= 1.0
        while out.any():  # stay inside the bearing: shorten the step (the root lies inside)
            lam[go[out]] *= 0.5
            nz[out] = z[go[out]] - lam[go[out], None] * sg[out]
            out = (np.einsum("si,si->s", nz, nz) >= 1.0) & (lam[go] > 1e-12)
        z[go] = nz
        todo = np.concatenate([todo[back], go])
        if todo.size == 0:
            return z_out, f_out, its
        todo.sort()
    raise RuntimeError("Newton did not converge: the numpy comparison handles no failures")


def compare_numpy(n_speeds: int, revolutions: int, repeats: int = 3) -> dict:
    """numpy vs numba kernel on the same captured arguments: agreement and speed-steps per second."""
    speeds = np.linspace(600.0, 15000.0, n_speeds).round()
    args = kernel_arguments(speeds, revolutions, 128)
    times = {"numba": [], "numpy": []}
    outs = {}
    for name, kern in (("numba", nm._kernel), ("numpy", numpy_kernel)):
        for _ in range(repeats if name == "numba" else 1):
            a = dict(args)
            for key in ("out_u", "out_v", "status", "fail_step", "fail_value", "fail_film", "newton_total"):
                a[key] = np.zeros_like(args[key])
            a["out_u"][:] = np.nan
            t = time.perf_counter()
            kern(*(a[k] for k in KERNEL_ARGS))
            times[name].append(time.perf_counter() - t)
            outs[name] = a
    steps = n_speeds * args["n_steps"]
    diff = float(np.max(np.abs(outs["numpy"]["out_u"] - outs["numba"]["out_u"])))  # units of c already
    # a floor for any numpy version: per step at least the batched matrix product and, per Newton iteration, one
    # vectorised Capone force + Jacobian for all speeds (the measured mean number of iterations)
    width = 3 * args["P"].shape[1] if args["coef"][5] != 0 else 2 * args["P"].shape[1]
    Pt = np.ascontiguousarray(np.swapaxes(args["P"][:, :, :width], 1, 2))
    st = args["state0"][:, None, :width].copy()
    z = np.full(n_speeds, 0.3)
    reps = 200
    t = time.perf_counter()
    for _ in range(reps):
        np.matmul(st, Pt)
    t_lin = (time.perf_counter() - t) / reps
    t = time.perf_counter()
    for _ in range(reps):
        capone_jacobian(z, -z, 0.01 * z, 0.01 * z)
    t_cap = (time.perf_counter() - t) / reps
    its = float(outs["numba"]["newton_total"].sum() / steps)
    return {
        "n_speeds": n_speeds, "revolutions": revolutions, "steps_per_rev": 128,
        "max_diff_c": float(f"{diff:.2e}"),
        "newton_iterations_equal": bool(np.array_equal(outs["numpy"]["newton_total"],
                                                       outs["numba"]["newton_total"])),
        "numba_speed_steps_per_s": float(f"{steps / min(times['numba']):.3e}"),
        "numpy_speed_steps_per_s": float(f"{steps / min(times['numpy']):.3e}"),
        "numba_over_numpy": round(min(times["numpy"]) / min(times["numba"]), 1),
        "numpy_per_step_us": round(min(times["numpy"]) / args["n_steps"] * 1e6, 1),
        "numpy_matmul_per_step_us": round(t_lin * 1e6, 1),
        "numpy_capone_call_us": round(t_cap * 1e6, 1),
        "newton_iterations_per_step": round(its, 2),
        "numpy_floor_speed_steps_per_s": float(f"{n_speeds / (t_lin + its * t_cap):.3e}"),
    }


# ------------------------------------------------------------------------------------------------------------------


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="a small version for CI (targets not assessed)")
    ap.add_argument("--compare-numpy", action="store_true", help="also time a numpy batched step")
    ap.add_argument("--repeat", type=int, default=None, help="sweep runs (best and spread reported)")
    ap.add_argument("--baseline-revolutions", type=int, default=None,
                    help="revolutions integrated per baseline speed (scaled linearly to the cascade's)")
    ap.add_argument("--baseline-repeat", type=int, default=None, help="runs per baseline speed (best kept)")
    ap.add_argument("--compile-probe", action="store_true", help=argparse.SUPPRESS)
    opt = ap.parse_args()
    if opt.compile_probe:
        compile_probe()
        return
    cfg = QUICK if opt.quick else FULL
    repeats = opt.repeat or (2 if opt.quick else 3)
    load_start = machine_load()
    comp = compile_times()
    sw = time_sweep(cfg, repeats)
    total = cfg["discard"] + cfg["revolutions"]
    if opt.quick:
        base_speeds, base_revs = [7800.0], opt.baseline_revolutions or 8
    else:
        # the midpoints of three equal thirds of the range: their mean estimates the mean over all speeds
        base_speeds, base_revs = [3000.0, 7800.0, 12600.0], opt.baseline_revolutions or total
    base_rep = opt.baseline_repeat or (1 if opt.quick else 2)
    base = time_baseline(cfg, base_speeds, base_revs, BASELINE, base_rep)
    tight = None if opt.quick else time_baseline(cfg, base_speeds, base_revs, BASELINE_TIGHT)
    accuracy = None if opt.quick else baseline_accuracy([3000.0, 7800.0, 12600.0])
    numpy_cmp = None
    if opt.compare_numpy:  # the whole speed list in one batch: numpy's best case (the widest vectors)
        numpy_cmp = compare_numpy(len(cfg["speeds"]), 2 if opt.quick else 3)
    wall = min(sw["walls"])
    result = {
        "benchmark": "cascade-quick" if opt.quick else "cascade",
        "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
        "n_speeds": len(cfg["speeds"]),
        "revolutions": f"{cfg['discard']} discarded + {cfg['revolutions']} recorded at {cfg['steps_per_rev']}/rev",
        "wall_s": round(wall, 3),
        "wall_s_runs": [round(w, 3) for w in sw["walls"]],
        "wall_s_spread": round(max(sw["walls"]) - wall, 3),
        "speed_steps_per_s": float(f"{sw['speed_steps'] / wall:.4g}"),
        "cpu_s": round(min(sw["cpus"]), 3),
        "cpu_s_runs": [round(c, 3) for c in sw["cpus"]],
        "peak_rss_mb": round(sw["peak_rss_mb"], 1),
        "peak_rss_method": "getrusage(RUSAGE_SELF).ru_maxrss after the sweep runs: the process's resident high-water "
                           "mark (interpreter, numpy, numba/LLVM, the probe sweep and the cascade)",
        "rss_before_sweep_mb": round(sw["rss_before_mb"], 1),
        "result_q_mb": round(sw["result_mb"], 1),
        "n_failed_speeds": sw["n_failed"],
        "threads": numba.get_num_threads(),
        "numba_threading_layer": numba.threading_layer(),
        "baseline_method": "rotorlib.reference.integrate_ivp (scipy solve_ivp, same equations and start), one "
                           "speed at a time",
        "baseline_settings": BASELINE | {"speeds_rpm": base_speeds, "revolutions_run": base_revs,
                                         "runs_per_speed_best_kept": base_rep,
                                         "scaled": f"x {total}/{base_revs} revolutions, x {len(cfg['speeds'])} "
                                                   f"speeds / {len(base_speeds)}"},
        "baseline_s_per_speed": round(base["s_per_speed"], 3),
        "baseline_per_speed_s": base["per_speed_s"],
        "baseline_scaled_s": round(base["scaled_s"], 1),
        "speedup": round(base["scaled_s"] / wall, 1),
        "speedup_median_wall": round(base["scaled_s"] / float(np.median(sw["walls"])), 1),
        # CPU seconds against CPU seconds (the sweep's on both threads): the work ratio, which others' load moves
        # much less than wall times; the wall speedup on an idle machine is about this times the cores used
        "baseline_cpu_scaled_s": round(base["cpu_scaled_s"], 1),
        "speedup_cpu": round(base["cpu_scaled_s"] / min(sw["cpus"]), 1),
        **comp,
        "machine_load_start": load_start,
        "machine_load_end": machine_load(),
    }
    if tight is not None:
        result["baseline_rtol1e-6_s_per_speed"] = round(tight["s_per_speed"], 3)
        result["speedup_vs_rtol1e-6"] = round(tight["scaled_s"] / wall, 1)
    if accuracy is not None:
        result["accuracy_vs_dop853_1e-11_c"] = accuracy
    if numpy_cmp is not None:
        result["numpy_vs_numba"] = numpy_cmp
    print(json.dumps(result))
    if opt.quick:
        print(f"QUICK: ran ({wall:.2f} s, {sw['peak_rss_mb']:.0f} MB, {result['speedup']:.0f}x on "
              f"{len(cfg['speeds'])} speeds); the targets apply to the full cascade only")
        return
    checks = [("wall", wall <= TARGET_WALL_S, f"{wall:.2f} s <= {TARGET_WALL_S:g} s"),
              ("memory", sw["peak_rss_mb"] <= TARGET_RSS_MB, f"{sw['peak_rss_mb']:.0f} MB <= {TARGET_RSS_MB:g} MB"),
              ("speedup", result["speedup"] >= TARGET_SPEEDUP,
               f"{result['speedup']:.0f}x >= {TARGET_SPEEDUP:g}x")]
    ok = all(c[1] for c in checks) and sw["n_failed"] == 0
    print(("PASS" if ok else "FAIL") + ": " + "; ".join(f"{n} {'ok' if p else 'MISSED'} ({t})" for n, p, t in checks)
          + f"; load {load_start['loadavg_1_5_15'][0]} at start")


if __name__ == "__main__":
    main()
