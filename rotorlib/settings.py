"""The run protocol said once: steps per revolution, revolutions discarded as transient and revolutions recorded.

Every time-domain analysis (one speed, sweeps, run-ups, the explorer, the atlas, shooting and continuation) takes its
defaults from :data:`PROTOCOL`, the paper's: 128 Newmark steps per shaft revolution (the step study of notebook 01
shows the spectra converged at that step), 200 revolutions of transient discarded and 100 recorded at each speed.
A notebook's quick mode makes its own :class:`RunSettings` and passes it as keywords.

Examples
--------
>>> PROTOCOL
RunSettings(steps_per_rev=128, revolutions=100, discard=200)
>>> quick = RunSettings(revolutions=20, discard=30)
>>> quick.kwargs()
{'steps_per_rev': 128, 'revolutions': 20, 'discard': 30}
>>> RunSettings(steps_per_rev=0)
Traceback (most recent call last):
...
rotorlib.errors.InputError: RunSettings: steps_per_rev = 0: allowed: an integer >= 8
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from . import checks

__all__ = ["PROTOCOL", "RunSettings"]


@dataclass(frozen=True)
class RunSettings:
    """How one speed is run: Newmark steps per revolution, revolutions recorded, revolutions discarded before.

    Parameters
    ----------
    steps_per_rev
        Newmark steps per shaft revolution (>= 8; spectra need it even, the analyses check what they need).
    revolutions
        Revolutions recorded at each speed (>= 1).
    discard
        Revolutions of transient run and discarded before the record (>= 0).
    """

    steps_per_rev: int = 128
    revolutions: int = 100
    discard: int = 200

    def __post_init__(self) -> None:
        object.__setattr__(self, "steps_per_rev", checks.positive_int(self.steps_per_rev, "RunSettings",
                                                                      "steps_per_rev", low=8))
        object.__setattr__(self, "revolutions", checks.positive_int(self.revolutions, "RunSettings", "revolutions"))
        object.__setattr__(self, "discard", checks.positive_int(self.discard, "RunSettings", "discard", low=0))

    def kwargs(self) -> dict[str, int]:
        """The settings as keyword arguments of :func:`rotorlib.sweep` and the other time-domain analyses."""
        return asdict(self)


#: The paper's protocol, the default of every time-domain analysis.
PROTOCOL = RunSettings()
