"""Experiment protocols: each writes a run folder (see `animat run --help`)."""

from animat.experiments.explore import explore

__all__ = ["EXPERIMENTS", "explore"]

#: Experiments by CLI name.
EXPERIMENTS = {"explore": explore}
