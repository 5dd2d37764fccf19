"""Robot models: the paper's ROBOT, JOINT and LINK objects (Table 1).

A :class:`RobotModel` is immutable data, stored as per-joint arrays so the batch
kinematics kernels can use them directly. All values are SI / radians.

Denavit-Hartenberg conventions
------------------------------
``standard`` (default): ``A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``; joint i
turns about z of frame i-1.
``modified`` (Craig): ``A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)``; joint
i turns about z of frame i. Row i of the table holds ``alpha_{i-1}, a_{i-1}``.

For a revolute joint the table's ``theta`` is the joint's offset (the joint
variable q is added to it); for a prismatic joint ``d`` is the offset.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from coopsim.fileio.units import SI, Units

REVOLUTE = "revolute"
PRISMATIC = "prismatic"
STANDARD = "standard"
MODIFIED = "modified"


@dataclass(frozen=True, eq=False)
class RobotModel:
    """A serial arm described by its DH table, limits, dynamics and drives.

    Attributes (``n`` joints; arrays of shape ``(n,)`` unless noted)
    ----------------------------------------------------------------
    name : str
    joint_names : tuple[str, ...]
    joint_types : tuple[str, ...]           ``"revolute"`` or ``"prismatic"``
    a, alpha, d, theta : DH parameters (m, rad); theta/d hold the joint offset
    q_min, q_max : joint limits (rad or m)
    qd_max : joint speed limits (rad/s or m/s), ``inf`` when not given
    tau_max : joint torque/force limits (N m or N), ``inf`` when not given
    link_mass : link masses (kg)
    link_com : ``(n, 3)`` centre of mass in link frame i (m)
    link_inertia : ``(n, 3, 3)`` inertia about the centre of mass, in link frame i (kg m^2)
    link_radius : capsule radius of each link for drawing and interference (m)
    gear_ratio : joint-to-motor reduction (motor turns per joint turn)
    encoder_counts : encoder counts per motor revolution
    motor_inertia : rotor inertia at the motor (kg m^2), 0 when not given
    viscous_friction, coulomb_friction : at the joint (N m s/rad, N m), 0 when not given
    X_base : ``(4, 4)`` DH frame 0 in the robot's base frame B
    X_tool : ``(4, 4)`` tool frame T in the last DH frame n
    convention : ``"standard"`` or ``"modified"``
    units : the model file's declared units (for reports)
    notes : free text about provenance (which values are assumed or estimated)
    tool_length : length of the tool/gripper drawn beyond the last frame (m)
    tool_radius : its radius (m)
    """

    name: str
    joint_names: tuple
    joint_types: tuple
    a: np.ndarray
    alpha: np.ndarray
    d: np.ndarray
    theta: np.ndarray
    q_min: np.ndarray
    q_max: np.ndarray
    qd_max: np.ndarray
    tau_max: np.ndarray
    link_mass: np.ndarray
    link_com: np.ndarray
    link_inertia: np.ndarray
    link_radius: np.ndarray
    gear_ratio: np.ndarray
    encoder_counts: np.ndarray
    motor_inertia: np.ndarray
    viscous_friction: np.ndarray
    coulomb_friction: np.ndarray
    X_base: np.ndarray = field(default_factory=lambda: np.eye(4))
    X_tool: np.ndarray = field(default_factory=lambda: np.eye(4))
    convention: str = STANDARD
    units: Units = SI
    notes: str = ""
    tool_length: float = 0.0
    tool_radius: float = 0.0
    source: str = ""

    @property
    def n(self) -> int:
        """Number of joints."""
        return len(self.joint_names)

    @property
    def is_revolute(self) -> np.ndarray:
        return np.array([t == REVOLUTE for t in self.joint_types])

    @property
    def modified(self) -> bool:
        return self.convention == MODIFIED

    def dh_args(self) -> dict:
        """Keyword arguments of the kinematics kernels (plain arrays, no model object)."""
        return dict(a=self.a, alpha=self.alpha, d=self.d, theta=self.theta,
                    is_revolute=self.is_revolute, X_base=self.X_base,
                    modified=self.modified)

    def within_limits(self, q, tol: float = 1e-9) -> np.ndarray:
        """``(N,)`` bool: all joints of each configuration inside their limits."""
        q = np.atleast_2d(q)
        return np.all((q >= self.q_min - tol) & (q <= self.q_max + tol), axis=-1)

    def limit_margin(self, q) -> np.ndarray:
        """``(N, n)`` distance of each joint to its nearer limit (negative outside)."""
        q = np.atleast_2d(q)
        return np.minimum(q - self.q_min, self.q_max - q)

    # --- drives (Table 1, item 3) -------------------------------------------------
    def motor_angles(self, q) -> np.ndarray:
        """Motor shaft angle (rad) from joint angle: ``q * gear_ratio``."""
        return np.asarray(q, dtype=float) * self.gear_ratio

    def joint_from_motor(self, theta_m) -> np.ndarray:
        """Joint angle from motor shaft angle: ``theta_m / gear_ratio``."""
        return np.asarray(theta_m, dtype=float) / self.gear_ratio

    def encoder_counts_from_joint(self, q, rounded: bool = True) -> np.ndarray:
        """Encoder counts from joint angle: motor turns times counts per motor turn.

        With ``rounded`` the result is the integer count a controller sees.
        """
        c = self.motor_angles(q) / (2 * np.pi) * self.encoder_counts
        return np.rint(c).astype(np.int64) if rounded else c

    def joint_from_encoder_counts(self, counts) -> np.ndarray:
        """Joint angle from encoder counts (inverse of :meth:`encoder_counts_from_joint`)."""
        return self.joint_from_motor(np.asarray(counts, dtype=float) / self.encoder_counts
                                     * 2 * np.pi)

    @property
    def counts_per_joint_rev(self) -> np.ndarray:
        return self.encoder_counts * self.gear_ratio

    def __repr__(self) -> str:
        return f"RobotModel({self.name!r}, n={self.n}, convention={self.convention!r})"
