"""Fixtures for examples and tests: synthetic results that look like the library's, **not** rotor responses.

Contents
--------
:func:`example_sweep`
    A :class:`~rotorlib.sweeps.Sweep` of sums of sinusoids (a 1x orbit, a whip line from some speed on, failed
    speeds on request), for the doctests of the sweep's methods and of the figures.
:func:`example_atlas`
    A small regime atlas dataset (6 speeds x 3 phases) with the variables the atlas figures read.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .regimes import CATEGORIES
from .sweeps import Sweep

__all__ = ["example_atlas", "example_sweep"]


def example_sweep(
    speeds_rpm: Sequence[float] = (1000, 2000, 3000, 4000, 5000, 6000),
    *,
    revolutions: int = 24,
    steps_per_rev: int = 32,
    whip_from_rpm: float = 4500.0,
    whip_hz: float = 28.5,
    failed_rpm: Sequence[float] = (),
) -> Sweep:
    """A synthetic :class:`~rotorlib.sweeps.Sweep` for examples and tests: sums of sinusoids, **not** a rotor response.

    The journal (node 5, clearance 300 µm, fn1 = 28.6 Hz, fn2 = 105 Hz) runs a circular 1x orbit of
    20 µm radius with a 2 µm 2x line, 40 µm below the bearing centre; from ``whip_from_rpm`` on, a
    circular whip orbit of 100 µm at ``whip_hz`` is added. Speeds in ``failed_rpm`` get status 1
    (contact) and NaN from the middle of their record, as a failed sweep speed does.

    Examples
    --------
    >>> s = example_sweep(failed_rpm=(3000,))
    >>> s.q.shape, s.dofs, s.ok.tolist()
    ((6, 768, 2), ('x5', 'y5'), [True, True, False, True, True, True])
    """
    speeds = np.asarray(speeds_rpm, dtype=float)
    N, R = int(steps_per_rev), int(revolutions)
    rev = np.arange(N * R) / N  # time in revolutions
    q = np.empty((len(speeds), N * R, 2))
    for i, s in enumerate(speeds):
        th = 2 * np.pi * rev
        x = 20e-6 * np.cos(th) + 2e-6 * np.cos(2 * th)
        y = -40e-6 + 20e-6 * np.sin(th) + 2e-6 * np.sin(2 * th)
        if s >= whip_from_rpm:
            ph = 2 * np.pi * whip_hz * rev / (s / 60)
            x, y = x + 100e-6 * np.cos(ph), y + 100e-6 * np.sin(ph)
        q[i, :, 0], q[i, :, 1] = x, y
    status = np.zeros(len(speeds), dtype=int)
    errors = {}
    for s in failed_rpm:
        i = int(np.argmin(np.abs(speeds - s)))
        status[i] = 1
        q[i, N * R // 2 :] = np.nan
        errors[float(speeds[i])] = f"journal touches the bearing wall at {speeds[i]:g} rev/min (synthetic)"
    inputs = {"model": "example", "rotor": {"journal": {"node": 5, "clearance": 3e-4}}}
    return Sweep(speeds, ("x5", "y5"), q, N, R, 10, status, errors, np.ones(len(speeds)), inputs, (28.6, 105.0))


def example_atlas():
    """A small synthetic atlas dataset for the examples and tests: 6 speeds x 3 phases, **not** a rotor response.

    It has the variables and attributes of :meth:`rotorlib.atlas.Study.dataset` that the figures read:
    ``category``, ``status`` (one failed point), ``sub_hz``, ``peak_to_peak``, and the reference frequencies.

    Examples
    --------
    >>> ds = example_atlas()
    >>> dict(ds.sizes), int((ds.status > 0).sum())
    ({'speed_rpm': 6, 'phase_deg': 3}, 1)
    """
    import xarray as xr

    legend = {"flag_values": np.arange(-1, len(CATEGORIES), dtype=np.int8),
              "flag_meanings": " ".join(("none", *CATEGORIES))}
    s, n, w, b = (CATEGORIES.index(c) for c in ("synchronous", "fn1", "fn2", "fn1+fn2"))
    cat = np.array([[s, s, s], [n, n, n], [s, s, b], [s, s, -1], [n, s, w], [n, n, b]], dtype=np.int8)
    status = np.where(cat < 0, 1, 0).astype(np.int8)
    speeds = np.array([2000.0, 3000.0, 4000.0, 5000.0, 6000.0, 7000.0])
    fr = speeds[:, None] / 60 * np.ones((1, 3))
    sub = np.where(cat == n, 28.0, np.where(cat == w, 100.0, np.where(cat == b, 100.0, np.nan)))
    sub = np.where(cat == n, np.minimum(fr / 2, 28.0), sub)
    pp = np.where(cat == s, 20e-6, 150e-6) * (1 + np.arange(3))[None, :] / 2
    pp = np.where(status > 0, np.nan, pp)
    dims = ("speed_rpm", "phase_deg")
    return xr.Dataset(
        {"category": (dims, cat, legend), "status": (dims, status),
         "sub_hz": (dims, sub, {"units": "Hz"}), "peak_to_peak": (dims, pp, {"units": "m"})},
        coords={"speed_rpm": ("speed_rpm", speeds, {"units": "rev/min"}),
                "phase_deg": ("phase_deg", [0.0, 90.0, 180.0], {"units": "degree"}), "me": 1.1838e-4},
        attrs={"fn1_ref_hz": 28.5, "fn2_ref_hz": 102.0},
    )
