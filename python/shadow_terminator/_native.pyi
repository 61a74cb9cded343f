"""Type stubs of shadow_terminator._native (the Rust extension). Checked against the module by
mypy's stubtest in CI (.ci/run), so every name and parameter here is the module's own."""

from collections.abc import Sequence
from os import PathLike
from typing import TypedDict, Union, final

from typing_extensions import Unpack

import numpy as np
import numpy.typing as npt

__version__: str
__all__ = [
    "UserTechnique",
    "__version__",
    "claims",
    "expr",
    "field",
    "g",
    "metrics",
    "planar",
    "render",
    "renderers",
    "snippet",
    "technique_file",
    "techniques",
]

_Technique = Union[str, "UserTechnique"]
"""A built-in technique's id or alias (see techniques()), or a user technique."""

_Renderer = str  # paper, moonray, moonray-scalar, cycles or mitsuba
_Preset = str  # paper, moonray, moonray-scalar or eq3
_Lang = str  # cpp (c++), glsl, hlsl, osl or rust
_Quantity = str  # g or shaded
_StrPath = Union[str, PathLike[str]]

class _Options(TypedDict, total=False):
    """The options every function takes, each allowed only where the technique reads it."""

    alpha: float | None
    delta: float | None
    preset: _Preset | None
    smoothing: bool | None
    clamp: bool | None
    offset: float | None
    renderer: _Renderer | None

@final
class UserTechnique:
    """A user-defined technique, compiled, with the values of its declared parameters. Make
    one with expr() or technique_file(); pass it wherever a technique's id goes."""

    @property
    def name(self) -> str: ...
    @property
    def expression(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def params(self) -> dict[str, float]: ...

class _TechniqueInfo(TypedDict):
    id: str
    name: str
    letter: str
    in_figure_1: bool
    aliases: list[str]
    formula: str
    reads: list[str]
    citation: str
    moonray: str | None
    colour: list[int]

class _RendererInfo(TypedDict):
    id: str
    name: str
    source: str
    ships: list[str]
    reads: dict[str, list[str]]
    pipeline: str
    checked: str | None

class _Verdict(TypedDict):
    id: str
    statement: str
    technique: str
    metric: str
    value: float
    relation: str
    threshold: float
    against: str | None
    holds: bool
    source: str
    check: str

def g(
    technique: _Technique,
    ng: npt.ArrayLike,
    ns: npt.ArrayLike,
    wi: npt.ArrayLike,
    **options: Unpack[_Options],
) -> npt.NDArray[np.float32]: ...
def planar(
    technique: _Technique,
    x: npt.ArrayLike,
    y: npt.ArrayLike,
    **options: Unpack[_Options],
) -> npt.NDArray[np.float32]: ...
def field(
    technique: _Technique,
    size: int | tuple[int, int] | None = None,
    window: Sequence[float] | npt.NDArray[np.floating] | None = None,  # (x0, x1, y0, y1)
    quantity: _Quantity = "g",
    **options: Unpack[_Options],
) -> tuple[npt.NDArray[np.float32], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def render(
    mesh: _StrPath,
    technique: _Technique,
    *,
    size: int = 256,
    spp: int = 4,
    camera: Sequence[float] | npt.NDArray[np.floating] | None = None,  # (azimuth, elevation)
    light: Sequence[float] | npt.NDArray[np.floating] | None = None,  # (azimuth, elevation)
    scene: bool = False,
    geometry_offset: bool | float | None = None,
    normal_map: _StrPath | None = None,
    bump_map: _StrPath | None = None,
    normal_y: str | None = None,
    map_strength: float | None = None,
    map_tiles: int | None = None,
    map_decode: str | None = None,
    strength: float | None = None,
    specular: float | None = None,
    exposure: float = 0.0,
    **options: Unpack[_Options],
) -> dict[str, npt.NDArray[np.float32]]: ...
def snippet(
    technique: _Technique,
    lang: _Lang = "cpp",
    **options: Unpack[_Options],
) -> str: ...
def metrics(
    technique: _Technique | None = None,
    *,
    size: int = 512,
    guard: float = ...,  # 0.25 rad
    **options: Unpack[_Options],
) -> dict[str, dict[str, float]]: ...
def claims(
    *,
    size: int = 512,
    guard: float = ...,  # 0.25 rad
    **options: Unpack[_Options],
) -> list[_Verdict]: ...
def techniques() -> list[_TechniqueInfo]: ...
def renderers() -> list[_RendererInfo]: ...
def expr(source: str) -> UserTechnique: ...
def technique_file(path: _StrPath, **values: float) -> UserTechnique: ...

