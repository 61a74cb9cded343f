//! Camera rays' closest hits by screen-space binning: every camera ray leaves the one eye, so
//! a triangle a ray through image point q meets projects to a region of the image holding q.
//! Each triangle is listed in the tiles its projection's bounding box touches, and a ray
//! tests only its tile's triangles, with the hierarchy's own intersection test and nearer-hit
//! rule (`MeshBvh::closest_among`), instead of walking the hierarchy.
//!
//! Why the list is complete: a hit point is a convex combination of the triangle's vertices,
//! and where all three lie in front of the eye the perspective projection keeps it inside the
//! projected triangle, so inside its bounding box; the box is padded by a pixel against the
//! rounding of projection and ray. A triangle with a vertex at or behind the eye's plane has
//! no bounded projection and is tested by every ray. Where a tile would hold many triangles
//! (a dense mesh, small on screen) the hierarchy is quicker, so [`ScreenBins::build`] declines
//! and the tracer walks the hierarchy as before: either way, the same hits.

use super::bvh::{Hit, MeshBvh};
use super::camera::Camera;
use super::grid_lists::{GridLists, Rect, cells_in};
use glam::Vec3;

/// A tile's side, in pixels.
const TILE: u32 = 8;
/// The most triangles a tile may hold on average before the hierarchy is the quicker way.
pub const MAX_MEAN_PER_TILE: usize = 24;

/// The triangles each tile of the image can show (see the module).
pub struct ScreenBins {
    /// Tiles across.
    tiles_x: u32,
    /// Tiles down.
    tiles_y: u32,
    /// Each tile's triangles by their position in leaf order, ascending, with the triangles
    /// every ray must test among them.
    lists: GridLists,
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
        // Each triangle's tiles in leaf order, so each list is ascending: those with no
        // bounded projection in every tile.
        let mut rects = Vec::new();
        let mut total = 0usize;
        for (leaf, v) in bvh.leaf_vertices().enumerate() {
            let rect = match tile_rect(camera, size, v, tiles_x, tiles_y) {
                None => (0, 0, tiles_x - 1, tiles_y - 1),
                Some(Some(rect)) => rect,
                Some(None) => continue, // Off the image: no camera ray meets it.
            };
            total += cells_in(rect);
            if total > budget {
                return None;
            }
            rects.push((leaf as u32, rect));
        }
        Some(Self {
            tiles_x,
            tiles_y,
            lists: GridLists::build(tiles_x, tiles_y, &rects)?,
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
        bvh.closest_among(camera.eye, dir, t_min, self.lists.at(tx, ty))
    }
}

/// The tiles the projection of triangle `v` touches, padded by a pixel: `Some(None)` where it
/// lies off the image, `None` where a vertex is not in front of the eye (or projects to no
/// finite point).
fn tile_rect(
    camera: &Camera,
    size: u32,
    v: [Vec3; 3],
    tiles_x: u32,
    tiles_y: u32,
) -> Option<Option<Rect>> {
    let mut lo = glam::Vec2::splat(f32::INFINITY);
    let mut hi = glam::Vec2::splat(f32::NEG_INFINITY);
    for p in v {
        let q = camera.project(p, size)?;
        if !q.is_finite() {
            return None;
        }
        lo = lo.min(q);
        hi = hi.max(q);
    }
    let s = size as f32;
    let (lo, hi) = (lo - 1.0, hi + 1.0);
    if hi.x < 0.0 || hi.y < 0.0 || lo.x > s || lo.y > s {
        return Some(None);
    }
    let tile = |c: f32, n: u32| ((c.max(0.0) / TILE as f32) as u32).min(n - 1);
    Some(Some((
        tile(lo.x, tiles_x),
        tile(lo.y, tiles_y),
        tile(hi.x, tiles_x),
        tile(hi.y, tiles_y),
    )))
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
