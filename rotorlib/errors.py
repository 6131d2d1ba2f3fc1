"""Exceptions raised by rotorlib.

Every error says what was wrong, where, and what is allowed, in one line, so that a notebook or a sweep log shows
the cause without a traceback dive.
"""

from __future__ import annotations


class RotorlibError(Exception):
    """Base class of every error rotorlib raises on purpose."""


class RotorlibWarning(UserWarning):
    """Base class of every warning rotorlib issues."""


class PlausibilityWarning(RotorlibWarning):
    """A value of a rotor description is valid but far outside what real rotors have: a unit slip, most likely.

    The message names the value, the range it was compared with and why that range (``data/README.md``).
    """


class ValidityWarning(RotorlibWarning):
    """A model is used outside the range where it holds (a short-bearing film at L/D > 0.5): the warning states the
    expected error; the result is computed as asked."""


class RotorFileError(RotorlibError, ValueError):
    """A rotor description (TOML file or dictionary) is malformed."""


class InputError(RotorlibError, ValueError):
    """An argument of a public function is outside what it accepts."""


class ContactError(RotorlibError):
    """The journal reached the bearing wall: its film is thinner than the contact limit allows.

    A time integration stops with this error when the journal's eccentricity ratio reaches ``limit`` (the
    ``contact_eccentricity`` argument, default :data:`rotorlib.newmark.CONTACT_ECCENTRICITY`), or when the Newton
    iteration on the film force fails that close to the wall (``newton``): a shorter step may converge there, but
    only to a film thinner than the limit, so the journal is in contact whatever the step.

    Attributes
    ----------
    eccentricity : float
        The eccentricity ratio e/c reached (for a Newton failure: of its last iterate).
    speed_rpm, time_s : float or None
        Where and when it happened (None when the force was asked for outside a time integration).
    film_m : float or None
        Film thickness ``(1 - e/c) c`` then (m; None when the clearance is not known).
    node : int or None
        The bearing's node (description numbering), if known.
    bearing : str or None
        The bearing's label, if it has one (a rotor with several oil films names the one that touched).
    limit : float
        The eccentricity ratio counted as contact (1: the wall itself).
    newton : bool
        True when the Newton iteration on the film force failed with its iterate past ``limit`` (then the
        default limit, ``rotorlib.newmark._contact_error``), rather than a converged step reaching it.

    Examples
    --------
    >>> print(ContactError(0.997, 6000.0, 0.0123, clearance_m=3e-4, node=5, limit=0.99))
    ... # doctest: +NORMALIZE_WHITESPACE
    journal touches the bearing wall at 6000 rev/min, t = 0.0123 s, bearing at node 5: film 0.9 um (e/c = 0.997)
    reached the contact limit 3 um (e/c = 0.99); contact_eccentricity sets the limit (the film model needs
    e/c < 1)
    """

    def __init__(self, eccentricity: float, speed_rpm: float | None = None, time_s: float | None = None, *,
                 clearance_m: float | None = None, node: int | None = None, limit: float = 1.0,
                 newton: bool = False, bearing: str | None = None):
        self.eccentricity = float(eccentricity)
        self.speed_rpm = None if speed_rpm is None else float(speed_rpm)
        self.time_s = None if time_s is None else float(time_s)
        self.film_m = None if clearance_m is None else (1.0 - self.eccentricity) * float(clearance_m)
        self.node = None if node is None else int(node)
        self.limit = float(limit)
        self.newton = bool(newton)
        self.bearing = bearing or None
        where = ""
        if self.speed_rpm is not None:
            where += f" at {self.speed_rpm:.6g} rev/min"
        if self.time_s is not None:
            where += f", t = {self.time_s:.6g} s"
        if self.node is not None:
            named = f" {self.bearing}" if self.bearing else ""
            where += f", bearing{named} at node {self.node}"

        def film(e: float) -> str:  # "0.9 um (e/c = 0.997)"; the ratio alone without a clearance
            ratio = f"e/c = {e:.6g}"
            return ratio if clearance_m is None else f"{(1.0 - e) * float(clearance_m) * 1e6:.3g} um ({ratio})"

        if self.newton:
            what = (f"the Newton iteration on the film force failed at film {film(self.eccentricity)}, thinner than "
                    f"{film(self.limit)}: contact (shorter steps would only resolve a film thinner than the limit)")
        else:
            what = (f"film {film(self.eccentricity)} reached the contact limit {film(self.limit)}; "
                    "contact_eccentricity sets the limit (the film model needs e/c < 1)")
        super().__init__(f"journal touches the bearing wall{where}: {what}")


class DivergenceError(RotorlibError):
    """The nonlinear step did not converge or the state became non-finite.

    Attributes
    ----------
    speed_rpm, time_s : float
        Where and when it happened.
    detail : str
        The value that failed (residual, iteration count, ...).
    """

    def __init__(self, speed_rpm: float, time_s: float, detail: str):
        self.speed_rpm = float(speed_rpm)
        self.time_s = float(time_s)
        self.detail = detail
        super().__init__(
            f"integration diverged at {self.speed_rpm:.6g} rev/min, t = {self.time_s:.6g} s: {detail}"
        )


class CacheWarning(RotorlibWarning):
    """A cache entry was unreadable or not the one asked for, or the cache folder could not be used.

    The result is computed instead (and replaces the entry where the folder can be written): a cache problem never
    stops a computation nor returns a stored result that does not match its key (:mod:`rotorlib.cache`).
    """
