//! Shadow rays toward a directional light by light-space binning: every such ray runs along
//! the one direction ωi, so a triangle a ray from o meets projects, along ωi onto the plane
//! across it, to a region holding o's projection. Each triangle is listed in the cells of a
//! grid on that plane that its projected triangle overlaps (its bounding box's cells, less
//! those an edge separates from it), and a shadow ray tests only
//! its cell's triangles, with the hierarchy's own test (`MeshBvh::occluded_among`): the
//! same verdicts as walking the hierarchy, found sooner on the small and mid-sized meshes an
//! artist tunes on, except that a ray starting within a hair of a surface and running into
//! it (a hit closer than a thousandth of the mesh's size) is found, where the hierarchy's
//! traversal can drop it (the tests measure under 2 % of such rays).
//!
//! Why the list is complete: the projection along ωi is linear, so a hit point, a convex
//! combination of the vertices, projects inside the projected triangle, which a cell lists
//! wherever it overlaps the cell grown by the pad. Boxes and cells are padded by a few
//! millionths of the coordinates' size against the rounding of the
//! dot products that place them. For a large mesh, or where the grid would hold many entries
//! per triangle (slivers along ωi across the whole mesh), [`LightBins::build`] declines and
//! the hierarchy answers.

use super::bvh::MeshBvh;
use super::grid_lists::{GridLists, cells_in, triangle_meets_box};
use glam::{Vec2, Vec3};

/// The most entries the grid may hold per triangle (counted over the boxes' cells, before the
/// edges cut any away) before the hierarchy is the better way.
pub const MAX_ENTRIES_PER_TRIANGLE: usize = 96;
/// The most triangles binned: past a few thousand, building the grid at each change of light
/// costs more than it saves on the window's 256² shadow rays (an 81 920-triangle icosphere's
/// light change took 13.3 ms with it, 10.7 ms walking the hierarchy; a 100 352-triangle
/// terrain's 7.7 ms against 3.9 ms; `cargo bench --bench mesh`).
pub const MAX_TRIANGLES: usize = 4096;
/// The most cells a side: √(4 · 4096), four cells per triangle.
const MAX_SIDE: u32 = 128;

/// The triangles each cell of the light's plane holds (see the module).
pub struct LightBins {
    /// The plane's axes: unit, across ωi and each other.
    u: Vec3,
    v: Vec3,
    /// The grid's corner on the plane and its cell's side.
    lo: Vec2,
    cell: f32,
    /// Cells a side.
    side: u32,
    /// Each cell's triangles by their position in leaf order.
    lists: GridLists,
}

impl LightBins {
    /// The grid for shadow rays along unit `wi`, or `None` for a mesh of more than
    /// [`MAX_TRIANGLES`] or where it would hold more than [`MAX_ENTRIES_PER_TRIANGLE`] entries
    /// per triangle.
    pub fn build(bvh: &MeshBvh, wi: Vec3) -> Option<Self> {
        if bvh.leaf_vertices().len() > MAX_TRIANGLES {
            return None;
        }
        let (u, v) = wi.any_orthonormal_pair();
        let projected: Vec<[Vec2; 3]> = bvh
            .leaf_vertices()
            .map(|t| t.map(|p| Vec2::new(p.dot(u), p.dot(v))))
            .collect();
        let n = projected.len();
        if n == 0 {
            return None;
        }
        let (mut lo, mut hi) = (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY));
        for p in projected.iter().flatten() {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
        let reach = bvh
            .leaf_vertices()
            .flatten()
            .fold(0.0f32, |r, p| r.max(p.abs().max_element()));
        if !(lo.is_finite() && hi.is_finite()) {
            return None;
        }
        // f32 dot products of coordinates up to `reach` are good to a few ulps of it.
        let pad = (reach + (hi - lo).max_element()) * 4e-6 + f32::MIN_POSITIVE;
        let (lo, hi) = (lo - pad, hi + pad);
        // About four cells per triangle: a closed mesh's triangle then spans about five
        // cells each way (its edge is about 5.4 r / √n across a projection 2r wide), and the
        // cells its edges cut away leave a shadow ray a few triangles to test.
        let side = ((4.0 * n as f64).sqrt().ceil() as u32).clamp(1, MAX_SIDE);
        let cell = (hi - lo).max_element() / side as f32;
        if !(cell.is_finite() && cell > 0.0) {
            return None;
        }
        let at = |c: f32, o: f32| (((c - o) / cell) as u32).min(side - 1);
        let rect = |t: &[Vec2; 3]| {
            let (a, b) = t.iter().fold(
                (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY)),
                |(a, b), p| (a.min(*p), b.max(*p)),
            );
            let (a, b) = (a - pad, b + pad);
            (at(a.x, lo.x), at(a.y, lo.y), at(b.x, lo.x), at(b.y, lo.y))
        };
        let mut rects = Vec::with_capacity(n);
        let mut total = 0usize;
        for (leaf, t) in projected.iter().enumerate() {
            let r = rect(t);
            total += cells_in(r);
            if total > n.saturating_mul(MAX_ENTRIES_PER_TRIANGLE) {
                return None;
            }
            rects.push((leaf as u32, r));
        }
        let touches = |leaf: u32, x: u32, y: u32| {
            let corner = lo + Vec2::new(x as f32, y as f32) * cell;
            triangle_meets_box(&projected[leaf as usize], corner - pad, corner + cell + pad)
        };
        let lists = GridLists::build(side, side, &rects, touches)?;
        Some(Self {
            u,
            v,
            lo,
            cell,
            side,
            lists,
        })
    }

    /// Whether anything but triangle `skip` lies along the shadow ray from `origin` in the
    /// grid's direction: [`MeshBvh::occluded_except`]'s verdict.
    pub fn occluded(&self, bvh: &MeshBvh, origin: Vec3, wi: Vec3, skip: Option<u32>) -> bool {
        let q = (Vec2::new(origin.dot(self.u), origin.dot(self.v)) - self.lo) / self.cell;
        let side = self.side as f32;
        // Off the grid, where no triangle's padded box reaches.
        if !(q.x >= 0.0 && q.y >= 0.0 && q.x < side && q.y < side) {
            return false;
        }
        bvh.occluded_among(origin, wi, skip, self.lists.at(q.x as u32, q.y as u32))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::render::MeshAsset;
    use crate::mesh::shapes;
    use crate::test_rng::uniform;

    /// Shadow rays from `n` points on and around the mesh (and a few far off it): the
    /// grid's verdict against the hierarchy's, with and without a triangle skipped. Returns
    /// how many the hierarchy found occluded.
    fn agree(asset: &MeshAsset, wi: Vec3, n: usize) -> usize {
        let bins = LightBins::build(&asset.bvh, wi).expect("a grid");
        let mut rng = uniform(n as u64);
        let (mut occluded, mut grazing) = (0, 0);
        let triangles = asset.mesh.triangles.len() as u32;
        for k in 0..n {
            // A point on a random triangle, nudged off it, or anywhere in a box around the mesh.
            let tri = ((rng() + 1.0) / 2.0 * triangles as f32) as u32 % triangles;
            let [a, b, c] =
                asset.mesh.triangles[tri as usize].map(|i| asset.mesh.positions[i as usize]);
            let (s, t) = ((rng() + 1.0) / 2.0, (rng() + 1.0) / 2.0);
            let (s, t) = if s + t > 1.0 {
                (1.0 - s, 1.0 - t)
            } else {
                (s, t)
            };
            let on = a + (b - a) * s + (c - a) * t;
            let origin = if k % 4 == 3 {
                asset.centre + Vec3::new(rng(), rng(), rng()) * 2.0 * asset.radius
            } else {
                on + Vec3::new(rng(), rng(), rng()) * 1e-4 * asset.radius
            };
            let skip = (k % 2 == 0).then_some(tri);
            let walked = asset.bvh.occluded_except(origin, wi, skip);
            let binned = bins.occluded(&asset.bvh, origin, wi, skip);
            if binned != walked {
                // Never a hit the hierarchy finds and the grid misses: only one its traversal
                // drops, from a ray starting within a hair of a surface and running into it.
                assert!(
                    !walked,
                    "from {origin} along {wi} skipping {skip:?}: the grid missed"
                );
                let nearest = asset.bvh.nearest_for_test(origin, wi, skip);
                assert!(
                    nearest < 1e-3 * asset.radius,
                    "from {origin}: a hit at {nearest}"
                );
                grazing += 1;
            }
            occluded += walked as usize;
        }
        // Of the rays this test starts within a ten-thousandth of the mesh's size of a
        // surface (three in four), the hierarchy drops under 2 %.
        assert!(grazing * 50 <= n, "{grazing} of {n} rays disagree");
        occluded
    }

    #[test]
    fn binned_shadow_rays_agree_with_the_hierarchy() {
        for mesh in [
            shapes::icosphere(2),
            shapes::icosphere(3),
            shapes::box_on_plane(),
        ] {
            let asset = MeshAsset::new(mesh);
            let mut rng = uniform(7);
            for _ in 0..6 {
                let wi = Vec3::new(rng(), rng(), rng()).normalize();
                let occluded = agree(&asset, wi, 20_000);
                // Both verdicts are exercised.
                assert!(occluded > 1000 && occluded < 19_000, "{occluded} occluded");
            }
            // Along an axis, where the plane's axes are the world's.
            agree(&asset, Vec3::Y, 5_000);
        }
    }

    #[test]
    fn a_large_mesh_is_left_to_the_hierarchy() {
        let asset = MeshAsset::new(shapes::icosphere(4));
        assert!(
            LightBins::build(&asset.bvh, Vec3::Y).is_none(),
            "5 120 triangles"
        );
    }

    #[test]
    fn a_mesh_far_from_the_origin_keeps_its_verdicts() {
        let mut mesh = shapes::icosphere(1);
        for p in &mut mesh.positions {
            *p += Vec3::new(5.0e3, -2.0e3, 1.0e3);
        }
        let asset = MeshAsset::new(mesh);
        agree(&asset, Vec3::new(0.3, 0.8, -0.5).normalize(), 20_000);
    }
}
