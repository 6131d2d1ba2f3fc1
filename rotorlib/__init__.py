"""rotorlib: reproduce, check and extend a rotordynamics paper on first- and second-mode oil-film instability.

The public API (kept stable for notebooks, scripts and users):

- :func:`load_rotor` reads a rotor description (TOML, ``data/README.md``);
- :func:`build_model` assembles the lumped-mass (``"lmm"``) or Timoshenko FEM (``"fem"``) matrices;
- :func:`modal` and :func:`campbell` give natural frequencies, whirl senses, mode shapes and critical speeds;
- :func:`capone_force` is the oil-film force, :func:`static_equilibrium` where the journal sits;
- :func:`integrate` runs one speed in time (Newmark), :func:`sweep` many speeds at once (cached), and
  :func:`format_regime_table` prints a sweep's regimes in the form of the paper's Table 5.
"""

from .bearings.short import capone_force, capone_jacobian
from .description import Rotor, load_rotor, rotor_from_dict
from .errors import ContactError, DivergenceError, InputError, RotorFileError, RotorlibError
from .modal import CampbellResult, ModalResult, campbell, modal
from .model import LinearModel, build_model, rayleigh_coefficients
from .newmark import integrate
from .regimes import format_regime_table
from .statics import static_equilibrium
from .sweeps import Sweep, loading_condition, sweep

__all__ = [
    "CampbellResult",
    "ContactError",
    "DivergenceError",
    "InputError",
    "LinearModel",
    "ModalResult",
    "Rotor",
    "RotorFileError",
    "RotorlibError",
    "Sweep",
    "build_model",
    "campbell",
    "capone_force",
    "capone_jacobian",
    "format_regime_table",
    "integrate",
    "load_rotor",
    "loading_condition",
    "modal",
    "rayleigh_coefficients",
    "rotor_from_dict",
    "static_equilibrium",
    "sweep",
]
