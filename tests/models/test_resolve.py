"""armkit.models.resolve / is_robot_file: the one reading of "a zoo name or a robot file"."""
from pathlib import Path

import pytest

from armkit import models
from armkit.errors import RobotFileError, UnknownNameError


@pytest.mark.parametrize("name, want", [
    ("scara", False), ("PUMA560", False), ("elbow3-offset", False),
    ("arm.yaml", True), ("arm.YML", True), ("arm.toml", True), ("robots/arm", True),
    ("arm.json", False),
])
def test_is_robot_file(name: str, want: bool) -> None:
    assert models.is_robot_file(name) is want


def test_zoo_names_resolve_to_the_shared_zoo_robot() -> None:
    assert models.resolve("Elbow3-Offset") is models.get("elbow3_offset")


def test_a_robot_file_is_read(tmp_path: Path) -> None:
    p = tmp_path / "mine.toml"
    models.get("scara").save(str(p))
    r = models.resolve(p)
    assert r.n == 4 and r.joint_types == models.get("scara").joint_types


def test_errors_name_the_problem(tmp_path: Path) -> None:
    with pytest.raises(UnknownNameError, match="the zoo has"):
        models.resolve("r2d2")
    with pytest.raises(RobotFileError):
        models.resolve(tmp_path / "missing.yaml")
    with pytest.raises(UnknownNameError, match="expected a zoo name or a robot file"):
        models.resolve(3)  # type: ignore[arg-type]
