"""Plain-file helpers shared by the cell's export, import and loading (YAML, CSV)."""
from __future__ import annotations

from typing import Any

import numpy as np

from armkit.errors import CellError

FORMAT = 1  # armkit_cell / armkit_store format version


def _yaml_dump(data: Any, path: str) -> None:
    import yaml

    with open(path, "w", encoding="utf-8") as f:
        yaml.safe_dump(data, f, sort_keys=False, default_flow_style=None, allow_unicode=True,
                       width=100)


def _yaml_load(path: str) -> Any:
    import yaml

    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # the C loader is 5-10x faster
    try:
        with open(path, encoding="utf-8") as f:
            return yaml.load(f, Loader=loader)
    except yaml.YAMLError as e:
        raise CellError(f"{path}: not valid YAML ({e})") from None
    except UnicodeDecodeError:
        raise CellError(f"{path}: not a text file (a SQLite cell with another name, or a "
                        f"damaged file?)") from None


def _csv_write(path: str, t: np.ndarray, q: np.ndarray, header: str) -> None:
    data = np.column_stack([t, q]) if t.size else np.zeros((0, 1 + q.shape[1]))
    np.savetxt(path, data, fmt="%.17g", delimiter=",", header=header, comments="# ")


def _csv_read(path: str, n_joints: int) -> tuple[np.ndarray, np.ndarray]:
    try:
        data = np.loadtxt(path, delimiter=",", comments="#", ndmin=2, dtype=np.float64)
    except (OSError, ValueError) as e:
        raise CellError(f"{path}: cannot read samples ({e})") from None
    if data.size == 0:
        return np.zeros(0), np.zeros((0, n_joints))
    if data.shape[1] != n_joints + 1:
        raise CellError(f"{path}: expected {n_joints + 1} columns (t, q1..q{n_joints}), got "
                        f"{data.shape[1]}")
    return np.ascontiguousarray(data[:, 0]), np.ascontiguousarray(data[:, 1:])
