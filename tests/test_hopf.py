"""The first Lyapunov coefficient of the balanced rotor's Hopf point (rotorlib.hopf), checked independently:

* the generic formula on planar systems with closed-form coefficients (Guckenheimer & Holmes 1983, Eq. (3.4.11));
* the rotor's field: its Jacobian against rotorlib.stability's eigenvalues, its derivatives against differences of
  the field itself;
* the predicted branch of the rigid rotor on short bearings against time integration by rotorlib.newmark (the
  library's integrator, which shares none of this module's code): a stable cycle on the supercritical side, an
  unstable one bracketed on the subcritical side.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from rotorlib import build_model, load_rotor
from rotorlib.errors import InputError
from rotorlib.hopf import balanced_field, hopf_point, rigid_hopf, rigid_rotor_criticality
from rotorlib.newmark import integrate
from rotorlib.normal_form import first_lyapunov
from rotorlib.stability import eigenvalues, threshold_speed
from rotorlib.statics import static_equilibrium


@pytest.fixture(scope="module")
def two():
    return load_rotor("data/jeffcott_two_journals.toml")


@pytest.fixture(scope="module")
def rig_hopf(rig):
    return hopf_point(rig)


# ---------------------------------------------------------------------------------------------------------------
# 1. The generic formula
# ---------------------------------------------------------------------------------------------------------------


def _planar(w, quad, cubic):
    """``x' = -w y + f``, ``y' = w x + g``; ``quad[i]`` = coefficients of x^2, xy, y^2 of f (i = 0) and g (1),
    ``cubic[i]`` of x^3, x^2 y, x y^2, y^3. Returns A, B, C as first_lyapunov takes them, and G&H's ``a``."""
    A = np.array([[0.0, -w], [w, 0.0]])
    H = np.zeros((2, 2, 2))
    T = np.zeros((2, 2, 2, 2))
    for i in range(2):
        c2, c3 = quad[i], cubic[i]
        H[i] = [[2 * c2[0], c2[1]], [c2[1], 2 * c2[2]]]
        T[i, 0, 0, 0] = 6 * c3[0]
        for ix in ((0, 0, 1), (0, 1, 0), (1, 0, 0)):
            T[(i, *ix)] = 2 * c3[1]
        for ix in ((0, 1, 1), (1, 0, 1), (1, 1, 0)):
            T[(i, *ix)] = 2 * c3[2]
        T[i, 1, 1, 1] = 6 * c3[3]
    fxx, fxy, fyy = H[0, 0, 0], H[0, 0, 1], H[0, 1, 1]
    gxx, gxy, gyy = H[1, 0, 0], H[1, 0, 1], H[1, 1, 1]
    a = ((T[0, 0, 0, 0] + T[0, 0, 1, 1] + T[1, 0, 0, 1] + T[1, 1, 1, 1]) / 16
         + (fxy * (fxx + fyy) - gxy * (gxx + gyy) - fxx * gxx + fyy * gyy) / (16 * w))

    def B(u, v):
        return np.einsum("ikl,k,l->i", H, u, v)

    def C(u, v, x):
        return np.einsum("iklm,k,l,m->i", T, u, v, x)

    return A, B, C, a


@pytest.mark.parametrize("s", [-0.3, 0.5])
def test_planar_cubic_normal_form(s):
    """x' = -w y + s r^2 x, y' = w x + s r^2 y: in x + i y the cubic coefficient is s; with Kuznetsov's <q, q> = 1
    the coordinate is z = (x + i y) / sqrt(2), so c1 = 2 s and l1 = 2 s / w. No difference quotients: to
    round-off (1e-12)."""
    w = 2.0
    A, B, C, a = _planar(w, [[0, 0, 0], [0, 0, 0]], [[s, 0, s, 0], [0, s, 0, s]])
    nf = first_lyapunov(A, B, C)
    assert a == pytest.approx(s, rel=1e-14)  # the G&H formula of _planar agrees on the trivial case
    assert nf.omega == pytest.approx(w, rel=1e-14)
    assert nf.l1 == pytest.approx(2 * s / w, rel=1e-12)
    assert nf.c1.imag == pytest.approx(0.0, abs=1e-12)
    assert np.vdot(nf.p, nf.q) == pytest.approx(1.0, abs=1e-14)
    assert np.vdot(nf.q, nf.q).real == pytest.approx(1.0, abs=1e-14)


def test_planar_quadratic_and_cubic_terms_guckenheimer_holmes():
    """Random quadratic and cubic terms (seed 1): l1 = 2 a / w with G&H's a (Eq. (3.4.11); the quadratic terms enter
    through h11 and h20, the centre-manifold terms). (G&H's formula was checked here against solve_ivp: the decay
    of r^-2 at the Hopf point gives a within 1.8 % at r0 = 0.005, converging linearly in r0.) To round-off."""
    rng = np.random.default_rng(1)
    w = 1.7
    A, B, C, a = _planar(w, rng.normal(size=(2, 3)), rng.normal(size=(2, 4)))
    nf = first_lyapunov(A, B, C)
    assert abs(a) > 0.01  # not a degenerate draw
    assert nf.l1 == pytest.approx(2 * a / w, rel=1e-12)


def test_embedded_in_more_dimensions():
    """The same planar system, with two decoupled stable directions, turned by an orthogonal map (which keeps
    <q, q> = 1 and so l1): the n-dimensional path gives the planar l1 to round-off (1e-10)."""
    rng = np.random.default_rng(2)
    w = 1.3
    A2, B2, C2, a = _planar(w, rng.normal(size=(2, 3)), rng.normal(size=(2, 4)))
    Q, _ = np.linalg.qr(rng.normal(size=(4, 4)))
    A4 = np.zeros((4, 4))
    A4[:2, :2] = A2
    A4[2:, 2:] = [[-1.0, 3.0], [-3.0, -2.0]]

    def lift(fun):
        def g(*args):
            yy = [Q.T @ v for v in args]
            out = np.zeros(4, dtype=complex)
            out[:2] = fun(*(v[:2] for v in yy))
            return Q @ out
        return g

    nf = first_lyapunov(Q @ A4 @ Q.T, lift(B2), lift(C2))
    assert nf.l1 == pytest.approx(2 * a / w, rel=1e-10)


# ---------------------------------------------------------------------------------------------------------------
# 2. The rotor's field
# ---------------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("which,speed", [("rig", 3000.0), ("rig", 12000.0), ("two", 3000.0)])
def test_jacobian_has_the_linearised_eigenvalues(which, speed, rig, two):
    """The field's Jacobian (from the film contract's jacobian) against stability.eigenvalues (journal_matrices and
    modal.eigen): every eigenvalue to 1e-8 of its modulus (both are eigenvalues of the same matrix assembled two
    ways; measured 4e-14)."""
    rotor = rig if which == "rig" else two
    lam = np.linalg.eigvals(balanced_field(rotor, speed).jacobian())
    ref = eigenvalues(rotor, speed)
    assert lam.size == ref.size
    for r in ref:
        assert np.min(np.abs(lam - r)) <= 1e-8 * abs(r)


def test_field_rest_and_jacobian_against_differences_of_the_field(two):
    """Two films: the equilibrium is a rest point of rhs, and jacobian equals centred differences of rhs (step 1e-7
    of c and c Omega; truncation ~1e-10 of the entries, so 1e-6 relative to the largest)."""
    f = balanced_field(two, 3000.0)
    n = f.n
    X0 = f.equilibrium
    c = two.journals[0].clearance
    scale = np.concatenate([np.full(n, c), np.full(n, c * f.omega)])
    assert np.abs(f.rhs(0.0, X0)).max() < 1e-9 * np.abs(f.jacobian() * scale[None, :]).max()
    h = 1e-7 * scale
    D = np.empty((2 * n, 2 * n))
    for k in range(2 * n):
        e = np.zeros(2 * n)
        e[k] = h[k]
        D[:, k] = (f.rhs(0.0, X0 + e) - f.rhs(0.0, X0 - e)) / (2 * h[k])
    J = f.jacobian()
    assert np.abs((D - J) * scale[None, :]).max() <= 1e-6 * np.abs(J * scale[None, :]).max()


def test_second_and_third_derivatives_against_differences_of_the_field(two):
    """B and C (differences of the analytic film Jacobian) against differences of rhs itself (the force only)
    along random directions (seed 3) on both films' DOFs: a centred second difference (step 1e-4 c) for B,
    a centred third difference (step 1e-3 c) for C. Their truncation and round-off: ~1e-6 and ~1e-4 relative, so
    1e-4 and 2e-3 relative to the largest entry."""
    f = balanced_field(two, 3000.0)
    n = f.n
    X0 = f.equilibrium
    c = two.journals[0].clearance
    rng = np.random.default_rng(3)
    scale = np.concatenate([np.full(n, c), np.full(n, c * f.omega)])
    u, v = (rng.normal(size=2 * n) * scale for _ in range(2))

    def F(x):
        return f.rhs(0.0, X0 + x)

    h = 1e-4
    d2 = (F(h * (u + v)) - F(h * (u - v)) - F(h * (v - u)) + F(-h * (u + v))) / (4 * h * h)
    B = f.second(u, v)
    assert np.abs(B.imag).max() == 0.0
    assert np.abs(d2 - B.real).max() <= 1e-4 * np.abs(B).max()
    h = 1e-3
    d3 = (F(2 * h * u) - 2 * F(h * u) + 2 * F(-h * u) - F(-2 * h * u)) / (2 * h**3)
    C = f.third(u, u, u).real
    assert np.abs(d3 - C).max() <= 2e-3 * np.abs(C).max()


# ---------------------------------------------------------------------------------------------------------------
# 3. The rig's Hopf point
# ---------------------------------------------------------------------------------------------------------------


def test_rig_hopf_point(rig, rig_hopf):
    """On the linear threshold (0.01 rev/min: threshold_speed's root is to 1e-3 rev/min), on the imaginary axis
    (Newton on the real part: 1e-10 of |lambda|), Kuznetsov's normalisation, positive transversality, and l1 with a
    finite-difference truncation below 1e-4 of itself (halving the step; measured 6e-6)."""
    h = rig_hopf
    th = threshold_speed(rig)
    assert h.speed_rpm == pytest.approx(th.speed_rpm, abs=0.01)
    assert abs(h.eigenvalue.real) <= 1e-10 * abs(h.eigenvalue)
    assert h.whirl_hz == pytest.approx(th.whirl_hz, rel=1e-6)
    nf = h.normal_form
    assert np.vdot(nf.p, nf.q) == pytest.approx(1.0, abs=1e-12)
    assert np.linalg.norm(nf.q) == pytest.approx(1.0, abs=1e-12)
    assert h.growth_slope > 0
    assert abs(h.l1_step_change) <= 1e-4 * abs(h.l1)
    assert h.criticality == ("subcritical" if h.l1 > 0 else "supercritical")
    assert (h.k2 < 0) == (h.l1 > 0)  # growth_slope > 0: a subcritical branch bends back below the Hopf speed
    a = 0.1
    assert h.amplitude(h.speed_at(a)) == pytest.approx(a, rel=1e-12)
    assert h.orbit_radius(1.0).shape == (1,)


def test_rig_subcritical_unstable_cycle_against_time_integration(rig, rig_hopf):
    """The rig without its unbalance, 183 rev/min below the Hopf speed, where the branch predicts an unstable cycle
    of journal orbit radius 0.1 c: started on the predicted cycle shape 10 % above that radius the whirl grows
    (past twice its start: it ends near the wall), 10 % below it decays (below half its start) within 1,500
    revolutions (measured: the cycle lies between 0.95 and 1.05 of the prediction)."""
    h = rig_hopf
    assert h.criticality == "subcritical"
    m = build_model(rig.replace(unbalances=()), "lmm", "oil")
    a = 0.1
    s = float(h.speed_at(a))
    up = _radius(m, h, s, 1.1, a, revolutions=1500)
    down = _radius(m, h, s, 0.9, a, revolutions=1500)
    assert up[-1] > 2 * 1.1 * a
    assert down[-1] < 0.5 * 0.9 * a


def test_same_threshold_given_or_found(rig, rig_hopf):
    """A Threshold of the same rotor gives the same point (to the last Newton step: 1e-9 relative)."""
    h = hopf_point(rig, threshold_speed(rig))
    assert h.speed_rpm == pytest.approx(rig_hopf.speed_rpm, rel=1e-9)
    assert h.l1 == pytest.approx(rig_hopf.l1, rel=1e-9)


# ---------------------------------------------------------------------------------------------------------------
# 4. The rigid rotor on short bearings
# ---------------------------------------------------------------------------------------------------------------


def test_rigid_l1_depends_on_eccentricity_only(rig):
    """In xi = (q / c, q' / (c omega_H)) the rigid rotor's equations depend on the eccentricity alone: another
    bearing (3 times the clearance, twice the viscosity, other length) gives the same l1 and k2_bar (to 1e-6:
    the finite-difference error, 1e-4 of l1 at most, is the same function of e in both)."""
    j = rig.journal
    other = dataclasses.replace(j, clearance=3 * j.clearance, viscosity=2 * j.viscosity, length=0.7 * j.length)
    for e in (0.1, 0.5):
        h1, m1 = rigid_hopf(e)
        h2, m2 = rigid_hopf(e, journal=other)
        assert h1.l1 == pytest.approx(h2.l1, rel=1e-6)
        kb1 = h1.k2 * math.pi / 30 * math.sqrt(m1.films[0].clearance / 9.81)
        kb2 = h2.k2 * math.pi / 30 * math.sqrt(m2.films[0].clearance / 9.81)
        assert kb1 == pytest.approx(kb2, rel=1e-6)


def test_rigid_criticality_switch():
    """l1 changes sign once between e = 0.1 and 0.2; the root is bracketed, has |l1| far below its neighbours'
    (1e-6 of them), and the criticality on either side 0.005 from it is the expected one."""
    rc = rigid_rotor_criticality([0.1, 0.2])
    assert rc.criticality == ["subcritical", "supercritical"]
    assert len(rc.switches) == 1
    e0 = rc.switches[0]
    assert 0.1 < e0 < 0.2
    assert abs(rigid_hopf(e0)[0].l1) < 1e-6 * np.abs(rc.l1).min()
    assert rigid_hopf(e0 - 0.005)[0].criticality == "subcritical"
    assert rigid_hopf(e0 + 0.005)[0].criticality == "supercritical"


def _radius(m, h, speed, start_factor, a, revolutions, steps=128):
    """Integrate a balanced rotor from the predicted cycle state of orbit radius ``start_factor * a`` at ``speed``;
    return the orbit radius over c (largest distance from the mean over two whirl periods) of every window."""
    kappa = float(h.orbit_radius(1.0)[0])
    eq = static_equilibrium(m, speed)
    X = np.concatenate([eq.q, np.zeros(m.n_dof)]) + h.cycle_state(start_factor * a / kappa)
    r = integrate(m, speed, revolutions=revolutions, steps_per_rev=steps, initial=X.reshape(2, -1))
    xy = r.q / m.films[0].clearance  # the first film's x and y (integrate's default DOFs)
    per = 2 * round(steps * speed / 60 / h.whirl_hz)
    windows = xy[: len(xy) // per * per].reshape(-1, per, 2)
    return np.hypot(*(windows - windows.mean(axis=1, keepdims=True)).transpose(2, 0, 1)).max(axis=1)


def test_rigid_supercritical_branch_against_time_integration():
    """e = 0.3 (supercritical): at the speeds where the branch predicts orbit radii a = 0.05 and 0.1 c, an
    integration started 30 % off the cycle settles on a stable cycle (last windows within 0.2 %) whose a^2 grows
    linearly with speed - speed_H with the slope 1 / k2: the measured k2 through both points within 10 % (the
    prediction is of leading order: the next terms are O(a^2) relative, measured 3 % at a = 0.1; Newmark at 128
    steps per revolution adds ~0.1 %), each radius within 5 % of its prediction. Runs of 8 predicted time
    constants 1 / (2 alpha)."""
    h, m = rigid_hopf(0.3)
    assert h.criticality == "supercritical" and h.k2 > 0
    measured = []
    for a in (0.05, 0.1):
        s = float(h.speed_at(a))
        tau_rev = 1 / (2 * h.growth_slope * (s - h.speed_rpm)) * s / 60
        rad = _radius(m, h, s, 1.3, a, revolutions=math.ceil(8 * tau_rev))
        assert abs(rad[-1] - rad[-5]) <= 2e-3 * rad[-1]  # settled
        am = float(rad[-10:].mean())
        assert am == pytest.approx(a, rel=0.05)
        measured.append((s, am))
    (s1, a1), (s2, a2) = measured
    assert (s2 - s1) / (a2**2 - a1**2) == pytest.approx(h.k2, rel=0.10)


def test_rigid_subcritical_unstable_cycle_against_time_integration():
    """e = 0.1 (subcritical): 4.5 rev/min below the Hopf speed the branch predicts an unstable cycle of orbit radius
    0.1 c; started on the predicted cycle shape 10 % above that radius the orbit grows (past twice its start), 10 %
    below it decays (below half its start) within 2,500 revolutions (measured: the cycle lies between 0.95 and
    1.05 of the prediction)."""
    h, m = rigid_hopf(0.1)
    assert h.criticality == "subcritical" and h.k2 < 0
    a = 0.1
    s = float(h.speed_at(a))
    assert s < h.speed_rpm
    up = _radius(m, h, s, 1.1, a, revolutions=2500)
    down = _radius(m, h, s, 0.9, a, revolutions=2500)
    assert up[-1] > 2 * 1.1 * a
    assert down[-1] < 0.5 * 0.9 * a


# ---------------------------------------------------------------------------------------------------------------
# 5. Bad input
# ---------------------------------------------------------------------------------------------------------------


def test_rotor_without_film():
    with pytest.raises(InputError, match="no oil film") as err:
        hopf_point(load_rotor("data/case1_friswell.toml"))
    assert "\n" not in str(err.value)


def test_threshold_not_in_range(rig):
    with pytest.raises(InputError, match="no threshold") as err:
        hopf_point(rig, speed_range_rpm=(300.0, 5000.0))
    assert "\n" not in str(err.value)


def test_threshold_of_another_rotor(rig, two):
    with pytest.raises(InputError, match="is not this rotor's") as err:
        hopf_point(rig, threshold_speed(two))
    assert "\n" not in str(err.value)
    thin = rig.with_journal(viscosity=0.8 * rig.journal.viscosity)  # same film names, other equilibrium
    with pytest.raises(InputError, match="eccentricities"):
        hopf_point(rig, threshold_speed(thin))
    with pytest.raises(InputError, match="threshold = 8893"):
        hopf_point(rig, 8893)
