"""The exceptions of crass. The C++ library's ConfigError, IoError and RunError
arrive as these classes (crass._core translates them), with the library's one-line
message unchanged."""

import re

__all__ = ["Error", "ConfigError", "IoError", "RunError"]


class Error(Exception):
    """Base class of every error crass raises on purpose."""

    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


_SET = re.compile(r"--set '(?P<name>[^'=]*)(=[^']*)?'")
_LINE = re.compile(r"(?P<file>.*):(?P<line>[0-9]+)")
_STAGE = re.compile(r"\bstage '(?P<name>[^']*)'")
_SECTION = re.compile(r"(?P<name>amd|outputs|inputs|cavities)\b")
_KEY = re.compile(r"\b(?:key|section) '(?P<name>[^']*)'")


def _where(message: str):
    """(file, line, stage, key) named by a configuration message, None where absent.

    Messages read "FILE:LINE: stage 'S': key 'K': what", "FILE: amd: key 'K': what",
    "FILE:LINE: unknown section 'K' ..." or "--set 'S.K=V': what"."""
    file = line = stage = key = None
    rest = message
    override = _SET.match(message)
    if override:
        name = override["name"]
        stage, _, key = name.partition(".")
        return None, None, stage or None, key or None
    head, sep, tail = message.partition(": ")
    if sep:
        located = _LINE.fullmatch(head)
        file, line = (located["file"], int(located["line"])) if located else (head, None)
        rest = tail
    found = _STAGE.search(rest) or _SECTION.match(rest)
    if found:
        stage = found["name"]
    found = _KEY.search(rest)
    if found:
        key = found["name"]
    return file, line, stage, key


class ConfigError(Error, ValueError):
    """A configuration mistake: an unknown stage or key, a wrong type, a bad unit, an
    unreadable file. The message is the one line `crass fill` prints, and the
    attributes `file`, `line`, `stage` and `key` hold what it names (None where it
    names nothing). A configuration given as a dict has no line numbers: `file` is
    "<dict>"; one given as a YAML string is "<string>"."""

    def __init__(self, message: str):
        file, line, stage, key = _where(message)
        if file == "<dict>" and line is not None:  # lines of the JSON text crass made
            message = message.replace(f"<dict>:{line}: ", "<dict>: ", 1)
            line = None
        super().__init__(message)
        self.file, self.line, self.stage, self.key = file, line, stage, key


class IoError(Error, OSError):
    """A file that cannot be read or written (missing, unreadable, not a point cloud,
    corrupt, an unknown extension). `file` is the path the message names."""

    def __init__(self, message: str):
        super().__init__(message)
        self.file = message.partition(": ")[0]


class RunError(Error, RuntimeError):
    """The pipeline cannot run on this scan (fewer than 10 finite points, an AMD that
    cannot be estimated, an output path equal to the input)."""
