"""fineplan from Python: exact contact spaces, states and plans of planar assembly tasks.

A session::

    >>> import fineplan
    >>> task = fineplan.default_task()
    >>> task.classify(50, 25, 0)["contacts"][:2]
    ['e0/corner.v3', 'e3/corner.v3']
    >>> len(task.topology()["states"])
    64

Numbers go in as ints, fractions.Fraction or texts in the task file's syntax
("12.5", "-7/3"); orientations as degrees (the same) or "t=P/Q" (tan(phi/2)).
They come out as in the command line's JSON (INTERFACE §4), with every exact
number (a text "P/Q" or "P") turned into a fractions.Fraction and every
algebraic orientation into an Algebraic (its polynomial and isolating
interval); decimals (the "deg" of an orientation, the "*_decimal" fields) stay
texts. A refused task
raises TaskError (a ValueError) with the command line's message: file, line,
column, what to change.

A Task keeps what it has computed; its answers do not depend on the order of
the queries.
"""

import json
import re
from fractions import Fraction

from ._fineplan import Task as _Task
from ._fineplan import TaskError

__all__ = ["Algebraic", "Task", "TaskError", "load", "parse", "default_task", "exact"]

_EXACT = re.compile(r"^-?[0-9]+(/[0-9]+)?$")


def _decimal_key(key):
    return key == "deg" or key.endswith("_decimal") or key.endswith("_deg")


class Algebraic:
    """An irrational orientation's t = tan(phi/2) (INTERFACE §3): the only root of the
    integer polynomial sum poly[i] t^i in the open interval (lo, hi)."""

    __slots__ = ("poly", "interval")

    def __init__(self, poly, interval):
        self.poly = tuple(int(c) for c in poly)
        lo, hi = interval
        self.interval = (Fraction(lo), Fraction(hi))

    def value_at(self, t):
        """The polynomial at a Fraction t, exactly."""
        return sum(Fraction(c) * t**i for i, c in enumerate(self.poly))

    def __eq__(self, other):
        return isinstance(other, Algebraic) and (self.poly, self.interval) == (other.poly, other.interval)

    def __hash__(self):
        return hash((self.poly, self.interval))

    def __repr__(self):
        lo, hi = self.interval
        return f"Algebraic(poly={list(self.poly)}, interval=({lo}, {hi}))"


def exact(value):
    """Turns every exact number of a JSON value ("P/Q" or "P") into a Fraction, and
    every algebraic number ({"poly": [...], "interval": [lo, hi]}) into an Algebraic.

    Decimals stay texts: the values of the keys "deg", "*_deg" and "*_decimal",
    and every text with a decimal point."""
    if isinstance(value, str):
        return Fraction(value) if _EXACT.match(value) else value
    if isinstance(value, list):
        return [exact(v) for v in value]
    if isinstance(value, dict):
        if set(value) == {"poly", "interval"}:
            return Algebraic(exact(value["poly"]), exact(value["interval"]))
        return {k: (v if _decimal_key(k) else exact(v)) for k, v in value.items()}
    return value


def _text(x):
    if isinstance(x, bool):
        raise TypeError("a number, not a bool")
    if isinstance(x, Fraction):
        return f"{x.numerator}/{x.denominator}"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, str):
        return x
    raise TypeError(f"{x!r}: give an int, a Fraction or a text (floats are not exact)")


def _json_text(plan):
    if isinstance(plan, str):
        with open(plan, encoding="utf-8") as f:
            return f.read()
    return json.dumps(_plain(plan))


def _plain(value):
    """Fractions back to the JSON's texts (a plan dict read by this package)."""
    if isinstance(value, Fraction):
        return str(value.numerator) if value.denominator == 1 else f"{value.numerator}/{value.denominator}"
    if isinstance(value, Algebraic):
        return {"poly": [str(c) for c in value.poly], "interval": [_plain(v) for v in value.interval]}
    if isinstance(value, list):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


class Task:
    """A task (INTERFACE §1) and what fineplan computes for it, each part built on first use."""

    def __init__(self, core):
        self._core = core

    def classify(self, x, y, phi):
        """The configuration's class, occurring contacts (by name) and order, as `fineplan classify`."""
        return exact(json.loads(self._core.classify_json(_text(x), _text(y), _text(phi))))

    def topology(self):
        """The certified contact space over the orientation window, as `fineplan cspace` (states, G-Nom)."""
        return exact(json.loads(self._core.topology_json()))

    def slice(self, phi):
        """The contact space at one orientation, as `fineplan slice`: its vertices and edges
        with their contact sets, coordinates exact (phi rational in t: "t=P/Q", or degrees)."""
        return exact(json.loads(self._core.slice_json(_text(phi))))

    def envelopes(self):
        """Every contact's envelopes CU and CUr (thesis 4.3), as `fineplan uncertainty
        --no-regions`: {"CU": ..., "CUr": ...}."""
        return exact(json.loads(self._core.envelopes_json()))

    def states(self):
        """The states of the task (chapter 5), as `fineplan states`: contact sets, pieces,
        reaction cones, complementary states, confusable and contiguous pairs."""
        return exact(json.loads(self._core.states_json()))

    def estimate(self, x, y, phi, force):
        """The states in which the observed configuration (x, y, phi) and the sensed force
        (fx, fy, tau) in the gripper frame can occur, as `fineplan estimate`."""
        fx, fy, tau = (_text(c) for c in force)
        return exact(json.loads(self._core.estimate_json(_text(x), _text(y), _text(phi), fx, fy, tau)))

    def outcomes(self, x, y, phi, t):
        """The possible phase-2 outcomes of the commanded direction t = (tx, ty, tq) at a contact configuration."""
        tx, ty, tq = (_text(c) for c in t)
        return exact(json.loads(self._core.outcomes_json(_text(x), _text(y), _text(phi), tx, ty, tq)))

    def plan(self, depth=3, max_repeats=3):
        """The plan file of `fineplan plan` (complete or not) as a dict; plan_table() is its table."""
        return exact(json.loads(self._core.plan_json(depth, max_repeats)))

    def plan_table(self):
        """The table for a person of the last plan()."""
        return self._core.plan_table()

    def verify(self, plan):
        """`fineplan verify`: re-checks a plan (a dict from plan() or a file's path) against the task."""
        return json.loads(self._core.verify_json(_json_text(plan)))


def load(path):
    """Reads a task file."""
    return Task(_Task.load(str(path)))


def parse(text, name="text"):
    """Reads a task from its text; `name` is the file name the messages give."""
    return Task(_Task.parse(text, name))


def default_task():
    """The embedded default task (a block into a corner)."""
    return Task(_Task.default_task())
