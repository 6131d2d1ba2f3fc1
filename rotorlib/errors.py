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


class RotorFileError(RotorlibError, ValueError):
    """A rotor description (TOML file or dictionary) is malformed."""


class InputError(RotorlibError, ValueError):
    """An argument of a public function is outside what it accepts."""


class ContactError(RotorlibError):
    """The journal reached the bearing wall (eccentricity ratio >= 1).

    Attributes
    ----------
    eccentricity : float
        The eccentricity ratio reached.
    speed_rpm, time_s : float or None
        Where and when it happened (None when the force was asked for outside a time integration).
    """

    def __init__(self, eccentricity: float, speed_rpm: float | None = None, time_s: float | None = None):
        self.eccentricity = float(eccentricity)
        self.speed_rpm = None if speed_rpm is None else float(speed_rpm)
        self.time_s = None if time_s is None else float(time_s)
        where = ""
        if self.speed_rpm is not None:
            where += f" at {self.speed_rpm:.6g} rev/min"
        if self.time_s is not None:
            where += f", t = {self.time_s:.6g} s"
        super().__init__(
            f"journal touches the bearing wall{where}: eccentricity ratio {self.eccentricity:.6g} reached the "
            "contact limit (1 unless set lower; the oil-film model needs < 1)"
        )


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
