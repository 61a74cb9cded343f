//! The mesh's triangles in a bounding volume hierarchy, for closest-hit camera rays and
//! any-hit shadow rays.
//!
//! The hierarchy is the `obvhs` crate's compressed-wide BVH (CWBVH, Ylitie et al. 2017, "Efficient
//! Incoherent Ray Traversal on GPUs Through Compressed Wide BVHs"), built by PLOC (Meister &
//! Bittner 2018). Each triangle's box is padded by a millionth of the mesh's size, so that a
//! flat mesh (a single plane: boxes without thickness) still gives boxes a ray can enter.
//! Triangles are stored in the hierarchy's leaf order, in the Möller–Trumbore layout, so a
//! leaf's triangles sit together in memory.

use super::triangle_mesh::Mesh;
use glam::{Vec2, Vec3, Vec3A};
use obvhs::aabb::Aabb;
use obvhs::bvh2::reinsertion::ReinsertionOptimizer;
use obvhs::cwbvh::CwBvh;
use obvhs::cwbvh::bvh2_to_cwbvh::bvh2_to_cwbvh;
use obvhs::ploc::PlocBuilder;
use obvhs::ray::{Ray, RayHit};
use obvhs::rt_triangle::RtTriangle;
use obvhs::triangle::Triangle;
use obvhs::{Boundable, BvhBuildParams};

/// A CWBVH over `primitives`, as `obvhs::cwbvh::builder::build_cwbvh` builds it (PLOC, then
/// reinsertion, then the wide conversion), without its build timer: the crate's helper reads
/// `std::time::Instant`, which panics in the browser's WebAssembly.
fn build_cwbvh<T: Boundable>(primitives: &[T], config: BvhBuildParams) -> CwBvh {
    let indices = (0..primitives.len() as u32).collect();
    let mut bvh2 = PlocBuilder::with_capacity(primitives.len()).build(
        config.ploc_search_distance,
        primitives,
        indices,
        config.sort_precision,
        config.search_depth_threshold,
    );
    ReinsertionOptimizer::default().run(&mut bvh2, config.reinsertion_batch_ratio, None);
    let cwbvh = bvh2_to_cwbvh(&bvh2, config.max_prims_per_leaf.clamp(1, 3), true, false);
    #[cfg(debug_assertions)]
    {
        bvh2.validate(primitives, false, config.pre_split);
        cwbvh.validate(primitives, false);
    }
    cwbvh
}

/// A triangle with its box grown by `pad` on every side.
struct Padded {
    triangle: Triangle,
    pad: Vec3A,
}

impl Boundable for Padded {
    fn aabb(&self) -> Aabb {
        let b = self.triangle.aabb();
        Aabb::new(b.min - self.pad, b.max + self.pad)
    }
}

/// The ray from `origin` along `dir` beyond `t_min`. A component of −0 becomes +0: the
/// traversal picks the order of a node's children by the direction's sign bits, and a −0
/// (from negating an axis, e.g. −Z) skips every child.
fn ray(origin: Vec3, dir: Vec3, t_min: f32) -> Ray {
    let dir = Vec3A::from(dir) + Vec3A::ZERO;
    Ray::new(origin.into(), dir, t_min, f32::INFINITY)
}

/// A closest hit: the triangle (its index in the mesh), the distance along the ray, and the
/// barycentric weights (w0, w1, w2) of the triangle's three vertices at the hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// The triangle's index in [`Mesh::triangles`].
    pub triangle: u32,
    /// Distance along the (unit) ray direction.
    pub t: f32,
    /// Barycentric weights of vertices 0, 1 and 2.
    pub weights: Vec3,
}

/// The hierarchy and the triangles in its leaf order.
pub struct MeshBvh {
    bvh: CwBvh,
    /// Leaf-order triangles, ready to intersect.
    triangles: Vec<RtTriangle>,
    /// Leaf-order index → the triangle's index in the mesh.
    original: Vec<u32>,
}

impl MeshBvh {
    /// Builds the hierarchy over every triangle of `mesh` (a few tens of milliseconds per
    /// 100 000 triangles; see CONTRIBUTING.md's Speed).
    pub fn build(mesh: &Mesh) -> Self {
        let a = |v: Vec3| Vec3A::from(v);
        let tris: Vec<Triangle> = mesh
            .triangles
            .iter()
            .map(|&[i, j, k]| Triangle {
                v0: a(mesh.positions[i as usize]),
                v1: a(mesh.positions[j as usize]),
                v2: a(mesh.positions[k as usize]),
            })
            .collect();
        let (lo, hi) = mesh.bounds();
        let pad = Vec3A::splat(((hi - lo).max_element() * 1e-6).max(f32::MIN_POSITIVE * 1e6));
        let padded: Vec<Padded> = tris
            .iter()
            .map(|&triangle| Padded { triangle, pad })
            .collect();
        let bvh = build_cwbvh(&padded, BvhBuildParams::fast_build());
        let original = bvh.primitive_indices.clone();
        let triangles = original
            .iter()
            .map(|&i| RtTriangle::from(&tris[i as usize]))
            .collect();
        Self {
            bvh,
            triangles,
            original,
        }
    }

    /// The closest triangle along the ray from `origin` in unit direction `dir`, beyond
    /// `t_min`.
    pub fn closest(&self, origin: Vec3, dir: Vec3, t_min: f32) -> Option<Hit> {
        let ray = ray(origin, dir, t_min);
        let mut hit = RayHit::none();
        let triangles = &self.triangles;
        if !self
            .bvh
            .ray_traverse(ray, &mut hit, |r, id| triangles[id].intersect(r))
        {
            return None;
        }
        Some(self.hit(&ray, hit.primitive_id as usize, hit.t))
    }

    /// The closest of the triangles `candidates` names (positions in leaf order, see
    /// [`MeshBvh::leaf_vertices`]) along the ray from `origin` in unit direction `dir`, beyond
    /// `t_min`: the same ray, the same intersection test and the same rule for a nearer hit as
    /// [`MeshBvh::closest`], over a subset known to hold every triangle the ray can meet, so
    /// the two agree wherever the ray's closest hit is one triangle. What
    /// [`Self::closest_among_sorted`] is held to.
    #[cfg(test)]
    pub(crate) fn closest_among(
        &self,
        origin: Vec3,
        dir: Vec3,
        t_min: f32,
        candidates: &[u32],
    ) -> Option<Hit> {
        let mut ray = ray(origin, dir, t_min);
        let mut nearest = None;
        for &leaf in candidates {
            let t = self.triangles[leaf as usize].intersect(&ray);
            if t < ray.tmax {
                nearest = Some(leaf as usize);
                ray.tmax = t;
            }
        }
        // The barycentrics read the ray's origin and direction alone, not its bounds.
        nearest.map(|leaf| self.hit(&ray, leaf, ray.tmax))
    }

    /// [`Self::closest_among`] over candidates ordered by `near`, a lower bound of each one's
    /// distance from `origin` (of any point of it), with their lead: it stops at the first
    /// candidate that lies beyond the nearest hit so far. The same hit as
    /// [`Self::closest_among`] over the same triangles in leaf order: the nearest, and of
    /// hits at the same distance the first in leaf order.
    pub(crate) fn closest_among_sorted(
        &self,
        origin: Vec3,
        dir: Vec3,
        t_min: f32,
        (candidates, near): (&[u32], &[f32]),
    ) -> Option<Hit> {
        let mut ray = ray(origin, dir, t_min);
        let mut nearest: Option<u32> = None;
        for (&leaf, &bound) in candidates.iter().zip(near) {
            if bound > ray.tmax {
                break;
            }
            let t = self.triangles[leaf as usize].intersect(&ray);
            let nearer = match nearest {
                None => t < ray.tmax,
                Some(best) => t < ray.tmax || (t == ray.tmax && leaf < best),
            };
            if nearer {
                nearest = Some(leaf);
                ray.tmax = t;
            }
        }
        nearest.map(|leaf| self.hit(&ray, leaf as usize, ray.tmax))
    }

    /// A hit of `ray` on the triangle at `leaf` in leaf order, `t` along it.
    fn hit(&self, ray: &Ray, leaf: usize, t: f32) -> Hit {
        let uv: Vec2 = self.triangles[leaf].compute_barycentric(ray);
        Hit {
            triangle: self.original[leaf],
            t,
            weights: Vec3::new(1.0 - uv.x - uv.y, uv.x, uv.y),
        }
    }

    /// Each triangle's three vertices, in leaf order (the order the bins number them by).
    pub(crate) fn leaf_vertices(&self) -> impl ExactSizeIterator<Item = [Vec3; 3]> + '_ {
        self.triangles.iter().map(|t| {
            let (v0, e1, e2) = (Vec3::from(t.v0), Vec3::from(t.e1), Vec3::from(t.e2));
            // RtTriangle's layout: e1 = v0 − v1, e2 = v2 − v0.
            [v0, v0 - e1, v0 + e2]
        })
    }

    /// Whether anything lies along the ray from `origin` in unit direction `dir` beyond
    /// `t_min`: a shadow ray toward a directional light, stopping at the first hit.
    pub fn occluded(&self, origin: Vec3, dir: Vec3, t_min: f32) -> bool {
        let ray = ray(origin, dir, t_min);
        let triangles = &self.triangles;
        !self
            .bvh
            .ray_traverse_miss(ray, |r, id| triangles[id].intersect(r))
    }

    /// Whether anything but triangle `skip` lies along the ray from `origin` in unit
    /// direction `dir`: a shadow ray that leaves its own triangle as Cycles' does
    /// (`ray->self.prim`), with no distance to tune.
    pub fn occluded_except(&self, origin: Vec3, dir: Vec3, skip: Option<u32>) -> bool {
        let ray = ray(origin, dir, 0.0);
        !self
            .bvh
            .ray_traverse_miss(ray, |r, leaf| self.t_except(r, leaf, skip))
    }

    /// [`Self::occluded_except`] for a ray that stops `reach` along it: a shadow ray toward
    /// a point light, which what lies beyond the light cannot shadow.
    pub fn occluded_except_within(
        &self,
        origin: Vec3,
        dir: Vec3,
        skip: Option<u32>,
        reach: f32,
    ) -> bool {
        let dir_a = Vec3A::from(dir) + Vec3A::ZERO;
        let ray = Ray::new(origin.into(), dir_a, 0.0, reach.max(0.0));
        !self
            .bvh
            .ray_traverse_miss(ray, |r, leaf| self.t_except(r, leaf, skip))
    }

    /// Where `ray` meets the triangle at `leaf` in leaf order, infinity for a miss or where
    /// the triangle is `skip` (an index in the mesh): the test every shadow ray makes.
    fn t_except(&self, ray: &Ray, leaf: usize, skip: Option<u32>) -> f32 {
        if skip == Some(self.original[leaf]) {
            f32::INFINITY
        } else {
            self.triangles[leaf].intersect(ray)
        }
    }

    /// Whether any of the triangles `candidates` names (positions in leaf order) but `skip`
    /// (a triangle's index in the mesh) lies along the ray from `origin` in unit direction
    /// `dir`: [`MeshBvh::occluded_except`]'s test over a subset known to hold every triangle
    /// the ray can meet, so the two agree.
    pub(crate) fn occluded_among(
        &self,
        origin: Vec3,
        dir: Vec3,
        skip: Option<u32>,
        candidates: &[u32],
    ) -> bool {
        let ray = ray(origin, dir, 0.0);
        candidates
            .iter()
            .any(|&leaf| self.t_except(&ray, leaf as usize, skip) < ray.tmax)
    }

    /// The nearest distance along the ray at which any triangle but `skip` lies, by testing
    /// every one: what the hierarchies' answers are held against.
    #[cfg(test)]
    pub(crate) fn nearest_for_test(&self, origin: Vec3, dir: Vec3, skip: Option<u32>) -> f32 {
        let ray = ray(origin, dir, 0.0);
        (0..self.triangles.len())
            .map(|leaf| self.t_except(&ray, leaf, skip))
            .fold(f32::INFINITY, f32::min)
    }

    /// Bytes held by the hierarchy and its triangles.
    pub fn bytes(&self) -> usize {
        self.bvh.nodes.len() * std::mem::size_of_val(&self.bvh.nodes[0])
            + self.triangles.len() * std::mem::size_of::<RtTriangle>()
            + self.original.len() * 4
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad() -> Mesh {
        Mesh {
            positions: vec![
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
            ],
            normals: vec![Vec3::Z; 4],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            ..Mesh::default()
        }
    }

    #[test]
    fn closest_hits_report_the_triangle_distance_and_weights_of_the_hit_point() {
        let mesh = quad();
        let bvh = MeshBvh::build(&mesh);
        for (x, y) in [(0.7, 0.2), (0.2, 0.7), (0.5, 0.49), (0.9, 0.95)] {
            let origin = Vec3::new(x, y, 2.0);
            let hit = bvh.closest(origin, -Vec3::Z, 0.0).expect("over the quad");
            assert!((hit.t - 2.0).abs() < 1e-5);
            let [a, b, c] =
                mesh.triangles[hit.triangle as usize].map(|i| mesh.positions[i as usize]);
            let p = a * hit.weights.x + b * hit.weights.y + c * hit.weights.z;
            assert!(
                (p - Vec3::new(x, y, 0.0)).length() < 1e-5,
                "{p} for ({x}, {y})"
            );
            assert_eq!(hit.triangle, if x > y { 0 } else { 1 });
        }
        assert!(
            bvh.closest(Vec3::new(1.5, 0.5, 2.0), -Vec3::Z, 0.0)
                .is_none()
        );
        assert!(
            bvh.closest(Vec3::new(0.5, 0.5, 2.0), Vec3::Z, 0.0)
                .is_none()
        );
    }

    #[test]
    fn shadow_rays_stop_at_anything_in_the_way() {
        let bvh = MeshBvh::build(&quad());
        for (x, y) in [(0.3, 0.6), (0.6, 0.3)] {
            assert!(bvh.occluded(Vec3::new(x, y, -1.0), Vec3::Z, 0.0));
            assert!(
                bvh.occluded(Vec3::new(x, y, 1.0), -Vec3::Z, 0.0),
                "−0 components"
            );
            assert!(!bvh.occluded(Vec3::new(x, y, 1.0), Vec3::Z, 0.0));
            // t_min skips what lies closer.
            assert!(!bvh.occluded(Vec3::new(x, y, -1.0), Vec3::Z, 1.5));
        }
        assert!(!bvh.occluded(Vec3::new(2.0, 0.5, -1.0), Vec3::Z, 0.0));
    }
}
