"""rotorlib: reproduce, check and extend a rotordynamics paper on first- and second-mode oil-film instability.

The public API, grouped by layer; data flows one way, from a rotor's description to its matrices, the analyses
and their results (figures: :mod:`rotorlib.plots`; the paper's rig: :mod:`rotorlib.paper`):

Description
    :func:`load_rotor` reads a rotor file (TOML, ``data/README.md``), :func:`rotor_from_dict` builds one from a
    dict; both give a :class:`Rotor`.
Matrices
    :func:`build_model` assembles the lumped-mass (``"lmm"``) or Timoshenko FEM (``"fem"``) :class:`LinearModel`;
    :func:`rayleigh_coefficients` gives the Rayleigh damping of two stated damping ratios.
Modal analysis
    :func:`modal` (:class:`ModalResult`) and :func:`campbell` (:class:`CampbellResult`): natural frequencies, whirl
    senses, mode shapes and critical speeds; :func:`damped_critical_speeds` where a forward mode meets the running
    speed; :func:`reference_frequencies` the fn1, fn2 a sweep's lines are named by.
Oil films, statics, linear stability
    :func:`capone_force` is the paper's film force (:mod:`rotorlib.bearings` holds the film models),
    :func:`bearing_coefficients` the films' eight linear coefficients, :func:`static_equilibrium` where every
    journal sits, :func:`linear_stability` the eigenvalues about it and :func:`threshold_speed` where the rotor
    turns unstable.
Time domain
    :class:`RunSettings` and :data:`PROTOCOL` (steps per revolution, recorded and discarded revolutions);
    :func:`integrate` one speed (Newmark), :func:`sweep` many speeds at once (a cached :class:`Sweep`);
    :class:`SpeedProfile` with :func:`integrate_profile` / :func:`integrate_profiles` run-ups and run-downs.
Periodic orbits
    :func:`periodic_orbit` (:class:`PeriodicOrbit`) by shooting, with its Floquet multipliers;
    :func:`continue_branch` follows it in speed or a parameter (a :class:`Branch` with its folds, period doublings
    and Neimark-Sacker points); :func:`self_excited_branch` starts a balanced rotor's limit cycle at its Hopf point.
Signals and regimes
    :func:`amplitude_spectrum` and :func:`cascade` (spectra), :func:`classify` one speed's regime,
    :func:`format_regime_table` a sweep's regimes in the form of the paper's Table 5 (a sweep's named speeds and
    ranges: :mod:`rotorlib.landmarks`).
Atlas
    :class:`Study` runs sweeps over a grid of parameters (local, on Dask, resumable).
Errors
    :class:`RotorlibError` and its kinds :class:`InputError`, :class:`RotorFileError`, :class:`ContactError` (a
    journal at the bearing wall, with speed and time) and :class:`DivergenceError`.

Examples
--------
>>> import rotorlib
>>> len(rotorlib.__all__)
40
"""

from .atlas import Study
from .bearings.short import capone_force
from .continuation import Branch, continue_branch, self_excited_branch
from .description import Rotor
from .errors import ContactError, DivergenceError, InputError, RotorFileError, RotorlibError
from .film_coefficients import bearing_coefficients
from .modal import CampbellResult, ModalResult, campbell, damped_critical_speeds, modal, reference_frequencies
from .model import LinearModel, build_model, rayleigh_coefficients
from .newmark import integrate
from .periodic import PeriodicOrbit, periodic_orbit
from .regime_tables import format_regime_table
from .regimes import classify
from .rotor_file import load_rotor, rotor_from_dict
from .runup import integrate_profile, integrate_profiles
from .settings import PROTOCOL, RunSettings
from .signal import amplitude_spectrum, cascade
from .speed_profile import SpeedProfile
from .stability import linear_stability, threshold_speed
from .statics import static_equilibrium
from .sweeps import Sweep, sweep

__all__ = [  # noqa: RUF022 - grouped by layer, as the docstring lists them
    # description
    "Rotor",
    "load_rotor",
    "rotor_from_dict",
    # matrices
    "LinearModel",
    "build_model",
    "rayleigh_coefficients",
    # modal analysis
    "CampbellResult",
    "ModalResult",
    "campbell",
    "damped_critical_speeds",
    "modal",
    "reference_frequencies",
    # oil films, statics, linear stability
    "bearing_coefficients",
    "capone_force",
    "linear_stability",
    "static_equilibrium",
    "threshold_speed",
    # time domain
    "PROTOCOL",
    "RunSettings",
    "SpeedProfile",
    "Sweep",
    "integrate",
    "integrate_profile",
    "integrate_profiles",
    "sweep",
    # periodic orbits
    "Branch",
    "PeriodicOrbit",
    "continue_branch",
    "periodic_orbit",
    "self_excited_branch",
    # signals and regimes
    "amplitude_spectrum",
    "cascade",
    "classify",
    "format_regime_table",
    # atlas
    "Study",
    # errors
    "ContactError",
    "DivergenceError",
    "InputError",
    "RotorFileError",
    "RotorlibError",
]
