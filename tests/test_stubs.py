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


# As mypy.stubtest does: each stubbed function's and method's kind and parameters (names,
# order, kinds, defaults where the module shows them) agree with the module's signatures.

_KINDS = {
    "posonly": inspect.Parameter.POSITIONAL_ONLY,
    "arg": inspect.Parameter.POSITIONAL_OR_KEYWORD,
    "vararg": inspect.Parameter.VAR_POSITIONAL,
    "kwonly": inspect.Parameter.KEYWORD_ONLY,
    "kwarg": inspect.Parameter.VAR_KEYWORD,
}
_NO_DEFAULT = object()
_UNKNOWN = object()


def _literal(node: ast.expr | None) -> object:
    if node is None:
        return _NO_DEFAULT
    try:
        return ast.literal_eval(node)
    except ValueError:
        return _UNKNOWN


def stub_parameters(fn: ast.FunctionDef) -> list[tuple[str, inspect._ParameterKind, object]]:
    """A stub function's parameters: (name, kind, default) in order."""
    a = fn.args
    positional = [*a.posonlyargs, *a.args]
    defaults = [None] * (len(positional) - len(a.defaults)) + list(a.defaults)
    out = []
    for k, (arg, default) in enumerate(zip(positional, defaults, strict=True)):
        kind = _KINDS["posonly"] if k < len(a.posonlyargs) else _KINDS["arg"]
        out.append((arg.arg, kind, _literal(default)))
    if a.vararg:
        out.append((a.vararg.arg, _KINDS["vararg"], _NO_DEFAULT))
    for arg, default in zip(a.kwonlyargs, a.kw_defaults, strict=True):
        out.append((arg.arg, _KINDS["kwonly"], _literal(default)))
    if a.kwarg:
        out.append((a.kwarg.arg, _KINDS["kwarg"], _NO_DEFAULT))
    return out


def runtime_parameters(obj: object) -> list[tuple[str, inspect._ParameterKind, object]] | None:
    """The module's parameters, or None when it does not show a signature."""
    try:
        sig = inspect.signature(obj)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return None
    out = []
    for p in sig.parameters.values():
        if p.default is inspect.Parameter.empty:
            default = _NO_DEFAULT
        elif p.default is ...:
            default = _UNKNOWN  # pyo3 shows `...` for a default that is not a literal
        else:
            default = p.default
        out.append((p.name, p.kind, default))
    return out


def signature_mismatches(
    stub: list[tuple[str, inspect._ParameterKind, object]],
    runtime: list[tuple[str, inspect._ParameterKind, object]],
) -> list[str]:
    """What differs, as stubtest reports it. A runtime `**kwargs` absorbs keyword-only
    parameters the stub spells out (`RandomWalk(speed=...)`)."""
    problems = []
    has_kwargs = any(k is _KINDS["kwarg"] for _, k, _ in runtime)
    by_name = {name: (kind, default) for name, kind, default in runtime}
    stub_names = [name for name, _, _ in stub]
    for name, kind, default in stub:
        if name not in by_name:
            if not (has_kwargs and kind in (_KINDS["kwonly"], _KINDS["kwarg"])):
                problems.append(f"{name}: in the stub, not in the module")
            continue
        rkind, rdefault = by_name[name]
        if kind != rkind:
            problems.append(f"{name}: {kind.description} in the stub, {rkind.description} here")
        if (default is _NO_DEFAULT) != (rdefault is _NO_DEFAULT):
            problems.append(f"{name}: a default in one and not the other")
        elif _UNKNOWN not in (default, rdefault) and default != rdefault:
            problems.append(f"{name}: default {default!r} in the stub, {rdefault!r} here")
    for name, kind, _ in runtime:
        if name not in stub_names and kind is not _KINDS["kwarg"]:
            problems.append(f"{name}: in the module, not in the stub")
    order = [n for n, _, _ in runtime if n in stub_names]
    if order != [n for n in stub_names if n in order]:
        problems.append(f"order: {stub_names} in the stub, {order} here")
    return problems


def stub_functions() -> list[tuple[str, ast.FunctionDef, object, str]]:
    """(qualified name, stub def, runtime object, kind) for every stubbed function and
    method; kind is "function", "method", "staticmethod" or "property"."""
    tree = ast.parse(STUB.read_text())
    out = []
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            out.append((node.name, node, getattr(_animat, node.name), "function"))
        elif isinstance(node, ast.ClassDef):
            if any(getattr(b, "id", "") == "Protocol" for b in node.bases):
                continue
            cls = getattr(_animat, node.name)
            for fn in node.body:
                if not isinstance(fn, ast.FunctionDef):
                    continue
                decorators = {getattr(d, "id", "") for d in fn.decorator_list}
                kind = next((k for k in ("property", "staticmethod") if k in decorators), "method")
                runtime = cls if fn.name == "__init__" else inspect.getattr_static(cls, fn.name)
                out.append((f"{node.name}.{fn.name}", fn, runtime, kind))
    return out


def test_signatures_match_the_module():
    problems = []
    checked = 0
    for name, fn, runtime, kind in stub_functions():
        if kind == "property":
            if not inspect.isdatadescriptor(runtime):
                problems.append(f"{name}: a property in the stub, not in the module")
            continue
        if kind == "staticmethod" and not isinstance(runtime, staticmethod):
            problems.append(f"{name}: a staticmethod in the stub, not in the module")
            continue
        if kind == "method" and fn.name != "__init__" and isinstance(runtime, staticmethod):
            problems.append(f"{name}: a staticmethod in the module, not in the stub")
            continue
        if fn.name.startswith("__") and fn.name != "__init__":
            continue  # __eq__, __len__: the slots' signatures are fixed
        stub = stub_parameters(fn)
        if kind == "method" or fn.name == "__init__":
            stub = stub[1:]  # self
        target = runtime.__func__ if isinstance(runtime, staticmethod) else runtime
        shown = runtime_parameters(target)
        if shown is None:
            continue
        if kind == "method" and fn.name != "__init__" and shown and shown[0][0] == "self":
            shown = shown[1:]
        checked += 1
        problems += [f"{name}: {p}" for p in signature_mismatches(stub, shown)]
    assert problems == []
    assert checked > 100  # the module shows its signatures (pyo3's text signatures)


def test_signature_check_finds_mismatches():
    def stub_of(source: str) -> list[tuple[str, inspect._ParameterKind, object]]:
        fn = ast.parse(source).body[0]
        assert isinstance(fn, ast.FunctionDef)
        return stub_parameters(fn)

    def f(a, *, seed=None, dt=0.05, **params):  # noqa: ANN001, ANN003
        pass

    runtime = runtime_parameters(f)
    assert runtime is not None
    same = stub_of("def f(a, *, seed=None, dt=0.05, speed=0.2): ...")
    assert signature_mismatches(same, runtime) == []
    assert signature_mismatches(stub_of("def f(b, *, seed=None, dt=0.05): ..."), runtime) == [
        "b: in the stub, not in the module",
        "a: in the module, not in the stub",
    ]
    assert signature_mismatches(stub_of("def f(a, *, seed=None, dt=0.1): ..."), runtime) == [
        "dt: default 0.1 in the stub, 0.05 here"
    ]
    assert signature_mismatches(stub_of("def f(a, seed=None, *, dt=0.05): ..."), runtime) == [
        "seed: positional or keyword in the stub, keyword-only here"
    ]


def test_every_public_stub_item_is_documented():
    """What the API reference shows: every class, function, method and property has a
    docstring (a class documents its constructor's arguments)."""
    tree = ast.parse(STUB.read_text())
    missing = []
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)) and not ast.get_docstring(node):
            missing.append(node.name)
        if isinstance(node, ast.ClassDef):
            for fn in node.body:
                public = isinstance(fn, ast.FunctionDef) and not fn.name.startswith("_")
                if public and not ast.get_docstring(fn):
                    missing.append(f"{node.name}.{fn.name}")
    assert missing == []


def test_native_classes_document_their_arguments_as_their_stubs_do():
    """`help(animat.World)` shows the class's own docstring (pyo3 takes it from the
    struct's doc comment): it must be the stub's, arguments and all."""
    tree = ast.parse(STUB.read_text())
    checked = 0
    for node in tree.body:
        if not isinstance(node, ast.ClassDef) or not hasattr(_animat, node.name):
            continue
        cls = getattr(_animat, node.name)
        if not isinstance(cls, type) or issubclass(cls, BaseException):
            continue
        stub_doc = ast.get_docstring(node, clean=True)
        if stub_doc is None or node.name == "PythonBrain":
            continue
        assert inspect.cleandoc(cls.__doc__ or "") == stub_doc, node.name
        checked += 1
    assert checked >= 15
