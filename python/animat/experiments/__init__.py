"""Experiment protocols: each writes a run folder (see `animat run --help`)."""

from animat.experiments.detour import detour
from animat.experiments.explore import explore
from animat.experiments.homing import homing
from animat.experiments.perac import perac
from animat.experiments.tmaze import tmaze

__all__ = ["EXPERIMENTS", "detour", "explore", "homing", "perac", "tmaze"]

#: Experiments by CLI name.
EXPERIMENTS = {
    "detour": detour,
    "explore": explore,
    "homing": homing,
    "perac": perac,
    "t-maze": tmaze,
}
