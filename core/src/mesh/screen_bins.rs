//! Camera rays' closest hits by screen-space binning: every camera ray leaves the one eye, so
//! a triangle a ray through image point q meets projects to a region of the image holding q.
//! Each triangle is listed in the tiles its projected triangle overlaps, nearest first, and a
//! ray tests only its tile's triangles, with the hierarchy's own intersection test and
//! nearer-hit rule, stopping at the first that lies beyond the nearest hit so far
//! (`MeshBvh::closest_among_sorted`), instead of walking the hierarchy.
//!
//! Why the list is complete: a hit point is a convex combination of the triangle's vertices,
//! and where all three lie in front of the eye the perspective projection keeps it inside the
//! projected triangle; a tile lists every triangle whose projection overlaps the tile grown
//! by a pixel (against the rounding of projection and ray), found by its bounding box and
//! then by the separating axes of its three edges. A triangle with a vertex at or behind the
//! eye's plane has no bounded projection and is tested by every ray. Why stopping early is
//! exact: a triangle's distance from the eye is at least its bounding box's, which orders the
//! list (made a thousandth smaller against the rounding of the hit's distance), so no later
//! triangle can be hit nearer. Where a tile would hold many triangles
//! (a dense mesh, small on screen) the hierarchy is quicker, so [`ScreenBins::build`] declines
//! and the tracer walks the hierarchy as before: either way, the same hits.

use super::bvh::{Hit, MeshBvh};
use super::camera::Camera;
use super::grid_lists::{GridLists, Rect, cells_in, triangle_meets_box};
use glam::{Vec2, Vec3};

/// A tile's side, in pixels.
const TILE: u32 = 4;
/// A projected coordinate past which the edge test is not trusted to a pixel (f32's rounding
/// at 1e5 is under 0.01 px): such a triangle is listed in its whole box.
const EDGE_TEST_REACH: f32 = 1e5;
/// The most triangles a tile may hold on average before the hierarchy is the quicker way.
pub const MAX_MEAN_PER_TILE: usize = 24;

/// The triangles each tile of the image can show (see the module).
pub struct ScreenBins {
    /// Tiles across.
    tiles_x: u32,
    /// Tiles down.
    tiles_y: u32,
    /// Each tile's triangles by their position in leaf order, nearest first, with the
    /// triangles every ray must test among them.
    lists: GridLists,
    /// Each entry's lower bound on its triangle's distance from the eye.
    near: Vec<f32>,
}

impl ScreenBins {
    /// The bins for `camera` over a `size`-pixel square image, or `None` where a tile would
    /// hold more than [`MAX_MEAN_PER_TILE`] triangles on average or the camera is not a
    /// pinhole (an orthographic camera's rays share no eye).
    pub fn build(bvh: &MeshBvh, camera: &Camera, size: u32) -> Option<Self> {
        if !camera.is_pinhole() {
            return None;
        }
        let tiles_x = size.div_ceil(TILE).max(1);
        let tiles_y = tiles_x;
        let budget = ((tiles_x * tiles_y) as usize).saturating_mul(MAX_MEAN_PER_TILE);
        // Each triangle's box of tiles in leaf order; those with no bounded projection in
        // every tile.
        let leaves = bvh.leaf_vertices().len();
        let mut rects = Vec::new();
        let mut projected: Vec<Option<[Vec2; 3]>> = vec![None; leaves];
        let mut near = vec![0.0f32; leaves];
        let mut total = 0usize;
        for (leaf, v) in bvh.leaf_vertices().enumerate() {
            near[leaf] = box_distance(camera.eye, v) * (1.0 - 1e-3);
            let rect = match tile_rect(camera, size, v, tiles_x, tiles_y) {
                None => (0, 0, tiles_x - 1, tiles_y - 1),
                Some(Some((rect, q))) => {
                    projected[leaf] = Some(q);
                    rect
                }
                Some(None) => continue, // Off the image: no camera ray meets it.
            };
            total += cells_in(rect);
            if total > budget {
                return None;
            }
            rects.push((leaf as u32, rect));
        }
        let touches = |leaf: u32, tx: u32, ty: u32| match &projected[leaf as usize] {
            None => true,
            Some(q) => overlaps(q, tx, ty),
        };
        let mut lists = GridLists::build(tiles_x, tiles_y, &rects, touches)?;
        let near = lists.sort_by_key(&near);
        Some(Self {
            tiles_x,
            tiles_y,
            lists,
            near,
        })
    }

    /// The closest hit beyond `t_min` of the camera ray through image point (x, y) (pixels,
    /// y down), in unit direction `dir` from `camera`'s eye.
    pub fn closest(
        &self,
        bvh: &MeshBvh,
        camera: &Camera,
        (x, y): (f32, f32),
        dir: Vec3,
        t_min: f32,
    ) -> Option<Hit> {
        let tx = ((x / TILE as f32) as u32).min(self.tiles_x - 1);
        let ty = ((y / TILE as f32) as u32).min(self.tiles_y - 1);
        let candidates = self.lists.keyed_at(&self.near, tx, ty);
        bvh.closest_among_sorted(camera.eye, dir, t_min, candidates)
    }
}

/// The distance from `p` to the bounding box of triangle `v`: at most that of any point of
/// the triangle.
fn box_distance(p: Vec3, v: [Vec3; 3]) -> f32 {
    let lo = v[0].min(v[1]).min(v[2]);
    let hi = v[0].max(v[1]).max(v[2]);
    (lo - p).max(p - hi).max(Vec3::ZERO).length()
}

/// Whether projected triangle `q` (pixels) overlaps tile (tx, ty) grown by a pixel: no edge
/// of the triangle has the whole tile on its far side (its box already overlaps the tile's).
fn overlaps(q: &[Vec2; 3], tx: u32, ty: u32) -> bool {
    if q.iter().any(|p| p.abs().max_element() > EDGE_TEST_REACH) {
        return true;
    }
    let lo = Vec2::new((tx * TILE) as f32, (ty * TILE) as f32) - 1.0;
    triangle_meets_box(q, lo, lo + (TILE + 2) as f32)
}

/// The tiles the projection of triangle `v` touches, padded by a pixel, and the projected
/// triangle: `Some(None)` where it lies off the image, `None` where a vertex is not in front
/// of the eye (or projects to no finite point).
fn tile_rect(
    camera: &Camera,
    size: u32,
    v: [Vec3; 3],
    tiles_x: u32,
    tiles_y: u32,
) -> Option<Option<(Rect, [Vec2; 3])>> {
    let mut lo = Vec2::splat(f32::INFINITY);
    let mut hi = Vec2::splat(f32::NEG_INFINITY);
    let mut projected = [Vec2::ZERO; 3];
    for (p, out) in v.into_iter().zip(&mut projected) {
        let q = camera.project(p, size)?;
        if !q.is_finite() {
            return None;
        }
        *out = q;
        lo = lo.min(q);
        hi = hi.max(q);
    }
    let s = size as f32;
    let (lo, hi) = (lo - 1.0, hi + 1.0);
    if hi.x < 0.0 || hi.y < 0.0 || lo.x > s || lo.y > s {
        return Some(None);
    }
    let tile = |c: f32, n: u32| ((c.max(0.0) / TILE as f32) as u32).min(n - 1);
    let rect = (
        tile(lo.x, tiles_x),
        tile(lo.y, tiles_y),
        tile(hi.x, tiles_x),
        tile(hi.y, tiles_y),
    );
    Some(Some((rect, projected)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::camera::Orbit;
    use crate::mesh::render::MeshAsset;
    use crate::mesh::shapes;
    use crate::test_rng::uniform;

    /// Every ray through `n` random image points of a `size` image: the bins' hit against
    /// the hierarchy's. The same triangle at the same t, or (a ray through an edge two
    /// triangles share) another triangle at the same t; a miss for a miss.
    fn agree(asset: &MeshAsset, camera: &Camera, size: u32, bins: &ScreenBins, n: usize) {
        let mut rng = uniform(size as u64);
        let s = size as f32;
        let mut ties = 0;
        for _ in 0..n {
            let (x, y) = ((rng() + 1.0) / 2.0 * s, (rng() + 1.0) / 2.0 * s);
            let (_, dir) = camera.ray(x, y, size);
            let walked = asset.bvh.closest(camera.eye, dir, 0.0);
            let binned = bins.closest(&asset.bvh, camera, (x, y), dir, 0.0);
            match (walked, binned) {
                (None, None) => {}
                (Some(a), Some(b)) if a.triangle == b.triangle => {
                    assert_eq!((a.t, a.weights), (b.t, b.weights), "at ({x}, {y})");
                }
                (Some(a), Some(b)) if a.t == b.t => ties += 1,
                (a, b) => panic!("at ({x}, {y}): the hierarchy {a:?}, the bins {b:?}"),
            }
        }
        assert!(ties * 1000 <= n, "{ties} ties in {n}");
    }

    #[test]
    fn binned_camera_rays_hit_what_the_hierarchy_hits() {
        for (mesh, orbits) in [
            (
                shapes::icosphere(2),
                vec![(20.0, 20.0), (-170.0, -80.0), (90.0, 5.0)],
            ),
            (
                shapes::box_on_plane(),
                vec![(20.0, 20.0), (45.0, 60.0), (0.0, 0.0)],
            ),
        ] {
            let asset = MeshAsset::new(mesh);
            for (azimuth, elevation) in orbits {
                let orbit = Orbit { azimuth, elevation };
                let camera = Camera::framing(orbit, asset.centre, asset.radius);
                for size in [96, 133, 192, 512] {
                    let bins = ScreenBins::build(&asset.bvh, &camera, size).expect("few per tile");
                    agree(&asset, &camera, size, &bins, 20_000);
                }
            }
        }
    }

    #[test]
    fn a_tiles_nearest_first_list_finds_the_hit_every_triangle_in_leaf_order_finds() {
        // The same triangle, distance and weights, to the bit, ties included: the list holds
        // every triangle a ray can meet, and stopping early drops none that could be nearer.
        for (mesh, orbit) in [
            (shapes::icosphere(2), (20.0, 20.0)),
            (shapes::box_on_plane(), (45.0, 60.0)),
            (shapes::box_on_plane(), (0.0, 0.0)),
        ] {
            let asset = MeshAsset::new(mesh);
            let all: Vec<u32> = (0..asset.mesh.triangles.len() as u32).collect();
            let (azimuth, elevation) = orbit;
            let camera = Camera::framing(Orbit { azimuth, elevation }, asset.centre, asset.radius);
            for size in [96, 192] {
                let bins = ScreenBins::build(&asset.bvh, &camera, size).expect("few per tile");
                let mut rng = uniform(u64::from(size));
                let s = size as f32;
                let mut hits = 0;
                for _ in 0..20_000 {
                    let (x, y) = ((rng() + 1.0) / 2.0 * s, (rng() + 1.0) / 2.0 * s);
                    let (_, dir) = camera.ray(x, y, size);
                    let every = asset.bvh.closest_among(camera.eye, dir, 0.0, &all);
                    let binned = bins.closest(&asset.bvh, &camera, (x, y), dir, 0.0);
                    assert_eq!(binned, every, "at ({x}, {y})");
                    hits += usize::from(every.is_some());
                }
                assert!(hits > 300, "{hits} hits");
            }
        }
    }

    #[test]
    fn the_edge_test_keeps_every_tile_a_triangle_crosses_and_drops_those_it_misses() {
        // A right triangle over tiles 0..4 each way (16 px): its hypotenuse runs from (0, 16)
        // to (16, 0), so the tile at (3, 3) (pixels 12–16) lies beyond it, grown by a pixel.
        let q = [
            Vec2::new(0.0, 0.0),
            Vec2::new(16.0, 0.0),
            Vec2::new(0.0, 16.0),
        ];
        assert!(overlaps(&q, 0, 0) && overlaps(&q, 3, 0) && overlaps(&q, 1, 2));
        assert!(!overlaps(&q, 3, 3));
        // Grazed within the pixel of growth: kept.
        assert!(overlaps(&q, 2, 2));
        // A triangle in a line, or one too far out to trust, is kept everywhere in its box.
        let line = [
            Vec2::new(0.0, 0.0),
            Vec2::new(8.0, 8.0),
            Vec2::new(16.0, 16.0),
        ];
        assert!(overlaps(&line, 3, 0));
        let far = [
            Vec2::new(0.0, 0.0),
            Vec2::new(2e5, 0.0),
            Vec2::new(0.0, 2e5),
        ];
        assert!(overlaps(&far, 3000, 3000));
    }

    #[test]
    fn an_eye_inside_the_mesh_tests_what_lies_behind_it_everywhere() {
        let asset = MeshAsset::new(shapes::icosphere(0));
        let mut camera = Camera::framing(Orbit::default(), asset.centre, asset.radius);
        // Inside the sphere: triangles on every side, some behind the eye's plane.
        camera.eye = asset.centre + camera.back * (0.3 * asset.radius);
        let bins = ScreenBins::build(&asset.bvh, &camera, 64).expect("20 triangles");
        let tiles = |leaf| {
            (0..bins.tiles_y)
                .all(|y| (0..bins.tiles_x).all(|x| bins.lists.at(x, y).contains(&leaf)))
        };
        let everywhere = (0..20).filter(|&leaf| tiles(leaf));
        assert!(
            everywhere.count() >= 5,
            "triangles behind the eye go in every tile"
        );
        agree(&asset, &camera, 64, &bins, 20_000);
        // Every ray from inside a closed sphere hits it.
        let (_, dir) = camera.ray(1.0, 63.0, 64);
        assert!(
            bins.closest(&asset.bvh, &camera, (1.0, 63.0), dir, 0.0)
                .is_some()
        );
    }

    #[test]
    fn a_dense_mesh_small_on_screen_is_left_to_the_hierarchy() {
        let asset = MeshAsset::new(shapes::icosphere(5));
        let camera = Camera::framing(Orbit::default(), asset.centre, asset.radius);
        assert!(ScreenBins::build(&asset.bvh, &camera, 16).is_none());
        assert!(ScreenBins::build(&asset.bvh, &camera, 1024).is_some());
    }
}
