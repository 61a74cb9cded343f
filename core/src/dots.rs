//! The dot products of unit Ng, Ns and ωi: what every renderer profile reads, from vectors a
//! renderer dumped, from the framework's shared cosines or from a planar point (x, y).

use crate::framework::{Cosines, Point};
use glam::Vec3;

/// The dot products of unit Ng, Ns and ωi that every profile reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dots {
    /// Ng·Ns (cos x).
    pub ng_ns: f32,
    /// Ng·ωi (cos(x + y)).
    pub ng_wi: f32,
    /// Ns·ωi (cos y), unclamped.
    pub ns_wi: f32,
    /// |Ng × Ns| (sin x).
    pub sin_x: f32,
}

impl Dots {
    /// The dot products of `ng`, `ns` and `wi`, each normalised first; `None` if one is zero
    /// or not finite.
    pub fn of(ng: Vec3, ns: Vec3, wi: Vec3) -> Option<Self> {
        let unit = |v: Vec3| v.is_finite().then(|| v.try_normalize()).flatten();
        let (ng, ns, wi) = (unit(ng)?, unit(ns)?, unit(wi)?);
        Some(Self {
            ng_ns: ng.dot(ns),
            ng_wi: ng.dot(wi),
            ns_wi: ns.dot(wi),
            sin_x: ng.cross(ns).length(),
        })
    }

    /// The dot products the shared cosines hold. Their cos y is clamped to [0, 1] and their
    /// cos x to at least 0 (see [`Cosines::from_vectors`]): where Ns faces away from ωi (or from
    /// Ng) the profile sees 0, which changes no rendered pixel (the BRDF is 0 there).
    pub fn from_cosines(c: Cosines) -> Self {
        Self {
            ng_ns: c.cos_x,
            ng_wi: c.cos_xy,
            ns_wi: c.cos_y,
            sin_x: c.sin_x,
        }
    }

    /// Whether Ng and Ns are the same vector, as far as dot products tell: |Ng × Ns| = 0 with
    /// Ng·Ns > 0. Exactly equal vectors give it; Cycles' `isequal` asks it.
    pub fn same_normals(self) -> bool {
        self.sin_x == 0.0 && self.ng_ns > 0.0
    }

    /// [`Dots::planar`] of a point given in f64, each product computed in f64 and rounded
    /// once (a deeply zoomed grid's cells; see [`Cosines::planar64`]).
    pub fn planar64(x: f64, y: f64) -> Self {
        Self {
            ng_ns: x.cos() as f32,
            ng_wi: (x + y).cos() as f32,
            ns_wi: y.cos() as f32,
            sin_x: x.sin() as f32,
        }
    }

    /// The coplanar configuration of the framework's point (x, y): Ng·Ns = cos x,
    /// Ng·ωi = cos(x + y), Ns·ωi = cos y, |Ng × Ns| = sin x.
    pub fn planar(p: Point) -> Self {
        Self {
            ng_ns: p.x.cos(),
            ng_wi: (p.x + p.y).cos(),
            ns_wi: p.y.cos(),
            sin_x: p.x.sin(),
        }
    }
}
