"""The names AL and AML programs predeclare: words a workcell may not give to its frames.

A leaf: the workcell reads this table without importing the front ends (the runtime reads the
workcell). The word lists are constants here; ``tests/test_reserved.py`` checks that they equal
the front ends' own tables (``robolang.al.prelude``, ``robolang.al.keywords``,
``robolang.aml.parser.KEYWORDS``), so a word added to a dialect cannot be forgotten here.
"""

from __future__ import annotations

from collections.abc import Mapping

from robolang.units import NAMED_DIMENSIONS, UNITS

#: AL's predeclared variables.
VARIABLES = frozenset({"speed_factor"})
#: AL's predeclared constants (vectors, rotations, frames, truth values, pi).
CONSTANTS = frozenset(
    "bpark false nildeproach nilrot niltrans nilvect pi station true x xhat y yhat ypark z zhat".split()
)
#: AL's devices: the arms and their hands.
DEVICES = frozenset("barm bhand yarm yhand".split())
#: AL's built-in functions (upper case).
FUNCTIONS = frozenset(
    """ABS ACOS ANGLE ASIN ATAN2 AXIS COS EXP FORCE FRAME INPUT INT INV LOG MAX MIN ORIENT POS ROT
    SIN SQRT TAN TORQUE TRANS UNIT VECTOR XCOMP YCOMP ZCOMP""".split()
)
#: The reserved words of AL (upper case).
AL_KEYWORDS = frozenset(
    """BEGIN END IF THEN ELSE FOR STEP UNTIL DO WHILE CASE OF COBEGIN COEND RETURN SIGNAL WAIT
    PAUSE ABORT STOP ON DEFER ENABLE DISABLE MOVE TO VIA WHERE WITH DIRECTLY IN OPEN CLOSE CENTER
    AFFIX UNFIX AT RIGIDLY NONRIGIDLY FROM AND OR NOT WRT PRINT PROMPT REQUIRE SCALAR VECTOR ROT
    FRAME TRANS EVENT ARRAY PROCEDURE DIMENSION VALUE REFERENCE""".split()
)
#: The reserved words of AML (upper case).
AML_KEYWORDS = frozenset(
    "NEW STATIC SUBR END IF THEN ELSE WHILE DO REPEAT UNTIL BEGIN RETURN AND OR NOT LT LE EQ NE GE GT".split()
)


def unit_names() -> frozenset[str]:
    """The unit names usable as identifiers (``N*m`` and the like are not names)."""
    return frozenset(key for key in UNITS if key.replace("_", "a").isalnum())


def predeclared() -> Mapping[str, str]:
    """Every predeclared name (lower case) → what it is, for messages (``a device``, …).

    A word in two groups is named by the later one (``AND`` is "a reserved word of AML").
    """
    out: dict[str, str] = {}
    for words, what in ((unit_names(), "a unit"), (NAMED_DIMENSIONS, "a dimension"),
                        (VARIABLES, "a variable"), (CONSTANTS, "a constant"),
                        (DEVICES, "a device"), (FUNCTIONS, "a function"),
                        (AL_KEYWORDS, "a reserved word"), (AML_KEYWORDS, "a reserved word of AML")):
        out.update((str(w).lower(), what) for w in words)
    return out
