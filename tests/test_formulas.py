"""The paper's printed formulas (rotorlib.paper.formulas): each transcription against the physics it garbles or
gets right, so that notebook 01's demonstrations rest on checked code."""

from __future__ import annotations

import numpy as np
import pytest

from rotorlib import build_model, modal, rayleigh_coefficients
from rotorlib.bearings.short import capone_force
from rotorlib.errors import InputError
from rotorlib.film_checks import random_film_states
from rotorlib.paper.formulas import (
    PRINTED_A5,
    PRINTED_A6,
    PRINTED_EQ5,
    bored_disc_from_inertia,
    diagonal_defects,
    printed_capone,
    printed_rayleigh_coefficients,
    rayleigh_coefficients_rpm,
    rayleigh_ratios,
    solid_cylinder_from_inertia,
    stiffness_from_coefficients,
    with_printed_gyroscopic_sign,
)


def _well_formed() -> list[str]:
    rows = []
    for i in range(1, 11):
        tok = ["0"] * 10
        tok[i - 1] = "kb" if i == 3 else (f"k{i}{i}" if i < 10 else "k10,10")
        rows.append(" ".join(tok))
    return rows


def test_diagonal_defects_of_a_well_formed_matrix_is_empty():
    assert diagonal_defects(_well_formed()) == []


def test_diagonal_defects_name_each_kind():
    rows = _well_formed()
    rows[4] = rows[4].replace("k55", "k56")  # diagonal missing
    rows[6] = "0 0 0 0 0 0 0 k77 0 0"  # diagonal one column right
    rows[8] += " 0"  # a row of 11
    assert diagonal_defects(rows[:9] + rows[9:]) == ["row 5 has no k55", "row 7: k77 in column 8",
                                                     "row 9 has 11 entries"]


def test_the_printed_matrices_defects():
    assert diagonal_defects(PRINTED_A5) == ["row 1 has 11 entries", "row 6 has 9 entries", "row 6 has no k66",
                                            "row 8 has 11 entries", "row 8: k88 in column 9"]
    assert diagonal_defects(PRINTED_A6) == ["9 rows", "row 8 has no k88", "row 9 has no k99"]
    with pytest.raises(InputError):
        diagonal_defects("k11 k12")


def test_coefficient_formulas_are_the_element_assembly(rig):
    # a second method: rotorlib assembles K from the 4x4 Euler-Bernoulli element; the paper's k_ij are written out.
    # Tolerance: both sum the same terms in other orders, ~10 ulp of the largest entry
    m = build_model(rig, "lmm", "oil")
    secs = [s for s in rig.sections if s.lmm]
    K = stiffness_from_coefficients([s.length for s in secs], secs[0].E * secs[0].I, rig.bearings[0].kxx)
    assert np.abs(K - m.K[:10, :10]).max() <= 1e-14 * np.abs(m.K).max()


def test_coefficient_formulas_without_bearing_have_the_rigid_motions_only():
    # a free beam's stiffness has exactly two zero eigenvalues (translation, rotation); relative tolerance 1e-12 of
    # the largest eigenvalue is far above rounding and far below the smallest elastic one
    K = stiffness_from_coefficients([0.3, 0.1, 0.25, 0.2], 15.0)
    ev = np.linalg.eigvalsh(K)
    assert np.sum(np.abs(ev) < 1e-12 * ev.max()) == 2
    with pytest.raises(InputError):
        stiffness_from_coefficients([0.1, 0.2, 0.3], 15.0)
    with pytest.raises(InputError):
        stiffness_from_coefficients([0.1, 0.2, 0.3, -0.1], 15.0)


def test_printed_eq5_is_one_entry_too_long():
    assert len(PRINTED_EQ5) == 21 and PRINTED_EQ5.index("F_bx5") == 8 and PRINTED_EQ5.index("F_by5") == 19


def test_printed_gyroscopic_sign_turns_the_forward_branch_down(rig):
    # physics: a spinning disc stiffens forward whirl; with the printed sign the forward branch falls instead
    m = build_model(rig, "lmm", "spring")
    p = with_printed_gyroscopic_sign(m)
    assert np.array_equal(p.J, -m.J) and np.array_equal(p.K, m.K)
    for model, rises in ((m, True), (p, False)):
        r0, r8 = modal(model, 0), modal(model, 8000)
        k = next(i for i in range(4) if r8.whirl[i] == "FW")
        assert bool(r8.frequencies_hz[k] > r0.frequencies_hz[k]) is rises
    with pytest.raises(InputError):
        with_printed_gyroscopic_sign(rig)


def test_rayleigh_printed_and_swapped():
    n1, n2, xi1, xi2 = 1716.0, 6300.0, 0.02, 0.04
    w = np.pi / 30 * np.array([n1, n2])
    a, b = rayleigh_coefficients_rpm(n1, n2, xi1, xi2)
    # the swapped formula gives the ratios back (rounding only: 1e-12) and is the rad/s formula
    assert np.allclose(rayleigh_ratios(a, b, w), [xi1, xi2], rtol=1e-12, atol=0)
    assert np.allclose((a, b), rayleigh_coefficients(*w, xi1, xi2), rtol=1e-12, atol=0)
    # the printed one does not: alpha comes out (60/pi)^2 / 4 ~ 91 times too large, beta as many times too small
    ap, bp = printed_rayleigh_coefficients(n1, n2, xi1, xi2)
    assert np.isclose(ap / a, (60 / np.pi) ** 2 / 4, rtol=1e-12) and np.isclose(b / bp, (60 / np.pi) ** 2 / 4,
                                                                                  rtol=1e-12)
    assert not np.allclose(rayleigh_ratios(ap, bp, w), [xi1, xi2], rtol=0.1)
    with pytest.raises(InputError):
        printed_rayleigh_coefficients(1000.0, 1000.0, xi1, xi2)
    with pytest.raises(InputError):
        rayleigh_ratios(1.0, 1e-4, [0.0, 10.0])


def test_printed_capone_is_minus_the_force_where_Y_is_not_zero():
    # 2,000 random states (velocities, near half-speed whirl, squeeze): the print is the force on the film, i.e. minus
    # rotorlib's, wherever sign(Y) is not 0; measured 1e-13, tolerance 1e-10
    x, y, dx, dy = random_film_states(2000, seed=7)
    f = np.array(capone_force(x, y, dx, dy))
    pr = printed_capone(x, y, dx, dy)
    assert np.max(np.hypot(*(pr + f)) / np.hypot(*f)) < 1e-10


def test_printed_capone_breaks_at_Y_zero_and_at_half_speed_whirl():
    x, y, dy = 0.4, 0.1, 0.05
    dx = -y / 2  # Y = 0, X > 0: sign(0) = 0 takes the wrong half of the film
    near = -printed_capone(x, y, dx + 1e-9, dy)
    at = -printed_capone(x, y, dx, dy)
    assert np.allclose(near, capone_force(x, y, dx + 1e-9, dy), rtol=1e-9)
    assert np.linalg.norm(at - near) > 0.5 * np.linalg.norm(near)
    assert np.all(np.isnan(printed_capone(0.3, -0.2, 0.1, 0.15)))  # w = 0: 0/0


def test_inertias_read_back_as_bodies():
    m, d, w = 0.5, 0.025, 0.02
    assert np.allclose(solid_cylinder_from_inertia(m, m * d**2 / 8, m * (d**2 / 16 + w**2 / 12)), (d, w),
                       rtol=1e-12)
    ro, ri = 0.04, 0.005
    Jp = m * (ro**2 + ri**2) / 2
    assert np.allclose(bored_disc_from_inertia(m, Jp, Jp / 2 + m * w**2 / 12, 2 * ri), (2 * ro, w), rtol=1e-12)
    with pytest.raises(InputError):
        solid_cylinder_from_inertia(m, 1e-5, 1e-6)  # Jd < Jp / 2: no cylinder
    with pytest.raises(InputError):
        bored_disc_from_inertia(m, 1e-9, 1e-5, 0.01)  # bore larger than the disc


def test_table1_inertias_are_polar(rig):
    # Table 1's J_n5 read as polar gives a cylinder of the journal's diameter (0.2 %), J_n3 a steel disc of the
    # stated mass (5 %: the disc's hub and chamfers are unknown)
    p3, p5, shaft = rig.points[2], rig.points[4], rig.sections[0]
    d5, _ = solid_cylinder_from_inertia(p5.mass, p5.Jp, p5.Jd)
    assert abs(d5 / rig.journal.diameter - 1) < 2e-3
    d3, w3 = bored_disc_from_inertia(p3.mass, p3.Jp, p3.Jd, shaft.outer_diameter)
    assert abs(shaft.density * np.pi * (d3**2 - shaft.outer_diameter**2) / 4 * w3 / p3.mass - 1) < 0.05
