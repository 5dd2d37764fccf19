"""URDF arms (issue 14): FK / Jacobian of a general chain against the DH kernels, the
closed-form 6R IK, and the numerical IK against roboticstoolbox's C++ ``ETS.ik_LM``.

The arm is the shipped ``ur5e.urdf`` (a general chain, ``convention="chain"``) and the
same UR5e as a DH table built here from Universal Robots' published values; both give
the same poses (checked, largest difference reported). Closed-form IK: the UR-type
solver on the UR5e and the OPW solver on the shipped ``kr6_r700.urdf``, all 8 branches,
the branch nearest the seed, FK check of every answer. Numerical IK: coopsim's
damped least squares and ``ETS.ik_LM`` (rtb's compiled Levenberg-Marquardt) on the same
poses from the same seeds, both to |e| < 1e-10.

Run alone: ``python benchmarks/bench_urdf.py [--quick]``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _harness import (Row, Section, max_abs_diff, median_time, numpy_kernels,  # noqa: E402
                      optional_import, skipped)

from coopsim import _native  # noqa: E402
from coopsim.robots import forward_kinematics, geometric_jacobian, load_model  # noqa: E402
from coopsim.robots.ik_6r import ik_6r  # noqa: E402
from coopsim.robots.ik_numeric import ik_dls  # noqa: E402
from coopsim.robots.model import RobotModel  # noqa: E402
from coopsim.spatial import pose_errors  # noqa: E402

GROUP = "urdf"
FK, JAC = "FK tool pose (UR5e)", "Jacobian 6 x 6 (UR5e)"
IKC, IKN = "closed-form IK, 6R", "numerical IK, full pose (UR5e)"
DH_ROW, CHAIN_ROW = "coopsim DH table", "coopsim URDF chain"
TOL = 1e-10

UR5E = dict(a=[0, -0.425, -0.3922, 0, 0, 0], d=[0.1625, 0, 0, 0.1333, 0.0997, 0.0996],
            alpha=[np.pi / 2, 0, 0, np.pi / 2, -np.pi / 2, 0])


def ur5e_dh() -> RobotModel:
    z = np.zeros(6)
    return RobotModel(
        name="UR5e DH", joint_names=tuple(f"q{i}" for i in range(1, 7)),
        joint_types=("revolute",) * 6, a=np.array(UR5E["a"], float),
        alpha=np.array(UR5E["alpha"], float), d=np.array(UR5E["d"], float), theta=z.copy(),
        q_min=np.full(6, -2 * np.pi), q_max=np.full(6, 2 * np.pi), qd_max=np.full(6, np.inf),
        tau_max=np.full(6, np.inf), link_mass=z.copy(), link_com=np.zeros((6, 3)),
        link_inertia=np.zeros((6, 3, 3)), link_radius=z.copy(), gear_ratio=np.ones(6),
        encoder_counts=np.ones(6), motor_inertia=z.copy(), viscous_friction=z.copy(),
        coulomb_friction=z.copy())


def rtb_ets(rtb):
    links = [rtb.RevoluteDH(d=UR5E["d"][i], a=UR5E["a"][i], alpha=UR5E["alpha"][i])
             for i in range(6)]
    return rtb.DHRobot(links, name="UR5e").ets()


def rtb_ik_lm(ets, X, seeds):
    q = np.empty(seeds.shape)
    ok = np.empty(len(seeds), dtype=bool)
    for k in range(len(seeds)):
        sol = ets.ik_LM(X[k], q0=seeds[k], ilimit=100, slimit=1, tol=TOL ** 2 / 2,
                        joint_limits=False)
        if hasattr(sol, "success"):           # rtb >= 1.1: an IKSolution
            q[k], ok[k] = sol.q, bool(sol.success)
        else:
            q[k], ok[k] = sol[0], bool(sol[1])
    return q, ok


def run(n: int = 100_000, n_ik: int = 5_000, n_rtb: int = 1_000, repeats: int = 5,
        use_rtb: bool = True, use_pin: bool = True, seed: int = 0) -> Section:
    sec = Section("URDF arms: general chains and 6R closed-form IK (per configuration)")
    rows = sec.rows
    chain, dh = load_model("ur5e"), ur5e_dh()
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, (n, 6))
    X_dh = forward_kinematics(dh, q)
    X_ch = forward_kinematics(chain, q)
    J_dh, J_ch = geometric_jacobian(dh, q), geometric_jacobian(chain, q)
    t = median_time(lambda: forward_kinematics(dh, q), repeats)
    rows.append(Row(GROUP, FK, DH_ROW, n, t / n, note=f"{_native.kind()} kernels"))
    t = median_time(lambda: forward_kinematics(chain, q), repeats)
    rows.append(Row(GROUP, FK, CHAIN_ROW, n, t / n, DH_ROW, max_abs_diff(X_ch, X_dh),
                    "(pose entries, m)"))
    t = median_time(lambda: geometric_jacobian(dh, q), repeats)
    rows.append(Row(GROUP, JAC, DH_ROW, n, t / n))
    t = median_time(lambda: geometric_jacobian(chain, q), repeats)
    rows.append(Row(GROUP, JAC, CHAIN_ROW, n, t / n, DH_ROW, max_abs_diff(J_ch, J_dh),
                    "(m/rad, 1)"))
    if _native.available():
        with numpy_kernels():
            t = median_time(lambda: forward_kinematics(chain, q), repeats)
            rows.append(Row(GROUP, FK, CHAIN_ROW + ", numpy kernels", n, t / n, CHAIN_ROW,
                            max_abs_diff(forward_kinematics(chain, q), X_ch),
                            "(pose entries, m)", note="COOPSIM_NATIVE=0"))

    # closed-form IK: poses from FK of known configurations, seed = the configuration
    for name in ("ur5e", "kr6_r700"):
        m = load_model(name)
        qm = rng.uniform(np.maximum(m.q_min, -np.pi), np.minimum(m.q_max, np.pi), (n, 6))
        X = forward_kinematics(m, qm)
        res = ik_6r(m, X, seed=qm)
        t = median_time(lambda: ik_6r(m, X, seed=qm), repeats)
        pe, re = pose_errors(forward_kinematics(m, res.q), X)
        rows.append(Row(GROUP, IKC, f"coopsim {name}", n, t / n, None, float(max(pe.max(),
                        re.max())), "(m, rad)", note=f"ok {np.mean(res.ok):.2%}; 8 branches, "
                        f"choice nearest the seed, FK check; {_native.kind()} kernels"))

    # numerical IK: the same poses and seeds for coopsim and rtb
    m_ = min(n, n_ik)
    seeds = q[:m_] + rng.normal(0.0, 0.1, (m_, 6))
    res = ik_dls(chain, X_ch[:m_], seeds, mask="full", tol=TOL)
    t = median_time(lambda: ik_dls(chain, X_ch[:m_], seeds, mask="full", tol=TOL),
                    max(1, min(repeats, 3)))
    conv = np.asarray(res.converged, bool)
    pe, re = pose_errors(forward_kinematics(chain, res.q[conv]), X_ch[:m_][conv])
    rows.append(Row(GROUP, IKN, "coopsim ik_dls", m_, t / m_, None,
                    float(max(pe.max(initial=0), re.max(initial=0))), "(m, rad)",
                    note=f"not converged {np.sum(~conv)} of {m_}; seed = q + N(0, 0.1 rad)"))
    rtb = optional_import("roboticstoolbox") if use_rtb else None
    if rtb is None:
        rows.append(skipped(GROUP, IKN, "rtb ETS.ik_LM (C++)",
                            "roboticstoolbox-python not importable"))
    else:
        ets = rtb_ets(rtb)
        k = min(m_, n_rtb)
        qr, ok = rtb_ik_lm(ets, X_dh[:k], seeds[:k])
        t = median_time(lambda: rtb_ik_lm(ets, X_dh[:k], seeds[:k]), 1, warmup=0)
        pe, re = pose_errors(forward_kinematics(dh, qr[ok]), X_dh[:k][ok])
        rows.append(Row(GROUP, IKN, "rtb ETS.ik_LM (C++)", k, t / k, "coopsim ik_dls",
                        float(max(pe.max(initial=0), re.max(initial=0))), "(m, rad)",
                        note=f"failed {np.sum(~ok)} of {k}; same poses and seeds; per-pose "
                             "calls (its API takes one pose)"))

    sec.target_ratio("URDF chain FK within 1.5x of the DH kernel", FK, DH_ROW, CHAIN_ROW,
                     1 / 1.5)
    sec.target_ratio("URDF chain Jacobian within 1.5x of the DH kernel", JAC, DH_ROW,
                     CHAIN_ROW, 1 / 1.5)
    sec.target_at_most("closed-form IK <= 300 ns per pose (UR5e)", IKC, "coopsim ur5e",
                       300e-9)
    sec.target_at_most("closed-form IK <= 300 ns per pose (KR 6)", IKC, "coopsim kr6_r700",
                       300e-9)
    sec.target_ratio("numerical IK >= 2x faster than rtb ETS.ik_LM", IKN,
                     "rtb ETS.ik_LM (C++)", "coopsim ik_dls", 2)
    sec.notes.append(f"batch calls at N = {n:,}; numerical IK at {m_:,}; ik_LM at "
                     f"{min(m_, n_rtb):,} (one timed run); median of {repeats} repeats.")
    return sec


def main(quick: bool = False) -> Section:
    from _harness import print_section
    sec = run(**(dict(n=2_000, n_ik=300, n_rtb=50, repeats=3) if quick else {}))
    print_section(sec)
    return sec


if __name__ == "__main__":
    main(quick="--quick" in sys.argv)
