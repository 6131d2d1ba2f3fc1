"""Modal analysis: issue #2's acceptance (Case 1, Table 2), whirl, gyroscopic sign, damping.

Table 2 of the paper gives Case 1 (Friswell et al. 2010, Example 5.9.1) by the textbook's FEM, ANSYS
and the paper's LMM. Our FEM is the same model as the textbook's (6 Timoshenko elements), so it must
reproduce the textbook's column to its print; our LMM lumps the shaft differently from the paper's
(unstated) rule, so modes 1 and 2 are held to 0.5 % and mode 3 is explained instead: it converges to
the FEM as lumped points are added.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import tomllib

import numpy as np
import pytest
from scipy.linalg import eigh
from scipy.optimize import minimize_scalar

from rotorlib import (
    InputError,
    build_model,
    campbell,
    load_rotor,
    modal,
    rayleigh_coefficients,
    rotor_from_dict,
)
from rotorlib.description import LinearBearing, Section, Unbalance
from rotorlib.paths import DATA

CASE1 = load_rotor("data/case1_friswell.toml")

# Table 2, FEM of Ref. [45] and the paper's LMM: (0 rev/min modes 1-3), (4,000 rev/min BW1, FW1,
# BW2, FW2, BW3, FW3)
TABLE2_FEM = ((13.79, 43.66, 114.08), (13.59, 13.97, 40.07, 46.90, 95.52, 131.63))
TABLE2_LMM = ((13.79, 43.53, 110.03), (13.59, 13.97, 39.95, 46.78, 93.12, 125.71))


def rest_modes(rotor_or_model, model="lmm", n=3):
    """Frequencies (Hz) of modes 1..n at rest: each is a degenerate x/y pair, keep one of each."""
    f = modal(rotor_or_model, 0, model=model).frequencies_hz
    # isotropic: the pairs coincide, to round-off of the non-symmetric eigen-solver (1e-9 at 49
    # points, so 1e-7)
    np.testing.assert_allclose(f[0 : 2 * n : 2], f[1 : 2 * n : 2], rtol=1e-7)
    return f[0 : 2 * n : 2]


class ShearRigid(Section):
    """Phi = 0: the LMM's Euler-Bernoulli sections, with rotary inertia (see tests/test_fem.py)."""

    @property
    def shear_coefficient(self) -> float:
        return math.inf


def case1_with_points_every(k: int):
    """Case 1 with each section cut into k: 6 k + 1 lumped points, discs and bearings in place."""
    data = tomllib.loads((DATA / "case1_friswell.toml").read_text())
    d = copy.deepcopy(data)
    d["sections"] = [
        {**{key: v for key, v in s.items() if key != "source"}, "length": s["length"] / k}
        for s in data["sections"]
        for _ in range(k)
    ]
    for table in ("points", "bearings"):
        for entry in d[table]:
            entry["node"] = (entry["node"] - 1) * k + 1
    return rotor_from_dict(d)


# --------------------------------------------------------------------------------------------------
# Case 1, Table 2
# --------------------------------------------------------------------------------------------------


def test_case1_fem_reproduces_table2():
    """6 elements, 0 and 4,000 rev/min: each frequency within 0.1 % of Ref. [45]'s column.

    The textbook prints 2 decimals (0.04 % of 13.79 Hz at worst); the model is the same, so anything
    beyond that is a modelling error. 0.1 % leaves room for the rounding only.
    """
    f0 = rest_modes(CASE1, "fem")
    f4 = modal(CASE1, 4000, model="fem").frequencies_hz[:6]
    np.testing.assert_allclose(f0, TABLE2_FEM[0], rtol=1e-3)
    np.testing.assert_allclose(f4, TABLE2_FEM[1], rtol=1e-3)


def test_case1_lmm_modes_1_and_2_match_the_papers_lmm():
    """7 points: modes 1 and 2 within 0.5 % of the paper's LMM column (the paper does not say how it
    lumps the shaft; half of each section's mass at each end, with the half-section's inertia about
    the node, is ours). Mode 3 is only reported (107.07 Hz against the paper's 110.03): see the
    convergence test below.
    """
    f0 = rest_modes(CASE1, "lmm")
    f4 = modal(CASE1, 4000, model="lmm").frequencies_hz[:6]
    np.testing.assert_allclose(f0[:2], TABLE2_LMM[0][:2], rtol=5e-3)
    np.testing.assert_allclose(f4[:4], TABLE2_LMM[1][:4], rtol=5e-3)
    print(
        f"\nLMM mode 3: {f0[2]:.2f} Hz at rest (paper's LMM 110.03), "
        f"{f4[4]:.2f}/{f4[5]:.2f} Hz BW/FW at 4,000 rev/min (paper's LMM 93.12/125.71)"
    )


def test_lmm_mode3_converges_to_the_fem_as_points_are_added():
    """7 -> 13 -> 25 -> 49 points: the gap of mode 3 to the 6-element FEM shrinks monotonically,
    from 6 % to under 0.1 %, at 0 and at 4,000 rev/min. The 110.03 vs 114.08 Hz of Table 2 is the
    error of lumping the shaft's mass at 7 points, not a stiffness error (the LMM's K is the FEM's,
    tests/test_fem.py).

    The LMM's own limit is the shear-rigid FEM (massless Euler-Bernoulli sections, lumped mass): its
    error to that limit falls as O(h^2) (observed order 2 +/- 0.1), the rate of lumping a
    distributed mass.
    """
    fem0 = rest_modes(CASE1, "fem")[2]
    fem4 = modal(CASE1, 4000, model="fem").frequencies_hz[4:6]
    fine = case1_with_points_every(8)
    limit = rest_modes(
        fine.replace(sections=tuple(ShearRigid(**dataclasses.asdict(s)) for s in fine.sections)),
        "fem",
    )[2]
    gaps0, gaps4, errs = [], [], []
    for k in (1, 2, 4, 8):
        rotor = case1_with_points_every(k)
        f0 = rest_modes(rotor, "lmm")[2]
        f4 = modal(rotor, 4000, model="lmm").frequencies_hz[4:6]
        gaps0.append(abs(f0 / fem0 - 1))
        gaps4.append(np.abs(f4 / fem4 - 1).max())
        errs.append(abs(f0 / limit - 1))
        print(
            f"\n{6 * k + 1:3d} points: mode 3 {f0:.2f} Hz at rest (FEM {fem0:.2f}), "
            f"{f4[0]:.2f}/{f4[1]:.2f} at 4,000 rev/min (FEM {fem4[0]:.2f}/{fem4[1]:.2f})"
        )
    assert np.all(np.diff(gaps0) < 0) and np.all(np.diff(gaps4) < 0)
    assert gaps0[0] > 0.05 and gaps0[-1] < 1e-3 and gaps4[-1] < 1e-3
    np.testing.assert_allclose(np.log2(errs[-2] / errs[-1]), 2.0, atol=0.1)


# --------------------------------------------------------------------------------------------------
# Whirl sense, gyroscopic sign, unbalance
# --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("kind", ["lmm", "fem"])
def test_whirl_labels(kind):
    assert modal(CASE1, 4000, model=kind).whirl[:6] == ["BW", "FW"] * 3
    assert set(modal(CASE1, 0, model=kind).whirl) == {"--"}


@pytest.mark.parametrize("kind", ["lmm", "fem"])
def test_campbell_forward_rises_backward_falls(kind):
    """Gyroscopic stiffening: FW branches rise with speed, BW ones fall (0-8,000 rev/min)."""
    c = campbell(CASE1, np.linspace(0, 8000, 9), model=kind)
    assert np.all(np.diff(c.forward_hz, axis=0) > 0)
    assert np.all(np.diff(c.backward_hz, axis=0) < 0)
    # at rest each mode is one degenerate pair: both branches start from it
    np.testing.assert_allclose(c.forward_hz[0], c.backward_hz[0], rtol=1e-9)


def test_unbalance_force_turns_with_the_shaft():
    """Fc cos(tau) + Fs sin(tau) = Re[(Fc - i Fs) e^(i tau)] is Eq. (4)'s force turning x -> y."""
    rotor = CASE1.replace(unbalances=(Unbalance(3, 2e-4, 30.0),))
    m = build_model(rotor, "fem")
    Fc, Fs = m.unbalance_force()
    ix, iy = m.translation_dofs(3)
    for tau in np.linspace(0, 2 * np.pi, 7):
        F = np.real((Fc - 1j * Fs) * np.exp(1j * tau))
        np.testing.assert_allclose(F, Fc * np.cos(tau) + Fs * np.sin(tau), atol=1e-18)
        phi = np.deg2rad(30.0)
        np.testing.assert_allclose(
            [F[ix], F[iy]], [2e-4 * np.cos(tau + phi), 2e-4 * np.sin(tau + phi)], atol=1e-18
        )
    assert np.count_nonzero(Fc) == 2 and np.count_nonzero(Fs) == 2


def unbalance_peaks(m, C, J, speeds):
    """Speeds (rev/min) of the local maxima of the steady unbalance response |Q| (all translations).

    (K - W^2 M + i W (C + W J)) Q = W^2 (Fc - i Fs), q(t) = Re(Q e^(i W t)). Peaks are located on
    the grid, then refined with a bounded scalar search.
    """
    Fc, Fs = m.unbalance_force()
    F = Fc - 1j * Fs
    n = m.n_nodes
    trans = np.r_[np.arange(0, 2 * n, 2), np.arange(2 * n, 4 * n, 2)]

    def amp(rpm):
        W = rpm * np.pi / 30
        Q = np.linalg.solve(m.K - W**2 * m.M + 1j * W * (C + W * J), W**2 * F)
        return float(np.linalg.norm(Q[trans]))

    a = np.array([amp(s) for s in speeds])
    idx = np.nonzero((a[1:-1] > a[:-2]) & (a[1:-1] > a[2:]))[0] + 1
    return [
        minimize_scalar(
            lambda s: -amp(s),
            bounds=(speeds[i - 1], speeds[i + 1]),
            method="bounded",
            options={"xatol": 1e-4},
        ).x
        for i in idx
    ]


@pytest.mark.parametrize("kind", ["lmm", "fem"])
def test_unbalance_excites_the_forward_branch(kind):
    """An unbalance turning with the shaft (x -> y) resonates at the FW critical speeds, not BW.

    Case 1 with two unbalances (discs, 30 degrees apart) and light Rayleigh damping (0.1 % at modes
    1 and 2, so the peaks sit within O(xi^2) of the undamped crossings). An isotropic rotor's BW
    modes are orthogonal to a forward rotating force, so the response has one peak per FW critical
    speed and none at the BW ones. Tolerance 1e-4 relative (measured <= 2e-5), against 5.7e-3
    between mode 1's FW and BW critical speeds.

    Flipping the sign of J (the printed Eq. (A.3)'s convention) moves the peaks onto the BW critical
    speeds: the test can tell the two conventions apart.
    """
    rotor = CASE1.replace(unbalances=(Unbalance(3, 1e-4, 0.0), Unbalance(5, 1e-4, 30.0)))
    m = build_model(rotor, kind)
    h = m.n_dof // 2
    w = np.sqrt(eigh(m.K[:h, :h], m.M[:h, :h], eigvals_only=True)[:2])
    alpha, beta = rayleigh_coefficients(w[0], w[1], 1e-3, 1e-3)
    C = alpha * m.M + beta * m.K
    crit = campbell(m, np.linspace(0, 6000, 61)).critical_speeds_rpm
    fw, bw = np.array(sorted(crit["FW"])), np.array(sorted(crit["BW"]))
    assert len(fw) == 2 and len(bw) == 3
    assert np.abs(fw[0] / bw[0] - 1) > 5e-3
    speeds = np.arange(100.0, 6000.0, 1.0)
    peaks = np.array(unbalance_peaks(m, C, m.J, speeds))
    assert len(peaks) == len(fw)
    np.testing.assert_allclose(peaks, fw, rtol=1e-4)
    flipped = np.array(unbalance_peaks(m, C, -m.J, speeds))
    assert len(flipped) == len(bw)
    np.testing.assert_allclose(flipped, bw, rtol=1e-4)


# --------------------------------------------------------------------------------------------------
# Rayleigh damping, Appendix A
# --------------------------------------------------------------------------------------------------


def without_bearing_dampers(rotor):
    journals = tuple(
        dataclasses.replace(j, spring=dataclasses.replace(j.spring, cxx=0.0, cyy=0.0)) if j.spring is not None else j
        for j in rotor.journals
    )
    return rotor.replace(
        bearings=tuple(dataclasses.replace(b, cxx=0.0, cyy=0.0) for b in rotor.bearings), journals=journals
    )


@pytest.mark.parametrize("name", ["rig", "case2_muszynska"])
@pytest.mark.parametrize("kind", ["lmm", "fem"])
def test_rayleigh_damping_holds_the_stated_ratios(name, kind):
    """C = alpha M + beta K only: damped modes 1 and 2 at rest have xi = 0.02 and 0.04 (1e-9).

    Proportional damping keeps the undamped mode shapes, and each mode's lambda solves
    lambda^2 + 2 xi w lambda + w^2 = 0 with xi = alpha / (2 w) + beta w / 2, so -Re(lambda) /
    |lambda| = xi exactly; 1e-9 is round-off of the eigen-solver (measured <= 1e-11).
    """
    rotor = without_bearing_dampers(load_rotor(f"data/{name}.toml"))
    r = modal(rotor, 0, model=kind)
    np.testing.assert_allclose(r.damping_ratios[:4], [0.02, 0.02, 0.04, 0.04], rtol=0, atol=1e-9)


def test_eq_a10_as_printed_swaps_the_rev_min_factors():
    """Correction of Eq. (A.10): for n in rev/min, alpha needs pi/15 and beta 60/pi.

    With w = pi n / 30 rad/s, the printed factors (60/pi in alpha, pi/15 in beta) give the rig
    damping ratios of about 0.9 and 0.24 instead of 0.02 and 0.04; swapping them gives exactly the
    stated ratios (1e-9, round-off), and rotorlib's rad/s form agrees (1e-12).
    """
    rig = without_bearing_dampers(load_rotor("data/rig.toml")).replace(damping=None)
    m = build_model(rig, "lmm", "spring")
    assert not m.C.any()  # the damping is only what ratios() adds
    h = m.n_dof // 2
    w1, w2 = np.sqrt(eigh(m.K[:h, :h], m.M[:h, :h], eigvals_only=True)[:2])
    n1, n2 = w1 * 30 / np.pi, w2 * 30 / np.pi  # rev/min
    xi1, xi2 = 0.02, 0.04
    den = n2**2 - n1**2

    def ratios(alpha, beta):
        # modal's filter, not Im > 0: the stiff modes that beta K overdamps are double real roots, which the
        # eigen-solver may split into a pair with an imaginary part of ~1e-15 of it (zeta = 1.0 came out first
        # here on an AMD EPYC); an underdamped mode has Im >= 0.14 |lambda| (zeta < 0.99)
        r = modal(m, 0, extra_damping=alpha * m.M + beta * m.K)
        return r.damping_ratios[[0, 2]]  # modes 1 and 2 (x/y pairs)

    printed = (
        60 * (n2 * xi1 - n1 * xi2) * n1 * n2 / (np.pi * den),
        np.pi * (n2 * xi2 - n1 * xi1) / (15 * den),
    )
    swapped = (
        np.pi * (n2 * xi1 - n1 * xi2) * n1 * n2 / (15 * den),
        60 * (n2 * xi2 - n1 * xi1) / (np.pi * den),
    )
    assert np.all(np.abs(ratios(*printed) / [xi1, xi2] - 1) > 1)
    np.testing.assert_allclose(ratios(*swapped), [xi1, xi2], rtol=0, atol=1e-9)
    np.testing.assert_allclose(rayleigh_coefficients(w1, w2, xi1, xi2), swapped, rtol=1e-12)


def free_free_shaft(elements: int = 30, diameter: float = 0.005, length: float = 1.0):
    """A uniform steel shaft with no supports, Euler-Bernoulli (no shear) as the closed form assumes."""
    rotor = rotor_from_dict(
        {
            "rotor": {"name": "free-free shaft"},
            "sections": [{"length": length, "outer_diameter": diameter, "elements": elements,
                          "E": 211e9, "G": 81.2e9, "density": 7810.0}],
        }
    )
    return rotor.replace(sections=tuple(ShearRigid(**dataclasses.asdict(s)) for s in rotor.sections))


@pytest.mark.parametrize("speed", [0.0, 6000.0])
def test_free_free_shaft_reports_its_first_bending_mode_not_rigid_body_motions(speed):
    """A free-free uniform beam: f1 = 22.373 sqrt(EI / (m L^3)) / 2 pi, the rigid-body motions left out.

    (beta L)^2 = 4.7300407^2 = 22.373 (Euler-Bernoulli). Tolerance 1e-4 at rest: the FEM keeps the rotary
    inertia the closed form leaves out, which lowers f1 by ~(r_g / L)^2 (beta L)^2 (r_g = d / 4: 3.9e-5 at
    L / d = 200, measured; it was 1.5e-4 at L / d = 100, i.e. as d^2), and 30 cubic elements are within 5e-7 of
    50 and 100. At 6,000 rev/min the gyroscopic effect splits the pair to -3.7e-4 (BW) and
    +3.0e-4 (FW) of it: they must bracket it within 1e-3. Before, round-off of the four double zero roots
    (about sqrt(eps) of the largest eigenvalue) came out as modes below 1e-3 Hz, and at speed the rigid
    rotor's nutation (Omega Jp / Jd = 4e-3 Hz here) too: both are rigid motions, not bending modes.
    """
    rotor = free_free_shaft()
    s = rotor.sections[0]
    f_exact = 4.730040744862704**2 * math.sqrt(s.E * s.I / (s.density * s.area * s.length**4)) / (2 * math.pi)
    r = modal(rotor, speed, model="fem")
    assert r.rigid_body_motions == 4  # translation and tilt in each plane
    f1 = r.frequencies_hz[:2]
    print(f"\nfree-free shaft at {speed:.0f} rev/min: f1 = {f1[0]:.5f} / {f1[1]:.5f} Hz {r.whirl[:2]}, closed "
          f"form {f_exact:.5f} Hz; relative {f1[0] / f_exact - 1:.2e} / {f1[1] / f_exact - 1:.2e}")
    if speed == 0:
        np.testing.assert_allclose(f1, f_exact, rtol=1e-4)
    else:
        assert r.whirl[:2] == ["BW", "FW"] and f1[0] < f_exact < f1[1]
        np.testing.assert_allclose(f1, f_exact, rtol=1e-3)


def test_one_bearing_leaves_two_rigid_motions_and_a_supported_rotor_none():
    """A shaft on one bearing can still tilt about it in both planes; the rig is held in every direction."""
    one = free_free_shaft(elements=10).replace(bearings=(LinearBearing(node=1, kxx=1e6, kyy=1e6),))
    r = modal(one, 3000, model="fem")
    assert r.rigid_body_motions == 2
    assert r.frequencies_hz[0] > 1  # the tilt about the bearing (zero) and its nutation are not listed
    assert modal(load_rotor("data/rig.toml"), 3000).rigid_body_motions == 0


# --------------------------------------------------------------------------------------------------
# Bad inputs: one-line InputError saying what is allowed
# --------------------------------------------------------------------------------------------------


def one_line_error(excinfo) -> None:
    msg = str(excinfo.value)
    assert "\n" not in msg and "allowed" in msg, msg


@pytest.mark.parametrize("speed", [-1.0, float("nan"), float("inf")])
def test_modal_refuses_a_bad_speed(speed):
    with pytest.raises(InputError, match="speed_rpm") as e:
        modal(CASE1, speed)
    one_line_error(e)


@pytest.mark.parametrize("speeds", [[0, 1000, 1000], [2000, 1000], [-100, 0, 100], [500]])
def test_campbell_refuses_bad_speeds(speeds):
    with pytest.raises(InputError, match="increasing") as e:
        campbell(CASE1, speeds)
    assert "\n" not in str(e.value)


@pytest.mark.parametrize("kwargs", [{"model": "ansys"}, {"journal": "film"}])
def test_build_model_refuses_unknown_options(kwargs):
    with pytest.raises(InputError, match="allowed: one of") as e:
        build_model(CASE1, **kwargs)
    one_line_error(e)
    with pytest.raises(InputError):
        modal(CASE1, 0, **kwargs)


@pytest.mark.parametrize("label", ["x99", "z3", "thx", "thz2", "x0"])
def test_unknown_dof_label_is_refused(label):
    m = build_model(CASE1, "fem")
    with pytest.raises(InputError) as e:
        m.dof(label)
    one_line_error(e)


def test_rayleigh_coefficients_refuses_equal_frequencies():
    with pytest.raises(InputError, match="two distinct positive frequencies") as e:
        rayleigh_coefficients(10.0, 10.0, 0.02, 0.04)
    one_line_error(e)


# --------------------------------------------------------------------------------------------------
# Oil films: stand-ins, linearised films, films left out; damped critical speeds
# --------------------------------------------------------------------------------------------------

JEFFCOTT = load_rotor("data/jeffcott_two_journals.toml")


def test_rig_default_takes_the_stand_in_as_before():
    """Every film of the rig has a stand-in, so the default is journal='spring': the paper's 28.6 and 105 Hz at
    rest (Sect. 2; 0.5 %: the inferred geometry was fitted to them) and exactly the explicit 'spring' modes."""
    rig = load_rotor("data/rig.toml")
    default, spring = modal(rig, 0), modal(rig, 0, journal="spring")
    assert np.array_equal(default.eigenvalues, spring.eigenvalues)
    np.testing.assert_allclose(default.frequencies_hz[[0, 2]], [28.6, 105.0], rtol=5e-3)
    np.testing.assert_array_equal(modal(rig, 3000).eigenvalues, modal(rig, 3000, journal="spring").eigenvalues)


def test_linearised_films_are_linear_stabilitys_modes():
    """journal='linearised' (the default for the Jeffcott rotor, which has no stand-in) gives the modes of
    rotorlib.stability.linear_stability at that speed: the same matrices, 1e-12."""
    from rotorlib.stability import linear_stability

    rig = load_rotor("data/rig.toml")
    for rotor, s in ((rig, 6000.0), (JEFFCOTT, 3000.0)):
        r = modal(rotor, s, journal="linearised")
        ls = linear_stability(rotor, s)
        np.testing.assert_allclose(r.eigenvalues, ls.modes.eigenvalues, rtol=1e-12)
        assert r.whirl == ls.modes.whirl
    np.testing.assert_array_equal(modal(JEFFCOTT, 3000.0).eigenvalues,
                                  modal(JEFFCOTT, 3000.0, journal="linearised").eigenvalues)
    c = campbell(JEFFCOTT, [1000.0, 3000.0, 5000.0], n_modes=2)  # FW/BW tagged with the films linearised
    assert c.forward_hz.shape == c.backward_hz.shape == (3, 2)


def test_films_left_out_are_warned_about():
    """journal='oil' leaves the films out of K and C: the result comes with a FilmsLeftOutWarning naming the films,
    the consequence and the alternatives (modal, campbell and unbalance_response alike); a model built with the
    films as forces and the caller's own film matrices given is not warned about."""
    from rotorlib.modal import FilmsLeftOutWarning
    from rotorlib.response import unbalance_response

    rig = load_rotor("data/rig.toml")
    with pytest.warns(FilmsLeftOutWarning, match=r"journal at node 5.*without those supports.*linearised") as rec:
        left_out = modal(rig, 0, journal="oil")
    assert "\n" not in str(rec[0].message)
    # what it did, as the module says: the rig pinned at its left bearing only, two rigid tilts left out, the first
    # bending mode far from the 28.6 Hz of the rotor on both supports (measured 49.4 Hz)
    assert left_out.rigid_body_motions == 2 and 45 < left_out.frequencies_hz[0] < 55
    with pytest.warns(FilmsLeftOutWarning, match="A, B"):
        campbell(JEFFCOTT, [0.0, 1000.0], journal="oil", n_modes=1)
    with pytest.warns(FilmsLeftOutWarning):
        unbalance_response(rig, [1000.0], ["x4"], journal="oil")
    oil = build_model(rig, "lmm", "oil")
    extra = np.zeros_like(oil.K)
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        modal(oil, 3000, extra_stiffness=extra)


def test_journal_modes_that_contradict_the_model_are_refused():
    rig = load_rotor("data/rig.toml")
    with pytest.raises(InputError, match="journal='spring'") as e:
        modal(build_model(rig, "lmm", "spring"), 3000, journal="linearised")
    one_line_error(e)
    with pytest.raises(InputError, match="journal='oil'") as e:
        modal(build_model(rig, "lmm", "oil"), 3000, journal="spring")
    one_line_error(e)
    with pytest.raises(InputError, match="allowed: one of"):
        modal(rig, 3000, journal="film")


def test_damped_critical_speeds_are_campbells_forward_crossings():
    """Counting forward modes below 1x and bisecting finds campbell's forward crossings (brentq on tracked
    branches), 1e-6 relative, with their mode numbers; on the Jeffcott rotor the crossing mode's damped frequency
    is the running speed (1e-6) and it is the disc's lightly damped mode (zeta < 0.1), not a journal mode."""
    from rotorlib.modal import damped_critical_speeds

    fw = campbell(CASE1, np.linspace(0, 6000, 61)).critical_speeds_rpm["FW"]
    cs = damped_critical_speeds(CASE1, (100.0, 6000.0))
    np.testing.assert_allclose([c.speed_rpm for c in cs], sorted(fw), rtol=1e-6)
    assert [c.mode for c in cs] == ["FW1", "FW2"]
    (jc,) = damped_critical_speeds(JEFFCOTT, (500.0, 6000.0))
    r = modal(JEFFCOTT, jc.speed_rpm)
    k = [i for i, w in enumerate(r.whirl) if w == "FW"][int(jc.mode[2:]) - 1]
    assert r.frequencies_hz[k] == pytest.approx(jc.frequency_hz, rel=1e-6) and jc.damping_ratio < 0.1
    with pytest.raises(InputError, match="speed_range_rpm"):
        damped_critical_speeds(CASE1, (0.0, 1000.0))
