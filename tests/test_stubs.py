"""The type stubs of `animat._animat` are in step with the module."""

import ast
import inspect
from pathlib import Path

import animat
from animat import _animat

STUB = Path(animat.__file__).with_name("_animat.pyi")


def stub_api() -> tuple[dict[str, set[str]], set[str]]:
    tree = ast.parse(STUB.read_text())
    classes: dict[str, set[str]] = {}
    names: set[str] = set()
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            if any(getattr(b, "id", "") == "Protocol" for b in node.bases):
                continue  # stub-only helper types
            members = {
                n.name
                for n in node.body
                if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")
            }
            classes[node.name] = members
        elif isinstance(node, ast.FunctionDef):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
    return classes, names


def runtime_members(cls: type) -> set[str]:
    return {n for n, _ in inspect.getmembers(cls) if not n.startswith("_")} - {"field"}


def test_every_public_name_is_stubbed_and_exists():
    classes, names = stub_api()
    runtime = {n for n in dir(_animat) if not n.startswith("_")} | {"__version__"}
    assert set(classes) | names == runtime


def test_class_members_match():
    classes, _ = stub_api()
    for name, members in classes.items():
        cls = getattr(_animat, name)
        if issubclass(cls, BaseException):
            continue
        assert members == runtime_members(cls), name


def test_facade_exports_everything_it_lists():
    for name in animat.__all__:
        assert hasattr(animat, name), name
