"""The paper's reported numbers as data: its tables and the speeds and frequencies in its text.

The numbers live in ``data/paper/*.csv``, transcribed as printed, with a ``source`` column on every
row and a ``note`` column for each typo or ambiguity and how it was read; ``data/paper/README.md``
describes the files, their columns and the reading rules. This module only reads them (standard
library ``csv``, no pandas) and converts the known columns to int, float or bool, so that notebooks
and tests compare against one transcription instead of retyping numbers.
"""

from __future__ import annotations

import csv
import functools
from collections.abc import Callable
from typing import Any

from ..errors import InputError
from ..paths import PAPER_DATA

__all__ = ["paper_table", "paper_tables", "paper_value", "table5"]


def _bool(text: str) -> bool:
    if text == "true":
        return True
    if text == "false":
        return False
    raise ValueError("true or false")


# Columns with a type other than text; every other column stays a string ("" for an empty cell).
_CONVERT: dict[str, Callable[[str], Any]] = {
    "mode": int,
    "speed_rpm": int,
    "loading": int,
    "speed_from_rpm": int,
    "speed_to_rpm": int,
    "frequency_hz": float,
    "value": float,
    "from_inclusive": _bool,
    "to_inclusive": _bool,
    "synchronous": _bool,
}
_ALLOWED = {int: "an integer", float: "a number", _bool: "true or false"}

_TABLE5_KINDS = ("simulation", "experiment")


def paper_tables() -> list[str]:
    """Names of the transcribed tables (the CSV file stems in ``data/paper``), sorted.

    Examples
    --------
    >>> "table2_case1" in paper_tables() and "text_speeds" in paper_tables()
    True
    """
    return sorted(p.stem for p in PAPER_DATA.glob("*.csv"))


@functools.cache
def _read(name: str) -> tuple[tuple[tuple[str, Any], ...], ...]:
    """Parse one CSV once; rows are tuples so that no returned dict can alter the cache."""
    path = PAPER_DATA / f"{name}.csv"
    rows = []
    with path.open(newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        for row in reader:
            items = []
            for column, text in row.items():
                if column is None or text is None:
                    raise InputError(
                        f"{path.name}: line {reader.line_num}: wrong number of cells: allowed: "
                        f"one per column of the header ({', '.join(reader.fieldnames or ())})"
                    )
                convert = _CONVERT.get(column)
                if convert is None:
                    items.append((column, text))
                    continue
                try:
                    items.append((column, convert(text)))
                except ValueError:
                    raise InputError(
                        f"{path.name}: line {reader.line_num}: {column} = {text!r}: "
                        f"allowed: {_ALLOWED[convert]}"
                    ) from None
            rows.append(tuple(items))
    return tuple(rows)


def paper_table(name: str) -> list[dict[str, Any]]:
    """Rows of one transcribed table, with typed values.

    Parameters
    ----------
    name
        A CSV file stem in ``data/paper`` (``"table2_case1"``, ``"text_speeds"``, ...; a trailing
        ``.csv`` is accepted). :func:`paper_tables` lists them.

    Returns
    -------
    list of dict
        One dict per row, keyed by column, in file order. ``mode``, ``speed_rpm``,
        ``loading``, ``speed_from_rpm`` and ``speed_to_rpm`` are int; ``frequency_hz`` and
        ``value`` float; ``from_inclusive``, ``to_inclusive`` and ``synchronous`` bool; every other
        column a string. The dicts are fresh copies.

    Raises
    ------
    InputError
        If no such table exists (the message lists those that do), or a cell does not convert.

    Examples
    --------
    >>> rows = paper_table("table2_case1")
    >>> len(rows)
    36
    >>> [(r["branch"], r["frequency_hz"]) for r in rows
    ...  if r["model"] == "LMM" and r["mode"] == 3 and r["speed_rpm"] == 4000]
    [('BW', 93.12), ('FW', 125.71)]
    >>> paper_table("table9")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: paper_table: name = 'table9': allowed: one of table1_rig, ...
    """
    stem = name.removesuffix(".csv") if isinstance(name, str) else name
    names = paper_tables()
    if stem not in names:
        raise InputError(f"paper_table: name = {name!r}: allowed: one of {', '.join(names)}")
    return [dict(row) for row in _read(stem)]


def paper_value(case_or_condition: str, quantity: str) -> float:
    """One speed or frequency stated in the paper's text (``data/paper/text_speeds.csv``).

    Parameters
    ----------
    case_or_condition
        Which rotor and run: ``"case2_exp"``, ``"case2_sim"``, ``"case3_lmm"``, ``"case3_fem"``,
        ``"rig"``, ``"rig_linear"``, ``"lc1_sim"``, ``"lc2_sim"``, ``"lc1_exp"``, ``"lc2_exp"``
        (``data/paper/README.md`` says what each is).
    quantity
        The snake_case key of the value within that case, e.g. ``"whip_onset"``, ``"point_C"``.

    Returns
    -------
    float
        The value in its file unit, rev/min or Hz: the ``unit`` column of
        ``paper_table("text_speeds")``.

    Raises
    ------
    InputError
        For an unknown case or quantity; the message lists what exists.

    Examples
    --------
    >>> paper_value("case3_lmm", "whirl_frequency")  # Hz, at 2730 rev/min
    22.79
    >>> paper_value("lc2_exp", "second_mode_whip_onset")  # rev/min
    8438.0
    >>> paper_value("lc1_sim", "point_B")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: paper_value: quantity = 'point_B' for 'lc1_sim': allowed: one of ...
    """
    rows = paper_table("text_speeds")
    cases = sorted({r["case_or_condition"] for r in rows})
    if case_or_condition not in cases:
        raise InputError(
            f"paper_value: case_or_condition = {case_or_condition!r}: "
            f"allowed: one of {', '.join(cases)}"
        )
    mine = [r for r in rows if r["case_or_condition"] == case_or_condition]
    for r in mine:
        if r["quantity"] == quantity:
            return r["value"]
    raise InputError(
        f"paper_value: quantity = {quantity!r} for {case_or_condition!r}: allowed: one of "
        f"{', '.join(r['quantity'] for r in mine)}"
    )


def table5(loading: int, kind: str) -> list[dict[str, Any]]:
    """Table 5's speed ranges and frequency features for one loading condition and kind.

    Parameters
    ----------
    loading
        1 (in-phase disc unbalances) or 2 (out of phase), Fig. 9.
    kind
        ``"simulation"`` or ``"experiment"``.

    Returns
    -------
    list of dict
        The rows in order of speed, as :func:`paper_table` gives them: ``speed_from_rpm``,
        ``speed_to_rpm``, ``from_inclusive``, ``to_inclusive``, ``features`` (e.g.
        ``"fr; fn1; 2fr"``), ``synchronous``, ``category`` (``"synchronous"``, ``"fn1"``, ``"fn2"``
        or ``"fn1+fn2"``), ``source``, ``note``.

    Raises
    ------
    InputError
        For a loading condition other than 1 or 2, or another kind.

    Examples
    --------
    >>> [(r["speed_from_rpm"], r["category"]) for r in table5(2, "experiment")][-2:]
    [(8438, 'fn2'), (11719, 'fn1+fn2')]
    >>> table5(3, "simulation")
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: table5: loading = 3: allowed: 1 or 2
    """
    if isinstance(loading, bool) or loading not in (1, 2):
        raise InputError(f"table5: loading = {loading!r}: allowed: 1 or 2")
    if kind not in _TABLE5_KINDS:
        kinds = ", ".join(map(repr, _TABLE5_KINDS))
        raise InputError(f"table5: kind = {kind!r}: allowed: one of {kinds}")
    return [r for r in paper_table(f"table5_{kind}") if r["loading"] == loading]
