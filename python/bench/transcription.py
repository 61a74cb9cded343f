"""DreamWorks' shadow terminator (Deshmukh & Green 2020, the talk's listing) written in plain
numpy, vectorised over rows: what a TD would write without the package. The benchmark times it
against shadow_terminator.g, and the tests hold the two to 1e-5.

    d = lerp(sin(alpha + delta), sin(alpha), dot(Ns, Ng))
    t = clamp(dot(Ng, wi) / d, 0, 1)
    G = t * t * (3 - 2 * t)
"""

import numpy as np


def unit(v: np.ndarray) -> np.ndarray:
    """Rows of v at unit length."""
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def dreamworks(ng: np.ndarray, ns: np.ndarray, wi: np.ndarray,
               alpha: float = 0.05, delta: float = 0.1) -> np.ndarray:
    """G of DreamWorks' technique for (N, 3) rows of vectors (any length), as float32."""
    ng, ns, wi = unit(ng), unit(ns), unit(wi)
    ns_ng = np.einsum("ij,ij->i", ns, ng)
    ng_wi = np.einsum("ij,ij->i", ng, wi)
    lo, hi = np.sin(alpha + delta), np.sin(alpha)
    d = lo + (hi - lo) * ns_ng
    t = np.clip(ng_wi / d, 0.0, 1.0)
    return (t * t * (3.0 - 2.0 * t)).astype(np.float32)
