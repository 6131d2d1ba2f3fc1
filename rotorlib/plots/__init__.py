"""Figures: the project's only plotting package (the numerical modules never import matplotlib).

Every figure function takes a result object of an analysis, draws on a new figure (or on ``ax``) in the house style
(:mod:`~rotorlib.plots.house`) and returns the :class:`~matplotlib.figure.Figure`; :func:`save_figure` writes it to
:data:`rotorlib.paths.FIGURES` as a deterministic PNG. Plotting only draws: what a figure shows is computed by the
library, on the result types themselves (:class:`~rotorlib.record.SpeedRecord` for one speed,
:meth:`~rotorlib.sweeps.Sweep.cascade_rows` and :meth:`~rotorlib.sweeps.Sweep.regimes` for a sweep).

Modules, by figure family
-------------------------
:mod:`~rotorlib.plots.house`
    :data:`STYLE`, colours, :func:`use_style`, :func:`style`, :func:`subplots`, :func:`save_figure`,
    :func:`figure_name`
:mod:`~rotorlib.plots.modal`
    :func:`plot_campbell`, :func:`plot_mode_shapes`
:mod:`~rotorlib.plots.cascade`
    :func:`plot_cascade_map`, :func:`plot_cascade_waterfall` (Figs. 7, 8, 15, 19b, 22b)
:mod:`~rotorlib.plots.amplitude`
    :func:`plot_amplitude_frequency` (Figs. 10, 12, 15a, 19a, 22a)
:mod:`~rotorlib.plots.onespeed`, :mod:`~rotorlib.plots.spectrum`
    :func:`plot_waveform`, :func:`plot_orbit`, :func:`plot_poincare`, :func:`plot_orbits_and_poincare`,
    :func:`plot_spectrum` (Figs. 13, 14, 16, 17, 20, 21, 23, 24)
:mod:`~rotorlib.plots.statics`, :mod:`~rotorlib.plots.regimes`
    :func:`plot_equilibrium_locus`, :func:`plot_regime_bands` (Table 5)
:mod:`~rotorlib.plots.atlas`
    :func:`plot_category_map`, :func:`plot_quantity_map`, :func:`plot_onsets`
:mod:`~rotorlib.plots.stability`
    bearing coefficients, stability maps, the rigid rotor's chart, decay and growth, run-ups
:mod:`~rotorlib.plots.bifurcation`, :mod:`~rotorlib.plots.orbits`
    branches and multipliers; periodic orbits, deviation growth, criticality
:mod:`~rotorlib.plots.derivation`
    notebook 01's checks of the model: matrix structure, Capone against Ocvirk, Newmark's convergence and its
    agreement with DOP853, the step study
"""

from .amplitude import plot_amplitude_frequency
from .atlas import plot_category_map, plot_onsets, plot_quantity_map
from .bifurcation import plot_branches, plot_multipliers
from .cascade import plot_cascade_map, plot_cascade_waterfall
from .derivation import (
    plot_capone_vs_ocvirk,
    plot_matrix_structure,
    plot_newmark_convergence,
    plot_newmark_vs_dop853,
    plot_step_study,
)
from .house import (
    CATEGORY_COLOURS,
    DECAYING_COLOUR,
    DISPLACEMENT_UNIT,
    DPI,
    FAILED_LABEL,
    FAILED_STYLE,
    FREQUENCY_LABEL,
    MODE_COLOURS,
    PP_LABEL,
    SPEED_LABEL,
    STYLE,
    TIME_LABEL,
    ZERO_PEAK_LABEL,
    category_colour,
    figure_name,
    save_figure,
    style,
    subplots,
    use_style,
)
from .modal import plot_campbell, plot_mode_shapes
from .onespeed import plot_orbit, plot_orbits_and_poincare, plot_poincare, plot_waveform
from .orbits import plot_criticality, plot_deviation_growth, plot_periodic_orbits
from .regimes import plot_regime_bands
from .spectrum import plot_spectrum
from .stability import (
    plot_bearing_coefficients,
    plot_critical_passage,
    plot_decay_and_growth,
    plot_rigid_chart,
    plot_spectrogram,
    plot_stability_map,
    plot_whip_hysteresis,
)
from .statics import plot_equilibrium_locus

__all__ = [
    "CATEGORY_COLOURS",
    "DECAYING_COLOUR",
    "DISPLACEMENT_UNIT",
    "DPI",
    "FAILED_LABEL",
    "FAILED_STYLE",
    "FREQUENCY_LABEL",
    "MODE_COLOURS",
    "PP_LABEL",
    "SPEED_LABEL",
    "STYLE",
    "TIME_LABEL",
    "ZERO_PEAK_LABEL",
    "category_colour",
    "figure_name",
    "plot_amplitude_frequency",
    "plot_bearing_coefficients",
    "plot_branches",
    "plot_campbell",
    "plot_capone_vs_ocvirk",
    "plot_cascade_map",
    "plot_cascade_waterfall",
    "plot_category_map",
    "plot_critical_passage",
    "plot_criticality",
    "plot_decay_and_growth",
    "plot_deviation_growth",
    "plot_equilibrium_locus",
    "plot_matrix_structure",
    "plot_mode_shapes",
    "plot_multipliers",
    "plot_newmark_convergence",
    "plot_newmark_vs_dop853",
    "plot_onsets",
    "plot_orbit",
    "plot_orbits_and_poincare",
    "plot_periodic_orbits",
    "plot_poincare",
    "plot_quantity_map",
    "plot_regime_bands",
    "plot_rigid_chart",
    "plot_spectrogram",
    "plot_spectrum",
    "plot_stability_map",
    "plot_step_study",
    "plot_waveform",
    "plot_whip_hysteresis",
    "save_figure",
    "style",
    "subplots",
    "use_style",
]
