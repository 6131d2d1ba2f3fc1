"""The compiled form of the film models: the one entry point the integrators call, per film and per Newton step.

Each :class:`~rotorlib.bearings.base.FilmModel` has a ``kernel_id``; :func:`film_force_jac` branches on it (numba
compiles the branches once; the branch costs a comparison).
"""

from __future__ import annotations

import numba

from .short import capone_scalar_jac

__all__ = ["film_force_jac"]


@numba.njit(cache=True)
def film_force_jac(kind, x, y, dx, dy):
    """Force over sigma and its Jacobian (``j00..j13``: rows fx, fy; columns x, y, x', y') of film model ``kind``.

    The caller guarantees ``x**2 + y**2 < 1``; ``kind`` is a registered ``kernel_id`` (0: the short bearing).
    """
    if kind == 0:
        return capone_scalar_jac(x, y, dx, dy)
    # an unknown id cannot reach here (the description refuses an unknown model); NaN stops the run if it does
    nan = float("nan")
    return nan, nan, nan, nan, nan, nan, nan, nan, nan, nan
