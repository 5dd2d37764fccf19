"""Search variables (``--vary VAR=LO:HI[:STEP]``) and the candidates they span.

A variable is an offset, in the task file's units, applied to one number of the file:

========================  =========================================================
``object.x|y|z``          the object's start position, in the reference frame R
``object.roll|pitch|yaw`` the object's start orientation: turns about R's x, y, z
                          axes through the object's origin (yaw, then pitch, then
                          roll applied on top of the file's orientation:
                          ``R = Rz(yaw) Ry(pitch) Rx(roll) R_file``)
``<robot>.base.x|y|z``    a robot's base position, in R
``<robot>.base.yaw``      a robot's base turned about R's z axis through its origin
``<robot>.grasp.x|y|z``   a robot's grasp point, in the object frame
``duration_scale``        a factor (not an offset) on every timing the file gives:
                          durations and times multiplied, speed limits divided by
                          it, acceleration limits by its square; 1 is the file
========================  =========================================================

``LO:HI:STEP`` spans ``LO, LO + STEP, ...`` up to and including ``HI`` (``-8:0:1`` is
nine values; when STEP does not divide the range, HI is added as the last value).
``LO:HI`` (no step) is a range for sampling (``--samples N``).
"""

from __future__ import annotations

import itertools
import math
import re
from dataclasses import dataclass

import numpy as np

from coopsim.errors import InputError

#: Most candidates one search may have (grid points, samples, refinement evaluations):
#: a search is bounded work.
MAX_CANDIDATES = 200_000

OBJECT_FIELDS = ("x", "y", "z", "roll", "pitch", "yaw")
BASE_FIELDS = ("x", "y", "z", "yaw")
GRASP_FIELDS = ("x", "y", "z")
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_SPEC = re.compile(rf"^\s*(?P<name>[^=\s]+)\s*=\s*(?P<lo>{_NUMBER})\s*:\s*(?P<hi>{_NUMBER})"
                   rf"\s*(?::\s*(?P<step>{_NUMBER})\s*)?$")


@dataclass(frozen=True)
class Variable:
    """One search variable.

    name : as given (``right.base.x``), the column name in results.csv
    target : ``"object"``, ``"base"``, ``"grasp"`` or ``"duration_scale"``
    robot : the robot's name for ``base`` / ``grasp``, else None
    field : ``x``, ``y``, ``z``, ``roll``, ``pitch``, ``yaw`` (None for duration_scale)
    lo, hi : the range (file units; a factor for duration_scale)
    step : the grid step, or None (sampling only)
    """

    name: str
    target: str
    robot: str | None
    field: str | None
    lo: float
    hi: float
    step: float | None = None

    @property
    def kind(self) -> str:
        """``"length"``, ``"angle"`` or ``"factor"``: the unit of the variable's values."""
        if self.target == "duration_scale":
            return "factor"
        return "angle" if self.field in ("roll", "pitch", "yaw") else "length"

    @property
    def neutral(self) -> float:
        """The value that leaves the file as it is (0, or 1 for a factor)."""
        return 1.0 if self.target == "duration_scale" else 0.0

    def grid_values(self) -> np.ndarray:
        """``lo, lo + step, ...`` up to and including ``hi``."""
        if self.step is None:
            raise InputError(f"--vary {self.name}: no STEP: give LO:HI:STEP for a grid, or "
                             "use --samples N")
        n = int(math.floor((self.hi - self.lo) / self.step + 1e-9))
        vals = [_clean(self.lo + k * self.step) for k in range(n + 1)]
        if vals[-1] < self.hi - 1e-9 * max(1.0, abs(self.hi)):
            vals.append(self.hi)
        return np.array(vals)

    def grid_count(self) -> int:
        """Number of grid values (without building them: a huge count is refused first)."""
        n = int(math.floor((self.hi - self.lo) / self.step + 1e-9))
        last = self.lo + n * self.step
        return n + 1 + (1 if last < self.hi - 1e-9 * max(1.0, abs(self.hi)) else 0)


def _clean(v: float) -> float:
    """``lo + k * step`` without the rounding noise of binary fractions (0.30000000000000004)."""
    return float(f"{v:.12g}")


def grid_count(variables) -> int:
    """Number of grid points, computed without building the grid."""
    n = 1
    for v in variables:
        n *= v.grid_count()
    return n


def parse_vary(specs, robot_names) -> list[Variable]:
    """Parse ``VAR=LO:HI[:STEP]`` strings against a task's robot names.

    Raises
    ------
    InputError
        One line naming the spec and what is wrong: syntax, unknown robot, unknown field,
        LO > HI, STEP <= 0, a variable given twice, a duration_scale range not positive.
    """
    if not specs:
        raise InputError("give at least one --vary VAR=LO:HI[:STEP]")
    out, seen = [], set()
    for spec in specs:
        m = _SPEC.match(str(spec))
        if not m:
            raise InputError(f"--vary {spec!r}: expected VAR=LO:HI or VAR=LO:HI:STEP with numbers "
                             "(e.g. robot1.base.x=-8:0:1)")
        name = m["name"]
        lo, hi = float(m["lo"]), float(m["hi"])
        step = None if m["step"] is None else float(m["step"])
        target, robot, field = _target(name, spec, robot_names)
        if not (math.isfinite(lo) and math.isfinite(hi)):
            raise InputError(f"--vary {spec!r}: LO and HI must be finite")
        if lo > hi:
            raise InputError(f"--vary {spec!r}: LO ({lo:g}) is greater than HI ({hi:g})")
        if step is not None and not (math.isfinite(step) and step > 0):
            raise InputError(f"--vary {spec!r}: STEP must be positive, got {step:g}")
        if target == "duration_scale" and lo <= 0:
            raise InputError(f"--vary {spec!r}: duration_scale is a factor on the file's "
                             f"timings and must be positive, got LO = {lo:g}")
        if name in seen:
            raise InputError(f"--vary {spec!r}: {name} is given twice")
        seen.add(name)
        out.append(Variable(name, target, robot, field, lo, hi, step))
    return out


def _target(name, spec, robot_names):
    if name == "duration_scale":
        return "duration_scale", None, None
    parts = name.split(".")
    if parts[0] == "object" and len(parts) == 2 and "object" not in robot_names:
        if parts[1] not in OBJECT_FIELDS:
            raise InputError(f"--vary {spec!r}: unknown field {parts[1]!r} of object: use "
                             f"one of {', '.join(OBJECT_FIELDS)}")
        return "object", None, parts[1]
    if len(parts) >= 3 and parts[-2] in ("base", "grasp"):
        robot, what, field = ".".join(parts[:-2]), parts[-2], parts[-1]
        if robot not in robot_names:
            raise InputError(f"--vary {spec!r}: unknown robot {robot!r}: the task has "
                             f"{', '.join(robot_names)}")
        fields = BASE_FIELDS if what == "base" else GRASP_FIELDS
        if field not in fields:
            raise InputError(f"--vary {spec!r}: unknown field {field!r} of {robot}.{what}: use "
                             f"one of {', '.join(fields)}")
        return what, robot, field
    if len(parts) >= 3 and ".".join(parts[:-2]) in robot_names:
        raise InputError(f"--vary {spec!r}: unknown field {parts[-2]!r} of robot "
                         f"{'.'.join(parts[:-2])}: use <robot>.base.x|y|z|yaw or "
                         "<robot>.grasp.x|y|z")
    if len(parts) >= 2 and ".".join(parts[:-1]) in robot_names:
        raise InputError(f"--vary {spec!r}: unknown field {parts[-1]!r} of robot "
                         f"{'.'.join(parts[:-1])}: use <robot>.base.x|y|z|yaw or "
                         "<robot>.grasp.x|y|z")
    raise InputError(f"--vary {spec!r}: unknown variable {name!r}: use object.x|y|z|roll|pitch|"
                     f"yaw, <robot>.base.x|y|z|yaw, <robot>.grasp.x|y|z or duration_scale "
                     f"(robots: {', '.join(robot_names)})")


def grid(variables) -> np.ndarray:
    """Every combination of the variables' grid values, ``(n, k)``, the last variable
    changing fastest."""
    n = grid_count(variables)
    if n > MAX_CANDIDATES:
        raise InputError(f"--vary: the grid has about {n} points, more than the limit of "
                         f"{MAX_CANDIDATES}: use larger steps, fewer variables or --samples N")
    axes = [v.grid_values() for v in variables]
    return np.array(list(itertools.product(*axes)), dtype=float).reshape(-1, len(variables))


def sample(variables, n: int, method: str = "lhs", seed: int = 0) -> np.ndarray:
    """``n`` candidates within the variables' ranges: a Latin hypercube
    (``scipy.stats.qmc.LatinHypercube``) or uniform random (``numpy`` generator), both
    from ``seed``, so a search is repeatable. Returns ``(n, k)``."""
    if not 1 <= n <= MAX_CANDIDATES:
        raise InputError(f"--samples must be within 1 and {MAX_CANDIDATES}, got {n}")
    k = len(variables)
    lo = np.array([v.lo for v in variables])
    hi = np.array([v.hi for v in variables])
    if method == "lhs":
        from scipy.stats import qmc
        try:
            lhs = qmc.LatinHypercube(d=k, rng=np.random.default_rng(seed))
        except TypeError:          # scipy < 1.15 names it seed
            lhs = qmc.LatinHypercube(d=k, seed=np.random.default_rng(seed))
        u = lhs.random(n)
    elif method == "random":
        u = np.random.default_rng(seed).random((n, k))
    else:
        raise InputError(f"--sampler must be lhs or random, got {method!r}")
    return lo + u * (hi - lo)
