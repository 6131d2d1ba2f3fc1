"""Reproducible inference of the geometry the paper leaves out (its Figs. 1a and 5 are missing from the text).

Each function starts from a description whose known values carry their provenance, computes the unknown ones from
what the paper does state, and returns them together with the residuals, so that the TOML files in ``data/`` can
record the inferred values and ``tests/test_calibrate.py`` can check that they still follow from the stated ones.

The rig (Sect. 2, Table 1)
    * Shaft diameter: point 2 of Table 1 is a plain piece of shaft (``Jp2 / m2 = d^2 / 8`` for a solid cylinder,
      and its ``Jd2`` fits a 10 mm x 38 mm steel cylinder), so ``d = sqrt(8 Jp2 / m2) = 10.00 mm``.
    * E: not stated; structural steel, 210 GPa (Table 1 gives steel's density, 7800 kg/m^3); G from nu = 0.3.
    * Section lengths: the 26-element FEM of Sect. 3.3 puts the left bearing, discs and journal at nodes 4, 11, 19
      and 26 of 27, so a uniform mesh has sections of 3, 7, 8 and 7 elements and an end stub of 1. The lengths are
      the smallest change from that layout (least squares in log-length, scale free) that gives the two natural
      frequencies the paper states with the right bearing replaced by the left one: 28.6 and 105 Hz.

Case 2 (Sect. 3.2, Table 3, Muszynska's rig)
    * Bearings at the end points 1 and 4, discs at 2 and 3 (Table 3's masses: 0.07, 0.7, 0.7, 0.08 kg).
    * Shaft: steel (E = 210 GPa assumed, Table 3's density). Its massless LMM sections enter only through EI, so
      one common diameter is fitted with the lengths: an "equivalent steel diameter", not a measured one.
    * Section lengths and that diameter: least squares fit (log-frequency, equal weights) of the six LMM
      frequencies of Table 4 (0 and 4,000 rev/min) with 100 MN/m bearings. Four unknowns, six data.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares, minimize

from ..description import Rotor
from ..errors import RotorlibError
from ..modal import eigen
from ..model import build_model, undamped_frequencies
from ..units import rpm_to_rad_s

__all__ = [
    "CASE2_TABLE4_LMM_HZ",
    "RIG_LAYOUT_ELEMENTS",
    "RIG_TARGET_HZ",
    "CalibrationResult",
    "calibrate_case2",
    "calibrate_rig",
    "shaft_diameter_from_point",
]

RIG_TARGET_HZ = (28.6, 105.0)  # paper Sect. 2, last paragraph
RIG_LAYOUT_ELEMENTS = (3, 7, 8, 7, 1)  # FEM nodes 1, 4, 11, 19, 26, 27 (Sect. 3.3)
# Table 4, LMM columns: (0 rev/min mode 1, mode 2), (4,000 rev/min BW1, FW1, BW2, FW2)
CASE2_TABLE4_LMM_HZ = (22.71, 77.26, 19.64, 25.62, 70.35, 81.42)


@dataclass
class CalibrationResult:
    """Inferred section lengths (m) and shaft diameter (m), the frequencies they give (Hz) beside their targets."""

    lengths: tuple[float, ...]
    diameter: float
    frequencies_hz: tuple[float, ...]
    targets_hz: tuple[float, ...]
    prior_lengths: tuple[float, ...] | None = None

    @property
    def relative_errors(self) -> np.ndarray:
        """``frequency / target - 1`` per target."""
        return np.array(self.frequencies_hz) / np.array(self.targets_hz) - 1


def shaft_diameter_from_point(mass: float, Jp: float) -> float:
    """Diameter of a solid cylinder of mass ``mass`` and polar inertia ``Jp`` (``Jp = m d^2 / 8``).

    Examples
    --------
    >>> round(shaft_diameter_from_point(0.02343, 0.2929e-6) * 1e3, 3)   # Table 1, point 2: mm
    10.0
    """
    return float(np.sqrt(8 * Jp / mass))


def _with_lengths(rotor: Rotor, lengths: np.ndarray, diameter: float | None = None) -> Rotor:
    secs = tuple(
        dataclasses.replace(s, length=float(l), outer_diameter=s.outer_diameter if diameter is None else diameter)
        for s, l in zip(rotor.sections, lengths, strict=True)
    )
    return rotor.replace(sections=secs)


def _rest_frequencies(rotor: Rotor, n: int = 2) -> np.ndarray:
    """Undamped natural frequencies (Hz) of the x-plane at rest, journal as a spring (LMM)."""
    m = build_model(rotor.replace(damping=None), "lmm", "spring")
    h = m.n_dof // 2
    w = undamped_frequencies(m.M[:h, :h], m.K[:h, :h])
    return w[:n] / (2 * np.pi)


def calibrate_rig(rotor: Rotor, targets_hz: tuple[float, float] = RIG_TARGET_HZ) -> CalibrationResult:
    """Section lengths of the paper's rig: least change from the uniform-mesh layout meeting fn1, fn2.

    Only the four LMM sections are solved for; the FEM-only end stub is one element as long as the mean element
    of the section before it.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> res = calibrate_rig(load_rotor("data/rig.toml"))
    >>> [round(f, 4) for f in res.frequencies_hz]
    [28.6, 105.0]
    """
    counts = np.array(RIG_LAYOUT_ELEMENTS[:4], dtype=float)
    base = rotor.replace(sections=tuple(s for s in rotor.sections if s.lmm))

    def freqs(logl: np.ndarray) -> np.ndarray:
        return _rest_frequencies(_with_lengths(base, np.exp(logl)))

    # scale alone first: the uniform layout whose first frequency is fn1 (frequencies go as le^-3/2)
    le = 0.025
    for _ in range(30):
        f1 = freqs(np.log(counts * le))[0]
        le *= (f1 / targets_hz[0]) ** (2 / 3)
    prior = np.log(counts * le)

    def change(logl: np.ndarray) -> np.ndarray:
        d = logl - prior
        return d - d.mean()  # an overall scale is free; only the change of proportions counts

    def constraint(logl: np.ndarray) -> np.ndarray:
        return np.log(freqs(logl) / np.array(targets_hz))

    def constraint_jacobian(logl: np.ndarray, h: float = 1e-4) -> np.ndarray:
        # central differences: truncation ~h^2 = 1e-8 and round-off ~1e-15/h = 1e-11 of the O(1) entries; SLSQP's
        # own one-sided ones (h ~ 1.5e-8, error ~1e-7) left it wandering until its iteration limit, at a point
        # that moved by ~1 um from one CPU or BLAS kernel to another
        return np.array([(constraint(logl + h * e) - constraint(logl - h * e)) / (2 * h) for e in np.eye(4)]).T

    # ftol 1e-12 of a deviation ~2e-3: the objective's round-off, carried in by the constraint's (~1e-14), is
    # ~1e-15, so this is reachable; it converges in ~10 iterations, to lengths that move by ~1 nm with round-off
    sol = minimize(lambda x: float(change(x) @ change(x)), prior, jac=lambda x: 2 * change(x), method="SLSQP",
                   constraints=[{"type": "eq", "fun": constraint, "jac": constraint_jacobian}],
                   options={"ftol": 1e-12, "maxiter": 100})
    if not sol.success:
        raise RotorlibError(f"calibrate_rig: the least-change fit to {targets_hz} Hz did not converge "
                            f"({sol.message}): allowed: targets that a change of the section lengths can meet")
    lengths = np.exp(sol.x)
    stub = [s for s in rotor.sections if not s.lmm]
    all_lengths = tuple(float(x) for x in lengths) + tuple(float(lengths[-1] / counts[-1]) for _ in stub)
    return CalibrationResult(
        lengths=all_lengths,
        diameter=rotor.sections[0].outer_diameter,
        frequencies_hz=tuple(float(f) for f in freqs(sol.x)),
        targets_hz=tuple(targets_hz),
        prior_lengths=tuple(float(x) for x in np.exp(prior)),
    )


def _case2_frequencies(rotor: Rotor) -> np.ndarray:
    m = build_model(rotor.replace(damping=None), "lmm", "spring")
    out = []
    for rpm in (0.0, 4000.0):
        lam, _ = eigen(m.M, rpm_to_rad_s(rpm) * m.J, m.K)
        f = np.sort(lam.imag[lam.imag > 1e-6]) / (2 * np.pi)
        out.append(f[:4])
    rest, spin = out
    return np.array([rest[0], rest[2], spin[0], spin[1], spin[2], spin[3]])


def calibrate_case2(rotor: Rotor, targets_hz: tuple[float, ...] = CASE2_TABLE4_LMM_HZ) -> CalibrationResult:
    """Section lengths and equivalent shaft diameter of Case 2 fitted to Table 4's LMM frequencies.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> res = calibrate_case2(load_rotor("data/case2_muszynska.toml"))
    >>> bool(np.all(np.abs(res.relative_errors) < 0.005))
    True
    """
    t = np.array(targets_hz)

    def rotor_of(x: np.ndarray) -> Rotor:
        return _with_lengths(rotor, np.exp(x[:-1]), float(np.exp(x[-1])))

    def resid(x: np.ndarray) -> np.ndarray:
        return np.log(_case2_frequencies(rotor_of(x)) / t)

    x0 = np.log([*(s.length for s in rotor.sections), rotor.sections[0].outer_diameter])
    sol = least_squares(resid, x0, xtol=1e-14, ftol=1e-14, gtol=1e-14)
    return CalibrationResult(
        lengths=tuple(float(x) for x in np.exp(sol.x[:-1])),
        diameter=float(np.exp(sol.x[-1])),
        frequencies_hz=tuple(float(f) for f in _case2_frequencies(rotor_of(sol.x))),
        targets_hz=tuple(targets_hz),
    )
