"""Planar two-link arm (paper 002) as a MultibodyPlant, and a model evaluator.

Geometry: both revolute joints turn about the world z axis; the arm moves in the
x-y plane; gravity is -g along world y.  q = 0 is the arm stretched along +x
(horizontal), so gravity enters with cos(q1) and cos(q1 + q2) as in the paper's
G(q).  Joint 2 sits at the tip of link 1 (distance l1 from joint 1).

Default inertial parameters (``ArmParams``) are chosen so that the classical
lumped parameters of the two-link arm

    p1 = m1 lc1^2 + I1 + m2 l1^2,  p2 = m2 lc2^2 + I2,  p3 = m2 l1 lc2,
    p4 = m1 lc1 + m2 l1,           p5 = m2 lc2

equal (2.90, 0.76, 0.87, 3.04, 0.87): the values of the textbook example that
paper 002 reproduces (its printed M, C, G are garbled, see
docs/manipulator.md).  Then

    M(q) = [[p1 + p2 + 2 p3 cos q2, p2 + p3 cos q2], [p2 + p3 cos q2, p2]]
    C(q, qd) = p3 sin q2 [[-qd2, -(qd1 + qd2)], [qd1, 0]]
    G(q) = g [p4 cos q1 + p5 cos(q1 + q2), p5 cos(q1 + q2)]

(``analytic_terms`` below; used only by the tests to cross-check the plant).

``ManipulatorPlant`` is a Diagram with named ports:

    input  ``torque``       (2) joint torques tau [N m]
    input  ``disturbance``  (2) disturbance torque d [N m]; the arm sees tau - d
    output ``state``        (4) [q1, q2, qd1, qd2] [rad, rad, rad/s, rad/s]

``ArmModel`` evaluates M(q), C(q, qd) (Christoffel form, so Mdot - 2C is skew),
C(q, qd) w and G(q) through a MultibodyPlant context.  ``ArmModel(params,
scale=0.4)`` is the controller's nominal model of paper 002: the same arm with
every mass and rotational inertia scaled by 0.4, i.e. M0 = M - 0.6 M,
C0 = C - 0.6 C, G0 = G - 0.6 G.
"""
from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform
from pydrake.geometry import Box, Sphere
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.multibody.tree import (FixedOffsetFrame, RevoluteJoint, RotationalInertia,
                                    SpatialInertia)
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import Adder, Gain

from neuroadapt.plants.multibody_terms import MultibodyTerms
from neuroadapt.params import check_nonnegative, check_positive, validated

N_JOINTS = 2
STATE_LABELS = ["q1 [rad]", "q2 [rad]", "qd1 [rad/s]", "qd2 [rad/s]"]


@dataclass
class ArmParams:
    """Inertial and geometric parameters of the planar two-link arm.

    Attributes
    ----------
    m1, m2 : link masses [kg].
    l1 : length of link 1 (joint 1 to joint 2) [m].
    l2 : length of link 2 [m] (geometry only; does not enter the dynamics).
    lc1, lc2 : distance from each link's joint to its centre of mass [m].
    I1, I2 : rotational inertia of each link about its centre of mass, z axis [kg m^2].
    g : gravitational acceleration [m/s^2] (paper: 9.8).
    """

    m1: float = 2.6
    m2: float = 1.74
    l1: float = 1.0
    l2: float = 1.0
    lc1: float = 0.5
    lc2: float = 0.5
    I1: float = 0.51
    I2: float = 0.325
    g: float = 9.8

    def check(self) -> None:
        for name in ("m1", "m2", "l1", "l2", "lc1", "lc2", "I1", "I2"):
            check_positive(name, getattr(self, name))
        check_nonnegative("g", self.g)

    def lumped(self) -> np.ndarray:
        """The lumped parameters p1..p5 [kg m^2, kg m^2, kg m^2, kg m, kg m]."""
        return np.array([
            self.m1 * self.lc1 ** 2 + self.I1 + self.m2 * self.l1 ** 2,
            self.m2 * self.lc2 ** 2 + self.I2,
            self.m2 * self.l1 * self.lc2,
            self.m1 * self.lc1 + self.m2 * self.l1,
            self.m2 * self.lc2,
        ])


LINK_RGBA = ((0.25, 0.45, 0.75, 1.0), (0.85, 0.45, 0.15, 1.0))
JOINT_RGBA = (0.2, 0.2, 0.2, 1.0)


def build_arm_plant(params: ArmParams, scale: float = 1.0,
                    builder: DiagramBuilder | None = None) -> MultibodyPlant:
    """A finalized continuous-time MultibodyPlant of the arm.

    Parameters
    ----------
    params : the arm.
    scale : factor on every mass and rotational inertia (1 = true arm; 0.4 = the
        paper's nominal model M0 = 0.4 M).  Lengths are unchanged.
    builder : if given, the plant is added to it with a SceneGraph
        (``AddMultibodyPlantSceneGraph``) and each link gets visual geometry (a
        box along the link, a sphere at each joint) for a replay.

    Returns
    -------
    MultibodyPlant with bodies ``link1``, ``link2``, joints ``joint1``, ``joint2``
    (about z) and actuators ``motor1``, ``motor2`` (actuation order = joint order).
    """
    check_positive("scale", scale)
    if builder is None:
        plant = MultibodyPlant(time_step=0.0)
    else:
        plant, _ = AddMultibodyPlantSceneGraph(builder, 0.0)
    links = []
    for i, (m, lc, inertia) in enumerate(((params.m1, params.lc1, params.I1),
                                          (params.m2, params.lc2, params.I2)), start=1):
        # A slender link along its body x axis: tiny Ixx, Iyy = Izz (valid inertia).
        rot = RotationalInertia(1e-3 * inertia * scale, inertia * scale, inertia * scale)
        spatial = SpatialInertia.MakeFromCentralInertia(m * scale, [lc, 0.0, 0.0], rot)
        links.append(plant.AddRigidBody(f"link{i}", spatial))
    axis = np.array([0.0, 0.0, 1.0])
    j1 = plant.AddJoint(RevoluteJoint("joint1", plant.world_frame(), links[0].body_frame(), axis))
    elbow = plant.AddFrame(FixedOffsetFrame("elbow", links[0].body_frame(),
                                            RigidTransform([params.l1, 0.0, 0.0])))
    j2 = plant.AddJoint(RevoluteJoint("joint2", elbow, links[1].body_frame(), axis))
    plant.AddJointActuator("motor1", j1)
    plant.AddJointActuator("motor2", j2)
    plant.mutable_gravity_field().set_gravity_vector([0.0, -params.g, 0.0])
    if builder is not None:
        for link, length, rgba in zip(links, (params.l1, params.l2), LINK_RGBA):
            plant.RegisterVisualGeometry(link, RigidTransform([0.5 * length, 0.0, 0.0]),
                                         Box(length, 0.06, 0.06), f"{link.name()}_beam",
                                         np.array(rgba))
            plant.RegisterVisualGeometry(link, RigidTransform(), Sphere(0.06),
                                         f"{link.name()}_joint", np.array(JOINT_RGBA))
    plant.Finalize()
    return plant


class ManipulatorPlant(Diagram):
    """The two-link arm as a MultibodyPlant with named ports.

    Input ports: ``torque`` (2) [N m], ``disturbance`` (2) [N m].
    Output ports: ``state`` (4) [rad, rad, rad/s, rad/s] = [q1, q2, qd1, qd2]; with
    ``geometry``, also ``query`` (abstract) [SceneGraph query object, for a
    visualiser].

    The MultibodyPlant (subsystem ``arm``) is driven by ``torque - disturbance``
    (paper 002: M qdd + C qd + G = tau - d).  ``plant()`` gives the
    MultibodyPlant, e.g. to set the initial state with ``set_state``.
    ``geometry=True`` adds a SceneGraph and the links' visual geometry (for the
    Meshcat replay); it is evaluated only when a visualiser publishes.
    """

    def __init__(self, params: ArmParams | None = None, geometry: bool = False):
        super().__init__()
        self.params = params = validated(params or ArmParams())
        builder = DiagramBuilder()
        if geometry:
            plant = build_arm_plant(params, builder=builder)
            plant.set_name("arm")
        else:
            plant = builder.AddNamedSystem("arm", build_arm_plant(params))
        neg = builder.AddNamedSystem("minus_disturbance", Gain(-1.0, N_JOINTS))
        net = builder.AddNamedSystem("net_torque", Adder(2, N_JOINTS))
        builder.Connect(neg.get_output_port(), net.get_input_port(1))
        builder.Connect(net.get_output_port(), plant.get_actuation_input_port())
        builder.ExportInput(net.get_input_port(0), "torque")
        builder.ExportInput(neg.get_input_port(), "disturbance")
        builder.ExportOutput(plant.get_state_output_port(), "state")
        if geometry:
            builder.ExportOutput(
                builder.GetSubsystemByName("scene_graph").get_query_output_port(), "query")
        builder.BuildInto(self)
        self._plant = plant

    def plant(self) -> MultibodyPlant:
        return self._plant

    def set_state(self, root_context, x0) -> None:
        """Write x0 = [q1, q2, qd1, qd2] into the arm's context inside ``root_context``
        (a context of this Diagram or of any Diagram containing it)."""
        ctx = self._plant.GetMyMutableContextFromRoot(root_context)
        self._plant.SetPositionsAndVelocities(ctx, np.asarray(x0, dtype=float))


class ArmModel(MultibodyTerms):
    """M(q), C(q, qd), G(q) of the arm, through the generic ``MultibodyTerms``.

    Parameters
    ----------
    params : the arm.
    scale : inertial scale (1 = true arm, 0.4 = paper 002's nominal model).

    Conventions (``MultibodyTerms``): M qdd + C(q, qd) qd + G(q) = tau; C in the
    Christoffel form (Mdot - 2 C skew).  ``terms`` adds the fast path the
    controllers call every sample.
    """

    def __init__(self, params: ArmParams | None = None, scale: float = 1.0):
        self.params = params = validated(params or ArmParams())
        self.scale = float(scale)
        super().__init__(build_arm_plant(params, scale))
        self._e1, self._e2, self._e12 = np.eye(N_JOINTS)[0], np.eye(N_JOINTS)[1], np.ones(N_JOINTS)

    def nominal_torque(self, q, qd, qr_dot, qr_ddot) -> np.ndarray:
        """tau_m = M(q) qr_ddot + C(q, qd) qr_dot + G(q) [N m] (paper eq. 7)."""
        return (self.mass_matrix(q) @ np.asarray(qr_ddot, float)
                + self.coriolis_times(q, qd, qr_dot) + self.gravity(q))

    def terms(self, q, qd):
        """(M(q), C(q, qd) (2, 2), G(q)) with one position update and three bias calls.

        c(q, v) = sum_ij Gamma_ij v_i v_j; Gamma_11 = c(e1), Gamma_22 = c(e2),
        Gamma_12 = (c(e1 + e2) - c(e1) - c(e2)) / 2; C(q, qd) e_j = sum_i Gamma_ij qd_i.
        (The generic evaluator's ``coriolis_matrix`` gives the same C with four bias
        calls; a test checks that the two agree.)
        """
        plant, ctx = self.plant, self._ctx
        plant.SetPositions(ctx, np.asarray(q, float))
        m = plant.CalcMassMatrix(ctx)                  # M and G do not depend on v
        g = -plant.CalcGravityGeneralizedForces(ctx)
        plant.SetVelocities(ctx, self._e1)
        g11 = plant.CalcBiasTerm(ctx)
        plant.SetVelocities(ctx, self._e2)
        g22 = plant.CalcBiasTerm(ctx)
        plant.SetVelocities(ctx, self._e12)
        g12 = 0.5 * (plant.CalcBiasTerm(ctx) - g11 - g22)
        v0, v1 = float(qd[0]), float(qd[1])
        c = np.empty((N_JOINTS, N_JOINTS))
        c[:, 0] = g11 * v0 + g12 * v1
        c[:, 1] = g12 * v0 + g22 * v1
        return m, c, g


def analytic_terms(params: ArmParams, q, qd):
    """Textbook two-link M, C (Christoffel form), G from the lumped parameters.

    For tests only (the controllers use ``ArmModel``, i.e. MultibodyPlant).
    """
    p1, p2, p3, p4, p5 = params.lumped()
    c2, s2 = np.cos(q[1]), np.sin(q[1])
    m = np.array([[p1 + p2 + 2 * p3 * c2, p2 + p3 * c2], [p2 + p3 * c2, p2]])
    c = p3 * s2 * np.array([[-qd[1], -(qd[0] + qd[1])], [qd[0], 0.0]])
    g = params.g * np.array([p4 * np.cos(q[0]) + p5 * np.cos(q[0] + q[1]),
                             p5 * np.cos(q[0] + q[1])])
    return m, c, g
