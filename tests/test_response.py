"""Frequency-domain unbalance response against the Jeffcott rotor's closed form."""

from __future__ import annotations

import numpy as np
import pytest

import rotorlib as rl
from rotorlib.errors import InputError
from rotorlib.response import unbalance_response


def jeffcott(k_bearing: float = 1e12):
    # a point mass at the middle of a massless, simply supported shaft (2 sections), rigid bearings: the disc's
    # translation is a 1-DOF oscillator of stiffness 48 EI / L^3 (no tilt by symmetry, no gyroscopic effect)
    sec = {"length": 0.4, "outer_diameter": 0.02, "E": 2e11, "G": 8e10, "density": 0.0}
    return rl.rotor_from_dict({
        "rotor": {"name": "Jeffcott", "gravity": 0.0},
        "sections": [sec, sec],
        "points": [{"node": 1, "mass": 1e-3, "Jd": 1e-9}, {"node": 2, "mass": 2.0, "Jd": 1e-3},
                   {"node": 3, "mass": 1e-3, "Jd": 1e-9}],
        "bearings": [{"node": 1, "kxx": k_bearing, "kyy": k_bearing, "cxx": 0.0, "cyy": 0.0},
                     {"node": 3, "kxx": k_bearing, "kyy": k_bearing}],
        "unbalance": [{"node": 2, "me": 1e-4, "phase_deg": 30.0}],
    })


def test_jeffcott_closed_form():
    rotor = jeffcott()
    EI = 2e11 * np.pi * 0.02**4 / 64
    k = 48 * EI / 0.8**3
    speeds = np.linspace(100, 6000, 40)
    r = unbalance_response(rotor, speeds, ["x2", "y2"])
    W = speeds * np.pi / 30
    # x = Re(Q e^{iWt}) with Q = me W^2 e^{i phi} / (k - m W^2) (undamped; the end masses add < 1e-3 relative)
    Q = 1e-4 * W**2 * np.exp(1j * np.pi / 6) / (k - 2.0 * W**2)
    assert np.allclose(r.Q[:, 0], Q, rtol=2e-3)
    # y lags x by 90 degrees: the force turns from x to y
    assert np.allclose(r.Q[:, 1], -1j * Q, rtol=2e-3)


def test_peak_at_the_critical_speed():
    rotor = jeffcott()
    EI = 2e11 * np.pi * 0.02**4 / 64
    crit = np.sqrt(48 * EI / 0.8**3 / 2.0) * 30 / np.pi
    r = unbalance_response(rotor.replace(damping=None), np.linspace(0.5 * crit, 1.5 * crit, 201), ["x2"])
    # parabolic refinement on a 0.5 % grid: 0.1 %
    assert r.peak_speeds("x2")[0] == pytest.approx(crit, rel=1e-3)


def test_bad_inputs():
    rotor = jeffcott()
    with pytest.raises(InputError, match="speeds >= 0"):
        unbalance_response(rotor, [-1.0], ["x2"])
    with pytest.raises(InputError, match="node 9 does not exist"):
        unbalance_response(rotor, [100.0], ["x9"])
    with pytest.raises(InputError, match="allowed: x2"):
        unbalance_response(rotor, [100.0], ["x2"]).amplitude("y2")


def test_linearised_films_equal_linear_bearings_with_their_coefficients():
    """On the Jeffcott rotor (two films, no stand-in) the response with the films linearised at a speed equals the
    response of the same rotor on two linear bearings carrying those films' eight coefficients there
    (rotorlib.film_coefficients.bearing_coefficients): 1e-9 relative to the largest amplitude (the same matrices, one
    built by the description, one by the linearisation)."""
    import dataclasses

    from rotorlib.description import LinearBearing
    from rotorlib.film_coefficients import bearing_coefficients

    jeff = rl.load_rotor("data/jeffcott_two_journals.toml")
    for s in (2000.0, 3500.0):
        r = unbalance_response(jeff, [s], ["x1", "y1", "x2", "y2"])
        lin = []
        for j in jeff.journals:
            bc = bearing_coefficients(jeff, [s], which=j.label)
            K, C = bc.K[0], bc.C[0]
            lin.append(LinearBearing(node=j.node, kxx=K[0, 0], kxy=K[0, 1], kyx=K[1, 0], kyy=K[1, 1],
                                     cxx=C[0, 0], cxy=C[0, 1], cyx=C[1, 0], cyy=C[1, 1]))
        linear = dataclasses.replace(jeff, journals=(), bearings=tuple(lin))
        ref = unbalance_response(linear, [s], ["x1", "y1", "x2", "y2"])
        np.testing.assert_allclose(r.Q, ref.Q, rtol=0, atol=1e-9 * np.abs(ref.Q).max())
    with pytest.raises(InputError, match="speeds > 0"):
        unbalance_response(jeff, [0.0, 1000.0], ["x2"])
