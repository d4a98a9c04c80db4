"""Parameter descriptions from a ROS params file's own comments, so the YAML is their one source.

For ``name: value  # text`` the description is ``text`` plus the comment lines right below that are indented
deeper than the key (continuations); a key without a trailing comment takes the comment block right above it
at its own indentation. What `ros2 param describe` shows is then what the file says.
"""
from __future__ import annotations

import re
from pathlib import Path

_KEY = re.compile(r"^(?P<indent>\s*)(?P<name>[A-Za-z_][A-Za-z0-9_]*):(?P<rest>.*)$")
_COMMENT = re.compile(r"^(?P<indent>\s*)#\s?(?P<text>.*)$")


def _trailing_comment(rest: str) -> str:
    """The comment after a YAML value (a '#' preceded by a space, outside quotes)."""
    quote = None
    for i, ch in enumerate(rest):
        if ch in "'\"":
            quote = None if quote == ch else (quote or ch)
        elif ch == "#" and quote is None and (i == 0 or rest[i - 1].isspace()):
            return rest[i + 1:].strip()
    return ""


def parameter_descriptions(path: str | Path) -> dict[str, str]:
    """{parameter name: description} for the keys under ``ros__parameters:`` in the file at `path`."""
    lines = Path(path).read_text(encoding="utf-8").splitlines()
    out: dict[str, str] = {}
    in_params, params_indent = False, -1
    above: list[str] = []
    above_indent = -1
    i = 0
    while i < len(lines):
        line = lines[i]
        key, comment = _KEY.match(line), _COMMENT.match(line)
        if comment:
            indent = len(comment["indent"])
            if indent != above_indent:
                above, above_indent = [], indent
            above.append(comment["text"].strip())
        elif key:
            indent = len(key["indent"])
            if key["name"] == "ros__parameters":
                in_params, params_indent = True, indent
            elif in_params and indent <= params_indent:
                in_params = False
            elif in_params:
                parts = [t for t in [_trailing_comment(key["rest"])] if t]
                j = i + 1
                while parts and j < len(lines):   # continuation lines of a trailing comment
                    more = _COMMENT.match(lines[j])
                    if not more or len(more["indent"]) <= indent:
                        break
                    parts.append(more["text"].strip())
                    j += 1
                if not parts and above_indent == indent:
                    parts = above
                out[key["name"]] = " ".join(parts)
                i = j - 1 if j > i + 1 else i
            above, above_indent = [], -1
        elif not line.strip():
            above, above_indent = [], -1
        i += 1
    return out
