"""The ``armkit`` command line. Each sub-command lives in its own module of this package
and exposes ``register(subparsers)``; :func:`main` finds them all.

Conventions: lengths in metres unless ``--mm``, angles in radians unless ``--deg``;
``--json`` prints machine-readable output on standard output; exit status 0 on success,
2 on bad input, 1 on a problem that has no solution.
"""
from __future__ import annotations

import argparse
import importlib
import os
import re
import sys
from typing import NoReturn, Sequence

from armkit.errors import ArmkitInputError, NoSolutionError

EXIT_OK, EXIT_NO_SOLUTION, EXIT_BAD_INPUT = 0, 1, 2


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # argparse exits 2 on bad input, as we want
        self.print_usage(sys.stderr)
        self.exit(EXIT_BAD_INPUT, f"armkit: error: {_suggest(message)}\n")


_CHOICE = re.compile(r"invalid choice: '([^']*)' \(choose from (.*)\)$")


def _suggest(message: str) -> str:
    """argparse's message for an unknown sub-command, with the nearest one suggested
    (Python 3.11's argparse does not).

    >>> _suggest("argument COMMAND: invalid choice: 'robot' (choose from 'fk', 'robots')")
    "argument COMMAND: invalid choice: 'robot'; did you mean 'robots'? (choose from 'fk',
    'robots')"
    >>> _suggest("argument COMMAND: invalid choice: 'help' (choose from 'fk', 'robots')")
    "argument COMMAND: invalid choice: 'help'; armkit --help lists the commands (choose from
    'fk', 'robots')"
    """
    import difflib

    m = _CHOICE.search(message)
    if m is None:
        return message
    word, choices = m.group(1), re.findall(r"'([^']*)'", m.group(2))
    near = difflib.get_close_matches(word, choices, n=1)
    hint = f"did you mean {near[0]!r}?" if near else "armkit --help lists the commands"
    return message[:m.start()] + f"invalid choice: {word!r}; {hint} (choose from {m.group(2)})"


_COMMANDS = re.compile(r"^COMMANDS = \(([^)]*)\)", re.MULTILINE)


def _module_names() -> list[str]:
    """The sub-command modules of this package (its public .py files; read from the
    folder: pkgutil.iter_modules would import inspect, a good part of a command's start)."""
    return sorted(f[:-3] for f in os.listdir(__path__[0])
                  if f.endswith(".py") and not f.startswith("_"))


def command_modules() -> dict[str, str]:
    """Sub-command -> the module of this package that registers it, read from each
    module's ``COMMANDS = (...)`` line without importing it (tests check every module's
    line against what its ``register`` adds).

    >>> command_modules()["fk"], command_modules()["ik"]
    ('robots', 'ik')
    """
    out: dict[str, str] = {}
    for name in _module_names():
        try:
            with open(os.path.join(__path__[0], f"{name}.py"), encoding="utf-8") as fh:
                m = _COMMANDS.search(fh.read())
        except OSError:
            m = None
        for word in (m.group(1) if m else "").replace('"', " ").replace(",", " ").split():
            out[word] = name
    return out


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The top-level parser with every sub-command registered, or (``command`` given and
    found in a module's ``COMMANDS``) with that module's sub-commands only, so that a
    command imports only its own module."""
    import armkit

    parser = _Parser(prog="armkit", description="armkit: robot manipulators from DH tables to "
                     "VAL programs. Lengths in metres unless --mm, angles in radians unless "
                     "--deg.")
    parser.add_argument("--version", action="version", version=f"armkit {armkit.__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    names = _module_names()
    if command is not None:
        own = command_modules().get(command)
        if own is not None:
            names = [own]
    for name in names:
        mod = importlib.import_module(f"{__name__}.{name}")
        register = getattr(mod, "register", None)
        if register is not None:
            register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    words = list(sys.argv[1:] if argv is None else argv)
    first = words[0] if words and not words[0].startswith("-") else None
    parser = build_parser(first)
    args = parser.parse_args(words)
    if not getattr(args, "func", None):
        parser.print_help()
        return EXIT_BAD_INPUT
    try:
        return int(args.func(args) or 0)
    except NoSolutionError as e:
        print(f"armkit: no solution: {e}", file=sys.stderr)
        return EXIT_NO_SOLUTION
    except ArmkitInputError as e:
        print(f"armkit: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except BrokenPipeError:  # pragma: no cover
        return EXIT_OK


#: sub-commands that make a handful of calls: numba's import and kernel loading (about
#: 1 s warm, tens of seconds with a cold cache) cost more than they save, so the console
#: script runs them on the numpy path, which gives the same results
SINGLE_CALL = frozenset({"fk", "ik", "show", "robots", "jacobian"})


def console_main() -> None:  # pragma: no cover - the installed ``armkit`` script
    """The ``armkit`` console script: :func:`main`, with the compiled kernels left out for
    the :data:`SINGLE_CALL` commands (unless ``ARMKIT_NO_NUMBA`` is already set, either way,
    or ``ARMKIT_NUMBA=1`` asks for them)."""
    import os

    words = [a for a in sys.argv[1:] if not a.startswith("-")]
    if (words and words[0] in SINGLE_CALL and "ARMKIT_NO_NUMBA" not in os.environ
            and os.environ.get("ARMKIT_NUMBA") != "1" and "armkit._accel" not in sys.modules):
        os.environ["ARMKIT_NO_NUMBA"] = "1"
    sys.exit(main())


if __name__ == "__main__":  # pragma: no cover
    console_main()
