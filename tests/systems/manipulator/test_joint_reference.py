"""joint_reference: the paper's command and the reference prefilter."""
import numpy as np
import pytest

from neuroadapt.systems.manipulator.joint_reference import (CommandGenerator, JointReferenceParams, ReferencePrefilter,
                                                command, reference)
from tests.systems.manipulator.helpers import port_value


def test_command_matches_paper_and_derivatives():
    p = JointReferenceParams()
    for t in (0.0, 0.7, 3.3):
        c = command(p, t)
        w = 0.5 * np.pi
        np.testing.assert_allclose(c[:2], [1 + 0.2 * np.sin(w * t), 1 - 0.2 * np.cos(w * t)],
                                   atol=1e-12)
        h = 1e-5
        np.testing.assert_allclose(c[2:4], (command(p, t + h)[:2] - command(p, t - h)[:2]) / (2 * h),
                                   atol=1e-8)
        np.testing.assert_allclose(c[4:], (command(p, t + h)[2:4] - command(p, t - h)[2:4]) / (2 * h),
                                   atol=1e-8)
        np.testing.assert_allclose(port_value(CommandGenerator(p), "command", {}, t), c, atol=1e-12)


def test_prefilter_starts_at_initial_state_and_joins_command():
    p = JointReferenceParams(prefilter_rate_per_s=2.0)
    q0, qd0 = (0.6, 0.3), (0.0, 0.0)
    r0 = reference(p, 0.0, q0, qd0)
    np.testing.assert_allclose(r0[:4], [0.6, 0.3, 0.0, 0.0], atol=1e-12)
    h = 1e-5
    for t in (0.0 + 2 * h, 0.4, 1.5):
        r = reference(p, t, q0, qd0)
        rp, rm = reference(p, t + h, q0, qd0), reference(p, t - h, q0, qd0)
        np.testing.assert_allclose(r[2:4], (rp[:2] - rm[:2]) / (2 * h), atol=1e-7)
        np.testing.assert_allclose(r[4:], (rp[2:4] - rm[2:4]) / (2 * h), atol=1e-6)
    np.testing.assert_allclose(reference(p, 15.0, q0, qd0), command(p, 15.0), atol=1e-9)
    # the Drake block (LinearSystem) gives the same numbers once its state is set
    pre = ReferencePrefilter(p, q0, qd0)
    ctx = pre.CreateDefaultContext()
    pre.set_initial_state(ctx)
    pre.GetInputPort("command").FixValue(ctx, command(p, 0.0))
    np.testing.assert_allclose(pre.GetOutputPort("reference").Eval(ctx), r0, atol=1e-12)
    with pytest.raises(ValueError, match="^prefilter_rate_per_s:"):
        ReferencePrefilter(JointReferenceParams(), q0, qd0)
