"""A logger that keeps what it is given (where a node passes its rclpy logger), for tests of RejectionLog users."""
from __future__ import annotations


class Lines:
    def __init__(self) -> None:
        self.lines: list[tuple[str, str]] = []

    def error(self, text: str) -> None:
        self.lines.append(("error", text))

    def warning(self, text: str) -> None:
        self.lines.append(("warning", text))
