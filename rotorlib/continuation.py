"""Branches of periodic orbits: pseudo-arclength continuation, bifurcations, and the switch at a Hopf point.

:func:`continue_branch` follows a :class:`~rotorlib.periodic.PeriodicOrbit` along the speed or any description
parameter named as in :mod:`rotorlib.parameters` (``"journal[A].clearance"``, ``"me"``...). Each step predicts
along the branch's tangent and corrects by Newton's method on the shooting equations plus the pseudo-arclength
condition (the correction stays on the hyperplane through the prediction normal to the tangent), so that the
branch is followed round folds. Distances along the branch are measured in scaled units: the journals' states
over the clearance, the period in revolutions, the parameter over a scale (1,000 rev/min for the speed; a tenth
of the parameter's range otherwise).

**Bifurcations** are found between two points where the number of Floquet multipliers outside the unit circle
changes, or the branch turns back in the parameter; the change is located by bisection along the step, and named
by the multiplier that crosses: ``"fold"`` (a real multiplier through +1; the branch turns back),
``"period-doubling"`` (through -1) and ``"neimark-sacker"`` (a complex pair: a second frequency sets in, as the
oil whirl does on the unbalanced rotor). Where a step cannot be taken (Newton fails at the smallest step, or every
try reaches the bearing wall) the branch ends there and keeps what it has; :attr:`Branch.end` says why.

:func:`self_excited_branch` starts the limit cycle of a balanced rotor at the Hopf point of its static
equilibrium (the linear threshold, :func:`rotorlib.stability.threshold_speed`): the first cycles are solved at
fixed small amplitudes along the critical eigenvector, which also gives where the branch meets zero amplitude and
whether it leaves the threshold to higher speeds (supercritical: stable small cycles above the threshold) or lower
(subcritical: unstable cycles below it, the hysteresis of oil whip).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from . import checks
from .description import Rotor
from .errors import ContactError, InputError, RotorlibError, RotorlibWarning
from .filmstep import CONTACT_ECCENTRICITY, wall_limit
from .model import LinearModel
from .parameters import parameter as _parameter
from .periodic import ConvergenceError, PeriodicOrbit, _Family, _model_for, _newton, _Stop, start_motion
from .settings import PROTOCOL
from .units import rpm_to_rad_s

__all__ = ["Bifurcation", "Branch", "BranchStoppedWarning", "ContinuationError", "continue_branch",
           "self_excited_branch"]

KINDS = ("fold", "period-doubling", "neimark-sacker")
# a multiplier counts as real when its imaginary part is below this (a complex pair splits on the real axis)
REAL_TOL = 1e-7
MAX_CORRECTOR_ITER = 8


class BranchStoppedWarning(RotorlibWarning):
    """A branch ended before its range (the wall, or no convergence); the points found are kept."""


class ContinuationError(RotorlibError):
    """A branch ended before its range and ``on_stop="raise"`` was asked; :attr:`branch` holds what was found."""

    def __init__(self, message: str, branch: Branch):
        super().__init__(message)
        self.branch = branch


@dataclass(frozen=True)
class Bifurcation:
    """A located bifurcation of a branch of periodic orbits.

    Attributes
    ----------
    kind : {"fold", "period-doubling", "neimark-sacker"}
    value : float
        The parameter there (rev/min for the speed), interpolated between the bisection's last two orbits.
    speed_rpm : float
    multiplier : complex
        The crossing multiplier at the nearer of those orbits (for a Neimark-Sacker point ``arg`` gives the new
        frequency: ``f2 / f_orbit = arg / (2 pi)``).
    orbit : PeriodicOrbit
        The nearer orbit.
    after : int
        Index of the branch point it follows.
    """

    kind: str
    value: float
    speed_rpm: float
    multiplier: complex
    orbit: PeriodicOrbit
    after: int

    @property
    def frequency_ratio(self) -> float:
        """For a Neimark-Sacker point the second frequency over the running frequency, ``arg(mu) / (2 pi T)``
        with ``T`` the orbit's period in revolutions (the first of the two aliases, in (0, 1/(2T)])."""
        return abs(math.atan2(self.multiplier.imag, self.multiplier.real)) / (2 * np.pi * self.orbit.period_revs)


@dataclass
class Branch:
    """A branch of periodic orbits along one parameter.

    Attributes
    ----------
    parameter, units : str
        ``"speed"`` (rev/min) or a description parameter's name and units.
    values : ndarray
        The parameter at each point.
    orbits : tuple of PeriodicOrbit
    events : tuple of Bifurcation
    end : {"range", "bounds", "wall", "convergence", "points"}
        Why it ended: the range was covered; the branch turned away from its end and left the bounds (the range
        widened by its own width on either side: after a fold, say); an orbit reached the bearing wall; a step
        would not converge at the smallest step size; or ``max_points`` were taken.
    message : str
        What happened at the end, with the last converged point.
    hopf : dict or None
        For a branch started at a Hopf point (:func:`self_excited_branch`): ``threshold_rpm`` (the linear
        threshold), ``intercept_rpm`` (where the first cycles extrapolate to zero amplitude), ``amplitudes`` and
        ``speeds_rpm`` of those first cycles and ``criticality``.
    """

    parameter: str
    units: str
    values: np.ndarray
    orbits: tuple[PeriodicOrbit, ...]
    events: tuple[Bifurcation, ...]
    end: str
    message: str
    hopf: dict | None = None

    @property
    def speeds_rpm(self) -> np.ndarray:
        return np.array([o.speed_rpm for o in self.orbits])

    @property
    def stable(self) -> np.ndarray:
        return np.array([o.stable for o in self.orbits])

    @property
    def periods_revs(self) -> np.ndarray:
        return np.array([o.period_revs for o in self.orbits])

    @property
    def largest_multiplier(self) -> np.ndarray:
        """Modulus of each orbit's largest deciding multiplier."""
        return np.array([abs(o.largest_multiplier) for o in self.orbits])

    def radius(self, film: int = 0) -> np.ndarray:
        """Each orbit's radius at a film (:meth:`PeriodicOrbit.radius`: half its largest extent), over its clearance."""
        return np.array([o.radius(film) for o in self.orbits])

    def eccentricity(self, film: int = 0) -> np.ndarray:
        """Each orbit's largest eccentricity ratio at a film."""
        return np.array([o.eccentricity(film) for o in self.orbits])

    def peak_to_peak(self, dof: str) -> np.ndarray:
        """Each orbit's peak-to-peak displacement of one DOF (m)."""
        return np.array([o.peak_to_peak(dof) for o in self.orbits])

    def segments(self) -> list[tuple[int, int, bool]]:
        """Runs of points of one stability, ``(first, last + 1, stable)``, neighbours sharing their end point (for
        drawing stable and unstable parts differently)."""
        st = self.stable
        out, i = [], 0
        for k in range(1, len(st) + 1):
            if k == len(st) or st[k] != st[i]:
                out.append((i, min(k + 1, len(st)), bool(st[i])))
                i = k
        return out

    def first(self, kind: str) -> Bifurcation | None:
        """The first event of a kind along the branch (None if there is none)."""
        checks.choice(kind, KINDS, "Branch.first", "kind")
        return next((e for e in self.events if e.kind == kind), None)

    def to_xarray(self):
        """The branch as an :class:`xarray.Dataset` along ``point``: parameter, speed, period, stability, each
        film's radius and eccentricity, every multiplier (``mu`` as modulus and angle), events as attributes."""
        import xarray as xr

        mu = np.array([o.multipliers for o in self.orbits])
        data = {
            "value": ("point", self.values, {"units": self.units, "long_name": self.parameter}),
            "speed_rpm": ("point", self.speeds_rpm, {"units": "rev/min"}),
            "period_revs": ("point", self.periods_revs, {"units": "revolutions"}),
            "stable": ("point", self.stable),
            "mu_abs": (("point", "multiplier"), np.abs(mu)),
            "mu_angle": (("point", "multiplier"), np.angle(mu), {"units": "rad"}),
        }
        names = self.orbits[0].film_names if self.orbits else ()
        for j, name in enumerate(names):
            data[f"radius_{j}"] = ("point", self.radius(j),
                                   {"units": "clearance", "long_name": f"orbit radius, {name}"})
            data[f"eccentricity_{j}"] = ("point", self.eccentricity(j), {"units": "clearance"})
        attrs = {"parameter": self.parameter, "end": self.end, "message": self.message,
                 "events": "; ".join(f"{e.kind} at {e.value:.6g} {self.units}" for e in self.events)}
        return xr.Dataset(data, attrs=attrs)


def _signature(mu: np.ndarray) -> int:
    """The number of deciding multipliers outside the unit circle."""
    return int(np.count_nonzero(np.abs(mu) > 1.0))


def _crossing(a: PeriodicOrbit, b: PeriodicOrbit) -> tuple[str, complex]:
    """The kind of the crossing between two close orbits: the deciding multiplier of ``b`` nearest the circle."""
    mu = b.floquet
    i = int(np.argmin(np.abs(np.abs(mu) - 1.0)))
    m = complex(mu[i])
    if abs(m.imag) > REAL_TOL:
        return "neimark-sacker", m
    return ("fold" if m.real > 0 else "period-doubling"), m


class _Continuation:
    """The predictor-corrector loop of :func:`continue_branch` (scaled unknowns ``y = x / w``)."""

    def __init__(self, fam: _Family, x0: np.ndarray, scale: float, step: float, direction: float):
        self.fam, self.scale, self.step, self.direction = fam, scale, step, direction
        n = len(x0)
        # distances along the branch are measured at the journals (their displacement and velocity over the
        # clearance, what a bifurcation diagram draws); the other DOFs ride along with a weight of 1e-3: the discs'
        # and above all the rotations' entries (rad over c, ten times the journals' on the rig) would otherwise
        # set the step
        self.w = np.full(n, 1e3)
        nd = fam.n2 // 2
        for jx, jy in fam.model.film_dofs():
            self.w[[jx, jy, nd + jx, nd + jy]] = 1.0
        if fam.autonomous:
            self.w[fam.n2] = 2 * np.pi
        self.w[-1] = scale
        self.x = x0

    def corrector(self, y_pred: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, int, np.ndarray]:
        w = self.w

        def residual(y):
            if self.fam.parameter is None and not y[-1] * w[-1] > 0:
                raise _Stop(InputError(f"continue_branch: the branch turned back to a speed of {y[-1] * w[-1]:.4g} "
                                       "rev/min: allowed: speeds > 0"))
            g, J = self.fam.equations(y * w)
            return np.concatenate([g, [t @ (y - y_pred)]]), np.vstack([J * w, t])

        y, it, Jy = _newton(residual, y_pred, "continuation step", maxiter=MAX_CORRECTOR_ITER)
        return y, it, Jy

    def tangent(self, Jy: np.ndarray, t_old: np.ndarray | None) -> np.ndarray:
        """The unit tangent from the bordered Jacobian (its last row the old tangent, or the parameter direction)."""
        A = Jy.copy()
        if t_old is None:
            A[-1] = 0.0
            A[-1, -1] = 1.0
        rhs = np.zeros(len(A))
        rhs[-1] = 1.0
        t = np.linalg.solve(A, rhs)
        t /= np.linalg.norm(t)
        ref = t_old if t_old is not None else np.eye(len(t))[-1] * self.direction
        return t if t @ ref > 0 else -t


def _parameter_of(orbit: PeriodicOrbit, name: str, where: str):
    """``(Parameter or None, value now, units, scale)`` of a continuation parameter (None: the speed)."""
    if name == "speed":
        return None, orbit.speed_rpm, "rev/min", 1000.0
    rotor = orbit.model.rotor
    p = _parameter(rotor, name, where)
    if p.kind == "speed":
        return None, orbit.speed_rpm, "rev/min", 1000.0
    value = p.value
    return p, float(value), p.units, max(abs(p.high - p.low) / 10, 1e-12)


def continue_branch(
    start: PeriodicOrbit,
    to: float,
    parameter: str = "speed",
    *,
    step: float | None = None,
    max_points: int = 2000,
    on_stop: str = "warn",
    contact_eccentricity: float = CONTACT_ECCENTRICITY,
    _hopf: dict | None = None,
    _first: tuple[np.ndarray, np.ndarray] | None = None,
) -> Branch:
    """Follow a periodic orbit along the speed or a description parameter, with its multipliers and bifurcations.

    Parameters
    ----------
    start
        The first orbit (:func:`rotorlib.periodic.periodic_orbit`).
    to
        The parameter value where the branch should end (rev/min for the speed).
    parameter
        ``"speed"`` or a name of :func:`rotorlib.parameters.parameters` (the speed then stays the start's).
    step
        The largest change of the parameter per step (default 100 rev/min; a fiftieth of the parameter's range);
        the step shrinks where the orbit changes fast (near a resonance, round a fold).
    max_points
        At most this many points. A branch that turns away from ``to`` ends where it leaves the range widened by
        its own width on either side (:attr:`Branch.end` ``"bounds"``).
    on_stop : {"warn", "raise"}
        A branch that ends before ``to`` (the wall, no convergence) warns (:class:`BranchStoppedWarning`) and is
        returned, or raises :class:`ContinuationError` carrying it.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> from rotorlib.periodic import periodic_orbit
    >>> rig = load_rotor("data/rig.toml")  # the rig file is loading condition 1
    >>> b = continue_branch(periodic_orbit(rig, 1000.0, steps_per_rev=64), 1400.0, step=200.0)
    >>> b.end, [round(v) for v in b.values[[0, -1]]], bool(b.stable.all())
    ('range', [1000, 1400], True)
    """
    where = "continue_branch"
    param, lam0, units, scale, to, step, max_points = _checked(start, to, parameter, step, max_points, on_stop, where)
    fam = _Family(start.model, start.autonomous, start.steps, contact_eccentricity, parameter=param,
                  speed_rpm=start.speed_rpm, period_revs=start.period_revs)
    if start.autonomous:  # each step's phase condition: the last point's start and its motion there
        fam.phase = (start.state, start_motion(start))
    x0 = np.concatenate([start.state, [2 * np.pi * start.period_revs] if start.autonomous else [], [lam0]])
    direction = 1.0 if to > lam0 else -1.0
    run = _Continuation(fam, x0, scale, step, direction)
    w = run.w
    name = "speed" if param is None else param.name
    orbits, values, events = [start], [lam0], []
    y = x0 / w
    t = _first_tangent(run, x0, _first)
    ds_max = step / scale
    ds = ds_max
    ds_min = ds_max * 1e-4
    end, message = "points", f"{max_points} points taken"
    lo_bound, hi_bound = _bounds(lam0, to, param is None)
    while len(orbits) < max_points:
        ds = min(ds, ds_max / max(abs(t[-1]), 1e-12), 0.25)
        try:
            y_new, it, Jy = run.corrector(y + ds * t, t)
        except (ConvergenceError, _Stop) as exc:
            if ds * 0.5 < ds_min:
                end, message = _no_step(exc, orbits[-1], values[-1], units, ds, contact_eccentricity, where)
                break
            ds *= 0.5
            continue
        x_new = y_new * w
        t_new = run.tangent(Jy, t)
        try:
            orb = fam.orbit(x_new, it)
        except _Stop as stop:
            end, message = "wall", f"{where}: the branch reached the bearing wall after {values[-1]:.6g}: {stop.error}"
            break
        lam_new = float(x_new[-1])
        done = True
        if not lo_bound <= lam_new <= hi_bound:  # turned away from its end (after a fold) and left the bounds
            end, message = "bounds", (f"the branch turned away from {to:.6g} {units} and left {lo_bound:.6g} to "
                                      f"{hi_bound:.6g} {units} at {lam_new:.6g}")
        elif (lam_new - to) * direction > 0:  # past the end: land on it
            orb, lam_new = _land(fam, y * w, x_new, orb, lam_new, to, where)
            end, message = "range", f"reached {to:.6g} {units}"
        else:
            done = False
        _events(run, y, t, ds, orbits[-1], orb, lam_new, t_new, len(orbits) - 1, events)
        orbits.append(orb)
        values.append(lam_new)
        if done:
            break
        y, t = y_new, t_new
        if fam.autonomous:
            fam.phase = (orb.state, start_motion(orb))
        ds = ds * 1.5 if it <= 4 else (ds * 0.7 if it >= 7 else ds)
    branch = Branch(name, units, np.array(values), tuple(orbits), tuple(events), end, message, _hopf)
    if end in ("wall", "convergence"):
        if on_stop == "raise":
            raise ContinuationError(message, branch)
        warnings.warn(BranchStoppedWarning(message), stacklevel=2)
    return branch


def _checked(start: PeriodicOrbit, to: float, parameter: str, step: float | None, max_points: int, on_stop: str,
             where: str):
    """:func:`continue_branch`'s arguments checked: ``(Parameter or None, start value, units, scale, to, step,
    max_points)``."""
    if not isinstance(start, PeriodicOrbit) or start.model is None:
        raise InputError(f"{where}: start = {type(start).__name__}: allowed: a PeriodicOrbit from periodic_orbit")
    if not isinstance(parameter, str):
        raise InputError(f"{where}: parameter = {parameter!r}: allowed: 'speed' or a parameter name")
    param, lam0, units, scale = _parameter_of(start, parameter, where)
    to = checks.finite(to, where, "to", allowed=f"a finite parameter value ({units})")
    if param is None:
        to = checks.speed_rpm(to, where, name="to")
    if to == lam0:
        raise InputError(f"{where}: to = {to!r} is the start's value: allowed: another value of {parameter}")
    if step is None:
        step = 100.0 if param is None else (param.high - param.low) / 50
    step = checks.finite(step, where, "step", low=0, low_open=True, allowed=f"a step > 0 {units}")
    max_points = checks.positive_int(max_points, where, "max_points", low=2)
    checks.choice(on_stop, ("warn", "raise"), where, "on_stop")
    return param, lam0, units, scale, to, step, max_points


def _first_tangent(run: _Continuation, x0: np.ndarray, first: tuple[np.ndarray, np.ndarray] | None) -> np.ndarray:
    """The unit tangent at the start (scaled): along the parameter, or the secant of a Hopf start's first two
    points; refuses a start the shooting equations cannot be evaluated at."""
    try:
        _, J0 = run.fam.equations(x0)
    except _Stop as stop:
        raise stop.error from None
    if first is not None:  # the secant of the first two points gives the direction (a Hopf start)
        t = (first[1] - first[0]) / run.w
        t /= np.linalg.norm(t)
        return t
    return run.tangent(np.vstack([J0 * run.w, np.zeros(len(x0))]), None)


def _bounds(lam0: float, to: float, speed: bool) -> tuple[float, float]:
    """The range a branch may wander in: the range widened by its width on either side (speeds stay > 0)."""
    width = abs(to - lam0)
    lo_bound, hi_bound = min(lam0, to) - width, max(lam0, to) + width
    if speed:
        lo_bound = max(lo_bound, 0.5 * min(lam0, to))
    return lo_bound, hi_bound


def _no_step(exc: Exception, orbit: PeriodicOrbit, value: float, units: str, ds: float, contact_eccentricity: float,
             where: str) -> tuple[str, str]:
    """The end and message of a branch no step from ``orbit`` (at ``value``) converged from, down to ``ds``."""
    last = f"{value:.6g} {units} (largest eccentricity ratio there {orbit.eccentricity():.3f})"
    near = _near_wall(orbit, contact_eccentricity)
    if isinstance(exc, _Stop) and isinstance(exc.error, ContactError):
        return "wall", f"{where}: the branch reached the bearing wall after {last}: {exc.error}"
    if near is not None:  # as the integrator counts a Newton failure that close to the wall
        return "wall", (f"{where}: the branch reached the bearing wall after {last}: no step beyond converged, "
                        f"and its last orbit comes that close: {near}")
    return "convergence", f"{where}: no step from {last} converged down to a step of {ds:.3g} (scaled): {exc}"


def _land(fam: _Family, x_old: np.ndarray, x_new: np.ndarray, orb: PeriodicOrbit, lam_new: float, to: float,
          where: str) -> tuple[PeriodicOrbit, float]:
    """The orbit at the branch's end ``to``, solved from the step that passed it (that step's orbit if it fails)."""
    try:
        x_end, it_end, _ = _newton(lambda x: fam.equations(x, to), _interp(x0=x_old, x1=x_new, at=to),
                                   f"{where} at its end")
        return fam.orbit(x_end, it_end, to), to
    except (ConvergenceError, _Stop):
        return orb, lam_new


def _near_wall(orb: PeriodicOrbit, contact_eccentricity: float) -> ContactError | None:
    """The contact of an orbit whose film comes past :func:`rotorlib.filmstep.wall_limit` (where the integrator
    counts a failed Newton step as contact), with its speed, time and film; None if it stays clear."""
    for j, (ix, iy) in enumerate(orb.film_dofs):
        e = np.hypot(orb.q[:, ix], orb.q[:, iy]) / (orb.clearance_m / orb._rho[j])
        k = int(np.argmax(e))
        if e[k] >= wall_limit(contact_eccentricity):
            film = orb.model.films[j]
            return ContactError(float(e[k]), orb.speed_rpm, float(orb.t[k]), clearance_m=film.clearance,
                                node=film.node, limit=wall_limit(contact_eccentricity), newton=True,
                                bearing=film.label if len(orb.film_dofs) > 1 else None)
    return None


def _interp(x0: np.ndarray, x1: np.ndarray, at: float) -> np.ndarray:
    """The unknowns (without the parameter) linearly interpolated to parameter ``at`` between two points."""
    s = (at - x0[-1]) / (x1[-1] - x0[-1])
    return (x0 + s * (x1 - x0))[:-1]


def _events(run: _Continuation, y: np.ndarray, t: np.ndarray, ds: float, a: PeriodicOrbit, b: PeriodicOrbit,
            lam_b: float, t_b: np.ndarray, index: int, events: list) -> None:
    """Find, locate and append the bifurcations between two consecutive points (module docstring)."""
    turned = t[-1] * t_b[-1] < 0
    changed = _signature(a.floquet) != _signature(b.floquet)
    if not (turned or changed):
        return
    tol = 1e-5 * run.scale  # the bisection stops when the parameter is bracketed this closely

    def at(s: float) -> tuple[PeriodicOrbit, np.ndarray, float]:
        y_s, it, Jy = run.corrector(y + s * t, t)
        x_s = y_s * run.w
        return run.fam.orbit(x_s, it), run.tangent(Jy, t), float(x_s[-1])

    def locate(test, lo=0.0, o_lo=a, t_lo=t, lam_lo=float(y[-1] * run.w[-1])):
        """Bisect ``[lo, ds]`` of the step for where ``test`` changes from its value at ``lo``."""
        hi, o_hi, lam_hi, t_hi = ds, b, float(lam_b), t_b
        ref = test(o_lo, t_lo)
        for _ in range(40):
            if abs(lam_hi - lam_lo) < tol:
                break
            mid = 0.5 * (lo + hi)
            try:
                o_m, t_m, lam_m = at(mid)
            except (ConvergenceError, _Stop):
                break
            if test(o_m, t_m) == ref:
                lo, o_lo, lam_lo = mid, o_m, lam_m
            else:
                hi, o_hi, lam_hi, t_hi = mid, o_m, lam_m, t_m
        return o_lo, o_hi, lam_lo, lam_hi, hi, t_hi

    found = []
    if turned:
        o_lo, o_hi, lam_lo, lam_hi, s_hi, _ = locate(lambda o, tt: tt[-1] > 0)
        mu = o_hi.floquet
        m = complex(mu[int(np.argmin(np.abs(mu - 1.0)))])
        found.append((s_hi, Bifurcation("fold", 0.5 * (lam_lo + lam_hi), o_hi.speed_rpm, m, o_hi, index)))
    # every change of the count within the step, one after the other (two crossings can share a step: loading
    # condition 2 near 2,930 rev/min, a real multiplier back inside, then a complex pair out); crossings that
    # cancel within one step (one in, one out) are not seen: the step's cap (100 rev/min by default) bounds them
    s_left, o_left, t_left, lam_left = 0.0, a, t, float(y[-1] * run.w[-1])
    for _ in range(len(b.multipliers)):
        if not changed or _signature(o_left.floquet) == _signature(b.floquet):
            break
        o_lo, o_hi, lam_lo, lam_hi, s_hi, t_hi = locate(lambda o, tt: _signature(o.floquet), s_left, o_left,
                                                        t_left, lam_left)
        kind, m = _crossing(o_lo, o_hi)
        if not (turned and kind == "fold"):  # a fold's own multiplier is the fold found above
            # interpolate the crossing in |mu| - 1 between the bracket's ends
            d_lo = _nearest_circle(o_lo.floquet) - 1.0
            d_hi = _nearest_circle(o_hi.floquet) - 1.0
            f = d_lo / (d_lo - d_hi) if d_lo != d_hi else 0.5
            found.append((s_hi, Bifurcation(kind, lam_lo + f * (lam_hi - lam_lo), o_hi.speed_rpm, m, o_hi, index)))
        if s_hi >= ds:  # the bracket closed on the step's end
            break
        s_left, o_left, t_left, lam_left = s_hi, o_hi, t_hi, lam_hi
    events.extend(e for _, e in sorted(found, key=lambda p: p[0]))


def _nearest_circle(mu: np.ndarray) -> float:
    """The modulus of the multiplier nearest the unit circle."""
    a = np.abs(mu)
    return float(a[int(np.argmin(np.abs(a - 1.0)))])


def self_excited_branch(
    rotor: Rotor | LinearModel,
    to: float,
    *,
    model: str = "lmm",
    threshold=None,
    amplitude: float = 0.01,
    steps_per_rev: int = PROTOCOL.steps_per_rev,
    step: float | None = None,
    max_points: int = 2000,
    on_stop: str = "warn",
    search_rpm: tuple[float, float] = (300.0, 20000.0),
) -> Branch:
    """The self-excited limit cycle of a balanced rotor, from the Hopf point of its equilibrium to speed ``to``.

    The first two cycles are solved at fixed amplitudes ``amplitude`` and ``2 amplitude`` (the first film's x
    excursion from the equilibrium at the threshold, over its clearance) along the critical eigenvector, at the
    speed they need; their speeds extrapolate (``speed = intercept + k a^2``) to where the branch leaves zero
    amplitude (:attr:`Branch.hopf`), and their direction gives the criticality. The branch is then continued.

    Parameters
    ----------
    rotor
        A balanced rotor (no unbalance) with at least one oil film, or its model built with ``journal="oil"``.
    to
        The speed where the branch should end (rev/min): below the threshold for a subcritical Hopf point.
    threshold
        The :class:`rotorlib.stability.Threshold` to start from (default: :func:`threshold_speed` over
        ``search_rpm``).
    amplitude
        The first cycle's amplitude (fraction of the clearance); small, so that the extrapolation holds.
    steps_per_rev
        Newmark steps per revolution (the number per period is fixed from the whirl frequency at the threshold).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> jeff = load_rotor("data/jeffcott_two_journals.toml").replace(unbalances=())
    >>> b = self_excited_branch(jeff, 4000.0, steps_per_rev=32, max_points=3)
    >>> b.hopf["criticality"], abs(b.hopf["intercept_rpm"] / b.hopf["threshold_rpm"] - 1) < 1e-3
    ('subcritical', True)
    """
    from .stability import _linearised, threshold_speed

    where = "self_excited_branch"
    m = _model_for(rotor, model, where)
    if any(u.me > 0 for u in m.rotor.unbalances):
        raise InputError(f"{where}: the rotor has an unbalance: allowed: a balanced rotor (its self-excited cycle "
                         "is autonomous), e.g. rotor.replace(unbalances=())")
    amplitude = checks.finite(amplitude, where, "amplitude", low=0, low_open=True, high=0.3,
                              allowed="a small amplitude > 0 and <= 0.3 (fraction of the clearance)")
    steps_per_rev = checks.positive_int(steps_per_rev, where, "steps_per_rev", low=8)
    th = threshold if threshold is not None else threshold_speed(m, search_rpm)
    if th is None:
        raise InputError(f"{where}: the equilibrium is stable from {search_rpm[0]:g} to {search_rpm[1]:g} rev/min "
                         "(no Hopf point): allowed: a search_rpm range holding the linear threshold")
    if not hasattr(th, "speed_rpm") or not hasattr(th, "whirl_hz"):
        raise InputError(f"{where}: threshold = {th!r}: allowed: a Threshold from threshold_speed, or None")
    sp_h = float(th.speed_rpm)
    lam, vec, _, _, eq = _linearised(m, sp_h)
    i = int(np.argmin(np.abs(lam - 1j * 2 * np.pi * th.whirl_hz)))
    if abs(lam[i].real) > 1e-3 * abs(lam[i]):
        raise InputError(f"{where}: threshold = {th!r} is not a Hopf point of this rotor (no eigenvalue on the "
                         "imaginary axis there): allowed: the rotor's own Threshold")
    c = m.films[0].clearance
    n = m.n_dof
    jx = m.film_dofs()[0][0]
    phi = vec[:, i] / vec[jx, i]  # the first film's x excursion real and 1: its maximum at tau = 0
    nu = lam[i].imag / rpm_to_rad_s(sp_h)  # whirl frequency per tau
    T = 2 * np.pi / nu
    steps = max(8, round(steps_per_rev * T / (2 * np.pi)))
    z_eq = np.concatenate([eq.q / c, np.zeros(n)])
    fam = _Family(m, True, steps, CONTACT_ECCENTRICITY)
    first = []
    for a in (amplitude, 2 * amplitude):
        z0 = z_eq + a * np.concatenate([phi.real, (1j * nu * phi).real])
        x0 = np.concatenate([z0, [T, sp_h]])

        def residual(x, a=a):
            g, J = fam.equations(x)
            row = np.zeros(len(x))
            row[jx] = 1.0
            return np.concatenate([g, [x[jx] - z_eq[jx] - a]]), np.vstack([J, row])

        try:
            x, it, _ = _newton(residual, x0, f"{where}: the cycle of amplitude {a:g} c near {sp_h:.6g} rev/min",
                               scale=np.concatenate([np.ones(2 * n), [2 * np.pi, 1000.0]]))
        except _Stop as stop:
            raise stop.error from None
        first.append((x, it))
    (x1, it1), (x2, _) = first
    s1, s2 = float(x1[-1]), float(x2[-1])
    intercept = (4 * s1 - s2) / 3  # speed = intercept + k a^2 through both
    hopf = {"threshold_rpm": sp_h, "intercept_rpm": intercept, "amplitudes": (amplitude, 2 * amplitude),
            "speeds_rpm": (s1, s2), "criticality": "subcritical" if s2 < s1 else "supercritical",
            "whirl_ratio": float(nu)}
    start = fam.orbit(x1, it1)
    return continue_branch(start, to, "speed", step=step, max_points=max_points, on_stop=on_stop, _hopf=hopf,
                           _first=(x1, x2))
