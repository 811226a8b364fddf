"""Errors the command line reports in one line (exit status 2), and the parser that does so."""

from __future__ import annotations

import argparse
import sys
from typing import NoReturn


class UsageError(ValueError):
    """A bad input: the message names the problem and the valid values, in one line."""


class Terminated(Exception):
    """Raised at a consistent point (a rollout's end, a DAgger episode's end) after a SIGTERM, so training
    stops with every stored step saved."""


def one_line(exc: BaseException) -> str:
    """``exc`` as one line: its message's lines joined, at most 400 characters."""
    text = " ".join(str(exc).split()) or type(exc).__name__
    if not isinstance(exc, ValueError | UsageError | FileNotFoundError):
        text = f"{type(exc).__name__}: {text}"
    return text if len(text) <= 400 else text[:397] + "..."


class Parser(argparse.ArgumentParser):
    """An ``ArgumentParser`` whose errors are one line (``<prog>: error: ...``) with exit status 2."""

    def error(self, message: str) -> NoReturn:
        print(f"{self.prog}: error: {' '.join(message.split())}", file=sys.stderr)
        raise SystemExit(2)


def positive_int(name: str, value: int, minimum: int = 1) -> int:
    """``value`` if it is an integer >= ``minimum``, else a :class:`UsageError` naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, int | float) or int(value) != value or value < minimum:
        raise UsageError(f"{name} must be an integer >= {minimum} (got {value!r})")
    return int(value)
