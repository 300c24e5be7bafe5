"""Helpers: is an image file a real picture (size, colours)?"""
from __future__ import annotations

from pathlib import Path

import numpy as np


def distinct_colours(path: Path, frame: int = 0) -> int:
    """Number of distinct RGB colours in an image file (one frame of a GIF)."""
    from PIL import Image

    with Image.open(path) as im:
        im.seek(frame)
        a = np.asarray(im.convert("RGB")).reshape(-1, 3)
    return len(np.unique(a, axis=0))


def assert_picture(path: Path, *, min_bytes: int = 5_000, min_colours: int = 16,
                   min_size: tuple[int, int] = (300, 250)) -> None:
    """The file exists, is not tiny, has at least min_size pixels and is not blank."""
    from PIL import Image

    assert path.exists(), path
    assert path.stat().st_size >= min_bytes, (path, path.stat().st_size)
    with Image.open(path) as im:
        assert im.size[0] >= min_size[0] and im.size[1] >= min_size[1], (path, im.size)
    assert distinct_colours(path) >= min_colours, path
