"""Inferred geometry: the stored values still follow from their inference and meet their targets.

The paper's Figs. 1a and 5 (the geometry of the rig and of Case 2) are missing, so
rotorlib.paper.calibrate infers the section lengths (and Case 2's equivalent diameter) from what the paper
states. These tests rerun the inference and compare with the stored, rounded values, so an edited
TOML or a changed model cannot drift silently; and they check the stored geometry against the
paper's frequencies: the rig's 28.6 and 105 Hz (Sect. 2, journal replaced by the left bearing) and
Case 2's LMM column of Table 4.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from rotorlib import load_rotor, modal
from rotorlib.model import build_model, undamped_frequencies
from rotorlib.paper.calibrate import (
    CASE2_TABLE4_LMM_HZ,
    RIG_TARGET_HZ,
    calibrate_case2,
    calibrate_rig,
    shaft_diameter_from_point,
)

RIG = load_rotor("data/rig.toml")
CASE2 = load_rotor("data/case2_muszynska.toml")

# The TOML files store lengths to 1 um and Case 2's diameter to 0.1 um: the inference must land within
# that of them; a drift of the stored value or of the model beyond it fails. The rig's lengths were
# rounded from an earlier fit that stopped at its iteration limit: the converged fit is within 0.78 um
# of them (Case 2: 0.40 um, diameter 0.012 um). Round-off moves the fits far less than the margin
# left: the rig's by ~1 nm (test below), Case 2's by up to 0.15 um (four OpenBLAS kernels, by hand).
LENGTH_TOL = 1e-6
DIAMETER_TOL = 1e-7
# How far round-off may move the rig's fit: 10x the largest move measured (1.0 nm over targets changed
# by 1e-9 and OpenBLAS kernels Haswell, Sandybridge, Nehalem and Prescott), and 20x below what the
# fit's stopping rule alone bounds (a deviation within 1e-12 of its minimum, curvature 0.8 along the
# constraint: 1.1e-6 in log-length, 0.2 um on a 180 mm section).
RIG_FIT_SPREAD_TOL = 1e-8


def test_shaft_diameter_from_table1_point_2():
    """Point 2 is a plain piece of shaft: d = sqrt(8 Jp2 / m2) = 10.00 mm (Table 1's 4 digits)."""
    p2 = RIG.points[1]
    assert (p2.mass, p2.Jp) == (0.02343, 0.2929e-6)
    d = shaft_diameter_from_point(p2.mass, p2.Jp)
    assert d == pytest.approx(0.010, abs=5e-6)
    assert all(s.outer_diameter == pytest.approx(d, abs=5e-6) for s in RIG.sections)


def test_rig_lengths_reproduce_their_inference():
    """What the inference guarantees: fn1 and fn2 met, and lengths that round-off moves by nanometres.

    The least-change fit once stopped at SLSQP's iteration limit (its finite-difference gradients too
    noisy for its tolerance), wherever round-off had led it: 76.6868 mm on one CPU, 76.6858 mm on
    another. It now converges; its spread is measured here over targets changed by +-1e-9 (which
    moves the true answer by only ~0.2 nm; the rest is the solver's path) and printed.
    """
    res = calibrate_rig(RIG)
    np.testing.assert_allclose(res.frequencies_hz, RIG_TARGET_HZ, rtol=1e-8)  # the constraint is met
    runs = np.array(
        [res.lengths]
        + [calibrate_rig(RIG, (RIG_TARGET_HZ[0] * (1 + e), RIG_TARGET_HZ[1] * (1 - e))).lengths for e in (1e-9, -1e-9)]
    )
    spread = float(np.ptp(runs, axis=0).max())
    stored = np.array([s.length for s in RIG.sections])
    print(f"\nrig fit: lengths {', '.join(f'{x * 1e3:.6f}' for x in res.lengths)} mm; spread over targets "
          f"+-1e-9: {spread * 1e9:.2f} nm; largest difference from rig.toml "
          f"{np.abs(res.lengths - stored).max() * 1e6:.2f} um")
    assert spread < RIG_FIT_SPREAD_TOL
    np.testing.assert_allclose(res.lengths, stored, rtol=0, atol=LENGTH_TOL)


@pytest.mark.parametrize("start", ["stored", "perturbed"])
def test_case2_geometry_reproduces_its_inference(start):
    """From the stored values, and from lengths 10-20 % and a diameter 5 % off: same optimum."""
    rotor = CASE2
    if start == "perturbed":
        rotor = CASE2.replace(
            sections=tuple(
                dataclasses.replace(s, length=s.length * f, outer_diameter=s.outer_diameter * 1.05)
                for s, f in zip(CASE2.sections, (1.1, 0.9, 1.2), strict=True)
            )
        )
    res = calibrate_case2(rotor)
    np.testing.assert_allclose(
        res.lengths, [s.length for s in CASE2.sections], rtol=0, atol=LENGTH_TOL
    )
    assert res.diameter == pytest.approx(CASE2.sections[0].outer_diameter, abs=DIAMETER_TOL)
    assert np.all(np.abs(res.relative_errors) < 5e-3)


def test_rig_natural_frequencies_meet_the_paper():
    """fn1 = 28.6 Hz, fn2 = 105 Hz with the journal as its spring (the left bearing's values).

    Damped (Rayleigh plus bearing dampers, at rest) within 1 %, the issue's tolerance: the paper
    says "approximately". Undamped within 1e-5: that is what the lengths were fitted to, and
    rounding them to 1 um moves the frequencies by less than that.
    """
    r = modal(RIG, 0, model="lmm", journal="spring")
    f = r.frequencies_hz[[0, 2]]
    np.testing.assert_allclose(f, RIG_TARGET_HZ, rtol=1e-2)
    m = build_model(RIG.replace(damping=None), "lmm", "spring")
    h = m.n_dof // 2
    fu = undamped_frequencies(m.M[:h, :h], m.K[:h, :h])[:2] / (2 * np.pi)
    np.testing.assert_allclose(fu, RIG_TARGET_HZ, rtol=1e-5)
    print(
        f"\nrig LMM: damped {f[0]:.3f} / {f[1]:.3f} Hz, undamped {fu[0]:.3f} / {fu[1]:.3f} Hz "
        f"(paper {RIG_TARGET_HZ[0]} / {RIG_TARGET_HZ[1]})"
    )


def test_case2_natural_frequencies_meet_table4():
    """Table 4's LMM column, 100 MN/m bearings: the issue's tolerances.

    22.71 and 77.26 Hz at rest within 1 %; 19.64/25.62 and 70.35/81.42 (BW/FW) at 4,000 rev/min
    within 5 % (the fit has 4 unknowns for 6 data and meets all six within 0.5 %).
    """
    rest = modal(CASE2, 0, model="lmm").frequencies_hz
    spin = modal(CASE2, 4000, model="lmm")
    np.testing.assert_allclose(rest[[0, 2]], CASE2_TABLE4_LMM_HZ[:2], rtol=1e-2)
    np.testing.assert_allclose(spin.frequencies_hz[:4], CASE2_TABLE4_LMM_HZ[2:], rtol=5e-2)
    assert spin.whirl[:4] == ["BW", "FW", "BW", "FW"]
    print(
        f"\ncase 2 LMM: {rest[0]:.2f} / {rest[2]:.2f} Hz at rest, "
        + " / ".join(f"{x:.2f}" for x in spin.frequencies_hz[:4])
        + " at 4,000 rev/min"
    )
