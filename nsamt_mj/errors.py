"""The package's exception root: every error a user can provoke is one of these."""

from __future__ import annotations


class NsamtError(Exception):
    """Root of all errors raised by nsamt_mj on bad input or infeasible requests."""


class ParameterError(NsamtError, ValueError):
    """A parameter is unknown, of the wrong type or outside its valid range.

    The message names the key (``group.field``), the value given and the valid range.
    """


class InfeasibleRequestError(NsamtError):
    """A requested motion cannot be met by the plant (e.g. a sleeve arrival time the actuator cannot reach)."""


class SimulationFailure(NsamtError, RuntimeError):
    """A simulation diverged or MuJoCo reported an error for it."""


class PlantOnlyError(NsamtError):
    """A controller read a parameter that belongs to the plant alone (its environment, its true drive motor, the
    sensors' noise seed): a real transmission controller cannot know it (``params.controller_view``)."""
