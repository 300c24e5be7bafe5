"""Random sequences of edits against a plain-dict model of the cell: the store keeps exactly
what the model says, across reopening, whatever the order of saves, replaces, renames and
deletes (and every refused edit changes nothing)."""
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from armkit import store
from armkit.errors import ArmkitInputError

NAMES = ["A", "b", "C-1", "#P", "#q", "#R.2"]

op = st.one_of(
    st.tuples(st.just("save"), st.sampled_from(NAMES), st.floats(-1, 1), st.booleans()),
    st.tuples(st.just("rename"), st.sampled_from(NAMES), st.sampled_from(NAMES)),
    st.tuples(st.just("delete"), st.sampled_from(NAMES)),
    st.tuples(st.just("path"), st.lists(st.sampled_from(NAMES), min_size=1, max_size=4)),
)


def _key(name):
    return name.lower()


@settings(derandomize=True, max_examples=40, deadline=None)
@given(st.lists(op, max_size=25))
def test_store_matches_a_model(tmp_path_factory, ops):
    path = tmp_path_factory.mktemp("m") / "c.db"
    model: dict[str, tuple[str, float]] = {}   # key -> (spelling, value)
    order: list[str] = []                      # keys in teaching order
    paths: dict[str, list[str]] = {}
    with store.open(path) as c:
        for o in ops:
            kind = o[0]
            try:
                if kind == "save":
                    _, name, v, replace = o
                    if name.startswith("#"):
                        c.save_location(name, joints=[v, 2 * v], replace=replace)
                    else:
                        c.save_location(name, trans=[v, 0, 0, 0, 0, v], replace=replace)
                elif kind == "rename":
                    c.rename_location(o[1], o[2])
                elif kind == "delete":
                    c.delete_location(o[1])
                else:
                    c.save_path("PATH1", o[1], replace=True)
            except ArmkitInputError:
                ok = False
            else:
                ok = True
            # the model's answer
            if kind == "save":
                _, name, v, replace = o
                want = replace or _key(name) not in model
                assert ok == want, o
                if want:
                    if _key(name) not in model:
                        order.append(_key(name))
                    model[_key(name)] = (name, v)
            elif kind == "rename":
                old, new = o[1], o[2]
                want = (_key(old) in model and old.startswith("#") == new.startswith("#")
                        and (_key(new) not in model or _key(new) == _key(old)))
                assert ok == want, o
                if want:
                    model[_key(new)] = (new, model.pop(_key(old))[1])
                    order[order.index(_key(old))] = _key(new)
                    for k, pts in paths.items():
                        paths[k] = [new if _key(x) == _key(old) else x for x in pts]
            elif kind == "delete":
                used = any(_key(o[1]) == _key(x) for pts in paths.values() for x in pts)
                want = _key(o[1]) in model and not used
                assert ok == want, o
                if want:
                    del model[_key(o[1])]
                    order.remove(_key(o[1]))
            else:
                want = all(_key(x) in model for x in o[1])
                assert ok == want, o
                if want:
                    paths["PATH1"] = list(o[1])
    with store.open(path) as c:  # reopened: everything as the model says
        locs = c.locations()
        assert [_key(x.name) for x in locs] == order
        for x in locs:
            name, v = model[_key(x.name)]
            assert x.name == name
            if name.startswith("#"):
                np.testing.assert_allclose(x.joints, [v, 2 * v], rtol=1e-14, atol=1e-300)
            else:
                np.testing.assert_allclose(x.trans[[0, 5]], [v, v], rtol=1e-14, atol=1e-300)
        got = {p.name: [_key(x) for x in p.locations] for p in c.paths()}
        assert got == {k: [_key(x) for x in v] for k, v in paths.items()}
