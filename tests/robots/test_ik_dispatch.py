"""The dispatcher picks the closed form for Rhino-like arms and for OPW / UR-type 6R arms
(the PUMA is an OPW arm), the numerical solver otherwise."""

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.robots import forward_kinematics, load_model
from coopsim.robots.ik import default_mask, inverse_kinematics, wrap_into_limits


def test_rhino_and_puma_use_closed_forms_others_numeric():
    rhino, puma = load_model("rhino_xr3"), load_model("puma560")
    qr = np.radians([[20, -40, 60, 10, 30]])
    r = inverse_kinematics(rhino, forward_kinematics(rhino, qr), seed=qr)
    assert r.method == "closed_form" and r.ok[0]
    np.testing.assert_allclose(r.q, qr, atol=1e-9)
    qp = np.array([[0.2, 0.5, -0.7, 0.3, 0.8, 0.1]])
    p = inverse_kinematics(puma, forward_kinematics(puma, qp), seed=qp + 0.05)
    assert p.method == "closed_form" and p.ok[0]
    np.testing.assert_allclose(p.q, qp, atol=1e-9)
    p = inverse_kinematics(puma, forward_kinematics(puma, qp), seed=qp + 0.05,
                           method="numeric")
    assert p.method == "numeric" and p.mask == "full" and p.ok[0]
    # a 6R arm of neither family (a twisted elbow): numerical
    from robots_helpers import make_arm
    odd = make_arm([0, 0.4, 0.3, 0, 0, 0], [np.pi / 2, 0.3, -np.pi / 2, np.pi / 2, -np.pi / 2, 0],
                   [0.3, 0, 0.1, 0.3, 0, 0.1])
    qo = np.array([[0.1, 0.4, -0.3, 0.2, 0.6, 0.1]])
    o = inverse_kinematics(odd, forward_kinematics(odd, qo), seed=qo + 0.02)
    assert o.method == "numeric" and o.ok[0]
    n = inverse_kinematics(rhino, forward_kinematics(rhino, qr), seed=qr + 0.05,
                           method="numeric")
    assert n.method == "numeric" and n.mask == "position+axis" and n.ok[0]
    # the default for 5 joints also meets the roll about the tool axis where it can
    np.testing.assert_allclose(n.q, qr, atol=1e-8)
    assert n.rot_error[0] < 1e-9
    # position + axis alone: the roll does not move the tool axis, so it stays where the
    # seed put it
    a = inverse_kinematics(rhino, forward_kinematics(rhino, qr), seed=qr + 0.05,
                           method="numeric", mask="position+axis")
    np.testing.assert_allclose(a.q[:, :4], qr[:, :4], atol=1e-8)
    assert a.q[0, 4] == pytest.approx(qr[0, 4] + 0.05)


def test_default_masks():
    assert default_mask(6) == default_mask(7) == "full"
    assert default_mask(5) == "position+axis"
    assert default_mask(3) == "position"


def test_errors():
    with pytest.raises(InputError, match="^method: unknown IK method 'fast'"):
        inverse_kinematics(load_model("puma560"), np.eye(4), method="fast")
    from robots_helpers import make_arm
    odd = make_arm([0, 0.4, 0.3, 0, 0, 0], [np.pi / 2, 0.3, -np.pi / 2, np.pi / 2, -np.pi / 2, 0],
                   [0.3, 0, 0.1, 0.3, 0, 0.1], name="odd")
    with pytest.raises(InputError, match="no closed-form IK for 'odd'"):
        inverse_kinematics(odd, np.eye(4), method="closed_form")


def test_wrap_into_limits():
    lo, hi = np.radians([-270, -90, 0]), np.radians([270, 90, 1])
    rev = np.array([True, True, False])
    q = np.radians([[200, 100, 0.5]])
    # 200 deg fits as it is; 100 deg fits no shift (left for the caller to report); the
    # prismatic value is never shifted
    np.testing.assert_allclose(wrap_into_limits(q, lo, hi, rev), q)
    ref = np.radians([[-170, 0, 0]])
    np.testing.assert_allclose(wrap_into_limits(q, lo, hi, rev, ref=ref),
                               np.radians([[-160, 100, 0.5]]))
    np.testing.assert_allclose(wrap_into_limits(np.radians([[-300, 0, 0]]), lo, hi, rev),
                               np.radians([[60, 0, 0]]))
