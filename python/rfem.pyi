"""rfem: dynamics of flexible manipulator links by the Rigid Finite Element Method (type stubs).

SI units throughout (m, rad, s, kg, N). The state is y = [q_1, qdot_1, ..., q_n, qdot_n],
12 values per moving RFE: q_i = [x1, x2, x3, phi1, phi2, phi3] [m, rad] in the axes of {r}.
"""
from typing import Any, Mapping, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str

class SceneError(ValueError):
    """A scene that cannot be used; str(e) is 'file:line:column: key: value = ...: what is valid'."""
    file: str
    line: int    # 1-based; 0 for a key set by an override
    column: int
    key: str     # dotted path, e.g. 'beam.segments[0].E'

class RunError(RuntimeError):
    """A run that did not reach its end (run(..., check=True))."""
    result: "Result"

class Scene:
    """A scene: the link, its base motion, the solver settings and the time grid."""
    @staticmethod
    def from_toml(text: str, source: str = "<string>") -> "Scene": ...
    def set(self, key: str, value: Any) -> None:
        """Sets one dotted key as `rfem run --set` does; raises SceneError (scene unchanged)."""
    def with_overrides(self, values: Mapping[str, Any]) -> "Scene": ...
    def to_toml(self) -> str: ...
    def copy(self) -> "Scene": ...
    @property
    def title(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def n(self) -> int: ...
    @property
    def variant(self) -> str: ...
    @property
    def method(self) -> str: ...
    @property
    def end_time(self) -> float:
        """time.end [s]"""
    @property
    def output_dt(self) -> float:
        """time.output_dt [s]"""
    @property
    def length(self) -> float:
        """link length L [m]"""

def load(path: str, overrides: Optional[Mapping[str, Any]] = None) -> Scene:
    """Reads and validates a scene file; raises SceneError."""

class CancelToken:
    def __init__(self) -> None: ...
    def cancel(self) -> None: ...
    @property
    def cancelled(self) -> bool: ...

class RunStats:
    steps: int
    rejected_steps: int
    rhs_evaluations: int
    jacobian_evaluations: int
    newton_iterations: int
    cpu_seconds: float      # [s]
    last_step_size: float   # [s]

class Result:
    """The traces of a run, one value per output time."""
    @property
    def t(self) -> npt.NDArray[np.float64]:
        """output times [s]"""
    @property
    def U2(self) -> npt.NDArray[np.float64]:
        """tip deflection U2 = -u1 [m]"""
    @property
    def U3(self) -> npt.NDArray[np.float64]:
        """tip deflection U3 = -u2 [m]"""
    @property
    def theta(self) -> npt.NDArray[np.float64]:
        """tip twist [rad]"""
    @property
    def U(self) -> npt.NDArray[np.float64]:
        """longitudinal tip displacement u3 [m]"""
    @property
    def kinetic(self) -> npt.NDArray[np.float64]:
        """kinetic energy in the inertial frame [J]"""
    @property
    def elastic(self) -> npt.NDArray[np.float64]:
        """strain energy of the SDEs [J]"""
    @property
    def q(self) -> npt.NDArray[np.float64]:
        """samples x 6n coordinates [m, rad] (keep_states=True)"""
    @property
    def qdot(self) -> npt.NDArray[np.float64]:
        """samples x 6n rates [m/s, rad/s] (keep_states=True)"""
    @property
    def status(self) -> str:
        """'ok', 'diverged', 'failed', 'cancelled' or 'invalid'"""
    @property
    def ok(self) -> bool: ...
    @property
    def message(self) -> str: ...
    @property
    def cause(self) -> str: ...
    @property
    def method(self) -> str: ...
    @property
    def stats(self) -> RunStats: ...
    @property
    def scene(self) -> Scene: ...
    def to_csv(self, path: str) -> None:
        """Writes exactly the CSV `rfem run -o` writes."""
    def to_pandas(self) -> Any: ...
    def __len__(self) -> int: ...

def estimate(scene: Scene, *, keep_states: bool = False) -> dict[str, Any]:
    """The pre-flight estimate: rows, csv_bytes [B], steps, step_size [s], memory_bytes [B], refusals, warnings."""

def run(scene: Scene, *, progress: bool = False, keep_states: bool = False,
        cancel: Optional[CancelToken] = None, check: bool = False, force: bool = False) -> Result:
    """Integrates `scene` from rest over [0, time.end]; releases the GIL; Ctrl-C cancels."""

def run_many(scenes: Sequence[Scene], *, jobs: Optional[int] = None, keep_states: bool = False) -> list[Result]:
    """Runs the scenes on native threads, `jobs` at a time (default: one per core), in order."""

class Model:
    """The compiled equations of motion dy/dt = f(t, y) of a scene's link."""
    def __init__(self, scene: Scene) -> None: ...
    @property
    def n(self) -> int: ...
    @property
    def dofs(self) -> int: ...
    @property
    def state_size(self) -> int: ...
    @property
    def length(self) -> float: ...
    @property
    def variant(self) -> str: ...
    def initial_state(self) -> npt.NDArray[np.float64]: ...
    def rhs(self, t: float, y: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    def jacobian(self, t: float, y: npt.ArrayLike, sparse: bool = False) -> Any: ...
    def mass_matrix(self) -> npt.NDArray[np.float64]:
        """M, 6n x 6n diagonal [kg, kg m^2]"""
    def mass_diagonal(self) -> npt.NDArray[np.float64]: ...
    def stiffness_matrix(self, sparse: bool = False) -> Any:
        """K at rest, 6n x 6n"""
    def natural_frequencies(self, k: int) -> npt.NDArray[np.float64]:
        """k lowest natural frequencies [rad/s]"""
    def mode_shapes(self, k: int) -> npt.NDArray[np.float64]:
        """6n x k, mass-normalised"""
    def base_pose(self, t: float) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def tip_outputs(self, q: npt.ArrayLike) -> Tuple[float, float, float, float]:
        """(U2, U3, theta, U) [m, m, rad, m]"""
    def energies(self, t: float, y: npt.ArrayLike) -> Tuple[float, float]: ...
    def element_poses(self, t: float, q: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """(n+1, 4, 4) poses of RFEs 0..n in {0}"""
