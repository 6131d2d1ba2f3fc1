"""The paper's rig in its own wing: what belongs to the reproduced paper, not to rotors in general.

Its loading conditions and two-disc shape (:mod:`~rotorlib.paper.rig`), its Table 5 comparison
(:mod:`~rotorlib.paper.comparison`), its digitised data (:mod:`~rotorlib.paper.data`), the calibration of the inferred
geometry (:mod:`~rotorlib.paper.calibrate`) and the transcriptions of its printed formulas live here. The general
library never imports this package (``tests/test_paper_rig.py``); this package imports the general library. The
landmarks of a sweep (:mod:`rotorlib.landmarks`) stay general: the regime atlas of any rotor reads its onsets with
them (:func:`rotorlib.atlas.onsets`).

Notebooks import the wing's names from here, e.g. ``from rotorlib.paper import loading_condition, table5``.
"""

from .calibrate import (
    CASE2_TABLE4_LMM_HZ,
    RIG_LAYOUT_ELEMENTS,
    RIG_TARGET_HZ,
    CalibrationResult,
    calibrate_case2,
    calibrate_rig,
    shaft_diameter_from_point,
)
from .comparison import Agreement, agreement, intervals
from .data import paper_table, paper_tables, paper_value, table5
from .formulas import (
    PRINTED_A5,
    PRINTED_A6,
    PRINTED_EQ5,
    bored_disc_from_inertia,
    diagonal_defects,
    printed_capone,
    printed_rayleigh_coefficients,
    rayleigh_coefficients_rpm,
    rayleigh_ratios,
    solid_cylinder_from_inertia,
    stiffness_from_coefficients,
    with_printed_gyroscopic_sign,
)
from .rig import LOADING_CONDITIONS, loading_condition, require_two_disc_rotor

__all__ = [
    "CASE2_TABLE4_LMM_HZ",
    "LOADING_CONDITIONS",
    "PRINTED_A5",
    "PRINTED_A6",
    "PRINTED_EQ5",
    "RIG_LAYOUT_ELEMENTS",
    "RIG_TARGET_HZ",
    "Agreement",
    "CalibrationResult",
    "agreement",
    "bored_disc_from_inertia",
    "calibrate_case2",
    "calibrate_rig",
    "diagonal_defects",
    "intervals",
    "loading_condition",
    "paper_table",
    "paper_tables",
    "paper_value",
    "printed_capone",
    "printed_rayleigh_coefficients",
    "rayleigh_coefficients_rpm",
    "rayleigh_ratios",
    "require_two_disc_rotor",
    "shaft_diameter_from_point",
    "solid_cylinder_from_inertia",
    "stiffness_from_coefficients",
    "table5",
    "with_printed_gyroscopic_sign",
]
