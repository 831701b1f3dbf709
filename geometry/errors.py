"""Error types shared by every layer of rollerworm.

Every error rollerworm raises on purpose is a :class:`RollerwormError`:

* :class:`DesignError`: a design (its keys, its file, the resolved drive) that cannot give a
  working drive; ``parameter`` names the design key.
* :class:`ArgumentError`: a bad argument of a library function, named as a Python caller writes
  it (``steps``, ``errors["centre_distance"]``, ``torque_nm``). The command line turns the name
  into its option (``rollerworm.cli.flags``).
* ``rollerworm.exploration.executor.ClusterError``: a dask scheduler that cannot be reached or
  has no worker.
* ``rollerworm.export.atomic.OutputError``: a file that cannot be written completely.
* ``rollerworm.export.folder.FolderInUseError``: an output folder another process is writing
  (an ``ArgumentError`` naming ``out``).
* :class:`InternalError`: a failure of rollerworm itself or of the CAD kernel on an input that
  passed every check; the command line exits 3 and asks for a bug report.

``DesignError`` and ``ArgumentError`` are also ``ValueError``s. All of them pickle with their
attributes: they may come from a forked child (:mod:`rollerworm.parallel.fork`) or a dask worker.
"""

from __future__ import annotations

from typing import Any


class RollerwormError(Exception):
    """Base of every error rollerworm raises on purpose (catch this one for all of them)."""


class DesignError(RollerwormError, ValueError):
    """A parameter value or a resolved design that cannot give a working drive.

    Attributes:
        parameter: Name of the offending parameter (a configuration key), or
            ``None`` when the problem is not tied to one key (a malformed file).
    """

    def __init__(self, message: str, parameter: str | None = None):
        super().__init__(message)
        self.parameter = parameter

    def __reduce__(self) -> tuple[Any, ...]:
        # pickled with its parameter: it may come from a forked child (rollerworm.parallel.fork)
        return type(self), (str(self), self.parameter)


class ArgumentError(RollerwormError, ValueError):
    """A bad argument of a library function, one line naming the Python argument first.

    ``str(exc)`` is ``f"{argument} {value!r} {reason}"``, with the unit after the value when
    there is one: ``steps 0 is out of range [1, 100000]``, ``torque_nm -5 N m is out of range
    (0, 1e+07]``. The command line shows the same with the option in place of the argument
    (``rollerworm.cli.flags.render``).

    Attributes:
        argument: The argument as a caller writes it: ``steps``, ``errors["centre_distance"]``,
            ``torque_nm``, ``options.feed``.
        value: The value given.
        reason: What is wrong with it, e.g. ``"is out of range [1, 10000]"``.
        unit: Unit shown after the value (``""``: none).
        value_text: How the value is shown (``None``: its ``repr``); see :attr:`shown_value`.
    """

    def __init__(
        self, argument: str, value: Any, reason: str, unit: str = "", value_text: str | None = None
    ):
        self.argument = argument
        self.value = value
        self.reason = reason
        self.unit = unit
        self.value_text = value_text
        super().__init__(f"{argument} {self.shown_value} {reason}")

    @property
    def shown_value(self) -> str:
        """The value as the message shows it, with its unit: ``"0"``, ``"1000.0 mm"``."""
        text = repr(self.value) if self.value_text is None else self.value_text
        return f"{text} {self.unit}" if self.unit else text

    @property
    def parameter(self) -> str:
        """The argument (as :attr:`DesignError.parameter` names a design key)."""
        return self.argument

    def __reduce__(self) -> tuple[Any, ...]:
        return type(self), (self.argument, self.value, self.reason, self.unit, self.value_text)


class InternalError(RollerwormError):
    """A failure of the program or the CAD kernel on an input that passed every check.

    Not the user's mistake: the design was valid, the options in range, yet a step that must
    succeed did not (e.g. the worm came out as 0 solids instead of one). The command line prints
    ``rollerworm: internal error: MESSAGE`` and where to report it, and exits 3.
    """
