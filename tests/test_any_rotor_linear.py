"""Issue #14's acceptance for the linear and static analyses on any rotor: any number of oil films, full 2x2 and
tabulated linear bearings, static loads. Each test checks against something that does not come from the code path
it tests: a chart of the rigid rotor on one bearing (two methods), Ocvirk's closed-form equilibrium, a closed form
of the cross-coupled rigid rotor, a constant-coefficient model, the eigenvalues on either side of a threshold.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import rotorlib as rl
from rotorlib.bearings.short import _ocvirk_load, ocvirk_equilibrium, sigma_of
from rotorlib.errors import ContactError, InputError
from rotorlib.film_coefficients import bearing_coefficients, short_bearing_coefficients
from rotorlib.modal import damped_critical_speeds, modal
from rotorlib.response import unbalance_response
from rotorlib.stability import (
    eigenvalues,
    linear_stability,
    lund_threshold,
    rigid_rotor_threshold,
    stability_map,
    threshold_speed,
)
from rotorlib.statics import static_equilibrium

JEFFCOTT = rl.load_rotor("data/jeffcott_two_journals.toml")

# a rigid symmetric rotor through the general path: a short, thick (rigid) massless shaft of two sections, a central
# mass and two light journals; its shaft is ~1e5 times stiffer than a film, its tilt modes far stiffer than its
# cylindrical whirl (Jd of the centre << M a^2), so only the cylindrical whirl of the chart can go unstable
D, L, CLEAR, G = 0.05, 0.02, 50e-6, 9.81
M_CENTRE, M_JOURNAL = 20.0, 1e-3
SECTION = {"length": 0.1, "outer_diameter": 0.2, "E": 2.1e11, "G": 8.1e10, "density": 0.0}
POINTS = [{"node": 1, "mass": M_JOURNAL, "Jd": 1e-6}, {"node": 2, "mass": M_CENTRE, "Jd": 0.01, "Jp": 0.005},
          {"node": 3, "mass": M_JOURNAL, "Jd": 1e-6}]


def rigid_rotor(bearing: dict, name: str = "rigid rotor", gravity: float = G) -> rl.Rotor:
    """The rigid symmetric rotor with ``bearing`` (a [[bearings]] entry without node) at both ends."""
    return rl.rotor_from_dict({
        "rotor": {"name": name, "gravity": gravity},
        "sections": [SECTION, SECTION],
        "points": POINTS,
        "bearings": [{"node": 1, "label": "A", **bearing}, {"node": 3, "label": "B", **bearing}],
    })


# ------------------------------------------------------------------------------ a. rigid rotor, two short films


@pytest.mark.parametrize("e", [0.1, 0.3, 0.5, 0.7])
def test_rigid_rotor_on_two_films_reproduces_the_chart(e):
    """The dimensionless threshold omega_th sqrt(c/g) of the general rotor equals the rigid-rotor chart at e.

    The viscosity is chosen so that the chart's threshold speed puts the journals at e (the short bearing's load
    number at rest: sigma / W = 1 / |f(e)|); threshold_speed then finds the root on the whole rotor, both films
    linearised at their common equilibrium. Tolerance 1 % (the issue's); measured 1.6e-5 .. 3.9e-5: the shaft's
    flexibility (film stiffness / shaft stiffness ~ 1e-5) and the journal masses. Both the root-finding chart
    (rigid_rotor_threshold, notebook 09's) and Lund's closed form (with the closed-form coefficients) are compared.
    """
    sb_chart, nu_chart = rigid_rotor_threshold(e)
    keq, nu2 = lund_threshold(*short_bearing_coefficients(e))
    sb_lund = math.sqrt(keq / nu2)
    W = (M_CENTRE + 2 * M_JOURNAL) * G / 2
    omega = sb_chart * math.sqrt(G / CLEAR)
    viscosity = W / _ocvirk_load(e) / (omega * (D / 2) * L**3 / (4 * CLEAR**2))
    rotor = rigid_rotor({"model": "short", "diameter": D, "length": L, "clearance": CLEAR, "viscosity": viscosity})
    rpm = omega * 30 / math.pi
    th = threshold_speed(rotor, (0.3 * rpm, 3 * rpm), cache=False)
    sb = th.speed_rpm * math.pi / 30 * math.sqrt(CLEAR / G)
    print(f"\ne = {e}: omega_th sqrt(c/g) = {sb:.5f}, chart {sb_chart:.5f} ({sb / sb_chart - 1:+.2e}), Lund "
          f"{sb_lund:.5f} ({sb / sb_lund - 1:+.2e}); whirl ratio {th.whirl_ratio:.4f}, chart {nu_chart:.4f}; "
          f"e at threshold {th.eccentricities}")
    assert sb == pytest.approx(sb_chart, rel=0.01) and sb == pytest.approx(sb_lund, rel=0.01)
    assert th.whirl_ratio == pytest.approx(nu_chart, rel=0.01) and th.whirl == "FW"
    np.testing.assert_allclose(th.eccentricities, e, rtol=1e-3)  # the threshold lies where the chart's e is


# ------------------------------------------------------------------------------------ b. the Jeffcott rotor


def test_jeffcott_eccentricities_are_sommerfelds_for_half_the_weight_each():
    """Both journals sit where Ocvirk's closed form puts a short bearing carrying half the weight.

    Half the weight: the total mass (54 kg: 2 + 50 + 2, massless shaft) times g, halved (264.87 N), computed from
    the description. On two supports the shaft's statics is determinate (S = 0), so the condensed problem is each
    film alone under its load: tolerance 1e-9 (Newton converges to 1e-14 in z; brentq's Ocvirk root to 1e-16).
    """
    half = sum(p.mass for p in JEFFCOTT.points) * JEFFCOTT.gravity / 2
    assert half == pytest.approx(54 * 9.81 / 2, rel=1e-12)
    for speed in (1000.0, 3000.0, 4321.0, 8000.0):
        eq = static_equilibrium(JEFFCOTT, speed)
        sig = sigma_of(JEFFCOTT.journals[0], speed * np.pi / 30)
        x, y = ocvirk_equilibrium(half / sig)
        c = JEFFCOTT.journals[0].clearance
        np.testing.assert_allclose(eq.eccentricities, math.hypot(x, y), rtol=1e-9)
        np.testing.assert_allclose(eq.positions / c, [[x, y], [x, y]], rtol=0, atol=1e-9)
        np.testing.assert_allclose(eq.loads_n, [[0.0, -half]] * 2, rtol=0, atol=1e-9 * half)
        assert eq.names == ("A", "B") and eq.nodes == (1, 3)
    with pytest.raises(InputError, match="per-film arrays"):
        _ = eq.eccentricity  # two films: the one-film field says where to look instead


def test_jeffcott_threshold_whirl_is_the_mode_crossing_zero():
    """threshold_speed on the Jeffcott rotor, both films linearised at each speed; its whirl frequency is the
    imaginary part of the eigenvalue whose real part crosses zero there.

    Measured 4,321 rev/min, whirl 36.86 Hz (ratio 0.512, FW), near twice the first damped critical speed
    (2,310 rev/min, the disc's forward mode): the issue's "about 4,370 rev/min, twice the first critical speed".
    Checked: 1 rev/min on either side, the eigenvalue nearest to i 2 pi whirl_hz has a negative (below) and a
    positive (above) real part, and its frequency is within 1e-3 of whirl_hz (the eigenvalue moves ~1e-5 per rev/min);
    every other eigenvalue stays in the left half-plane above (only one crosses). The band between 3,000 and
    6,000 rev/min holds the threshold within 3 % of the issue's 4,370.
    """
    th = threshold_speed(JEFFCOTT, (300.0, 20000.0), cache=False)
    crit = damped_critical_speeds(JEFFCOTT, (500.0, 6000.0))
    print(f"\nJeffcott: threshold {th.speed_rpm:.1f} rev/min, whirl {th.whirl_hz:.3f} Hz ({th.whirl}), ratio "
          f"{th.whirl_ratio:.4f}, e = {th.eccentricities}; damped critical speeds "
          f"{[(round(c.speed_rpm, 1), c.mode, round(c.damping_ratio, 4)) for c in crit]}")
    assert th.speed_rpm == pytest.approx(4370.0, rel=0.03) and th.whirl == "FW"
    assert len(crit) == 1 and th.speed_rpm / crit[0].speed_rpm == pytest.approx(2.0, rel=0.1)
    target = 2j * np.pi * th.whirl_hz
    for ds, sign in ((-1.0, -1), (1.0, 1)):
        lam = eigenvalues(JEFFCOTT, th.speed_rpm + ds)
        i = int(np.argmin(np.abs(lam - target)))
        assert np.sign(lam[i].real) == sign
        assert lam[i].imag / (2 * np.pi) == pytest.approx(th.whirl_hz, rel=1e-3)
        if sign > 0:
            others = np.delete(lam, [i, int(np.argmin(np.abs(lam - np.conj(target))))])
            assert np.all(others.real < 0)
    # the reported whirl frequency is also linear_stability's least stable eigenvalue at the root
    ls = linear_stability(JEFFCOTT, th.speed_rpm)
    assert ls.least_stable.imag / (2 * np.pi) == pytest.approx(th.whirl_hz, rel=1e-9)


def test_jeffcott_symmetric_unbalance_gives_the_same_response_at_both_journals():
    """The central unbalance of a symmetric rotor drives both journals alike (linear response, films linearised):
    1e-9 relative to the largest journal amplitude (the two films' coefficients agree to round-off)."""
    r = unbalance_response(JEFFCOTT, np.arange(1000.0, 6001.0, 250.0), ["x1", "y1", "x3", "y3"])
    scale = np.abs(r.Q).max()
    np.testing.assert_allclose(r.Q[:, :2], r.Q[:, 2:], rtol=0, atol=1e-9 * scale)


def test_jeffcott_modal_campbell_and_coefficients_take_the_films_linearised():
    """No stand-in on the Jeffcott rotor: modal's default linearises both films at each speed and gives the modes
    of linear_stability (1e-12: the same matrices); each film's coefficients are those of the same equilibrium and
    equal for A and B (1e-9); the stability map keeps one eccentricity column per film."""
    for s in (2000.0, 5000.0):
        r = modal(JEFFCOTT, s)
        ls = linear_stability(JEFFCOTT, s)
        np.testing.assert_allclose(r.eigenvalues, ls.modes.eigenvalues, rtol=1e-12)
        assert r.whirl == ls.modes.whirl and {"FW", "BW"} <= set(r.whirl)
    a, b = (bearing_coefficients(JEFFCOTT, [2000.0, 5000.0], which=w) for w in ("A", "B"))
    np.testing.assert_allclose(a.K, b.K, rtol=1e-9)
    np.testing.assert_allclose(a.C, b.C, rtol=1e-9)
    k_cf, _ = a.closed_form()
    np.testing.assert_allclose(a.k_load, k_cf, rtol=0, atol=1e-9 * np.abs(k_cf).max())
    with pytest.raises(InputError, match="which = None with 2 oil films"):
        bearing_coefficients(JEFFCOTT, [2000.0])
    sm = stability_map(JEFFCOTT, [2000.0, 5000.0], n_modes=4, cache=False)
    assert sm.eccentricities.shape == (2, 2) and sm.names == ("A", "B")
    assert sm.growth_rate[0] < 0 < sm.growth_rate[1]
    with pytest.raises(InputError, match="speeds > 0"):
        modal(JEFFCOTT, 0.0)
    with pytest.raises(InputError, match="speeds > 0"):
        rl.campbell(JEFFCOTT, [0.0, 1000.0])


# ------------------------------------------------------------------------ c. cross-coupled linear bearings


def test_cross_coupled_bearings_go_unstable_where_the_closed_form_says():
    """A rigid rotor of mass M on two bearings, each K = [[k, q], [-q, k]], C = c I, whirls cylindrically as
    ``M z'' + 2 c z' + 2 (k - i q) z = 0`` (z = x + i y: the follower force of q turns with the whirl). A root
    ``z ~ exp(i w t)`` on the imaginary axis needs ``w^2 = 2 k / M`` and ``q = c w``: the forward mode goes unstable
    once ``q > c omega_n``, whirling at omega_n. With q tabulated in proportion to speed (0.02 q1 at 100 rev/min ..
    q1 at 20,000, linear interpolation exact), the threshold is ``20,000 c omega_n / q1`` rev/min.

    Tolerance 1e-3 on speed and whirl frequency (measured 1e-5: the shaft is 1e5 times stiffer than a bearing, the
    journal masses add 1e-4 of M to the closed form's M, counted in); the tilt mode (Jd << M a^2) and the journals'
    local modes need far more q, and a q of the other sign (a backward-driving coupling) never destabilises the
    forward mode below the same speed.
    """
    k, c, q1 = 1e6, 500.0, 4e5
    speeds = [100.0, 20000.0]
    brg = {"kxx": [k, k], "kyy": [k, k], "kxy": [q1 * 100 / 20000, q1], "kyx": [-q1 * 100 / 20000, -q1],
           "cxx": [c, c], "cyy": [c, c], "speeds_rpm": speeds}
    rotor = rigid_rotor(brg, "rigid rotor on cross-coupled bearings")
    M = M_CENTRE + 2 * M_JOURNAL
    wn = math.sqrt(2 * k / M)
    expected = 20000 * c * wn / q1
    th = threshold_speed(rotor, (300.0, 20000.0), cache=False)
    print(f"\ncross-coupled: threshold {th.speed_rpm:.2f} rev/min (closed form {expected:.2f}), whirl "
          f"{th.whirl_hz:.4f} Hz (omega_n {wn / 2 / np.pi:.4f} Hz)")
    assert th.speed_rpm == pytest.approx(expected, rel=1e-3)
    assert th.whirl_hz == pytest.approx(wn / (2 * np.pi), rel=1e-3) and th.whirl == "FW"
    assert th.eccentricities == () and th.names == ()
    # a stronger damper moves the threshold in proportion (closed form), a weaker coupling out of the range
    th2 = threshold_speed(rigid_rotor({**brg, "cxx": [1.5 * c] * 2, "cyy": [1.5 * c] * 2}), (300.0, 20000.0),
                          cache=False)
    assert th2.speed_rpm == pytest.approx(1.5 * expected, rel=1e-3)
    weak = {**brg, "kxy": [v / 3 for v in brg["kxy"]], "kyx": [v / 3 for v in brg["kyx"]]}
    assert threshold_speed(rigid_rotor(weak), (300.0, 20000.0), cache=False) is None


# ---------------------------------------------------------------------------------- d. tabulated bearings


def test_tabulated_bearing_equals_the_constant_bearing_of_its_interpolated_values():
    """At a speed inside its table, a tabulated bearing gives the same linear model as a constant bearing with the
    coefficients interpolated there: modes, threshold search matrices and unbalance response agree to 1e-12 (the
    same matrices, assembled in another order); outside the table every analysis refuses the speed."""
    table = {"kxx": [1e6, 2e6, 4e6], "kyy": [1.5e6, 2.5e6, 3e6], "kxy": [1e5, -2e5, 3e5], "kyx": [0.0, 4e5, -1e5],
             "cxx": [300.0, 500.0, 900.0], "cyy": [400.0, 600.0, 700.0], "cxy": [10.0, 20.0, 0.0],
             "cyx": [-5.0, 0.0, 5.0], "speeds_rpm": [1000.0, 3000.0, 5000.0]}
    speed = 2500.0
    tab = rigid_rotor(table, "tabulated")
    K, C = tab.bearings[0].coefficients(speed)
    f = (speed - 1000.0) / 2000.0  # linear interpolation between 1,000 and 3,000 rev/min
    for name, (i, j) in zip(("kxx", "kxy", "kyx", "kyy"), ((0, 0), (0, 1), (1, 0), (1, 1)), strict=True):
        assert K[i, j] == pytest.approx(table[name][0] + f * (table[name][1] - table[name][0]), rel=1e-14)
    const = {n: float(K[i, j]) for n, (i, j) in zip(("kxx", "kxy", "kyx", "kyy"), ((0, 0), (0, 1), (1, 0), (1, 1)),
                                                      strict=True)}
    const |= {n: float(C[i, j]) for n, (i, j) in zip(("cxx", "cxy", "cyx", "cyy"), ((0, 0), (0, 1), (1, 0), (1, 1)),
                                                       strict=True)}
    fixed = rigid_rotor(const, "constant")
    a, b = modal(tab, speed), modal(fixed, speed)
    np.testing.assert_allclose(a.eigenvalues, b.eigenvalues, rtol=1e-12)
    np.testing.assert_allclose(eigenvalues(tab, speed), eigenvalues(fixed, speed), rtol=1e-12)
    unb = [{"node": 2, "me": 1e-4, "phase_deg": 30.0}]  # the same unbalance on both
    ta = rl.rotor_from_dict({**_plain(tab, table), "unbalance": unb})
    fa = rl.rotor_from_dict({**_plain(fixed, const), "unbalance": unb})
    np.testing.assert_allclose(unbalance_response(ta, [speed], ["x2", "y2"]).Q,
                               unbalance_response(fa, [speed], ["x2", "y2"]).Q, rtol=1e-12)
    np.testing.assert_allclose(static_equilibrium(tab, speed).q, static_equilibrium(fixed, speed).q, rtol=1e-12)
    for call in (lambda: modal(tab, 6000.0), lambda: eigenvalues(tab, 500.0),
                 lambda: unbalance_response(ta, [2000.0, 5500.0], ["x2"]),
                 lambda: threshold_speed(tab, (300.0, 4000.0), cache=False)):
        with pytest.raises(InputError, match="not extrapolated") as e:
            call()
        assert "\n" not in str(e.value)


def _plain(rotor: rl.Rotor, bearing: dict) -> dict:
    """The rigid rotor's description as a dictionary (to add stations to it)."""
    return {"rotor": {"name": rotor.name, "gravity": rotor.gravity}, "sections": [SECTION, SECTION],
            "points": POINTS, "bearings": [{"node": 1, **bearing}, {"node": 3, **bearing}]}


def test_tabulated_bearing_beside_a_film(rig):
    """The rig with its graphite bearing tabulated (the same coefficients at two speeds) has the rig's threshold:
    journal_matrices adds the table at each speed to the film's linearisation (1e-9 relative; Rayleigh damping is
    dropped from both, since its fit sees only the constant bearings)."""
    bare = rig.replace(damping=None)
    b = bare.bearings[0]
    tab = bare.replace(bearings=(type(b)(node=b.node, kxx=(b.kxx,) * 2, kyy=(b.kyy,) * 2, cxx=(b.cxx,) * 2,
                                         cyy=(b.cyy,) * 2, kxy=(0.0, 0.0), kyx=(0.0, 0.0), cxy=(0.0, 0.0),
                                         cyx=(0.0, 0.0), speeds_rpm=(300.0, 20000.0)),))
    a = threshold_speed(bare, cache=False)
    t = threshold_speed(tab, cache=False)
    assert t.speed_rpm == pytest.approx(a.speed_rpm, rel=1e-9) and t.whirl_hz == pytest.approx(a.whirl_hz, rel=1e-9)


# ------------------------------------------------------------------------------------------ e. static loads


def _jeffcott_with_loads(loads: list[dict], gravity: float | None = None) -> rl.Rotor:
    import tomllib

    data = tomllib.loads(open("data/jeffcott_two_journals.toml").read())
    if gravity is not None:
        data["rotor"]["gravity"] = gravity
    data["loads"] = loads
    return rl.rotor_from_dict(data)


def test_a_load_cancelling_the_weight_centres_the_journals():
    """Loads equal and opposite to each point's weight leave the films unloaded: e = 0 within 1e-9."""
    g = JEFFCOTT.gravity
    rotor = _jeffcott_with_loads([{"z": z, "fy": m * g} for z, m in ((0.0, 2.0), (0.5, 50.0), (1.0, 2.0))])
    eq = static_equilibrium(rotor, 3000.0)
    assert np.all(eq.eccentricities < 1e-9)
    assert np.all(np.isinf(eq.sommerfelds))


def test_a_load_along_x_moves_the_journals_as_ocvirk_says():
    """Without gravity, a load F along +x at the disc: each film carries F / 2 along +x, and sits at Ocvirk's
    equilibrium for it, turned by the attitude angle from the load line in the sense of rotation (1e-9 of c)."""
    F = 300.0
    rotor = _jeffcott_with_loads([{"z": 0.5, "fx": F}], gravity=0.0)
    for speed in (2000.0, 6000.0):
        eq = static_equilibrium(rotor, speed)
        sig = sigma_of(rotor.journals[0], speed * np.pi / 30)
        x, y = ocvirk_equilibrium(F / 2 / sig, 0.0)
        c = rotor.journals[0].clearance
        np.testing.assert_allclose(eq.positions / c, [[x, y], [x, y]], rtol=0, atol=1e-9)
        np.testing.assert_allclose(eq.loads_n, [[F / 2, 0.0]] * 2, rtol=0, atol=1e-9 * F)
        assert y > 0  # the journal moves off the load line towards +y, the sense of rotation from +x
    # a load the films carry only with a film thinner than the contact limit: refused, the film named by its node
    heavy = _jeffcott_with_loads([{"z": 0.5, "fx": 1e6}], gravity=0.0)
    assert static_equilibrium(heavy, 100.0).eccentricities.min() > 0.99
    with pytest.raises(ContactError, match="bearing at node 1") as e:
        static_equilibrium(heavy, 100.0, contact_eccentricity=0.99)
    assert e.value.node == 1 and e.value.eccentricity > 0.99
