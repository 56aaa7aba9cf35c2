"""Experiment protocols: each writes a run folder (see `animat run --help`)."""

from animat.experiments.danger import danger
from animat.experiments.detour import detour
from animat.experiments.explore import explore
from animat.experiments.follow_person import follow_person
from animat.experiments.homing import homing
from animat.experiments.perac import perac
from animat.experiments.plusmaze import plusmaze
from animat.experiments.survival import survival
from animat.experiments.tmaze import tmaze

__all__ = [
    "EXPERIMENTS",
    "danger",
    "detour",
    "explore",
    "follow_person",
    "homing",
    "perac",
    "plusmaze",
    "survival",
    "tmaze",
]

#: Experiments by CLI name.
EXPERIMENTS = {
    "danger": danger,
    "detour": detour,
    "explore": explore,
    "follow-person": follow_person,
    "homing": homing,
    "perac": perac,
    "plus-maze": plusmaze,
    "survival": survival,
    "t-maze": tmaze,
}
