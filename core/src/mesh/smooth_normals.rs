//! Smooth vertex normals for meshes whose file has none: each vertex's normal is the sum of
//! the un-normalised cross products of the triangles around it, so each face counts by its
//! area (the common "area-weighted" vertex normal).

use glam::Vec3;

/// The area-weighted normal of every vertex; a vertex no triangle uses gets +Z.
pub fn area_weighted(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec<Vec3> {
    let mut sum = vec![Vec3::ZERO; positions.len()];
    for &[a, b, c] in triangles {
        let (pa, pb, pc) = (
            positions[a as usize],
            positions[b as usize],
            positions[c as usize],
        );
        let n = (pb - pa).cross(pc - pa);
        for i in [a, b, c] {
            sum[i as usize] += n;
        }
    }
    sum.into_iter()
        .map(|n| n.try_normalize().unwrap_or(Vec3::Z))
        .collect()
}

/// Replaces every zero normal of a mesh (its `positions`, `triangles` and `normals`) by its
/// area-weighted normal.
pub(crate) fn fill_zero_normals(positions: &[Vec3], triangles: &[[u32; 3]], normals: &mut [Vec3]) {
    let made = area_weighted(positions, triangles);
    for (n, m) in normals.iter_mut().zip(made) {
        if *n == Vec3::ZERO {
            *n = m;
        }
    }
}
