"""URDF arms (issue 14): FK / Jacobian of a general chain against the DH kernels, the
closed-form 6R IK, and the numerical IK against roboticstoolbox's C++ ``ETS.ik_LM``.

The arm is the shipped ``ur5e.urdf`` (a general chain, ``convention="chain"``) and the
same UR5e as a DH table built here from Universal Robots' published values; both give
the same poses (checked, largest difference reported). Closed-form IK: the UR-type
solver on the UR5e and the OPW solver on the shipped ``kr6_r700.urdf``, all 8 branches,
the branch nearest the seed, FK check of every answer. Numerical IK: coopsim's
damped least squares and ``ETS.ik_LM`` (rtb's compiled Levenberg-Marquardt) on the same
poses from the same seeds, both to |e| < 1e-10, on the UR5e and the PUMA 560: coopsim's
compiled kernel (``_native/ik_dls.c``) in one batched call, beside its numpy twin
(``COOPSIM_NATIVE=0``) and one ``ik_dls`` call per pose (the Python cost of a call).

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
IKN_PUMA = "numerical IK, full pose (PUMA 560)"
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


def rtb_dh_ets(rtb, model):
    """rtb's ETS of a coopsim DH model (standard DH, revolute joints), base and tool
    included."""
    from spatialmath import SE3
    links = [rtb.RevoluteDH(d=model.d[i], a=model.a[i], alpha=model.alpha[i],
                            offset=model.theta[i]) for i in range(model.n)]
    return rtb.DHRobot(links, name=model.name, base=SE3(model.X_base, check=False),
                       tool=SE3(model.X_tool, check=False)).ets()


def _numeric_ik_rows(rows, case, model, X, seeds, dh_model, rtb, repeats, n_rtb):
    """coopsim ik_dls (compiled, batched; numpy twin; one pose per call) and rtb's
    ik_LM on the same poses X from the same seeds, to |e| < TOL."""
    m_ = len(X)
    k = min(m_, n_rtb)

    def check(qq, ok, Xr):
        pe, re = pose_errors(forward_kinematics(model, qq[ok]), Xr[ok])
        return float(max(pe.max(initial=0), re.max(initial=0)))

    res = ik_dls(model, X, seeds, mask="full", tol=TOL)
    t = median_time(lambda: ik_dls(model, X, seeds, mask="full", tol=TOL), repeats)
    conv = np.asarray(res.converged, bool)
    rows.append(Row(GROUP, case, "coopsim ik_dls", m_, t / m_, None, check(res.q, conv, X),
                    "(m, rad)", note=f"{_native.kind()} kernels, one batched call; not "
                    f"converged {np.sum(~conv)} of {m_}; mean {res.iterations.mean():.2f} "
                    "iterations; seed = q + N(0, 0.1 rad)"))
    if _native.available():
        with numpy_kernels():
            r0 = ik_dls(model, X[:k], seeds[:k], mask="full", tol=TOL)
            t = median_time(lambda: ik_dls(model, X[:k], seeds[:k], mask="full", tol=TOL),
                            1, warmup=0)
        same = np.mean(r0.converged == res.converged[:k])
        rows.append(Row(GROUP, case, "coopsim ik_dls, numpy twin", k, t / k,
                        "coopsim ik_dls", check(r0.q, r0.converged, X[:k]), "(m, rad)",
                        note=f"COOPSIM_NATIVE=0; same convergence flag as compiled for "
                             f"{same:.1%}"))

    def one_by_one():
        for j in range(k):
            ik_dls(model, X[j], seeds[j], mask="full", tol=TOL)
    t = median_time(one_by_one, 1, warmup=0)
    rows.append(Row(GROUP, case, "coopsim ik_dls, one pose per call", k, t / k,
                    "coopsim ik_dls", note="Python call and result per pose"))
    if rtb is None:
        rows.append(skipped(GROUP, case, "rtb ETS.ik_LM (C++)",
                            "roboticstoolbox-python not importable"))
        return
    ets = rtb_dh_ets(rtb, dh_model)
    X_r = forward_kinematics(dh_model, res.q[:1])      # rtb's model is coopsim's: check
    qr, ok = rtb_ik_lm(ets, X[:k], seeds[:k])
    t = median_time(lambda: rtb_ik_lm(ets, X[:k], seeds[:k]), 3, warmup=0)
    same_fk = max_abs_diff(np.asarray(ets.fkine(res.q[0]).A), X_r[0])
    rows.append(Row(GROUP, case, "rtb ETS.ik_LM (C++)", k, t / k, "coopsim ik_dls",
                    check(qr, ok, X[:k]), "(m, rad)",
                    note=f"failed {np.sum(~ok)} of {k}; same poses and seeds; per-pose "
                         f"calls (its API takes one pose); its FK = coopsim's to "
                         f"{same_fk:.1e}"))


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

    # numerical IK: the same poses and seeds for coopsim and rtb, UR5e (URDF chain; rtb
    # from the DH table, same poses to 1e-15) and PUMA 560 (DH table, both)
    rtb = optional_import("roboticstoolbox") if use_rtb else None
    m_ = min(n, n_ik)
    puma = load_model("puma560")
    qp = rng.uniform(puma.q_min, puma.q_max, (m_, 6))
    cases = ((IKN, chain, q[:m_], X_ch[:m_], dh),
             (IKN_PUMA, puma, qp, forward_kinematics(puma, qp), puma))
    for case, model, qs, X, dh_model in cases:
        seeds = qs + rng.normal(0.0, 0.1, qs.shape)
        _numeric_ik_rows(rows, case, model, X, seeds, dh_model, rtb, repeats, n_rtb)
    sec.target_ratio("numerical IK >= 2x faster than rtb ETS.ik_LM (PUMA 560)", IKN_PUMA,
                     "rtb ETS.ik_LM (C++)", "coopsim ik_dls", 2)

    sec.target_ratio("URDF chain FK within 1.5x of the DH kernel", FK, DH_ROW, CHAIN_ROW,
                     1 / 1.5, as_cost=True)
    sec.target_ratio("URDF chain Jacobian within 1.5x of the DH kernel", JAC, DH_ROW,
                     CHAIN_ROW, 1 / 1.5, as_cost=True)
    sec.target_at_most("closed-form IK <= 300 ns per pose (UR5e)", IKC, "coopsim ur5e",
                       300e-9)
    sec.target_at_most("closed-form IK <= 300 ns per pose (KR 6)", IKC, "coopsim kr6_r700",
                       300e-9)
    sec.target_ratio("numerical IK >= 2x faster than rtb ETS.ik_LM (UR5e)", IKN,
                     "rtb ETS.ik_LM (C++)", "coopsim ik_dls", 2)
    sec.notes.append(f"batch calls at N = {n:,}; numerical IK at {m_:,} (numpy twin and "
                     f"one call per pose at {min(m_, n_rtb):,}); ik_LM at {min(m_, n_rtb):,} "
                     f"(median of 3 runs); median of {repeats} repeats.")
    return sec


def main(quick: bool = False) -> Section:
    from _harness import print_section
    sec = run(**(dict(n=2_000, n_ik=300, n_rtb=50, repeats=3) if quick else {}))
    print_section(sec)
    return sec


if __name__ == "__main__":
    from _harness import exit_on_help
    exit_on_help(__doc__)
    main(quick="--quick" in sys.argv)
