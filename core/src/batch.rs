//! Many rows at once: [`crate::eval::normalise`] and [`Cosines::from_vectors`] over rows held
//! as structure-of-arrays ([`Soa`]: one slice per component), each step one loop over the
//! slices that the compiler turns into SIMD (`sqrtps`, `divps`, …), for `eval` and the Python
//! package's `g` over millions of rows.
//!
//! Every element goes through the operations the row functions do, in the same order (glam
//! 0.34's `dot` as (x·x' + y·y') + z·z', `cross` as (y·z' − y'·z, z·x' − z'·x, x·y' − x'·y),
//! `normalize` as v · (1 / |v|), `try_normalize` refusing a reciprocal that is not finite or
//! not positive, `max_element` as `if a > b { a } else { b }`), and IEEE 754 rounds each the
//! same in a vector register as in a scalar one, so the results are the row functions' to the
//! bit; a test holds them to that over random and edge rows.

use crate::framework::{Cosines, Frame, Point, Y_MAX};
use glam::Vec3;

/// Vectors as three slices of components.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Soa {
    /// The x components.
    pub x: Vec<f32>,
    /// The y components.
    pub y: Vec<f32>,
    /// The z components.
    pub z: Vec<f32>,
}

impl Soa {
    /// Empties the three slices, keeping their room.
    pub fn clear(&mut self) {
        self.x.clear();
        self.y.clear();
        self.z.clear();
    }

    /// The number of vectors.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Appends a vector.
    pub fn push(&mut self, v: Vec3) {
        self.x.push(v.x);
        self.y.push(v.y);
        self.z.push(v.z);
    }

    /// Appends `n` copies of `v`.
    pub fn fill(&mut self, v: Vec3, n: usize) {
        let len = self.len() + n;
        self.x.resize(len, v.x);
        self.y.resize(len, v.y);
        self.z.resize(len, v.z);
    }

    /// Vector `k`.
    pub fn at(&self, k: usize) -> Vec3 {
        Vec3::new(self.x[k], self.y[k], self.z[k])
    }
}

/// [`crate::eval::normalise`] of packed rows of three components (`xyz xyz …`) into `out`
/// (replacing what it held), in one pass that reads the rows where they lie; `Err(k)` names
/// the first vector that is zero or has a component that is not finite (`out` then holds no
/// promise).
pub fn normalise_packed(packed: &[f32], out: &mut Soa) -> Result<(), usize> {
    let n = packed.len() / 3;
    for c in [&mut out.x, &mut out.y, &mut out.z] {
        c.resize(n, 0.0);
    }
    let (ox, oy, oz) = (&mut out.x[..n], &mut out.y[..n], &mut out.z[..n]);
    let mut bad = 0u32;
    for (k, c) in packed.chunks_exact(3).enumerate() {
        let (u, ok) = normalised(c[0], c[1], c[2]);
        bad |= u32::from(!ok);
        (ox[k], oy[k], oz[k]) = u;
    }
    if bad == 0 {
        Ok(())
    } else {
        Err(first_bad(out))
    }
}

/// One vector as [`crate::eval::normalise`] has it, and whether it was finite and not zero.
#[inline(always)]
fn normalised(x: f32, y: f32, z: f32) -> ((f32, f32, f32), bool) {
    let (ax, ay, az) = (x.abs(), y.abs(), z.abs());
    let mxy = if ax > ay { ax } else { ay };
    let m = if mxy > az { mxy } else { az };
    let ok = x.is_finite() & y.is_finite() & z.is_finite() & (m > 0.0);
    let (sx, sy, sz) = (x / m, y / m, z / m);
    let r = 1.0 / ((sx * sx) + (sy * sy) + (sz * sz)).sqrt();
    ((sx * r, sy * r, sz * r), ok)
}

/// The first vector a normalisation left not finite: a zero vector divides 0 by 0, and a
/// component that is not finite stays so or makes NaN.
fn first_bad(v: &Soa) -> usize {
    (0..v.len())
        .find(|&k| !(v.x[k].is_finite() && v.y[k].is_finite() && v.z[k].is_finite()))
        .expect("a bad vector")
}

/// [`Cosines::from_vectors`] of every row of unit vectors (Ng, Ns, ωi) into `out` (cleared
/// first); `work` holds the
/// steps' slices, kept between calls.
///
/// # Panics
/// If the three differ in length, or a vector has no unit length (one
/// [`crate::eval::normalise`] gave has).
pub fn cosines_soa(ng: &Soa, ns: &Soa, wi: &Soa, work: &mut CosinesWork, out: &mut Vec<Cosines>) {
    let n = ng.len();
    out.clear();
    out.reserve(n);
    let unit_rows = lanes(ng, ns, wi, work);
    assert!(unit_rows, "unit vectors");
    let w = &work.out;
    let (cos_x, sin_x, cos_y, cos_xy, sin_xy, wi_t) = (
        &w.dot_x[..n],
        &w.sin_x[..n],
        &w.cos_y[..n],
        &w.cos_xy[..n],
        &w.sin_xy[..n],
        &w.wi_t[..n],
    );
    out.extend((0..n).map(|k| Cosines {
        cos_x: cos_x[k],
        sin_x: sin_x[k],
        cos_y: cos_y[k],
        cos_xy: cos_xy[k],
        sin_xy: sin_xy[k],
        wi_t: wi_t[k],
    }));
}

/// [`Frame::point`] of every row (Ng, Ns, ωi), any lengths, into `out` (cleared first): the
/// cosines' lanes as [`cosines_soa`] works them out, the normalised vectors, cross and dot
/// products lane by lane, then the two arc tangents row by row. Where a vector has no unit
/// length, every row goes through `Frame::point` itself.
pub fn points_soa(
    ng: &Soa,
    ns: &Soa,
    wi: &Soa,
    work: &mut CosinesWork,
    out: &mut Vec<Option<Point>>,
) {
    let n = ng.len();
    out.clear();
    out.reserve(n);
    if !lanes(ng, ns, wi, work) {
        out.extend((0..n).map(|k| {
            let (ng, ns, wi) = (ng.at(k), ns.at(k), wi.at(k));
            Frame { ng, ns, wi }.point()
        }));
        return;
    }
    let w = &mut work.out;
    let [len_g, len_s, len_i] = &work.len;
    let (gx, gy, gz) = (&ng.x[..n], &ng.y[..n], &ng.z[..n]);
    let (sx, sy, sz) = (&ns.x[..n], &ns.y[..n], &ns.z[..n]);
    let (ix, iy, iz) = (&wi.x[..n], &wi.y[..n], &wi.z[..n]);
    let (len_g, len_s, len_i) = (&len_g[..n], &len_s[..n], &len_i[..n]);
    // |Ns × ωi| into cos_y's slot and Ns·ωi into cos_xy's, the sign of (Ns × ωi)·(Ng × Ns)
    // into wi_t's: `point`'s own `normalize` (v · (1 / |v|)), `try_normalize` and products.
    let (turn_len, turn_dot, side) = (&mut w.cos_y[..n], &mut w.cos_xy[..n], &mut w.wi_t[..n]);
    for k in 0..n {
        let rg = 1.0 / len_g[k];
        let (gx, gy, gz) = (gx[k] * rg, gy[k] * rg, gz[k] * rg);
        let rs = 1.0 / len_s[k];
        let (sx, sy, sz) = if rs.is_finite() & (rs > 0.0) {
            (sx[k] * rs, sy[k] * rs, sz[k] * rs)
        } else {
            (gx, gy, gz)
        };
        let ri = 1.0 / len_i[k];
        let (ix, iy, iz) = (ix[k] * ri, iy[k] * ri, iz[k] * ri);
        let (ax, ay, az) = (gy * sz - sy * gz, gz * sx - sz * gx, gx * sy - sx * gy);
        let (tx, ty, tz) = (sy * iz - iy * sz, sz * ix - iz * sx, sx * iy - ix * sy);
        turn_len[k] = ((tx * tx) + (ty * ty) + (tz * tz)).sqrt();
        turn_dot[k] = (sx * ix) + (sy * iy) + (sz * iz);
        side[k] = (tx * ax) + (ty * ay) + (tz * az);
    }
    let (cos_x, sin_x) = (&w.dot_x[..n], &w.sin_x[..n]);
    out.extend((0..n).map(|k| {
        let x = sin_x[k].atan2(cos_x[k]);
        let abs_y = turn_len[k].atan2(turn_dot[k]).min(Y_MAX);
        let y = if side[k] < 0.0 { -abs_y } else { abs_y };
        Some(Point::new(x, y))
    }));
}

/// The cosines' lanes of rows (Ng, Ns, ωi) into `work.out`, clamped as
/// [`Cosines::from_vectors`] clamps them (cos x in `dot_x`), and each vector's length into
/// `work.len`; `false` (and nothing promised) where a vector has no unit length, which the row
/// function would refuse (Ng, ωi) or replace (Ns).
fn lanes(ng: &Soa, ns: &Soa, wi: &Soa, work: &mut CosinesWork) -> bool {
    let n = ng.len();
    assert!(ns.len() == n && wi.len() == n, "rows of three vectors");
    work.resize(n);
    let [len_g, len_s, len_i] = &mut work.len;
    let (ng, ok_g) = unit(ng, &mut work.ng, len_g);
    let (ns, ok_s) = unit(ns, &mut work.ns, len_s);
    let (wi, ok_i) = unit(wi, &mut work.wi, len_i);
    if !(ok_g & ok_s & ok_i) {
        return false;
    }
    let w = &mut work.out;
    // Ng·Ns, |Ng × Ns|, Ns·ωi, Ng·ωi, |Ng × ωi|.
    dot(ng, ns, &mut w.dot_x);
    cross_length(ng, ns, &mut w.sin_x);
    dot(ns, wi, &mut w.cos_y);
    dot(ng, wi, &mut w.cos_xy);
    cross_length(ng, wi, &mut w.sin_xy);
    // ωi·t̂, t̂ = (Ns − (Ng·Ns) Ng) · (1 / |…|) where that reciprocal is finite and positive.
    let dot_x = &w.dot_x[..n];
    let (gx, gy, gz) = (&ng.x[..n], &ng.y[..n], &ng.z[..n]);
    let (sx, sy, sz) = (&ns.x[..n], &ns.y[..n], &ns.z[..n]);
    let (ix, iy, iz) = (&wi.x[..n], &wi.y[..n], &wi.z[..n]);
    let wi_t = &mut w.wi_t[..n];
    for k in 0..n {
        let d = dot_x[k];
        let (tx, ty, tz) = (sx[k] - d * gx[k], sy[k] - d * gy[k], sz[k] - d * gz[k]);
        let rcp = 1.0 / ((tx * tx) + (ty * ty) + (tz * tz)).sqrt();
        let (tx, ty, tz) = (tx * rcp, ty * rcp, tz * rcp);
        let wt = (ix[k] * tx) + (iy[k] * ty) + (iz[k] * tz);
        // f32::clamp's order: below the least, then above the most.
        let wt = if wt < -1.0 { -1.0 } else { wt };
        let wt = if wt > 1.0 { 1.0 } else { wt };
        wi_t[k] = if rcp.is_finite() & (rcp > 0.0) {
            wt
        } else {
            0.0
        };
    }
    // The clamps, slice by slice in place (f32::min's and clamp's own comparisons: below
    // the least, then above the most), then the rows put together.
    let (cos_x, sin_x) = (&mut w.dot_x[..n], &mut w.sin_x[..n]);
    for (d, s) in cos_x.iter_mut().zip(sin_x.iter_mut()) {
        let visible = *d >= 0.0;
        let c = if *d < 1.0 { *d } else { 1.0 };
        let sn = if *s < 1.0 { *s } else { 1.0 };
        (*d, *s) = if visible { (c, sn) } else { (0.0, 1.0) };
    }
    for c in &mut w.cos_y[..n] {
        let v = if *c < 0.0 { 0.0 } else { *c };
        *c = if v > 1.0 { 1.0 } else { v };
    }
    for c in &mut w.cos_xy[..n] {
        let v = if *c < -1.0 { -1.0 } else { *c };
        *c = if v > 1.0 { 1.0 } else { v };
    }
    for s in &mut w.sin_xy[..n] {
        *s = if *s < 1.0 { *s } else { 1.0 };
    }
    true
}

/// The working slices of [`cosines_soa`], kept between calls so that a chunk allocates
/// nothing.
#[derive(Default)]
pub struct CosinesWork {
    ng: Soa,
    ns: Soa,
    wi: Soa,
    /// Each input vector's length: Ng's, Ns's, ωi's.
    len: [Vec<f32>; 3],
    out: Outs,
}

/// The per-row values before they are clamped into [`Cosines`].
#[derive(Default)]
struct Outs {
    dot_x: Vec<f32>,
    sin_x: Vec<f32>,
    cos_y: Vec<f32>,
    cos_xy: Vec<f32>,
    sin_xy: Vec<f32>,
    wi_t: Vec<f32>,
}

impl CosinesWork {
    /// Every slice at length `n` (their values are overwritten before they are read).
    fn resize(&mut self, n: usize) {
        let o = &mut self.out;
        for s in [&mut self.ng, &mut self.ns, &mut self.wi] {
            for c in [&mut s.x, &mut s.y, &mut s.z] {
                c.resize(n, 0.0);
            }
        }
        for l in &mut self.len {
            l.resize(n, 0.0);
        }
        for v in [
            &mut o.dot_x,
            &mut o.sin_x,
            &mut o.cos_y,
            &mut o.cos_xy,
            &mut o.sin_xy,
            &mut o.wi_t,
        ] {
            v.resize(n, 0.0);
        }
    }
}

/// `v / |v|` of each vector into `out` (the framework's `unit`) and |v| into `lengths`, and
/// whether every length was finite and above the smallest normal.
fn unit<'a>(v: &Soa, out: &'a mut Soa, lengths: &mut [f32]) -> (&'a Soa, bool) {
    let n = v.len();
    let mut ok = true;
    let (x, y, z) = (&v.x[..n], &v.y[..n], &v.z[..n]);
    let (ox, oy, oz) = (&mut out.x[..n], &mut out.y[..n], &mut out.z[..n]);
    let lengths = &mut lengths[..n];
    for k in 0..n {
        let len = ((x[k] * x[k]) + (y[k] * y[k]) + (z[k] * z[k])).sqrt();
        ok &= len.is_finite() & (len > f32::MIN_POSITIVE);
        lengths[k] = len;
        (ox[k], oy[k], oz[k]) = (x[k] / len, y[k] / len, z[k] / len);
    }
    (out, ok)
}

/// glam's `dot` of each pair into `out`.
fn dot(a: &Soa, b: &Soa, out: &mut [f32]) {
    let n = out.len();
    let (ax, ay, az) = (&a.x[..n], &a.y[..n], &a.z[..n]);
    let (bx, by, bz) = (&b.x[..n], &b.y[..n], &b.z[..n]);
    for k in 0..n {
        out[k] = (ax[k] * bx[k]) + (ay[k] * by[k]) + (az[k] * bz[k]);
    }
}

/// glam's `cross(...).length()` of each pair into `out`.
fn cross_length(a: &Soa, b: &Soa, out: &mut [f32]) {
    let n = out.len();
    let (ax, ay, az) = (&a.x[..n], &a.y[..n], &a.z[..n]);
    let (bx, by, bz) = (&b.x[..n], &b.y[..n], &b.z[..n]);
    for k in 0..n {
        let cx = ay[k] * bz[k] - by[k] * az[k];
        let cy = az[k] * bx[k] - bz[k] * ax[k];
        let cz = ax[k] * by[k] - bx[k] * ay[k];
        out[k] = ((cx * cx) + (cy * cy) + (cz * cz)).sqrt();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::normalise;
    use crate::test_rng::uniform;

    /// Random vectors of every scale, with the edge rows: axes, negative zero, tiny and huge
    /// components.
    fn vectors(n: usize, seed: u64) -> Vec<Vec3> {
        let mut u = uniform(seed);
        let mut v: Vec<Vec3> = (0..n.max(64))
            .map(|_| {
                let scale = 10f32.powf(30.0 * u());
                Vec3::new(u(), u(), u()) * scale
            })
            .collect();
        let edges = [
            Vec3::X,
            Vec3::Y,
            Vec3::Z,
            -Vec3::Z,
            Vec3::new(-0.0, 0.0, 1.0),
            Vec3::new(1e-38, 0.0, 1e-38),
            Vec3::new(3e38, -3e38, 1.0),
            Vec3::new(0.0, 1e-6, 1.0),
        ];
        for (k, e) in edges.iter().enumerate() {
            v[k * 7] = *e;
        }
        v.truncate(n);
        v
    }

    fn soa(v: &[Vec3]) -> Soa {
        let mut s = Soa::default();
        v.iter().for_each(|&v| s.push(v));
        s
    }

    /// `normalise_packed` of `raw` into a fresh [`Soa`].
    fn packed(raw: &[Vec3]) -> Result<Soa, usize> {
        let flat: Vec<f32> = raw.iter().flat_map(|v| v.to_array()).collect();
        let mut out = Soa::default();
        normalise_packed(&flat, &mut out).map(|()| out)
    }

    #[test]
    fn normalise_packed_is_normalise_to_the_bit() {
        for n in [0, 1, 7, 8, 9, 1000, 4099] {
            let raw = vectors(n, n as u64 + 1);
            let s = packed(&raw).unwrap();
            for (k, r) in raw.iter().enumerate() {
                let want = normalise(*r).unwrap();
                let got = s.at(k);
                assert_eq!(
                    got.to_array().map(f32::to_bits),
                    want.to_array().map(f32::to_bits)
                );
            }
        }
    }

    #[test]
    fn normalise_packed_replaces_what_it_held() {
        let raw = vectors(1001, 9);
        let want = packed(&raw).unwrap();
        let flat: Vec<f32> = raw.iter().flat_map(|v| v.to_array()).collect();
        // Into a longer Soa, which it replaces.
        let mut got = soa(&vectors(2000, 1));
        normalise_packed(&flat, &mut got).unwrap();
        assert_eq!(got, want);
        let mut bad = flat.clone();
        bad[3 * 500 + 1] = f32::NAN;
        assert_eq!(normalise_packed(&bad, &mut got), Err(500));
    }

    #[test]
    fn normalise_packed_names_the_first_bad_vector() {
        let mut raw = vectors(100, 3);
        raw[41] = Vec3::new(f32::NAN, 1.0, 0.0);
        raw[70] = Vec3::ZERO;
        assert_eq!(packed(&raw).err(), Some(41));
        raw[41] = Vec3::X;
        assert_eq!(packed(&raw).err(), Some(70));
        raw[70] = Vec3::new(0.0, f32::INFINITY, 0.0);
        assert_eq!(packed(&raw).err(), Some(70));
        raw[70] = Vec3::new(0.0, f32::NEG_INFINITY, f32::INFINITY);
        assert_eq!(packed(&raw).err(), Some(70));
    }

    #[test]
    fn cosines_soa_are_from_vectors_to_the_bit() {
        let n = 20_003;
        let [a, b, c] = [1, 2, 3].map(|s| vectors(n, s));
        let mut unit: Vec<[Vec3; 3]> = (0..n)
            .map(|k| [a[k], b[k], c[k]].map(|v| normalise(v).unwrap()))
            .collect();
        // Rows where Ns = Ng (no t̂), Ns = −Ng, ωi = ±Ng, and Ns nearly Ng.
        unit[5] = [Vec3::Z, Vec3::Z, Vec3::X];
        unit[6] = [Vec3::Z, -Vec3::Z, Vec3::Z];
        unit[7] = [Vec3::Z, Vec3::X, -Vec3::Z];
        unit[8] = [Vec3::Z, Vec3::new(1e-7, 0.0, 1.0).normalize(), Vec3::Y];
        let want: Vec<Cosines> = unit
            .iter()
            .map(|&[g, s, w]| Cosines::from_vectors(g, s, w).unwrap())
            .collect();
        let [ng, ns, wi] = [0, 1, 2].map(|i| soa(&unit.iter().map(|r| r[i]).collect::<Vec<_>>()));
        let mut got = Vec::new();
        let mut work = CosinesWork::default();
        cosines_soa(&ng, &ns, &wi, &mut work, &mut got);
        // Again into the same work, shorter: the same numbers.
        let short = |s: &Soa| Soa {
            x: s.x[..100].to_vec(),
            y: s.y[..100].to_vec(),
            z: s.z[..100].to_vec(),
        };
        let mut again = Vec::new();
        cosines_soa(&short(&ng), &short(&ns), &short(&wi), &mut work, &mut again);
        assert_eq!(again, got[..100]);
        assert_eq!(got.len(), want.len());
        let bits =
            |c: &Cosines| [c.cos_x, c.sin_x, c.cos_y, c.cos_xy, c.sin_xy, c.wi_t].map(f32::to_bits);
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            assert_eq!(bits(g), bits(w), "row {k}: {:?}", unit[k]);
        }
    }

    #[test]
    fn points_soa_are_frame_point_to_the_bit() {
        let n = 20_003;
        let [a, b, c] = [4, 5, 6].map(|s| vectors(n, s));
        let mut rows: Vec<[Vec3; 3]> = (0..n).map(|k| [a[k], b[k], c[k]]).collect();
        // Rows of unit vectors, as a renderer's samples are, and the edge rows.
        for r in rows.iter_mut().step_by(2) {
            *r = r.map(|v| normalise(v).unwrap());
        }
        rows[5] = [Vec3::Z, Vec3::Z, Vec3::X];
        rows[6] = [Vec3::Z, -Vec3::Z, Vec3::Z];
        rows[7] = [Vec3::Z, Vec3::X, -Vec3::Z];
        rows[9] = [
            Vec3::Z * 3.0,
            Vec3::new(0.2, 0.0, 5.0),
            Vec3::new(-1.0, 2.0, 0.5),
        ];
        let want: Vec<Option<Point>> = rows
            .iter()
            .map(|&[ng, ns, wi]| Frame { ng, ns, wi }.point())
            .collect();
        let [ng, ns, wi] = [0, 1, 2].map(|i| soa(&rows.iter().map(|r| r[i]).collect::<Vec<_>>()));
        let (mut work, mut got) = (CosinesWork::default(), Vec::new());
        points_soa(&ng, &ns, &wi, &mut work, &mut got);
        let bits = |p: &Option<Point>| p.map(|p| [p.x.to_bits(), p.y.to_bits()]);
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            assert_eq!(bits(g), bits(w), "row {k}: {:?}", rows[k]);
        }
        // A zero Ns (the row function falls back to Ng) and a zero ωi (no point): every row
        // then goes through `Frame::point`, with the same numbers.
        let mut bad = rows.clone();
        bad[3][1] = Vec3::ZERO;
        bad[4][2] = Vec3::ZERO;
        let [ng, ns, wi] = [0, 1, 2].map(|i| soa(&bad.iter().map(|r| r[i]).collect::<Vec<_>>()));
        points_soa(&ng, &ns, &wi, &mut work, &mut got);
        assert_eq!(got[4], None);
        assert_eq!(
            got[3],
            Frame {
                ng: bad[3][0],
                ns: bad[3][1],
                wi: bad[3][2]
            }
            .point()
        );
        assert_eq!(bits(&got[10]), bits(&want[10]));
    }
}
