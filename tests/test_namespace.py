"""armkit's public namespace: ``__all__`` is what ``dir(armkit)`` shows, and every name in it
resolves (the sub-packages lazily)."""
from __future__ import annotations

import armkit


def test_dir_is_all() -> None:
    assert dir(armkit) == sorted(armkit.__all__)
    for junk in ("Any", "annotations", "importlib", "_importlib"):
        assert junk not in dir(armkit)


def test_every_public_name_resolves() -> None:
    for name in armkit.__all__:
        assert getattr(armkit, name) is not None, name


def test_the_documented_names_are_public() -> None:
    for name in ("Robot", "load_robot", "simulate", "__version__", "spatial", "models",
                 "trajectory", "metrics", "val", "aml", "store", "plot", "errors"):
        assert name in armkit.__all__
