"""Experiment protocols: each writes a run folder (see `animat run --help`)."""

from animat.experiments.explore import explore
from animat.experiments.homing import homing
from animat.experiments.perac import perac

__all__ = ["EXPERIMENTS", "explore", "homing", "perac"]

#: Experiments by CLI name.
EXPERIMENTS = {"explore": explore, "homing": homing, "perac": perac}
