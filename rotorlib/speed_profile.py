"""Speed against time for run-ups and run-downs: piecewise constant angular acceleration, the shaft angle exact.

A :class:`SpeedProfile` is the shaft speed at breakpoints, linear in time between them; the shaft angle is its
integral, ``theta(t) = int Omega dt``, a quadratic in t on each piece, computed exactly so that the unbalance of
:mod:`rotorlib.runup` turns with the shaft and its steps, uniform in shaft angle, fall where the profile reaches
them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import checks
from .errors import InputError

__all__ = ["RPM", "SpeedProfile"]

#: rad/s per rev/min, as the run-up has always multiplied (``speed * RPM``, not ``speed * pi / 30``: one
#: round-off apart, so the run-ups' numbers stay as they were).
RPM = math.pi / 30


@dataclass(frozen=True)
class SpeedProfile:
    """Shaft speed against time, piecewise linear (constant angular acceleration between breakpoints).

    Attributes
    ----------
    times_s : tuple of float
        Breakpoint times, strictly increasing, starting at 0.
    speeds_rpm : tuple of float
        Speed at each breakpoint (rev/min, > 0).

    Examples
    --------
    >>> p = SpeedProfile.up_down(600, 3600, 100)      # up at 100 rev/min/s, then down
    >>> p.duration_s, float(p.speed_rpm(15.0)), float(p.acceleration_rpm_s(45.0))
    (60.0, 2100.0, -100.0)
    >>> round(float(p.angle(30.0)) / (2 * np.pi), 6)  # revolutions to the top: mean 35 rev/s for 30 s
    1050.0
    """

    times_s: tuple[float, ...]
    speeds_rpm: tuple[float, ...]

    def __post_init__(self) -> None:
        t = checks.real_array(self.times_s, "SpeedProfile", "times_s")
        s = checks.real_array(self.speeds_rpm, "SpeedProfile", "speeds_rpm")
        if t.ndim != 1 or t.size < 2 or t.size != s.size:
            raise InputError("SpeedProfile: allowed: two or more breakpoints, as many times as speeds")
        if t[0] != 0 or not np.all(np.diff(t) > 0) or not np.all(np.isfinite(t)):
            raise InputError(f"SpeedProfile: times_s = {self.times_s!r}: allowed: strictly increasing from 0")
        if not np.all(np.isfinite(s)) or np.any(s <= 0):
            raise InputError(f"SpeedProfile: speeds_rpm = {self.speeds_rpm!r}: allowed: speeds > 0 rev/min "
                             "(the steps are uniform in shaft angle)")
        object.__setattr__(self, "times_s", tuple(float(v) for v in t))
        object.__setattr__(self, "speeds_rpm", tuple(float(v) for v in s))

    @classmethod
    def constant(cls, speed_rpm: float, duration_s: float) -> SpeedProfile:
        """A constant speed for ``duration_s``."""
        speed = checks.speed_rpm(speed_rpm, "SpeedProfile.constant")
        duration = checks.finite(duration_s, "SpeedProfile.constant", "duration_s", low=0, low_open=True)
        return cls((0.0, duration), (speed, speed))

    @classmethod
    def ramp(cls, start_rpm: float, stop_rpm: float, rate_rpm_s: float, hold_s: float = 0.0) -> SpeedProfile:
        """From ``start_rpm`` to ``stop_rpm`` at ``|rate_rpm_s|`` (rev/min per second), optionally held before."""
        start_rpm, stop_rpm, rate, hold_s = _ramp_args("SpeedProfile.ramp", ("start_rpm", "stop_rpm"), start_rpm,
                                                       stop_rpm, rate_rpm_s, hold_s)
        if stop_rpm == start_rpm:
            raise InputError(f"SpeedProfile.ramp: stop_rpm = {stop_rpm!r} = start_rpm: allowed: a speed other than "
                             "start_rpm (SpeedProfile.constant holds one speed)")
        t1 = abs(stop_rpm - start_rpm) / rate
        if hold_s > 0:
            return cls((0.0, hold_s, hold_s + t1), (start_rpm, start_rpm, stop_rpm))
        return cls((0.0, t1), (start_rpm, stop_rpm))

    @classmethod
    def up_down(cls, low_rpm: float, high_rpm: float, rate_rpm_s: float, hold_s: float = 0.0) -> SpeedProfile:
        """Run-up from ``low_rpm`` to ``high_rpm`` and run-down back, at ``rate_rpm_s``, held ``hold_s`` at the top."""
        low_rpm, high_rpm, rate, hold_s = _ramp_args("SpeedProfile.up_down", ("low_rpm", "high_rpm"), low_rpm,
                                                     high_rpm, rate_rpm_s, hold_s)
        if not 0 < low_rpm < high_rpm:
            raise InputError(f"SpeedProfile.up_down: low = {low_rpm!r}, high = {high_rpm!r}: allowed: 0 < low < high")
        t1 = (high_rpm - low_rpm) / rate
        if hold_s > 0:
            return cls((0.0, t1, t1 + hold_s, 2 * t1 + hold_s), (low_rpm, high_rpm, high_rpm, low_rpm))
        return cls((0.0, t1, 2 * t1), (low_rpm, high_rpm, low_rpm))

    @property
    def duration_s(self) -> float:
        """Length of the profile (s)."""
        return self.times_s[-1]

    def _pieces(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        T = np.asarray(self.times_s)
        j = np.clip(np.searchsorted(T, t, side="right") - 1, 0, len(T) - 2)
        w = np.asarray(self.speeds_rpm) * RPM
        a = np.diff(w) / np.diff(T)
        return j, t - T[j], a[j]

    def speed_rpm(self, t) -> np.ndarray:
        """Speed (rev/min) at times ``t`` (s)."""
        t = np.asarray(t, dtype=float)
        j, s, a = self._pieces(t)
        return (np.asarray(self.speeds_rpm)[j] * RPM + a * s) / RPM

    def acceleration_rpm_s(self, t) -> np.ndarray:
        """Angular acceleration (rev/min per second) at times ``t`` (the right-hand value at a breakpoint)."""
        t = np.asarray(t, dtype=float)
        return self._pieces(t)[2] / RPM

    def _breakpoint_angles(self) -> np.ndarray:
        T = np.asarray(self.times_s)
        w = np.asarray(self.speeds_rpm) * RPM
        return np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(T))])

    def angle(self, t) -> np.ndarray:
        """Shaft angle ``theta(t) = int_0^t Omega dt`` (rad), exact."""
        t = np.asarray(t, dtype=float)
        j, s, a = self._pieces(t)
        w = np.asarray(self.speeds_rpm) * RPM
        return self._breakpoint_angles()[j] + w[j] * s + 0.5 * a * s * s

    @property
    def revolutions(self) -> float:
        """Shaft revolutions over the whole profile."""
        return float(self._breakpoint_angles()[-1] / (2 * np.pi))

    def to_dict(self) -> dict[str, Any]:
        """Plain data (for cache keys)."""
        return {"times_s": list(self.times_s), "speeds_rpm": list(self.speeds_rpm)}


def _ramp_args(where: str, names: tuple[str, str], a: float, b: float, rate_rpm_s: float,
               hold_s: float) -> tuple[float, float, float, float]:
    """A ramp's two end speeds, its rate (its size) and its hold, checked."""
    a = checks.speed_rpm(a, where, name=names[0])
    b = checks.speed_rpm(b, where, name=names[1])
    hold_s = checks.finite(hold_s, where, "hold_s", low=0)
    rate = abs(checks.finite(rate_rpm_s, "SpeedProfile", "rate_rpm_s",
                             allowed="a finite rate != 0 rev/min per second"))
    if not rate > 0:
        raise InputError(f"SpeedProfile: rate_rpm_s = {rate_rpm_s!r}: allowed: a finite rate != 0 rev/min per second")
    return a, b, rate, hold_s
