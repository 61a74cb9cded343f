//! What a surface gives at a point of the sphere before the bump scale is known: its own file,
//! so that the surfaces that make it (the bumps, the low-poly mesh) and the preview that
//! finishes it into a frame each read it without reading one another.

use glam::Vec3;

/// Ng and either the tangential height gradient (bumps) or the final Ns (tilt, low-poly).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Raw {
    /// The bumps' or the height map's gradient along the surface, to be scaled.
    Gradient { ng: Vec3, grad_t: Vec3 },
    /// Both normals, final.
    Normals { ng: Vec3, ns: Vec3 },
}
