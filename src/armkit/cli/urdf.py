"""``armkit import-urdf FILE -o ROBOT.yaml``: convert a URDF to an armkit robot file.

The chain from ``--base`` to ``--tip`` (defaults: the root link and the end of the arm) is
converted exactly to standard DH (:func:`armkit.model.urdf.robot_from_urdf`); the robot
file keeps the URDF's link frames, meshes (file names relative to the robot file), fitted
capsules and the conversion report, so ``armkit show ROBOT.yaml`` and every other command
use it without a URDF library. Needs the ``urdf`` extra. Exit status 2 for a URDF that
cannot be converted (the message says why) or a mesh that is found nowhere (the message
lists every place searched; ``--no-meshes`` converts without them).
"""
from __future__ import annotations

import argparse
import os
from typing import Any

from armkit.cli._common import help_text, print_json


def _import(args: argparse.Namespace) -> int:
    from armkit.errors import MeshNotFoundError, ParameterError
    from armkit.model.files import save_robot
    from armkit.model.urdf import robot_from_urdf

    out = args.output
    ext = os.path.splitext(out)[1].lower()
    if ext not in (".yaml", ".yml", ".toml"):
        raise ParameterError(f"-o: robot files end in .yaml, .yml or .toml, got {out!r}")
    folder = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(folder):
        raise ParameterError(f"-o: cannot write {out!r}: folder {folder!r} does not exist")
    meshes: bool | str = False if args.no_meshes else ("collision" if args.collision_only
                                                      else True)
    try:
        robot = robot_from_urdf(args.file, base_link=args.base, tip_link=args.tip,
                                package_dirs=args.package_dir or (), meshes=meshes,
                                name=args.name, link_radii=args.link_radii)
    except MeshNotFoundError as e:
        raise MeshNotFoundError(_cli_advice(str(e))) from None
    save_robot(robot, out, length="mm" if args.mm else "m", angle="deg" if args.deg else "rad")
    info = robot.urdf
    assert info is not None
    if args.json:
        print_json({"robot": robot.name, "file": out, "joints": list(info.joints),
                    "base_link": info.base_link, "tip_link": info.tip_link,
                    "shapes": len(info.shapes), "capsules": len(info.capsules),
                    "notes": list(info.notes)})
        return 0
    print(info.report(robot))
    print(f"wrote {out}: {robot.n} joints ({robot.joint_types}), {len(info.shapes)} shapes, "
          f"{len(info.capsules)} capsules")
    return 0


def _cli_advice(message: str) -> str:
    """A mesh error's advice in the command's own flags (the library's names its
    parameters).

    >>> _cli_advice("mesh 'b.stl' not found; searched: /x/b.stl (add its folder with "
    ...             "package_dirs=[...] or ARMKIT_PACKAGE_PATH, or load with meshes=False)")
    "mesh 'b.stl' not found; searched: /x/b.stl (add its folder with --package-dir DIR or
    ARMKIT_PACKAGE_PATH; --collision-only leaves out visual meshes that are not found,
    --no-meshes converts without meshes)"
    """
    return message.replace(
        "(add its folder with package_dirs=[...] or ARMKIT_PACKAGE_PATH, or load with "
        "meshes=False)", "(add its folder with --package-dir DIR or ARMKIT_PACKAGE_PATH; "
        "--collision-only leaves out visual meshes that are not found, --no-meshes converts "
        "without meshes)")


#: the sub-commands this module registers (read from the source by armkit.cli, which
#: then imports only the module of the command asked for)
COMMANDS = ("import-urdf",)


def register(sub: Any) -> None:
    """Add the ``import-urdf`` sub-command."""
    p = sub.add_parser("import-urdf", help="convert a URDF to an armkit robot file",
                       description=help_text(__doc__.split("\n\n", 1)[1] if __doc__ else None))
    p.add_argument("file", help="the URDF file")
    p.add_argument("-o", "--output", required=True, help="robot file to write (.yaml/.toml)")
    p.add_argument("--base", default=None, metavar="LINK", help="first link of the chain "
                   "(default: the URDF's root link)")
    p.add_argument("--tip", default=None, metavar="LINK", help="last link of the chain: fk "
                   "is its pose (default: the end of the arm)")
    p.add_argument("--package-dir", action="append", metavar="D", help="a folder where "
                   "package:// and relative mesh names are looked for (repeatable; also "
                   "ARMKIT_PACKAGE_PATH)")
    p.add_argument("--no-meshes", action="store_true", help="do not look for meshes")
    p.add_argument("--collision-only", action="store_true", help="leave out visual meshes "
                   "that are not found (collision meshes are still required)")
    p.add_argument("--link-radii", action="store_true", help="also put each link's covering "
                   "capsule radius about its DH segment in the link's radius")
    p.add_argument("--name", default=None, help="robot name (default: the URDF's)")
    p.add_argument("--mm", action="store_true", help="write lengths in mm")
    p.add_argument("--deg", action="store_true", help="write angles in degrees")
    p.add_argument("--json", action="store_true", help="print JSON on standard output")
    p.set_defaults(func=_import)
