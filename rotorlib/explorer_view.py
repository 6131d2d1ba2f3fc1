"""The explorer's view (notebook 08): its figure of five panels and the widgets that steer it.

The numbers are :mod:`rotorlib.explorer`'s (:func:`~rotorlib.explorer.compute_state`,
:func:`~rotorlib.explorer.compute_cascade`), tested without widgets; this module draws and steers them:

* **Figure**: :class:`ExplorerFigure` draws a state in one matplotlib figure of five panels (waveform, orbit,
  Poincaré map, spectrum with named components, and the cascade map of the configuration with the current speed
  marked) with the :mod:`rotorlib.plots` functions, and redraws them in place: a speed change redraws the four
  one-speed panels and moves the marker, only a configuration change redraws the cascade. :func:`explorer_figure`
  is the static view (the notebook's figure before the widgets).
* **UI**: :class:`Explorer` wires ipywidgets sliders (``continuous_update=False``: an update on release), made from
  the description, to the numbers and the figure. For a rotor with several oil films, the panels show one film's
  orbit (``film``, default the first) and the cascade its y. ipywidgets is imported inside it only, so the rest of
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
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .description import Rotor
from .explorer import (
    CascadeState,
    ExplorerSettings,
    ExplorerState,
    _film,
    _require,
    compute_cascade,
    compute_state,
    default_cascade_speeds,
    slider_names,
)
from .parameters import film_name, parameter
from .rotor_file import load_rotor
from .settings import PROTOCOL
from .sweeps import Sweep
from .units import rpm_to_hz

if TYPE_CHECKING:  # the numerics never import matplotlib
    from matplotlib.figure import Figure

__all__ = ["Explorer", "ExplorerFigure", "explorer_figure"]

DISPLAY_REVOLUTIONS = 10
"""Revolutions of the waveform panel (the last ones recorded: steady state)."""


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
                                fr_hz=rpm_to_hz(state.settings.speed_rpm), title=f"Spectrum of y{n}, named components")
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
        revolutions: int = PROTOCOL.revolutions,
        discard: int = PROTOCOL.discard,
        steps_per_rev: int = PROTOCOL.steps_per_rev,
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
        self._lc_buttons = [w.Button(description="LC1: phase 0", layout=w.Layout(width="170px")),
                            w.Button(description="LC2: phase 180", layout=w.Layout(width="170px")),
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
