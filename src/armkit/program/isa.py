"""The executable instruction set: what :mod:`armkit.program.machine` runs.

It is language-neutral: VAL compiles to it (:mod:`armkit.val.compiler`) and so does AML
(:mod:`armkit.aml.compiler`); both run on the same machine. Values in the instructions
stay in the *user's* units (mm, degrees, percent, seconds); the machine converts to SI
when it talks to the controller.

Expressions (:class:`Const`, :class:`Real`, :class:`Loc`, :class:`Fn`, :class:`Op`) are
small trees; instructions are frozen records. A :class:`Routine` is a flat instruction list
with its labels and named blocks; a :class:`Unit` is a set of routines.

For a new language: compile its syntax to a :class:`Unit` of these instructions, check it
with :func:`armkit.program.checker.check_unit`, run it with
:class:`armkit.program.machine.Machine`. A new kind of instruction is a frozen dataclass
here plus an ``x_<ClassName>`` method on ``Machine`` (the dispatch finds it by name), in
the module that owns its kind (:mod:`~armkit.program.motion`,
:mod:`~armkit.program.signals`, :mod:`~armkit.program.flow`).

>>> r = Routine("MAIN", (Delay(1, 1, "DELAY 2", Const(1, 7, 2.0)),), {}, {})
>>> Unit({"MAIN": r}, "MAIN").main.code[0].seconds.value
2.0
"""
from __future__ import annotations

from dataclasses import dataclass, field

__all__ = [
    "FUNCTIONS",
    "LOCATION_FUNCTIONS",
    "Align",
    "ArmMonitors",
    "CallRoutine",
    "CallSub",
    "Const",
    "CopyMonitor",
    "Delay",
    "Depart",
    "DisarmMonitors",
    "Display",
    "Drive",
    "EndBlock",
    "Expr",
    "Fn",
    "Gosub",
    "Grasp",
    "Gripper",
    "Halt",
    "Here",
    "Ignore",
    "Instr",
    "Jump",
    "JumpIf",
    "JumpIfSignals",
    "Loc",
    "MoveFingers",
    "MoveJoints",
    "MoveJointsTo",
    "MoveTo",
    "Nop",
    "Op",
    "OperateTool",
    "Pause",
    "Query",
    "React",
    "Ready",
    "Real",
    "Return",
    "ReturnValues",
    "Routine",
    "SetAccel",
    "SetBase",
    "SetConfig",
    "SetLoc",
    "SetMonitor",
    "SetReal",
    "SetSignals",
    "SetSpeed",
    "SetTool",
    "Stop",
    "Translate",
    "Type",
    "Unit",
    "WaitSignals",
    "WaitUntil",
]


# ---------------------------------------------------------------------------- expressions
@dataclass(frozen=True, slots=True)
class Expr:
    line: int
    col: int


@dataclass(frozen=True, slots=True)
class Const(Expr):
    value: float | str | bool


@dataclass(frozen=True, slots=True)
class Real(Expr):
    """A numeric variable."""

    name: str


@dataclass(frozen=True, slots=True)
class Loc(Expr):
    """A location variable: a transformation, a path, or (name starting with ``#``) a
    precision point."""

    name: str


@dataclass(frozen=True, slots=True)
class Fn(Expr):
    """A built-in function (see :data:`FUNCTIONS`)."""

    name: str
    args: tuple[Expr, ...]


@dataclass(frozen=True, slots=True)
class Op(Expr):
    """An operator: ``+ - * / ^ MOD == <> < > <= >= AND OR`` (two operands), ``NEG NOT``
    (one), ``COMPOSE`` (two locations: ``T_a . T_b``)."""

    op: str
    args: tuple[Expr, ...]


#: numeric built-ins: name -> (min args, max args). Angles in degrees.
FUNCTIONS: dict[str, tuple[int, int]] = {
    "SIN": (1, 1), "COS": (1, 1), "TAN": (1, 1), "ATAN2": (2, 2), "SQRT": (1, 1),
    "ABS": (1, 1), "INT": (1, 1), "MAX": (1, 99), "MIN": (1, 99), "SIG": (1, 99),
    "DX": (1, 1), "DY": (1, 1), "DZ": (1, 1), "DISTANCE": (2, 2), "TIMER": (0, 1),
    "SIGN": (1, 1), "PI": (0, 0),
}
#: location-valued built-ins: name -> (min args, max args)
LOCATION_FUNCTIONS: dict[str, tuple[int, int]] = {
    "TRANS": (0, 6), "POINT": (0, 99), "SHIFT": (4, 4), "FRAME": (3, 3), "INVERSE": (1, 1),
    "NULL": (0, 0), "HERE": (0, 0), "PATH": (1, 99), "PPOINT": (1, 99),
}


# --------------------------------------------------------------------------- instructions
@dataclass(frozen=True, slots=True)
class Instr:
    """Base: ``line``/``col`` of the source instruction and its ``text`` for the log."""

    line: int
    col: int
    text: str


@dataclass(frozen=True, slots=True)
class MoveTo(Instr):
    """Move to a location (joint-interpolated, or ``straight``). ``approach`` (mm) stops
    short, back along the location's tool z axis (APPRO). ``via`` passes a location."""

    target: Expr
    straight: bool = False
    approach: Expr | None = None
    via: Expr | None = None


@dataclass(frozen=True, slots=True)
class Depart(Instr):
    """Back ``distance`` mm along the current tool z axis (-z)."""

    distance: Expr
    straight: bool = False


@dataclass(frozen=True, slots=True)
class Translate(Instr):
    """Straight move by (dx, dy, dz) mm along the world axes."""

    offsets: tuple[Expr, Expr, Expr]


@dataclass(frozen=True, slots=True)
class MoveJoints(Instr):
    """Joint increments: degrees (revolute) or mm (prismatic); joints 1-based."""

    joints: tuple[int, ...]
    deltas: tuple[Expr, ...]


@dataclass(frozen=True, slots=True)
class Drive(Instr):
    joint: Expr
    change: Expr
    speed: Expr


@dataclass(frozen=True, slots=True)
class Ready(Instr):
    pass


@dataclass(frozen=True, slots=True)
class Align(Instr):
    pass


@dataclass(frozen=True, slots=True)
class Delay(Instr):
    seconds: Expr


@dataclass(frozen=True, slots=True)
class SetSpeed(Instr):
    """``unit``: "%" (of the joint limits), "IPS" (in/s) or "MMPS" (mm/s, tool)."""

    value: Expr
    unit: str = "%"
    always: bool = False


@dataclass(frozen=True, slots=True)
class SetAccel(Instr):
    accel: Expr
    decel: Expr | None = None


@dataclass(frozen=True, slots=True)
class SetConfig(Instr):
    label: str


@dataclass(frozen=True, slots=True)
class SetTool(Instr):
    loc: Expr | None


@dataclass(frozen=True, slots=True)
class SetBase(Instr):
    """One location, or dx, dy, dz (mm) and an optional z rotation (deg)."""

    args: tuple[Expr, ...]


@dataclass(frozen=True, slots=True)
class Gripper(Instr):
    """``action`` OPEN, CLOSE, CENTER or RELAX; ``immediate``; ``amount`` in ``unit``
    ("MM" finger gap or "LB" grip force)."""

    action: str
    immediate: bool = False
    amount: Expr | None = None
    unit: str = ""


@dataclass(frozen=True, slots=True)
class Grasp(Instr):
    """Close; jump to ``target`` when the fingers close below ``width`` mm (no part)."""

    width: Expr
    target: int | None = None


@dataclass(frozen=True, slots=True)
class OperateTool(Instr):
    rpm: Expr


SignalItems = tuple[tuple[Expr, bool | None], ...]


@dataclass(frozen=True, slots=True)
class SetSignals(Instr):
    """Each item: (channel, state). State None: on for n > 0, off for n < 0."""

    items: SignalItems


@dataclass(frozen=True, slots=True)
class WaitSignals(Instr):
    """Wait until every input has its state (same reading as :class:`SetSignals`)."""

    items: SignalItems


@dataclass(frozen=True, slots=True)
class WaitUntil(Instr):
    cond: Expr


@dataclass(frozen=True, slots=True)
class React(Instr):
    """Call ``routine`` when input ``signal`` turns on (off for a negative number): between
    instructions, or (``immediate``) stopping the current motion."""

    signal: Expr
    routine: str
    immediate: bool = False


@dataclass(frozen=True, slots=True)
class Ignore(Instr):
    signal: Expr


@dataclass(frozen=True, slots=True)
class Jump(Instr):
    target: int


@dataclass(frozen=True, slots=True)
class JumpIf(Instr):
    """Jump when ``cond`` is ``when``."""

    cond: Expr
    target: int
    when: bool = True


@dataclass(frozen=True, slots=True)
class JumpIfSignals(Instr):
    items: SignalItems
    target: int


@dataclass(frozen=True, slots=True)
class CallRoutine(Instr):
    """Call a named block of this routine, or another routine."""

    name: str


@dataclass(frozen=True, slots=True)
class Gosub(Instr):
    target: int


@dataclass(frozen=True, slots=True)
class Return(Instr):
    pass


@dataclass(frozen=True, slots=True)
class EndBlock(Instr):
    """End of named block ``name``: returns when the block was called, else falls through."""

    name: str


@dataclass(frozen=True, slots=True)
class SetReal(Instr):
    name: str
    expr: Expr
    integer: bool = False


@dataclass(frozen=True, slots=True)
class SetLoc(Instr):
    name: str
    expr: Expr


@dataclass(frozen=True, slots=True)
class Here(Instr):
    name: str


@dataclass(frozen=True, slots=True)
class Type(Instr):
    items: tuple[Expr, ...]


@dataclass(frozen=True, slots=True)
class Pause(Instr):
    pass


@dataclass(frozen=True, slots=True)
class Stop(Instr):
    """End this cycle of the program."""


@dataclass(frozen=True, slots=True)
class Halt(Instr):
    """End the program (all cycles)."""


@dataclass(frozen=True, slots=True)
class Nop(Instr):
    pass


# ------------------------------------------- added for AML (armkit.aml); VAL does not emit them
@dataclass(frozen=True, slots=True)
class MoveJointsTo(Instr):
    """Joint-interpolated move of the listed joints (1-based) to absolute values (degrees;
    mm for prismatic joints); the other joints stay where they are."""

    joints: tuple[int, ...]
    values: tuple[Expr, ...]


@dataclass(frozen=True, slots=True)
class MoveFingers(Instr):
    """Move the gripper's fingers to an opening of ``gap`` mm (``relative``: by ``gap`` mm)
    at the gripper's speed, with the force model of :mod:`armkit.controller.force`; a
    closing guarded by armed monitors stops where one trips."""

    gap: Expr
    relative: bool = False


@dataclass(frozen=True, slots=True)
class SetMonitor(Instr):
    """Monitor ``name`` := ``MONITOR(sensors, test, low, high)``: sensor numbers
    (:data:`armkit.controller.force.SENSORS`), test 1 (trip outside [low, high]) or 2
    (inside), limits in N."""

    name: str
    sensors: tuple[Expr, ...]
    test: Expr
    low: Expr
    high: Expr


@dataclass(frozen=True, slots=True)
class CopyMonitor(Instr):
    """Monitor ``name`` := monitor ``source`` (the same monitor, shared)."""

    name: str
    source: str


@dataclass(frozen=True, slots=True)
class ArmMonitors(Instr):
    """Guard the following motion with ``monitors`` (clearing their trips). When one trips
    on the readings now, the motion is skipped: jump to ``target``."""

    monitors: tuple[str, ...]
    target: int


@dataclass(frozen=True, slots=True)
class DisarmMonitors(Instr):
    """End the guard set by :class:`ArmMonitors`."""


@dataclass(frozen=True, slots=True)
class Query(Instr):
    """Numeric variable ``name`` := a reading: ``what`` "MONITOR" (``arg`` a monitor
    name: 1 when it tripped in its last guarded motion, else 0), "JOINT" (``arg`` the joint
    number: degrees or mm), "GRIPPER" (finger opening, mm), "X", "Y", "Z" (tool point, mm,
    world) or "SENSOR" (``arg`` an expression: a sensor number; N)."""

    name: str
    what: str
    arg: Expr | str | int | None = None


@dataclass(frozen=True, slots=True)
class CallSub(Instr):
    """Call routine ``routine`` with arguments: ``params`` (the callee's slots) receive
    ``args``, of ``kinds`` "num", "loc" or "mon" (a "mon" argument is a :class:`Const`
    naming the monitor). Every (slot, kind) of ``saves`` is saved before and restored at
    the return (so recursion has its own locals); the returned values go to ``results``
    (the caller's slots, of ``rkinds``)."""

    routine: str
    args: tuple[Expr, ...]
    params: tuple[str, ...]
    kinds: tuple[str, ...]
    saves: tuple[tuple[str, str], ...]
    results: tuple[str, ...] = ()
    rkinds: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class ReturnValues(Instr):
    """Return from a :class:`CallSub` with ``values`` (of ``kinds``; none for a plain
    return)."""

    values: tuple[Expr, ...] = ()
    kinds: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class Display(Instr):
    """Print items (as :class:`Type`): numbers, or for kind "str" a string's number
    (1-based) in ``strings``."""

    items: tuple[Expr, ...]
    kinds: tuple[str, ...]
    strings: tuple[str, ...] = ()


# ------------------------------------------------------------------------------- routines
@dataclass(frozen=True)
class Routine:
    """A compiled program: ``code``, ``labels`` (name -> index) and named ``blocks``
    (name -> (start index, end index of the EndBlock))."""

    name: str
    code: tuple[Instr, ...]
    labels: dict[str, int] = field(default_factory=dict)
    blocks: dict[str, tuple[int, int]] = field(default_factory=dict)
    line: int = 1


@dataclass(frozen=True)
class Unit:
    """Compiled programs; ``main_name`` runs first."""

    routines: dict[str, Routine]
    main_name: str

    @property
    def main(self) -> Routine:
        return self.routines[self.main_name]
