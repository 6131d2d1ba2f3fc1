"""The paper's rig: its two loading conditions and the shape they need (Sect. 4, Fig. 9).

The rig has one oil film (the right bearing) and two unbalanced discs of equal ``me``; a loading condition sets the
phases of the two unbalances, in phase (1) or out of phase (2). The general library knows nothing of them: a sweep,
a run-up or an atlas takes the rotor as given, so a caller passes ``loading_condition(rig, 1)``, and any other
rotor's unbalances are set with :meth:`rotorlib.description.Rotor.with_unbalance`.
"""

from __future__ import annotations

from .. import checks
from ..description import Rotor
from ..errors import InputError

__all__ = ["LOADING_CONDITIONS", "loading_condition", "require_two_disc_rotor"]

# Sect. 4 and Fig. 9: phases of the unbalances of discs 1 and 2 (deg); magnitudes me1 = me2 from the description
LOADING_CONDITIONS = {1: (0.0, 0.0), 2: (0.0, 180.0)}


def require_two_disc_rotor(rotor: Rotor, who: str) -> Rotor:
    """Return ``rotor`` if it is shaped like the paper's rig (a journal bearing, two disc unbalances); else raise.

    The loading conditions need that shape; ``who`` names the caller in the error.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> try:
    ...     require_two_disc_rotor(load_rotor("data/case1_friswell.toml"), "Study")
    ... except InputError as err:
    ...     print(str(err).split(": allowed")[0])
    Study: Case 1: Friswell et al. (2010) Example 5.9.1 has 0 unbalances and no journal bearing
    """
    checks.rotor(rotor, who, model=False)
    films = len(rotor.journals)
    if films != 1 or len(rotor.unbalances) != 2:
        journals = "no journal bearing" if not films else "a journal bearing" if films == 1 else f"{films} oil films"
        raise InputError(f"{who}: {rotor.name} has {len(rotor.unbalances)} unbalances and {journals}: allowed: the "
                         "paper's rig (one journal bearing, two disc unbalances); set another rotor's unbalances "
                         "with rotor.with_unbalance(me, phase_deg)")
    return rotor


def loading_condition(rotor: Rotor, loading: int, me: float | None = None) -> Rotor:
    """The rotor under the paper's first (in-phase) or second (out-of-phase) loading condition (Sect. 4, Fig. 9).

    The conditions are the rig's: they set the phases of its two disc unbalances (magnitudes ``me``, kg m, default
    the description's). Any other rotor (other than one film and two unbalances) is refused.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> [u.phase_deg for u in loading_condition(load_rotor("data/rig.toml"), 2).unbalances]
    [0.0, 180.0]
    """
    checks.rotor(rotor, "loading_condition", model=False)
    checks.choice(loading, tuple(LOADING_CONDITIONS), "loading_condition", "loading")
    require_two_disc_rotor(rotor, f"loading condition {loading}")
    mes = tuple(u.me for u in rotor.unbalances) if me is None else me
    return rotor.with_unbalance(mes, LOADING_CONDITIONS[loading])
