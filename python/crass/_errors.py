"""The exceptions of crass. The C++ library's ConfigError, IoError and RunError
arrive as these classes (crass._core translates them), with the library's one-line
message unchanged."""

from typing import Optional

__all__ = ["Error", "ConfigError", "IoError", "RunError"]


class Error(Exception):
    """Base class of every error crass raises on purpose."""

    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


class ConfigError(Error, ValueError):
    """A configuration mistake: an unknown stage or key, a wrong type, a bad unit, an
    unreadable file. The message is the one line `crass fill` prints; the attributes
    hold what it names, as the C++ library's error carries it (None where it names
    nothing):

        file   the configuration: its path, "<string>" for a YAML string, "<dict>"
               for a dict, "built-in default"; None for most errors of an override
        line   the 1-based line in that file (never for a dict, whose lines would
               be those of the text crass makes of it, nor for an override)
        stage  the stage ("fill") or section ("amd", "outputs", "inputs",
               "cavities" for a per-cavity override)
        key    the key; at the top level, the section ("unknown section 'colour'")
    """

    def __init__(self, message: str, file: Optional[str] = None, line: Optional[int] = None,
                 stage: Optional[str] = None, key: Optional[str] = None):
        if file == "<dict>" and line is not None:  # a line of the JSON text crass made of the dict
            message = message.replace(f"<dict>:{line}: ", "<dict>: ", 1)
            line = None
        super().__init__(message)
        self.file, self.line, self.stage, self.key = file, line, stage, key


class IoError(Error, OSError):
    """A file that cannot be read or written (missing, unreadable, not a point cloud,
    corrupt, an unknown extension). `file` is the path the message names, as the C++
    library's error carries it (crass::IoError::file; "-" shows as /dev/stdin or
    /dev/stdout); None for a failure of no one file (an unknown format name)."""

    def __init__(self, message: str, file: Optional[str] = None):
        super().__init__(message)
        self.file = file


class RunError(Error, RuntimeError):
    """The pipeline cannot run on this scan (fewer than 10 finite points, an AMD that
    cannot be estimated, an output path equal to the input)."""
