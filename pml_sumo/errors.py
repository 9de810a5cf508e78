"""Exception hierarchy: every error raised on purpose by pml_sumo derives from PmlSumoError."""
from __future__ import annotations


class PmlSumoError(Exception):
    """Root of all pml_sumo errors."""


class ConfigError(PmlSumoError, ValueError):
    """A configuration value is out of range or an unknown key was given."""


class UnknownTownError(PmlSumoError, KeyError):
    """A town name that is neither built in nor imported."""

    def __str__(self) -> str:  # KeyError would otherwise quote the message
        return str(self.args[0]) if self.args else ""


class NetworkBuildError(PmlSumoError, RuntimeError):
    """netconvert failed; the message carries netconvert's own output."""


class NetworkFileError(PmlSumoError, ValueError):
    """A .net.xml file is missing or malformed."""


class TrackFileError(PmlSumoError, ValueError):
    """A tracks file is malformed or names edges/lanes that do not fit the network."""


class SimulationError(PmlSumoError, RuntimeError):
    """SUMO could not be started or stepped."""


class UndeclaredInputError(PmlSumoError, AttributeError):
    """An agent read an observation field of an input it does not declare (`Agent.inputs`)."""


class CheckpointError(PmlSumoError, ValueError):
    """A model checkpoint is missing, corrupted or does not match the model it should build."""


class ImageError(PmlSumoError, ValueError):
    """An image has the wrong shape, dtype or cannot be read."""


class OsmImportError(PmlSumoError, ValueError):
    """An OpenStreetMap file cannot become a town: unreadable, no drivable road, or a name clash."""


class DatasetError(PmlSumoError, ValueError):
    """A dataset folder is incomplete or one of its files (dataset.json, a shard, a manifest) is malformed."""


class ResultsFileError(PmlSumoError, ValueError):
    """A results table (results.csv) holds a row or column that is not a results row."""


class ResumeError(ConfigError):
    """A run would resume work started with other inputs or options (pass --force-resume or a new --out)."""


class LockedError(PmlSumoError, RuntimeError):
    """A results folder is held by another live run."""


class WorkerError(PmlSumoError, RuntimeError):
    """A worker process failed twice on the same task (its shard or batch is named)."""



class EvaluationError(PmlSumoError, RuntimeError):
    """An evaluation produced no result: every episode failed (their tracebacks are under errors/)."""
