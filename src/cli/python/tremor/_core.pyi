"""Type stubs of tremor._core, the compiled part of the tremor package."""

from typing import Any, Callable, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

Frequencies = Union[float, Sequence[float], npt.NDArray[np.float64]]

class Model:
    """A validated, immutable limb model (format tremor-limb-model/1)."""

    @staticmethod
    def from_dict(d: Mapping[str, Any], source: str = "<dict>") -> "Model": ...
    def to_dict(self) -> dict: ...
    @property
    def name(self) -> str: ...
    @property
    def provenance(self) -> str: ...
    @property
    def dofs(self) -> list[str]: ...
    @property
    def muscles(self) -> list[str]: ...
    @property
    def inertia(self) -> npt.NDArray[np.float64]:
        """I, n x n (kg m^2), read-only."""
    @property
    def damping(self) -> npt.NDArray[np.float64]:
        """D, n x n (N m s/rad), read-only."""
    @property
    def stiffness(self) -> npt.NDArray[np.float64]:
        """K, n x n (N m/rad), read-only."""
    @property
    def moment_arms(self) -> npt.NDArray[np.float64]:
        """M, n x m (m), read-only."""
    @property
    def peak_forces(self) -> npt.NDArray[np.float64]:
        """C, m (N per a.u.), read-only."""
    @property
    def activation_time_constants(self) -> npt.NDArray[np.float64]:
        """m x 2 (s): t1, t2 of each muscle."""
    @property
    def posture(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def hand_jacobian(self) -> Optional[npt.NDArray[np.float64]]:
        """6 x n (m/rad, then rad/rad), or None."""
    @property
    def has_feedback(self) -> bool: ...
    @property
    def closed_loop(self) -> bool: ...
    def with_loop(self, loop: Optional[str], *, spindle_scale: Optional[float] = None, margin_fraction: Optional[float] = None,
                  tendon_organs: bool = True) -> "Model": ...
    def output_names(self, submodel: str = "full") -> list[str]: ...
    def input_names(self, submodel: str = "full") -> list[str]: ...
    def response(self, frequencies_hz: Frequencies, submodel: str = "full", *, loop: Optional[str] = None,
                 spindle_scale: Optional[float] = None, margin_fraction: Optional[float] = None,
                 tendon_organs: bool = True) -> npt.NDArray[np.complex128]:
        """G(jw), complex, shaped (frequencies, outputs, inputs); full: rad per a.u. of activity."""
    def modes(self, *, loop: Optional[str] = None, spindle_scale: Optional[float] = None, margin_fraction: Optional[float] = None,
              tendon_organs: bool = True) -> dict[str, npt.NDArray[Any]]:
        """poles (complex, 1/s), natural_frequencies_hz, damping_ratios."""
    def resonance(self, max_frequency_hz: float = 30.0, *, loop: Optional[str] = None, spindle_scale: Optional[float] = None,
                  margin_fraction: Optional[float] = None, tendon_organs: bool = True) -> npt.NDArray[np.float64]:
        """n x m: the frequency (Hz) of each pair's magnitude peak."""
    def reflex_margin(self, tendon_organs: bool = True) -> dict[str, Union[float, bool]]: ...
    def impulse(self, dt_s: float = 1e-3, duration_s: float = 0.0, *, loop: Optional[str] = None, spindle_scale: Optional[float] = None,
                margin_fraction: Optional[float] = None, tendon_organs: bool = True) -> dict[str, Any]:
        """time_s (T), responses (T x n x m, rad per a.u. s), settling_time_s (n x m, s)."""
    def simulate(self, activity: Optional[npt.ArrayLike] = None, *, dt_s: float = 1e-3, muscles: Optional[Sequence[str]] = None,
                 input: str = "triangle", frequency_hz: float = 5.0, width_s: float = 0.110, amplitude: float = 1.0,
                 duration_s: float = 3.0, loop: Optional[str] = None, spindle_scale: Optional[float] = None,
                 margin_fraction: Optional[float] = None, tendon_organs: bool = True) -> dict[str, Any]:
        """time_s, activity, force_n, torque_n_m, displacement_rad (T x ...), channels (by CSV column name)."""

def load_model(path: str) -> Model: ...
def evaluate(problem: Union[str, dict], directory: str, out: Optional[str], force: bool, plots: bool, gnuplot: str,
             progress: Optional[Callable[[int, int], Any]]) -> dict: ...
def sweep(problem: Union[str, dict], directory: str, out: Optional[str], force: bool, plots: bool, gnuplot: str,
          progress: Optional[Callable[[int, int], Any]]) -> dict: ...
def optimise(problem: Union[str, dict], directory: str, threads: Optional[int], library: Optional[str], algorithm: Optional[str],
             out: Optional[str], force: bool, plots: bool, gnuplot: str, progress: Optional[Callable[[int, int], Any]]) -> dict: ...
def _time_response_cpp(model: Model, frequencies_hz: Sequence[float], repeats: int, route: str) -> float: ...
