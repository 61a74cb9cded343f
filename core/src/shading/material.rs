//! The preview's material: Lambertian diffuse, optionally plus GGX specular evaluated with the
//! shading normal (Walter et al. 2007, with Smith's height-correlated masking–shadowing and
//! Schlick's Fresnel), so that the loss of highlights some terminator fixes cause can be seen.

use glam::Vec3;
use serde::{Deserialize, Serialize};
use std::f32::consts::{FRAC_1_PI, PI};

/// A diffuse (and optionally specular) material.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Material {
    /// Diffuse albedo.
    pub albedo: f32,
    /// GGX roughness (perceptual, α = roughness²) when specular is on.
    pub roughness: f32,
    /// Whether the GGX lobe is added.
    pub specular: bool,
}

impl Default for Material {
    fn default() -> Self {
        Self {
            albedo: 0.8,
            roughness: 0.35,
            specular: false,
        }
    }
}

impl Material {
    /// The default diffuse material, with GGX specular of `roughness` added where one is
    /// given (the command line's and the Python package's `specular`).
    pub fn with_specular(roughness: Option<f32>) -> Self {
        Self {
            specular: roughness.is_some(),
            roughness: roughness.unwrap_or(Self::default().roughness),
            ..Self::default()
        }
    }

    /// The material in words, as the files' metadata give it, e.g. "diffuse, albedo 0.8" or
    /// "diffuse + GGX roughness 0.35, albedo 0.8".
    pub fn summary(&self) -> String {
        if self.specular {
            format!(
                "diffuse + GGX roughness {}, albedo {}",
                self.roughness, self.albedo
            )
        } else {
            format!("diffuse, albedo {}", self.albedo)
        }
    }
}

impl Material {
    /// The BRDF f(ns; ωi, ωo) times cos θi = max(Ns·ωi, 0). Unit vectors.
    pub fn brdf_cos(&self, ns: Vec3, wi: Vec3, wo: Vec3) -> f32 {
        self.brdf_cos_with(ns, wi, wo, ns.dot(wi))
    }

    /// [`Material::brdf_cos`] with Ns·ωi already known.
    #[inline]
    pub fn brdf_cos_with(&self, ns: Vec3, wi: Vec3, wo: Vec3, n_l: f32) -> f32 {
        if n_l <= 0.0 {
            return 0.0;
        }
        let mut f = self.albedo * FRAC_1_PI;
        if self.specular {
            f += ggx(ns, wi, wo, self.roughness);
        }
        f * n_l
    }
}

/// The GGX microfacet BRDF D·G2·F / (4 (n·l)(n·v)) with F0 = 0.04.
fn ggx(n: Vec3, l: Vec3, v: Vec3, roughness: f32) -> f32 {
    let n_l = n.dot(l);
    let n_v = n.dot(v);
    if n_l <= 0.0 || n_v <= 0.0 {
        return 0.0;
    }
    let Some(h) = (l + v).try_normalize() else {
        return 0.0;
    };
    let a = (roughness * roughness).clamp(1e-3, 1.0);
    let a2 = a * a;
    let n_h = n.dot(h).max(0.0);
    let d = a2 / (PI * (n_h * n_h * (a2 - 1.0) + 1.0).powi(2));
    // Height-correlated Smith: V = G2 / (4 n·l n·v).
    let lambda_v = n_l * (n_v * n_v * (1.0 - a2) + a2).sqrt();
    let lambda_l = n_v * (n_l * n_l * (1.0 - a2) + a2).sqrt();
    let vis = 0.5 / (lambda_v + lambda_l);
    let f0 = 0.04;
    let f = f0 + (1.0 - f0) * (1.0 - l.dot(h).max(0.0)).powi(5);
    d * vis * f
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lambert_is_albedo_over_pi_times_cosine() {
        let m = Material::default();
        let wi = Vec3::new(0.6, 0.0, 0.8);
        assert!((m.brdf_cos(Vec3::Z, wi, Vec3::Z) - 0.8 / PI * 0.8).abs() < 1e-6);
        assert_eq!(m.brdf_cos(Vec3::Z, -wi, Vec3::Z), 0.0);
    }

    #[test]
    fn specular_adds_a_highlight_at_the_mirror_direction() {
        let m = Material {
            specular: true,
            ..Material::default()
        };
        let diffuse = Material::default();
        let wi = Vec3::new(0.3, 0.0, 1.0).normalize();
        let wo = Vec3::new(-0.3, 0.0, 1.0).normalize();
        // At the mirror direction h = n: D = 1/(π a²) with a = 0.35² = 0.1225, D = 21.2118;
        // n·l = n·v = 1/√1.09 = 0.957826, Λ = 0.957826 · sqrt(0.917431 · (1 − a²) + a²) = 0.918051
        // each, V = 0.5 / (2 · 0.918051) = 0.272316; F ≈ F0 = 0.04 (l·h = 0.9578).
        // f_s = 21.2118 · 0.272316 · 0.04 = 0.231055; with ρ/π = 0.254648, times n·l: 0.465221.
        assert!((m.brdf_cos(Vec3::Z, wi, wo) - 0.465_221).abs() < 1e-4);
        assert!((diffuse.brdf_cos(Vec3::Z, wi, wo) - 0.254_648 * 0.957_826).abs() < 1e-5);
        // Away from the mirror direction the lobe fades.
        let off = Vec3::new(0.3, 0.0, 1.0).normalize();
        assert!(m.brdf_cos(Vec3::Z, wi, off) < m.brdf_cos(Vec3::Z, wi, wo) * 0.7);
    }
}
