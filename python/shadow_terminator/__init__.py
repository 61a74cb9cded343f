"""Shadow-terminator techniques from the terminator-explorer core, over numpy arrays.

Bump and normal maps give a shading normal Ns that differs from the geometric normal Ng, and
the light a renderer must cut below the geometric horizon leaves a hard black edge: the shadow
terminator. Each fix is a factor G(Ng, Ns, wi) in [0, 1]. This package evaluates the fixes the
terminator-explorer tool shows -- as the papers define them, or as a renderer ships them --
with the tool's own core: no formula here is written twice.

    >>> import numpy as np, shadow_terminator as st
    >>> ng = np.array([0.0, 0.0, 1.0])
    >>> st.g("dreamworks", ng, [0.3, 0.0, 1.0], [1.0, 0.0, 0.05])
    array(0.68..., dtype=float32)

Functions: g, planar, field, render, snippet, metrics, claims, techniques, renderers; user
techniques from expr() or technique_file(). Bad input raises ValueError (or TypeError for a
wrong type), a file that cannot be read OSError, with the core's one-line message.
"""

from ._native import (
    UserTechnique,
    __version__,
    claims,
    expr,
    field,
    g,
    metrics,
    planar,
    render,
    renderers,
    snippet,
    technique_file,
    techniques,
)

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
