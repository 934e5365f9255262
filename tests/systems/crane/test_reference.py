"""reference: step and minimum-jerk references of the actuated coordinates."""
import numpy as np
import pytest

from neuroadapt.systems.crane.reference import (CraneReference, MinJerk, ReferenceParams, durations,
                                                reference)


def test_step_and_min_jerk_references():
    step = ReferenceParams(target_m=[1.0, 0.5, 1.5])
    assert np.allclose(reference(step, 0.0), [1.0, 0.5, 1.5, 0, 0, 0, 0, 0, 0])
    mj = ReferenceParams(target_m=[1.0, 0.5, 3.0], profile=MinJerk(max_accel_m_s2=[0.2, 0.2, 0.3]))
    start = [0.0, 0.0, 1.0]
    T = durations(mj.target_m, mj.profile, start)
    ts = np.linspace(0, T.max() + 1, 4001)
    r = np.array([reference(mj, t, start) for t in ts])
    assert np.allclose(r[0], [0, 0, 1, 0, 0, 0, 0, 0, 0])
    # the start is the constructor's: another start gives another path
    assert np.allclose(reference(mj, 0.0, [0.5, 0.0, 2.0])[:3], [0.5, 0.0, 2.0])
    assert np.allclose(r[-1], [1.0, 0.5, 3.0, 0, 0, 0, 0, 0, 0])
    assert np.all(np.abs(r[:, 6:]).max(axis=0) <= np.array([0.2, 0.2, 0.3]) + 1e-9)
    assert np.abs(r[:, 6:]).max(axis=0) == pytest.approx([0.2, 0.2, 0.3], rel=1e-3)
    dt = ts[1] - ts[0]
    assert np.allclose(np.gradient(r[:, 0], dt), r[:, 3], atol=1e-3)    # velocity = d/dt pos
    assert np.allclose(np.gradient(r[:, 3], dt), r[:, 6], atol=1e-3)
    blk = CraneReference(mj, start)
    c = blk.CreateDefaultContext()
    c.SetTime(2.0)
    assert np.allclose(blk.GetOutputPort("reference").Eval(c), reference(mj, 2.0, start))
    with pytest.raises(ValueError, match="max_accel_m_s2"):
        CraneReference(ReferenceParams(profile=MinJerk(max_accel_m_s2=[0.2, 0.0, 0.3])))
    with pytest.raises(ValueError, match="target_m: the rope length"):
        CraneReference(ReferenceParams(target_m=[1.0, 0.5, -1.0]))

