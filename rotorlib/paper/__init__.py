"""The paper's rig in its own wing: what belongs to the reproduced paper, not to rotors in general.

Its loading conditions and two-disc shape, its landmarks, its Table 5 comparison, its digitised data, the
calibration of the inferred geometry and the transcriptions of its printed formulas live here. The general library
never imports this package; this package imports the general library.
"""
