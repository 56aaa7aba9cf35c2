"""Head to head: animat's brains and the baselines on the same tasks, in one table
(`animat compare`; see `animat.compare.suite`).

- `tasks`: the task protocols (latent learning then homing, a goal behind a wall, the
  Tartarus maze), registered as experiments `compare-TASK`; `goal_moved`: the goal
  moved after the first trials; `new_obstacle`: a wall put across the learned way;
  `two_needs`: two goals, the trials alternating the motivating need;
- `adapters`: how each brain class is driven, and the interface it declares;
  `person`: FollowPersonBrain's (a person who walks the arena first, a ceiling camera);
- `baselines`: the oracle (the ceiling; `RandomWalk` is the floor);
- `tartarus`: the maze of de Cothi et al. 2022 and its published measures;
- `suite`: `compare(...)`, the entrants; `report`: the tables, leaderboard and figures.
"""

from animat.compare import goal_moved as _goal_moved  # noqa: F401  (registers it)
from animat.compare import new_obstacle as _new_obstacle  # noqa: F401  (registers it)
from animat.compare import person as _person  # noqa: F401  (FollowPersonBrain's adapter)
from animat.compare import tasks as _tasks  # noqa: F401  (registers the tasks)
from animat.compare import two_needs as _two_needs  # noqa: F401  (registers it)
from animat.compare.adapters import ADAPTERS, Adapter, register
from animat.compare.baselines import Oracle
from animat.compare.suite import DEFAULT_BRAINS, ENTRANTS, compare
from animat.compare.tasks import TASKS

__all__ = [
    "ADAPTERS",
    "DEFAULT_BRAINS",
    "ENTRANTS",
    "TASKS",
    "Adapter",
    "Oracle",
    "compare",
    "register",
]
