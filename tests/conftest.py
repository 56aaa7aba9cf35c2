"""Shared fixtures: small arenas built in code."""

import pytest

import animat

BOX = """
[arena]
name = "box"
size = [4.0, 3.0]

[[walls]]
from = [2.0, 0.0]
to = [2.0, 1.8]
color = "#808080"

[[landmarks]]
kind = "pillar"
at = [3.2, 2.2]
radius = 0.1
color = "#d02020"

[[landmarks]]
kind = "card"
at = [0.0, 1.5]
color = "#20c020"

[[zones]]
kind = "food"
at = [3.3, 0.7]
radius = 0.3

[robot]
start = [1.0, 1.0, 0.0]
radius = 0.15
"""


@pytest.fixture
def box_text() -> str:
    return BOX


@pytest.fixture
def box() -> animat.Arena:
    return animat.Arena.parse(BOX)
