"""One client connection of the mock URBI server, sans-I/O: bytes in, the server's output bytes out.

Follows the URBI 1.0 kernel in what the bridge relies on: ``[%08d:tag] body`` lines (``notag`` when untagged),
``%f`` numbers, silent assignments clamped to the device range, ``!!! Unknown identifier: U<id>.foo``,
parse errors first (tag ``error``, ``L.C`` counted over the whole connection), ``loop``/``stop`` streams.
Deviations, kept because no client depends on them: loops and timed assignments always run in the background
whatever the separator; `stop` acts on this connection's loops only.
"""
from __future__ import annotations

import math
from typing import Optional, TypeVar, Union

from .language import (
    BinOp,
    Expr,
    ListExpr,
    Neg,
    Num,
    ParseError,
    Ref,
    Statement,
    Str,
    is_blank,
    parse_statement,
    split_statements,
)
from .world import Device, World

JOINT_FIELDS = ("val", "load", "PGain", "IGain", "DGain", "rangemin", "rangemax")
MAX_PENDING_CHARS = 64 * 1024     # an unterminated statement longer than this is discarded with an error
MAX_LOOPS = 256                   # per connection

T = TypeVar("T")


# What a URBI expression evaluates to: a number, a string or a list of values.
Value = Union[float, str, tuple]


class UrbiRuntimeError(Exception):
    pass


def format_value(value: Value) -> str:
    if isinstance(value, float):
        return f"{value:f}"
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(value, tuple):
        return "[" + ",".join(format_value(v) for v in value) + "]"
    raise TypeError(type(value))


class Session:
    """State of one connection: its id (``U<number>``), variables, loops, and input position (line.column)."""

    def __init__(self, world: World, conn_id: str, banner: list[str]) -> None:
        self.world = world
        self.conn_id = conn_id
        self.banner = list(banner)
        self.variables: dict[str, Value] = {}
        self.loops: list[tuple[str, Statement]] = []
        self.strict = False
        self._pending = ""
        self._line, self._col = 1, 1          # position of the start of _pending in the connection's input

    # -- output ---------------------------------------------------------------------------------------------
    def line(self, tag: str, body: str) -> bytes:
        return f"[{int(self.world.now_ms):08d}:{tag}] {body}\n".encode("utf-8", "backslashreplace")

    def greeting(self) -> bytes:
        """The banner: ``start`` lines, then the ``ident`` line that ends it."""
        out = [self.line("start", f"*** {text}") for text in self.banner]
        out.append(self.line("ident", f"*** ID: {self.conn_id}"))
        return b"".join(out)

    # -- input ----------------------------------------------------------------------------------------------
    def feed(self, data: bytes) -> bytes:
        """Take bytes from the client; return what the server answers. Never raises on any input."""
        self._pending += data.decode("latin-1")     # every byte maps to a character; bad ones fail to parse
        chunks, consumed = split_statements(self._pending)
        errors, runnable = [], []
        for text, sep, start in chunks:
            if is_blank(text):
                continue
            try:
                runnable.append(parse_statement(text, sep))
            except ParseError as exc:
                line, col = self._position(start + exc.offset)
                errors.append(self.line("error", f"!!! {line}.{col}: {exc}"))
            except RecursionError:
                line, col = self._position(start)
                errors.append(self.line("error", f"!!! {line}.{col}: syntax error, expression nested too deeply"))
        self._advance(consumed)
        if len(self._pending) > MAX_PENDING_CHARS:
            errors.append(self.line("error", f"!!! {self._line}.{self._col}: statement longer than "
                                             f"{MAX_PENDING_CHARS} characters, discarded"))
            self._advance(len(self._pending))
        out = errors                                 # parse errors come before the packet's other output
        for stmt in runnable:
            out.extend(self.execute(stmt))
        return b"".join(out)

    def _position(self, offset: int) -> tuple[int, int]:
        before = self._pending[:offset]
        nl = before.count("\n")
        if nl == 0:
            return self._line, self._col + len(before)
        return self._line + nl, len(before) - before.rfind("\n")

    def _advance(self, n: int) -> None:
        self._line, self._col = self._position(n)
        self._pending = self._pending[n:]

    # -- execution ------------------------------------------------------------------------------------------
    def execute(self, stmt: Statement, inherited_tag: Optional[str] = None) -> list[bytes]:
        self.world.statements += 1
        tag = stmt.tag or inherited_tag or "notag"
        try:
            return self._execute(stmt, tag)
        except UrbiRuntimeError as exc:
            return [self.line(tag, f"!!! {exc}")]
        except (ArithmeticError, ValueError, TypeError, RecursionError) as exc:  # never crash the server
            return [self.line(tag, f"!!! {type(exc).__name__}: {exc}")]

    def _execute(self, stmt: Statement, tag: str) -> list[bytes]:
        kind = stmt.kind
        if kind == "query":
            return [self.line(tag, format_value(self.evaluate(_expression(stmt))))]
        if kind == "assign":
            self.assign(stmt)
            if "end" in stmt.flags:
                return [self.line(tag, "*** end")]
            return []
        if kind == "loop":
            if len(self.loops) >= MAX_LOOPS:
                raise UrbiRuntimeError(f"too many loops on this connection (limit {MAX_LOOPS})")
            self.loops.append((tag, _part(stmt.body, "a loop body")))
            return []
        if kind == "stop":
            self.loops = [(t, body) for t, body in self.loops if t != stmt.arg]
            return []
        if kind == "motors":
            self.world.set_motors(stmt.arg == "on")
            return []
        if kind == "ping":
            return [self.line(tag, f"*** pong time={int(self.world.now_ms)}")]
        if kind == "strict":
            self.strict = True
            return []
        raise UrbiRuntimeError(f"unsupported statement {kind}")

    def cycle(self) -> bytes:
        """Run every loop once (called each server cycle, after the servos moved)."""
        out: list[bytes] = []
        for _loop_tag, body in list(self.loops):
            out.extend(self.execute(body, None))
        return b"".join(out)

    # -- values ---------------------------------------------------------------------------------------------
    def _unknown(self, ref: Ref) -> UrbiRuntimeError:
        name = f"{self.conn_id}.{ref.name}" if ref.field is None else f"{ref.name}.{ref.field}"
        return UrbiRuntimeError(f"Unknown identifier: {name}")

    def _device_field(self, ref: Ref) -> tuple[Device, str] | None:
        dev = self.world.device(ref.name)
        if dev is None:
            return None
        fld = ref.field or "val"
        allowed = JOINT_FIELDS if dev.settable else ("val",)
        if fld not in allowed:
            raise self._unknown(Ref(ref.name, fld))
        return dev, fld

    def read(self, ref: Ref) -> Value:
        found = self._device_field(ref)
        if found is None:
            key = ref.name if ref.field is None else f"{ref.name}.{ref.field}"
            if key in self.variables:
                return self.variables[key]
            raise self._unknown(ref)
        dev, fld = found
        if fld == "val":
            return float(dev.position)
        if fld == "load":
            return float(dev.load)
        if fld == "rangemin":
            return float(dev.range_deg[0])
        if fld == "rangemax":
            return float(dev.range_deg[1])
        return float(dev.gains.get(fld, 0.0))

    def assign(self, stmt: Statement) -> None:
        value = self.evaluate(_expression(stmt))
        ref = _part(stmt.target, "a target")
        found = self._device_field(ref)
        if found is None:
            if self.strict:
                raise self._unknown(ref)
            self.variables[ref.name if ref.field is None else f"{ref.name}.{ref.field}"] = value
            return
        dev, fld = found
        name = f"{dev.name}.{fld}"
        if not dev.settable or fld in ("rangemin", "rangemax"):
            raise UrbiRuntimeError(f"{name} is read-only")
        if not isinstance(value, float) or not math.isfinite(value):
            raise UrbiRuntimeError(f"Invalid value for {name}: expected a finite number")
        if fld == "load":
            self.world.set_load(dev, value)
        elif fld == "val":
            self.world.assign(dev, value, self._duration_ms(stmt, dev, value))
        else:
            dev.gains[fld] = value

    def _duration_ms(self, stmt: Statement, dev: Device, value: float) -> float | None:
        duration = None
        for name, expr in stmt.modifiers:
            amount = self.evaluate(expr)
            if not isinstance(amount, float) or not math.isfinite(amount) or amount < 0:
                raise UrbiRuntimeError(f"Invalid {name}: modifier: expected a non-negative number")
            if name in ("time", "smooth"):
                duration = amount
            elif name == "speed" and amount > 0:      # units per second
                duration = abs(dev.clamp(value) - dev.target) / amount * 1000.0
        return duration

    def evaluate(self, expr: Expr) -> Value:
        if isinstance(expr, Num):
            return expr.value
        if isinstance(expr, Str):
            return expr.value
        if isinstance(expr, Ref):
            return self.read(expr)
        if isinstance(expr, ListExpr):
            return tuple(self.evaluate(e) for e in expr.items)
        if isinstance(expr, Neg):
            v = self.evaluate(expr.operand)
            if not isinstance(v, float):
                raise UrbiRuntimeError("Invalid operand of unary -: expected a number")
            return -v
        if isinstance(expr, BinOp):
            a, b = self.evaluate(expr.left), self.evaluate(expr.right)
            if expr.op == "+" and isinstance(a, str) and isinstance(b, str):
                return a + b
            if not (isinstance(a, float) and isinstance(b, float)):
                raise UrbiRuntimeError(f"Invalid operands of {expr.op}: expected numbers")
            if expr.op == "+":
                return a + b
            if expr.op == "-":
                return a - b
            if expr.op == "*":
                return a * b
            if b == 0.0:
                raise UrbiRuntimeError("Division by zero")
            return a / b
        raise UrbiRuntimeError(f"cannot evaluate {type(expr).__name__}")


def _expression(stmt: Statement) -> Expr:
    if stmt.expr is None:
        raise UrbiRuntimeError("statement without an expression")
    return stmt.expr


def _part(value: Optional[T], what: str) -> T:
    """A part the parser always fills for this kind of statement (a parse error otherwise, never a crash)."""
    if value is None:
        raise UrbiRuntimeError(f"statement without {what}")
    return value
