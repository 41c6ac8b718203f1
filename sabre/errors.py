"""Exceptions of the sabre package (DESIGN.md section 11, habit 1)."""

from __future__ import annotations

__all__ = ["SabreError", "SabreConfigError", "CheckpointError"]


class SabreError(ValueError):
    """Root of every error that sabre raises on bad user input."""


class SabreConfigError(SabreError):
    """A SABRE configuration file or dictionary is malformed.

    Parameters
    ----------
    message : str
        What is wrong, naming the bad value.
    key : str, optional
        Dotted path of the offending key, e.g. ``"speciation.target_species"``.
    file : str, optional
        Configuration file the key was read from.
    line : int, optional
        1-based line of the key in ``file``.

    Attributes
    ----------
    key, file, line
        As given; ``None`` when unknown.
    reason : str
        ``message`` alone, without file, line and key.
    """

    def __init__(
        self,
        message: str,
        key: str | None = None,
        file: str | None = None,
        line: int | None = None,
    ) -> None:
        self.key = key
        self.file = file
        self.line = line
        self.reason = message
        where = ""
        if file is not None:
            where = f"{file}:{line}: " if line is not None else f"{file}: "
        what = f"key {key!r}: " if key else ""
        super().__init__(where + what + message)


class CheckpointError(SabreError):
    """A checkpoint file is missing, damaged, of another format version or of wrong content.

    Parameters
    ----------
    message : str
        One line naming the file and, for wrong content, the key.
    key : str, optional
        Path of the offending key in the checkpoint, e.g. ``"genomes[3].fitness"``.
    damaged : bool
        True when the file is truncated or corrupt (an older checkpoint may do instead).
    """

    def __init__(self, message: str, key: str | None = None, damaged: bool = False) -> None:
        super().__init__(message)
        self.key = key
        self.damaged = damaged

