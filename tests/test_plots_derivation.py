"""Notebook 01's figures (rotorlib.plots.derivation): each draws what its results hold, with the labels it says."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import numpy as np
import pytest

from rotorlib import build_model, load_rotor
from rotorlib.convergence import StepStudy
from rotorlib.errors import InputError
from rotorlib.film_checks import ocvirk_comparison
from rotorlib.plots.derivation import (
    plot_capone_vs_ocvirk,
    plot_matrix_structure,
    plot_newmark_convergence,
    plot_newmark_vs_dop853,
    plot_step_study,
)
from rotorlib.verification import Dop853Comparison, LinearResponseCheck


def test_matrix_structure_draws_the_signs():
    m = build_model(load_rotor("data/rig.toml"), "lmm", "oil")
    fig = plot_matrix_structure(m)
    images = [ax.get_images()[0].get_array() for ax in fig.axes]
    for img, A in zip(images, (m.M, m.K, m.J), strict=True):
        assert np.array_equal(np.asarray(img), np.sign(A))
    assert [t.get_text() for t in fig.axes[1].get_yticklabels()] == ["x1", "x3", "x5", "y1", "y3", "y5"]
    with pytest.raises(InputError):
        plot_matrix_structure(m.rotor)


def test_capone_vs_ocvirk_with_and_without_the_print():
    c = ocvirk_comparison(np.linspace(0.1, 0.9, 9))
    fig = plot_capone_vs_ocvirk(c)
    assert len(fig.axes) == 2
    lines = fig.axes[0].get_lines()
    assert np.allclose(lines[0].get_ydata(), c.radial_ocvirk) and np.allclose(lines[2].get_ydata(), c.radial[::3])
    printed = np.stack([-c.radial_ocvirk, -c.tangential_ocvirk], axis=1)
    fig = plot_capone_vs_ocvirk(c, printed)
    assert len(fig.axes) == 3 and fig.axes[2].get_title().startswith("(c) Printed Eq. (12)")
    assert np.allclose(fig.axes[2].get_lines()[1].get_ydata(), -1.0)
    with pytest.raises(InputError):
        plot_capone_vs_ocvirk(c, printed[:3])


def test_newmark_convergence_panels():
    lin = LinearResponseCheck(np.array([1000.0, 2000.0]), (32, 64), ("x4",),
                              {32: np.array([4e-3, 8e-3]), 64: np.array([1e-3, 2e-3])})
    halving = {0.0: np.array([1e-3, 2.5e-4]), 0.3: np.array([1e-2, 5e-3])}
    fig = plot_newmark_convergence(lin, halving, (64, 128), np.full(10, 1e-14), halving_title=", rig")
    a, b, _ = fig.axes
    assert [ln.get_label() for ln in a.get_lines()][:3] == ["1000 rev/min", "2000 rev/min", "slope −2"]
    assert [ln.get_label() for ln in b.get_lines()][:2] == ["γ = 0.0", "γ = 0.3"]
    assert b.get_title() == "(b) Step halving, rig"
    assert [t.get_text() for t in a.get_xticklabels()] == ["32", "64"]
    with pytest.raises(InputError):
        plot_newmark_convergence({}, halving, (64, 128), np.zeros(3))


def test_newmark_vs_dop853():
    d = Dop853Comparison((3000.0, 6000.0), (128, 256), 3,
                         {(s, n): np.full(3, 1e-3 * (128 / n) ** 2) for s in (3000.0, 6000.0) for n in (128, 256)},
                         {(s, n): 2.0 for s in (3000.0, 6000.0) for n in (128, 256)})
    fig = plot_newmark_vs_dop853(d, np.array([0.6, 0.7, 0.8, 0.9]), 3000.0, title_case=", LC1")
    ax1, ax2, twin = fig.axes[0], fig.axes[1], fig.axes[2]
    assert ax1.get_title() == "(a) Difference to DOP853, LC1"
    assert len([ln for ln in ax1.get_lines() if ln.get_label().endswith("steps")]) == 4
    assert np.allclose(twin.get_lines()[0].get_ydata(), [0.6, 0.7, 0.8])  # one per revolution compared
    assert np.allclose(ax2.get_lines()[0].get_ydata(), [1e-3, 2.5e-4])
    with pytest.raises(InputError):
        plot_newmark_vs_dop853({})


def test_step_study_one_panel_per_loading():
    st = StepStudy(np.array([2000.0, 4000.0]), (64, 128), 256, 100, 200, ("x5", "y5"),
                   {64: np.ones((2, 2)) * 1.01, 128: np.ones((2, 2)) * 1.0025, 256: np.ones((2, 2))},
                   {64: [None, None], 128: [None, None], 256: [None, None]},
                   {n: np.full(2, 2.0) for n in (64, 128, 256)}, {64: {}, 128: {}, 256: {}})
    fig = plot_step_study({1: st, 2: st})
    assert [ax.get_title() for ax in fig.axes] == ["Peak-to-peak error against 256 steps, LC1",
                                                    "Peak-to-peak error against 256 steps, LC2"]
    assert np.allclose(fig.axes[0].get_lines()[0].get_ydata(), [0.01, 0.0025])
    assert len(plot_step_study({1: st}).axes) == 1
    with pytest.raises(InputError):
        plot_step_study({})
