"""Independent evidence shared by the trajectory tests: central finite differences."""

import numpy as np
from scipy.spatial.transform import Rotation


def fd_twist(evaluate, t, h=1e-6):
    """Twist [v; omega] (N, 6) from central differences of sampled poses.

    ``evaluate(t) -> X (N, 4, 4)``; omega = log(R(t+h) R(t-h)^T) / 2h.
    """
    Xp, Xm = evaluate(t + h), evaluate(t - h)
    v = (Xp[:, :3, 3] - Xm[:, :3, 3]) / (2 * h)
    rel = Xp[:, :3, :3] @ np.swapaxes(Xm[:, :3, :3], -1, -2)
    w = Rotation.from_matrix(rel).as_rotvec() / (2 * h)
    return np.concatenate([v, w], axis=1)


def fd_derivative(evaluate, t, h=1e-6):
    """Central difference of a sampled array-valued function of time."""
    return (evaluate(t + h) - evaluate(t - h)) / (2 * h)


def away_from(t, instants, margin):
    """Mask of samples farther than ``margin`` from every instant."""
    instants = np.asarray(list(instants), dtype=float).ravel()
    if instants.size == 0:
        return np.ones_like(t, dtype=bool)
    return np.min(np.abs(t[:, None] - instants[None, :]), axis=1) > margin
