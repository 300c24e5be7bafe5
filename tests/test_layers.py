"""The layer rule of STYLE.md: no module under src/armkit imports a layer above its own.

Every ``import`` and ``from ... import`` of every module is read with :mod:`ast`, at any
depth (imports inside functions count), relative imports resolved; so are calls whose first
argument is a literal dotted module name ``"armkit.x.y"`` (``importlib.import_module`` and
the ``Robot`` forwarders' ``_lazy("armkit.kinematics.fk", ...)``). Only imports under
``if TYPE_CHECKING:`` are skipped: they never run and exist for annotations.

A second rule (STYLE.md, "Layers"): no package imports another package's private
(``_name``) module or name.
"""
from __future__ import annotations

import ast
import re
from collections.abc import Iterator
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "armkit"

#: rank of each top-level module or package of armkit; a module may import equal or lower
RANK = {
    "errors": 0, "units": 0, "_accel": 0, "chunked": 0,
    "spatial": 1,
    "model": 2, "models": 2, "cell": 2,
    "kinematics": 3,
    "dynamics": 4,
    "trajectory": 5, "collision": 5,
    "metrics": 6,
    "controller": 7,
    "program": 8, "pendant": 8,
    "val": 9, "aml": 9, "studies": 9, "export": 9,
    "cli": 10, "plot": 10, "studio": 10, "__main__": 10,
}
#: layers of the same rank that still may not import each other (STYLE.md: the front ends
#: "never import each other")
PEERS_APART = {frozenset({"val", "aml"}), frozenset({"program", "pendant"})}
#: the SQLite work cell sits beside the middle: it imports only these ...
STORE_MAY_IMPORT = {"errors", "units", "spatial", "model", "models", "cell", "store"}
#: ... and only these layers and the ones above them use it (STYLE.md: program, pendant,
#: the languages and cli)
STORE_USERS_FROM = RANK["program"]
#: names the package root ``armkit`` resolves lazily (``from armkit import Robot``)
ROOT_LAZY = {"Robot": "model", "load_robot": "model", "simulate": "dynamics"}

#: (importing module, imported top-level layer): deliberate upward imports, each documented
ALLOWED = {
    # Still needed, and only for this: Robot's methods (robot.fk, robot.ik,
    # robot.inverse_dynamics, ...) forward to the layer functions with their real
    # signatures (STYLE.md, "Layers": "a method on Robot that merely forwards to a function
    # in a layer module is fine"). armkit.model.robot binds each one on its first call
    # (``_lazy``); nothing in model computes with them, and what the layers derive per
    # robot they keep in the robot's compiled record (armkit.model.compiled), so no other
    # module of model imports upward.
    ("armkit.model.robot", "kinematics"),
    ("armkit.model.robot", "dynamics"),
    # The one cell loader (armkit.cell.load_cell) also takes the path of a SQLite work cell:
    # it opens the store, lazily inside the function, and the store builds the Cell record
    # (the store imports cell, not the other way round). Nothing else of cell touches it.
    ("armkit.cell.load", "store"),
}

#: (importing module, imported private module or name): imports of another package's
#: private module allowed anyway. None is left; keep it empty (make the name public instead)
PRIVATE_GRANDFATHERED: set[tuple[str, str]] = set()

_MODULE_NAME = re.compile(r"armkit(\.[A-Za-z_]\w*)+")


def _module_of(path: Path) -> tuple[str, bool]:
    parts = list(path.relative_to(SRC.parent).with_suffix("").parts)
    is_pkg = parts[-1] == "__init__"
    return ".".join(parts[:-1] if is_pkg else parts), is_pkg


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _nodes(tree: ast.AST) -> Iterator[ast.AST]:
    """Every node, leaving out the bodies of ``if TYPE_CHECKING:``."""
    stack = [tree]
    while stack:
        node = stack.pop()
        yield node
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and _is_type_checking(child.test):
                stack.extend(child.orelse)
            else:
                stack.append(child)


def resolve(importer: str, is_pkg: bool, level: int, module: str | None) -> str:
    """The absolute name of ``from <level dots><module> import ...`` written in ``importer``."""
    if not level:
        return module or ""
    base = importer.split(".") if is_pkg else importer.split(".")[:-1]
    base = base[: len(base) - (level - 1)]
    return ".".join(base + ([module] if module else []))


def imports_of(path: Path) -> Iterator[tuple[str, int]]:
    """(imported armkit module, line) for each import of the file at ``path``."""
    name, is_pkg = _module_of(path)
    for node in _nodes(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, node.lineno
        elif isinstance(node, ast.ImportFrom):
            mod = resolve(name, is_pkg, node.level, node.module)
            if mod == "armkit" or not node.module:
                for a in node.names:
                    yield f"{mod}.{ROOT_LAZY.get(a.name, a.name)}", node.lineno
            else:
                yield mod, node.lineno
        elif isinstance(node, ast.Call) and node.args:
            a0 = node.args[0]
            if (isinstance(a0, ast.Constant) and isinstance(a0.value, str)
                    and _MODULE_NAME.fullmatch(a0.value)):
                yield a0.value, node.lineno


def _layer(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if parts[0] == "armkit" and len(parts) > 1 else None


FILES = sorted(SRC.rglob("*.py"))


def test_the_scan_sees_the_tree() -> None:
    assert len(FILES) > 100
    found = {m for m, _ in imports_of(SRC / "model" / "robot.py")}
    assert "armkit.kinematics.fk" in found            # a lazy import inside a method
    assert "armkit.kinematics.ik.result" not in found  # under TYPE_CHECKING only


def test_every_top_level_module_has_a_rank() -> None:
    names = {p.stem if p.is_file() else p.name for p in SRC.iterdir()
             if (p.suffix == ".py" and p.stem != "__init__") or (p / "__init__.py").exists()}
    missing = names - set(RANK) - {"store"}
    assert not missing, f"give these a place in RANK (STYLE.md, Layers): {sorted(missing)}"


def test_relative_imports_resolve() -> None:
    assert resolve("armkit.val.parser", False, 1, None) == "armkit.val"
    assert resolve("armkit.val.parser", False, 2, "spatial") == "armkit.spatial"
    assert resolve("armkit.val", True, 1, "isa") == "armkit.val.isa"
    assert resolve("armkit.kinematics.ik.solve", False, 2, "fk") == "armkit.kinematics.fk"
    assert resolve("armkit.val", False, 0, "armkit.store") == "armkit.store"


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(SRC)))
def test_no_import_goes_up_a_layer(path: Path) -> None:
    name, _ = _module_of(path)
    own = _layer(name)
    bad = []
    for target, line in imports_of(path):
        layer = _layer(target)
        if own is None or layer is None or layer == own or (name, layer) in ALLOWED:
            continue
        if own == "store":
            ok = layer in STORE_MAY_IMPORT
        elif layer == "store":
            ok = RANK[own] >= STORE_USERS_FROM
        else:
            ok = RANK[layer] <= RANK[own] and frozenset({own, layer}) not in PEERS_APART
        if not ok:
            bad.append(f"line {line}: {target}")
    assert not bad, f"{name} ({own}) imports from a layer above its own: {sorted(bad)}"


@pytest.mark.parametrize("pair", sorted(tuple(sorted(p)) for p in PEERS_APART))
def test_peers_never_import_each_other(pair: tuple[str, str]) -> None:
    """The front ends val and aml are peers on the program runtime (and program and pendant
    are peers on the controller): neither imports the other, docstrings included."""
    for own, other in (pair, pair[::-1]):
        for path in sorted((SRC / own).rglob("*.py")):
            found = sorted(m for m, _ in imports_of(path) if _layer(m) == other)
            assert not found, f"{path.relative_to(SRC)} imports {found}"
            text = path.read_text(encoding="utf-8")
            assert f"armkit.{other}" not in text, \
                f"{path.relative_to(SRC)} names armkit.{other}"


def private_imports_of(path: Path) -> Iterator[tuple[str, int]]:
    """(imported private armkit module or name, line) for each import of the file at
    ``path`` that reaches into another top-level package's private parts: a ``_name``
    module below the package (``armkit.store._db``) or a ``_name`` imported from it
    (``from armkit.kinematics.symbolic import _helper``). The root package's own private
    modules (``armkit._accel``, STYLE.md's "one small shim" for the compiled kernels) are
    shared by every package and not counted."""
    name, is_pkg = _module_of(path)
    yield from _private_in(ast.parse(path.read_text(encoding="utf-8"), str(path)), name,
                           is_pkg)


def _private_in(tree: ast.AST, name: str, is_pkg: bool) -> Iterator[tuple[str, int]]:
    own = _layer(name)
    for node in _nodes(tree):
        targets: list[str] = []
        if isinstance(node, ast.ImportFrom):
            mod = resolve(name, is_pkg, node.level, node.module)
            targets = [mod] + [f"{mod}.{a.name}" for a in node.names]
        elif isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.Call) and node.args:
            a0 = node.args[0]
            if (isinstance(a0, ast.Constant) and isinstance(a0.value, str)
                    and _MODULE_NAME.fullmatch(a0.value)):
                targets = [a0.value]
        for t in dict.fromkeys(targets):
            parts = t.split(".")
            if parts[0] != "armkit" or len(parts) < 3 or _layer(t) == own:
                continue
            if any(p.startswith("_") and not p.startswith("__") for p in parts[2:]):
                yield t, node.lineno


def test_the_private_scan_sees_private_imports() -> None:
    src = ("from armkit.store import _db\n"
           "from armkit.kinematics.symbolic import _helper, fk_symbolic\n"
           "import armkit.dynamics._kernels\n"
           "from armkit import _accel\n"
           "from armkit._accel import njit\n"
           "from ._core import Trajectory\n"
           "f = _lazy('armkit.kinematics.ik._verify', 'x')\n")
    found = {t for t, _ in _private_in(ast.parse(src), "armkit.trajectory.mod", False)}
    assert found == {"armkit.store._db", "armkit.kinematics.symbolic._helper",
                     "armkit.dynamics._kernels", "armkit.kinematics.ik._verify"}


def _grandfathered(importer: str, target: str) -> bool:
    return any(importer == a and (target == b or target.startswith(b + "."))
               for a, b in PRIVATE_GRANDFATHERED)


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(SRC)))
def test_no_package_imports_another_packages_private_module(path: Path) -> None:
    name, _ = _module_of(path)
    bad = sorted(f"line {line}: {t}" for t, line in private_imports_of(path)
                 if not _grandfathered(name, t))
    assert not bad, (f"{name} imports another package's private module or name (make it a "
                     f"public name of its owner): {bad}")
