//! The low-poly surface: a UV sphere of facets, ray-cast facet by facet, giving the facet
//! normal as Ng and the interpolated vertex normal as Ns, as a renderer's tessellated mesh does.

use super::raw::Raw;
use glam::{Vec2, Vec3};
use std::f32::consts::PI;

/// A triangle of the low-poly sphere: vertices, vertex normals and the facet normal.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Triangle {
    p: [Vec3; 3],
    n: [Vec3; 3],
    face: Vec3,
}

/// The front-facing triangles of a UV sphere, binned over the image plane for ray casting.
pub(crate) struct Mesh {
    tris: Vec<Triangle>,
    bins: Vec<Vec<u32>>,
}

const BINS: usize = 64;

fn bin_of(v: f32) -> usize {
    (((v + 1.0) * 0.5 * BINS as f32) as isize).clamp(0, BINS as isize - 1) as usize
}

impl Mesh {
    /// A UV sphere with `segments` facets around and `segments / 2` (at least 2) rings.
    pub(crate) fn uv_sphere(segments: u32) -> Self {
        let lon = segments.max(3) as usize;
        let lat = (segments / 2).max(2) as usize;
        let vertex = |i: usize, j: usize| {
            let theta = PI * j as f32 / lat as f32;
            let phi = 2.0 * PI * i as f32 / lon as f32;
            Vec3::new(
                theta.sin() * phi.cos(),
                theta.cos(),
                theta.sin() * phi.sin(),
            )
        };
        let mut tris = Vec::new();
        for j in 0..lat {
            for i in 0..lon {
                let (a, b) = (vertex(i, j), vertex(i + 1, j));
                let (c, d) = (vertex(i, j + 1), vertex(i + 1, j + 1));
                for p in [[a, c, b], [b, c, d]] {
                    let cross = (p[1] - p[0]).cross(p[2] - p[0]);
                    if cross.length() < 1e-9 {
                        continue; // the collapsed half of a polar quad
                    }
                    let centroid = (p[0] + p[1] + p[2]) / 3.0;
                    let face = if cross.dot(centroid) < 0.0 {
                        -cross
                    } else {
                        cross
                    }
                    .normalize();
                    if face.z > 0.0 {
                        tris.push(Triangle { p, n: p, face });
                    }
                }
            }
        }
        let mut bins = vec![Vec::new(); BINS * BINS];
        for (k, t) in tris.iter().enumerate() {
            let (lo, hi) =
                t.p.iter()
                    .fold((Vec2::splat(1.0), Vec2::splat(-1.0)), |(lo, hi), p| {
                        (lo.min(p.truncate()), hi.max(p.truncate()))
                    });
            for by in bin_of(lo.y)..=bin_of(hi.y) {
                for bx in bin_of(lo.x)..=bin_of(hi.x) {
                    bins[by * BINS + bx].push(k as u32);
                }
            }
        }
        Self { tris, bins }
    }

    /// The facet under (u, v). The mesh is convex, so exactly one front-facing facet covers each
    /// point of its silhouette and no depth test is needed.
    pub(crate) fn hit(&self, uv: Vec2) -> Option<Raw> {
        for &k in &self.bins[bin_of(uv.y) * BINS + bin_of(uv.x)] {
            let t = &self.tris[k as usize];
            let [a, b, c] = t.p.map(|p| p.truncate());
            let det = (b - a).perp_dot(c - a);
            if det.abs() < 1e-12 {
                continue;
            }
            let w1 = (uv - a).perp_dot(c - a) / det;
            let w2 = (b - a).perp_dot(uv - a) / det;
            let w0 = 1.0 - w1 - w2;
            let eps = -1e-6;
            if w0 >= eps && w1 >= eps && w2 >= eps {
                let ns = (w0 * t.n[0] + w1 * t.n[1] + w2 * t.n[2]).normalize();
                return Some(Raw::Normals { ng: t.face, ns });
            }
        }
        None
    }

    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.tris.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn low_poly_facets_cover_the_disc_without_gaps() {
        let mesh = Mesh::uv_sphere(8);
        assert!(mesh.len() > 8);
        let mut misses_inside = 0;
        for j in 0..200 {
            for i in 0..200 {
                let uv = Vec2::new(i as f32 / 100.0 - 0.995, j as f32 / 100.0 - 0.995);
                // Inside the inscribed polygon's silhouette (radius cos(π/8) at worst) we must hit.
                if uv.length() < 0.9 && mesh.hit(uv).is_none() {
                    misses_inside += 1;
                }
                if uv.length() > 1.0 {
                    assert!(mesh.hit(uv).is_none(), "hit outside the sphere at {uv}");
                }
            }
        }
        assert_eq!(misses_inside, 0);
    }
}
