"""Units said once: speed conversions and the figures' displacement unit.

The physics is in SI units and the API's speeds are in rev/min; every conversion between the two goes through this
module, written as the arithmetic the code has always done (``speed * pi / 30``), so that a result does not move by
one round-off when a module starts to use it.

Examples
--------
>>> rpm_to_rad_s(3000.0)  # doctest: +ELLIPSIS
314.159...
>>> rad_s_to_rpm(rpm_to_rad_s(3000.0))
3000.0
>>> rpm_to_hz(3000.0), hz_to_rpm(50.0)
(50.0, 3000.0)
>>> to_um(2.5e-5)  # doctest: +ELLIPSIS
25.0...
"""

from __future__ import annotations

import numpy as np

__all__ = ["DISPLACEMENT_UNIT", "UM_PER_M", "hz_to_rpm", "rad_s_to_rpm", "rpm_to_hz", "rpm_to_rad_s", "to_um"]

#: Micrometres per metre: figures show every displacement and amplitude in µm.
UM_PER_M = 1e6
#: The axis-label unit of every displacement and amplitude in the figures.
DISPLACEMENT_UNIT = "µm"


def rpm_to_rad_s(speed_rpm):
    """Shaft speed in rev/min to angular speed in rad/s (a number or an array)."""
    return speed_rpm * np.pi / 30


def rad_s_to_rpm(omega):
    """Angular speed in rad/s to shaft speed in rev/min (a number or an array)."""
    return omega * 30 / np.pi


def rpm_to_hz(speed_rpm):
    """Shaft speed in rev/min to the rotating frequency fr in Hz (a number or an array)."""
    return speed_rpm / 60


def hz_to_rpm(f_hz):
    """A frequency in Hz to the shaft speed in rev/min whose rotating frequency it is."""
    return f_hz * 60


def to_um(x_m):
    """A displacement in m to µm, the figures' unit (a number or an array)."""
    return x_m * UM_PER_M
