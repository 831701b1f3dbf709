"""The fixed choices of a drive and its analyses, as string enums.

Each member is a :class:`str` equal to its value (``Layout.SPLIT == "split"``), formats and
serialises (JSON, CSV, f-strings) as that value, and hashes like it, so a member and the plain
string from a design file are interchangeable as values and as dict keys.
"""

from __future__ import annotations

from enum import StrEnum


class Flank(StrEnum):
    """The two flanks of a worm groove: A (``theta`` of eq. 19) and B (``theta + pi``)."""

    A = "A"
    B = "B"


class Hand(StrEnum):
    """Thread hand of the worm (design key ``hand``)."""

    RIGHT = "right"
    LEFT = "left"


class Layout(StrEnum):
    """Worm layout (design key ``layout``): one section with both flanks, or two sections."""

    SINGLE = "single"
    SPLIT = "split"


class RollerSpin(StrEnum):
    """How the roller turns on its pin in the meshing analyses (:mod:`.performance`)."""

    FIXED = "fixed"
    ROLLING = "rolling"


class RollerKind(StrEnum):
    """Kind of a catalogue roller (:mod:`.catalogue`)."""

    CAM_FOLLOWER = "cam_follower"
    """Stud-type needle track roller."""
    BALL_BEARING = "ball_bearing"


class BoreFeatureKind(StrEnum):
    """Feature of a worm or wheel bore (:mod:`.mounting`); the wheel has none or a keyway."""

    NONE = "none"
    KEYWAY = "keyway"
    FLAT = "flat"
    SETSCREW = "setscrew"


def flank_sign(flank: str) -> float:
    """``+1.0`` for flank A, ``-1.0`` for flank B (any other value: ``-1.0``).

    Flank B faces the other way from flank A (``theta + pi``): the sign turns a flank's wheel
    turn to contact into the signed transmission error and backlash of :mod:`rollerworm.contact`.
    """
    return 1.0 if flank == Flank.A else -1.0


def hand_sign(hand: str) -> int:
    """``+1`` for a right-hand worm (the paper's frames), ``-1`` for a left-hand one."""
    return 1 if hand == Hand.RIGHT else -1


def hand_of_sign(sign: float) -> Hand:
    """The hand of :attr:`Design.hand <rollerworm.geometry.design.Design.hand>` ``sign``."""
    return Hand.RIGHT if sign > 0 else Hand.LEFT


class KeySource(StrEnum):
    """What set a design key's value (the report's design table)."""

    FILE = "design file"  # given, and not the key's default
    DEFAULT = "default"  # the key's default value
    RULE = "rule"  # left unset, derived by a design rule (geometry/rules.py)
    CATALOGUE = "catalogue roller"  # taken from the catalogue roller named by ``roller``
    UNSET = "unset"  # left unset, and no rule needs it (an optional feature)
    UNUSED = "not used"  # a split worm's key in a single worm's design
