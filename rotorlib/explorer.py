"""The interactive explorer of notebook 08 (issue #7): one speed of one configuration, computed, drawn, steered.

The numbers, kept apart from the view (:mod:`rotorlib.explorer_view`: the figure and the widgets) so that they
are tested without widgets: no matplotlib, no ipywidgets here. :class:`ExplorerSettings` holds the slider values,
which are parameters of the description named as :mod:`rotorlib.parameters` names them (:func:`slider_names`: the
speed, every unbalance's magnitude and phase, every film's clearance and viscosity; for the paper's rig, the
unbalance of each disc, the phase of disc 2 against disc 1, the journal's clearance and viscosity);
:func:`compute_state` turns them into the rotor variant, integrates that one speed from its static equilibrium
(:func:`rotorlib.integrate`, the paper's 200 discarded + 100 recorded revolutions at 128 steps per revolution),
classifies the motion (:func:`rotorlib.regimes.classify`) and names the spectral lines of the journal's y
(:func:`rotorlib.peaks.named_components`), returning an :class:`ExplorerState`. Lines are named by the
references a sweep of that rotor would use (:meth:`rotorlib.sweeps.Sweep.regimes`, ``references="auto"``): the
paper's fn1 and fn2 at rest for one oil film with its spring stand-in (the rig), the rotor's own modes at this
speed, every film linearised there, otherwise (``"mode 1 FW"``...); :func:`compute_cascade` sweeps the same
configuration on a coarse speed grid (:func:`rotorlib.sweep`, cached on disk). A library error (a journal that
reaches the bearing wall, a divergence, a slider value the rotor description refuses) is kept in the result as its
one-line message; neither function raises for it.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .description import Rotor
from .errors import InputError, RotorlibError
from .modal import ModeLine, mode_references, named_at_rest, reference_frequencies
from .newmark import TimeResult, integrate
from .parameters import (
    PAPER_DEFAULT_SPEED_RPM,
    PAPER_SPEED_RANGE,
    apply,
    film_name,
    is_paper_shape,
    parameter,
    speed_range,
)
from .peaks import Components, find_peaks, name_peaks, named_components
from .regimes import Regime, classify
from .settings import PROTOCOL
from .signal import Spectrum, amplitude_spectrum
from .sweeps import Sweep, sweep

__all__ = [
    "CASCADE_SPEEDS",
    "DEFAULT_SPEED_RPM",
    "SPEED_RANGE",
    "CascadeState",
    "ExplorerSettings",
    "ExplorerState",
    "compute_cascade",
    "compute_state",
    "default_cascade_speeds",
    "slider_names",
]

SPEED_RANGE = PAPER_SPEED_RANGE
"""Speeds the explorer offers for the paper's shape (rev/min): the paper's sweeps (Sect. 4). Other rotors: their
own range (:func:`rotorlib.parameters.speed_range`)."""

DEFAULT_SPEED_RPM = PAPER_DEFAULT_SPEED_RPM
"""Start speed of the paper's shape: in oil whip under the first loading condition, synchronous under the second
(Table 5)."""

CASCADE_SPEEDS = tuple(float(s) for s in range(600, 16001, 100))
"""The coarse grid of the precomputed cascade (rev/min): 155 speeds, a few seconds on two cores."""


# ------------------------------------------------------------------------------------------------------------------
# Numerics
# ------------------------------------------------------------------------------------------------------------------


def _require(rotor: Any, who: str = "explorer") -> Rotor:
    """A Rotor with at least one oil film (the panels show a journal's orbit); else a one-line refusal."""
    if not isinstance(rotor, Rotor):
        raise InputError(f"{who}: got {type(rotor).__name__}: allowed: a Rotor (rotorlib.load_rotor)")
    if not rotor.journals:
        raise InputError(f"{who}: {rotor.name} has no oil-film bearing: allowed: a rotor with at least one (the "
                         "explorer shows a journal's orbit)")
    return rotor


def slider_names(rotor: Rotor) -> list[str]:
    """The parameters (:mod:`rotorlib.parameters` names) the explorer has a slider for, in the sliders' order.

    The speed, every unbalance's magnitude, the phases (for the paper's shape, one oil film and two unbalances: the
    phase of disc 2 from disc 1, ``phase_deg``, as the paper's loading conditions name it; otherwise every
    unbalance's angle), and the films' clearance and viscosity (one film: ``clearance``, ``viscosity``; several:
    each film's, ``journal[X].clearance``...).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> slider_names(load_rotor("data/rig.toml"))
    ['speed', 'unbalance[1].me', 'unbalance[2].me', 'phase_deg', 'clearance', 'viscosity']
    >>> slider_names(load_rotor("data/jeffcott_two_journals.toml"))  # doctest: +NORMALIZE_WHITESPACE
    ['speed', 'unbalance[1].me', 'unbalance[1].phase_deg', 'journal[A].clearance', 'journal[A].viscosity',
     'journal[B].clearance', 'journal[B].viscosity']
    """
    _require(rotor)
    n = len(rotor.unbalances)
    names = ["speed", *(f"unbalance[{i}].me" for i in range(1, n + 1))]
    names += ["phase_deg"] if is_paper_shape(rotor) else [f"unbalance[{i}].phase_deg" for i in range(1, n + 1)]
    if len(rotor.journals) == 1:
        return [*names, "clearance", "viscosity"]
    return names + [f"{film_name(rotor, i)}.{k}" for i in range(len(rotor.journals)) for k in ("clearance",
                                                                                              "viscosity")]


@dataclass(frozen=True)
class ExplorerSettings:
    """The values of the explorer's sliders, in SI units and rev/min.

    Attributes
    ----------
    speed_rpm : float
        Shaft speed (rev/min).
    me : tuple of float
        Magnitude of every unbalance, in the description's order (kg m, Eq. (4)).
    phase_deg : float or tuple of float
        For the paper's shape (one oil film, two unbalances): the angle of the unbalance of disc 2 from that of
        disc 1 (deg), 0 the paper's first loading condition, 180 its second (Sect. 4, Fig. 9); disc 1 keeps its
        angle. For any other rotor, the angle of every unbalance.
    clearance, viscosity : float or tuple of float
        Radial clearance (m) and oil viscosity (Pa s): of the film, or of each film (in ``rotor.journals`` order)
        of a rotor with several.
    films : tuple of str
        The films' names (``journal[A]``...), for the text; not compared.

    :meth:`values` gives them by parameter name (:mod:`rotorlib.parameters`), :meth:`from_values` reads them so.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> s = ExplorerSettings.default(load_rotor("data/rig.toml"))
    >>> s.speed_rpm, s.me, s.phase_deg, s.clearance, s.viscosity
    (5000.0, (0.00011838, 0.00011838), 0.0, 0.0003, 0.04)
    >>> from dataclasses import replace
    >>> s.configuration == replace(s, speed_rpm=3000.0).configuration   # the speed is not configuration
    True
    >>> j = ExplorerSettings.default(load_rotor("data/jeffcott_two_journals.toml"))
    >>> j.speed_rpm, j.me, j.phase_deg, j.clearance, j.viscosity
    (2380.0, (0.0002,), (0.0,), (5e-05, 5e-05), (0.02, 0.02))
    """

    speed_rpm: float
    me: tuple[float, ...]
    phase_deg: float | tuple[float, ...]
    clearance: float | tuple[float, ...]
    viscosity: float | tuple[float, ...]
    films: tuple[str, ...] = field(default=(), compare=False)

    @classmethod
    def default(cls, rotor: Rotor, speed_rpm: float | None = None) -> ExplorerSettings:
        """The rotor as described (its unbalances, films) at ``speed_rpm`` (default: the rotor's start speed,
        :func:`rotorlib.parameters.speed_range`; 5,000 rev/min for the paper's shape)."""
        _require(rotor)
        start = speed_range(rotor)[2] if speed_rpm is None else speed_rpm
        values = {n: parameter(rotor, n, "explorer").value for n in slider_names(rotor)[1:]}
        return cls.from_values(rotor, float(start), values)

    @classmethod
    def from_values(cls, rotor: Rotor, speed_rpm: float, values: Mapping[str, float]) -> ExplorerSettings:
        """Settings from the values of :func:`slider_names` (but the speed), by name.

        Examples
        --------
        >>> from rotorlib import load_rotor
        >>> rig = load_rotor("data/rig.toml")
        >>> s = ExplorerSettings.from_values(rig, 3000.0, {**ExplorerSettings.default(rig).values(rig),
        ...                                                 "phase_deg": 180.0})
        >>> s.phase_deg, s.speed_rpm
        (180.0, 3000.0)
        """
        names = slider_names(rotor)[1:]
        if set(values) != set(names):
            raise InputError(f"ExplorerSettings.from_values: names {sorted(values)}: allowed: exactly "
                             f"{', '.join(names)}")
        n = len(rotor.unbalances)
        me = tuple(float(values[f"unbalance[{i}].me"]) for i in range(1, n + 1))
        phase = (float(values["phase_deg"]) if "phase_deg" in values else
                 tuple(float(values[f"unbalance[{i}].phase_deg"]) for i in range(1, n + 1)))
        if len(rotor.journals) == 1:
            film = (float(values["clearance"]), float(values["viscosity"]))
        else:
            film = tuple(tuple(float(values[f"{film_name(rotor, i)}.{k}"]) for i in range(len(rotor.journals)))
                         for k in ("clearance", "viscosity"))
        films = tuple(film_name(rotor, i) for i in range(len(rotor.journals)))
        return cls(float(speed_rpm), me, phase, *film, films=films)

    def values(self, base: Rotor) -> dict[str, float]:
        """The settings but the speed, by parameter name (:func:`slider_names`), checked against ``base``'s shape."""
        names = slider_names(base)[1:]
        n, nf = len(base.unbalances), len(base.journals)
        flat: list[Any] = list(_seq(self.me, n, "me"))
        flat += [self.phase_deg] if "phase_deg" in names else list(_seq(self.phase_deg, n, "phase_deg"))
        if nf == 1:
            flat += [self.clearance, self.viscosity]
        else:
            for c, v in zip(_seq(self.clearance, nf, "clearance"), _seq(self.viscosity, nf, "viscosity"), strict=True):
                flat += [c, v]
        return dict(zip(names, flat, strict=True))

    @property
    def configuration(self) -> tuple[float, ...]:
        """Everything but the speed: what the precomputed cascade depends on."""
        return tuple(v for f in (self.me, self.phase_deg, self.clearance, self.viscosity)
                     for v in (f if isinstance(f, tuple) else (f,)))

    def rotor(self, base: Rotor) -> Rotor:
        """The variant of ``base`` with these unbalances and films (:func:`rotorlib.parameters.apply`).

        Raises the description's :class:`~rotorlib.errors.RotorFileError` for a value it refuses (a negative
        unbalance, a clearance or viscosity <= 0).

        Examples
        --------
        >>> from rotorlib import load_rotor
        >>> base = load_rotor("data/rig.toml")
        >>> from dataclasses import replace
        >>> v = replace(ExplorerSettings.default(base), phase_deg=180.0, viscosity=0.048).rotor(base)
        >>> [u.phase_deg for u in v.unbalances], v.journal.viscosity
        ([0.0, 180.0], 0.048)
        """
        _require(base)
        return apply(base, self.values(base), "explorer")

    def describe(self) -> str:
        """One line: the configuration in the paper's units."""
        if not isinstance(self.phase_deg, tuple):  # the paper's shape
            return (f"me1 = {self.me[0]:.3e} kg m, me2 = {self.me[1]:.3e} kg m, phase {self.phase_deg:g} deg, "
                    f"c = {self.clearance * 1e6:.3g} µm, η = {self.viscosity:.3g} Pa s")
        return "; ".join(self._lines())

    def _lines(self) -> list[str]:
        """The configuration, a few lines of at most 46 characters (the text panel's width)."""
        if not isinstance(self.phase_deg, tuple):  # the paper's shape
            return [f"me1 = {self.me[0]:.3e} kg m, me2 = {self.me[1]:.3e} kg m",
                    f"phase of disc 2: {self.phase_deg:g} deg",
                    f"c = {self.clearance * 1e6:.3g} µm, η = {self.viscosity:.3g} Pa s"]
        lines = [f"me{i} = {m:.3e} kg m at {p:g} deg" for i, (m, p) in enumerate(zip(self.me, self.phase_deg,
                                                                                       strict=True), 1)]
        cs = self.clearance if isinstance(self.clearance, tuple) else (self.clearance,)
        vs = self.viscosity if isinstance(self.viscosity, tuple) else (self.viscosity,)
        names = self.films or tuple(f"film {i}" for i in range(1, len(cs) + 1))
        return lines + [f"{f}: c = {c * 1e6:.3g} µm, η = {v:.3g} Pa s" for f, c, v in zip(names, cs, vs, strict=True)]


def _seq(v: Any, n: int, name: str) -> tuple[Any, ...]:
    """``v`` as n values (one per unbalance or film); a wrong count is refused in one line."""
    if not isinstance(v, tuple | list) or len(v) != n:
        raise InputError(f"explorer: {name} = {v!r}: allowed: a tuple of {n} values (one per "
                         f"{'unbalance' if name in ('me', 'phase_deg') else 'film'})")
    return tuple(v)


@dataclass
class ExplorerState:
    """One computed explorer state (:func:`compute_state`).

    Attributes
    ----------
    settings : ExplorerSettings
    rotor : Rotor or None
        The variant integrated (None when the settings were refused).
    run : TimeResult or None
        Journal (``x5, y5``) and disc records of the recorded revolutions; None after an error.
    regime : Regime or None
        The motion of the journal orbit, as :meth:`rotorlib.sweeps.Sweep.regimes` classifies it.
    spectrum : Spectrum or None
        Amplitude spectrum of the journal's y (the paper's point 5, drawn in the spectrum panel).
    components : Components or None
        Its named lines (``fr``, ``fn1``, ``fr-fn1``, ...).
    fn_ref_hz : tuple of float or None
        fn1 and fn2 of the variant at rest with the journal as its spring, the references for naming lines, for a
        rotor named so (one oil film with its spring stand-in, the rig); None for one named by its modes.
    error : str or None
        The library's one-line message when the speed could not be computed (contact, divergence, refused value).
    film : int
        Index in ``rotor.journals`` of the film whose orbit the state classifies and the panels show.
    seconds : dict
        Wall time of the steps: ``integrate`` (variant, model, static equilibrium, time integration, references)
        and ``classify`` (regime, spectrum, names).
    modes : tuple of ModeLine or None
        For a rotor named by its modes: the variant's modes at this speed, every film linearised at its static
        equilibrium (:func:`rotorlib.modal.mode_references`), the references for naming lines; the ``fn1`` and
        ``fn2`` of the components are then the lines of the modes :attr:`Regime.mode_labels` names. None for
        the paper's references.
    """

    settings: ExplorerSettings
    rotor: Rotor | None
    run: TimeResult | None
    regime: Regime | None
    spectrum: Spectrum | None
    components: Components | None
    fn_ref_hz: tuple[float, float] | None
    error: str | None
    seconds: dict[str, float] = field(default_factory=dict)
    film: int = 0
    modes: tuple[ModeLine, ...] | None = None

    @property
    def ok(self) -> bool:
        """The speed ran to the end and was classified."""
        return self.error is None

    @property
    def journal_node(self) -> int | None:
        """Node of the film shown."""
        return None if self.rotor is None else self.rotor.journals[self.film].node

    @property
    def clearance(self) -> float | None:
        """Radial clearance of the film shown (m)."""
        return None if self.rotor is None else self.rotor.journals[self.film].clearance

    @property
    def max_eccentricity(self) -> float | None:
        """Largest eccentricity ratio of the film shown over the recorded revolutions (None after an error)."""
        if self.run is None:
            return None
        n = self.journal_node
        return float(np.max(np.hypot(self.run[f"x{n}"], self.run[f"y{n}"])) / self.clearance)

    def regime_line(self) -> str:
        """Kind and category of the motion, with its strongest sub-synchronous line (or the error)."""
        if not self.ok:
            return f"not computed: {self.error}"
        r = self.regime
        kind = f"period-{r.period}" if r.kind == "period-n" else r.kind
        line = f"{kind}, {r.category}"
        if r.sub_hz is not None:
            line += f"; sub-synchronous line {r.sub_hz:.3g} Hz = {r.sub_ratio:.2f} fr"
        return line

    def summary(self, max_components: int = 6) -> str:
        """What the text panel shows: speed, regime, named components, journal eccentricity, configuration.

        Lines of at most 46 characters (the panel's width), but for an error message.
        """
        s = self.settings
        lines = [f"Speed {s.speed_rpm:,.0f} rev/min (fr = {s.speed_rpm / 60:.3g} Hz)"]
        if self.ok:
            r = self.regime
            kind = f"period-{r.period}" if r.kind == "period-n" else r.kind
            line = f"Regime: {kind}, category {r.category}"
            # a category by modes may be long ("mode 1 FW+mode 2 FW"): on its own line then
            lines += [line] if len(line) <= 46 else [f"Regime: {kind},", f"  category {r.category}"]
            if r.sub_hz is not None:
                lines.append(f"  sub-synchronous line {r.sub_hz:.3g} Hz = {r.sub_ratio:.2f} fr")
            named = [p for p in self.components.peaks if p.name is not None][:max_components]
            lines.append(f"Named components of y{self.journal_node}, strongest first:")
            lines += [f"  {p.name:<10s} {p.freq_hz:7.3g} Hz {p.amplitude * 1e6:7.3g} µm" for p in named]
            e = self.max_eccentricity
            which = "Journal" if len(self.rotor.journals) == 1 else film_name(self.rotor, self.film)
            lines.append(f"{which}: eccentricity ratio up to {e:.2f},")
            lines.append(f"  thinnest film {(1 - e) * self.clearance * 1e6:.3g} µm")
        else:
            lines.append(f"Regime: {self.regime_line()}")
        lines += ["Configuration:", *(f"  {t}" for t in s._lines())]
        if self.fn_ref_hz is not None:
            lines.append(f"References: fn1 = {self.fn_ref_hz[0]:.3g} Hz, fn2 = {self.fn_ref_hz[1]:.3g} Hz")
        elif self.modes is not None:
            lines += self._mode_lines()
        return "\n".join(lines)

    def _mode_lines(self, shown: int = 4) -> list[str]:
        """The modes at this speed (the lowest ``shown``) and the ones the fn1, fn2 lines belong to."""
        lines = ["Modes at this speed (Hz, growth 1/s):"]
        lines += [f"  {m.label:<10s} {m.freq_hz:7.3g} Hz {m.real:+8.3g}" for m in self.modes[:shown]]
        labels = self.regime.mode_labels if self.ok and self.regime.mode_labels else ()
        lines += [f"  {k}: line of {lab}" for k, lab in zip(("fn1", "fn2"), labels, strict=False) if lab]
        return lines


def _journal_dofs(rotor: Rotor, film: int) -> tuple[str, ...]:
    """Journal and disc translations (the sweep's default DOFs): the film shown first, the other films, the
    unbalanced nodes."""
    nodes = [rotor.journals[film].node, *(j.node for j in rotor.journals), *(u.node for u in rotor.unbalances)]
    return tuple(f"{d}{n}" for n in dict.fromkeys(nodes) for d in ("x", "y"))


def _film(rotor: Rotor, film: int | str | None) -> int:
    """Index of the film to show: ``film`` by index, label or ``node<k>`` (Rotor.journal_index), default the first."""
    return 0 if film is None else rotor.journal_index(film)


def compute_state(
    rotor: Rotor,
    settings: ExplorerSettings,
    *,
    revolutions: int = PROTOCOL.revolutions,
    discard: int = PROTOCOL.discard,
    steps_per_rev: int = PROTOCOL.steps_per_rev,
    model: str = "lmm",
    film: int | str | None = None,
) -> ExplorerState:
    """Integrate one speed of the configuration given by ``settings`` and classify its motion.

    The same steps as a sweep takes for one of its speeds (:func:`rotorlib.sweep` and
    :meth:`~rotorlib.sweeps.Sweep.regimes`): the variant (:meth:`ExplorerSettings.rotor`) from its static
    equilibrium at this speed, ``discard`` revolutions of transient, ``revolutions`` recorded; the regime of the
    journal orbit with the references a sweep's ``references="auto"`` rule picks (:mod:`rotorlib.sweeps`): the
    variant's fn1 and fn2 at rest for one oil film with its spring stand-in (the rig), else the variant's modes at
    this speed (:func:`rotorlib.modal.mode_references`, ``"mode 1 FW"``...); the named lines of the journal's y
    spectrum (by the modes: ``fn1``, ``fn2`` are the lines of the modes the regime names).

    Parameters
    ----------
    rotor
        The base description (``data/rig.toml``); the settings replace its unbalances and journal film.
    settings
        Slider values.
    revolutions, discard, steps_per_rev
        Recorded and discarded revolutions, Newmark steps per revolution (the paper's 100, 200, 128). Fewer
        discarded revolutions do not leave a settled regime everywhere (see notebook 08).
    model : {"lmm", "fem"}
    film
        The film whose orbit is classified and shown (index, label or ``"node<k>"``); default the first.

    Returns
    -------
    ExplorerState
        With ``error`` set, and no records, when the library refused the settings or the integration failed
        (the journal reached the wall, the iteration diverged): the UI shows that message.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> base = load_rotor("data/rig.toml")
    >>> st = compute_state(base, ExplorerSettings.default(base, 3000), revolutions=30, discard=20, steps_per_rev=64)
    >>> st.ok, st.run.q.shape, st.regime.category
    (True, (1920, 6), 'fn1')
    >>> from dataclasses import replace
    >>> bad = compute_state(base, replace(ExplorerSettings.default(base), viscosity=-0.04))
    >>> bad.ok, bad.run is None, bad.error  # doctest: +ELLIPSIS
    (False, True, 'Paper rig (Table 1): with_journal: journal.viscosity = -0.04: allowed: a number > 0...')

    A rotor with two films is named by its modes at the speed (above its linear threshold, about 4,320 rev/min,
    its first forward mode grows):

    >>> j = load_rotor("data/jeffcott_two_journals.toml")
    >>> st = compute_state(j, ExplorerSettings.default(j, 5000), revolutions=30, discard=20, steps_per_rev=64)
    >>> st.fn_ref_hz, [m.label for m in st.modes[:3]]
    (None, ['mode 1 FW', 'mode 1 BW', 'mode 2 FW'])
    """
    t0 = time.perf_counter()
    variant = None
    k = _film(_require(rotor), film)
    fn_ref_hz = modes = None
    try:
        variant = settings.rotor(rotor)
        run = integrate(variant, settings.speed_rpm, revolutions, steps_per_rev, discard,
                        dofs=_journal_dofs(variant, k), model=model)
        if named_at_rest(variant):
            fn_ref_hz = reference_frequencies(variant, model)
        else:  # one speed: computed here rather than read from (and written to) the disk cache
            modes = tuple(mode_references(variant, [settings.speed_rpm], model, cache=False).at(0))
    except RotorlibError as e:
        return ExplorerState(settings, variant, None, None, None, None, None, str(e),
                             {"integrate": time.perf_counter() - t0, "classify": 0.0}, k, modes)
    t1 = time.perf_counter()
    n = variant.journals[k].node
    fr = settings.speed_rpm / 60
    try:
        if modes is None:
            regime = classify(run[f"x{n}"], run[f"y{n}"], steps_per_rev, fr, *fn_ref_hz)
            spectrum = amplitude_spectrum(run[f"y{n}"], steps_per_rev * fr)
            components = named_components(spectrum, fr, *fn_ref_hz)
        else:
            regime = classify(run[f"x{n}"], run[f"y{n}"], steps_per_rev, fr, modes=modes)
            spectrum = amplitude_spectrum(run[f"y{n}"], steps_per_rev * fr)
            components = _components_by_modes(spectrum, fr, regime)
    except RotorlibError as e:  # e.g. too few revolutions for the Poincaré test
        return ExplorerState(settings, variant, None, None, None, None, fn_ref_hz, str(e),
                             {"integrate": t1 - t0, "classify": time.perf_counter() - t1}, k, modes)
    return ExplorerState(settings, variant, run, regime, spectrum, components, fn_ref_hz, None,
                         {"integrate": t1 - t0, "classify": time.perf_counter() - t1}, k, modes)


def _components_by_modes(spectrum: Spectrum, fr: float, regime: Regime) -> Components:
    """The lines of one spectrum named from the regime's mode lines: ``fn1``, ``fn2`` are the observed lines of
    the modes :attr:`Regime.mode_labels` names (:func:`rotorlib.regimes.classify`'s rule, its default
    thresholds), so the y spectrum's names agree with the regime's."""
    peaks = find_peaks(spectrum)
    named = name_peaks(peaks, fr, regime.fn1_hz, regime.fn2_hz, resolution_hz=spectrum.resolution_hz)
    return Components(named, float(fr), regime.fn1_hz, regime.fn2_hz, spectrum.resolution_hz)


@dataclass
class CascadeState:
    """The precomputed cascade of one configuration (:func:`compute_cascade`).

    Attributes
    ----------
    configuration : tuple of float
        :attr:`ExplorerSettings.configuration` it belongs to.
    sweep : Sweep or None
        The journal's y at every grid speed (failed speeds are in ``sweep.errors``); None when the settings were
        refused.
    error : str or None
        The library's message when there is no cascade to draw.
    seconds : float
        Wall time (integration, or reading the disk cache).
    """

    configuration: tuple[float, ...]
    sweep: Sweep | None
    error: str | None
    seconds: float

    @property
    def from_cache(self) -> bool:
        return bool(self.sweep is not None and self.sweep.from_cache)


def default_cascade_speeds(rotor: Rotor) -> tuple[float, ...]:
    """The default cascade grid of a rotor: :data:`CASCADE_SPEEDS` for the paper's shape, otherwise its speed range
    (:func:`rotorlib.parameters.speed_range`) in about 150 steps of 1, 2 or 5 x 10^k rev/min.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> g = default_cascade_speeds(load_rotor("data/jeffcott_two_journals.toml"))
    >>> g[0], g[-1], g[1] - g[0], len(g)
    (200.0, 7200.0, 50.0, 141)
    """
    if is_paper_shape(_require(rotor)):
        return CASCADE_SPEEDS
    lo, hi, _ = speed_range(rotor)
    raw = (hi - lo) / (len(CASCADE_SPEEDS) - 1)
    decade = 10.0 ** math.floor(math.log10(raw))
    step = min((m * decade for m in (1, 2, 5, 10)), key=lambda x: abs(math.log(x / raw)))  # the nearest
    return tuple(float(v) for v in np.arange(lo, hi + step / 2, step))


def compute_cascade(
    rotor: Rotor,
    settings: ExplorerSettings,
    speeds_rpm: Sequence[float] | None = None,
    *,
    revolutions: int = PROTOCOL.revolutions,
    discard: int = PROTOCOL.discard,
    steps_per_rev: int = PROTOCOL.steps_per_rev,
    model: str = "lmm",
    cache: bool = True,
    film: int | str | None = None,
) -> CascadeState:
    """Sweep the configuration of ``settings`` over ``speeds_rpm`` (its speed is not used), recording the journal's y.

    :func:`rotorlib.sweep` with the variant's journal y only (the cascade's DOF: 16 MB on disk for the default grid
    instead of 95 MB for six DOFs), cached on disk, so returning to a configuration seen before costs a file read.
    ``speeds_rpm`` defaults to :func:`default_cascade_speeds`; ``film`` is the film whose y is recorded (default the
    first).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> base = load_rotor("data/rig.toml")
    >>> c = compute_cascade(base, ExplorerSettings.default(base), [2000, 6000], revolutions=16, discard=4,
    ...                     steps_per_rev=64, cache=False)
    >>> c.error, c.sweep.dofs, c.sweep.ok.tolist()
    (None, ('y5',), [True, True])
    """
    t0 = time.perf_counter()
    k = _film(_require(rotor), film)
    speeds_rpm = default_cascade_speeds(rotor) if speeds_rpm is None else speeds_rpm
    try:
        variant = settings.rotor(rotor)
        sw = sweep(variant, list(speeds_rpm), model=model, revolutions=revolutions, discard=discard,
                   steps_per_rev=steps_per_rev, dofs=(f"y{variant.journals[k].node}",), cache=cache, progress=False)
    except RotorlibError as e:
        return CascadeState(settings.configuration, None, str(e), time.perf_counter() - t0)
    error = None if sw.ok.any() else f"every speed of the cascade failed, e.g. {next(iter(sw.errors.values()))}"
    return CascadeState(settings.configuration, sw, error, time.perf_counter() - t0)
