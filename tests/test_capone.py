"""Tests of rotorlib.bearings.short: Capone's short-bearing oil-film force (paper Eqs. (6)-(12)).

The references here are independent of the module: Ocvirk's closed-form static force, a numerical
quadrature of the short-bearing pi-film pressure written below from the Reynolds equation, central
finite differences, Friswell et al.'s closed-form short-bearing coefficients and the classical polar
dynamic short-bearing forces. The printed Eqs. (8)-(12) appear only to show where they go wrong.

Reference pressure (derived here, not taken from capone). Short-bearing Reynolds equation with the
journal spinning at omega from x towards y, film ``h = c H``, ``H = 1 - x cos(t) - y sin(t)``:
``h**3 p_zz = 6 eta (omega dh/dt_theta + 2 dh/dt)``; with velocities per ``tau = omega t`` the
right side is ``6 eta omega c (X sin(t) - Y cos(t))``, ``X = x - 2 y'``, ``Y = y + 2 x'``, and with
``p(+-L/2) = 0``, ``int p dz = eta omega L**3 / (2 c**2) (Y cos(t) - X sin(t)) / H**3``. Only the
positive part acts; the force on the journal is ``-R int [int p dz]_+ (cos(t), sin(t)) dt``, i.e.
``-2 int [...]_+ (cos, sin) dt`` in units of ``sigma = eta omega R L**3 / (4 c**2)``.
"""

from __future__ import annotations

import functools
import math

import numba
import numpy as np
import pytest
from scipy import integrate

from rotorlib.bearings.short import (
    capone_force,
    capone_jacobian,
    capone_scalar,
    capone_scalar_jac,
    linear_coefficients,
    ocvirk_equilibrium,
    sigma,
    sigma_of,
)
from rotorlib.description import JournalBearing
from rotorlib.errors import ContactError, InputError

PI = np.pi


# -------------------------------------------------------------------------------------------------
# Independent references
# -------------------------------------------------------------------------------------------------


def positive_interval(X: float, Y: float) -> tuple[float, float]:
    """``Y cos(t) - X sin(t) = |w| sin(beta - t)``, ``beta = atan2(Y, X)``: > 0 on
    (beta - pi, beta)."""
    beta = math.atan2(Y, X)
    return beta - PI, beta


@functools.cache
def gauss(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre nodes and weights on [-1, 1] (cached: computing them costs ~30 ms)."""
    return np.polynomial.legendre.leggauss(n)


def film_nodes(x, y, dx, dy, n):
    """``X = x - 2 y'``, ``Y = y + 2 x'``, and Gauss-Legendre nodes (cos, sin of the angle) and weights on the
    positive (pi-film) part of the bearing."""
    X, Y = x - 2 * dy, y + 2 * dx
    lo, hi = positive_interval(X, Y)
    t, w = gauss(n)
    th = 0.5 * (hi - lo) * t + 0.5 * (hi + lo)
    return X, Y, np.cos(th), np.sin(th), 0.5 * (hi - lo) * w


def reference_force(x, y, dx, dy, n=400):
    """Force over sigma: Gauss-Legendre quadrature of the pi-film pressure on its positive half.

    The integrand is analytic on the interval (it vanishes linearly at both ends), so Gauss-Legendre
    converges geometrically; ``H >= 0.1`` for e <= 0.9 and 400 points reach rounding (checked in
    ``test_reference_quadrature_is_converged``).
    """
    X, Y, c, s, w = film_nodes(x, y, dx, dy, n)
    p = (Y * c - X * s) / (1 - x * c - y * s) ** 3
    return np.array([-2 * np.sum(w * p * c), -2 * np.sum(w * p * s)])


def reference_jacobian(x, y, dx, dy, n=400):
    """d f / d (x, y, dx, dy) by differentiating the quadrature under the integral sign.

    The integrand vanishes at both ends of the positive interval, so the moving ends add nothing
    (Leibniz rule) except at w = 0.
    """
    X, Y, c, s, w = film_nodes(x, y, dx, dy, n)
    H = 1 - x * c - y * s
    m = np.array([c, s])  # (2, n)
    pw = Y * c - X * s
    dX = -2 * np.sum(w * m * (-s / H**3), axis=1)
    dY = -2 * np.sum(w * m * (c / H**3), axis=1)
    dx_fixed_w = -2 * np.sum(w * m * (3 * pw * c / H**4), axis=1)
    dy_fixed_w = -2 * np.sum(w * m * (3 * pw * s / H**4), axis=1)
    return np.stack([dx_fixed_w + dX, dy_fixed_w + dY, 2 * dY, -2 * dX], axis=1)


def printed_eq8(x, y, dx, dy):
    """Eqs. (8)-(12) exactly as printed (no leading minus, the sign() form of alpha)."""
    x, y, dx, dy = (np.float64(v) for v in (x, y, dx, dy))
    X, Y = x - 2 * dy, y + 2 * dx
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = Y / X
        alpha = np.arctan(ratio) - PI / 2 * np.sign(ratio) - PI / 2 * np.sign(Y)
    D = 1 - x**2 - y**2
    u = y * np.cos(alpha) - x * np.sin(alpha)
    G = 2 / np.sqrt(D) * (PI / 2 + np.arctan(u / np.sqrt(D)))
    V = (2 + u * G) / D
    sc = x * np.cos(alpha) + y * np.sin(alpha)
    S = sc / (1 - sc**2)
    pref = np.sqrt(X**2 + Y**2) / D
    return np.array([
        pref * (3 * x * V - np.sin(alpha) * G - 2 * np.cos(alpha) * S),
        pref * (3 * y * V + np.cos(alpha) * G - 2 * np.sin(alpha) * S),
    ])


def friswell_coefficients(e: float) -> tuple[np.ndarray, np.ndarray]:
    """Short-bearing stiffness ``a`` and damping ``b`` (dimensionless) of Friswell et al. (2010).

    M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, *Dynamics of Rotating Machines*,
    Cambridge University Press 2010, Sect. 5.5 (short plain journal bearing): ``K = (F/c) a``,
    ``C = (F/(c omega)) b`` with F the static load, in the (u, v) frame (found in test 4). The
    expressions were read from public implementations that cite it (the ROSS rotordynamics
    package's analytical short-bearing coefficients, and a program citing p. 179 of the book).
    """
    e2 = e * e
    h0 = 1 / (PI**2 * (1 - e2) + 16 * e2) ** 1.5
    sq = math.sqrt(1 - e2)
    a = np.array([
        [4 * h0 * (PI**2 * (2 - e2) + 16 * e2),
         h0 * PI * (PI**2 * (1 - e2) ** 2 - 16 * e2**2) / (e * sq)],
        [-h0 * PI * (PI**2 * (1 - e2) * (1 + 2 * e2) + 32 * e2 * (1 + e2)) / (e * sq),
         4 * h0 * (PI**2 * (1 + 2 * e2) + 32 * e2 * (1 + e2) / (1 - e2))],
    ])
    bc = -8 * h0 * (PI**2 * (1 + 2 * e2) - 16 * e2)
    b = np.array([
        [2 * h0 * PI * sq * (PI**2 * (1 + 2 * e2) - 16 * e2) / e, bc],
        [bc, 2 * h0 * PI * (PI**2 * (1 - e2) ** 2 + 48 * e2) / (e * sq)],
    ])
    return a, b


def polar_forces(e, de, dphi):
    """Classical dynamic short-bearing (fixed pi film) forces over sigma: radial, tangential.

    ``F_r = -[4e^2(1-2phi')/(1-e^2)^2 + 2 pi e'(1+2e^2)/(1-e^2)^(5/2)]`` (outward positive) and
    ``F_t = pi e(1-2phi')/(1-e^2)^(3/2) + 8 e e'/(1-e^2)^2`` (in the sense of rotation); velocities
    per tau. The pi film is fixed to the line of centres: the half ``t - psi in (pi, 2 pi)``.
    """
    d = 1 - e * e
    fr = -(4 * e * e * (1 - 2 * dphi) / d**2 + 2 * PI * de * (1 + 2 * e * e) / d**2.5)
    ft = PI * e * (1 - 2 * dphi) / d**1.5 + 8 * e * de / d**2
    return fr, ft


def polar_coefficients(e):
    """k, c in the (radial, tangential) frame, differentiated by hand from :func:`polar_forces`.

    At rest: ``dF/d(dr) = (dF_r/de, dF_t/de)``; a tangential step ``e dpsi`` turns the force:
    ``dF/d(dt) = (-F_t, F_r)/e``; ``dF/d(dr') = dF/de'`` and ``dF/d(dt') = dF/dphi' / e``.
    """
    d = 1 - e * e
    fr, ft = -4 * e * e / d**2, PI * e / d**1.5
    dfr_de = -8 * e * (1 + e * e) / d**3
    dft_de = PI * (1 + 2 * e * e) / d**2.5
    k = -np.array([[dfr_de, -ft / e], [dft_de, fr / e]])
    c = -np.array([
        [-2 * PI * (1 + 2 * e * e) / d**2.5, 8 * e * e / d**2 / e],
        [8 * e / d**2, -2 * PI * e / d**1.5 / e],
    ])
    return k, c


def rot(phi: float) -> np.ndarray:
    return np.array([[math.cos(phi), -math.sin(phi)], [math.sin(phi), math.cos(phi)]])


def random_states(rng, n, e_max=0.9):
    """Positions uniform in the disc e < e_max and a mix of velocities (see test 2)."""
    e = e_max * np.sqrt(rng.uniform(size=n))
    psi = rng.uniform(0, 2 * PI, n)
    x, y = e * np.cos(psi), e * np.sin(psi)
    kind = rng.integers(0, 4, n)
    scale = 10.0 ** rng.uniform(-3, 1, n)
    dx, dy = rng.normal(size=(2, n)) * scale
    # near half-speed whirl: w = (x - 2dy, y + 2dx) tiny, |w| in 1e-8 .. 1e-2
    tiny = 10.0 ** rng.uniform(-8, -2, n)
    ang = rng.uniform(0, 2 * PI, n)
    hx, hy = -y / 2 + tiny * np.sin(ang) / 2, x / 2 - tiny * np.cos(ang) / 2
    # large squeeze: radial velocity 1 .. 20 (in or out) with a little whirl
    v = rng.choice([-1, 1], n) * 10.0 ** rng.uniform(0, np.log10(20), n)
    sx, sy = v * np.cos(psi) - 0.1 * np.sin(psi), v * np.sin(psi) + 0.1 * np.cos(psi)
    dx = np.select([kind == 1, kind == 2, kind == 3], [hx, sx, 0.0 * x], dx)
    dy = np.select([kind == 1, kind == 2, kind == 3], [hy, sy, 0.0 * x], dy)
    return x, y, dx, dy


# -------------------------------------------------------------------------------------------------
# 1. At rest: Ocvirk
# -------------------------------------------------------------------------------------------------


def test_at_rest_equals_ocvirk():
    """Tolerance 1e-10 relative: both sides are closed forms, the only error is rounding (~1e-15).

    Radial ``-4e^2/(1-e^2)^2`` (towards the centre) and tangential ``+pi e/(1-e^2)^1.5`` (in the
    sense of rotation), at 24 eccentricities and 9 angular positions, including psi = 0 where
    Eq. (12) as printed breaks.
    """
    worst = 0.0
    for e in np.linspace(0.02, 0.94, 24):
        for psi in [0.0, PI / 2, *np.linspace(0.3, 2 * PI - 0.3, 7)]:
            er = np.array([math.cos(psi), math.sin(psi)])
            et = np.array([-math.sin(psi), math.cos(psi)])
            f = np.array(capone_force(e * er[0], e * er[1], 0.0, 0.0))
            radial, tangential = f @ er, f @ et
            r_ref = -4 * e**2 / (1 - e**2) ** 2
            t_ref = PI * e / (1 - e**2) ** 1.5
            worst = max(worst, abs(radial / r_ref - 1), abs(tangential / t_ref - 1))
    assert worst <= 1e-10, worst


# -------------------------------------------------------------------------------------------------
# 2. Independent quadrature of the pi-film pressure
# -------------------------------------------------------------------------------------------------


def test_reference_quadrature_is_converged():
    """The Gauss-Legendre reference is converged to rounding: 400 vs 800 points agree to 1e-13,
    and scipy's adaptive quad (epsrel 1e-13) agrees to 1e-11; both far below test 2's 1e-8."""
    rng = np.random.default_rng(7)
    x, y, dx, dy = random_states(rng, 200)
    worst = 0.0
    for s in zip(x, y, dx, dy, strict=True):
        f4, f8 = reference_force(*s, n=400), reference_force(*s, n=800)
        worst = max(worst, np.linalg.norm(f4 - f8) / np.linalg.norm(f8))
    assert worst <= 1e-13, worst
    worst_quad = 0.0
    for s in list(zip(x, y, dx, dy, strict=True))[:30]:
        xs, ys, dxs, dys = s
        X, Y = xs - 2 * dys, ys + 2 * dxs
        lo, hi = positive_interval(X, Y)

        def p(t, xs=xs, ys=ys, X=X, Y=Y):
            H = 1 - xs * math.cos(t) - ys * math.sin(t)
            return (Y * math.cos(t) - X * math.sin(t)) / H**3

        fq = np.array([
            -2 * integrate.quad(lambda t, p=p: p(t) * math.cos(t), lo, hi, epsabs=0, epsrel=1e-13,
                                limit=200)[0],
            -2 * integrate.quad(lambda t, p=p: p(t) * math.sin(t), lo, hi, epsabs=0, epsrel=1e-13,
                                limit=200)[0],
        ])
        f4 = reference_force(*s)
        worst_quad = max(worst_quad, np.linalg.norm(f4 - fq) / np.linalg.norm(fq))
    assert worst_quad <= 1e-11, worst_quad


def test_equals_independent_quadrature():
    """Tolerance 1e-8 relative (|f - f_ref| / |f_ref|) over 1200 random states, e < 0.9.

    The closed form and the quadrature are the same integral, so only rounding separates them
    (measured ~1e-13; the reference itself is converged to 1e-13). States mix general velocities
    (1e-3 .. 10), near half-speed whirl (|w| down to 1e-8, where the force is tiny but its relative
    accuracy must hold), large squeeze (radial speed up to 20) and rest.
    """
    rng = np.random.default_rng(20240611)
    x, y, dx, dy = random_states(rng, 1200)
    fx, fy = capone_force(x, y, dx, dy)
    worst = 0.0
    for i in range(x.size):
        ref = reference_force(x[i], y[i], dx[i], dy[i])
        worst = max(worst, math.hypot(fx[i] - ref[0], fy[i] - ref[1]) / np.linalg.norm(ref))
    assert worst <= 1e-8, worst


# -------------------------------------------------------------------------------------------------
# 3. Jacobian
# -------------------------------------------------------------------------------------------------


def test_jacobian_against_central_differences():
    """Tolerance 1e-6 relative to the largest entry of J, step h = 1e-6.

    Central differences err by ``h**2 f'''/6`` (truncation) plus ``~eps |f| / h`` (rounding,
    ~2e-10 |f|). Derivatives grow like 1/D per order (D = 1 - e^2 >= 0.19 here) and like 1/|w|
    near half-speed whirl, so states keep |w| >= 0.05; both error terms are then below ~1e-8
    (measured ~2e-8), and a wrong partial (e.g. a sign or a missing chain-rule term) is O(1).
    """
    rng = np.random.default_rng(3)
    x, y, dx, dy = random_states(rng, 600)
    keep = np.hypot(x - 2 * dy, y + 2 * dx) >= 0.05
    states = np.stack([x, y, dx, dy], axis=1)[keep]
    assert len(states) > 300
    h = 1e-6
    worst = 0.0
    for s in states:
        _, J = capone_jacobian(*s)
        Jfd = np.empty((2, 4))
        for k in range(4):
            sp, sm = s.copy(), s.copy()
            sp[k] += h
            sm[k] -= h
            Jfd[:, k] = (np.array(capone_force(*sp)) - np.array(capone_force(*sm))) / (2 * h)
        worst = max(worst, np.abs(J - Jfd).max() / np.abs(J).max())
    assert worst <= 1e-6, worst


def test_jacobian_against_differentiated_quadrature():
    """Tolerance 1e-9 relative to the largest entry: the reference differentiates the pressure
    integral analytically under the integral sign, so only quadrature rounding (~1e-13) remains;
    this catches errors far below what finite differences can resolve, including near half-speed
    whirl (|w| down to 1e-8) where finite differences cannot be used."""
    rng = np.random.default_rng(5)
    x, y, dx, dy = random_states(rng, 600)
    _, J = capone_jacobian(x, y, dx, dy)
    worst = 0.0
    for i in range(x.size):
        ref = reference_jacobian(x[i], y[i], dx[i], dy[i])
        worst = max(worst, np.abs(J[i] - ref).max() / np.abs(ref).max())
    assert worst <= 1e-9, worst


# -------------------------------------------------------------------------------------------------
# 4. Linear coefficients at the static equilibrium: Friswell et al. (2010), Sect. 5.5
# -------------------------------------------------------------------------------------------------


def test_polar_forces_match_quadrature():
    """The classical polar forces used below are checked first (tolerance 1e-10, rounding only).

    With e' = 0 the dynamic pi film of Capone and the fixed pi film coincide, so the polar forces
    equal capone_force; with e' != 0 they integrate the fixed half ``t - psi in (pi, 2 pi)``,
    which the test integrates too.
    """
    t, w = gauss(400)
    worst = 0.0
    for e in (0.1, 0.4, 0.7, 0.9):
        for psi in (0.0, 1.0, 4.0):
            er = np.array([math.cos(psi), math.sin(psi)])
            et = np.array([-math.sin(psi), math.cos(psi)])
            for de, dphi in ((0.0, 0.0), (0.0, 0.3), (0.0, -0.7), (0.2, 0.1), (-0.5, 0.3)):
                vel = de * er + e * dphi * et
                fr, ft = polar_forces(e, de, dphi)
                ref = fr * er + ft * et
                X, Y = e * er[0] - 2 * vel[1], e * er[1] + 2 * vel[0]
                lo, hi = psi + PI, psi + 2 * PI
                th = 0.5 * (hi - lo) * t + 0.5 * (hi + lo)
                ww = 0.5 * (hi - lo) * w
                c, s = np.cos(th), np.sin(th)
                p = (Y * c - X * s) / (1 - e * er[0] * c - e * er[1] * s) ** 3
                fixed = np.array([-2 * np.sum(ww * p * c), -2 * np.sum(ww * p * s)])
                worst = max(worst, np.linalg.norm(fixed - ref) / np.linalg.norm(ref))
                if de == 0.0:
                    f = np.array(capone_force(e * er[0], e * er[1], vel[0], vel[1]))
                    worst = max(worst, np.linalg.norm(f - ref) / np.linalg.norm(ref))
    assert worst <= 1e-10, worst


@pytest.mark.parametrize("load_angle", [-PI / 2, 0.7])
def test_linear_coefficients_equal_friswell_short_bearing(load_angle):
    """Tolerance 1e-9 relative to the largest entry of each matrix, e = 0.1 .. 0.9.

    All three are closed forms of the same linearisation (Friswell's ``K = (F/c) a``,
    ``C = (F/(c omega)) b``, so ``k = |f| a``, ``c = |f| b`` over sigma; the hand-differentiated
    polar forces; capone's Jacobian at ``ocvirk_equilibrium``), so the error is rounding plus the
    equilibrium's e (~1e-16): measured ~2e-15 (stricter than the 1e-6 first asked for).
    Entry-wise relative errors are not used because a_uv changes sign near e = 0.66.

    Frame (found by trying the candidates): Friswell's v axis lies along the load line, u across
    it, and u -> v is the sense of rotation; for gravity (u, v) = (x, y). (Coefficient matrices
    cannot tell (u, v) from (-u, -v); the mirrored or swapped frames fail, checked below.) The
    bearing force is ``-K q - C q'``, as in capone's ``k = -df/dq``.
    """
    v_hat = -np.array([math.cos(load_angle), math.sin(load_angle)])
    u_hat = np.array([v_hat[1], -v_hat[0]])
    Q = np.stack([u_hat, v_hat], axis=1)  # columns: u, v in (x, y)
    worst = 0.0
    for e in np.linspace(0.1, 0.9, 9):
        W = e / (1 - e**2) ** 2 * math.sqrt(16 * e**2 + PI**2 * (1 - e**2))
        x, y = ocvirk_equilibrium(W, load_angle)
        assert math.hypot(x, y) == pytest.approx(e, rel=1e-14)
        k, c = linear_coefficients(x, y)
        k_uv, c_uv = Q.T @ k @ Q, Q.T @ c @ Q
        a, b = friswell_coefficients(e)
        # polar (radial, tangential) frame -> (x, y)
        psi = math.atan2(y, x)
        P = np.array([[math.cos(psi), -math.sin(psi)], [math.sin(psi), math.cos(psi)]])
        kp, cp = polar_coefficients(e)
        kp_uv, cp_uv = Q.T @ P @ kp @ P.T @ Q, Q.T @ P @ cp @ P.T @ Q
        for got, ref in ((k_uv, W * a), (c_uv, W * b), (kp_uv, W * a), (cp_uv, W * b)):
            worst = max(worst, np.abs(got - ref).max() / np.abs(ref).max())
        for M in (np.stack([-u_hat, v_hat], axis=1), np.stack([v_hat, u_hat], axis=1)):
            # the mirrored and the swapped frames do not match: the test does pin the frame down
            assert np.abs(M.T @ k @ M - W * a).max() > 0.1 * np.abs(W * a).max()
    assert worst <= 1e-9, worst


def test_linear_coefficients_dimensional_and_centre():
    """At the centre (e -> 0 limit of the static coefficients): k = [[0, pi], [-pi, 0]], c = 2 pi I
    to rounding (1e-14). Friswell's e -> 0 limits of ``|f| a`` and ``|f| b`` (|f| ~ pi e) give
    the same; at e = 1e-4 they agree to O(e) = 1e-4 (checked at 1e-3)."""
    k, c = linear_coefficients(0.0, 0.0)
    np.testing.assert_allclose(k, [[0, PI], [-PI, 0]], rtol=0, atol=1e-14)
    np.testing.assert_allclose(c, [[2 * PI, 0], [0, 2 * PI]], rtol=0, atol=1e-14)
    e = 1e-4
    W = e / (1 - e**2) ** 2 * math.sqrt(16 * e**2 + PI**2 * (1 - e**2))
    a, b = friswell_coefficients(e)
    np.testing.assert_allclose(W * a, [[0, PI], [-PI, 0]], rtol=0, atol=1e-3)
    np.testing.assert_allclose(W * b, [[2 * PI, 0], [0, 2 * PI]], rtol=0, atol=1e-3)


# -------------------------------------------------------------------------------------------------
# 5. Isotropy
# -------------------------------------------------------------------------------------------------


def test_rotating_the_state_rotates_the_force():
    """Tolerance 1e-12 relative to |f| (1e-11 relative to max|J| for the Jacobian): the bearing is
    round, so only rounding of the rotated inputs (a few ulp, amplified by derivatives ~ 1/D^2 <= 30
    at e <= 0.9) separates the two sides."""
    rng = np.random.default_rng(11)
    x, y, dx, dy = random_states(rng, 500)
    keep = np.hypot(x - 2 * dy, y + 2 * dx) >= 1e-3  # near w = 0 the force itself is ~|w|
    worst_f = worst_j = 0.0
    for s in np.stack([x, y, dx, dy], axis=1)[keep]:
        R = rot(rng.uniform(0, 2 * PI))
        p, v = R @ s[:2], R @ s[2:]
        f0, J0 = capone_jacobian(*s)
        f1, J1 = capone_jacobian(p[0], p[1], v[0], v[1])
        worst_f = max(worst_f, np.linalg.norm(f1 - R @ f0) / np.linalg.norm(f0))
        Jrot = R @ J0 @ np.kron(np.eye(2), R.T)
        worst_j = max(worst_j, np.abs(J1 - Jrot).max() / np.abs(J0).max())
    assert worst_f <= 1e-12, worst_f
    assert worst_j <= 1e-11, worst_j


# -------------------------------------------------------------------------------------------------
# 6. Robustness
# -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("x", [0.4, -0.4])
def test_continuous_across_Y_zero_where_printed_alpha_jumps(x):
    """Across Y = y + 2x' = 0 (both signs of X) the force moves by at most |J| * step (tolerance
    1e-8 |f| for a 1e-10 step), and away from Y = 0 it equals minus the printed Eq. (8) (1e-12).
    At Y = 0 with X > 0 the printed sign(0) = 0 makes alpha = 0 instead of pi: the printed value
    is then off by O(|f|); with X < 0 it happens to be right."""
    y, dy = 0.1, 0.05
    dx0 = -y / 2  # Y = y + 2 dx = 0 exactly
    assert y + 2 * dx0 == 0.0
    step = 1e-10
    f_minus, f_0, f_plus = (np.array(capone_force(x, y, dx0 + d, dy)) for d in (-step, 0, step))
    scale = np.linalg.norm(f_0)
    assert np.linalg.norm(f_plus - f_0) <= 1e-8 * scale
    assert np.linalg.norm(f_minus - f_0) <= 1e-8 * scale
    ref = reference_force(x, y, dx0, dy)
    assert np.linalg.norm(f_0 - ref) <= 1e-12 * scale
    for d in (-1e-3, 1e-3):
        printed = printed_eq8(x, y, dx0 + d, dy)
        ours = np.array(capone_force(x, y, dx0 + d, dy))
        assert np.linalg.norm(ours + printed) <= 1e-12 * np.linalg.norm(ours)
    printed_at_0 = printed_eq8(x, y, dx0, dy)
    X = x - 2 * dy
    if X > 0:
        assert np.linalg.norm(f_0 + printed_at_0) > 0.5 * scale  # the printed formula jumps
    else:
        assert np.linalg.norm(f_0 + printed_at_0) <= 1e-12 * scale


def test_journal_at_rest_on_x_axis_printed_gives_wrong_force():
    """The commonest case of the Y = 0 defect: at rest at (e, 0) the printed Eqs. (8)-(12) do not
    give +-Ocvirk, while ours does (test 1). Difference required: > 10% of |f|."""
    e = 0.5
    ocvirk = np.array([-4 * e**2 / (1 - e**2) ** 2, PI * e / (1 - e**2) ** 1.5])
    printed = printed_eq8(e, 0.0, 0.0, 0.0)
    assert np.linalg.norm(-printed - ocvirk) > 0.1 * np.linalg.norm(ocvirk)
    assert np.linalg.norm(printed - ocvirk) > 0.1 * np.linalg.norm(ocvirk)
    np.testing.assert_allclose(capone_force(e, 0.0, 0.0, 0.0), ocvirk, rtol=1e-13)


@pytest.mark.parametrize("Ysign", [1.0, -1.0])
def test_X_zero_is_regular(Ysign):
    """X = x - 2y' = 0 (a division by zero in the printed alpha): the force is finite, equals the
    quadrature (1e-12) and is continuous across it (1e-8 |f| for a 1e-10 step)."""
    x, dy0 = 0.2, 0.1
    assert x - 2 * dy0 == 0.0
    y, dx = 0.3, Ysign * 0.4
    fs = [np.array(capone_force(x, y, dx, dy0 + d)) for d in (-1e-10, 0.0, 1e-10)]
    scale = np.linalg.norm(fs[1])
    assert np.all(np.isfinite(fs))
    assert np.linalg.norm(fs[1] - reference_force(x, y, dx, dy0)) <= 1e-12 * scale
    assert max(np.linalg.norm(fs[0] - fs[1]), np.linalg.norm(fs[2] - fs[1])) <= 1e-8 * scale
    _, J = capone_jacobian(x, y, dx, dy0)
    np.testing.assert_allclose(J, reference_jacobian(x, y, dx, dy0), rtol=0,
                               atol=1e-10 * np.abs(J).max())


@pytest.mark.parametrize("pos", [(0.0, 0.0), (0.3, -0.5), (-0.7, 0.2), (0.05, 0.85)])
def test_half_speed_whirl(pos):
    """w = 0 (x' = -y/2, y' = x/2): exactly zero force, and a finite Jacobian equal to the
    average of the directional Jacobians (their limits as |w| -> 0) over 256 directions of w,
    tolerance 1e-9 relative. Along a direction J is exactly affine in |w| (only the |w| dg/dx
    term depends on it), so the limit is extrapolated from |w| = 1e-3 and 2e-3 to rounding; the
    trapezoid rule on this smooth periodic function is spectrally accurate. Near w = 0 the force
    is a cone: f(s w) = s f(w) for s > 0 (1e-8, limited by forming w = x - 2y' from O(1) terms)."""
    x, y = pos
    dx, dy = -y / 2, x / 2
    assert x - 2 * dy == 0.0 and y + 2 * dx == 0.0
    fx, fy = capone_force(x, y, dx, dy)
    assert fx == 0.0 and fy == 0.0
    f, J = capone_jacobian(x, y, dx, dy)
    assert np.all(f == 0.0) and np.all(np.isfinite(J))
    beta = np.linspace(0, 2 * PI, 256, endpoint=False)
    r1, r2 = 1e-3, 2e-3
    _, J1 = capone_jacobian(x, y, (r1 * np.sin(beta) - y) / 2, (x - r1 * np.cos(beta)) / 2)
    _, J2 = capone_jacobian(x, y, (r2 * np.sin(beta) - y) / 2, (x - r2 * np.cos(beta)) / 2)
    Jd = (r2 * J1 - r1 * J2) / (r2 - r1)
    assert np.abs(Jd.mean(axis=0) - J).max() <= 1e-9 * np.abs(J).max()
    if pos != (0.0, 0.0):
        # directional Jacobians differ from their average: no derivative at w = 0 (at the centre
        # the force is linear in w, f = pi (-Y, X), and the cone degenerates to a plane)
        assert np.abs(Jd - J).max() > 0.1 * np.abs(J).max()
    else:
        assert np.abs(Jd - J).max() <= 1e-9 * np.abs(J).max()
    w0 = np.array([0.3, -0.2])
    f1 = np.array(capone_force(x, y, (w0[1] - y) / 2, (x - w0[0]) / 2))
    for s in (1e-2, 1e-4, 1e-6):
        fs = np.array(capone_force(x, y, (s * w0[1] - y) / 2, (x - s * w0[0]) / 2))
        assert np.linalg.norm(fs - s * f1) <= 1e-8 * s * np.linalg.norm(f1)


@pytest.mark.parametrize("dy", [-5e-301, -5e-161, 5e-201, 5e-324, -5e-324, -5e-151])
def test_tiny_w_is_finite(dy):
    """|w| so small that X**2 underflows or is subnormal: no NaN or inf in f or J, from the API
    and the kernel; |f| <= 10 |w|."""
    X = -2 * dy
    s = (0.0, 0.3, -0.15, dy)  # X = 0 - 2 dy and Y = 0.3 + 2 dx = 0, both exact
    assert s[0] - 2 * s[3] == X and s[1] + 2 * s[2] == 0.0
    f, J = capone_jacobian(*s)
    k = capone_scalar_jac(*s)
    assert np.all(np.isfinite(f)) and np.all(np.isfinite(J)) and np.all(np.isfinite(k))
    assert np.abs(f).max() <= 10 * abs(X)


@pytest.mark.parametrize(
    "x, y, e_reported",
    [(1.2, 0.0, 1.2), (1.0, 0.0, 1.0), (0.6, 0.8, 1.0), ([0.1, 0.99, 0.0], [0.0, 0.3, 0.2], None)],
)
def test_contact_raises(x, y, e_reported):
    """e >= 1 (including e = 1 to rounding, e.g. (0.6, 0.8)) raises ContactError naming the
    eccentricity, from every vectorised function; never NaN or inf."""
    e_max = float(np.max(np.hypot(x, y)))
    for fn in (lambda: capone_force(x, y, 0.1, 0.0), lambda: capone_jacobian(x, y, 0.1, 0.0),
               lambda: linear_coefficients(x, y)):
        with pytest.raises(ContactError) as info:
            fn()
        assert info.value.eccentricity == pytest.approx(e_max, rel=1e-15)
        assert f"{e_max:.6g}" in str(info.value)
        assert info.value.speed_rpm is None and info.value.time_s is None
    if e_reported is not None:
        assert e_max == pytest.approx(e_reported, rel=1e-15)


@pytest.mark.parametrize("bad", ["x", "y", "dx", "dy"])
@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_raises_input_error(bad, value):
    """A NaN or inf anywhere raises InputError naming the argument (not ContactError, even for an
    infinite position)."""
    args = {"x": [0.1, 0.2], "y": 0.1, "dx": 0.0, "dy": 0.3}
    args[bad] = [0.1, value] if bad == "x" else value
    with pytest.raises(InputError, match=rf"\b{bad}\b.*non-finite"):
        capone_force(**args)
    with pytest.raises(InputError, match=rf"\b{bad}\b"):
        capone_jacobian(**args)


def test_bad_types_and_shapes_raise_input_error():
    with pytest.raises(InputError, match="dx"):
        capone_force(0.1, 0.1, "fast", 0.0)
    with pytest.raises(InputError, match="broadcast"):
        capone_force(np.zeros(3), np.zeros(4), 0.0, 0.0)


def test_broadcasting_shapes():
    """Broadcast inputs give the broadcast shape, element by element equal (exactly) to the scalar
    call; scalar inputs give floats."""
    x = np.linspace(-0.3, 0.3, 3)[:, None]
    y = np.linspace(-0.2, 0.4, 4)[None, :]
    dx = 0.05
    dy = np.array([0.0, 0.1, -0.1, 0.3])
    fx, fy = capone_force(x, y, dx, dy)
    assert fx.shape == fy.shape == (3, 4)
    f, J = capone_jacobian(x, y, dx, dy)
    assert f.shape == (3, 4, 2) and J.shape == (3, 4, 2, 4)
    k, c = linear_coefficients(x, y)
    assert k.shape == c.shape == (3, 4, 2, 2)
    for i in range(3):
        for j in range(4):
            s = (float(x[i, 0]), float(y[0, j]), dx, float(dy[j]))
            gx, gy = capone_force(*s)
            assert isinstance(gx, float) and (gx, gy) == (fx[i, j], fy[i, j])
            f1, J1 = capone_jacobian(*s)
            assert f1.shape == (2,) and J1.shape == (2, 4)
            assert np.array_equal(f1, f[i, j]) and np.array_equal(J1, J[i, j])
    fx0, fy0 = capone_force(np.zeros((0, 2)), 0.1, 0.0, 0.0)
    assert fx0.shape == fy0.shape == (0, 2)


@numba.njit
def _caller_loop(x, y, dx, dy, out):
    # how the integrator uses the kernels: from inside another njit function
    for i in range(x.size):
        fx, fy = capone_scalar(x[i], y[i], dx[i], dy[i])
        r = capone_scalar_jac(x[i], y[i], dx[i], dy[i])
        out[i, 0] = fx
        out[i, 1] = fy
        for k in range(10):
            out[i, 2 + k] = r[k]


def test_numba_kernels_match_vectorised_api():
    """The kernels, called from Python and from another njit function, agree with the vectorised
    API, and the force-only kernel with the force of the force+Jacobian kernel (w = 0 included),
    to 1e-14 relative. They are the same compiled functions with fastmath off and are
    bit-identical here; the 1e-14 only leaves room for a compiler that contracts to FMA when it
    inlines a kernel into a caller."""
    rng = np.random.default_rng(13)
    x, y, dx, dy = random_states(rng, 2000)
    x[:5], y[:5] = 0.3, -0.2
    dx[:5], dy[:5] = 0.1, 0.15  # w = 0
    fx, fy = capone_force(x, y, dx, dy)
    f, J = capone_jacobian(x, y, dx, dy)
    api = np.concatenate([np.stack([fx, fy], axis=1), f, J.reshape(-1, 8)], axis=1)
    out = np.empty((x.size, 12))
    _caller_loop(x, y, dx, dy, out)
    py = np.array([[*capone_scalar(*s), *capone_scalar_jac(*s)] for s in zip(x, y, dx, dy,
                                                                              strict=True)])
    scale = np.abs(api).max(axis=1, keepdims=True)
    assert np.abs(out - api).max(axis=None, initial=0.0) <= 1e-14 * scale.max()
    assert np.all(np.abs(out - api) <= 1e-14 * scale)
    assert np.all(np.abs(py - api) <= 1e-14 * scale)
    assert np.all(np.abs(out[:, :2] - out[:, 2:4]) <= 1e-14 * scale)


@pytest.mark.parametrize("state", [(1.0, 0.0, 0.0, 0.1), (1.2, 0.0, 0.0, 0.1), (1.0, 0.0, 0.5, 0.5),
                                   (0.6, 0.8, 0.0, 0.0)])
def test_kernels_never_raise(state):
    """Outside the bearing the kernels return non-finite numbers instead of raising (the
    integrator checks e < 1 itself; an exception inside an njit loop would be costly and would
    lose the context). Division by zero must not raise ZeroDivisionError."""
    out = np.empty((1, 12))
    _caller_loop(*(np.array([v]) for v in state), out)
    assert not np.all(np.isfinite(out[0, 2:]))
    assert not np.all(np.isfinite(capone_scalar(*state)))


# -------------------------------------------------------------------------------------------------
# Scale and static equilibrium
# -------------------------------------------------------------------------------------------------


def test_sigma_is_eq7():
    """Eq. (7) as printed equals eta omega R L^3/(4c^2) (rounding, 1e-14); sigma_of reads the
    JournalBearing; bad arguments raise InputError."""
    eta, omega, D, L, c = 0.04, 2 * PI * 50, 0.025, 0.010, 0.3e-3
    printed = eta * omega * (D / 2) * L * (D / (2 * c)) ** 2 * (L / D) ** 2
    assert sigma(eta, omega, D, L, c) == pytest.approx(printed, rel=1e-14)
    jb = JournalBearing(node=5, diameter=D, length=L, clearance=c, viscosity=eta)
    assert sigma_of(jb, omega) == sigma(eta, omega, D, L, c)
    assert sigma(eta, 0.0, D, L, c) == 0.0
    for bad in ((-1, omega, D, L, c), (eta, -1.0, D, L, c), (eta, omega, 0.0, L, c),
                (eta, omega, D, math.nan, c), (eta, omega, D, L, math.inf)):
        with pytest.raises(InputError):
            sigma(*bad)


@pytest.mark.parametrize("load_angle", [-PI / 2, 0.0, 2.5])
def test_ocvirk_equilibrium_balances_the_load(load_angle):
    """The static force at the returned position is minus the load (1e-12 relative: e is solved
    to ~1e-16 and the force's sensitivity d ln f/d ln e stays below ~1e3 for loads <= 1e4); the
    journal is turned from the load line by the attitude angle in (0, pi/2) in the sense of
    rotation, and e grows with the load."""
    prev = 0.0
    lhat = np.array([math.cos(load_angle), math.sin(load_angle)])
    for W in (1e-3, 0.1, 1.0, 3.0, 30.0, 1e3, 1e4):
        x, y = ocvirk_equilibrium(W, load_angle)
        f = np.array(capone_force(x, y, 0.0, 0.0))
        assert np.linalg.norm(f + W * lhat) <= 1e-12 * W
        e = math.hypot(x, y)
        assert prev < e < 1
        prev = e
        turn = (math.atan2(y, x) - load_angle) % (2 * PI)  # from the load line, counter-clockwise
        assert 0 < turn < PI / 2
        assert turn == pytest.approx(math.atan2(PI * math.sqrt(1 - e * e), 4 * e), abs=1e-13)
    assert ocvirk_equilibrium(0.0) == (0.0, 0.0)
    # light gravity load: the journal moves along +x, perpendicular to the load
    x, y = ocvirk_equilibrium(1e-6)
    assert x > 0 and abs(y) < 1e-3 * x


def test_ocvirk_equilibrium_rejects_bad_loads():
    for bad in (-1.0, math.nan, math.inf, 1e40):
        with pytest.raises(InputError, match="load_over_sigma"):
            ocvirk_equilibrium(bad)
    with pytest.raises(InputError, match="load_angle"):
        ocvirk_equilibrium(1.0, math.nan)
