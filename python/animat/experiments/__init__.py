"""Experiment protocols: each writes a run folder (see `animat run --help`)."""

from animat.experiments.explore import explore
from animat.experiments.homing import homing

__all__ = ["EXPERIMENTS", "explore", "homing"]

#: Experiments by CLI name.
EXPERIMENTS = {"explore": explore, "homing": homing}
