//! The window's linked views on a mesh: what a technique changes against `harsh`, defined as
//! [`crate::shading::changes`] defines it on the sphere, per pixel of a [`MeshGeometry`].
//!
//! A pixel is **lit** when Ng·ωi > 0 for its first sample (the facet normal, turned toward the
//! camera, and the light in the world), and **changed** when its displayed value moves by more
//! than [`changes::THRESHOLD`] against `harsh`'s. Both renders multiply by the same shadow
//! rays, so a pixel in a cast shadow is counted lit but can never change. The band and the
//! reach read as on the sphere: cos(x + y) = Ng·ωi against the technique's d(x) at
//! cos x = Ng·Ns.

use super::render::{MeshAsset, MeshGeometry, Shadows};
use crate::params::Params;
use crate::shading::changes::{self, Changes};
use crate::shading::preview::Scene;
use crate::technique::Technique;
use crate::technique_ref::TechniqueRef;
use glam::Vec3;

/// ωi in the world: the scene's camera-space light seen from `geometry`'s camera (a point
/// light's ωi is each pixel's own, from its position).
pub fn light_in_world(geometry: &MeshGeometry, asset: &MeshAsset, scene: &Scene) -> Vec3 {
    geometry
        .view
        .camera(asset)
        .to_world(scene.light.direction())
}

/// The radiance of `harsh` on `geometry` under `shadows`, the baseline [`changes()`] compares
/// with.
pub fn baseline(
    geometry: &MeshGeometry,
    asset: &MeshAsset,
    params: &Params,
    scene: &Scene,
    shadows: &Shadows,
) -> Vec<f32> {
    let harsh = TechniqueRef::from(Technique::Harsh);
    geometry.shade(asset, &harsh, params, scene, shadows)
}

/// How `radiance` (a technique's [`MeshGeometry::shade`]) differs from `harsh`'s (see the
/// module).
///
/// # Panics
/// If `radiance` or `harsh` does not hold one value per pixel of `geometry`.
pub fn changes(
    (geometry, asset): (&MeshGeometry, &MeshAsset),
    technique: &TechniqueRef,
    params: &Params,
    scene: &Scene,
    radiance: &[f32],
    harsh: &[f32],
) -> Changes {
    let n = geometry.size as usize;
    assert!(
        radiance.len() == n * n && harsh.len() == n * n,
        "one value a pixel"
    );
    let wi = light_in_world(geometry, asset, scene);
    let lamp = geometry.view.lamp;
    changes::tally(technique, params, (radiance, harsh), |k| {
        let s = geometry.sample_at((k % n) as u32, (k / n) as u32)?;
        // Under a point or spot light, each pixel's own ωi.
        let wi = match &lamp {
            Some(l) => l.toward(s.p)?.wi,
            None => wi,
        };
        Some((s.geom.ng.dot(wi), s.geom.cos_x))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Light;
    use crate::mesh::Orbit;
    use crate::mesh::render::MeshView;
    use crate::renderer::Renderer;

    fn setup() -> (MeshAsset, MeshGeometry, Shadows, Scene) {
        let asset = MeshAsset::new(crate::mesh::shapes::icosphere(3));
        let scene = Scene {
            size: 48,
            light: Light {
                azimuth: 80.0,
                elevation: 0.0,
            },
            ..Scene::default()
        };
        let view = MeshView {
            orbit: Orbit {
                azimuth: 0.0,
                elevation: 0.0,
            },
            geometry_offset: None,
            ..MeshView::default()
        };
        let geometry = MeshGeometry::build(&asset, &view, &scene, Renderer::Paper);
        let shadows = geometry.shadows(&asset, &scene, &view);
        (asset, geometry, shadows, scene)
    }

    #[test]
    fn harsh_changes_nothing_and_every_lit_pixel_is_counted() {
        let (asset, g, shadows, scene) = setup();
        let p = Params::default();
        let harsh = baseline(&g, &asset, &p, &scene, &shadows);
        let t = TechniqueRef::from(Technique::Harsh);
        let same = changes((&g, &asset), &t, &p, &scene, &harsh, &harsh);
        assert_eq!(
            (same.changed, same.outside_band, same.reach_deg),
            (0, None, 0.0)
        );
        // Lit is what the density plots: the points of pixels lit from above the horizon.
        assert_eq!(same.lit, g.points(&asset, &scene.light, 1).len());
        assert!(same.lit > 500, "{}", same.lit);
        // `none` differs from `harsh` only below the horizon, which is not lit.
        let none = TechniqueRef::from(Technique::None);
        let r = g.shade(&asset, &none, &p, &scene, &shadows);
        assert_eq!(
            changes((&g, &asset), &none, &p, &scene, &r, &harsh).changed,
            0
        );
    }

    #[test]
    fn dreamworks_stays_in_its_band_and_chiang_reaches_higher() {
        let (asset, g, shadows, scene) = setup();
        let p = Params::default();
        let harsh = baseline(&g, &asset, &p, &scene, &shadows);
        let of = |t: Technique| {
            let t = TechniqueRef::from(t);
            let r = g.shade(&asset, &t, &p, &scene, &shadows);
            changes((&g, &asset), &t, &p, &scene, &r, &harsh)
        };
        let dw = of(Technique::DreamWorks);
        assert!(dw.changed > 0, "{dw:?}");
        assert_eq!(dw.outside_band, Some(0));
        let limit = (p.alpha + p.delta).to_degrees();
        assert!(dw.reach_deg <= limit + 0.01, "{} > {limit}", dw.reach_deg);
        let chiang = of(Technique::Chiang);
        assert!(chiang.reach_deg > dw.reach_deg && chiang.outside_band.is_none());
    }
}
