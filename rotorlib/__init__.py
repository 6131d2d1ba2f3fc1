"""rotorlib: reproduce, check and extend a rotordynamics paper on first- and second-mode oil-film instability.

The public API (kept stable for notebooks, scripts and users):

- :func:`load_rotor` reads a rotor description (TOML, ``data/README.md``);
- :func:`build_model` assembles the lumped-mass (``"lmm"``) or Timoshenko FEM (``"fem"``) matrices;
- :func:`modal` and :func:`campbell` give natural frequencies, whirl senses, mode shapes and critical speeds,
  :func:`damped_critical_speeds` the speeds where a forward mode meets the running speed;
- :func:`capone_force` is the paper's oil-film force (:mod:`rotorlib.bearings` holds the film models),
  :func:`static_equilibrium` where every journal sits, :func:`threshold_speed` where the rotor turns unstable;
- :func:`integrate` runs one speed in time (Newmark), :func:`sweep` many speeds at once (cached), and
  :func:`format_regime_table` prints a sweep's regimes in the form of the paper's Table 5;
- :func:`periodic_orbit` finds a periodic orbit by shooting with its Floquet multipliers, :func:`continue_branch`
  follows it along the speed or a parameter (folds, period doublings, Neimark-Sacker points), and
  :func:`self_excited_branch` starts a balanced rotor's limit cycle at its Hopf point.
"""

from .bearings.short import capone_force, capone_jacobian
from .continuation import Branch, continue_branch, self_excited_branch
from .description import Rotor
from .errors import ContactError, DivergenceError, InputError, RotorFileError, RotorlibError
from .modal import CampbellResult, ModalResult, campbell, damped_critical_speeds, modal
from .model import LinearModel, build_model, rayleigh_coefficients
from .newmark import integrate
from .paper.rig import loading_condition
from .periodic import PeriodicOrbit, periodic_orbit
from .regime_tables import format_regime_table
from .rotor_file import load_rotor, rotor_from_dict
from .stability import threshold_speed
from .statics import static_equilibrium
from .sweeps import Sweep, sweep

__all__ = [
    "Branch",
    "CampbellResult",
    "ContactError",
    "DivergenceError",
    "InputError",
    "LinearModel",
    "ModalResult",
    "PeriodicOrbit",
    "Rotor",
    "RotorFileError",
    "RotorlibError",
    "Sweep",
    "build_model",
    "campbell",
    "capone_force",
    "capone_jacobian",
    "continue_branch",
    "damped_critical_speeds",
    "format_regime_table",
    "integrate",
    "load_rotor",
    "loading_condition",
    "modal",
    "periodic_orbit",
    "rayleigh_coefficients",
    "rotor_from_dict",
    "self_excited_branch",
    "static_equilibrium",
    "sweep",
    "threshold_speed",
]
