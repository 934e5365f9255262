"""Shared inputs and evaluators of the manipulator block tests."""
import numpy as np

X = np.array([0.6, 0.3, 0.1, -0.2])
REF = np.array([1.0, 0.8, 0.3, 0.0, -0.1, 0.5])


def port_value(system, port, inputs, t=0.0):
    ctx = system.CreateDefaultContext()
    ctx.SetTime(t)
    for name, value in inputs.items():
        system.GetInputPort(name).FixValue(ctx, value)
    return system.GetOutputPort(port).Eval(ctx)


def update(ctrl, inputs, period=None):
    ctx = ctrl.CreateDefaultContext()
    for name, value in inputs.items():
        ctrl.GetInputPort(name).FixValue(ctx, value)
    new = ctrl.EvalUniquePeriodicDiscreteUpdate(ctx)
    return ctx, [new.get_vector(i).CopyToVector() for i in range(new.num_groups())]
