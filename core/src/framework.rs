//! The planar framework of Deshmukh & Green 2020, "Predictable and Targeted Softening of the
//! Shadow Terminator" (SIGGRAPH 2020 Talks), §2 and Figure 1.
//!
//! Every terminator technique is a factor G(Ng, Ns, ωi). When the three vectors are coplanar the
//! configuration has two degrees of freedom:
//!
//! * x = ∠(Ns, Ng) ∈ [0, π/2], how far the shading normal is bent away from the geometric one;
//! * y = signed ∠(Ns, ωi) ∈ [−π/2, π/2], where the light sits relative to the shading normal,
//!   negative toward Ng.
//!
//! so ∠(Ng, ωi) = x + y, and a technique is a function over the square (x, y). In vector form
//! cos x = Ng·Ns, sin x = |Ng × Ns|, cos y = Ns·ωi and cos(x + y) = Ng·ωi. Light is *visible*,
//! V = [cos(x + y) > 0], when it arrives above the geometric horizon x + y = π/2.

use glam::Vec3;
use std::f32::consts::FRAC_PI_2;

/// Largest x: the shading normal lies in the geometric tangent plane.
pub const X_MAX: f32 = FRAC_PI_2;
/// Smallest y: the light is π/2 from Ns on the side of Ng.
pub const Y_MIN: f32 = -FRAC_PI_2;
/// Largest y: the light is π/2 from Ns away from Ng.
pub const Y_MAX: f32 = FRAC_PI_2;

/// A point (x, y) of the framework square, in radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// x = ∠(Ns, Ng).
    pub x: f32,
    /// y = signed ∠(Ns, ωi), negative toward Ng.
    pub y: f32,
}

impl Point {
    /// A point, as given (see [`Point::clamped`] to force it into the square).
    pub const fn new(x: f32, y: f32) -> Self {
        Self { x, y }
    }

    /// The point moved into the square [0, π/2] × [−π/2, π/2]; a NaN coordinate becomes 0.
    pub fn clamped(self) -> Self {
        let fix = |v: f32, lo: f32, hi: f32| if v.is_nan() { 0.0 } else { v.clamp(lo, hi) };
        Self {
            x: fix(self.x, 0.0, X_MAX),
            y: fix(self.y, Y_MIN, Y_MAX),
        }
    }

    /// Whether the light at this point is above the geometric horizon: cos(x + y) > 0.
    pub fn is_visible(self) -> bool {
        let p = self.clamped();
        (p.x + p.y).cos() > 0.0
    }

    /// The coplanar unit vectors this point stands for, in the xz plane:
    /// Ng = +z, Ns = (sin x, 0, cos x) and ωi = (sin(x + y), 0, cos(x + y)).
    pub fn frame(self) -> Frame {
        let p = self.clamped();
        let (sx, cx) = p.x.sin_cos();
        let (sxy, cxy) = (p.x + p.y).sin_cos();
        Frame {
            ng: Vec3::Z,
            ns: Vec3::new(sx, 0.0, cx),
            wi: Vec3::new(sxy, 0.0, cxy),
        }
    }
}

/// A geometric normal, a shading normal and a light direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// The geometric normal Ng.
    pub ng: Vec3,
    /// The shading (bumped) normal Ns.
    pub ns: Vec3,
    /// The direction toward the light, ωi.
    pub wi: Vec3,
}

impl Frame {
    /// The framework point of a configuration, exact for coplanar vectors.
    ///
    /// x = ∠(Ns, Ng) (clamped to π/2 when Ns points below the geometric tangent plane);
    /// |y| = ∠(Ns, ωi), clamped to π/2, and y is negative when ωi lies on the side of Ns toward Ng,
    /// i.e. when (Ns × ωi)·(Ng × Ns) < 0. When x = 0 no side exists and y ≥ 0. Vectors need not
    /// be unit length; a degenerate configuration (see [`Cosines::from_vectors`]) gives `None`.
    pub fn point(&self) -> Option<Point> {
        let c = Cosines::from_vectors(self.ng, self.ns, self.wi)?;
        let ng = self.ng.normalize();
        let ns = self.ns.try_normalize().unwrap_or(ng);
        let wi = self.wi.normalize();
        let x = c.sin_x.atan2(c.cos_x);
        let axis = ng.cross(ns);
        let turn = ns.cross(wi);
        let abs_y = turn.length().atan2(ns.dot(wi)).min(Y_MAX);
        let y = if turn.dot(axis) < 0.0 { -abs_y } else { abs_y };
        Some(Point::new(x, y))
    }
}

/// The numbers every technique is written in: cos x, sin x, cos y, cos(x + y) and |sin(x + y)|.
///
/// Planar and vector forms of a technique share their formula through this type; only the way
/// the cosines are obtained differs. Invariants: `cos_x`, `sin_x` and `cos_y` lie in [0, 1],
/// `cos_xy` in [−1, 1], `sin_xy` in [0, 1], and none is NaN.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cosines {
    /// cos x = Ng·Ns.
    pub cos_x: f32,
    /// sin x = |Ng × Ns|.
    pub sin_x: f32,
    /// cos y = Ns·ωi.
    pub cos_y: f32,
    /// cos(x + y) = Ng·ωi.
    pub cos_xy: f32,
    /// |sin(x + y)| = |Ng × ωi|, kept so that tan(x + y) needs no cancellation near ωi = Ng.
    pub sin_xy: f32,
    /// ωi·t̂, with t̂ the unit direction Ns leans toward (Ns − (Ng·Ns) Ng, normalised; 0 when
    /// Ns = Ng): the signed sin(x + y) in the plane. Schüssler's tangent facet needs the sign.
    pub wi_t: f32,
}

impl Cosines {
    /// The cosines of a planar point (clamped into the square first).
    pub fn planar(point: Point) -> Self {
        let p = point.clamped();
        let (sin_x, cos_x) = p.x.sin_cos();
        Self {
            cos_x: cos_x.clamp(0.0, 1.0),
            sin_x: sin_x.clamp(0.0, 1.0),
            cos_y: p.y.cos().clamp(0.0, 1.0),
            cos_xy: (p.x + p.y).cos().clamp(-1.0, 1.0),
            sin_xy: (p.x + p.y).sin().abs().min(1.0),
            wi_t: if p.x > 0.0 {
                (p.x + p.y).sin().clamp(-1.0, 1.0)
            } else {
                0.0
            },
        }
    }

    /// [`Cosines::planar`] of a point given in f64, each cosine computed in f64 and rounded
    /// once: what a cell of a deeply zoomed grid holds (its centre needs more digits than an
    /// f32, and cos(x + y) near the horizon more than f32 arithmetic keeps). The point is
    /// clamped into the square as [`Point::clamped`] does.
    pub fn planar64(x: f64, y: f64) -> Self {
        let x = x.clamp(0.0, f64::from(X_MAX));
        let y = y.clamp(f64::from(Y_MIN), f64::from(Y_MAX));
        let f = |v: f64| v as f32;
        Self {
            cos_x: f(x.cos()).clamp(0.0, 1.0),
            sin_x: f(x.sin()).clamp(0.0, 1.0),
            cos_y: f(y.cos()).clamp(0.0, 1.0),
            cos_xy: f((x + y).cos()).clamp(-1.0, 1.0),
            sin_xy: f((x + y).sin()).abs().min(1.0),
            wi_t: if x > 0.0 {
                f((x + y).sin()).clamp(-1.0, 1.0)
            } else {
                0.0
            },
        }
    }

    /// The cosines of a 3D configuration; vectors are normalised first.
    ///
    /// Degenerate input is defined, never NaN:
    /// * Ng or ωi of zero or non-finite length: no horizon can be judged, so `None` (callers
    ///   treat that as no light for every technique that culls, see
    ///   [`crate::Technique::g_vector`]).
    /// * Ns of zero or non-finite length: taken as Ns = Ng (no perturbation), as renderers fall
    ///   back to the geometric normal.
    /// * Ns more than 90° from Ng: clamped to x = π/2 (cos x = 0, sin x = 1), the edge of the
    ///   framework's domain.
    /// * ωi below the shading hemisphere (Ns·ωi < 0): cos y clamps to 0, as a Lambertian lobe
    ///   does; Ng·ωi still decides visibility.
    pub fn from_vectors(ng: Vec3, ns: Vec3, wi: Vec3) -> Option<Self> {
        let ng = unit(ng)?;
        let wi = unit(wi)?;
        let ns = unit(ns).unwrap_or(ng);
        let (cos_x, sin_x, dot_x) = x_of_units(ng, ns);
        let t_hat = (ns - dot_x * ng).try_normalize();
        Some(Self {
            cos_x,
            sin_x,
            cos_y: ns.dot(wi).clamp(0.0, 1.0),
            cos_xy: ng.dot(wi).clamp(-1.0, 1.0),
            sin_xy: ng.cross(wi).length().min(1.0),
            wi_t: t_hat.map_or(0.0, |t| wi.dot(t).clamp(-1.0, 1.0)),
        })
    }

    /// x = atan2(sin x, cos x).
    pub fn x(&self) -> f32 {
        self.sin_x.atan2(self.cos_x)
    }

    /// y such that x + y is the signed angle from Ng to ωi: ±acos(Ng·ωi), negative when ωi lies
    /// on the far side of Ng from Ns (ωi·t̂ < 0), minus x, clamped to [−π/2, π/2]. In the plane
    /// it is the framework's y; for 3D vectors it keeps cos(x + y) = Ng·ωi.
    pub fn y(&self) -> f32 {
        let xy = self.cos_xy.clamp(-1.0, 1.0).acos();
        let xy = if self.wi_t < 0.0 { -xy } else { xy };
        (xy - self.x()).clamp(Y_MIN, Y_MAX)
    }

    /// V = [cos(x + y) > 0]: the light is above the geometric horizon.
    pub fn visible(&self) -> bool {
        self.cos_xy > 0.0
    }
}

/// cos x and sin x of Ng and Ns alone, as [`Cosines::from_vectors`] has them (any lengths;
/// `None` where Ng has none): what a renderer's sample keeps before the light is known.
pub fn cos_sin_x(ng: Vec3, ns: Vec3) -> Option<(f32, f32)> {
    let ng = unit(ng)?;
    let ns = unit(ns).unwrap_or(ng);
    let (cos_x, sin_x, _) = x_of_units(ng, ns);
    Some((cos_x, sin_x))
}

/// cos x and sin x of unit Ng and Ns, clamped (Ns past the horizon at x = π/2), and Ng·Ns.
fn x_of_units(ng: Vec3, ns: Vec3) -> (f32, f32, f32) {
    let dot_x = ng.dot(ns);
    let (cos_x, sin_x) = if dot_x >= 0.0 {
        (dot_x.min(1.0), ng.cross(ns).length().min(1.0))
    } else {
        (0.0, 1.0)
    };
    (cos_x, sin_x, dot_x)
}

/// `v / |v|`, or `None` when |v| is zero, subnormal or not finite.
fn unit(v: Vec3) -> Option<Vec3> {
    let len = v.length();
    (len.is_finite() && len > f32::MIN_POSITIVE).then(|| v / len)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::f32::consts::{FRAC_PI_4, FRAC_PI_6};

    #[test]
    fn frame_of_a_point_has_the_framework_angles() {
        // x = π/6, y = −π/4: Ns is 30° from Ng, ωi is 45° from Ns back toward Ng,
        // so ωi is 15° on the far side of Ng: ωi = (sin(−15°), 0, cos(−15°)).
        let f = Point::new(FRAC_PI_6, -FRAC_PI_4).frame();
        assert!((f.ns - Vec3::new(0.5, 0.0, 0.866_025_4)).length() < 1e-6);
        assert!((f.wi - Vec3::new(-0.258_819, 0.0, 0.965_925_8)).length() < 1e-6);
        assert!((f.ng.dot(f.ns) - FRAC_PI_6.cos()).abs() < 1e-6);
        assert!((f.ns.dot(f.wi) - FRAC_PI_4.cos()).abs() < 1e-6);
    }

    #[test]
    fn horizon_is_x_plus_y_equals_half_pi() {
        assert!(Point::new(0.5, 1.0).is_visible()); // 1.5 < π/2
        assert!(!Point::new(0.6, 1.0).is_visible()); // 1.6 > π/2
        assert!(Point::new(FRAC_PI_2, -0.01).is_visible());
        assert!(!Point::new(0.0, FRAC_PI_2).is_visible()); // cos(π/2) rounds to −4.4e-8
    }

    #[test]
    fn clamped_fixes_nan_and_out_of_range() {
        let p = Point::new(f32::NAN, 9.0).clamped();
        assert_eq!(p, Point::new(0.0, Y_MAX));
        let p = Point::new(-1.0, f32::NEG_INFINITY).clamped();
        assert_eq!(p, Point::new(0.0, Y_MIN));
    }

    #[test]
    fn degenerate_vectors_are_defined() {
        assert_eq!(Cosines::from_vectors(Vec3::ZERO, Vec3::Z, Vec3::Z), None);
        assert_eq!(Cosines::from_vectors(Vec3::Z, Vec3::Z, Vec3::ZERO), None);
        let nan = Vec3::new(f32::NAN, 0.0, 1.0);
        assert_eq!(Cosines::from_vectors(Vec3::Z, Vec3::Z, nan), None);
        let inf = Vec3::new(f32::INFINITY, 0.0, 1.0);
        assert_eq!(Cosines::from_vectors(inf, Vec3::Z, Vec3::Z), None);
        // A missing shading normal falls back to Ng: x = 0.
        let c = Cosines::from_vectors(Vec3::Z, Vec3::ZERO, Vec3::X + Vec3::Z).unwrap();
        assert_eq!((c.cos_x, c.sin_x), (1.0, 0.0));
        // Ns opposite Ng clamps to x = π/2.
        let c = Cosines::from_vectors(Vec3::Z, -Vec3::Z, Vec3::Z).unwrap();
        assert_eq!((c.cos_x, c.sin_x), (0.0, 1.0));
        // ωi opposite Ng is invisible.
        let c = Cosines::from_vectors(Vec3::Z, Vec3::Z, -Vec3::Z).unwrap();
        assert!(!c.visible());
        // Unnormalised input is normalised.
        let c = Cosines::from_vectors(3.0 * Vec3::Z, Vec3::Z * 0.1, Vec3::new(5.0, 0.0, 5.0));
        assert!((c.unwrap().cos_xy - FRAC_PI_4.cos()).abs() < 1e-6);
    }

    #[test]
    fn point_of_frame_at_x_zero_has_nonnegative_y() {
        let f = Frame {
            ng: Vec3::Z,
            ns: Vec3::Z,
            wi: Vec3::new(1.0, 0.0, 1.0),
        };
        let p = f.point().unwrap();
        assert_eq!(p.x, 0.0);
        assert!((p.y - FRAC_PI_4).abs() < 1e-6);
    }

    proptest! {
        #[test]
        fn planar_and_vector_cosines_agree(x in 0.0f32..=X_MAX, y in Y_MIN..=Y_MAX) {
            let p = Point::new(x, y);
            let f = p.frame();
            let a = Cosines::planar(p);
            let b = Cosines::from_vectors(f.ng, f.ns, f.wi).unwrap();
            prop_assert!((a.cos_x - b.cos_x).abs() < 2e-6);
            prop_assert!((a.sin_x - b.sin_x).abs() < 2e-6);
            prop_assert!((a.cos_y - b.cos_y).abs() < 2e-6);
            prop_assert!((a.cos_xy - b.cos_xy).abs() < 2e-6);
            prop_assert!((a.sin_xy - b.sin_xy).abs() < 2e-6);
            if x > 1e-3 {
                prop_assert!((a.wi_t - b.wi_t).abs() < 2e-5, "{} vs {}", a.wi_t, b.wi_t);
            }
        }

        #[test]
        fn point_round_trips_through_frame(x in 0.001f32..=X_MAX, y in Y_MIN..=Y_MAX) {
            let q = Point::new(x, y).frame().point().unwrap();
            prop_assert!((q.x - x).abs() < 1e-4, "x {x} -> {}", q.x);
            prop_assert!((q.y - y).abs() < 1e-4, "y {y} -> {}", q.y);
        }

        #[test]
        fn vector_cosines_stay_in_range(
            ng in prop::array::uniform3(-2.0f32..2.0),
            ns in prop::array::uniform3(-2.0f32..2.0),
            wi in prop::array::uniform3(-2.0f32..2.0),
        ) {
            if let Some(c) = Cosines::from_vectors(ng.into(), ns.into(), wi.into()) {
                for v in [c.cos_x, c.sin_x, c.cos_y, c.sin_xy] {
                    prop_assert!((0.0..=1.0).contains(&v));
                }
                prop_assert!((-1.0..=1.0).contains(&c.cos_xy));
            }
        }
    }
}
