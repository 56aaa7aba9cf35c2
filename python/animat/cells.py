"""Cell populations in the style of RatInABox, computed in Rust from animat's world.

Place, grid, boundary-vector, head-direction and object-vector cells fire as functions
of the robot's true pose and of the arena's obstacles (walls occlude; geodesic place
fields wrap around walls). Each population gives its rates where the robot stands
(`rates(world)`), rate maps over the reachable free space (`rate_map(world, 0.05)`,
in parallel with the GIL released) and Poisson spikes (`spikes(rates, dt=...)`);
attached to a run (`simulate(..., cells=[pc])`) its rates are recorded in every row as
the trace channel `cells.<name>` (and so in Rerun recordings).

>>> import animat
>>> from animat.cells import PlaceCells
>>> world = animat.World(animat.Arena.preset("open-field"), seed=0)
>>> pc = PlaceCells(world, n=100, widths=0.2)
>>> pc.rate_map(world, 0.05).shape[0]
100

`brain_rate_map(world, brain)` maps a brain's place-like units (the place cells of
`TransitionBrain`, `PerAcBrain`, `MapBrain`, the GNG neurons of `FollowPersonBrain`, CA1
of `HippocampusBrain`) the same way.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from animat._animat import (
    BoundaryVectorCells,
    GridCells,
    HeadDirectionCells,
    ObjectVectorCells,
    PlaceCells,
    brain_rate_map,
)

__all__ = [
    "BoundaryVectorCells",
    "GridCells",
    "HeadDirectionCells",
    "ObjectVectorCells",
    "PlaceCells",
    "brain_rate_map",
    "map_centres",
]


def map_centres(
    maps: npt.NDArray[np.float32], resolution: float
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """The x and y (m) of the columns and rows of a rate map (units, rows, columns)."""
    _, ny, nx = maps.shape
    return (np.arange(nx) + 0.5) * resolution, (np.arange(ny) + 0.5) * resolution
