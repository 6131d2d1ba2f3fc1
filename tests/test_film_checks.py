"""The oil-film references of rotorlib.film_checks: the quadrature and Ocvirk's closed form against each other, and
the comparisons built on them (notebook 01, Sect. 5)."""

from __future__ import annotations

import numpy as np
import pytest

from rotorlib.bearings.short import capone_force
from rotorlib.errors import InputError
from rotorlib.film_checks import (
    ocvirk_comparison,
    ocvirk_force,
    ocvirk_locus,
    pi_film_force,
    quadrature_difference,
    random_film_states,
)


@pytest.mark.parametrize("x, y", [(0.0, -0.5), (0.3, 0.4), (-0.85, 0.1), (0.05, 0.0)])
def test_quadrature_at_rest_is_ocvirk(x, y):
    # two independent derivations of the static short-bearing force; 400 Gauss points converge to rounding below
    # e = 0.9 (1e-12 relative)
    assert np.allclose(pi_film_force(x, y, 0.0, 0.0), ocvirk_force(x, y), rtol=1e-12, atol=0)


def test_quadrature_is_converged():
    # doubling the points changes nothing beyond rounding (1e-12 relative) at an eccentric, squeezing state
    a, b = pi_film_force(0.8, -0.3, 0.4, -1.5), pi_film_force(0.8, -0.3, 0.4, -1.5, points=800)
    assert np.linalg.norm(a - b) < 1e-12 * np.linalg.norm(b)


def test_ocvirk_force_closed_form():
    f = ocvirk_force(0.0, -0.5)  # below the centre: radial 4 e^2/(1-e^2)^2 up, tangential pi e/(1-e^2)^1.5 along +x
    assert np.allclose(f, [np.pi * 0.5 / 0.75**1.5, 4 * 0.25 / 0.75**2], rtol=1e-14)
    with pytest.raises(InputError):
        ocvirk_force(0.0, 0.0)
    with pytest.raises(InputError):
        ocvirk_force(1.0, 0.0)


def test_locus_points_carry_a_load_along_minus_y():
    # at each point of the locus the film's force points straight up (1e-12 of its size): it balances the weight
    x, y = ocvirk_locus(np.linspace(0.05, 0.95, 19))
    for xi, yi in zip(x, y, strict=True):
        fx, fy = ocvirk_force(xi, yi)
        assert abs(fx) < 1e-12 * abs(fy) and fy > 0
    assert np.all(y < 0) and np.all(x > 0)  # below the centre, displaced in the sense of rotation
    with pytest.raises(InputError):
        ocvirk_locus([0.0])


def test_random_states_are_reproducible_and_of_three_kinds():
    a, b = random_film_states(600), random_film_states(600)
    assert all(np.array_equal(u, v) for u, v in zip(a, b, strict=True))
    x, y, dx, dy = a
    w = np.hypot(x - 2 * dy, y + 2 * dx)
    assert np.all(np.hypot(x, y) < 0.9)
    assert np.sum(w < 1e-2) > 100  # a third near half-speed whirl
    assert not np.array_equal(random_film_states(600, seed=1)[0], x)
    with pytest.raises(InputError):
        random_film_states(10, e_max=1.0)


def test_quadrature_difference_of_the_implementation():
    # tests/test_capone.py's tolerance, 1e-8: Capone's closed form against the quadrature
    assert quadrature_difference(*random_film_states(300, seed=3)) < 1e-8


def test_ocvirk_comparison_holds_and_reports_the_parts():
    c = ocvirk_comparison(np.linspace(0.05, 0.9, 10))
    assert c.angles.size == 9 and c.angles[0] == 0.0
    assert c.worst < 1e-10  # tests/test_capone.py's tolerance
    assert np.allclose(c.radial, c.radial_ocvirk, rtol=1e-10) and np.allclose(c.tangential, c.tangential_ocvirk,
                                                                              rtol=1e-10)
    only = ocvirk_comparison([0.5], angles=[1.0])
    assert only.angles.tolist() == [0.0, 1.0]  # psi = 0 added: the parts are taken there
    with pytest.raises(InputError):
        ocvirk_comparison([0.5, 1.2])


def test_ocvirk_comparison_would_see_a_wrong_force(monkeypatch):
    # the check can fail: a force 1 % off is reported as such
    import rotorlib.film_checks as fc

    monkeypatch.setattr(fc, "capone_force", lambda *s: tuple(1.01 * v for v in capone_force(*s)))
    assert 0.009 < fc.ocvirk_comparison([0.3, 0.6]).worst < 0.011
