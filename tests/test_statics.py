"""Static equilibrium against hand statics and Ocvirk's closed form."""

from __future__ import annotations

import numpy as np
import pytest

import rotorlib as rl
from rotorlib.bearings.short import capone_force, sigma_of
from rotorlib.errors import InputError
from rotorlib.statics import equilibrium_locus, static_equilibrium


def test_journal_load_is_the_moment_balance_about_the_left_bearing(rig):
    # bearing at node 2 and journal at node 5 make the shaft statically determinate: the journal carries
    # sum(m_i g (z_i - z_2)) / (z_5 - z_2), whatever the shaft's flexibility (1e-12 relative)
    z = np.array(rig.node_z)
    w = {p.node: p.mass * rig.gravity for p in rig.points}
    expected = sum(wi * (z[n - 1] - z[1]) for n, wi in w.items()) / (z[4] - z[1])
    eq = static_equilibrium(rig, 3000)
    assert eq.load_n[0] == pytest.approx(0.0, abs=1e-12)
    assert -eq.load_n[1] == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("speed", [500.0, 2000.0, 6000.0, 16000.0])
def test_eccentricity_and_attitude_follow_ocvirk(rig, speed):
    # short bearing at rest: |F| / sigma = e / (1 - e^2)^2 sqrt(16 e^2 + pi^2 (1 - e^2)),
    # tan(attitude) = pi sqrt(1 - e^2) / (4 e)  (Ocvirk; e.g. Friswell et al. 2010 Sect. 5.5); 1e-9
    eq = static_equilibrium(rig, speed)
    e = eq.eccentricity
    sig = sigma_of(rig.journal, speed * np.pi / 30)
    load = e / (1 - e**2) ** 2 * np.sqrt(16 * e**2 + np.pi**2 * (1 - e**2))
    assert load == pytest.approx(np.hypot(*eq.load_n) / sig, rel=1e-9)
    assert np.tan(np.radians(eq.attitude_deg)) == pytest.approx(np.pi * np.sqrt(1 - e**2) / (4 * e), rel=1e-9)
    # the journal sits below the centre, displaced towards +x (the sense of rotation at the bottom of the bearing)
    assert eq.y < 0 < eq.x


@pytest.mark.parametrize("model", ["lmm", "fem"])
def test_full_static_residual_vanishes(rig, model):
    # K q = F_gravity + F_film at every DOF (not only the condensed two): 1e-9 of the weight
    m = rl.build_model(rig, model, "oil")
    eq = static_equilibrium(m, 4000)
    jx, jy = m.translation_dofs(rig.journal.node)
    c = rig.journal.clearance
    fx, fy = capone_force(eq.x / c, eq.y / c, 0.0, 0.0)
    film = np.zeros(m.n_dof)
    film[[jx, jy]] = sigma_of(rig.journal, 4000 * np.pi / 30) * np.array([fx, fy])
    residual = m.K @ eq.q - m.gravity_force() - film
    assert np.max(np.abs(residual)) < 1e-9 * np.abs(m.gravity_force()).sum()


def test_locus_rises_towards_the_centre_with_speed(rig):
    locus = equilibrium_locus(rig, np.linspace(300, 16000, 30))
    e = np.array([p.eccentricity for p in locus])
    a = np.array([p.attitude_deg for p in locus])
    assert np.all(np.diff(e) < 0) and np.all(np.diff(a) > 0)
    assert np.all((0 < e) & (e < 1)) and np.all((0 < a) & (a < 90))


def test_needs_a_positive_speed_and_solves_a_rotor_without_films(rig):
    with pytest.raises(InputError, match="allowed: a speed > 0"):
        static_equilibrium(rig, 0.0)
    # linear bearings only: K q = F directly, no film arrays (1e-12 of the weight); the one-film fields refuse
    case1 = rl.load_rotor("data/case1_friswell.toml")
    m = rl.build_model(case1, "fem")
    eq = static_equilibrium(m, 1000.0)
    assert eq.names == () and eq.iterations == 0
    assert np.max(np.abs(m.K @ eq.q - m.static_force())) < 1e-12 * np.abs(m.static_force()).sum()
    with pytest.raises(InputError, match="per-film arrays"):
        _ = eq.eccentricity


def test_unsupported_rotor_is_refused(rig):
    floating = rig.replace(bearings=())
    with pytest.raises(InputError, match="unsupported with the films held") as e:
        static_equilibrium(floating, 3000.0)
    assert "\n" not in str(e.value) and "allowed" in str(e.value)


def _three_films():
    """The Jeffcott rotor with a third film at the disc: the shaft is then statically indeterminate (S != 0), so the
    films share the weight through the shaft's bending and each film's start (its share with the films held) is not
    its equilibrium."""
    import tomllib

    data = tomllib.loads(open("data/jeffcott_two_journals.toml").read())
    data["bearings"].append({**data["bearings"][0], "z": 0.5, "label": "C"})
    return rl.rotor_from_dict(data)


@pytest.mark.parametrize("rotor_name", ["jeffcott", "three films"])
@pytest.mark.parametrize("model", ["lmm", "fem"])
def test_several_films_full_static_residual_vanishes(rotor_name, model):
    """K q = F_static + sum of the films' forces at every DOF, all films solved at once: 1e-9 of the weight. The
    films together carry the whole weight (1e-9), and each film's reported load is what its film pushes back."""
    rotor = rl.load_rotor("data/jeffcott_two_journals.toml") if rotor_name == "jeffcott" else _three_films()
    m = rl.build_model(rotor, model, "oil")
    eq = static_equilibrium(m, 3000.0)
    film = np.zeros(m.n_dof)
    for k, (j, (ix, iy)) in enumerate(zip(rotor.journals, m.film_dofs(), strict=True)):
        c = j.clearance
        fx, fy = capone_force(eq.positions[k, 0] / c, eq.positions[k, 1] / c, 0.0, 0.0)
        f = sigma_of(j, 3000.0 * np.pi / 30) * np.array([fx, fy])
        film[[ix, iy]] = f
        np.testing.assert_allclose(eq.loads_n[k], -f, rtol=0, atol=1e-9 * np.abs(f).max())
    weight = np.abs(m.static_force()).sum()
    assert np.max(np.abs(m.K @ eq.q - m.static_force() - film)) < 1e-9 * weight
    assert -eq.loads_n[:, 1].sum() == pytest.approx(-m.static_force()[m.n_dof // 2:].sum(), rel=1e-9)
    assert eq.iterations < 50 and len(eq.names) == len(rotor.journals)
    if rotor_name == "three films":  # the middle film, under the disc, carries most of the weight
        assert eq.eccentricities[2] > eq.eccentricities[0] and np.allclose(eq.eccentricities[0],
                                                                           eq.eccentricities[1], rtol=1e-9)


def test_several_films_locus_rises_towards_the_centre():
    locus = equilibrium_locus(rl.load_rotor("data/jeffcott_two_journals.toml"), [500.0, 2000.0, 8000.0])
    e = np.array([p.eccentricities for p in locus])
    assert e.shape == (3, 2) and np.all(np.diff(e, axis=0) < 0)
