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

General chains
--------------
``chain`` (URDF arms, any joint placed by any fixed transform and moving about any
axis): ``F_i = F_{i-1} @ Rz(q_i) @ T_i`` (revolute) or ``F_{i-1} @ Tz(q_i) @ T_i``
(prismatic), with ``joint_T[i] = T_i`` a constant 4 x 4 transform. Joint i turns about
z of frame i-1, as in standard DH (of which this is the generalisation: standard DH is
``T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``), so every consumer of joint frames
(Jacobians, dynamics with link i's data in frame i, capsules from origin i-1 to origin
i) treats both alike. Frame i sits on joint i+1's axis (z along it) and frame n is the
tip link's frame; ``X_link[i]`` is the URDF link frame of joint i's child in frame i
(see :mod:`coopsim.robots.chain`). For such models ``a``, ``alpha`` and ``theta`` are
zeros and ``d`` holds the straight distance between consecutive frame origins (what
link geometry and drawing use); the kinematics use ``joint_T`` only.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from coopsim.units import SI, Units

REVOLUTE = "revolute"
PRISMATIC = "prismatic"
STANDARD = "standard"
MODIFIED = "modified"
CHAIN = "chain"


#: The arrays the kinematics kernels read (read-only in a model).
KINEMATIC_ARRAYS = ("a", "alpha", "d", "theta", "X_base", "X_tool", "joint_T")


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
    tau_max : joint torque/force limits (N m or N), ``inf`` when not given; the drive's
        limit at the joint (motor torque times gear ratio, where the file gives those)
    qdd_max : joint acceleration limits (rad/s^2 or m/s^2), ``inf`` when not given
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
    convention : ``"standard"``, ``"modified"`` or ``"chain"`` (general chain, URDF)
    joint_T : ``(n, 4, 4)`` fixed joint placements of a ``chain`` model, else ``None``
    X_link : ``(n, 4, 4)`` each joint's child link frame (URDF) in kernel frame i, or
        ``None`` (DH models: the DH frames are the link frames)
    link_names : names of the base link and of the n moving links (URDF), or ``()``
    ik_solver : closed-form IK family chosen in the model file (``"opw"``, ``"ur"``,
        ``"numeric"``) or ``""`` (detected from the chain's geometry)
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
    joint_T: np.ndarray | None = None
    X_link: np.ndarray | None = None
    link_names: tuple = ()
    ik_solver: str = ""
    extras: dict = field(default_factory=dict)
    qdd_max: np.ndarray | None = None

    def __post_init__(self):
        if self.qdd_max is None:
            object.__setattr__(self, "qdd_max", np.full(len(self.joint_names), np.inf))
        # The kinematic arrays as read-only copies (the caller's arrays are not touched):
        # the model is frozen, and the kernels may keep what they derive from a model
        # (robots.kinematics' one-configuration fast path) for as long as it lives.
        for name in KINEMATIC_ARRAYS:
            v = getattr(self, name)
            if v is not None:
                v = np.array(v, dtype=float)
                v.setflags(write=False)
                object.__setattr__(self, name, v)

    @property
    def n(self) -> int:
        """Number of joints."""
        return len(self.joint_names)

    @property
    def is_revolute(self) -> np.ndarray:
        return np.array([t == REVOLUTE for t in self.joint_types])

    @property
    def modified(self) -> bool:
        """Joint i turns about z of frame i (modified DH), not of frame i-1 (standard DH
        and general chains)."""
        return self.convention == MODIFIED

    @property
    def is_chain(self) -> bool:
        """A general chain (``joint_T``), not a DH table."""
        return self.joint_T is not None

    def dh_args(self) -> dict:
        """Keyword arguments of the kinematics kernels (plain arrays, no model object);
        a general chain adds ``T=joint_T``, which the kernels then use instead of the
        DH table."""
        args = dict(a=self.a, alpha=self.alpha, d=self.d, theta=self.theta,
                    is_revolute=self.is_revolute, X_base=self.X_base,
                    modified=self.modified)
        if self.joint_T is not None:
            args["T"] = self.joint_T
        return args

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
