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


class TwinHaltedError(SimError):
    """The twin ended a run early: its step or wall-clock budget is spent, or the physics diverged.

    Raised by :meth:`TwinRobot.step`; the executor ends the run with this message as its reason."""


@dataclass(frozen=True)
class _Block:
    """The physics steps of one :meth:`TwinRobot.step` call: every step's sensor readings."""

    step0: int
    """Global index of the first step (the steps before it: ``step0``)."""
    sensors: Array
    """(n, nsensordata): ``data.sensordata`` after each step (computed at its start)."""
    measured: str | None
    held: bool
    motion: Motion | None


class TwinRobot:
    """The twin of a Cartesian-impedance-controlled robot with a floating gripper.

    The impedance law of :mod:`replan.sim.controller` runs inside MuJoCo: six ``general``
    actuators per manipulated object, with a site transmission from its TCP to a mocap target
    (the desired pose), produce ``K (p_d - p) - D v`` and ``K_r log(R_d R^T) - D_r w`` at the TCP,
    their gains set per stiffness when a motion is commanded; gravity compensation is a constant
    upward force at the centre of mass. Python only moves the target along the motion, sampled
    at the physics rate once per command, and copies each step's sensor readings; the trace is
    made afterwards by slicing them, and the pouring model is stepped at the sampling rate.
    """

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
        self._held: str | None = None
        self._measured = self._held_names[0] if self._held_names else None
        self._motion: Motion | None = None
        self._gains: ImpedanceGains | None = None
        self._P = self._Q = np.zeros((0, 0))
        self._k = 0
        self._vel = np.zeros(6)
        self._steps = 0
        self._max_steps = math.ceil(params.max_duration_s / params.timestep_s) + 1
        self._wall0: float | None = None
        self._blocks: list[_Block] = []
        self._containers = [_container(o) for o in scene.static]
        self._height = {o.name: o.spec.body.size_m[2] for o in scene.held}  # type: ignore[union-attr]
        mujoco.mj_forward(self.model, self.data)
        self._first = _Block(-1, self.data.sensordata[None].copy(), self._measured, False, None)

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
        # the target at every physics step from now to the motion's end (held there afterwards)
        dt = self.params.timestep_s
        n = max(1, math.ceil((motion.t_end_s - self.time_s) / dt) + 2)
        self._P, self._Q = motion.poses_at(self.time_s + dt * np.arange(n, dtype=np.float64))
        if not (np.isfinite(self._P).all() and np.isfinite(self._Q).all()):
            raise TwinHaltedError(f"the commanded motion of {name} is not finite at t = {self.time_s:.2f} s")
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
        block = np.empty((n, self.model.nsensordata))
        t_expected = data.time + n * self.params.timestep_s
        self._advance(n, block)
        self._check_state(t_expected)
        self._blocks.append(_Block(self._steps, block, self._measured, self._held is not None, self._motion))
        self._steps += n
        if self._held is not None and self._held == self._measured:  # the visual gripper on top
            b = self._body[self._held]
            data.mocap_pos[self._mocap] = data.xpos[b] + data.xmat[b, 2::3] * self._height[self._held]
            data.mocap_quat[self._mocap] = data.xquat[b]

    # --- internals ---------------------------------------------------------------------
    def _scene_spec(self, scene: Scene) -> mujoco.MjSpec:
        """The scene's model before the twin adds its machinery; a subclass adds its robot here."""
        return mujoco.MjSpec.from_string(scene.xml)

    def _advance(self, n: int, block: Array) -> None:
        """Take ``n`` physics steps, ``data.sensordata`` after each into ``block[j]``: the floating
        gripper's target moved along the motion, the impedance law inside MuJoCo. A subclass
        with its own control law (the arm) replaces this loop."""
        model, data = self.model, self.data
        sensordata = data.sensordata
        if self._motion is not None and self._held is not None:
            k = self._k
            if k + n <= len(self._P):
                P, Q = self._P[k:k + n], self._Q[k:k + n]
            else:  # past the motion's end: held at its last pose
                i = np.minimum(np.arange(k, k + n), len(self._P) - 1)
                P, Q = self._P[i], self._Q[i]
            target_p, target_q = data.mocap_pos[self._target], data.mocap_quat[self._target]
            for j, p, q in zip(range(n), P, Q, strict=True):
                target_p[:] = p
                target_q[:] = q
                mujoco.mj_step(model, data)
                block[j] = sensordata
            self._k += n
        else:
            for j in range(n):
                mujoco.mj_step(model, data)
                block[j] = sensordata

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

    def _check_state(self, t_expected_s: float) -> None:
        """End the run when MuJoCo met a non-finite or huge state: it then warns and resets the
        simulation (its time goes back to 0), so the time not advancing as expected tells."""
        if self.data.time >= t_expected_s - 0.5 * self.params.timestep_s:
            return
        where = ""
        if self._motion is not None:
            seg = self._motion.segment_at(t_expected_s)
            where = f" while moving {self._held} to TP{seg.tp_index}" if seg.tp_index >= 0 else ""
        raise TwinHaltedError(f"the simulation diverged at t = {t_expected_s:.2f} s{where} (the state became "
                              "infinite or not a number): a target pose, duration or stiffness is out of range")

    def _samples(self) -> dict[str, Array]:
        """The sampled trace arrays, sliced out of every step's recorded sensor readings."""
        se, dt = self.params.sample_every, self.params.timestep_s
        k = len(self._static)
        names = self._held_names
        blocks = self._blocks
        sizes = np.array([len(b.sensors) for b in blocks], int)
        steps = np.concatenate([b.sensors for b in blocks]) if blocks else np.zeros((0, self.model.nsensordata))
        n_steps = len(steps)
        # per step: which object is measured (-1: none), whether one is held, which motion runs
        # (explicit dtypes: with no block yet, e.g. a plan stopped at its first condition, np.repeat
        # of an empty list gives floats, which cannot index)
        measured = np.repeat(np.array([names.index(b.measured) if b.measured is not None else -1
                                       for b in blocks], int), sizes)
        held = np.repeat(np.array([b.held for b in blocks], bool), sizes)
        motions: list[Motion] = []
        motion_ids: list[int] = []
        for b in blocks:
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
            first = self._first.sensors[0, force_cols[names.index(self._measured)]] if self._measured else None
            first_force = np.linalg.norm(first.reshape(k, 3), axis=1) if first is not None else np.zeros(k)
        else:
            force, first_force = np.zeros((len(at), k)), np.zeros(k)
        S = np.concatenate([self._first.sensors, steps[at]])
        t = np.concatenate([[float(self._first.sensors[0, self._clock])], steps[at, self._clock] + dt])
        who = np.concatenate([[names.index(self._first.measured) if self._first.measured else -1], measured[at]])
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
        stepped at the sampling rate, skipping at once the samples where no jug can flow."""
        N, k = len(S), len(self._static)
        received, spilled, overflow = np.zeros(k), 0.0, 0.0
        jug_ml, rec, spill, over = np.zeros(N), np.zeros((N, k)), np.zeros(N), np.zeros(N)
        jugs = [(name, _jug(o.spec, self.params.pouring)) for name, o in
                ((o.name, o) for o in self.scene.held) if o.spec.fill_l]
        poses = {}
        for name, jug in jugs:
            fr = self._frame[name]
            R = _matrices(S[:, fr["body_quat"]:fr["body_quat"] + 4])
            poses[name] = (R, S[:, fr["body_pos"]:fr["body_pos"] + 3], jug.may_flow(R))
        if not jugs:
            return {"jug_ml": jug_ml, "received_ml": rec, "spilled_ml": spill, "overflow_ml": over}
        for i in range(N):
            total = 0.0
            for name, jug in jugs:
                R, pos, may = poses[name]
                if may[i]:
                    q, outlet_body, v = jug.outflow(R[i])
                    if q > 0.0:
                        volume = jug.remove(q * dt)
                        where = self._landing(pos[i] + R[i] @ outlet_body, v)
                        if where is None:
                            spilled += volume
                        else:
                            capacity = self._containers[where]
                            assert capacity is not None
                            room = max(capacity[3] - received[where], 0.0)
                            received[where] += min(volume, room)
                            overflow += max(volume - room, 0.0)
                total += jug.volume_m3 * 1e6
            jug_ml[i], rec[i], spill[i], over[i] = total, received * 1e6, spilled * 1e6, overflow * 1e6
        return {"jug_ml": jug_ml, "received_ml": rec, "spilled_ml": spill, "overflow_ml": over}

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
