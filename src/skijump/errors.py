"""The project's own error types: every failure a user can cause is one of these, with a message
that names what was wrong (the field, the value, the allowed range, the node)."""


class SkijumpError(Exception):
    """Base of every error the tool reports to a user (printed without a traceback)."""


class ConfigError(SkijumpError):
    """A scenario or data file is malformed: ``path`` names the field (dotted), ``message`` says why."""

    def __init__(self, path: str, message: str) -> None:
        self.path = path
        self.message = message
        super().__init__(f"{path}: {message}" if path else message)


class LockstepError(SkijumpError):
    """The lockstep run could not go on (a participant timed out, died or broke the protocol)."""


class BagError(SkijumpError):
    """A bag is missing, truncated or corrupt."""
