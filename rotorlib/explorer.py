"""The interactive explorer of notebook 08 (issue #7): one speed of one configuration, computed, drawn, steered.

Three layers, kept apart so that the numbers are tested without widgets and the figure without a kernel:

* **Numerics** (no matplotlib, no ipywidgets): :class:`ExplorerSettings` holds the slider values, which are
  parameters of the description named as :mod:`rotorlib.parameters` names them (:func:`slider_names`: the speed,
  every unbalance's magnitude and phase, every film's clearance and viscosity; for the paper's rig, the unbalance
  of each disc, the phase of disc 2 against disc 1, the journal's clearance and viscosity);
  :func:`compute_state` turns them into the rotor variant, integrates that one speed from its static equilibrium
  (:func:`rotorlib.integrate`, the paper's 200 discarded + 100 recorded revolutions at 128 steps per revolution),
  classifies the motion (:func:`rotorlib.regimes.classify`) and names the spectral lines of the journal's y
  (:func:`rotorlib.signal.named_components`), returning an :class:`ExplorerState`. Lines are named by the
  references a sweep of that rotor would use (:meth:`rotorlib.sweeps.Sweep.regimes`, ``references="auto"``): the
  paper's fn1 and fn2 at rest for one oil film with its spring stand-in (the rig), the rotor's own modes at this
  speed, every film linearised there, otherwise (``"mode 1 FW"``...); :func:`compute_cascade` sweeps
  the same configuration on a coarse speed grid (:func:`rotorlib.sweep`, cached on disk). A library error (a
  journal that reaches the bearing wall, a divergence, a slider value the rotor description refuses) is kept in
  the result as its one-line message; neither function raises for it.
* **Figure**: :class:`ExplorerFigure` draws a state in one matplotlib figure of five panels (waveform, orbit,
  Poincaré map, spectrum with named components, and the cascade map of the configuration with the current speed
  marked) with the :mod:`rotorlib.plots` functions, and redraws them in place: a speed change redraws the four
  one-speed panels and moves the marker, only a configuration change redraws the cascade. :func:`explorer_figure`
  is the static view (the notebook's figure before the widgets).
* **UI**: :class:`Explorer` wires ipywidgets sliders (``continuous_update=False``: an update on release), made from
  the description, to the two layers above. For a rotor with several oil films, the panels show one film's orbit
  (``film``, default the first) and the cascade its y. ipywidgets is imported inside it only, so the rest of
  rotorlib does not need it.

Failed speeds and configurations are shown, not hidden: the one-speed panels then hold the library's message and
the cascade marks its failed speeds with crosses.
"""

from __future__ import annotations

import contextlib
import io
import math
import textwrap
import time
from collections import OrderedDict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from .description import Rotor, load_rotor
from .errors import InputError, RotorlibError
from .modal import mode_references, named_at_rest, reference_frequencies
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
from .regimes import ModeLine, Regime, classify
from .signal import Components, Spectrum, amplitude_spectrum, find_peaks, name_peaks, named_components
from .sweeps import Sweep, sweep

if TYPE_CHECKING:  # the numerics never import matplotlib
    from matplotlib.figure import Figure

__all__ = [
    "CASCADE_SPEEDS",
    "DEFAULT_SPEED_RPM",
    "SPEED_RANGE",
    "CascadeState",
    "Explorer",
    "ExplorerFigure",
    "ExplorerSettings",
    "ExplorerState",
    "compute_cascade",
    "compute_state",
    "default_cascade_speeds",
    "explorer_figure",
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

DISPLAY_REVOLUTIONS = 10
"""Revolutions of the waveform panel (the last ones recorded: steady state)."""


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
    >>> s = ExplorerSettings.default(load_rotor("data/rig.toml"))
    >>> s.speed_rpm, s.me, s.phase_deg, s.clearance, s.viscosity
    (5000.0, (0.00011838, 0.00011838), 0.0, 0.0003, 0.04)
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
        >>> base = load_rotor("data/rig.toml")
        >>> v = replace(ExplorerSettings.default(base), phase_deg=180.0, viscosity=0.048).rotor(base)
        >>> [u.phase_deg for u in v.unbalances], v.journal.viscosity
        ([0.0, 180.0], 0.048)
        """
        _require(base)
        return apply(base, self.values(base), "explorer")

    def describe(self) -> str:
        """One line: the configuration in the paper's units."""
        if not isinstance(self.phase_deg, tuple):  # the paper's shape
            return (f"u1 = {self.me[0]:.3e} kg m, u2 = {self.me[1]:.3e} kg m, phase {self.phase_deg:g} deg, "
                    f"c = {self.clearance * 1e6:.3g} µm, η = {self.viscosity:.3g} Pa s")
        return "; ".join(self._lines())

    def _lines(self) -> list[str]:
        """The configuration, a few lines of at most 46 characters (the text panel's width)."""
        if not isinstance(self.phase_deg, tuple):  # the paper's shape
            return [f"u1 = {self.me[0]:.3e} kg m, u2 = {self.me[1]:.3e} kg m",
                    f"phase of disc 2: {self.phase_deg:g} deg",
                    f"c = {self.clearance * 1e6:.3g} µm, η = {self.viscosity:.3g} Pa s"]
        lines = [f"u{i} = {m:.3e} kg m at {p:g} deg" for i, (m, p) in enumerate(zip(self.me, self.phase_deg,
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
        equilibrium (:func:`rotorlib.sweeps.mode_references`), the references for naming lines; the ``fn1`` and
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
    revolutions: int = 100,
    discard: int = 200,
    steps_per_rev: int = 128,
    model: str = "lmm",
    film: int | str | None = None,
) -> ExplorerState:
    """Integrate one speed of the configuration given by ``settings`` and classify its motion.

    The same steps as a sweep takes for one of its speeds (:func:`rotorlib.sweep` and
    :meth:`~rotorlib.sweeps.Sweep.regimes`): the variant (:meth:`ExplorerSettings.rotor`) from its static
    equilibrium at this speed, ``discard`` revolutions of transient, ``revolutions`` recorded; the regime of the
    journal orbit with the references a sweep's ``references="auto"`` rule picks (:mod:`rotorlib.sweeps`): the
    variant's fn1 and fn2 at rest for one oil film with its spring stand-in (the rig), else the variant's modes at
    this speed (:func:`rotorlib.sweeps.mode_references`, ``"mode 1 FW"``...); the named lines of the journal's y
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
    >>> base = load_rotor("data/rig.toml")
    >>> st = compute_state(base, ExplorerSettings.default(base, 3000), revolutions=30, discard=20, steps_per_rev=64)
    >>> st.ok, st.run.q.shape, st.regime.category
    (True, (1920, 6), 'fn1')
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
    fn_ref = modes = None
    try:
        variant = settings.rotor(rotor)
        run = integrate(variant, settings.speed_rpm, revolutions, steps_per_rev, discard,
                        dofs=_journal_dofs(variant, k), model=model)
        if named_at_rest(variant):
            fn_ref = reference_frequencies(variant, model)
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
            regime = classify(run[f"x{n}"], run[f"y{n}"], steps_per_rev, fr, *fn_ref)
            spectrum = amplitude_spectrum(run[f"y{n}"], steps_per_rev * fr)
            components = named_components(spectrum, fr, *fn_ref)
        else:
            regime = classify(run[f"x{n}"], run[f"y{n}"], steps_per_rev, fr, modes=modes)
            spectrum = amplitude_spectrum(run[f"y{n}"], steps_per_rev * fr)
            components = _components_by_modes(spectrum, fr, regime)
    except RotorlibError as e:  # e.g. too few revolutions for the Poincaré test
        return ExplorerState(settings, variant, None, None, None, None, fn_ref, str(e),
                             {"integrate": t1 - t0, "classify": time.perf_counter() - t1}, k, modes)
    return ExplorerState(settings, variant, run, regime, spectrum, components, fn_ref, None,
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
    revolutions: int = 100,
    discard: int = 200,
    steps_per_rev: int = 128,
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


# ------------------------------------------------------------------------------------------------------------------
# Figure
# ------------------------------------------------------------------------------------------------------------------

_MOSAIC = [["wave", "orbit", "poincare"], ["spectrum", "cascade", "cascade"]]
_GRID = {"left": 0.075, "right": 0.985, "bottom": 0.08, "top": 0.86, "wspace": 0.33, "hspace": 0.45}
MARKER_COLOUR = "#ff7f0e"


class ExplorerFigure:
    """One figure of five panels for an explorer state, redrawn in place.

    The figure is a plain :class:`matplotlib.figure.Figure` (not registered with pyplot, so that a notebook shows
    it only where it is displayed). :meth:`show_state` redraws waveform, orbit, Poincaré map and spectrum and moves
    the speed marker on the cascade; :meth:`show_cascade` redraws the cascade (a configuration change only).

    Examples
    --------
    >>> base = load_rotor("data/rig.toml")
    >>> st = compute_state(base, ExplorerSettings.default(base, 3000), revolutions=30, discard=20, steps_per_rev=64)
    >>> f = ExplorerFigure()
    >>> f.show_state(st)
    >>> [f.axes[k].get_title() for k in ("orbit", "spectrum")]
    ['Journal orbit (node 5); dashed: clearance', 'Spectrum of y5, named components']
    >>> f.show_cascade(None, "no cascade here")
    >>> f.axes["cascade"].texts[0].get_text()
    'Cascade not available: no cascade here'
    """

    def __init__(self, figsize: tuple[float, float] = (10.0, 6.5), dpi: float = 88):
        from matplotlib.figure import Figure

        from . import plots

        self._plots = plots
        with plots.style():
            # a fixed layout, not the house style's constrained one: that one measures every tick label before
            # each draw, a third of the time of an update; these margins hold labels of up to six characters
            self.fig: Figure = Figure(figsize=figsize, dpi=dpi, layout="none")
            self.axes = self.fig.subplot_mosaic(_MOSAIC, width_ratios=[1.15, 1, 1],
                                                gridspec_kw=_GRID)
        self._colorbar = None
        self._marker = None
        self._marker_label = None
        self._cascade_range: tuple[float, float] | None = None
        self.cascade_placeholder()

    # -- one speed
    def show_state(self, state: ExplorerState) -> None:
        """Redraw the one-speed panels for ``state`` and move the cascade's speed marker to its speed."""
        P = self._plots
        with P.style():
            for k in ("wave", "orbit", "poincare", "spectrum"):
                self.axes[k].clear()
                self.axes[k].set_axis_on()
            if state.ok:
                run, n = state.run, state.journal_node
                # no legends (the titles say what the marks are): matplotlib's "best" place for a legend scans
                # every point of the orbit, 0.3 s of an update
                P.plot_waveform(run, f"y{n}", DISPLAY_REVOLUTIONS, self.axes["wave"], legend=None,
                                title=f"Waveform of y{n}, last {DISPLAY_REVOLUTIONS} rev.; dots: once per rev.")
                P.plot_orbit(run, n, None, self.axes["orbit"], clearance=state.clearance, legend=None,
                             start=False, title=f"Journal orbit (node {n}); dashed: clearance")
                P.plot_poincare(run, n, None, self.axes["poincare"],
                                title=f"Poincaré map, {run.q.shape[0] // run.steps_per_rev} revolutions")
                P.plot_spectrum(state.spectrum, self.axes["spectrum"], components=state.components,
                                fr_hz=state.settings.speed_rpm / 60, title=f"Spectrum of y{n}, named components")
            else:
                for k in ("wave", "orbit", "poincare", "spectrum"):
                    self.axes[k].set_axis_off()
                self.axes["orbit"].text(0.5, 0.5, _wrap(f"Not computed: {state.error}", 42),
                                        transform=self.axes["orbit"].transAxes, ha="center", va="center",
                                        color="#b30000", fontsize=9)
            self.fig.suptitle(f"{state.settings.speed_rpm:,.0f} rev/min: {_wrap(state.regime_line(), 110)}\n"
                              f"{state.settings.describe()}", fontsize=10)
            self._move_marker(state.settings.speed_rpm)

    def _move_marker(self, speed_rpm: float) -> None:
        if self._cascade_range is None:
            return
        ax = self.axes["cascade"]
        if self._marker is None:
            from matplotlib import patheffects

            self._marker = ax.axvline(speed_rpm, color=MARKER_COLOUR, lw=1.6, zorder=7)
            self._marker_label = ax.annotate("", (speed_rpm, 0.98), xycoords=("data", "axes fraction"),
                                             xytext=(3, 0), textcoords="offset points", ha="left", va="top",
                                             fontsize=8, color=MARKER_COLOUR, fontweight="bold",
                                             path_effects=[patheffects.withStroke(linewidth=2.0, foreground="black")])
        self._marker.set_xdata([speed_rpm, speed_rpm])
        self._marker_label.xy = (speed_rpm, 0.98)
        self._marker_label.set_text(f"{speed_rpm:,.0f}")

    # -- the configuration
    def show_cascade(self, sweep_: Sweep | None, error: str | None = None) -> None:
        """Redraw the cascade panel from a sweep of the configuration (or write why there is none)."""
        P = self._plots
        ax = self.axes["cascade"]
        with P.style():
            if self._colorbar is not None:
                self._colorbar.remove()
                self._colorbar = None
            ax.clear()
            ax.set_axis_on()
            self._marker = self._marker_label = None
            self._cascade_range = None
            if sweep_ is None or not sweep_.ok.any():
                ax.set_axis_off()
                ax.text(0.5, 0.5, _wrap(f"Cascade not available: {error or 'no speed ran to the end'}", 80),
                        transform=ax.transAxes, ha="center", va="center", color="#b30000", fontsize=9)
                return
            dof = sweep_.dofs[0]  # the film's y, the one DOF a cascade records
            P.plot_cascade_map(sweep_, dof=dof, ax=ax, title=f"Cascade of {dof}, this configuration "
                               f"({len(sweep_.speeds_rpm)} speeds); marker: this speed")
            mappables = [m for m in [*ax.images, *ax.collections] if getattr(m, "colorbar", None) is not None]
            self._colorbar = mappables[0].colorbar if mappables else None
            self._cascade_range = (float(sweep_.speeds_rpm.min()), float(sweep_.speeds_rpm.max()))

    def cascade_placeholder(self, text: str = "Cascade: computing...") -> None:
        """An empty cascade panel saying ``text`` (while the cascade of a new configuration is computed)."""
        ax = self.axes["cascade"]
        if self._colorbar is not None:
            self._colorbar.remove()
            self._colorbar = None
        ax.clear()
        ax.set_axis_off()
        self._marker = self._marker_label = None
        self._cascade_range = None
        ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", fontsize=9, color="0.3")

    @contextlib.contextmanager
    def _rendering(self):
        """The house style (tick marks and grid lines are made at the first draw, from the rc settings) without its
        constrained layout: matplotlib's savefig resets a figure without a layout engine to the rc's engine."""
        import matplotlib

        with self._plots.style(), matplotlib.rc_context({"figure.constrained_layout.use": False,
                                                         "figure.autolayout": False}):
            self.fig.set_layout_engine("none")
            yield

    def png(self, dpi: float | None = None) -> bytes:
        """The figure rendered as PNG (what the widget displays).

        zlib level 1: a third of the default level's encoding time, for a file 1.3 times as large.
        """
        buf = io.BytesIO()
        with self._rendering():
            self.fig.savefig(buf, format="png", dpi=dpi or self.fig.dpi, metadata={"Software": None},
                             pil_kwargs={"compress_level": 1})
        return buf.getvalue()

    def save(self, name: str, folder: str | None = None) -> Path:
        """Write the figure with :func:`rotorlib.plots.save_figure` (deterministic PNG) and return the path."""
        with self._rendering():
            return self._plots.save_figure(self.fig, name, folder)

    def _repr_png_(self) -> bytes:
        return self.png()


def _wrap(text: str, width: int) -> str:
    return "\n".join(textwrap.wrap(text, width)) or text


def explorer_figure(state: ExplorerState, cascade: CascadeState | None) -> ExplorerFigure:
    """The explorer's figure for one state and the cascade of its configuration (the notebook's static view).

    Display it as a cell's last expression (it renders as PNG) and save it with :meth:`ExplorerFigure.save`.
    """
    f = ExplorerFigure()
    if cascade is not None:
        f.show_cascade(cascade.sweep, cascade.error)
    f.show_state(state)
    return f


# ------------------------------------------------------------------------------------------------------------------
# UI
# ------------------------------------------------------------------------------------------------------------------


class Explorer:
    """Sliders made from the rotor description (:func:`slider_names`) and the figure.

    Sliders: the speed; every unbalance's magnitude (a multiple of the described one) and phase (for the paper's
    shape, one oil film and two unbalances, the phase of disc 2 from disc 1, with buttons for the paper's two
    loading conditions); every film's clearance (µm) and viscosity (mPa s). The ranges are those of
    :mod:`rotorlib.parameters` (speed: the rotor's range; me 0-5 x; clearance 0.7-1.3 x; viscosity 0.5-1.5 x)
    unless given here. ``sliders`` holds them by parameter name. For a rotor with several films the panels show
    the orbit of ``film`` (default the first) and the cascade its y.

    Each slider acts on release (``continuous_update=False``). A speed change recomputes that one speed (about
    0.02 s of integration) and redraws the four one-speed panels; a change of the configuration (unbalance, phase,
    clearance, viscosity) first sweeps the cascade of the new configuration (a few seconds; instant for one seen
    before, from memory or the disk cache). The figure is one :class:`ExplorerFigure`, redrawn in place and shown
    in an ``Output`` widget; the regime is written beside it. Library errors (the journal at the bearing wall, a
    divergence) appear there as their message.

    Parameters
    ----------
    rotor
        Base description (default ``data/rig.toml``); the sliders start at its values.
    speed_rpm
        Start speed (default the rotor's, :func:`rotorlib.parameters.speed_range`: 5,000 rev/min for the rig).
    revolutions, discard, steps_per_rev, model
        Of every one-speed computation (:func:`compute_state`).
    cascade_speeds, cascade_revolutions
        Grid (default :func:`default_cascade_speeds`) and recorded revolutions of the cascade (same ``discard``
        and ``steps_per_rev``).
    cache
        Use the sweep cache on disk for cascades.
    me_max_factor, clearance_range, viscosity_range
        Slider ranges instead of :mod:`rotorlib.parameters`'s: unbalance 0 to ``me_max_factor`` times the
        description's, clearance and viscosity as factors of the description's.
    film
        The film shown (index, label or ``"node<k>"``).

    Attributes
    ----------
    widget
        The whole UI (display it as a cell's last expression).
    sliders
        The slider widgets by parameter name (:func:`slider_names`).
    film_choice
        For a rotor with several films, the menu of the film shown (its value: the film's index); else None.
    state, cascade
        The last :class:`ExplorerState` and :class:`CascadeState`.
    figure
        The :class:`ExplorerFigure`.
    """

    def __init__(
        self,
        rotor: Rotor | None = None,
        speed_rpm: float | None = None,
        *,
        revolutions: int = 100,
        discard: int = 200,
        steps_per_rev: int = 128,
        model: str = "lmm",
        cascade_speeds: Sequence[float] | None = None,
        cascade_revolutions: int | None = None,
        cache: bool = True,
        me_max_factor: float | None = None,
        clearance_range: tuple[float, float] | None = None,
        viscosity_range: tuple[float, float] | None = None,
        memory: int = 6,
        film: int | str | None = None,
    ):
        import ipywidgets as w

        from . import paths

        self.base = _require(rotor if rotor is not None else load_rotor(paths.DATA / "rig.toml"))
        self.defaults = ExplorerSettings.default(self.base, speed_rpm)
        self.film = _film(self.base, film)
        self._kw = {"revolutions": revolutions, "discard": discard, "steps_per_rev": steps_per_rev, "model": model,
                    "film": self.film}
        self._cascade_kw = {**self._kw, "revolutions": cascade_revolutions or revolutions, "cache": cache}
        self._cascade_speeds = tuple(float(s) for s in (default_cascade_speeds(self.base) if cascade_speeds is None
                                                        else cascade_speeds))
        self._memory: OrderedDict[tuple[Any, ...], CascadeState] = OrderedDict()
        self._memory_size = int(memory)
        self.cascade_computations = 0  # how many cascades were swept or read from disk (not from memory)
        self.state: ExplorerState | None = None
        self.cascade: CascadeState | None = None
        self.figure = ExplorerFigure()
        common = {"continuous_update": False, "style": {"description_width": "150px"},
                  "layout": w.Layout(width="440px")}
        factors = {"me": me_max_factor, "clearance": clearance_range, "viscosity": viscosity_range}
        # slider value <-> SI value, per parameter name (the slider's units: whole rev/min, degrees, µm, mPa s, or
        # a multiple of the described unbalance)
        self._to_si: dict[str, Any] = {}
        self._slider_value: dict[str, Any] = {}
        self.sliders = {}
        self._me_ref: dict[str, float] = {}  # reference magnitudes of the unbalances described as zero
        defaults = {"speed": self.defaults.speed_rpm, **self.defaults.values(self.base)}
        for name in slider_names(self.base):
            self.sliders[name] = self._slider(w, name, defaults[name], factors, common)
        paper = "phase_deg" in self.sliders
        self._lc_buttons = [w.Button(description="loading 1: phase 0", layout=w.Layout(width="170px")),
                            w.Button(description="loading 2: phase 180", layout=w.Layout(width="170px")),
                            w.Button(description="reset all sliders", layout=w.Layout(width="170px"))]
        self._lc_buttons[0].on_click(lambda _: self._set_phase(0))
        self._lc_buttons[1].on_click(lambda _: self._set_phase(180))
        self._lc_buttons[2].on_click(lambda _: self.reset())
        d = self.defaults
        if paper:
            reference = f"the description's {d.me[0]:.4e} kg m"
        elif self.base.unbalances:
            zero = next(iter(self._me_ref.values()), None)  # a zero unbalance's slider: multiples of its reference
            reference = "each one's described magnitude" + (f" (where that is zero, {zero:.3g} kg m)" if zero else "")
        else:
            reference = ""
        help_text = w.HTML(
            (f"<small>Unbalance as a multiple of {reference}. " if reference else "<small>")
            + "Sliders act on release. A speed change takes a fraction of a second; a change of unbalance, phase, "
            f"clearance or viscosity first recomputes the cascade ({len(self._cascade_speeds)} speeds): <b>a few "
            "seconds</b>, instant for a configuration seen before."
            + ("" if len(self.base.journals) == 1 else " The panels and the cascade show the film chosen above; "
               "another film is another cascade.") + "</small>",
            layout=w.Layout(width="440px"))
        self.status = w.HTML(layout=w.Layout(width="440px"))
        self.text = w.HTML(layout=w.Layout(width="320px"))
        width = self.figure.fig.get_figwidth() * self.figure.fig.dpi  # the PNG's width in pixels
        self.output = w.Output(layout=w.Layout(width=f"{width + 10:.0f}px"))
        self.sliders["speed"].observe(self._on_speed, names="value")
        for k in self.sliders:
            if k != "speed":
                self.sliders[k].observe(self._on_configuration, names="value")
        film_keys = [k for k in self.sliders if k.split(".")[-1] in ("clearance", "viscosity")]
        left = [self.sliders[k] for k in self.sliders if k not in film_keys]
        if paper:
            left.append(w.HBox(self._lc_buttons[:2]))
        #: the film shown (a rotor with several oil films only)
        self.film_choice = None
        if len(self.base.journals) > 1:
            options = [(film_name(self.base, i), i) for i in range(len(self.base.journals))]
            self.film_choice = w.Dropdown(options=options, value=self.film, description="Film shown",
                                          style=common["style"], layout=w.Layout(width="440px"))
            self.film_choice.observe(self._on_film, names="value")
        right = [*([self.film_choice] if self.film_choice else []), *(self.sliders[k] for k in film_keys),
                 self._lc_buttons[2], help_text, self.status]
        wrap = w.Layout(flex_flow="row wrap", align_items="flex-start")
        # sliders on top, the figure below with the regime beside it (the text goes under it on a narrow screen)
        self.widget = w.VBox([w.HBox([w.VBox(left), w.VBox(right)], layout=wrap),
                              w.HBox([self.output, self.text], layout=wrap)])
        self._refresh(configuration_changed=True)

    def _slider(self, w: Any, name: str, value: float, factors: dict[str, Any], common: dict[str, Any]) -> Any:
        """The slider of one parameter, with its conversions to and from SI units."""
        p = parameter(self.base, name, "Explorer")
        kind = p.key if p.kind == "film" else p.kind
        if kind == "speed":
            self._to_si[name], self._slider_value[name] = float, round
            return w.IntSlider(value=round(value), min=round(p.low), max=round(p.high), step=10,
                               description="Speed (rev/min)", **common)
        if kind == "me":
            ref = value if value > 0 else p.high / 5  # the parameter's range is 0 to 5 x its reference
            if value <= 0:
                self._me_ref[name] = ref
            self._to_si[name] = lambda x, ref=ref: x * ref
            self._slider_value[name] = lambda v, ref=ref: v / ref
            top = factors["me"] if factors["me"] is not None else p.high / ref
            return w.FloatSlider(value=value / ref, min=0.0, max=top, step=0.05, readout_format=".2f",
                                 description=f"{self._where(p.index).capitalize()} unbalance (×)", **common)
        if kind in ("phase_deg", "relative_phase"):
            self._to_si[name], self._slider_value[name] = float, lambda v: round(v) % 360
            where = self._where(1 if kind == "relative_phase" else p.index)
            return w.IntSlider(value=round(value) % 360, min=0, max=360, step=5, description=f"Phase {where} (deg)",
                               **common)
        # a film: clearance in whole µm, viscosity in whole mPa s (divided, not multiplied, back to SI: 300 / 1e6
        # is the float 0.0003 of the description, 300 * 1e-6 need not be)
        scale = 1e6 if kind == "clearance" else 1e3
        self._to_si[name] = lambda x, scale=scale: x / scale
        self._slider_value[name] = lambda v, scale=scale: round(v * scale)
        given = factors[kind]
        lo, hi = (given[0] * value, given[1] * value) if given is not None else (p.low, p.high)
        j = None if p.index is None else self.base.journals[p.index]
        film = "" if j is None else f" {j.label or f'node{j.node}'}"
        label = f"Clearance{film or ' c'} (µm)" if kind == "clearance" else f"Viscosity{film} (mPa s)"
        v = round(value * scale)
        # rounded first: 1.3 x 50 µm is 65.00000000000001 µm, whose ceiling would be 66
        return w.IntSlider(value=v, min=math.floor(round(lo * scale, 6)), max=math.ceil(round(hi * scale, 6)),
                           step=5 if kind == "clearance" and v >= 100 else 1, description=label, **common)

    def _where(self, i: int) -> str:
        """What an unbalance is called on a slider: its point's label ("disc 1"), else "unbalance i"."""
        u = self.base.unbalances[i]
        labels = [pt.label for pt in self.base.points if pt.node == u.node and pt.label]
        return labels[0] if labels else f"unbalance {i + 1}"

    # -- public
    @property
    def settings(self) -> ExplorerSettings:
        """The slider values as :class:`ExplorerSettings`."""
        values = {k: self._to_si[k](s.value) for k, s in self.sliders.items()}
        return ExplorerSettings.from_values(self.base, values.pop("speed"), values)

    def reset(self) -> None:
        """All sliders back to the description's values (one recomputation)."""
        d = self.defaults
        values = {"speed": d.speed_rpm, **d.values(self.base)}
        with self._held():
            for k, v in values.items():
                self.sliders[k].value = self._slider_value[k](v)
        self._refresh(configuration_changed=True)

    def _ipython_display_(self) -> None:
        from IPython.display import display

        display(self.widget)

    # -- callbacks
    def _set_phase(self, deg: int) -> None:
        self.sliders["phase_deg"].value = deg

    def _on_speed(self, change: dict) -> None:
        if not self._hold:
            self._refresh(configuration_changed=False)

    def _on_film(self, change: dict) -> None:
        self.film = int(change["new"])
        self._kw["film"] = self._cascade_kw["film"] = self.film
        self._refresh(configuration_changed=True)

    def _on_configuration(self, change: dict) -> None:
        if not self._hold:
            self._refresh(configuration_changed=True)

    _hold = False

    def _held(self):
        explorer = self

        class _Hold:
            def __enter__(self):
                explorer._hold = True

            def __exit__(self, *exc):
                explorer._hold = False

        return _Hold()

    def _refresh(self, configuration_changed: bool) -> None:
        """Recompute and redraw; never raises (the UI shows what went wrong instead)."""
        try:
            settings = self.settings
            if configuration_changed or self.cascade is None:
                self._update_cascade(settings)
            t0 = time.perf_counter()
            self.state = compute_state(self.base, settings, **self._kw)
            t1 = time.perf_counter()
            self.figure.show_state(self.state)
            self._show()
            t2 = time.perf_counter()
            self.text.value = _html_summary(self.state)
            self.status.value = (f"<small>Updated in {t2 - t0:.2f} s (compute {t1 - t0:.2f} s, draw "
                                 f"{t2 - t1:.2f} s).{self._cascade_note()}</small>")
        except Exception as e:  # a bug, not a library message: say so in the UI rather than fail silently
            self.status.value = f"<span style='color:#b30000'>Update failed: {type(e).__name__}: {_esc(e)}</span>"

    def _update_cascade(self, settings: ExplorerSettings) -> None:
        key = (self.film, *settings.configuration)  # the cascade records the shown film's y
        if key in self._memory:
            self._memory.move_to_end(key)
            self.cascade = replace(self._memory[key], seconds=0.0)
        else:
            self.status.value = (f"<small>Configuration changed: computing the cascade of "
                                 f"{len(self._cascade_speeds)} speeds (a few seconds)...</small>")
            self.cascade = compute_cascade(self.base, settings, self._cascade_speeds, **self._cascade_kw)
            self.cascade_computations += 1
            self._memory[key] = self.cascade
            while len(self._memory) > self._memory_size:
                self._memory.popitem(last=False)
        self.figure.show_cascade(self.cascade.sweep, self.cascade.error)

    def _cascade_note(self) -> str:
        c = self.cascade
        if c is None:
            return ""
        if c.error is not None:
            return f" <span style='color:#b30000'>Cascade: {_esc(c.error)}</span>"
        failed = int((~c.sweep.ok).sum())
        where = "from memory" if c.seconds == 0.0 else "from the disk cache" if c.from_cache else "computed"
        note = f" Cascade {where}" + (f" in {c.seconds:.1f} s" if c.seconds else "") + "."
        if failed:
            note += f" {failed} of its speeds failed (crosses)."
        return note

    def _show(self) -> None:
        from IPython.display import Image, clear_output, display

        with self.output:
            clear_output(wait=True)
            display(Image(data=self.figure.png(), format="png"))


def _esc(text: Any) -> str:
    import html

    return html.escape(str(text))


def _html_summary(state: ExplorerState) -> str:
    colour = "" if state.ok else " color:#b30000;"
    return (f"<pre style='font-size:11px; line-height:1.3; white-space:pre-wrap;{colour}'>"
            f"{_esc(state.summary())}</pre>")
