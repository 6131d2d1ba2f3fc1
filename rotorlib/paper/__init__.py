"""The paper's rig in its own wing: what belongs to the reproduced paper, not to rotors in general.

Its loading conditions and two-disc shape (:mod:`~rotorlib.paper.rig`), its Table 5 comparison
(:mod:`~rotorlib.paper.table5`), its digitised data (:mod:`~rotorlib.paper.data`), the calibration of the inferred
geometry (:mod:`~rotorlib.paper.calibrate`) and the transcriptions of its printed formulas live here. The general
library never imports this package (``tests/test_paper_rig.py``); this package imports the general library. The
landmarks of a sweep (:mod:`rotorlib.landmarks`) stay general: the regime atlas of any rotor reads its onsets with
them (:func:`rotorlib.atlas.onsets`).
"""
