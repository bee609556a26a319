"""The digital twin: a MuJoCo implementation of :class:`~replan.sim.robot.Robot`.

The floating gripper is not a separate body: while an object is held, the gripper's mass and
inertia are lumped into the object's body and the impedance wrench acts on it at its reference
point (the TCP), produced by MuJoCo actuators (see :class:`TwinRobot`). Releasing removes the
gripper's mass and the wrench; the object then falls and rests under physics. A visual-only mocap
gripper follows the held object.

The twin is also the sensor: MuJoCo sensors read, at every physics step, the contacts between each
manipulated object and each static object, the TCP and body poses and the time; every
``sample_every`` steps is a sample of the trace (forces averaged over the steps since the last),
with the commanded pose, and the pouring model of a jug advances at that rate.

A run ends early, with a clear reason (:class:`TwinHaltedError`), when its step budget
(``max_duration_s``) or wall-clock budget (``max_wall_s``) is spent or the state stops being finite.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import mujoco
import numpy as np
from mujoco import rollout

from replan.catalog.schema import ObjectSpec
from replan.geometry import Array

from .controller import G_M_PER_S2, ROT_STIFFNESS_NM_PER_RAD, CartesianState, ImpedanceGains
from .errors import SimError
from .motion import Motion, hold
from .pouring import Jug, JugGeometry, PouringParams, landing_point
from .scene import Scene, SceneObject, sensor_name
from .trace import ExecutionTrace, HeldObject, PlanStep


@dataclass(frozen=True)
class SimParams:
    """Parameters of the twin and of the executor (documented in docs/twin.md)."""

    timestep_s: float = 0.002
    sample_every: int = 5
    """Record a sample every this many physics steps (5 x 2 ms = 100 Hz)."""
    tick_s: float = 0.02
    """Period of the behavior-tree ticks."""
    lift_height_m: float = 0.25
    """TP0: after a grasp, the TCP goes this high above o_bkg's centre, upright."""
    lift_s: float = 2.0
    dwell_s: float = 0.0
    """Time spent at every TP before moving on (the plan's durations are travel times)."""
    hold_s: float = 0.5
    """Time spent at the last TP of an ExecTrajectory."""
    release_s: float = 0.5
    """Time given to the released object to settle."""
    gripper_mass_kg: float = 1.0
    gripper_inertia_kg_m2: float = 0.005
    rot_stiffness_nm_per_rad: float = ROT_STIFFNESS_NM_PER_RAD
    grasp_stiffness_n_per_m: float = 1500.0
    pouring: PouringParams = field(default_factory=PouringParams)
    max_duration_s: float = 600.0
    """Step budget: a run ends (with that reason) after this much simulated time."""
    max_wall_s: float = 300.0
    """Wall-clock budget of one run [s]: the twin ends it after this long, whatever the plan."""


_STATE = mujoco.mjtState
_CONTROLS = int(_STATE.mjSTATE_XFRC_APPLIED | _STATE.mjSTATE_MOCAP_POS | _STATE.mjSTATE_MOCAP_QUAT)
"""What the twin sets before each physics step (``mj_setState``'s layout: every body's applied
wrench, then every mocap body's position, then its quaternion)."""


class TwinHaltedError(SimError):
    """The twin ended a run early: its step or wall-clock budget is spent, or the physics diverged.

    Raised by :meth:`TwinRobot.step`; the executor ends the run with this message as its reason."""


@dataclass
class _Run:
    """Consecutive physics steps with the same object measured, held or not, and the same motion
    (their sensor readings are rows of :attr:`TwinRobot._readings`)."""

    n: int
    measured: str | None
    held: bool
    motion: Motion | None


class TwinRobot:
    """The twin of a Cartesian-impedance-controlled robot with a floating gripper.

    The impedance law of :mod:`replan.sim.controller` runs inside MuJoCo: six ``general``
    actuators per manipulated object, with a site transmission from its TCP to a mocap target
    (the desired pose), produce ``K (p_d - p) - D v`` and ``K_r log(R_d R^T) - D_r w`` at the TCP,
    their gains set per stiffness when a motion is commanded; gravity compensation is a constant
    upward force at the centre of mass. The target along the motion is sampled at the physics
    rate once per command, as rows of ``mj_setState`` inputs; each :meth:`step` hands its rows to
    ``mujoco.rollout``, which sets them and steps in C, recording every step's sensor readings.
    No Python runs per physics step: the trace is made afterwards by slicing the readings, and
    the pouring model is stepped at the sampling rate.
    """

    idle_ticks_at_once = True
    """Let the executor step through the ticks in which the plan only waits in one :meth:`step`
    (the physics is the same; set it False on a twin watched tick by tick, as the viewer does)."""

    def __init__(self, scene: Scene, params: SimParams = SimParams()) -> None:
        self.scene = scene
        self.params = params
        self.model = _twin_model(self._scene_spec(scene), scene, params.timestep_s)
        self.data = mujoco.MjData(self.model)
        m = self.model
        self._static = [o.name for o in scene.static]
        self._held_names = [o.name for o in scene.held]
        self._body = {o.name: m.body(o.name).id for o in scene.held}
        self._site = {o.name: m.site(f"{o.name}_tcp").id for o in scene.held}
        self._mass = {n: float(m.body_mass[b]) for n, b in self._body.items()}
        self._inertia = {n: m.body_inertia[b].copy() for n, b in self._body.items()}
        self._sensors = {
            name: (np.concatenate([m.sensor_adr[m.sensor(sensor_name(name, o, "force")).id] + np.arange(1, 4)
                                   for o in self._static]).astype(int),
                   np.array([m.sensor_adr[m.sensor(sensor_name(name, o, "dist")).id] + 1 for o in self._static], int))
            for name in self._held_names
        }
        self._frame = {name: {kind: int(m.sensor_adr[m.sensor(f"{name}__{kind}").id])
                              for kind in ("tcp_pos", "body_pos", "body_quat")} for name in self._held_names}
        self._clock = int(m.sensor_adr[m.sensor("twin__clock").id])
        self._actuators = {name: np.array([m.actuator(f"{name}__impedance{k}").id for k in range(6)])
                           for name in self._held_names}
        self._mocap = m.body("gripper").mocapid[0]
        self._target = m.body("twin__target").mocapid[0]
        # columns of the targets' and the visual gripper's poses in a row of _CONTROLS
        pos0 = mujoco.mj_stateSize(m, _STATE.mjSTATE_XFRC_APPLIED)
        quat0 = pos0 + mujoco.mj_stateSize(m, _STATE.mjSTATE_MOCAP_POS)
        self._target_cols = (slice(pos0 + 3 * self._target, pos0 + 3 * self._target + 3),
                             slice(quat0 + 4 * self._target, quat0 + 4 * self._target + 4))
        self._gripper_cols = (slice(pos0 + 3 * self._mocap, pos0 + 3 * self._mocap + 3),
                              slice(quat0 + 4 * self._mocap, quat0 + 4 * self._mocap + 4))
        self._rollout = rollout.Rollout(nthread=0)
        self._state0 = np.empty((1, mujoco.mj_stateSize(m, _STATE.mjSTATE_FULLPHYSICS)))
        self._warmstart0 = np.empty((1, m.nv))
        self._controls = np.zeros((0, mujoco.mj_stateSize(m, _CONTROLS)))
        self._held: str | None = None
        self._measured = self._held_names[0] if self._held_names else None
        self._motion: Motion | None = None
        self._gains: ImpedanceGains | None = None
        self._k = 0
        self._vel = np.zeros(6)
        self._steps = 0
        self._max_steps = math.ceil(params.max_duration_s / params.timestep_s) + 1
        self._wall0: float | None = None
        self._readings = np.empty((4096, m.nsensordata))
        """Row j: ``data.sensordata`` after physics step j (computed at its start); the first
        ``_steps`` rows are filled."""
        self._runs: list[_Run] = []
        self._containers = [_container(o) for o in scene.static]
        self._height = {o.name: o.spec.body.size_m[2] for o in scene.held}  # type: ignore[union-attr]
        d = self.data  # views into it, read and written once per step() call (MjData's arrays stay put)
        self._gripper_pos, self._gripper_quat = d.mocap_pos[self._mocap], d.mocap_quat[self._mocap]
        self._body_views = {o.name: (d.xpos[self._body[o.name]], d.xmat[self._body[o.name], 2::3],
                                     d.xquat[self._body[o.name]]) for o in scene.held}
        self._offset = np.empty(3)
        mujoco.mj_forward(self.model, self.data)
        self._first = self.data.sensordata[None].copy()
        self._first_measured = self._measured

    # --- the Robot protocol -------------------------------------------------------------
    @property
    def time_s(self) -> float:
        return float(self.data.time)

    def state(self) -> CartesianState:
        name = self._require_held()
        s, b = self._site[name], self._body[name]
        mujoco.mj_objectVelocity(self.model, self.data, mujoco.mjtObj.mjOBJ_SITE, s, self._vel, 0)
        return CartesianState(self.data.site_xpos[s].copy(), self.data.xquat[b].copy(),
                              self._vel[3:].copy(), self._vel[:3].copy(), self.data.xipos[b].copy())

    def command(self, motion: Motion, stiffness_n_per_m: float) -> None:
        name = self._require_held()
        gains = ImpedanceGains.critically_damped(
            stiffness_n_per_m, float(self.model.body_mass[self._body[name]]), self._apparent_inertia(name),
            self.params.rot_stiffness_nm_per_rad)
        self._motion, self._gains = motion, gains
        bias = self.model.actuator_biasprm
        for k, a in enumerate(self._actuators[name]):
            bias[a, :3] = ((0.0, -gains.stiffness_n_per_m, -gains.damping_n_s_per_m) if k < 3 else
                           (0.0, -gains.rot_stiffness_nm_per_rad, -gains.rot_damping_nm_s_per_rad))
        self.data.xfrc_applied[self._body[name]] = (0.0, 0.0, gains.mass_kg * G_M_PER_S2, 0.0, 0.0, 0.0)
        # the target at every physics step from now to the motion's end (held there afterwards),
        # as rows of the inputs set before each step
        dt = self.params.timestep_s
        n = max(1, math.ceil((motion.t_end_s - self.time_s) / dt) + 2)
        P, Q = motion.poses_at(self.time_s + dt * np.arange(n, dtype=np.float64))
        if not (np.isfinite(P).all() and np.isfinite(Q).all()):
            raise TwinHaltedError(f"the commanded motion of {name} is not finite at t = {self.time_s:.2f} s")
        self._controls = np.tile(self._inputs(), (n, 1))
        self._controls[:, self._target_cols[0]] = P
        self._controls[:, self._target_cols[1]] = Q
        self._k = 0

    def commanded_pose(self) -> tuple[Array, Array]:
        if self._motion is None:
            st = self.state()
            return st.p, st.q
        return self._motion.pose_at(self.time_s)

    def grasp(self, obj: str) -> None:
        if obj not in self._body:
            raise SimError(f"cannot grasp '{obj}': not a manipulated object of the scene ({self._held_names})")
        if self._held is not None:
            raise SimError(f"cannot grasp '{obj}': the gripper already holds '{self._held}'")
        b = self._body[obj]
        self.model.body_mass[b] = self._mass[obj] + self.params.gripper_mass_kg
        self.model.body_inertia[b] = self._inertia[obj] + self.params.gripper_inertia_kg_m2
        self._held = self._measured = obj
        mujoco.mj_forward(self.model, self.data)
        st = self.state()
        self.command(hold(self.time_s, st.p, st.q, -1, -1), self.params.grasp_stiffness_n_per_m)

    def release(self) -> None:
        if self._held is None:
            return
        b = self._body[self._held]
        self.model.body_mass[b] = self._mass[self._held]
        self.model.body_inertia[b] = self._inertia[self._held]
        self.model.actuator_biasprm[self._actuators[self._held], :3] = 0.0
        self.data.xfrc_applied[b] = 0.0
        self._held, self._motion, self._gains = None, None, None

    def holding(self) -> str | None:
        return self._held

    def world_pose(self, obj: str) -> Array:
        return self.scene.static_pose(obj)

    def object_pose(self, obj: str) -> Array:
        """The 4x4 world pose of a manipulated object's reference point (held or not)."""
        if obj not in self._site:
            return self.world_pose(obj)
        T = np.eye(4)
        T[:3, :3] = self.data.site_xmat[self._site[obj]].reshape(3, 3)
        T[:3, 3] = self.data.site_xpos[self._site[obj]]
        return T

    def object_present(self, obj: str) -> bool:
        """Whether ``obj`` is in the scene (``Layout.absent`` leaves background objects out)."""
        return obj in self._static or obj in self._held_names

    def step(self, duration_s: float) -> None:
        """Advance the physics by ``duration_s``; raises :class:`TwinHaltedError` when the run must end."""
        n = max(1, round(duration_s / self.params.timestep_s))
        self._check_budget(n)
        data = self.data
        if self._steps + n > len(self._readings):
            grown = np.empty((max(2 * len(self._readings), self._steps + n), self.model.nsensordata))
            grown[:self._steps] = self._readings[:self._steps]
            self._readings = grown
        t0 = float(data.time)
        self._advance(n, self._readings[self._steps:self._steps + n])
        self._check_state(t0, self._readings[self._steps:self._steps + n])
        held = self._held is not None
        last = self._runs[-1] if self._runs else None
        if last is not None and (last.measured, last.held, last.motion) == (self._measured, held, self._motion):
            last.n += n
        else:
            self._runs.append(_Run(n, self._measured, held, self._motion))
        self._steps += n
        if self._held is not None and self._held == self._measured:  # the visual gripper on top
            pos, z_axis, quat = self._body_views[self._held]
            np.multiply(z_axis, self._height[self._held], out=self._offset)
            np.add(pos, self._offset, out=self._gripper_pos)
            np.copyto(self._gripper_quat, quat)

    # --- internals ---------------------------------------------------------------------
    def _scene_spec(self, scene: Scene) -> mujoco.MjSpec:
        """The scene's model before the twin adds its machinery; a subclass adds its robot here."""
        return mujoco.MjSpec.from_string(scene.xml)

    def _advance(self, n: int, block: Array) -> None:
        """Take ``n`` physics steps, ``data.sensordata`` after each into ``block[j]``: the floating
        gripper's target moved along the motion, the impedance law inside MuJoCo, all of it in
        ``mujoco.rollout`` (the state and the solver's warm start carried over, so the steps are
        those ``mj_step`` would take one by one). A subclass with its own control law (the arm)
        replaces this loop."""
        model, data = self.model, self.data
        inputs = self._next_inputs(n)
        mujoco.mj_getState(model, data, self._state0[0], _STATE.mjSTATE_FULLPHYSICS)
        self._warmstart0[0] = data.qacc_warmstart
        self._rollout.rollout([model], [data], self._state0, inputs[None], control_spec=_CONTROLS, skip_checks=True,
                              nstep=n, initial_warmstart=self._warmstart0, sensordata=block[None])

    def _next_inputs(self, n: int) -> Array:
        """(n, size of ``_CONTROLS``): the inputs set before each of the next ``n`` physics steps:
        the target along the motion (held at its end), the visual gripper where it is, the
        gravity compensation."""
        if self._motion is None or self._held is None:
            return np.tile(self._inputs(), (n, 1))
        k, rows = self._k, self._controls
        inputs = rows[k:k + n] if k + n <= len(rows) else rows[np.minimum(np.arange(k, k + n), len(rows) - 1)]
        inputs[:, self._gripper_cols[0]] = self._gripper_pos
        inputs[:, self._gripper_cols[1]] = self._gripper_quat
        self._k += n
        return inputs

    def _inputs(self) -> Array:
        """The inputs set now (applied wrenches, mocap poses), as one row of ``_CONTROLS``."""
        row = np.empty(self._controls.shape[1])
        mujoco.mj_getState(self.model, self.data, row, _CONTROLS)
        return row

    def _require_held(self) -> str:
        if self._held is None:
            raise SimError("the gripper holds nothing")
        return self._held

    def _apparent_inertia(self, name: str) -> float:
        b = self._body[name]
        r = self.data.site_xpos[self._site[name]] - self.data.xipos[b]
        return float(self.model.body_inertia[b].max() + self.model.body_mass[b] * (r @ r))

    def _check_budget(self, n: int) -> None:
        now = time.perf_counter()
        if self._wall0 is None:
            self._wall0 = now
        if now - self._wall0 > self.params.max_wall_s:
            raise TwinHaltedError(f"the twin ran out of its wall-clock budget ({self.params.max_wall_s:g} s) at "
                             f"t = {self.time_s:.2f} s of simulated time")
        if self._steps + n > self._max_steps:
            raise TwinHaltedError(f"the twin ran out of its step budget ({self._max_steps} steps, "
                             f"{self.params.max_duration_s:g} s of simulated time)")

    def _check_state(self, t0_s: float, block: Array) -> None:
        """End the run when MuJoCo met a non-finite or huge state in the steps just taken (from
        ``t0_s``, their readings ``block``): it then warns and resets the simulation (its time
        goes back to 0), so the clock not advancing as expected tells, and where."""
        dt, n = self.params.timestep_s, len(block)
        if self.data.time >= t0_s + (n - 0.5) * dt:
            return
        late = np.flatnonzero(block[:, self._clock] < t0_s + dt * (np.arange(n) - 0.5))
        t_bad = t0_s + dt * (int(late[0]) if len(late) else n)
        where = ""
        if self._motion is not None:
            seg = self._motion.segment_at(t_bad)
            where = f" while moving {self._held} to TP{seg.tp_index}" if seg.tp_index >= 0 else ""
        raise TwinHaltedError(f"the simulation diverged at t = {t_bad:.2f} s{where} (the state became "
                              "infinite or not a number): a target pose, duration or stiffness is out of range")

    def _samples(self) -> dict[str, Array]:
        """The sampled trace arrays, sliced out of every step's recorded sensor readings."""
        se, dt = self.params.sample_every, self.params.timestep_s
        k = len(self._static)
        names = self._held_names
        runs = self._runs
        sizes = np.array([r.n for r in runs], int)
        steps = self._readings[:self._steps]
        n_steps = len(steps)
        # per step: which object is measured (-1: none), whether one is held, which motion runs
        # (explicit dtypes: with no run yet, e.g. a plan stopped at its first condition, np.repeat
        # of an empty list gives floats, which cannot index)
        measured = np.repeat(np.array([names.index(r.measured) if r.measured is not None else -1
                                       for r in runs], int), sizes)
        held = np.repeat(np.array([r.held for r in runs], bool), sizes)
        motions: list[Motion] = []
        motion_ids: list[int] = []
        for b in runs:
            if b.motion is None:
                motion_ids.append(-1)
            else:
                if not motions or motions[-1] is not b.motion:
                    motions.append(b.motion)
                motion_ids.append(len(motions) - 1)
        motion = np.repeat(np.array(motion_ids, int), sizes)
        at = np.flatnonzero((np.arange(n_steps) + 1) % se == 0)
        # forces: the measured object's contact forces averaged over the steps since the last sample
        force_cols = np.array([self._sensors[n][0] for n in names]) if names else np.zeros((0, 3 * k), int)
        if names:
            cols = force_cols[np.maximum(measured, 0)]
            f = np.where((measured >= 0)[:, None], np.take_along_axis(steps, cols, axis=1), 0.0)
            csum = np.concatenate([np.zeros((1, 3 * k)), np.cumsum(f, axis=0)])
            counts = np.cumsum(measured >= 0)
            ends = at + 1
            starts = np.concatenate([[0], ends[:-1]]).astype(int)
            n_acc = np.concatenate([[0], counts])[ends] - np.concatenate([[0], counts])[starts]
            mean = (csum[ends] - csum[starts]) / np.maximum(n_acc, 1)[:, None]
            force = np.linalg.norm(mean.reshape(-1, k, 3), axis=2)
            first = self._first[0, force_cols[names.index(self._measured)]] if self._measured else None
            first_force = np.linalg.norm(first.reshape(k, 3), axis=1) if first is not None else np.zeros(k)
        else:
            force, first_force = np.zeros((len(at), k)), np.zeros(k)
        S = np.concatenate([self._first, steps[at]])
        t = np.concatenate([[float(self._first[0, self._clock])], steps[at, self._clock] + dt])
        who = np.concatenate([[names.index(self._first_measured) if self._first_measured else -1], measured[at]])
        out: dict[str, Array] = {"t_s": t, "force_n": np.concatenate([first_force[None], force])}
        out["grasped"] = np.concatenate([[False], held[at]]).astype(bool)
        which = np.concatenate([[-1], motion[at]])
        N = len(t)
        node, tp = np.full(N, -1), np.full(N, -1)
        p_des, q_des = np.full((N, 3), np.nan), np.full((N, 4), np.nan)
        for m_id, mo in enumerate(motions):
            sel = which == m_id
            if not sel.any():
                continue
            seg = mo.segment_indices(t[sel])
            node[sel] = np.array([sg.node_index for sg in mo.segments])[seg]
            tp[sel] = np.array([sg.tp_index for sg in mo.segments])[seg]
            p_des[sel], q_des[sel] = mo.poses_at(t[sel])
        out.update(node=node, tp=tp, p_des=p_des, q_des=q_des)
        p_act, q_act = np.full((N, 3), np.nan), np.full((N, 4), np.nan)
        gap = np.full((N, k), np.inf)
        for i, name in enumerate(names):
            sel = who == i
            fr, (_, dist_idx) = self._frame[name], self._sensors[name]
            p_act[sel] = S[sel, fr["tcp_pos"]:fr["tcp_pos"] + 3]
            q_act[sel] = S[sel, fr["body_quat"]:fr["body_quat"] + 4]
            found = S[sel][:, dist_idx - 1] > 0
            gap[sel] = np.where(found, S[sel][:, dist_idx], np.inf)
        out.update(p_act=p_act, q_act=q_act, gap_m=gap)
        out.update(self._pour_samples(S, dt * se))
        return out

    def _pour_samples(self, S: Array, dt: float) -> dict[str, Array]:
        """Jug, received, spilled and overflow volumes [ml] at each sample: the pouring model
        stepped at the sampling rate, only at the samples where some jug may flow (the others
        change nothing), what does not depend on the volume computed for all of them at once."""
        N, k = len(S), len(self._static)
        jugs = [(o.name, _jug(o.spec, self.params.pouring)) for o in self.scene.held if o.spec.fill_l]
        zero = {"jug_ml": np.zeros(N), "received_ml": np.zeros((N, k)), "spilled_ml": np.zeros(N),
                "overflow_ml": np.zeros(N)}
        if not jugs:
            return zero
        full = sum(jug.volume_m3 for _, jug in jugs)
        pours = []  # per jug: the samples where it may flow, its outlets there, the outlets' world positions
        for name, jug in jugs:
            fr = self._frame[name]
            R = _matrices(S[:, fr["body_quat"]:fr["body_quat"] + 4])
            at = np.flatnonzero(jug.may_flow(R))
            outlets = jug.outlets(R[at])
            world = S[at, fr["body_pos"]:fr["body_pos"] + 3] + np.einsum("nij,nj->ni", R[at], outlets.point_body)
            # with no throw the stream falls straight down: where it lands does not depend on the head
            lands = self._landings_straight_down(world) if jug.params.throw_factor == 0.0 else None
            pours.append((jug, dict(zip(at.tolist(), range(len(at)), strict=True)), outlets, world, lands))
        samples = sorted({i for _, where, _, _, _ in pours for i in where})
        # the volume each sample moves: out of the jugs, into each container, spilled, overflowing
        out, into, spill, over = np.zeros(N), np.zeros((N, k)), np.zeros(N), np.zeros(N)
        received = np.zeros(k)
        for i in samples:
            for jug, where, outlets, world, lands in pours:
                j = where.get(i)
                if j is None:
                    continue
                q, _, v = jug.flow(outlets, j)
                if q <= 0.0:
                    continue
                volume = jug.remove(q * dt)
                out[i] += volume
                c = self._landing(world[j], v) if lands is None else (int(lands[j]) if lands[j] >= 0 else None)
                if c is None:
                    spill[i] += volume
                    continue
                capacity = self._containers[c]
                assert capacity is not None
                room = max(capacity[3] - received[c], 0.0)
                received[c] += min(volume, room)
                into[i, c] += min(volume, room)
                over[i] += max(volume - room, 0.0)
        return {"jug_ml": (full - np.cumsum(out)) * 1e6, "received_ml": np.cumsum(into, axis=0) * 1e6,
                "spilled_ml": np.cumsum(spill) * 1e6, "overflow_ml": np.cumsum(over) * 1e6}

    def _landings_straight_down(self, outlets: Array) -> Array:
        """:meth:`_landing` of a stream falling straight down from each of ``outlets`` (m, 3):
        the container's index, -1 where it is spilled."""
        where = np.full(len(outlets), -1)
        for k, cont in enumerate(self._containers):
            if cont is None:
                continue
            centre, _, radius, _ = cont
            inside = np.hypot(outlets[:, 0] - centre[0], outlets[:, 1] - centre[1]) < radius
            where[(where < 0) & inside] = k
        return where

    def _landing(self, outlet: Array, v: Array) -> int | None:
        """The container the stream from ``outlet`` falls into, or None (spilled)."""
        for k, cont in enumerate(self._containers):
            if cont is None:
                continue
            centre, rim_z, radius, _ = cont
            land = landing_point(outlet, v, rim_z)
            if math.hypot(land[0] - centre[0], land[1] - centre[1]) < radius:
                return k
        return None

    def trace(self, steps: tuple[PlanStep, ...], completed: bool, failure: str | None) -> ExecutionTrace:
        """The measurements so far, with the executed plan steps."""
        s = self._samples()
        k = len(self._static)
        om = self._measured or ""
        footprint = (0.0, 0.0, 0.0, 0.0)
        if om:
            footprint = _footprint(self.scene.held[self._held_names.index(om)].spec)
        caps = np.array([c[3] * 1e6 if c is not None else np.nan for c in self._containers])
        held = tuple(HeldObject(o.name, _footprint(o.spec), bool(o.spec.fill_l)) for o in self.scene.held)
        return ExecutionTrace(
            t_s=s["t_s"], node=s["node"].astype(int), tp=s["tp"].astype(int), grasped=s["grasped"].astype(bool),
            p_des=s["p_des"], q_des=s["q_des"], p_act=s["p_act"], q_act=s["q_act"],
            force_n=s["force_n"].reshape(-1, k), gap_m=s["gap_m"].reshape(-1, k),
            jug_ml=s["jug_ml"], received_ml=s["received_ml"].reshape(-1, k),
            spilled_ml=s["spilled_ml"], overflow_ml=s["overflow_ml"],
            objects=tuple(self._static), T_world_static=np.stack([o.T_world_obj for o in self.scene.static]),
            static_sizes_m=np.array([o.spec.body.size_m for o in self.scene.static]),  # type: ignore[union-attr]
            capacity_ml=caps, om=om, om_footprint_m=footprint, pours=any(o.spec.fill_l for o in self.scene.held),
            steps=steps, completed=completed, failure=failure, held_objects=held,
        )


def _footprint(spec: ObjectSpec) -> tuple[float, float, float, float]:
    """A held object's bottom face relative to its TCP, in its axes (x_min, x_max, y_min, y_max) [m]."""
    sx, sy, _ = spec.body.size_m  # type: ignore[union-attr]
    rx, ry, _ = spec.reference_point_m
    return (-sx / 2 - rx, sx / 2 - rx, -sy / 2 - ry, sy / 2 - ry)


def _matrices(q: Array) -> Array:
    """Rotation matrices (n, 3, 3) of (w, x, y, z) unit quaternions (n, 4), as MuJoCo computes them."""
    w, x, y, z = q.T
    return np.stack([
        np.stack([w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=1),
        np.stack([2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)], axis=1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z], axis=1),
    ], axis=1)


def _twin_model(spec: mujoco.MjSpec, scene: Scene, timestep_s: float) -> mujoco.MjModel:
    """The scene's ``spec`` with the twin's own machinery: the impedance target (a mocap body), six
    impedance actuators per manipulated object (gains zero until a motion is commanded) and
    the sensors of its TCP and body pose and of the time."""
    target = spec.worldbody.add_body(name="twin__target", mocap=True, pos=[0.0, 0.0, 1.0])
    target.add_site(name="twin__target")
    for o in scene.held:
        for k in range(6):
            gear = [0.0] * 6
            gear[k] = 1.0
            spec.add_actuator(name=f"{o.name}__impedance{k}", trntype=mujoco.mjtTrn.mjTRN_SITE,
                              target=f"{o.name}_tcp", refsite="twin__target", gear=gear,
                              gaintype=mujoco.mjtGain.mjGAIN_FIXED, gainprm=[0.0] * 10,
                              biastype=mujoco.mjtBias.mjBIAS_AFFINE, biasprm=[0.0] * 10)
        spec.add_sensor(name=f"{o.name}__tcp_pos", type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
                        objtype=mujoco.mjtObj.mjOBJ_SITE, objname=f"{o.name}_tcp")
        spec.add_sensor(name=f"{o.name}__body_pos", type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
                        objtype=mujoco.mjtObj.mjOBJ_XBODY, objname=o.name)
        spec.add_sensor(name=f"{o.name}__body_quat", type=mujoco.mjtSensor.mjSENS_FRAMEQUAT,
                        objtype=mujoco.mjtObj.mjOBJ_XBODY, objname=o.name)
    spec.add_sensor(name="twin__clock", type=mujoco.mjtSensor.mjSENS_CLOCK)
    model = spec.compile()
    model.opt.timestep = timestep_s
    return model


def _jug(spec: ObjectSpec, params: PouringParams) -> Jug:
    body = spec.body
    assert body is not None
    if body.shape != "cup":
        raise SimError(f"'{spec.name}' has fill_l but is not a cup; the pouring model needs a cup")
    lip = spec.reference_point_m
    if spec.spout_lip_m is not None:
        lip = (lip[0], lip[1], spec.spout_lip_m)
    geometry = JugGeometry.from_cup(body.size_m[0], body.size_m[2], body.wall_m or 0.004, lip)
    return Jug(geometry, (spec.fill_l or 0.0) * 1e-3, params)


def _container(obj: SceneObject) -> tuple[Array, float, float, float] | None:
    """(centre, rim height, inner radius, capacity [m^3]) of an upright static cup, else None."""
    body = obj.spec.body
    if body is None or body.shape != "cup" or obj.spec.capacity_l is None:
        return None
    T = obj.T_world_obj
    rim_z = float(T[2, 3] + T[2, 2] * body.size_m[2])
    return T[:3, 3].copy(), rim_z, body.size_m[0] / 2 - (body.wall_m or 0.004), obj.spec.capacity_l * 1e-3


__all__ = ["SimParams", "TwinHaltedError", "TwinRobot"]
