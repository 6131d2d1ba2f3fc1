"""Figures of the model's derivation and checks (notebook 01, the paper's Sect. 2 and Appendix A).

Each function draws one figure from results computed elsewhere and returns it; none computes:

* :func:`plot_matrix_structure`: where M, K and J have entries, and their signs;
* :func:`plot_capone_vs_ocvirk`: the oil-film force at rest against Ocvirk's closed form, and the printed Eq. (12)'s
  reversed tangential force (:class:`~rotorlib.film_checks.OcvirkComparison`);
* :func:`plot_newmark_convergence`: the linear rotor against the frequency domain, step halving on the rig, the
  undamped energy (:class:`~rotorlib.verification.LinearResponseCheck`);
* :func:`plot_newmark_vs_dop853`: the rig against DOP853, revolution by revolution and against the step
  (:class:`~rotorlib.verification.Dop853Comparison`);
* :func:`plot_step_study`: the peak-to-peak error against the step count (:class:`~rotorlib.convergence.StepStudy`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.ticker import NullLocator

from ..convergence import StepStudy
from ..errors import InputError
from ..film_checks import OcvirkComparison
from ..model import LinearModel
from ..verification import Dop853Comparison, LinearResponseCheck
from .house import subplots

__all__ = [
    "plot_capone_vs_ocvirk",
    "plot_matrix_structure",
    "plot_newmark_convergence",
    "plot_newmark_vs_dop853",
    "plot_step_study",
]

_TARGET = {"color": "grey", "lw": 0.8}  # a target or tolerance line


def _step_axis(ax: Axes, steps: Sequence[int]) -> None:
    """Label a logarithmic steps-per-revolution axis with the step counts themselves."""
    ax.set_xticks(list(steps), [str(n) for n in steps])
    ax.xaxis.set_minor_locator(NullLocator())


def plot_matrix_structure(model: LinearModel) -> Figure:
    """Sign of every entry of M, K and J (red positive, blue negative), the plane blocks split by a line.

    Ticks at the translations of the first, middle and last description nodes in each plane.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from rotorlib import build_model, load_rotor
    >>> fig = plot_matrix_structure(build_model(load_rotor("data/rig.toml"), "lmm", "oil"))
    >>> [ax.get_title() for ax in fig.axes]
    ['M: sign of each entry', 'K: sign of each entry', 'J (G = Ω J): sign of each entry']
    >>> [t.get_text() for t in fig.axes[0].get_xticklabels()]
    ['x1', 'x3', 'x5', 'y1', 'y3', 'y5']
    >>> plt.close(fig)
    """
    if not isinstance(model, LinearModel):
        raise InputError(f"plot_matrix_structure: model is a {type(model).__name__}: allowed: a LinearModel")
    nodes = [n for n in model.nodes if n is not None]
    picks = sorted({nodes[0], nodes[len(nodes) // 2], nodes[-1]})
    labels = [f"{d}{n}" for d in "xy" for n in picks]
    ticks = [model.dof(s) for s in labels]
    fig, axes = subplots(1, 3, figsize=(11, 3.8))
    for ax, (name, A) in zip(axes, (("M", model.M), ("K", model.K), ("J (G = Ω J)", model.J)), strict=True):
        ax.imshow(np.sign(A), cmap="bwr", vmin=-1, vmax=1)
        ax.set_title(f"{name}: sign of each entry")
        ax.set_xticks(ticks, labels)
        ax.set_yticks(ticks, labels)
        ax.axhline(model.n_dof / 2 - 0.5, color="k", lw=0.5)
        ax.axvline(model.n_dof / 2 - 0.5, color="k", lw=0.5)
        ax.grid(False)
    return fig


def plot_capone_vs_ocvirk(comparison: OcvirkComparison, printed: np.ndarray | None = None,
                          tolerance: float = 1e-10) -> Figure:
    """(a) The force at rest on the +x axis, radial and tangential, against Ocvirk's; (b) the worst relative
    difference over the angles against eccentricity, with the test's ``tolerance``; (c) with ``printed`` (the
    negated printed force at ``(e, 0)``, ``(n, 2)``), its radial and tangential parts over Ocvirk's.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from rotorlib.film_checks import ocvirk_comparison
    >>> fig = plot_capone_vs_ocvirk(ocvirk_comparison(np.linspace(0.1, 0.9, 5)))
    >>> len(fig.axes), fig.axes[0].get_title()
    (2, '(a) Journal at rest on the +x axis')
    >>> plt.close(fig)
    """
    c = comparison
    if not isinstance(c, OcvirkComparison):
        raise InputError(f"plot_capone_vs_ocvirk: comparison is a {type(c).__name__}: allowed: an OcvirkComparison "
                         "(ocvirk_comparison)")
    e = c.eccentricity
    if printed is not None:
        printed = np.asarray(printed, dtype=float)
        if printed.shape != (e.size, 2):
            raise InputError(f"plot_capone_vs_ocvirk: printed of shape {printed.shape}: allowed: ({e.size}, 2), the "
                             "force at each eccentricity")
    fig, axes = subplots(1, 2 if printed is None else 3, figsize=(8.8 if printed is None else 13, 3.8))
    ax1, ax2 = axes[:2]
    ax1.semilogy(e, c.radial_ocvirk, "k-", lw=1, label="Ocvirk, radial (inwards)")
    ax1.semilogy(e, c.tangential_ocvirk, "k--", lw=1, label="Ocvirk, tangential")
    ax1.semilogy(e[::3], c.radial[::3], "o", mfc="none", label="rotorlib, radial")
    ax1.semilogy(e[::3], c.tangential[::3], "s", mfc="none", label="rotorlib, tangential")
    ax1.set(xlabel="eccentricity e/c", ylabel="force / σ", title="(a) Journal at rest on the +x axis")
    ax1.legend()
    ax2.semilogy(e, np.maximum(c.relative_difference, 1e-17), "o-", ms=3)
    ax2.axhline(tolerance, **_TARGET, label="test tolerance")
    ax2.set(xlabel="eccentricity e/c", ylabel="max |f − f_Ocvirk| / |f_Ocvirk|",
            title=f"(b) rotorlib against Ocvirk, worst of {c.angles.size} angles", ylim=(1e-17, 1e-8))
    ax2.legend()
    if printed is not None:
        ax3 = axes[2]
        ax3.plot(e, -printed[:, 0] / c.radial_ocvirk, "C0-", label="minus printed, radial / Ocvirk")
        ax3.plot(e, printed[:, 1] / c.tangential_ocvirk, "C1-", label="minus printed, tangential / Ocvirk")
        ax3.plot(e, c.radial / c.radial_ocvirk, "k:", label="rotorlib / Ocvirk")
        ax3.plot(e, c.tangential / c.tangential_ocvirk, "k:")
        ax3.set(xlabel="eccentricity e/c", ylabel="ratio", ylim=(-1.5, 1.5),
                title="(c) Printed Eq. (12) at Y = 0: tangential reversed")
        ax3.legend()
    return fig


def plot_newmark_convergence(linear: LinearResponseCheck, halving: Mapping[float, np.ndarray],
                             halving_steps: Sequence[int], drift: np.ndarray, *, halving_title: str = "",
                             drift_title: str = "", target: float = 5e-3, drift_target: float = 1e-10) -> Figure:
    """(a) The linear rotor's 1x amplitude error against the step, per speed, with slope -2 and ``target``;
    (b) step-halving errors per ``gamma`` (``halving``: gamma -> errors at ``halving_steps``) with slopes -2 and -1;
    (c) the undamped energy's drift ``|E / E0 - 1|`` per step, with ``drift_target``.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> lin = LinearResponseCheck(np.array([1000.0]), (32, 64), ("x4",), {32: np.array([4e-3]), 64: np.array([1e-3])})
    >>> fig = plot_newmark_convergence(lin, {0.0: np.array([1e-3, 2.5e-4])}, (64, 128), np.full(10, 1e-14))
    >>> [ax.get_xlabel() for ax in fig.axes]
    ['steps per revolution', 'steps per revolution', 'step']
    >>> plt.close(fig)
    """
    if not isinstance(linear, LinearResponseCheck):
        raise InputError(f"plot_newmark_convergence: linear is a {type(linear).__name__}: allowed: a "
                         "LinearResponseCheck (linear_response_errors)")
    hs = np.asarray(halving_steps, dtype=float)
    fig, (ax1, ax2, ax3) = subplots(1, 3, figsize=(13, 3.9))
    steps = np.array(linear.steps, dtype=float)
    for i, spd in enumerate(linear.speeds_rpm):
        ax1.loglog(steps, [linear.errors[n][i] for n in linear.steps], "o-", label=f"{spd:.0f} rev/min")
    first = linear.errors[linear.steps[0]].max()
    ax1.loglog(steps, first * (steps / steps[0]) ** -2, "k:", label="slope −2")
    ax1.axhline(target, **_TARGET, label=f"target {target:g}")
    ax1.set(xlabel="steps per revolution", ylabel="relative error of the 1x amplitude",
            title="(a) Linear rotor against the frequency domain")
    _step_axis(ax1, linear.steps)
    ax1.legend(fontsize=7)
    for g, v in halving.items():
        ax2.loglog(hs, v, "o-", label=f"γ = {g}")
    vals = list(halving.values())
    ax2.loglog(hs, vals[0][0] * (hs / hs[0]) ** -2, "k:", label="slope −2")
    if len(vals) > 1:
        ax2.loglog(hs, vals[-1][0] * (hs / hs[0]) ** -1, "k--", lw=0.8, label="slope −1")
    ax2.set(xlabel="steps per revolution", ylabel="max |q − q_ref| / c", title=f"(b) Step halving{halving_title}")
    _step_axis(ax2, [int(n) for n in hs])
    ax2.legend()
    d = np.asarray(drift, dtype=float)
    ax3.semilogy(np.arange(1, d.size), np.maximum(d[1:], 1e-17), lw=0.6)
    ax3.axhline(drift_target, **_TARGET, label=f"target {drift_target:g}")
    ax3.set(xlabel="step", ylabel="|E / E0 − 1|", title=f"(c) Undamped energy{drift_title}")
    ax3.legend()
    return fig


def plot_newmark_vs_dop853(comparison: Dop853Comparison, period_two: np.ndarray | None = None,
                           period_two_speed: float | None = None, target: float = 1e-3,
                           title_case: str = "") -> Figure:
    """(a) The largest difference to DOP853 in each revolution, per speed (line style) and step count (colour), with
    ``period_two`` (the period-2 amplitude at ``period_two_speed``, per revolution) on a second axis; (b) the
    largest over all revolutions against the step, with slope -2 and ``target``.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> d = Dop853Comparison((3000.0,), (128, 256), 2, {(3000.0, 128): np.array([1e-3, 2e-3]),
    ...                      (3000.0, 256): np.array([2.5e-4, 5e-4])}, {(3000.0, 128): 2.0, (3000.0, 256): 2.0})
    >>> fig = plot_newmark_vs_dop853(d)
    >>> fig.axes[1].get_title()
    '(b) Against the step'
    >>> plt.close(fig)
    """
    d = comparison
    if not isinstance(d, Dop853Comparison):
        raise InputError(f"plot_newmark_vs_dop853: comparison is a {type(d).__name__}: allowed: a Dop853Comparison "
                         "(dop853_comparison)")
    revs = np.arange(1, d.revolutions + 1)
    fig, (ax1, ax2) = subplots(1, 2, figsize=(11, 3.9))
    for spd, ls in zip(d.speeds_rpm, ("-", "--", "-.", ":"), strict=False):
        for k, n in enumerate(d.steps):
            ax1.semilogy(revs, d.per_revolution[spd, n], ls, marker="o", ms=3, color=f"C{k}",
                         label=f"{spd:.0f} rev/min, {n} steps")
    ax1.axhline(target, **_TARGET, label=f"issue #3 target {target:g}")
    if period_two is not None:
        ax1b = ax1.twinx()
        ax1b.plot(revs, np.asarray(period_two)[: d.revolutions], "k:", lw=1.2)
        ax1b.set_ylabel(f"half-speed amplitude at {period_two_speed:,.0f} rev/min / c (dotted)")
        ax1b.grid(False)
    ax1.set(xlabel="revolution", ylabel="max |q − q_DOP853| / c in the revolution",
            title=f"(a) Difference to DOP853{title_case}")
    ax1.legend(fontsize=7, loc="lower right")
    steps = np.array(d.steps, dtype=float)
    for spd, mk in zip(d.speeds_rpm, ("o", "s", "^", "v"), strict=False):
        ax2.loglog(steps, [d.worst(spd, n) for n in d.steps], marker=mk, label=f"{spd:.0f} rev/min")
    ax2.loglog(steps, d.worst(d.speeds_rpm[0], d.steps[0]) * (steps / steps[0]) ** -2.0, "k:", label="slope −2")
    ax2.axhline(target, **_TARGET, label="issue #3 target")
    ax2.set(xlabel="steps per revolution", ylabel=f"max over {d.revolutions} revolutions / c",
            title="(b) Against the step")
    _step_axis(ax2, d.steps)
    ax2.legend()
    return fig


def plot_step_study(studies: Mapping[int, StepStudy], chosen: int | None = 128, target: float = 0.01) -> Figure:
    """One panel per loading condition (``studies``: loading -> study): the relative peak-to-peak error (larger of x
    and y) against the step count at each speed, with slope -2, ``target`` and the ``chosen`` count.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> st = StepStudy(np.array([2000.0]), (64,), 128, 100, 200, ("x5", "y5"),
    ...                {64: np.array([[1.0, 2.0]]), 128: np.array([[1.0, 2.02]])}, {64: [None], 128: [None]},
    ...                {64: np.array([3.0]), 128: np.array([2.5])}, {64: {}, 128: {}})
    >>> fig = plot_step_study({1: st, 2: st})
    >>> [ax.get_title() for ax in fig.axes]
    ['Peak-to-peak error against 128 steps, LC1', 'Peak-to-peak error against 128 steps, LC2']
    >>> plt.close(fig)
    """
    if not studies or not all(isinstance(s, StepStudy) for s in studies.values()):
        raise InputError("plot_step_study: studies: allowed: a mapping loading -> StepStudy (step_study)")
    fig, axes = subplots(1, len(studies), figsize=(5.5 * len(studies), 3.9), sharey=True, squeeze=False)
    axes = axes[0]
    for ax, (lc, st) in zip(axes, studies.items(), strict=True):
        steps = np.array(st.steps, dtype=float)
        for i, spd in enumerate(st.speeds_rpm):
            ax.loglog(steps, [max(st.pp_error(n)[i], 1e-7) for n in st.steps], "o-", label=f"{spd:.0f} rev/min")
        ax.loglog(steps, 0.1 * (steps / 32.0) ** -2, "k:", label="slope −2")
        ax.axhline(target, **_TARGET, label=f"target {target:.0%}")
        if chosen is not None:
            ax.axvline(chosen, color="grey", lw=0.8, ls="--", label=f"chosen: {chosen} steps")
        ax.set(xlabel="steps per revolution", title=f"Peak-to-peak error against {st.reference_steps:,} steps, LC{lc}")
        _step_axis(ax, st.steps)
    axes[0].set_ylabel("relative peak-to-peak error (larger of x, y)")
    axes[-1].legend(fontsize=7)
    return fig
