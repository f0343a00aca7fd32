"""Type stubs of the cellframe Python module (docs/python.md). Installed next to the module.

Lengths are mm, angles degrees; a_T_b is frame b expressed in frame a (a_T_b @ b_T_c == a_T_c).
Every library error is a cellframe.Error with .code (the ErrorCode's name).

The file has sections: the core section below (src/python/bind_pose.cpp, bind_core*.cpp), then
the application bindings' section (bind_apps*.cpp), appended at the end.
"""
from __future__ import annotations

import os
from typing import Callable, Iterator, List, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

# ======================================================================================================
# ==== core section (src/python/bind_error.cpp, bind_pose.cpp, bind_core*.cpp) ============================
# ======================================================================================================

ArrayLike = npt.ArrayLike
NDArray = npt.NDArray[np.float64]
PoseLike = Union["Pose", ArrayLike]  # a Pose or a rigid 4x4 matrix
PathLike = Union[str, os.PathLike]

__version__: str

class Error(Exception):
    """A cellframe error: the message states the value found, the limit and what to do."""

    code: str  # the ErrorCode's name: 'InvalidArgument', 'NonFinite', 'NotRigid', 'ParseError', ...

# ---- core/pose.hpp --------------------------------------------------------------------------------

class Xyzwpr:
    """FANUC x, y, z (mm), w, p, r (deg about the fixed X, Y, Z axes): R = Rz(r)·Ry(p)·Rx(w)."""

    x: float
    y: float
    z: float
    w: float
    p: float
    r: float
    def __init__(self, x: float = 0.0, y: float = 0.0, z: float = 0.0, w: float = 0.0, p: float = 0.0,
                 r: float = 0.0) -> None: ...
    @staticmethod
    def from_array(v: ArrayLike) -> Xyzwpr: ...
    def to_array(self) -> NDArray: ...
    def __iter__(self) -> Iterator[float]: ...
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> float: ...
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...

class Pose:
    """A rigid transform a_T_b (mm). Always finite and rigid."""

    def __init__(self, M: Optional[PoseLike] = None) -> None: ...
    @staticmethod
    def identity() -> Pose: ...
    @overload
    @staticmethod
    def from_xyzwpr(x: float, y: float, z: float, w: float, p: float, r: float) -> Pose: ...
    @overload
    @staticmethod
    def from_xyzwpr(v: Union[Xyzwpr, ArrayLike]) -> Pose: ...
    @staticmethod
    def from_matrix(M: ArrayLike) -> Pose: ...
    @staticmethod
    def project_from_matrix(M: ArrayLike) -> Pose: ...
    @staticmethod
    def from_rotation_translation(R: ArrayLike, t: ArrayLike) -> Pose: ...
    @staticmethod
    def from_translation(t: ArrayLike) -> Pose: ...
    @staticmethod
    def from_quaternion(q: ArrayLike, t: ArrayLike = ...) -> Pose:
        """q = (w, x, y, z), scalar part FIRST (scipy's as_quat() is (x, y, z, w))."""
    def xyzwpr(self) -> Xyzwpr: ...
    def xyzwpr_near(self, reference: Union[Xyzwpr, ArrayLike]) -> Xyzwpr: ...
    def matrix(self) -> NDArray: ...
    @property
    def rotation(self) -> NDArray: ...
    @property
    def translation(self) -> NDArray: ...
    def quaternion(self) -> NDArray:
        """(w, x, y, z), w >= 0."""
    def inverse(self) -> Pose: ...
    def rotate(self, v: ArrayLike) -> NDArray: ...
    @overload
    def __matmul__(self, other: Pose) -> Pose: ...
    @overload
    def __matmul__(self, other: ArrayLike) -> NDArray: ...
    def is_near(self, other: Pose, mm_tol: float, deg_tol: float) -> bool: ...
    def __eq__(self, other: object) -> bool: ...
    def __ne__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...

def translation_distance_mm(a: Pose, b: Pose) -> float: ...
def rotation_distance_deg(a: Pose, b: Pose) -> float: ...
def interpolate(a: Pose, b: Pose, s: float) -> Pose: ...
def wrap_deg(deg: float) -> float: ...
def format_number(value: float, decimals: int = 3) -> str: ...
def format_xyzwpr(v: Union[Pose, Xyzwpr, ArrayLike], decimals: int = 3) -> str: ...
def transform_points(a_T_b: Pose, points: ArrayLike, out: Optional[NDArray] = None) -> NDArray:
    """(N, 3) or (3,) points in mm → the same shape, a_p = a_T_b @ b_p; loop in C++. With out (a
    C-contiguous float64 array of that shape, possibly the input itself) the result goes there."""
def matrices_from_xyzwpr(xyzwpr: ArrayLike) -> NDArray:
    """(N, 6) → (N, 4, 4); (6,) → (4, 4)."""
def xyzwpr_from_matrices(matrices: ArrayLike) -> NDArray:
    """(N, 4, 4) → (N, 6); (4, 4) → (6,)."""
def compose_xyzwpr(left: Pose, xyzwpr: ArrayLike, right: Pose = ...) -> NDArray:
    """left @ P @ right for each row P of (N, 6) x y z w p r → (N, 6)."""
def _bench_transform_points_cpp(a_T_b: Pose, points: ArrayLike, repeats: int = 5) -> float: ...

# ---- core/conventions.hpp -------------------------------------------------------------------------

class KukaXyzabc:
    x: float; y: float; z: float; a: float; b: float; c: float
    def __init__(self, *values: float, **fields: float) -> None: ...
    def __iter__(self) -> Iterator[float]: ...
class AbbPose:
    x: float; y: float; z: float; q1: float; q2: float; q3: float; q4: float
    def __init__(self, *values: float, **fields: float) -> None: ...
    def __iter__(self) -> Iterator[float]: ...
class YaskawaPose:
    x: float; y: float; z: float; rx: float; ry: float; rz: float
    def __init__(self, *values: float, **fields: float) -> None: ...
    def __iter__(self) -> Iterator[float]: ...
class StaubliPose:
    x: float; y: float; z: float; rx: float; ry: float; rz: float
    def __init__(self, *values: float, **fields: float) -> None: ...
    def __iter__(self) -> Iterator[float]: ...
class UrPose:
    x_m: float; y_m: float; z_m: float; rx_rad: float; ry_rad: float; rz_rad: float
    def __init__(self, *values: float, **fields: float) -> None: ...
    def __iter__(self) -> Iterator[float]: ...
class KawasakiXyzoat:
    x: float; y: float; z: float; o: float; a: float; t: float
    def __init__(self, *values: float, **fields: float) -> None: ...
    def __iter__(self) -> Iterator[float]: ...
class MitsubishiXyzabc:
    x: float; y: float; z: float; a: float; b: float; c: float
    def __init__(self, *values: float, **fields: float) -> None: ...
    def __iter__(self) -> Iterator[float]: ...
class DoosanPose:
    x: float; y: float; z: float; a: float; b: float; c: float
    def __init__(self, *values: float, **fields: float) -> None: ...
    def __iter__(self) -> Iterator[float]: ...

def from_kuka(v: KukaXyzabc) -> Pose: ...
def to_kuka(T: Pose) -> KukaXyzabc: ...
def from_abb(v: AbbPose) -> Pose: ...
def to_abb(T: Pose) -> AbbPose: ...
def from_yaskawa(v: YaskawaPose) -> Pose: ...
def to_yaskawa(T: Pose) -> YaskawaPose: ...
def from_staubli(v: StaubliPose) -> Pose: ...
def to_staubli(T: Pose) -> StaubliPose: ...
def from_ur(v: UrPose) -> Pose: ...
def to_ur(T: Pose) -> UrPose: ...
def from_kawasaki(v: KawasakiXyzoat) -> Pose: ...
def to_kawasaki(T: Pose) -> KawasakiXyzoat: ...
def from_mitsubishi(v: MitsubishiXyzabc) -> Pose: ...
def to_mitsubishi(T: Pose) -> MitsubishiXyzabc: ...
def from_doosan(v: DoosanPose) -> Pose: ...
def to_doosan(T: Pose) -> DoosanPose: ...

# ---- frames/point.hpp, frames/frame_table.hpp -----------------------------------------------------

class Wrist:
    NoFlip: Wrist
    Flip: Wrist
class Elbow:
    Up: Elbow
    Down: Elbow
class Arm:
    Front: Arm
    Back: Arm

max_turn_number: int
max_joints: int
max_utool: int
max_uframe: int

class Config:
    """FANUC CONFIG 'N U T, 0, 0, 0' (flip, elbow, front/back, turns of J1, J4, J6)."""

    wrist: Wrist
    elbow: Elbow
    arm: Arm
    turns: List[int]
    @overload
    def __init__(self) -> None: ...
    @overload
    def __init__(self, text: str) -> None: ...
    @overload
    def __init__(self, wrist: Wrist, elbow: Elbow, arm: Arm, turns: Sequence[int] = ...) -> None: ...
    @staticmethod
    def parse(text: str) -> Config: ...
    def to_string(self) -> str: ...

class CartesianPoint:
    uf_T_tool: Pose
    uframe: int
    utool: int
    config: Config
    extended_axes: List[float]
    comment: str
    def __init__(self, uf_T_tool: Pose = ..., uframe: int = 0, utool: int = 0, config: Config = ...,
                 extended_axes: Optional[ArrayLike] = None, comment: str = "") -> None: ...

class JointPoint:
    joints: List[float]
    extended_axes: List[float]
    comment: str
    def __init__(self, joints: ArrayLike, extended_axes: Optional[ArrayLike] = None, comment: str = "") -> None: ...

@overload
def validate(point: JointPoint) -> None: ...
@overload
def validate(point: CartesianPoint) -> None: ...

class PositionRegister:
    def __init__(self) -> None: ...
    @staticmethod
    def cartesian(value: Pose, config: Config = ..., extended_axes: Optional[ArrayLike] = None) -> PositionRegister: ...
    @staticmethod
    def joint(joints: JointPoint) -> PositionRegister: ...
    @property
    def is_cartesian(self) -> bool: ...
    @property
    def pose(self) -> Pose: ...
    @property
    def config(self) -> Config: ...
    @property
    def extended_axes(self) -> List[float]: ...
    @property
    def joints(self) -> JointPoint: ...
    def read_in(self, active_uframe: int, active_utool: int) -> CartesianPoint: ...

class FrameTable:
    def __init__(self, uframes: dict[int, PoseLike] = ..., utools: dict[int, PoseLike] = ...) -> None: ...
    def uframe(self, i: int) -> Pose: ...
    def utool(self, k: int) -> Pose: ...
    def set_uframe(self, i: int, base_T_uf: Union[Pose, PositionRegister]) -> None: ...
    def set_utool(self, k: int, flange_T_tool: Union[Pose, PositionRegister]) -> None: ...

def tool_in_base(point: CartesianPoint, frames: FrameTable) -> Pose: ...
def flange_in_base(point: CartesianPoint, frames: FrameTable) -> Pose: ...
def point_at(base_T_flange: Pose, uframe: int, utool: int, frames: FrameTable, config: Config = ...) -> CartesianPoint: ...
def reexpress(point: CartesianPoint, new_uframe: int, new_utool: int, frames: FrameTable) -> CartesianPoint: ...
def lpos(base_T_flange: Pose, active_uframe: int, active_utool: int, frames: FrameTable,
         config: Config = ...) -> PositionRegister: ...

# ---- kinematics/ ----------------------------------------------------------------------------------

class OpwGeometry:
    a1: float; a2: float; b: float; c1: float; c2: float; c3: float; c4: float
    def __init__(self) -> None: ...
class JointMapping:
    offset_deg: List[float]; sign: List[int]; j2_j3_coupled: bool
    def __init__(self) -> None: ...
class JointLimits:
    min_deg: List[float]; max_deg: List[float]
    def __init__(self) -> None: ...
class ConfigConvention:
    turn_joints: List[int]; flip_when_j5_positive: bool
    def __init__(self) -> None: ...
class RobotModel:
    name: str
    geometry: OpwGeometry
    mapping: JointMapping
    limits: JointLimits
    max_speed_deg_s: List[float]
    max_accel_deg_s2: List[float]
    base_T_foot: Pose
    config_convention: ConfigConvention
    def __init__(self) -> None: ...

class IkSolution:
    @property
    def joints_deg(self) -> NDArray: ...
    config: Config
    within_limits: bool

class IkBatch:
    joints: NDArray  # (N, 8, 6), zero beyond count[i]
    count: npt.NDArray[np.int64]  # (N,)
    within_limits: npt.NDArray[np.bool_]  # (N, 8)
    configs: List[List[Config]]
    def __len__(self) -> int: ...

class SingularityDistances:
    wrist_deg: float; shoulder_mm: float; elbow_deg: float
class SingularityThresholds:
    wrist_deg: float; shoulder_mm: float; elbow_deg: float
    def __init__(self, wrist_deg: float = 1.0, shoulder_mm: float = 10.0, elbow_deg: float = 1.0) -> None: ...

class Robot:
    def __init__(self, model: RobotModel) -> None: ...
    @staticmethod
    def preset(name: str) -> Robot:
        """'lrmate200id', 'm10ia', 'r2000ic165f'."""
    @staticmethod
    def preset_names() -> List[str]: ...
    @staticmethod
    def from_json(text: str, source: str = "model") -> Robot:
        """A robot from the text of a model file (docs/kinematics.md)."""
    @staticmethod
    def from_file(path: PathLike) -> Robot:
        """A robot from a model file (FILE.json)."""
    def to_json(self) -> str:
        """The model file text of this robot (read back exactly, but base_T_foot within ~1e-13)."""
    @property
    def model(self) -> RobotModel: ...
    @property
    def name(self) -> str: ...
    @overload
    def forward(self, joints: Sequence[float], flange_T_tool: Optional[Pose] = None) -> Pose: ...
    @overload
    def forward(self, joints: ArrayLike, flange_T_tool: Optional[Pose] = None) -> Union[Pose, NDArray]: ...
    def wrist_center(self, joints: ArrayLike) -> NDArray: ...
    def inverse(self, base_T_flange: Pose, seed: Optional[ArrayLike] = None) -> List[IkSolution]: ...
    def inverse_batch(self, poses: Union[ArrayLike, Sequence[Pose]]) -> IkBatch: ...
    def config_of(self, joints: ArrayLike) -> Config: ...
    def solve(self, base_T_flange: Union[Pose, ArrayLike, Sequence[Pose]], config: Config) -> NDArray: ...
    def solve_nearest(self, base_T_flange: Union[Pose, ArrayLike, Sequence[Pose]], seed: ArrayLike,
                      follow: bool = True) -> Union[IkSolution, NDArray]: ...
    def within_limits(self, joints: ArrayLike) -> bool: ...
    def check_limits(self, joints: ArrayLike) -> None: ...
    def singularity_distances(self, joints: ArrayLike) -> SingularityDistances: ...
    def check_singularity(self, joints: ArrayLike, thresholds: SingularityThresholds = ...) -> None: ...
    def model_angles_rad(self, joints: ArrayLike) -> NDArray: ...
    def joints_from_model_rad(self, theta: ArrayLike) -> NDArray: ...

class robots:
    """Submodule cellframe.robots: the presets of kinematics/robots.hpp."""
    @staticmethod
    def fanuc_lrmate_200id() -> Robot: ...
    @staticmethod
    def fanuc_m10ia() -> Robot: ...
    @staticmethod
    def fanuc_r2000ic_165f() -> Robot: ...

def load_robot(name_or_path: str) -> Robot:
    """A preset by name or a model file by path, as the CLI's --robot."""
def fk(robot: Robot, joints: ArrayLike, flange_T_tool: Optional[Pose] = None) -> Union[Pose, NDArray]: ...
def ik(robot: Robot, base_T_flange: Union[Pose, ArrayLike, Sequence[Pose]],
       config: Optional[Config] = None) -> Union[List[IkSolution], IkBatch, NDArray]: ...

class DhConvention:
    Standard: DhConvention
    Modified: DhConvention
class DhJoint:
    a_mm: float; alpha_deg: float; d_mm: float; theta_offset_deg: float; beta_deg: float; direction: int
    def __init__(self) -> None: ...
class DhChain:
    convention: DhConvention
    joints: List[DhJoint]
    base_T_chain: Pose
    last_T_flange: Pose
    j2_j3_coupled: bool
    def __init__(self) -> None: ...
    def forward(self, joints: ArrayLike) -> Pose: ...
    def link_frames(self, joints: ArrayLike) -> List[Pose]: ...
def dh_chain_of(robot: Robot, convention: DhConvention = ...) -> DhChain: ...

def to_cartesian(robot: Robot, point: JointPoint, uframe: int, utool: int, frames: FrameTable) -> CartesianPoint: ...
def to_joint(robot: Robot, point: CartesianPoint, frames: FrameTable) -> JointPoint: ...
def to_joint_nearest(robot: Robot, point: CartesianPoint, frames: FrameTable, seed: ArrayLike) -> JointPoint: ...

class LspbProfile:
    duration_s: float; blend_s: float; peak_rate: float; accel: float
    @staticmethod
    def plan(max_rate: float, max_accel: float) -> LspbProfile: ...
    def position(self, t: float) -> float: ...
    def velocity(self, t: float) -> float: ...
    def acceleration(self, t: float) -> float: ...
class JointSample:
    t_s: float
    q_deg: NDArray; qd_deg_s: NDArray; qdd_deg_s2: NDArray
class JointMove:
    start_deg: NDArray; end_deg: NDArray; profile: LspbProfile; duration_s: float
    def at(self, t: float) -> JointSample: ...
    def sample(self, dt_s: float) -> List[JointSample]: ...
def plan_joint_move(robot: Robot, start_deg: ArrayLike, end_deg: ArrayLike, speed_percent: float) -> JointMove: ...
class JointSegment:
    target_deg: List[float]; speed_percent: float; cnt: int
    def __init__(self, target_deg: ArrayLike, speed_percent: float = 100.0, cnt: int = -1) -> None: ...
class JointPath:
    moves: List[JointMove]; start_times_s: List[float]; duration_s: float
    def at(self, t: float) -> JointSample: ...
def plan_joint_path(robot: Robot, start_deg: ArrayLike, segments: Sequence[JointSegment]) -> JointPath: ...
class CartesianMoveOptions:
    speed_mm_s: float; rotation_speed_deg_s: float; accel_mm_s2: float; rotation_accel_deg_s2: float
    dt_s: float; flange_T_tool: Pose; singularity: SingularityThresholds; check_joint_speed: bool
    def __init__(self, speed_mm_s: float = 100.0, rotation_speed_deg_s: float = 90.0, accel_mm_s2: float = 1000.0,
                 rotation_accel_deg_s2: float = 450.0, dt_s: float = 0.008, flange_T_tool: Pose = ...,
                 singularity: SingularityThresholds = ..., check_joint_speed: bool = True) -> None: ...
class PathSample:
    t_s: float; s: float; base_T_tool: Pose; q_deg: NDArray
class MoveProblem:
    code: str; index: int; t_s: float; s: float; base_T_tool: Pose; message: str
class CartesianMove:
    samples: List[PathSample]
    problem: Optional[MoveProblem]
    duration_s: float
    ok: bool
    joints: NDArray  # (N, 6)
    times: NDArray  # (N,)
    def require_ok(self) -> None: ...
def plan_linear_move(robot: Robot, start_deg: ArrayLike, base_T_tool_end: Pose,
                     options: CartesianMoveOptions = ...) -> CartesianMove: ...
class CircleArc:
    centre: NDArray; radius_mm: float; u: NDArray; v: NDArray; angle_via: float; angle_end: float
    def point(self, angle: float) -> NDArray: ...
def circle_through(p0: ArrayLike, p1: ArrayLike, p2: ArrayLike, min_distance_mm: float = 1e-3) -> CircleArc: ...
def plan_circular_move(robot: Robot, start_deg: ArrayLike, base_T_tool_via: Pose, base_T_tool_end: Pose,
                       options: CartesianMoveOptions = ...) -> CartesianMove: ...

# ---- registered by the core only when the application bindings do not (bind_core_late) -----------

class WarningKind:
    PoorCondition: WarningKind; LargeResidual: WarningKind; Outlier: WarningKind; NotPerpendicular: WarningKind
    RotatedDirectionPose: WarningKind; ExactFit: WarningKind; NotExcited: WarningKind; BeyondLimits: WarningKind
class Warning:
    kind: WarningKind
    message: str
class TransferMode:
    ShiftPoints: TransferMode
    RewriteFrames: TransferMode
class ToolTransfer:
    KeepToolValues: ToolTransfer
    UseTaughtTools: ToolTransfer
class RobotTool:
    utool: int
    flange_T_tool: Pose
    def __init__(self, utool: int, flange_T_tool: Pose) -> None: ...

# ---- fanuc/ (the submodule cellframe.fanuc, written as a namespace class for editors) -------------

class fanuc:
    """Submodule cellframe.fanuc: .LS programs (fanuc/ls.hpp, ls_edit.hpp, ls_representation.hpp)."""

    class Representation:
        Cartesian: fanuc.Representation
        Joint: fanuc.Representation
    class AxisUnit:
        Deg: fanuc.AxisUnit
        Mm: fanuc.AxisUnit
    class PositionGroup:
        group: int
        uframe: Optional[int]
        utool: Optional[int]
        representation: fanuc.Representation
        taught: bool
        config: Config
        has_config: bool
        config_text: str
        config_parsed: bool
        xyzwpr: Xyzwpr
        joints: List[float]
        extended_axes: List[float]
        pose: Pose
    class Position:
        number: int
        comment: Optional[str]
        groups: List[fanuc.PositionGroup]
        def group(self, gp: int = 1) -> Optional[fanuc.PositionGroup]: ...
    class FrameMismatch:
        instruction: int; point: int; group: int; uframe: bool; point_frame: int; active_frame: int
    class GroupSummary:
        group: int; cartesian: int; joint: int; untaught: int; frames: List[Tuple[int, int]]
    class ProgramSummary:
        positions: int; groups: List[fanuc.GroupSummary]; instructions: int; motions: int
        register_motions: int; palletizing_motions: int; offset_motions: int; tool_offset_motions: int
        vision_offset_motions: int; incremental_motions: int; unused_points: List[int]; undefined_points: List[int]
        frame_mismatches: List[fanuc.FrameMismatch]
    class Program:
        name: str
        subtype: str
        source_name: str
        source_path: str
        positions: List[fanuc.Position]
        point_numbers: List[int]
        instruction_count: int
        instructions: List[str]
        def position(self, number: int) -> fanuc.Position: ...
        def cartesian_point(self, number: int, group: int = 1) -> CartesianPoint: ...
        def joint_point(self, number: int, group: int = 1) -> JointPoint: ...
        def cartesian_arrays(self, group: int = 1,
                             uframe: Optional[int] = None) -> Tuple[npt.NDArray[np.int64], NDArray]: ...
        def summary(self) -> fanuc.ProgramSummary: ...
        def comment(self) -> Optional[str]: ...
        def attribute(self, canonical_key: str) -> Optional[str]: ...
        def to_ls_text(self) -> str: ...
        def copy(self) -> fanuc.Program: ...
    class WriteResult:
        written: str
        link: str
        replaced: bool
    class NumberRange:
        first: int
        last: int
        def __init__(self, first: int, last: int) -> None: ...
    class PointSelection:
        groups: List[int]
        uframe: Optional[int]
        utool: Optional[int]
        numbers: List[fanuc.NumberRange]
        include_incremental: bool
        include_prefixed_names: bool
        all_frames: bool
        def __init__(self, groups: Sequence[int] = ..., uframe: Optional[int] = None, utool: Optional[int] = None,
                     numbers: Union[None, str, int, Sequence[Union[int, str, Tuple[int, int], fanuc.NumberRange]]] = None,
                     include_incremental: bool = False, include_prefixed_names: bool = False,
                     all_frames: bool = False) -> None: ...
        def matches(self, position: fanuc.Position, group: fanuc.PositionGroup) -> bool: ...
        def filtered(self) -> bool: ...
    class FrameScope:
        Any: fanuc.FrameScope
        OneUframe: fanuc.FrameScope
        OneUtool: fanuc.FrameScope
    class EditStatus:
        Changed: fanuc.EditStatus; Unchanged: fanuc.EditStatus; Joint: fanuc.EditStatus
        Untaught: fanuc.EditStatus; NotSelected: fanuc.EditStatus; Incremental: fanuc.EditStatus
        PrefixedNames: fanuc.EditStatus; Unreachable: fanuc.EditStatus; JointLimit: fanuc.EditStatus
        Singular: fanuc.EditStatus; ConfigChanged: fanuc.EditStatus
    class EditEntry:
        point: int; group: int; status: fanuc.EditStatus; reason: str
        before: Optional[Xyzwpr]; after: Optional[Xyzwpr]
    class EditReport:
        entries: List[fanuc.EditEntry]
        changed: List[fanuc.EditEntry]
        def count(self, status: fanuc.EditStatus) -> int: ...
        def __len__(self) -> int: ...
    class AxisOffset:
        class Kind:
            Extended: fanuc.AxisOffset.Kind
            Joint: fanuc.AxisOffset.Kind
        group: int; kind: fanuc.AxisOffset.Kind; index: int; offset: float; unit: Optional[fanuc.AxisUnit]
        def __init__(self) -> None: ...
    class JointEditOptions:
        robot: Optional[Robot]; robot_group: int; frames: Optional[FrameTable]
        singularity: SingularityThresholds; skip_unsolved: bool; arm_base_fixed: bool
        axis_offsets: List[fanuc.AxisOffset]
        def __init__(self, robot: Optional[Robot] = None, robot_group: int = 1, frames: Optional[FrameTable] = None,
                     singularity: SingularityThresholds = ..., skip_unsolved: bool = False,
                     arm_base_fixed: bool = False, axis_offsets: Sequence[fanuc.AxisOffset] = ...) -> None: ...
    class JointEditEntry:
        point: int; group: int; status: fanuc.EditStatus; reason: str
        joints_before: List[float]; joints_after: List[float]
        extended_axes_before: List[float]; extended_axes_after: List[float]
        base_T_flange_before: Optional[Xyzwpr]; base_T_flange_after: Optional[Xyzwpr]
        config: Optional[Config]; config_after: Optional[Config]
    class AxisOffsetResult:
        offset: fanuc.AxisOffset; unit: Optional[fanuc.AxisUnit]; moved: int; points: List[int]
    class JointEditReport(EditReport):
        joints: List[fanuc.JointEditEntry]; axes: List[fanuc.AxisOffsetResult]
        uframes_used: List[int]; utools_used: List[int]
        def count_joints(self, status: fanuc.EditStatus) -> int: ...
    class UframeOffset:
        uframe: int
        offset: Pose
    class CellTransferEdit:
        report: fanuc.EditReport; frames_b: FrameTable; uframe_offsets: List[fanuc.UframeOffset]
    class CellTransferJointEdit:
        report: fanuc.JointEditReport; frames_b: FrameTable; uframe_offsets: List[fanuc.UframeOffset]
    class RepresentationOptions:
        robot_group: int; singularity: SingularityThresholds; skip_unsolved: bool; arm_base_fixed: bool
        def __init__(self, robot_group: int = 1, singularity: SingularityThresholds = ...,
                     skip_unsolved: bool = False, arm_base_fixed: bool = False) -> None: ...
    class ConvertedPoint:
        point: int; group: int; status: fanuc.EditStatus; reason: str; uframe: int; utool: int
        xyzwpr: Optional[Xyzwpr]; joints: List[float]; config: Optional[Config]; base_T_flange: Optional[Xyzwpr]
    class RepresentationReport(EditReport):
        points: List[fanuc.ConvertedPoint]; uframes_used: List[int]; utools_used: List[int]
        def count_points(self, status: fanuc.EditStatus) -> int: ...

    @staticmethod
    def parse_ls(text: Union[str, bytes], name_for_errors: str = "<text>") -> fanuc.Program: ...
    @staticmethod
    def read_ls(path: PathLike) -> fanuc.Program: ...
    @staticmethod
    def to_ls_text(program: fanuc.Program) -> str: ...
    @staticmethod
    def to_ls_bytes(program: fanuc.Program) -> bytes: ...
    @staticmethod
    def write_ls(program: fanuc.Program, path: PathLike, allow_overwrite_input: bool = False,
                 allow_overwrite_existing: bool = True, allow_replace_read_only: bool = False) -> fanuc.WriteResult: ...
    @staticmethod
    def format_ls_number(value: float) -> str: ...
    @staticmethod
    def parse_point_numbers(text: str) -> List[fanuc.NumberRange]: ...
    @staticmethod
    def check_selection(program: fanuc.Program, selection: Optional[fanuc.PointSelection] = None,
                        scope: fanuc.FrameScope = ...) -> None: ...
    @staticmethod
    def parse_axis_offset(text: str) -> fanuc.AxisOffset: ...
    @staticmethod
    def edit_points(program: fanuc.Program, selection: Optional[fanuc.PointSelection],
                    cartesian: Callable[[CartesianPoint], CartesianPoint],
                    joint: Optional[Callable[[JointPoint], JointPoint]] = None) -> fanuc.EditReport: ...
    @staticmethod
    def shift(program: fanuc.Program, offset: PoseLike, selection: Optional[fanuc.PointSelection] = None,
              options: Optional[fanuc.JointEditOptions] = None) -> fanuc.EditReport: ...
    @staticmethod
    def tool_shift(program: fanuc.Program, right: PoseLike, selection: Optional[fanuc.PointSelection] = None,
                   options: Optional[fanuc.JointEditOptions] = None) -> fanuc.EditReport: ...
    @staticmethod
    def reexpress(program: fanuc.Program, new_uframe: int, new_utool: int, frames: FrameTable,
                  selection: Optional[fanuc.PointSelection] = None) -> fanuc.EditReport: ...
    @staticmethod
    def transfer(program: fanuc.Program, frames_a: FrameTable, baseB_T_baseA: PoseLike, mode: TransferMode,
                 tools: ToolTransfer, robot_b_tools: Union[None, dict[int, PoseLike], Sequence[RobotTool]] = None,
                 selection: Optional[fanuc.PointSelection] = None,
                 options: Optional[fanuc.JointEditOptions] = None) -> fanuc.CellTransferEdit: ...
    @staticmethod
    def to_joint(program: fanuc.Program, robot: Robot, frames: FrameTable,
                 selection: Optional[fanuc.PointSelection] = None,
                 options: fanuc.RepresentationOptions = ...) -> fanuc.RepresentationReport: ...
    @staticmethod
    def to_cartesian(program: fanuc.Program, robot: Robot, frames: FrameTable,
                     selection: Optional[fanuc.PointSelection] = None,
                     options: fanuc.RepresentationOptions = ...) -> fanuc.RepresentationReport: ...

# ======================================================================================================
# ==== end of the core section; the application bindings (bind_apps*.cpp) append their section below ====
# ======================================================================================================

# ---- applications (src/python/bind_apps*.cpp): teaching, offsets, vision, cell transfer, workcell,
# calibration, compensation. Pose, Xyzwpr, Config, CartesianPoint, JointPoint, FrameTable,
# PositionRegister and Robot are declared in the core section.

import enum
from typing import overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

class AccuracyStats:
    """Error statistics of a model over measurements (mm)."""
    @property
    def error_mm(self) -> NDArray[np.float64]:
        """|predicted − measured| per pose"""
    @property
    def mean_mm(self) -> float: ...
    @property
    def rms_mm(self) -> float: ...
    @property
    def max_mm(self) -> float: ...

class AnchorFit:
    """The cable's fixed point found with the calibrated robot."""
    @property
    def base_p_anchor(self) -> NDArray[np.float64]: ...
    @property
    def length_offset_mm(self) -> float: ...
    @property
    def std_dev_mm(self) -> NDArray[np.float64]: ...
    @property
    def length_offset_std_mm(self) -> float: ...
    @property
    def residual_mm(self) -> NDArray[np.float64]: ...
    @property
    def rms_mm(self) -> float: ...
    @property
    def max_mm(self) -> float: ...

class Axis(enum.Enum):
    """A signed axis of a tag frame."""
    PlusX = 0
    MinusX = 1
    PlusY = 2
    MinusY = 3
    PlusZ = 4
    MinusZ = 5

class CalibratedRobot:
    """A robot with its identification."""
    def __init__(self, robot: Robot, calibration: Calibration) -> None: ...
    @property
    def robot(self) -> Robot: ...
    @property
    def calibration(self) -> Calibration: ...

class Calibration:
    """The identified robot: model, estimates with uncertainty, residuals and quality. .parameters is the list of every parameter of the error model (CalibrationParameter)."""
    @property
    def kind(self) -> MeasurementKind: ...
    @property
    def robot_name(self) -> str: ...
    @property
    def nominal_chain(self) -> DhChain:
        """DhChain, dh_chain_of(robot, Modified)"""
    @property
    def chain(self) -> DhChain:
        """the identified DhChain"""
    @property
    def device_T_base(self) -> Pose:
        """position devices: the identified device frame (device_T_base @ base_p == device_p)"""
    @property
    def flange_p_targets(self) -> NDArray[np.float64]:
        """identified targets on the flange (mm), numpy (T, 3)"""
    @property
    def base_p_anchor(self) -> NDArray[np.float64]:
        """cable: the fixed point in R (mm)"""
    @property
    def length_offset_mm(self) -> float:
        """cable: reading offset (mm)"""
    @property
    def parameters(self) -> list[CalibrationParameter]:
        """list of CalibrationParameter"""
    @property
    def estimated(self) -> list[int]:
        """indices into parameters, in the order of the covariance"""
    @property
    def covariance(self) -> NDArray[np.float64]:
        """covariance of the estimated parameters (mm, deg), numpy (L, L)"""
    @property
    def correlation(self) -> NDArray[np.float64]:
        """the covariance normalised to unit diagonal, numpy (L, L)"""
    @property
    def residuals(self) -> NDArray[np.float64]:
        """predicted − measured per pose (mm), numpy (N, 3); (ΔL, 0, 0) for lengths"""
    @property
    def residual_mm(self) -> NDArray[np.float64]:
        """|residual| per pose"""
    @property
    def mean_mm(self) -> float: ...
    @property
    def rms_mm(self) -> float: ...
    @property
    def max_mm(self) -> float: ...
    @property
    def sigma_mm(self) -> float:
        """noise per measured coordinate, sqrt(SSE / (m − L))"""
    @property
    def nominal(self) -> NominalFit:
        """NominalFit: the same data with nominal kinematics"""
    @property
    def observability(self) -> ObservabilityIndices: ...
    @property
    def iterations(self) -> int: ...
    @property
    def warnings(self) -> list[Warning]:
        """list of Warning (NotExcited, Outlier, BeyondLimits)"""
    def predict(self, joints_deg: ArrayLike, target: int = ...) -> NDArray[np.float64]:
        """Position of a target in the device frame predicted by the identified model (mm), for (6,) joints → (3,) or (N, 6) → (N, 3). Raises NonFinite, NotFound (target not calibrated)."""
    def predict_length(self, joints_deg: ArrayLike, target: int = ...) -> float | NDArray[np.float64]:
        """Cable reading predicted by the identified model (mm), (6,) → float or (N, 6) → (N,). Raises WrongKind for a position-device calibration."""
    def base_T_flange(self, joints_deg: ArrayLike) -> Pose:
        """The flange pose in R by the identified kinematics."""
    def base_p_target(self, joints_deg: ArrayLike, target: int = ...) -> NDArray[np.float64]:
        """A target's position in R by the identified model (mm), (6,) → (3,) or (N, 6) → (N, 3)."""
    def base_T_device(self) -> Pose:
        """device_T_base.inverse()"""
    def parameter(self, name: str) -> CalibrationParameter | None:
        """The parameter of this name, or None."""

class CalibrationOptions:
    """Options of calibrate(), as keywords: CalibrationOptions(min_poses=30, ...)."""
    def __init__(self, *, min_poses: int = ..., flange_p_target_guess: ArrayLike = ..., max_iterations: int = ..., identifiability_tolerance: float = ..., fail_on_not_excited: bool = ...) -> None: ...
    def __repr__(self) -> str: ...
    @property
    def min_poses(self) -> int:
        """fewer poses are refused (chapter: at least 30)"""
    @min_poses.setter
    def min_poses(self, value: int) -> None: ...
    @property
    def flange_p_target_guess(self) -> NDArray[np.float64]:
        """initial guesses of the targets on the flange (mm), (T, 3); missing ones start at the flange centre"""
    @flange_p_target_guess.setter
    def flange_p_target_guess(self, value: ArrayLike) -> None: ...
    @property
    def max_iterations(self) -> int: ...
    @max_iterations.setter
    def max_iterations(self, value: int) -> None: ...
    @property
    def identifiability_tolerance(self) -> float: ...
    @identifiability_tolerance.setter
    def identifiability_tolerance(self, value: float) -> None: ...
    @property
    def fail_on_not_excited(self) -> bool:
        """refuse (NotIdentifiable) instead of fixing a not-excited parameter at nominal"""
    @fail_on_not_excited.setter
    def fail_on_not_excited(self, value: bool) -> None: ...

class CalibrationParameter:
    """One parameter of the error model with its estimate (a record: name, value, std_dev (1σ), status, identified / identifiable flags)."""
    @property
    def name(self) -> str:
        """e.g. 'J2 a', 'J3 beta', 'device x', 'target z'"""
    @property
    def kind(self) -> ParameterKind: ...
    @property
    def joint(self) -> int:
        """1..6 for kinematic parameters, 0 otherwise"""
    @property
    def component(self) -> int:
        """0/1/2 for x/y/z (w/p/r) of frame parameters"""
    @property
    def target(self) -> int: ...
    @property
    def angle(self) -> bool:
        """True: degrees, False: mm"""
    @property
    def nominal(self) -> float: ...
    @property
    def value(self) -> float:
        """identified value (= nominal when not identified)"""
    @property
    def std_dev(self) -> float:
        """1σ; 0 when not identified"""
    @property
    def error(self) -> float:
        """value − nominal"""
    @property
    def status(self) -> ParameterStatus: ...
    @property
    def identified(self) -> bool:
        """True when estimated from the data"""
    @property
    def identifiable(self) -> bool:
        """False when no pose set can separate it from the others"""
    @property
    def reason(self) -> str:
        """why it was not identified (empty when identified)"""
    def __repr__(self) -> str: ...

class CameraSnap:
    """One snap: the flange pose when the picture was taken and the part found in Vis."""
    def __init__(self, base_T_flange: Pose, vis_T_obj: Pose) -> None: ...
    @property
    def base_T_flange(self) -> Pose: ...
    @base_T_flange.setter
    def base_T_flange(self, value: Pose) -> None: ...
    @property
    def vis_T_obj(self) -> Pose: ...
    @vis_T_obj.setter
    def vis_T_obj(self, value: Pose) -> None: ...

class CartesianOffsetMode(enum.Enum):
    """How a Cartesian offset register combines with a Cartesian point: Frame, P' = PR @ P ($OFFSET_CART = TRUE); Componentwise, x y z w p r added ($OFFSET_CART = FALSE)."""
    Frame = 0
    Componentwise = 1

class CellAlignment:
    """The fixture measured in both cells and the transform between the bases."""
    @property
    def baseB_T_baseA(self) -> Pose:
        """Eq. 22"""
    @property
    def fixture_in_a(self) -> FrameFit:
        """FrameFit, pose = baseA_T_fixture"""
    @property
    def fixture_in_b(self) -> FrameFit:
        """FrameFit, pose = baseB_T_fixture"""
    @property
    def sigma_mm(self) -> float:
        """measurement noise per coordinate from both fits (mm)"""
    def transfer_sigma_mm(self, baseA_p: ArrayLike, measurement_sigma_mm: float) -> float:
        """1σ (mm) of a point of cell A transferred to cell B caused by alignment noise of measurement_sigma_mm per coordinate. Raises NonFinite, InvalidArgument."""
    def rotation_sigma_deg(self, measurement_sigma_mm: float) -> float:
        """1σ (deg) of the rotation of baseB_T_baseA caused by alignment noise."""
    @property
    def fixture_centroid(self) -> NDArray[np.float64]: ...
    @property
    def rotation_information_inv(self) -> NDArray[np.float64]: ...
    @property
    def point_count(self) -> int: ...

class CellTransfer:
    """The converted program for cell B."""
    @property
    def points(self) -> list[CartesianPoint]:
        """list of CartesianPoint"""
    @property
    def frames(self) -> FrameTable:
        """the FrameTable cell B needs"""
    @property
    def shift_mm(self) -> NDArray[np.float64]:
        """how far each point's tool tip moved in its UF (mm)"""

class CompensatedPoint:
    """A compensated point."""
    @property
    def joints_deg(self) -> NDArray[np.float64]:
        """q*: the joints that put the identified robot's flange on the target"""
    @property
    def base_T_flange_filtered(self) -> Pose:
        """FK_nominal(q*): the Cartesian target to send to the controller"""
    @property
    def config(self) -> Config:
        """CONFIG of q*"""
    @property
    def within_limits(self) -> bool: ...
    @property
    def residual_mm(self) -> float: ...
    @property
    def residual_deg(self) -> float: ...
    @property
    def correction_mm(self) -> float:
        """|filtered − target| translation"""
    @property
    def correction_deg(self) -> float: ...
    @property
    def iterations(self) -> int: ...

class CompensationOptions:
    """Options of the compensation, as keywords."""
    def __init__(self, *, tolerance_mm: float = ..., tolerance_rad: float = ..., max_iterations: int = ...) -> None: ...
    def __repr__(self) -> str: ...
    @property
    def tolerance_mm(self) -> float: ...
    @tolerance_mm.setter
    def tolerance_mm(self, value: float) -> None: ...
    @property
    def tolerance_rad(self) -> float: ...
    @tolerance_rad.setter
    def tolerance_rad(self, value: float) -> None: ...
    @property
    def max_iterations(self) -> int: ...
    @max_iterations.setter
    def max_iterations(self, value: int) -> None: ...

class Device:
    """A device of the workcell: its name, its frame cell_T_device (B[i]), its geometry."""
    @property
    def name(self) -> str: ...
    @property
    def cell_T_device(self) -> Pose: ...
    @property
    def geometry(self) -> DeviceGeometry: ...

class DeviceCalibration:
    """Result of calibrating a fixture device's frame."""
    @property
    def device(self) -> str: ...
    @property
    def cell_T_device_before(self) -> Pose: ...
    @property
    def cell_T_device_after(self) -> Pose: ...
    @property
    def fit(self) -> FrameFit:
        """FrameFit, pose = base_T_device"""
    @property
    def moved_mm(self) -> float: ...
    @property
    def rotated_deg(self) -> float: ...

class DeviceGeometry:
    """Polygonal geometry of a device in its device frame: vertices (N, 3 mm) and faces as vertex indices, counter-clockwise seen from outside."""
    def __init__(self, vertices: ArrayLike | None = ..., faces: list[list[int]] = ...) -> None: ...
    @property
    def vertices(self) -> NDArray[np.float64]: ...
    @vertices.setter
    def vertices(self, value: ArrayLike) -> None: ...
    @property
    def faces(self) -> list[list[int]]: ...
    @faces.setter
    def faces(self, value: list[list[int]]) -> None: ...

class DhChain:
    """A serial chain of revolute joints: base_T_flange = base_T_chain · Π ^{i-1}T_i(θ_i) · last_T_flange; θ_i = direction·u_i + theta_offset_deg (u3 = J3 + J2 when coupled)."""
    def __init__(self) -> None: ...
    @property
    def convention(self) -> DhConvention: ...
    @convention.setter
    def convention(self, value: DhConvention) -> None: ...
    @property
    def joints(self) -> list[DhJoint]:
        """list of DhJoint (a copy: assign the whole list to change it)"""
    @joints.setter
    def joints(self, value: list[DhJoint]) -> None: ...
    @property
    def base_T_chain(self) -> Pose: ...
    @base_T_chain.setter
    def base_T_chain(self, value: Pose) -> None: ...
    @property
    def last_T_flange(self) -> Pose: ...
    @last_T_flange.setter
    def last_T_flange(self, value: Pose) -> None: ...
    @property
    def j2_j3_coupled(self) -> bool: ...
    @j2_j3_coupled.setter
    def j2_j3_coupled(self, value: bool) -> None: ...
    def forward(self, joints_deg: ArrayLike) -> Pose:
        """Forward kinematics (Eq. 4 with the joint parameters explicit): base_T_flange for joint values as the controller shows them. Raises SizeMismatch, InvalidArgument, NonFinite."""
    def link_frames(self, joints_deg: ArrayLike) -> list[Pose]:
        """Every frame base_T_link_i (i = 1..n), then base_T_flange."""

class DhConvention(enum.Enum):
    """Standard (DH 1955, Paul) or Modified (Craig 1986) DH."""
    Standard = 0
    Modified = 1

class DhJoint:
    """The parameters of one joint of a DH chain (mm, deg)."""
    def __init__(self, *, a_mm: float = ..., alpha_deg: float = ..., d_mm: float = ..., theta_offset_deg: float = ..., beta_deg: float = ..., direction: int = ...) -> None: ...
    def __repr__(self) -> str: ...
    @property
    def a_mm(self) -> float: ...
    @a_mm.setter
    def a_mm(self, value: float) -> None: ...
    @property
    def alpha_deg(self) -> float: ...
    @alpha_deg.setter
    def alpha_deg(self, value: float) -> None: ...
    @property
    def d_mm(self) -> float: ...
    @d_mm.setter
    def d_mm(self, value: float) -> None: ...
    @property
    def theta_offset_deg(self) -> float: ...
    @theta_offset_deg.setter
    def theta_offset_deg(self, value: float) -> None: ...
    @property
    def beta_deg(self) -> float:
        """Hayati's parallel-axis rotation about y"""
    @beta_deg.setter
    def beta_deg(self, value: float) -> None: ...
    @property
    def direction(self) -> int:
        """+1 or -1"""
    @direction.setter
    def direction(self, value: int) -> None: ...

class FindResult:
    """The result of one find: a status, and the part pose only when found (reading it from a failed find raises FindFailed: a failed find never yields a stale offset)."""
    @staticmethod
    def found(vis_T_obj: Pose, score: float = ...) -> FindResult:
        """A successful find with a score in [0, 100] %. Raises NonFinite, InvalidArgument."""
    @staticmethod
    def failed(status: FindStatus, reason: str) -> FindResult:
        """A failed find with the vision system's reason. Raises InvalidArgument for status Found."""
    @property
    def status(self) -> FindStatus: ...
    @property
    def is_found(self) -> bool: ...
    @property
    def score(self) -> float:
        """match score (%), 0 for a failed find"""
    @property
    def reason(self) -> str: ...
    @property
    def vis_T_obj(self) -> Pose:
        """the part found; raises cellframe.Error FindFailed when the find failed"""
    @property
    def register_value(self) -> int:
        """Table 6 indicator register: 1 found, 2 NotFound, 3 LowScore, 4 CameraError, 5 Timeout"""

class FindStatus(enum.Enum):
    """Outcome of a vision Snap & Find."""
    Found = 0
    NotFound = 1
    LowScore = 2
    CameraError = 3
    Timeout = 4

class FitFrameOptions:
    """Limits of fit_frame, as keywords: FitFrameOptions(min_spread_mm=1.0, residual_warn_mm=0.5). A limit of 0 switches the check off down to a hard floor."""
    def __init__(self, *, min_spread_mm: float = ..., residual_warn_mm: float = ...) -> None: ...
    def __repr__(self) -> str: ...
    @property
    def min_spread_mm(self) -> float:
        """each point set must spread at least this (rms, mm) about its centroid and off its best-fit line"""
    @min_spread_mm.setter
    def min_spread_mm(self, value: float) -> None: ...
    @property
    def residual_warn_mm(self) -> float:
        """a LargeResidual warning for a point whose residual exceeds this (mm)"""
    @residual_warn_mm.setter
    def residual_warn_mm(self, value: float) -> None: ...

class FrameFit:
    """Result of fit_frame: the best-fit rigid transform and its quality."""
    @property
    def pose(self) -> Pose:
        """measured_T_frame: measured ≈ pose @ frame_point"""
    @property
    def residuals(self) -> NDArray[np.float64]:
        """measured − pose @ frame per point, in the measured frame (mm), numpy (N, 3)"""
    @property
    def residual_mm(self) -> NDArray[np.float64]:
        """|residuals[i]| (mm), numpy (N,)"""
    @property
    def rms_mm(self) -> float:
        """sqrt(mean |r_i|²), mm"""
    @property
    def max_mm(self) -> float:
        """max |r_i|, mm"""
    @property
    def frame_spread_mm(self) -> NDArray[np.float64]:
        """rms extent of the frame points along their principal axes, largest first (mm)"""
    @property
    def warnings(self) -> list[Warning]:
        """list of Warning (LargeResidual)"""

class GridCalibration:
    """The pixel → vision frame mapping of a calibrated camera (plane homography), with its residual on each dot (mm)."""
    @property
    def vis_H_pixel(self) -> NDArray[np.float64]:
        """[x y 1] ∝ H @ [u v 1], numpy (3, 3)"""
    @property
    def residual_mm(self) -> NDArray[np.float64]:
        """|mapped pixel − position in Vis| per dot (mm)"""
    @property
    def rms_mm(self) -> float: ...
    @property
    def max_mm(self) -> float: ...
    @property
    def mm_per_pixel(self) -> float:
        """size of one pixel on the sheet at the dots' centroid"""
    @property
    def angles_reversed(self) -> bool:
        """True when image angles turn the opposite way to roll about Vis z"""
    @property
    def min_dot_weight(self) -> float: ...
    @property
    def warnings(self) -> list[Warning]: ...
    def to_vis(self, pixel: ArrayLike) -> NDArray[np.float64]:
        """The position in Vis (x, y mm) of a pixel (2,) or of pixels (N, 2). Raises NonFinite, OutOfRange (beyond the pixel limit or the horizon of the grid plane)."""
    def measure(self, find: PixelFind) -> Vision2d:
        """The Vision2d (x, y, roll) in Vis of a PixelFind. Raises as to_vis."""

class MeasurementKind(enum.Enum):
    """Which kind of device measured."""
    Position = 0
    CableLength = 1

class ModelChoice(enum.Enum):
    """Which model evaluate() uses."""
    Identified = 0
    Nominal = 1

class NominalFit:
    """The frames found with the NOMINAL kinematics: the accuracy before calibration."""
    @property
    def device_T_base(self) -> Pose: ...
    @property
    def flange_p_targets(self) -> NDArray[np.float64]: ...
    @property
    def base_p_anchor(self) -> NDArray[np.float64]: ...
    @property
    def length_offset_mm(self) -> float: ...
    @property
    def stats(self) -> AccuracyStats: ...

class ObservabilityIndex(enum.Enum):
    """Which observability index a pose selection maximises."""
    O1 = 0
    O2 = 1
    O3 = 2
    O4 = 3

class ObservabilityIndices:
    """Observability indices O1–O4 of a pose set (Sun & Hollerbach 2008)."""
    @property
    def o1(self) -> float:
        """(σ1…σL)^(1/L)/√m (Borm & Menq)"""
    @property
    def o2(self) -> float:
        """σL/σ1, inverse condition number"""
    @property
    def o3(self) -> float:
        """σL, smallest singular value"""
    @property
    def o4(self) -> float:
        """σL²/σ1, noise amplification index"""
    @property
    def singular_values(self) -> NDArray[np.float64]: ...
    @property
    def equations(self) -> int: ...

class ParameterKind(enum.Enum):
    """What a calibration parameter is."""
    LinkLength = 0
    LinkTwist = 1
    JointDistance = 2
    JointOffset = 3
    ParallelTwist = 4
    DeviceTranslation = 5
    DeviceRotation = 6
    AnchorPosition = 7
    LengthOffset = 8
    TargetPosition = 9

class ParameterStatus(enum.Enum):
    """Whether a parameter was estimated."""
    Identified = 0
    Unidentifiable = 1
    NotExcited = 2

class PixelFind:
    """A pattern found in the image: origin (u, v pixels) and the direction of its x axis, angle_deg from +u towards +v."""
    def __init__(self, u: float = ..., v: float = ..., angle_deg: float = ...) -> None: ...
    @property
    def u(self) -> float: ...
    @u.setter
    def u(self, value: float) -> None: ...
    @property
    def v(self) -> float: ...
    @v.setter
    def v(self, value: float) -> None: ...
    @property
    def angle_deg(self) -> float: ...
    @angle_deg.setter
    def angle_deg(self, value: float) -> None: ...

class PosePlan:
    """A chosen set of calibration poses."""
    @property
    def selected(self) -> list[int]:
        """indices into the candidates, in the order chosen"""
    @property
    def indices(self) -> ObservabilityIndices:
        """ObservabilityIndices of the selected set"""
    @property
    def index_history(self) -> NDArray[np.float64]: ...
    @property
    def unidentifiable(self) -> list[str]: ...
    @property
    def not_excited(self) -> list[str]: ...
    @property
    def warnings(self) -> list[Warning]: ...

class PoseSelectionOptions:
    """Options of the pose planning functions, as keywords."""
    def __init__(self, *, kind: MeasurementKind = ..., index: ObservabilityIndex = ..., flange_p_target: ArrayLike = ..., base_p_anchor: ArrayLike = ..., identifiability_tolerance: float = ...) -> None: ...
    def __repr__(self) -> str: ...
    @property
    def kind(self) -> MeasurementKind: ...
    @kind.setter
    def kind(self, value: MeasurementKind) -> None: ...
    @property
    def index(self) -> ObservabilityIndex: ...
    @index.setter
    def index(self, value: ObservabilityIndex) -> None: ...
    @property
    def flange_p_target(self) -> NDArray[np.float64]:
        """where the target will be on the flange (mm)"""
    @flange_p_target.setter
    def flange_p_target(self, value: ArrayLike) -> None: ...
    @property
    def base_p_anchor(self) -> NDArray[np.float64] | None:
        """cable devices: where the fixed point will be in R (mm); required for CableLength"""
    @base_p_anchor.setter
    def base_p_anchor(self, value: ArrayLike) -> None: ...
    @property
    def identifiability_tolerance(self) -> float: ...
    @identifiability_tolerance.setter
    def identifiability_tolerance(self, value: float) -> None: ...

class RobotTool:
    """A tool frame as taught on robot B for tool number utool."""
    def __init__(self, utool: int, flange_T_tool: Pose) -> None: ...
    @property
    def utool(self) -> int: ...
    @utool.setter
    def utool(self, value: int) -> None: ...
    @property
    def flange_T_tool(self) -> Pose: ...
    @flange_T_tool.setter
    def flange_T_tool(self, value: Pose) -> None: ...

class RobotToolCalibration:
    """Result of calibrating the robot device's tool."""
    @property
    def utool(self) -> int: ...
    @property
    def flange_T_tool_before(self) -> Pose: ...
    @property
    def flange_T_tool_after(self) -> Pose: ...
    @property
    def fit(self) -> ToolFit:
        """ToolFit of the three-point method"""
    @property
    def moved_mm(self) -> float: ...

class RobotTransfer:
    """A program converted for robot B."""
    @property
    def points(self) -> list[CartesianPoint]: ...
    @property
    def joints(self) -> list[JointPoint]: ...
    @property
    def frames(self) -> FrameTable: ...
    @property
    def compensation(self) -> list[CompensatedPoint]: ...
    @property
    def shift_mm(self) -> NDArray[np.float64]: ...

class RobotTransferOptions:
    """Options of transfer_to_robot, as keywords."""
    def __init__(self, *, mode: TransferMode = ..., tools: ToolTransfer = ..., robot_b_tools: list[RobotTool] = ..., compensation: CompensationOptions = ...) -> None: ...
    def __repr__(self) -> str: ...
    @property
    def mode(self) -> TransferMode: ...
    @mode.setter
    def mode(self, value: TransferMode) -> None: ...
    @property
    def tools(self) -> ToolTransfer: ...
    @tools.setter
    def tools(self, value: ToolTransfer) -> None: ...
    @property
    def robot_b_tools(self) -> list[RobotTool]: ...
    @robot_b_tools.setter
    def robot_b_tools(self, value: list[RobotTool]) -> None: ...
    @property
    def compensation(self) -> CompensationOptions: ...
    @compensation.setter
    def compensation(self, value: CompensationOptions) -> None: ...

class SixPointMethod(enum.Enum):
    """Which second direction the six-point method teaches after +X (pendant: Six Point (XZ) / (XY))."""
    XZ = 0
    XY = 1

class Tag:
    """A tag point: a frame attached to a device, device_T_tag (B[i] T Tag[n])."""
    @property
    def name(self) -> str: ...
    @property
    def device_T_tag(self) -> Pose: ...

class TagPath:
    """A tag path attached to one device, its tags in order."""
    @property
    def name(self) -> str: ...
    @property
    def device(self) -> str: ...
    @property
    def tags(self) -> list[Tag]: ...

class TagTouch:
    """A real robot point uploaded for a tag (path, tag, robot_point)."""
    def __init__(self, path: str, tag: str, robot_point: CartesianPoint) -> None: ...
    @property
    def path(self) -> str: ...
    @path.setter
    def path(self, value: str) -> None: ...
    @property
    def tag(self) -> str: ...
    @tag.setter
    def tag(self, value: str) -> None: ...
    @property
    def robot_point(self) -> CartesianPoint: ...
    @robot_point.setter
    def robot_point(self, value: CartesianPoint) -> None: ...

class TeachTolerances:
    """Limits of the teaching functions, as keywords: TeachTolerances(min_rotation_deg=30, ...). A limit of 0 switches the check off down to a hard floor."""
    def __init__(self, *, min_rotation_deg: float = ..., min_axis_spread_deg: float = ..., condition_warn: float = ..., residual_warn_mm: float = ..., outlier_probability: float = ..., outlier_min_mm: float = ..., min_move_mm: float = ..., min_direction_angle_deg: float = ..., perpendicular_warn_deg: float = ..., translation_only_warn_deg: float = ...) -> None: ...
    def __repr__(self) -> str: ...
    @property
    def min_rotation_deg(self) -> float:
        """touches: the largest relative rotation between two touch poses must reach this (deg)"""
    @min_rotation_deg.setter
    def min_rotation_deg(self, value: float) -> None: ...
    @property
    def min_axis_spread_deg(self) -> float:
        """touches: rotation spread perpendicular to the weakest direction must reach this (deg)"""
    @min_axis_spread_deg.setter
    def min_axis_spread_deg(self, value: float) -> None: ...
    @property
    def condition_warn(self) -> float:
        """touches: PoorCondition warning above this condition number of the TCP design"""
    @condition_warn.setter
    def condition_warn(self, value: float) -> None: ...
    @property
    def residual_warn_mm(self) -> float:
        """LargeResidual warning for a touch or point missing by more than this (mm)"""
    @residual_warn_mm.setter
    def residual_warn_mm(self, value: float) -> None: ...
    @property
    def outlier_probability(self) -> float:
        """touches (N ≥ 4): leave-one-out F-test probability below which a touch is an outlier"""
    @outlier_probability.setter
    def outlier_probability(self, value: float) -> None: ...
    @property
    def outlier_min_mm(self) -> float:
        """touches: the leave-one-out prediction error must also exceed this (mm) for an outlier flag"""
    @outlier_min_mm.setter
    def outlier_min_mm(self, value: float) -> None: ...
    @property
    def min_move_mm(self) -> float:
        """taught points: the smallest distance between two points that define a direction (mm)"""
    @min_move_mm.setter
    def min_move_mm(self, value: float) -> None: ...
    @property
    def min_direction_angle_deg(self) -> float:
        """taught points: the smallest angle between the two taught directions (deg)"""
    @min_direction_angle_deg.setter
    def min_direction_angle_deg(self, value: float) -> None: ...
    @property
    def perpendicular_warn_deg(self) -> float:
        """taught points: NotPerpendicular warning beyond this deviation from 90° (deg)"""
    @perpendicular_warn_deg.setter
    def perpendicular_warn_deg(self, value: float) -> None: ...
    @property
    def translation_only_warn_deg(self) -> float:
        """six-point: RotatedDirectionPose warning above this rotation of a direction pose (deg)"""
    @translation_only_warn_deg.setter
    def translation_only_warn_deg(self, value: float) -> None: ...

class ToolFit:
    """Result of a TCP (UTOOL) fit from touches of one reference point: the tool frame, the reference point, residuals per touch, rms/max, σ, covariances, observability and warnings."""
    @property
    def flange_T_tool(self) -> Pose:
        """the taught tool frame (three-/N-point: identity rotation; six-point: taught orientation)"""
    @property
    def tcp_mm(self) -> NDArray[np.float64]:
        """the TCP, flange_T_tool.translation (mm), numpy (3,)"""
    @property
    def base_p_reference(self) -> NDArray[np.float64]:
        """the touched reference point in R (mm)"""
    @property
    def touches(self) -> list[TouchResidual]:
        """list of TouchResidual, in input order"""
    @property
    def residual_mm(self) -> NDArray[np.float64]:
        """|residual| per touch (mm), numpy (N,)"""
    @property
    def residuals(self) -> NDArray[np.float64]:
        """tool tip minus reference point per touch, in R (mm), numpy (N, 3)"""
    @property
    def rms_mm(self) -> float:
        """sqrt(mean |r_i|²) over the touches, mm"""
    @property
    def max_mm(self) -> float:
        """max |r_i|, mm"""
    @property
    def sigma_mm(self) -> float:
        """estimated noise per coordinate, sqrt(Σ|r_i|² / dof), mm"""
    @property
    def dof(self) -> int:
        """degrees of freedom of the residuals, 3N − 6"""
    @property
    def tcp_covariance_mm2(self) -> NDArray[np.float64]:
        """covariance of the TCP (flange frame, mm²), numpy (3, 3)"""
    @property
    def tcp_sigma_mm(self) -> NDArray[np.float64]:
        """1σ of the TCP along the flange x, y, z (mm)"""
    @property
    def reference_covariance_mm2(self) -> NDArray[np.float64]:
        """covariance of the reference point (R, mm²), numpy (3, 3)"""
    @property
    def reference_sigma_mm(self) -> NDArray[np.float64]:
        """1σ of the reference point along R's x, y, z (mm)"""
    @property
    def condition_number(self) -> float:
        """condition number of the TCP design"""
    @property
    def max_relative_rotation_deg(self) -> float:
        """largest relative rotation between two touches (deg)"""
    @property
    def weakest_rotation_deg(self) -> float:
        """rotation spread about the best-determined axes for the weakest TCP direction (deg)"""
    @property
    def weakest_axis_flange(self) -> NDArray[np.float64]:
        """the weakest-determined TCP direction, a unit vector in the flange frame"""
    @property
    def orientation(self) -> ToolOrientationFit | None:
        """ToolOrientationFit (six-point only), else None"""
    @property
    def warnings(self) -> list[Warning]:
        """list of Warning (PoorCondition, LargeResidual, Outlier, ...)"""

class ToolOrientationFit:
    """Orientation part of a six-point tool fit."""
    @property
    def method(self) -> SixPointMethod: ...
    @property
    def direction_angle_deg(self) -> float:
        """angle between the taught +X and second directions (deg)"""
    @property
    def x_move_mm(self) -> float:
        """tool-tip distance orient origin → +X point (mm)"""
    @property
    def second_move_mm(self) -> float:
        """tool-tip distance orient origin → +Z (XZ) or +Y (XY) point (mm)"""
    @property
    def base_p_orient_origin(self) -> NDArray[np.float64]: ...
    @property
    def base_p_x_point(self) -> NDArray[np.float64]: ...
    @property
    def base_p_second_point(self) -> NDArray[np.float64]: ...

class ToolTransfer(enum.Enum):
    """Where the tool difference between the two robots goes."""
    KeepToolValues = 0
    UseTaughtTools = 1

class TouchResidual:
    """Fit quality of one touch of a TCP fit."""
    @property
    def base_r_mm(self) -> NDArray[np.float64]:
        """tool tip minus reference point at this touch, in R (mm)"""
    @property
    def residual_mm(self) -> float:
        """|base_r_mm|, mm"""
    @property
    def deleted_residual_mm(self) -> float | None:
        """leave-one-out prediction error (mm); None with fewer than 4 touches or an essential touch"""
    @property
    def loo_f_statistic(self) -> float | None:
        """leave-one-out F statistic with (3, 3N−9) degrees of freedom, or None"""
    @property
    def outlier(self) -> bool:
        """True when the leave-one-out test rejects this touch"""

class TransferMode(enum.Enum):
    """How the converted points relate to cell B's user frames."""
    ShiftPoints = 0
    RewriteFrames = 1

class UserFrameFit:
    """Result of a user-frame (UFRAME) teach from three or four points."""
    @property
    def base_T_uf(self) -> Pose:
        """the taught user frame in R"""
    @property
    def xy_angle_deg(self) -> float:
        """angle between the taught X and Y directions before orthogonalisation (deg)"""
    @property
    def x_distance_mm(self) -> float:
        """orient origin → +X point (mm)"""
    @property
    def y_distance_mm(self) -> float:
        """orient origin → +Y point (mm)"""
    @property
    def origin_height_mm(self) -> float:
        """four-point: signed distance of the system origin from the taught plane along +Z (mm)"""
    @property
    def origin_shift_mm(self) -> float:
        """four-point: distance orient origin → system origin (mm)"""
    @property
    def warnings(self) -> list[Warning]:
        """list of Warning (NotPerpendicular)"""

class Vision2d:
    """A 2D vision measurement in the vision frame Vis: x, y (mm), roll (deg about Vis z)."""
    def __init__(self, x: float = ..., y: float = ..., roll: float = ...) -> None: ...
    @property
    def x(self) -> float:
        """mm"""
    @x.setter
    def x(self, value: float) -> None: ...
    @property
    def y(self) -> float:
        """mm"""
    @y.setter
    def y(self, value: float) -> None: ...
    @property
    def roll(self) -> float:
        """deg, about the Vis z axis"""
    @roll.setter
    def roll(self, value: float) -> None: ...
    def __repr__(self) -> str: ...

class VisionFrameCheck:
    """How far the vision frame lies from UF_cal (§3.2)."""
    @property
    def ufcal_T_vis(self) -> Pose: ...
    @property
    def origin_offset_mm(self) -> float: ...
    @property
    def angle_deg(self) -> float: ...
    @property
    def in_plane_x_mm(self) -> float: ...
    @property
    def in_plane_y_mm(self) -> float: ...
    @property
    def height_mm(self) -> float: ...
    @property
    def in_plane_rotation_deg(self) -> float: ...
    @property
    def tilt_deg(self) -> float: ...
    @property
    def fit(self) -> FrameFit:
        """FrameFit with pose = base_T_vis"""

class Warning:
    """A non-fatal finding of a fit, a calibration or a plan, as data: .kind (WarningKind) and .message, a sentence with what was found, the limit and what to do."""
    @property
    def kind(self) -> WarningKind: ...
    @property
    def message(self) -> str: ...
    def __eq__(self, other: object) -> bool: ...
    def __str__(self) -> str: ...
    def __repr__(self) -> str: ...

class WarningKind(enum.Enum):
    """What kind of non-fatal finding a Warning reports."""
    PoorCondition = 0
    LargeResidual = 1
    Outlier = 2
    NotPerpendicular = 3
    RotatedDirectionPose = 4
    ExactFit = 5
    NotExcited = 6
    BeyondLimits = 7

class Workcell:
    """A simulated workcell (§4): the robot device (base R at cell_T_base, its controller's FrameTable), other devices and tag paths. Lookups that find nothing raise NotFound, names used twice Duplicate. Getters return copies."""
    def __init__(self, robot_name: str, cell_T_base: Pose, frames: FrameTable = ...) -> None: ...
    def add_device(self, name: str, cell_T_device: Pose, geometry: DeviceGeometry = ...) -> Device:
        """Adds a device with its frame at cell_T_device; returns a copy of it. Raises InvalidArgument, Duplicate."""
    def device(self, name: str) -> Device:
        """The device name (a copy). Raises NotFound."""
    def set_device_pose(self, name: str, cell_T_device: Pose) -> None:
        """Moves a device; its tags follow. Raises NotFound."""
    @property
    def devices(self) -> list[Device]:
        """all devices, the robot device first (copies)"""
    @property
    def robot(self) -> Device:
        """the robot device (a copy); its frame is the robot's base R"""
    @property
    def robot_frames(self) -> FrameTable:
        """the simulated controller's FrameTable (a copy; assign a whole table to change it)"""
    @robot_frames.setter
    def robot_frames(self, value: FrameTable) -> None: ...
    def base_T_device(self, name: str) -> Pose:
        """base_T_device = cell_T_base.inverse() @ cell_T_device. Raises NotFound."""
    def add_path(self, name: str, device: str) -> TagPath:
        """Step 1: a tag path attached to a device. Raises InvalidArgument, NotFound, Duplicate."""
    def add_tag(self, path: str, name: str, device_T_tag: Pose) -> None:
        """Step 2: appends a tag with its pose in the path's device frame. Raises NotFound, InvalidArgument, Duplicate."""
    def set_tag_pose(self, path: str, tag: str, device_T_tag: Pose) -> None:
        """Step 3: sets a tag's pose in its device frame. Raises NotFound."""
    def path(self, name: str) -> TagPath:
        """The path (a copy). Raises NotFound."""
    def tag(self, path: str, tag: str) -> Tag:
        """The tag (a copy). Raises NotFound."""
    def base_T_tag(self, path: str, tag: str) -> Pose:
        """A tag in the robot's base frame R: base_T_device @ device_T_tag. Raises NotFound."""

def align_cells(fixture_points: ArrayLike, baseA_points: ArrayLike, baseB_points: ArrayLike, options: FitFrameOptions = ...) -> CellAlignment:
    """Measures the common fixture in both cells (points (N, 3) mm: on the fixture drawing, measured in base A, measured in base B) and returns a CellAlignment with baseB_T_baseA (Eq. 22). Raises SizeMismatch, TooFewInputs, NonFinite, CoincidentPoints, CollinearPoints, InvalidArgument."""

@overload
def apply_offset(point: CartesianPoint, pr: PositionRegister, mode: CartesianOffsetMode) -> CartesianPoint: ...
@overload
def apply_offset(point: JointPoint, pr: PositionRegister) -> JointPoint: ...

def apply_offset_condition(point: CartesianPoint, pr: PositionRegister, condition_uframe: int, frames: FrameTable, mode: CartesianOffsetMode) -> CartesianPoint:
    """OFFSET CONDITION PR[x], UFRAME[j] then Offset on a point of UF i: the offset expressed in UF j. Raises OutOfRange, WrongKind, SizeMismatch."""

def apply_tool_offset(point: CartesianPoint, pr: PositionRegister) -> CartesianPoint:
    """Tool_Offset,PR[x] (Table 3): uf_T_tool' = uf_T_tool @ PR; the register's extended axes added. Raises WrongKind for a joint register, SizeMismatch for mismatched extended axes."""

def apply_tool_offset_condition(point: CartesianPoint, pr: PositionRegister, condition_utool: int, frames: FrameTable) -> CartesianPoint:
    """TOOL_OFFSET_CONDITION PR[x], UTOOL[k] then Tool_offset on a point taught with UT j: the shift expressed in tool frame k. Raises OutOfRange, WrongKind, SizeMismatch."""

def apply_vision_offset(vis_T_obj_ref: Pose, find: FindResult, ufcal: int, points: list[CartesianPoint], frames: FrameTable) -> list[CartesianPoint]:
    """Table 6 as a whole for a fixed camera: the find's offset applied as OFFSET CONDITION PR[x], UFRAME[ufcal] to every point, whatever its UF. Raises FindFailed before shifting anything, OutOfRange."""

def calibrate(robot: Robot, joints_deg: ArrayLike, *, device_p: ArrayLike | None = ..., lengths_mm: ArrayLike | None = ..., targets: ArrayLike | None = ..., options: CalibrationOptions = ...) -> Calibration:
    """Identifies the robot (chapter §5 steps 1–3) from measured poses: joints_deg (N, 6) as the controller shows them, and either device_p (N, 3), the target measured by a 3D device (tracker, camera) in its frame, or lengths_mm (N,), cable readings (DynaCal). targets (N,) numbers the target of each measurement (default all 0). Levenberg–Marquardt from the nominal model over the identifiable parameters. Returns a Calibration. Raises cellframe.Error: Ambiguous (both or neither measurement kind), SizeMismatch, TooFewInputs (< options.min_poses), NonFinite, InvalidArgument, NotIdentifiable, NotConverged."""

def calibrate_device_frame(cell: Workcell, touches: list[TagTouch], real_frames: FrameTable, options: FitFrameOptions = ...) -> DeviceCalibration:
    """Calibrates the frame of the fixture device carrying the touched tags (§4.2): the device moves in `cell` (its tags follow). Raises TooFewInputs (< 3 tags), NotFound, InvalidArgument, OutOfRange, and as fit_frame."""

def calibrate_grid(pixels: ArrayLike, vis_p: ArrayLike) -> GridCalibration:
    """Grid calibration (Fig. 5): the homography mapping pixels (N, 2: u right, v down) onto the grid sheet (the vision frame Vis, vis_p (N, 2) in mm), normalised DLT (Hartley & Zisserman Alg. 4.2). Returns a GridCalibration. Raises TooFewInputs (< 4 dots), NonFinite, OutOfRange, CoincidentPoints, CollinearPoints, InvalidArgument, SizeMismatch."""

@overload
def calibrate_robot_tool(cell: Workcell, utool: int, t1: Pose, t2: Pose, t3: Pose, tolerances: TeachTolerances = ...) -> RobotToolCalibration: ...
@overload
def calibrate_robot_tool(cell: Workcell, utool: int, p1: CartesianPoint, p2: CartesianPoint, p3: CartesianPoint, real_frames: FrameTable, tolerances: TeachTolerances = ...) -> RobotToolCalibration: ...

def camera_on_flange(base_T_flange_at_calibration: Pose, base_T_ufcal: Pose) -> Pose:
    """Where the vision frame sits on the flange (Eq. 18): flange_T_vis = base_T_flange_at_calibration.inverse() @ base_T_ufcal."""

def cell_base_transform(baseA_T_fixture: Pose, baseB_T_fixture: Pose) -> Pose:
    """The transform between the robot bases of two cells sharing a fixture (Eq. 22): baseB_T_baseA = baseB_T_fixture @ baseA_T_fixture.inverse()."""

def cell_frame_offset(baseA_T_uf: Pose, baseB_T_baseA: Pose) -> Pose:
    """The offset of a user frame between the cells (Eq. 24 under Eq. 23): Oc = baseA_T_uf.inverse() @ baseB_T_baseA @ baseA_T_uf; P_B = Oc @ P_A with the same UF values."""

def check_vision_frame(base_T_ufcal: Pose, vis_p: ArrayLike, base_p: ArrayLike, options: FitFrameOptions = ...) -> VisionFrameCheck:
    """Where the vision frame (the grid sheet) lies relative to UF_cal taught on the same grid: touched dots, their sheet positions vis_p (N, 2, mm) and the pointer tip base_p (N, 3, mm in R). Returns a VisionFrameCheck. Raises as fit_frame, and SizeMismatch."""

def compensate(calibration: Calibration, robot: Robot, base_T_flange: Pose, config: Config, options: CompensationOptions = ...) -> CompensatedPoint:
    """Compensates one flange target (in R, mm) for the identified robot: Newton on the identified model seeded by the nominal IK in config. Raises Unreachable, JointLimit, NotConverged."""

def compensate_nearest(calibration: Calibration, robot: Robot, base_T_flange: Pose, seed_deg: ArrayLike, options: CompensationOptions = ...) -> CompensatedPoint:
    """As compensate, seeded by the nominal solution nearest to seed_deg (6 joints, deg)."""

def compensate_points(calibration: Calibration, robot: Robot, points: list[CartesianPoint], frames: FrameTable, options: CompensationOptions = ...) -> list[CompensatedPoint]:
    """Compensates Cartesian program points (each flange target flange_in_base(point, frames), in its CONFIG): a list of CompensatedPoint. Raises as compensate (naming the point), OutOfRange."""

def compensate_program(calibration: Calibration, robot: Robot, points: list[CartesianPoint], frames: FrameTable, options: CompensationOptions = ...) -> list[CartesianPoint]:
    """The compensated program as Cartesian points for the controller (each re-expressed in its own UF/UT with the CONFIG of q*). Raises as compensate_points."""

def compensate_program_joints(calibration: Calibration, robot: Robot, points: list[CartesianPoint], frames: FrameTable, options: CompensationOptions = ...) -> list[JointPoint]:
    """The compensated program as joint points q*. Raises as compensate_points."""

def convert_frame(point: CartesianPoint, uf_T_uf_moved: Pose, new_uframe: int, frames: FrameTable) -> CartesianPoint:
    """The frame offset as a system utility (Eq. 14): the shifted pose in R kept and re-expressed in UF new_uframe. Raises OutOfRange for frame numbers outside the table."""

def convert_tool(point: CartesianPoint, flange_T_flange_moved: Pose, new_utool: int, frames: FrameTable) -> CartesianPoint:
    """The tool-offset utility (Eq. 10): the point rewritten for UT new_utool with the flange moved by D (tool_offset). CONFIG, extended axes and comment kept. Raises cellframe.Error OutOfRange for frame numbers outside the table, NonFinite for non-finite extended axes."""

def dh_chain_of(robot: Robot, convention: DhConvention = ...) -> DhChain:
    """The DH chain of a robot (same arm, joint conventions and base frame)."""

def evaluate(calibration: Calibration, joints_deg: ArrayLike, *, device_p: ArrayLike | None = ..., lengths_mm: ArrayLike | None = ..., targets: ArrayLike | None = ..., model: ModelChoice = ...) -> AccuracyStats:
    """Errors of the identified (or nominal) model on measurements, e.g. validation poses (mm): AccuracyStats. Raises WrongKind (other kind of device than the calibration), NotFound, NonFinite, Ambiguous, SizeMismatch."""

@overload
def export_tags(cell: Workcell, path: str, uframe: int, utool: int, tip_utool: int, config: Config = ...) -> list[CartesianPoint]: ...
@overload
def export_tags(cell: Workcell, path: str, uframe: int, utool: int, config: Config = ...) -> list[CartesianPoint]: ...

def express_offset(a_T_a_moved: Pose, base_T_a: Pose, base_T_b: Pose) -> Pose:
    """An offset expressed in frame a re-expressed in frame b: b_T_a @ a_T_a' @ a_T_b (the same motion in R)."""

def fit_frame(frame_points: ArrayLike, measured_points: ArrayLike, options: FitFrameOptions = ...) -> FrameFit:
    """Best-fit rigid transform measured_T_frame between corresponding point sets, (N, 3) arrays in mm: frame_points known in the frame (fixture features, calibration points), measured_points the same features measured in another frame (e.g. R). Minimises Σ|measured_i − (R·frame_i + t)|² (Kabsch/Umeyama, no scale, never a reflection). Returns a FrameFit (pose, residuals, rms_mm, max_mm, frame_spread_mm, warnings). Raises cellframe.Error: SizeMismatch (sets of different sizes or shapes), TooFewInputs (< 3 points), NonFinite, OutOfRange (beyond 1 km), CoincidentPoints, CollinearPoints (either set), InvalidArgument (bad options)."""

@overload
def fixed_camera_offset(vis_T_obj_ref: Pose, vis_T_obj_found: Pose) -> Pose: ...
@overload
def fixed_camera_offset(vis_T_obj_ref: Pose, vis_T_obj_found: Pose, base_T_ufcal: Pose, base_T_uf: Pose) -> Pose: ...

def frame_offset(base_T_uf_old: Pose, base_T_uf_new: Pose) -> Pose:
    """The frame offset O = uf_T_uf' of a moved fixture (Eq. 14–15): O = old.inverse() @ new, so base_T_uf_old @ O @ P == base_T_uf_new @ P."""

def gripper_camera_offset(base_T_vis: Pose, ref: CameraSnap, found: CameraSnap, flange_T_tool: Pose) -> Pose:
    """The part located in the gripper by a fixed camera (base_T_vis): the shift S in the tool frame for Tool_Offset,PR[x]; every point P taught for the reference grip, shifted to P @ S, puts the found part where the reference part was put."""

def locate_anchor(calibration: Calibration, joints_deg: ArrayLike, lengths_mm: ArrayLike, targets: ArrayLike | None = ..., length_offset_mm: float | None = ...) -> AnchorFit:
    """Locates the cable device's fixed point in R from cable readings with the calibrated robot (length offset fitted unless given). Raises TooFewInputs, NotIdentifiable, NonFinite, NotFound, SizeMismatch."""

def locate_fixture(fixture_p_alignment: ArrayLike, base_p_alignment: ArrayLike) -> FrameFit:
    """A fixture frame from its alignment points (on the drawing, measured in R; (N, 3) mm): FrameFit with pose = base_T_fixture. Raises as fit_frame."""

def mobile_camera_offset(flange_T_vis: Pose, ref: CameraSnap, found: CameraSnap, base_T_uf: Pose) -> Pose:
    """The vision offset of a camera on the flange for points taught in base_T_uf: the part's motion from the reference snap to the found snap (each at any robot pose) expressed in that frame (Eq. 19–20 generalised)."""

def object_in_base(flange_T_vis: Pose, snap: CameraSnap) -> Pose:
    """The part in R seen by a camera on the flange: snap.base_T_flange @ flange_T_vis @ snap.vis_T_obj."""

def observability(robot: Robot, poses: ArrayLike, options: PoseSelectionOptions = ...) -> ObservabilityIndices:
    """Observability indices of a pose set (N, 6 joints in deg) for the structurally identifiable parameters. Raises InvalidArgument (cable plan without base_p_anchor), NonFinite, TooFewInputs."""

def plan_calibration_poses(robot: Robot, candidates: ArrayLike, count: int, options: PoseSelectionOptions = ...) -> PosePlan:
    """Chooses count calibration poses from candidate joint sets (N, 6 deg) that excite every identifiable parameter (greedy log det, then the chosen index). Raises InvalidArgument, TooFewInputs, NotIdentifiable, NonFinite."""

def realized_point(robot: CalibratedRobot, point: CartesianPoint, frames: FrameTable) -> CartesianPoint:
    """What a Cartesian point really does on a calibrated robot: nominal IK, then the identified model's flange pose, in the point's UF/UT."""

def shift_point(point: CartesianPoint, uf_T_uf_moved: Pose) -> CartesianPoint:
    """The frame offset as a program instruction (Eq. 15, Offset): P' = O @ P, same UF/UT, CONFIG, extended axes and comment."""

def shift_points(points: list[CartesianPoint], uf_T_uf_moved: Pose) -> list[CartesianPoint]:
    """shift_point for each point of a list."""

def snap_edge_midpoint(geometry: DeviceGeometry, v0: int, v1: int, device_R_tag: ArrayLike | None = ...) -> Pose:
    """A tag at the midpoint of the edge v0–v1 (consecutive in some face). Raises OutOfRange, NotFound, NotRigid."""

def snap_from(base_T_flange: Pose, find: FindResult) -> CameraSnap:
    """A CameraSnap from a find result. Raises FindFailed when the find failed."""

def snap_polygon_centre(geometry: DeviceGeometry, face: int, approach_axis: Axis, reference: ArrayLike = ...) -> Pose:
    """A tag at the area centroid of a planar face, approach_axis along its outward normal. Raises OutOfRange, TooFewInputs, CollinearPoints, InvalidArgument (non-planar)."""

def snap_surface(geometry: DeviceGeometry, face: int, device_p_near: ArrayLike, approach_axis: Axis, reference: ArrayLike = ...) -> Pose:
    """A tag on a face at the projection of device_p_near. Raises as snap_polygon_centre, InvalidArgument (outside the face), NonFinite."""

def snap_vertex(geometry: DeviceGeometry, vertex: int, device_R_tag: ArrayLike | None = ...) -> Pose:
    """A tag on a vertex with orientation device_R_tag (3, 3; default the device axes). Raises OutOfRange, NotRigid."""

def surface_tag(device_p: ArrayLike, normal: ArrayLike, approach_axis: Axis, reference: ArrayLike = ...) -> Pose:
    """A tag at device_p whose approach_axis is along the surface normal; the next axis (x→y→z→x) is reference projected onto the surface. Raises NonFinite, InvalidArgument (zero normal)."""

def teach_tool_points(touches: ArrayLike, tolerances: TeachTolerances = ...) -> ToolFit:
    """Least-squares TCP from N ≥ 3 touches of one fixed reference point (chapter Eq. 7–8 generalised to N). touches: flange poses base_T_flange as a list of Pose, an (N, 6) xyzwpr array (mm, deg) or an (N, 4, 4) array. Returns a ToolFit (flange_T_tool with identity rotation, base_p_reference, residuals, rms/max, σ, covariances, leave-one-out outlier flags, warnings). Raises cellframe.Error: TooFewInputs (< 3), NonFinite, OutOfRange, InsufficientRotation (no two touches rotated min_rotation_deg apart), Unobservable (all rotations about one axis), InvalidArgument (bad tolerances), SizeMismatch/NotRigid (bad arrays)."""

def teach_tool_six_point(touches: ArrayLike, orient_origin: Pose, x_point: Pose, second_point: Pose, method: SixPointMethod = ..., tolerances: TeachTolerances = ...) -> ToolFit:
    """UTOOL six-point method: the touches (≥ 3 flange poses) give the TCP; the orient-origin, +X and second (+Z for XZ, +Y for XY) flange poses, taught by pure translation, give the orientation (X kept exactly, the second axis orthogonalised). Returns a ToolFit with .orientation. Raises as teach_tool_points, plus CoincidentPoints (a move shorter than min_move_mm) and CollinearPoints (directions near parallel)."""

def teach_tool_three_point(t1: Pose, t2: Pose, t3: Pose, tolerances: TeachTolerances = ...) -> ToolFit:
    """UTOOL three-point method (chapter Eq. 7–8): three flange poses base_T_flange with the tool tip on the same reference point. As teach_tool_points (same result, same errors)."""

def teach_user_frame_four_point(x_point: ArrayLike, y_point: ArrayLike, orient_origin: ArrayLike, system_origin: ArrayLike, tolerances: TeachTolerances = ...) -> UserFrameFit:
    """UFRAME four-point method (chapter Eq. 13): P1 = +X point, P2 = +Y point, P3 = orient origin, P4 = system origin (tool tip positions in R, mm). Axes as three-point from P3, origin = P4. Returns a UserFrameFit (with origin_height_mm, origin_shift_mm). Raises as teach_user_frame_three_point."""

def teach_user_frame_three_point(origin: ArrayLike, x_point: ArrayLike, y_point: ArrayLike, tolerances: TeachTolerances = ...) -> UserFrameFit:
    """UFRAME three-point method: orient origin, a point on +X and a point on the +Y side of the XY plane, tool tip positions in R (mm). X = unit(x − origin), Y = (y − origin) orthogonalised against X, Z = X × Y. Returns a UserFrameFit. Raises cellframe.Error: NonFinite, OutOfRange, CoincidentPoints (a point closer than min_move_mm to the origin), CollinearPoints, InvalidArgument (bad tolerances), SizeMismatch."""

def tool_from_target(calibration: Calibration, flange_R_tool: ArrayLike, target: int = ...) -> Pose:
    """UT from a calibration whose target was the tool tip: the identified tip with the given orientation (3, 3). Raises NotFound, NotRigid."""

def tool_from_targets(calibration: Calibration, tool_p_targets: ArrayLike) -> FrameFit:
    """UT from three or more targets with known positions in the tool frame (T, 3 mm): FrameFit with pose = flange_T_tool. Raises SizeMismatch, and as fit_frame."""

def tool_offset(flange_T_tool_old: Pose, flange_T_tool_new: Pose) -> Pose:
    """The flange motion D = flange_T_flange' that compensates a bent or replaced tool (Eq. 9–10): D = old @ new.inverse(), so base_T_flange @ D @ new == base_T_flange @ old. (The chapter's printed Eq. 10 is D.inverse().)"""

def tool_offset_in_tool_frame(flange_T_tool_old: Pose, flange_T_tool_new: Pose) -> Pose:
    """The same compensation as a shift in the tool frame, new.inverse() @ old: the value for Tool_Offset,PR[x] while the controller still holds the OLD tool values."""

def transfer_joints_to_robot(a: CalibratedRobot, b: CalibratedRobot, joints_a: ArrayLike, baseB_T_baseA: Pose, flange_T_tool_a: Pose, flange_T_tool_b: Pose, options: CompensationOptions = ...) -> list[CompensatedPoint]:
    """Converts joint points (N, 6 deg) of robot A for robot B: a list of CompensatedPoint."""

def transfer_points(points_a: list[CartesianPoint], frames_a: FrameTable, baseB_T_baseA: Pose, mode: TransferMode, tools: ToolTransfer, robot_b_tools: list[RobotTool] = ...) -> CellTransfer:
    """Converts cell A's Cartesian points for cell B (§5): frames per mode, tools per tools. Each converted point, executed in cell B with the returned frame table, puts robot B's real tool tip at baseB_T_baseA @ UF_A @ P_A. Raises OutOfRange, Duplicate, NonFinite."""

def transfer_to_robot(a: CalibratedRobot, b: CalibratedRobot, points_a: list[CartesianPoint], frames_a: FrameTable, baseB_T_baseA: Pose, options: RobotTransferOptions = ...) -> RobotTransfer:
    """Converts Cartesian points of calibrated robot A for calibrated robot B (realized on A, cell transfer, compensated on B)."""

def user_frame_from_tags(cell: Workcell, path: str, origin_tag: str, x_tag: str, y_tag: str, tolerances: TeachTolerances = ...) -> UserFrameFit:
    """A user frame base_T_uf from three tags of a path (three-point method on their origins). Raises NotFound, and as teach_user_frame_three_point."""

def vision_offset(vis_T_obj_ref: Pose, find: FindResult) -> Pose:
    """Table 6 lines 1–4 for a fixed camera: fixed_camera_offset(ref, find.vis_T_obj). Raises FindFailed."""

def vision_pose(measurement: Vision2d, z_mm: float = ..., w_deg: float = ..., p_deg: float = ...) -> Pose:
    """vis_T_obj from a 2D measurement plus what a 2D camera cannot see (z mm, tilt w, p deg): Pose.from_xyzwpr(x, y, z, w, p, roll). Raises NonFinite, OutOfRange."""

# ---- report/ (the submodule cellframe.report, written as a namespace class for editors) ----------

class report:
    """Submodule cellframe.report: self-contained HTML reports (docs/reports.md), as text."""

    @staticmethod
    def program_edit_report(edited: fanuc.Program, report: fanuc.EditReport, title: str = "",
                            facts: Optional[Sequence[Tuple[str, str]]] = None, uframe: Optional[int] = None,
                            edit: str = "", offset: Optional[Pose] = None, max_drawn_points: int = 4000) -> str: ...
    @staticmethod
    def tool_teach_report(touches: ArrayLike, fit: ToolFit, tolerances: TeachTolerances = ..., title: str = "",
                          facts: Optional[Sequence[Tuple[str, str]]] = None,
                          names: Optional[Sequence[str]] = None) -> str: ...
    @staticmethod
    def frame_teach_report(points: ArrayLike, fit: UserFrameFit, title: str = "",
                           facts: Optional[Sequence[Tuple[str, str]]] = None,
                           names: Optional[Sequence[str]] = None) -> str: ...
    @staticmethod
    def frame_fit_report(frame_points: ArrayLike, measured: ArrayLike, fit: FrameFit,
                         options: FitFrameOptions = ..., title: str = "",
                         facts: Optional[Sequence[Tuple[str, str]]] = None,
                         names: Optional[Sequence[str]] = None) -> str: ...
    @staticmethod
    def calibration_report(calibration: Calibration, title: str = "",
                           facts: Optional[Sequence[Tuple[str, str]]] = None,
                           pose_names: Optional[Sequence[str]] = None) -> str: ...
    @staticmethod
    def alignment_report(baseB_T_baseA: Pose, fits: Sequence[tuple] = ..., warnings: Sequence[Warning] = ...,
                         title: str = "", facts: Optional[Sequence[Tuple[str, str]]] = None) -> str: ...
    @staticmethod
    def offset_report(offset: Pose, applies_in: str, frames: Sequence[Tuple[str, Pose]] = ...,
                      fits: Sequence[tuple] = ..., warnings: Sequence[Warning] = ..., title: str = "",
                      facts: Optional[Sequence[Tuple[str, str]]] = None) -> str: ...
