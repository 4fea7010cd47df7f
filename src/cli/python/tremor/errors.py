"""The errors the tremor module raises, with the fields the command line prints.

Every one is a TremorError; the input errors are also ValueErrors and an output error an OSError,
so that code catching the built-in types keeps working. Anything else the core refuses is a
contract violation inside the tool, raised as RuntimeError("internal error: ...").
"""

from __future__ import annotations


class TremorError(Exception):
    """Base class of the module's errors."""


class InputError(TremorError, ValueError):
    """A model or problem file (or dict) that is malformed or unphysical.

    Attributes: file (the path, or "<dict>"), pointer (a JSON pointer into it, "" for the whole
    document), expected and found; str(error) is the command line's message,
    "FILE: POINTER: expected EXPECTED, found FOUND".
    """

    def __init__(self, message: str, file: str, pointer: str, expected: str, found: str) -> None:
        super().__init__(message)
        self.file = file
        self.pointer = pointer
        self.expected = expected
        self.found = found


class DesignError(TremorError, ValueError):
    """A design that cannot be applied, or a closed reflex loop that is unstable."""


class ArgumentError(TremorError, ValueError):
    """A keyword argument out of its range: argument (its name), expected and found, as the
    command line names an option."""

    def __init__(self, message: str, argument: str, expected: str, found: str) -> None:
        super().__init__(message)
        self.argument = argument
        self.expected = expected
        self.found = found


class OutputError(TremorError, OSError):
    """A results folder that cannot be written (it exists without force=True, or is an input)."""


__all__ = ["TremorError", "InputError", "DesignError", "ArgumentError", "OutputError"]
