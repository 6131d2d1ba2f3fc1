"""Bearings as elements: the oil-film models behind one contract (:class:`~rotorlib.bearings.base.FilmModel`).

Linear bearings (full 2x2 stiffness and damping, optionally tabulated against speed) are plain data
(:class:`rotorlib.description.LinearBearing`) assembled into the linear matrices; oil films are nonlinear force
elements, one model per name in :data:`FILM_MODELS`, each bearing naming its own in the rotor file.

Examples
--------
>>> sorted(FILM_MODELS)
['short']
>>> film_model("short").kernel_id
0
"""

from __future__ import annotations

from ..errors import InputError
from .base import FilmModel
from .short import ShortBearing

__all__ = ["FILM_MODELS", "FilmModel", "film_model"]

_MODELS: dict[str, FilmModel] = {m.name: m for m in (ShortBearing(),)}
#: name -> one line on the model (the names a rotor file may give as a bearing's ``model``)
FILM_MODELS: dict[str, str] = {name: m.summary for name, m in _MODELS.items()}


def film_model(name: str) -> FilmModel:
    """The film model registered as ``name``."""
    if name not in _MODELS:
        raise InputError(f"film model {name!r}: allowed: one of {', '.join(repr(k) for k in _MODELS)}")
    return _MODELS[name]
