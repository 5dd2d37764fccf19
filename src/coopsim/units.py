"""Units declared in files, converted to SI/radians on load and back on output.

A file declares e.g. ``units: {length: cm, angle: deg, mass: kg}``; every value of
that kind in the file is converted with :func:`to_si` and reports/exports use
:func:`from_si` with the same declaration.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from coopsim.errors import InputError

LENGTH = {"m": 1.0, "cm": 0.01, "mm": 0.001, "in": 0.0254, "ft": 0.3048}
ANGLE = {"rad": 1.0, "deg": math.pi / 180.0}
MASS = {"kg": 1.0, "g": 0.001, "lb": 0.45359237}
TIME = {"s": 1.0, "ms": 0.001}


@dataclass(frozen=True)
class Units:
    """Declared units of a file. All factors multiply a file value to give SI."""

    length: str = "m"
    angle: str = "rad"
    mass: str = "kg"
    time: str = "s"

    @classmethod
    def from_mapping(cls, data, field: str = "units", source: str | None = None) -> "Units":
        if data is None:
            return cls()
        if not isinstance(data, dict):
            raise InputError(f"expected a mapping like {{length: cm, angle: deg}}, got {data!r}",
                             field, source)
        known = {"length": LENGTH, "angle": ANGLE, "mass": MASS, "time": TIME}
        kw = {}
        for key, value in data.items():
            if not isinstance(key, str) or key not in known:
                raise InputError(f"unknown unit kind {key!r}: use one of {sorted(known)}",
                                 f"{field}.{key}", source)
            if not isinstance(value, str) or value not in known[key]:
                raise InputError(f"unknown {key} unit {value!r}: use one of {sorted(known[key])}",
                                 f"{field}.{key}", source)
            kw[key] = value
        return cls(**kw)

    @property
    def length_factor(self) -> float:
        return LENGTH[self.length]

    @property
    def angle_factor(self) -> float:
        return ANGLE[self.angle]

    @property
    def mass_factor(self) -> float:
        return MASS[self.mass]

    @property
    def time_factor(self) -> float:
        return TIME[self.time]

    @property
    def inertia_factor(self) -> float:
        """kg m^2 per (mass unit * length unit^2)."""
        return self.mass_factor * self.length_factor ** 2

    def as_dict(self) -> dict:
        return {"length": self.length, "angle": self.angle, "mass": self.mass, "time": self.time}


SI = Units()
