"""The subset of the URBI 1 language the mock server understands, as the 1.0 kernel parses it.

    statement := [tag ('+' flag)* ':'] core
    core      := 'loop' statement | 'stop' tag | ('motors' | 'motor') ('on' | 'off') | 'ping' | 'strict'
               | lvalue '=' expr (('time' | 'speed' | 'smooth') ':' expr)* | expr
    lvalue    := name ['.' field]            (a bare device name is an alias of name.val)
    expr      := sums and products of numbers (with time units ms, s, m, h), strings, lvalues, [lists], (expr)

Statements end with a separator: ``;`` sequence, ``,`` background, ``&`` same instant, ``|`` right after.
`split_statements` cuts complete statements off a buffer; `parse_statement` turns one into a tree or raises
`ParseError` carrying the offending token and its offset, for the kernel's ``L.C: syntax error, unexpected X``.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import NoReturn, Optional, Union

SEPARATORS = ";,&|"
_TOKEN = re.compile(r"""
    (?P<ws>[ \t\r\n]+)
  | (?P<comment>//[^\n]*|\#[^\n]*)
  | (?P<number>(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?(?P<unit>ms|s|m|h)?(?![A-Za-z0-9_]))
  | (?P<ident>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<string>"(?:[^"\\\n]|\\.)*")
  | (?P<op><<|[:.=+\-*/()\[\],])
""", re.VERBOSE)
_UNIT_MS = {None: 1.0, "ms": 1.0, "s": 1000.0, "m": 60000.0, "h": 3600000.0}
MODIFIERS = ("time", "speed", "smooth")


class ParseError(Exception):
    def __init__(self, offset: int, unexpected: str) -> None:
        super().__init__(f"syntax error, unexpected {unexpected}")
        self.offset = offset          # character offset inside the statement text
        self.unexpected = unexpected


@dataclass(frozen=True)
class Token:
    kind: str          # number, ident, string, op, end
    text: str
    offset: int
    value: Union[float, str, None] = None


# -- tree ------------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Num:
    value: float


@dataclass(frozen=True)
class Str:
    value: str


@dataclass(frozen=True)
class Ref:
    name: str
    field: Optional[str]      # None: bare name


@dataclass(frozen=True)
class ListExpr:
    items: tuple["Expr", ...]


@dataclass(frozen=True)
class BinOp:
    op: str
    left: "Expr"
    right: "Expr"


@dataclass(frozen=True)
class Neg:
    operand: "Expr"


Expr = Union[Num, Str, Ref, ListExpr, BinOp, Neg]


@dataclass(frozen=True)
class Statement:
    """kind: query, assign, loop, stop, motors, ping, strict. tag: the statement's tag or None."""
    kind: str
    tag: Optional[str] = None
    target: Optional[Ref] = None
    expr: Optional[Expr] = None
    modifiers: tuple = ()             # ((name, expr), ...)
    body: Optional["Statement"] = None
    arg: Optional[str] = None         # stop: tag; motors: 'on'/'off'
    flags: tuple = ()


def split_statements(text: str) -> tuple[list[tuple[str, str, int]], int]:
    """Cut complete statements off `text`: ([(statement_text, separator, start_offset)], consumed_chars).

    A separator inside a string, brackets or parentheses does not end a statement. Text after the last
    separator is incomplete and stays for the next call.
    """
    out, start, depth, i, n = [], 0, 0, 0, len(text)
    while i < n:
        c = text[i]
        if c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                if text[j] == "\n":
                    break
                j += 2 if text[j] == "\\" else 1
            i = j + 1
            continue
        if c in "([":
            depth += 1
        elif c in ")]":
            depth = max(0, depth - 1)
        elif c in SEPARATORS and depth == 0:
            out.append((text[start:i], c, start))
            start = i + 1
        i += 1
    return out, start


def tokenize(text: str) -> list[Token]:
    tokens, pos = [], 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m:
            raise ParseError(pos, _describe(text[pos]))
        kind = m.lastgroup if m.lastgroup != "unit" else "number"
        if m.group("number") is not None:
            unit = m.group("unit")
            digits = m.group("number")[: len(m.group("number")) - (len(unit) if unit else 0)]
            tokens.append(Token("number", m.group(0), pos, float(digits) * _UNIT_MS[unit] if unit else float(digits)))
        elif kind == "string":
            tokens.append(Token("string", m.group(0), pos, _unescape(m.group(0)[1:-1])))
        elif kind in ("ident", "op"):
            tokens.append(Token(kind, m.group(0), pos))
        pos = m.end()
    tokens.append(Token("end", "", len(text)))
    return tokens


def _describe(ch: str) -> str:
    return ch if ch.isprintable() else f"'\\x{ord(ch):02x}'"


def _unescape(s: str) -> str:
    return re.sub(r"\\(.)", lambda m: {"n": "\n", "t": "\t"}.get(m.group(1), m.group(1)), s)


class _Parser:
    def __init__(self, tokens: list[Token], separator: str) -> None:
        self.t, self.i, self.sep = tokens, 0, separator

    def peek(self, k: int = 0) -> Token:
        return self.t[min(self.i + k, len(self.t) - 1)]

    def take(self) -> Token:
        tok = self.peek()
        self.i += 1
        return tok

    def fail(self, tok: Token) -> NoReturn:
        raise ParseError(tok.offset, tok.text if tok.kind != "end" else self.sep)

    def expect_op(self, op: str) -> Token:
        tok = self.take()
        if tok.kind != "op" or tok.text != op:
            self.fail(tok)
        return tok

    def statement(self) -> Statement:
        tag: Optional[str] = None
        flags: tuple[str, ...] = ()
        first = self.peek()
        if first.kind == "ident" and self.peek(1).text in (":", "+") and self.peek(1).kind == "op":
            j, fl = 1, []
            while self.peek(j).text == "+" and self.peek(j + 1).kind == "ident":
                fl.append(self.peek(j + 1).text)
                j += 2
            if self.peek(j).text == ":" and self.peek(j).kind == "op":
                tag, flags = first.text, tuple(fl)
                self.i += j + 1
        core = self.core()
        return Statement(core.kind, tag, core.target, core.expr, core.modifiers, core.body, core.arg, flags)

    def core(self) -> Statement:
        tok = self.peek()
        if tok.kind == "ident":
            word = tok.text
            nxt = self.peek(1)
            if word == "loop":
                self.take()
                if self.peek().kind == "end":
                    self.fail(self.peek())
                return Statement("loop", body=self.statement())
            if word == "stop" and nxt.kind == "ident":
                self.i += 2
                return Statement("stop", arg=nxt.text)
            if word in ("motors", "motor") and nxt.kind == "ident" and nxt.text in ("on", "off"):
                self.i += 2
                return Statement("motors", arg=nxt.text)
            if word in ("ping", "strict") and nxt.kind == "end":
                self.take()
                return Statement(word)
            if nxt.kind == "op" and nxt.text in ("=", "."):
                save = self.i
                ref = self.ref()
                if self.peek().kind == "op" and self.peek().text == "=":
                    self.take()
                    expr = self.expr()
                    mods = []
                    while self.peek().kind == "ident" and self.peek().text in MODIFIERS \
                            and self.peek(1).text == ":":
                        name = self.take().text
                        self.take()
                        mods.append((name, self.expr()))
                    return Statement("assign", target=ref, expr=expr, modifiers=tuple(mods))
                self.i = save
        return Statement("query", expr=self.expr())

    def ref(self) -> Ref:
        name = self.take()
        if name.kind != "ident":
            self.fail(name)
        if self.peek().kind == "op" and self.peek().text == ".":
            self.take()
            fld = self.take()
            if fld.kind != "ident":
                self.fail(fld)
            return Ref(name.text, fld.text)
        return Ref(name.text, None)

    def expr(self) -> Expr:
        left = self.term()
        while self.peek().kind == "op" and self.peek().text in "+-":
            op = self.take().text
            left = BinOp(op, left, self.term())
        return left

    def term(self) -> Expr:
        left = self.unary()
        while self.peek().kind == "op" and self.peek().text in "*/":
            op = self.take().text
            left = BinOp(op, left, self.unary())
        return left

    def unary(self) -> Expr:
        if self.peek().kind == "op" and self.peek().text in "+-":
            op = self.take().text
            inner = self.unary()
            return Neg(inner) if op == "-" else inner
        return self.primary()

    def primary(self) -> Expr:
        tok = self.peek()
        if tok.kind == "number":
            self.take()
            assert isinstance(tok.value, float)   # the lexer gives a number token its float value
            return Num(tok.value)
        if tok.kind == "string":
            self.take()
            return Str(str(tok.value))
        if tok.kind == "ident":
            return self.ref()
        if tok.kind == "op" and tok.text == "(":
            self.take()
            inner = self.expr()
            self.expect_op(")")
            return inner
        if tok.kind == "op" and tok.text == "[":
            self.take()
            items = []
            if not (self.peek().kind == "op" and self.peek().text == "]"):
                items.append(self.expr())
                while self.peek().kind == "op" and self.peek().text == ",":
                    self.take()
                    items.append(self.expr())
            self.expect_op("]")
            return ListExpr(tuple(items))
        self.fail(tok)


def parse_statement(text: str, separator: str = ";") -> Statement:
    """Parse one statement (without its separator). Raises ParseError."""
    parser = _Parser(tokenize(text), separator)
    stmt = parser.statement()
    if parser.peek().kind != "end":
        parser.fail(parser.peek())
    return stmt


def is_blank(text: str) -> bool:
    """An empty statement (``;;`` or a trailing comment) is legal and does nothing."""
    try:
        return len(tokenize(text)) == 1
    except ParseError:
        return False
