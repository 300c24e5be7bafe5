"""The writers' language hooks are abstract: a writer that lacks one cannot be made."""
from __future__ import annotations

import pytest

from armkit.export.krl import KrlWriter
from armkit.export.rapid import RapidWriter
from armkit.export.urscript import UrscriptWriter
from armkit.export.writer import AxisPosition, FlagRepeat, Writer


@pytest.mark.parametrize("cls", [KrlWriter, RapidWriter, UrscriptWriter])
def test_shipped_writers_fill_every_hook(cls):
    assert not cls.__abstractmethods__


def test_each_language_takes_the_shared_strategies_it_uses():
    assert issubclass(RapidWriter, FlagRepeat) and issubclass(RapidWriter, AxisPosition)
    assert issubclass(UrscriptWriter, FlagRepeat) and not issubclass(UrscriptWriter,
                                                                       AxisPosition)
    assert issubclass(KrlWriter, AxisPosition) and not issubclass(KrlWriter, FlagRepeat)


@pytest.mark.parametrize("base, hook", [(Writer, "w_repeat"), (Writer, "loc_position"),
                                        (FlagRepeat, "new_flag"),
                                        (AxisPosition, "pose_tmp_axis")])
def test_a_missing_hook_is_refused_when_the_writer_is_made(base, hook):
    assert hook in base.__abstractmethods__
    # every hook of the base filled from RapidWriter except the one under test
    body = {k: getattr(RapidWriter, k) for k in base.__abstractmethods__ if k != hook}
    Lacking = type("Lacking", (base,), body)
    with pytest.raises(TypeError, match=hook):
        Lacking(None)
