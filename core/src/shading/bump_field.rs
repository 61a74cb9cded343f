//! The preview's procedural bump field, a hammered-metal pattern made for the talk's Figure 3:
//! detail fine enough to be lost near the terminator, and steep enough that Ns leans well away
//! from Ng on many lit pixels.
//!
//! h(P) = Σ_cells dimple(|P − c_k|) + Σ_waves sin(f d·P + φ) / f:
//! - **dimples**: one per cell of a 3D grid of spacing [`CELL`], centred at a seeded jittered
//!   point c_k, with the smooth bowl profile −depth · (1 − (r/R)²)² for r < R (zero beyond), so
//!   a dimple's slope is largest a little inside its rim and vanishes at its centre and its rim;
//! - **grain**: eight fine sine waves (frequencies 60 to 100 on the unit sphere), a tenth of the
//!   dimples' slope, the texture of the metal between the dimples.
//!
//! Only the gradient ∇h is evaluated (the surface uses its part tangent to the sphere); the
//! bump scale that turns it into Ns is set from the steepest sample, so the field's own units do
//! not matter. All randomness comes from splitmix64 of the seed, so a seed is a pattern.

use glam::{IVec3, Vec3};
use std::f32::consts::PI;

/// The spacing of the dimples' grid on the unit sphere: about 18 dimples across the disc.
pub const CELL: f32 = 0.11;
/// Dimple radii as a fraction of the cell, from the smallest to the largest.
const RADIUS: (f32, f32) = (0.55, 0.85);
/// How far inside its cell a dimple's centre lies at least, as a fraction of the cell.
const MARGIN: f32 = 0.15;
/// How many grain waves.
const GRAIN_WAVES: usize = 8;
/// The grain's slope beside the dimples'.
const GRAIN: f32 = 0.1;

/// The seeded field.
pub(crate) struct BumpField {
    seed: u64,
    waves: Vec<Wave>,
}

impl BumpField {
    /// The field of `seed`.
    pub(crate) fn new(seed: u64) -> Self {
        let mut s = seed ^ 0x005E_ED0F_B0B5;
        let waves = (0..GRAIN_WAVES)
            .map(|_| {
                let dir = unit_vector(&mut s);
                Wave {
                    dir,
                    freq: 60.0 + 40.0 * unit(&mut s),
                    phase: 2.0 * PI * unit(&mut s),
                }
            })
            .collect();
        Self { seed, waves }
    }

    /// ∇h at `p` (a point of the unit sphere).
    pub(crate) fn gradient(&self, p: Vec3) -> Vec3 {
        self.dimples(p) + self.grain(p)
    }

    /// The dimples' part of ∇h.
    fn dimples(&self, p: Vec3) -> Vec3 {
        let scaled = p / CELL;
        let cell = scaled.floor().as_ivec3();
        let f = scaled - scaled.floor();
        // A dimple's centre lies at least MARGIN inside its cell and its radius is at most
        // RADIUS.1 of a cell, so the cell below along an axis can reach p only where
        // f < RADIUS.1 − MARGIN, and the cell above only where f > 1 + MARGIN − RADIUS.1:
        // about 14 of the 27 neighbouring cells on average.
        let reach = |f: f32| {
            let lo = if f < RADIUS.1 - MARGIN { -1 } else { 0 };
            let hi = if f > 1.0 + MARGIN - RADIUS.1 { 1 } else { 0 };
            lo..=hi
        };
        let mut grad = Vec3::ZERO;
        for dz in reach(f.z) {
            for dy in reach(f.y) {
                for dx in reach(f.x) {
                    grad += self.dimple(cell + IVec3::new(dx, dy, dz), p);
                }
            }
        }
        grad
    }

    /// The grain's part of ∇h.
    fn grain(&self, p: Vec3) -> Vec3 {
        let sum = self.waves.iter().fold(Vec3::ZERO, |g, w| g + w.gradient(p));
        GRAIN * 4.0 / GRAIN_WAVES as f32 * sum
    }

    /// The gradient of one cell's dimple at `p`:
    /// ∇[−depth (1 − r²/R²)²] = depth · 4 (1 − r²/R²) (p − c) / R² for r < R.
    fn dimple(&self, cell: IVec3, p: Vec3) -> Vec3 {
        let Dimple {
            centre,
            radius,
            depth,
        } = self.dimple_of(cell);
        let d = p - centre;
        let q = d.length_squared() / (radius * radius);
        if q >= 1.0 {
            return Vec3::ZERO;
        }
        depth * 4.0 * (1.0 - q) * d / (radius * radius)
    }

    /// The dimple of a cell, from one 64-bit hash of the seed and the cell: 16 bits for each
    /// coordinate of the centre's jitter (within the middle 70 % of the cell), 8 for the
    /// radius, 8 for the depth.
    fn dimple_of(&self, cell: IVec3) -> Dimple {
        let h = cell_hash(self.seed, cell);
        let bits = |shift: u32, width: u32| {
            ((h >> shift) & ((1 << width) - 1)) as f32 / (1u64 << width) as f32
        };
        let jitter = Vec3::new(bits(0, 16), bits(16, 16), bits(32, 16));
        let radius = CELL * (RADIUS.0 + (RADIUS.1 - RADIUS.0) * bits(48, 8));
        Dimple {
            centre: (cell.as_vec3() + MARGIN + (1.0 - 2.0 * MARGIN) * jitter) * CELL,
            radius,
            depth: radius * (0.6 + 0.4 * bits(56, 8)),
        }
    }
}

/// One cell's dimple: a bowl of `radius` and `depth` around `centre`.
struct Dimple {
    centre: Vec3,
    radius: f32,
    depth: f32,
}

/// One grain wave: sin(f d·P + φ) / f, whose gradient is cos(f d·P + φ) d.
struct Wave {
    dir: Vec3,
    freq: f32,
    phase: f32,
}

impl Wave {
    fn gradient(&self, p: Vec3) -> Vec3 {
        (self.freq * self.dir.dot(p) + self.phase).cos() * self.dir
    }
}

/// One hash of the seed and a cell's coordinates: each coordinate times its own odd constant
/// (large primes near 2⁶⁴/φ), summed, then mixed once.
fn cell_hash(seed: u64, cell: IVec3) -> u64 {
    let [x, y, z] = cell.to_array().map(|c| u64::from(c as u32));
    mix(seed
        ^ x.wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ y.wrapping_mul(0xC2B2_AE3D_27D4_EB4F)
        ^ z.wrapping_mul(0x1656_67B1_9E37_79F9))
}

/// splitmix64 (Steele, Lea & Flood 2014): a tiny, well-mixed, reproducible generator.
fn mix(state: u64) -> u64 {
    let mut z = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The next number in [0, 1) from `state`.
fn unit(state: &mut u64) -> f32 {
    *state = mix(*state);
    (*state >> 40) as f32 / (1u64 << 24) as f32
}

/// A direction uniform on the sphere.
fn unit_vector(state: &mut u64) -> Vec3 {
    let z = 2.0 * unit(state) - 1.0;
    let phi = 2.0 * PI * unit(state);
    let r = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Skipping the cells out of reach changes nothing: the same gradient as summing all 27.
    #[test]
    fn only_cells_out_of_reach_are_skipped() {
        let field = BumpField::new(5);
        for k in 0..2000 {
            let t = k as f32 * 0.618;
            let p = Vec3::new(t.sin(), (1.7 * t).cos(), (0.3 * t).sin()).normalize();
            let cell = (p / CELL).floor().as_ivec3();
            let mut all = Vec3::ZERO;
            for dz in -1..=1 {
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        all += field.dimple(cell + IVec3::new(dx, dy, dz), p);
                    }
                }
            }
            assert!((field.dimples(p) - all).length() < 1e-6, "at {p}");
        }
    }

    #[test]
    fn a_seed_is_a_pattern() {
        let p = Vec3::new(0.3, 0.4, 0.866).normalize();
        let (a, b, c) = (BumpField::new(7), BumpField::new(7), BumpField::new(8));
        assert_eq!(a.gradient(p), b.gradient(p));
        assert_ne!(a.gradient(p), c.gradient(p));
    }

    /// The analytic gradient is the height's: compare with central differences of h.
    #[test]
    fn the_dimple_gradient_is_the_derivative_of_its_bowl() {
        let field = BumpField::new(3);
        let cell = IVec3::new(2, 1, 8);
        let Dimple {
            centre,
            radius,
            depth,
        } = field.dimple_of(cell);
        let h = |p: Vec3| {
            let q = (p - centre).length_squared() / (radius * radius);
            if q < 1.0 {
                -depth * (1.0 - q).powi(2)
            } else {
                0.0
            }
        };
        for offset in [Vec3::new(0.02, 0.01, 0.0), Vec3::new(-0.03, 0.0, 0.04)] {
            let p = centre + offset;
            let e = 1e-3;
            let numeric = Vec3::new(
                h(p + Vec3::X * e) - h(p - Vec3::X * e),
                h(p + Vec3::Y * e) - h(p - Vec3::Y * e),
                h(p + Vec3::Z * e) - h(p - Vec3::Z * e),
            ) / (2.0 * e);
            let analytic = field.dimple(cell, p);
            assert!(
                (numeric - analytic).length() < 2e-3 * analytic.length().max(1.0),
                "{numeric} vs {analytic}"
            );
        }
        // Inside the cell's middle, within reach of its neighbours only.
        let local = centre / CELL - cell.as_vec3();
        assert!(local.min_element() >= MARGIN && local.max_element() <= 1.0 - MARGIN);
        assert!((RADIUS.0 * CELL..=RADIUS.1 * CELL).contains(&radius));
        // Nothing beyond the rim.
        assert_eq!(
            field.dimple(cell, centre + Vec3::X * radius * 1.01),
            Vec3::ZERO
        );
    }
}
