//! The mesh renderer on shapes with known answers: the faceted terminator a low-poly sphere
//! shows with plain shadow rays and loses with the geometry offset, a box's shadow on the
//! ground where geometry puts it, the shading equal to the vector form of every technique,
//! and the streamed export equal to the window's cached path.

use glam::{Vec2, Vec3, Vec4};
use std::sync::Arc;
use terminator_core::mesh::render::{
    MeshAsset, MeshGeometry, MeshView, render_streamed, render_streamed_into,
};
use terminator_core::mesh::shapes::{box_on_plane, icosphere};
use terminator_core::mesh::{Mesh, MeshTexture, Orbit};
use terminator_core::renderer::Renderer;
use terminator_core::shading::preview::{BACKGROUND, no_progress};
use terminator_core::{
    Light, MapKind, NormalMap, Params, Scene, Technique, TechniqueRef, YConvention,
};

fn scene(size: u32, light: Light) -> Scene {
    Scene {
        size,
        light,
        ..Scene::default()
    }
}

/// Whether the ray from `o` along `d` hits any triangle of `mesh`: every triangle tested in
/// f64 (Möller–Trumbore), the BVH's independent check.
fn occluded_brute_force(mesh: &Mesh, o: Vec3, d: Vec3, skip: usize) -> bool {
    let (o, d) = (o.as_dvec3(), d.as_dvec3());
    mesh.triangles.iter().enumerate().any(|(t, tri)| {
        if t == skip {
            return false;
        }
        let [a, b, c] = tri.map(|i| mesh.positions[i as usize].as_dvec3());
        let (e1, e2) = (b - a, c - a);
        let pv = d.cross(e2);
        let det = e1.dot(pv);
        if det.abs() < 1e-15 {
            return false;
        }
        let tv = o - a;
        let u = tv.dot(pv) / det;
        let qv = tv.cross(e1);
        let v = d.dot(qv) / det;
        u >= 0.0 && v >= 0.0 && u + v <= 1.0 && e2.dot(qv) / det > 0.0
    })
}

/// Checks the facet winding agrees with the vertex normals on every triangle.
fn assert_outward(mesh: &Mesh) {
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let n: Vec3 = tri.iter().map(|&i| mesh.normals[i as usize]).sum();
        assert!(
            mesh.facet_normal(t).dot(n) > 0.0,
            "triangle {t} winds inward"
        );
    }
}

#[test]
fn a_low_poly_sphere_shows_the_faceted_terminator_and_the_offset_removes_most_of_it() {
    let mesh = icosphere(2);
    assert_eq!(mesh.triangles.len(), 320);
    assert_outward(&mesh);
    let asset = MeshAsset::new(mesh);
    // Near grazing from the right, seen from the front.
    let s = scene(
        256,
        Light {
            azimuth: 80.0,
            elevation: 10.0,
        },
    );
    let plain = MeshView {
        orbit: Orbit {
            azimuth: 0.0,
            elevation: 0.0,
        },
        geometry_offset: None,
        ..MeshView::default()
    };
    let offset = MeshView {
        geometry_offset: Some(0.1),
        ..plain
    };
    let geometry = MeshGeometry::build(&asset, &plain, &s, Renderer::Paper);
    let (hard, soft) = (
        geometry.shadows(&asset, &s, &plain),
        geometry.shadows(&asset, &s, &offset),
    );
    let wi = {
        // Orbit (0, 0): camera space is the world.
        s.light.direction()
    };
    let (mut below, mut below_lit_plain, mut below_lit_offset) = (0, 0, 0);
    let (mut lit_smooth, mut dark_plain, mut dark_offset) = (0, 0, 0);
    for (k, sample) in geometry.samples.iter().enumerate() {
        if !sample.hit() {
            continue;
        }
        let (ng_wi, ns_wi) = (sample.geom.ng.dot(wi), sample.geom.ns.dot(wi));
        if ns_wi > 0.0 && ng_wi < -0.02 {
            // Lit by the smooth normal, the facet turned away: its shadow ray enters the
            // mesh and meets its far side.
            below += 1;
            below_lit_plain += (hard.visibility[k] > 0.0) as u32;
            below_lit_offset += (soft.visibility[k] > 0.0) as u32;
        }
        if ns_wi > 0.05 {
            lit_smooth += 1;
            dark_plain += (hard.visibility[k] == 0.0) as u32;
            dark_offset += (soft.visibility[k] == 0.0) as u32;
        }
    }
    assert!(
        below > 50,
        "a band of samples below their facets' horizon: {below}"
    );
    // Every one: a ray into a closed mesh cannot leave it.
    assert!(
        below_lit_plain == 0,
        "plain shadow rays from below a facet are blocked: {below_lit_plain} of {below} lit"
    );
    // Every plain verdict is the geometry's: the BVH against every other triangle in f64.
    let (mut cast, mut differ) = (0, 0);
    for (k, sample) in geometry.samples.iter().enumerate() {
        if sample.hit() && sample.geom.ns.dot(wi) > 0.0 {
            cast += 1;
            let skip = sample.triangle as usize;
            differ += ((hard.visibility[k] == 0.0)
                != occluded_brute_force(&asset.mesh, sample.p, wi, skip))
                as u32;
        }
    }
    assert!(
        cast > 5_000 && differ * 1000 <= cast,
        "{differ} of {cast} differ"
    );
    assert!(
        below_lit_offset * 10 > below * 8,
        "the offset lights most of them: {below_lit_offset} of {below}"
    );
    // The stair-steps: samples the smooth shading lights clearly but the plain rays shadow.
    assert!(dark_plain > 50, "{dark_plain} of {lit_smooth}");
    assert!(
        dark_offset * 5 < dark_plain,
        "offset: {dark_offset} vs plain {dark_plain}"
    );
    // And the picture: technique (a) None, the sum of light the rays take away.
    let none: TechniqueRef = Technique::None.into();
    let p = Params::default();
    let a = geometry.shade(&asset, &none, &p, &s, &hard);
    let b = geometry.shade(&asset, &none, &p, &s, &soft);
    let brighter = a.iter().zip(&b).filter(|(x, y)| **y > **x + 1e-3).count();
    assert!(brighter > 50, "the offset brightens {brighter} pixels");
    assert!(
        a.iter().zip(&b).all(|(x, y)| y >= x),
        "the offset only removes shadow"
    );
}

#[test]
fn a_box_shadows_the_ground_where_geometry_says() {
    let asset = MeshAsset::new(box_on_plane());
    assert_outward(&asset.mesh);
    let view = MeshView {
        orbit: Orbit {
            azimuth: 30.0,
            elevation: 35.0,
        },
        geometry_offset: None,
        ..MeshView::default()
    };
    // A light from the upper left of the view.
    let s = scene(
        128,
        Light {
            azimuth: -50.0,
            elevation: 40.0,
        },
    );
    let geometry = MeshGeometry::build(&asset, &view, &s, Renderer::Paper);
    let shadows = geometry.shadows(&asset, &s, &view);
    let camera =
        terminator_core::mesh::camera::Camera::framing(view.orbit, asset.centre, asset.radius);
    let wi = camera.to_world(s.light.direction());
    // Does the ray from ground point p toward the light cross the unit box? (Slab test.)
    let blocked = |p: Vec3| {
        let (lo, hi) = (Vec3::new(-0.5, 0.0, -0.5), Vec3::new(0.5, 1.0, 0.5));
        let inv = wi.recip();
        let (a, b) = ((lo - p) * inv, (hi - p) * inv);
        let (near, far) = (a.min(b).max_element(), a.max(b).min_element());
        far >= near.max(0.0)
    };
    let (mut ground, mut shadowed, mut agree) = (0, 0, 0);
    for (k, sample) in geometry.samples.iter().enumerate() {
        if !sample.hit() || sample.triangle > 1 {
            continue;
        }
        // Skip points within a pixel's reach of the shadow's edge.
        let near_edge = [Vec3::X, Vec3::Z, -Vec3::X, -Vec3::Z]
            .iter()
            .any(|&d| blocked(sample.p + d * 0.06) != blocked(sample.p));
        if near_edge {
            continue;
        }
        ground += 1;
        let expect = blocked(sample.p);
        shadowed += expect as u32;
        agree += ((shadows.visibility[k] == 0.0) == expect) as u32;
    }
    assert!(
        ground > 2000 && shadowed > 50,
        "{ground} ground samples, {shadowed} in shadow"
    );
    assert_eq!(
        agree, ground,
        "every ground sample agrees with the slab test"
    );
}

#[test]
fn every_pixel_is_the_vector_form_times_the_shadow_ray() {
    let asset = MeshAsset::new(icosphere(1));
    let view = MeshView::default();
    let s = Scene {
        spp: 1,
        ..scene(64, Light::default())
    };
    let geometry = MeshGeometry::build(&asset, &view, &s, Renderer::Paper);
    let shadows = geometry.shadows(&asset, &s, &view);
    let camera =
        terminator_core::mesh::camera::Camera::framing(view.orbit, asset.centre, asset.radius);
    let wi = camera.to_world(s.light.direction());
    let p = Params::default();
    let e = std::f32::consts::PI;
    for t in Technique::ALL {
        let t: TechniqueRef = t.into();
        let radiance = geometry.shade(&asset, &t, &p, &s, &shadows);
        assert_eq!(radiance.len(), 64 * 64);
        for (k, (sample, &l)) in geometry.samples.iter().zip(&radiance).enumerate() {
            assert!(l.is_finite() && l >= 0.0, "{t:?} pixel {k}: {l}");
            if !sample.hit() {
                assert_eq!(l, BACKGROUND);
                continue;
            }
            let (ng, ns) = (sample.geom.ng, sample.geom.ns);
            let g = if t.reads_smooth_normal() {
                t.g_vector_smooth(ng, sample.smooth, ns, wi, &p)
            } else {
                t.g_vector(ng, ns, wi, &p)
            };
            assert!((0.0..=1.0).contains(&g));
            let f = s.material.brdf_cos(ns, wi, sample.wo);
            let expected = e * f * g * shadows.visibility[k];
            assert!(
                (l - expected).abs() < 1e-4 * (1.0 + expected),
                "{t:?} pixel {k}: {l} vs {expected}"
            );
        }
    }
}

#[test]
fn the_streamed_row_is_the_cached_path_byte_for_byte() {
    let asset = MeshAsset::new(box_on_plane());
    let view = MeshView {
        orbit: Orbit {
            azimuth: -40.0,
            elevation: 25.0,
        },
        geometry_offset: Some(0.1),
        ..MeshView::default()
    };
    let s = Scene {
        spp: 3,
        ..scene(48, Light::default())
    };
    let p = Params::default();
    let row: Vec<TechniqueRef> = [Technique::None, Technique::Chiang, Technique::DreamWorks]
        .map(Into::into)
        .to_vec();
    let mut canvas = image::RgbImage::new(48 * 3 + 10, 60);
    render_streamed_into(
        &mut canvas,
        (5, &[0, 55, 100]),
        &asset,
        &row,
        &p,
        &s,
        &view,
        &no_progress,
    );
    let geometry = MeshGeometry::build(&asset, &view, &s, Renderer::Paper);
    let shadows = geometry.shadows(&asset, &s, &view);
    for (t, left) in row.iter().zip([0u32, 55, 100]) {
        let cached = geometry.render(&asset, t, &p, &s, &shadows);
        let single = render_streamed(&asset, t, &p, &s, &view, &no_progress);
        let mut same = 0;
        for (x, y, px) in cached.enumerate_pixels() {
            same +=
                (canvas.get_pixel(left + x, 5 + y) == px && single.get_pixel(x, y) == px) as u32;
        }
        assert_eq!(same, 48 * 48, "{t:?}");
    }
}

#[test]
fn the_light_is_in_camera_space_as_on_the_sphere() {
    // Light from the camera: the pixel nearest the camera, the image's centre, is the
    // brightest, whichever way the camera orbits.
    let asset = MeshAsset::new(icosphere(3));
    let s = scene(
        65,
        Light {
            azimuth: 0.0,
            elevation: 0.0,
        },
    );
    let t: TechniqueRef = Technique::None.into();
    for (az, el) in [(0.0, 0.0), (120.0, 40.0), (-75.0, -60.0)] {
        let view = MeshView {
            orbit: Orbit {
                azimuth: az,
                elevation: el,
            },
            geometry_offset: None,
            ..MeshView::default()
        };
        let geometry = MeshGeometry::build(&asset, &view, &s, Renderer::Paper);
        let shadows = geometry.shadows(&asset, &s, &view);
        let l = geometry.shade(&asset, &t, &Params::default(), &s, &shadows);
        let (best, _) = l
            .iter()
            .enumerate()
            .fold((0, 0.0f32), |b, (i, &v)| if v > b.1 { (i, v) } else { b });
        let (bx, by) = ((best % 65) as i32, (best / 65) as i32);
        assert!(
            (bx - 32).abs() <= 3 && (by - 32).abs() <= 3,
            "({az}, {el}): ({bx}, {by})"
        );
    }
}

#[test]
fn a_normal_map_tilts_ns_along_the_tangent_frame() {
    // A quad facing +Z with uv = (x, 1 − y) (t down the image), T = +X and B = +Y.
    let texture = {
        // Every texel leans toward +X (red high) and the top of the image (green high).
        let img = image::RgbImage::from_pixel(4, 4, image::Rgb([200, 180, 220]));
        NormalMap::from_image(
            img.into(),
            MapKind::Normal(YConvention::Gl),
            "lean.png".into(),
        )
    };
    let mesh = Mesh {
        name: "quad".into(),
        positions: vec![
            Vec3::new(-1.0, -1.0, 0.0),
            Vec3::new(1.0, -1.0, 0.0),
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(-1.0, 1.0, 0.0),
        ],
        normals: vec![Vec3::Z; 4],
        uvs: vec![
            Vec2::new(0.0, 1.0),
            Vec2::new(1.0, 1.0),
            Vec2::new(1.0, 0.0),
            Vec2::new(0.0, 0.0),
        ],
        tangents: vec![Vec4::new(1.0, 0.0, 0.0, 1.0); 4],
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        normal_texture: Some(MeshTexture {
            texture: Arc::new(texture),
            scale: 1.0,
        }),
        notes: Vec::new(),
        ..Mesh::default()
    };
    let asset = MeshAsset::new(mesh);
    let view = MeshView {
        orbit: Orbit {
            azimuth: 0.0,
            elevation: 0.0,
        },
        geometry_offset: None,
        ..MeshView::default()
    };
    let s = scene(32, Light::default());
    let geometry = MeshGeometry::build(&asset, &view, &s, Renderer::Paper);
    // glTF's decoding, 2c/255 − 1.
    let n = |v: u8| f32::from(v) * 2.0 / 255.0 - 1.0;
    let raw = Vec3::new(n(200), n(180), n(220));
    let expected = raw.normalize();
    let sample = geometry
        .sample_at(16, 16)
        .expect("the quad fills the centre");
    assert!(
        (sample.geom.ns - expected).length() < 1e-3,
        "{} vs {expected}",
        sample.geom.ns
    );
    assert_eq!(sample.geom.ng, Vec3::Z);
    assert_eq!(sample.smooth, Vec3::Z);
    // Half the scale halves the tangent-plane part.
    let mut half = (*asset.mesh).clone();
    half.normal_texture.as_mut().unwrap().scale = 0.5;
    let half = MeshAsset::new(half);
    let g2 = MeshGeometry::build(&half, &view, &s, Renderer::Paper);
    let ns = g2.sample_at(16, 16).unwrap().geom.ns;
    let e2 = Vec3::new(expected.x * 0.5, expected.y * 0.5, expected.z).normalize();
    assert!((ns - e2).length() < 1e-3, "{ns} vs {e2}");
    // Cycles' Normal Map node at strength 0.5 mixes Z toward 1: (½X, ½Y, ½ + ½Z).
    let g3 = MeshGeometry::build(&half, &view, &s, Renderer::Cycles);
    let ns = g3.sample_at(16, 16).unwrap().geom.ns;
    let e3 = Vec3::new(raw.x * 0.5, raw.y * 0.5, 0.5 + 0.5 * raw.z).normalize();
    assert!((ns - e3).length() < 1e-5, "{ns} vs {e3}");
    assert!((e3 - e2).length() > 0.01, "the two strengths differ here");
}

/// Under the Cycles profile a mesh's technique reads the smooth interpolated normal as Ng
/// (Cycles' `sd->N`), and a normal map turns through the interpolated normal and tangent as
/// they are (`svm_node_normal_map`); under the paper's, the facet normal and an orthonormal
/// frame. Checked against both formulas worked out here in f64 from the mesh's own arrays.
#[test]
fn each_profile_reads_its_own_reference_normal_and_frame() {
    let asset = mapped_icosphere([190, 90, 210]);
    let view = MeshView {
        orbit: Orbit::default(),
        geometry_offset: None,
        ..MeshView::default()
    };
    let s = scene(48, Light::default());
    let paper = MeshGeometry::build(&asset, &view, &s, Renderer::Paper);
    let cycles = MeshGeometry::build(&asset, &view, &s, Renderer::Cycles);
    let texel = {
        let n = |v: u8| f64::from(v) * 2.0 / 255.0 - 1.0;
        glam::DVec3::new(n(190), n(90), n(210))
    };
    let mesh = &*asset.mesh;
    let (mut checked, mut apart) = (0, 0);
    for (p, c) in paper.samples.iter().zip(&cycles.samples) {
        if !p.hit() {
            continue;
        }
        assert_eq!((p.triangle, p.weights), (c.triangle, c.weights));
        assert_eq!(p.geom.ng, p.facet, "the paper reads the facet");
        assert_eq!(c.geom.ng, c.smooth, "Cycles reads the smooth normal");
        let tri = mesh.triangles[c.triangle as usize].map(|i| i as usize);
        let w = c.weights.as_dvec3();
        let mix3 = |a: [glam::DVec3; 3]| a[0] * w.x + a[1] * w.y + a[2] * w.z;
        let n = mix3(tri.map(|i| mesh.normals[i].as_dvec3()));
        let t4 = tri.map(|i| mesh.tangents[i].as_dvec4());
        let t = mix3(t4.map(|v| v.truncate()));
        let sign = t4[0].w * w.x + t4[1].w * w.y + t4[2].w * w.z;
        // Cycles: B = sign · (n × t), N = normalize(X·t + Y·B + Z·n), nothing normalised first.
        let expected = (t * texel.x + n.cross(t) * sign * texel.y + n * texel.z).normalize();
        // Both normals were turned toward the camera together.
        let turned = if c.smooth.as_dvec3().dot(n) < 0.0 {
            -1.0
        } else {
            1.0
        };
        let got = c.geom.ns.as_dvec3() * turned;
        assert!((got - expected).length() < 1e-5, "{got} vs {expected}");
        // The paper's frame: T made perpendicular to the unit normal.
        let u = n.normalize();
        let tp = (t - u * u.dot(t)).normalize();
        let m = texel.normalize();
        let ortho = (tp * m.x + u.cross(tp) * t4[0].w.signum() * m.y + u * m.z).normalize();
        let got = p.geom.ns.as_dvec3() * turned;
        assert!((got - ortho).length() < 1e-5, "{got} vs {ortho}");
        checked += 1;
        apart += ((expected - ortho).length() > 1e-3) as u32;
    }
    assert!(checked > 500, "{checked}");
    // On a coarse mesh the two frames differ where the interpolated vectors are short.
    assert!(apart * 4 > checked, "{apart} of {checked}");
}

/// Where light is cut. With smooth normals and no map, Cycles' `bump_shadowing_term` tests the
/// smooth normal's hemisphere, never the facet's: a sample whose facet turns from the light
/// while its smooth normal faces it is lit wherever its shadow ray (lifted by the geometry
/// offset) reaches the light. The paper's harsh cut is at the facet's horizon, so there it is
/// dark whatever the shadow ray says.
#[test]
fn cycles_cuts_light_at_the_smooth_horizon_and_the_paper_at_the_facets() {
    let asset = MeshAsset::new(icosphere(2));
    let s = Scene {
        spp: 1,
        ..scene(
            160,
            Light {
                azimuth: 80.0,
                elevation: 10.0,
            },
        )
    };
    let view = MeshView {
        orbit: Orbit {
            azimuth: 0.0,
            elevation: 0.0,
        },
        geometry_offset: Some(0.1),
        ..MeshView::default()
    };
    let wi = s.light.direction();
    let harsh = TechniqueRef::from(Technique::Harsh);
    let mut lit = Vec::new();
    for renderer in [Renderer::Paper, Renderer::Cycles] {
        let params = Params {
            renderer,
            ..Params::default()
        };
        let g = MeshGeometry::build(&asset, &view, &s, renderer);
        let shadows = g.shadows(&asset, &s, &view);
        let radiance = g.shade(&asset, &harsh, &params, &s, &shadows);
        let (mut between, mut bright) = (0, 0);
        for (k, sample) in g.samples.iter().enumerate() {
            let (facet, smooth) = (sample.facet.dot(wi), sample.smooth.dot(wi));
            if sample.hit() && facet < -0.01 && smooth > 0.01 && shadows.visibility[k] == 1.0 {
                between += 1;
                bright += (radiance[k] > 0.0) as u32;
            }
        }
        assert!(
            between > 100,
            "{renderer}: {between} samples between the horizons"
        );
        lit.push((bright, between));
    }
    assert_eq!(lit[0].0, 0, "the paper: dark below the facet's horizon");
    assert_eq!(lit[1].0, lit[1].1, "Cycles: lit above the smooth horizon");
}

/// An icosphere with uvs from its position, so MikkTSpace has something to work with, and a
/// 4 × 4 map of one texel that leans every Ns.
fn mapped_icosphere(texel: [u8; 3]) -> MeshAsset {
    let mut mesh = icosphere(1);
    mesh.uvs = mesh
        .positions
        .iter()
        .map(|p| Vec2::new(p.x * 0.5 + 0.5, p.y * 0.5 + 0.5))
        .collect();
    assert!(terminator_core::mesh::tangents::generate(&mut mesh));
    let img = image::RgbImage::from_pixel(4, 4, image::Rgb(texel));
    let map = NormalMap::from_image(img.into(), MapKind::Normal(YConvention::Gl), "m".into());
    mesh.normal_texture = Some(MeshTexture {
        texture: Arc::new(map),
        scale: 1.0,
    });
    MeshAsset::new(mesh)
}

/// Mitsuba's frame (`initialize_sh_frame`, `normalmap::frame`): T the facet's ∂p/∂u made
/// perpendicular to the unit smooth normal, B = N × T whatever the uvs' handedness, the texel
/// mirrored where it faces away from the camera (`flip_invalid_normals`). Worked out here in
/// f64 from the mesh's own arrays, for a texel that leans far enough that some pixels flip.
#[test]
fn mitsuba_turns_a_texel_through_the_facet_s_dp_du_and_mirrors_what_faces_away() {
    let raw = [230u8, 60, 150];
    let asset = mapped_icosphere(raw);
    let view = MeshView {
        orbit: Orbit::default(),
        geometry_offset: None,
        ..MeshView::default()
    };
    let s = scene(64, Light::default());
    let g = MeshGeometry::build(&asset, &view, &s, Renderer::Mitsuba);
    let texel = glam::DVec3::from_array(raw.map(|v| f64::from(v) * 2.0 / 255.0 - 1.0));
    let mesh = &*asset.mesh;
    let (mut checked, mut flipped) = (0, 0);
    for sample in g.samples.iter().filter(|s| s.hit()) {
        let tri = mesh.triangles[sample.triangle as usize].map(|i| i as usize);
        let w = sample.weights.as_dvec3();
        let n = (tri.map(|i| mesh.normals[i].as_dvec3()))
            .iter()
            .zip([w.x, w.y, w.z])
            .map(|(v, k)| *v * k)
            .sum::<glam::DVec3>()
            .normalize();
        assert_eq!(
            sample.geom.ng, sample.smooth,
            "Mitsuba reads the smooth normal"
        );
        let [p0, p1, p2] = tri.map(|i| mesh.positions[i].as_dvec3());
        let [u0, u1, u2] = tri.map(|i| mesh.uvs[i].as_dvec2());
        let (d0, d1) = (u1 - u0, u2 - u0);
        let det = d0.x * d1.y - d0.y * d1.x;
        if det.abs() < 1e-6 {
            // Uvs of no area (a triangle seen edge-on by the projection that made them):
            // Mitsuba falls back to an arbitrary frame there.
            continue;
        }
        let dp_du = ((p1 - p0) * d1.y - (p2 - p0) * d0.y) / det;
        let t = (dp_du - n * n.dot(dp_du)).normalize();
        let b = n.cross(t);
        let wo = sample.wo.as_dvec3();
        let mut m = texel;
        if wo.dot(n) * wo.dot(t * m.x + b * m.y + n * m.z) <= 0.0 {
            m = glam::DVec3::new(-m.x, -m.y, m.z);
            flipped += 1;
        }
        let m = m.normalize();
        let expected = (t * m.x + b * m.y + n * m.z).normalize();
        let turned = if sample.smooth.as_dvec3().dot(n) < 0.0 {
            -1.0
        } else {
            1.0
        };
        let got = sample.geom.ns.as_dvec3() * turned;
        assert!((got - expected).length() < 1e-5, "{got} vs {expected}");
        checked += 1;
    }
    assert!(checked > 500, "{checked}");
    assert!(
        flipped > 20 && flipped * 10 < checked * 9,
        "{flipped} of {checked} mirrored"
    );
}

/// Mitsuba's shadow rays start (1 + max |p|) · 1500 · 2⁻²⁴ off the facet on the light's side
/// and skip nothing (`offset_p`): every verdict is the brute-force one from that point, light
/// below the facet's plane is shadowed by the mesh itself, and a surface seen from below its
/// smooth normal is black (Mitsuba's BSDFs are one-sided), where Cycles shades it.
#[test]
fn mitsuba_shadow_rays_leave_on_the_light_s_side_and_its_surfaces_have_one_side() {
    let asset = MeshAsset::new(icosphere(1));
    let view = MeshView {
        orbit: Orbit::default(),
        geometry_offset: None,
        ..MeshView::default()
    };
    let s = Scene {
        spp: 1,
        ..scene(
            160,
            Light {
                azimuth: 80.0,
                elevation: 10.0,
            },
        )
    };
    let camera =
        terminator_core::mesh::camera::Camera::framing(view.orbit, asset.centre, asset.radius);
    let wi = camera.to_world(s.light.direction());
    let mitsuba = MeshGeometry::build(&asset, &view, &s, Renderer::Mitsuba);
    let cycles = MeshGeometry::build(&asset, &view, &s, Renderer::Cycles);
    let (vm, vc) = (
        mitsuba.shadows(&asset, &s, &view).visibility,
        cycles.shadows(&asset, &s, &view).visibility,
    );
    let mesh = &*asset.mesh;
    let (mut below_facet, mut back, mut back_lit_in_cycles) = (0, 0, 0);
    for (k, sample) in mitsuba.samples.iter().enumerate() {
        if !sample.hit() || sample.geom.ns.dot(wi) <= 0.0 {
            continue;
        }
        let tri = mesh.triangles[sample.triangle as usize].map(|i| i as usize);
        let w = sample.weights;
        let n_file =
            mesh.normals[tri[0]] * w.x + mesh.normals[tri[1]] * w.y + mesh.normals[tri[2]] * w.z;
        if n_file.dot(sample.wo) <= 0.0 {
            assert_eq!(vm[k], 0.0, "sample {k} seen from below its smooth normal");
            back += 1;
            back_lit_in_cycles += (vc[k] == 1.0) as u32;
            continue;
        }
        let mag = (1.0 + sample.p.abs().max_element()) * 1500.0 / 16_777_216.0;
        let side = if sample.facet.dot(wi) < 0.0 {
            -1.0
        } else {
            1.0
        };
        let origin = sample.p + sample.facet * (mag * side);
        let want = !occluded_brute_force(mesh, origin, wi, usize::MAX);
        assert_eq!(vm[k] == 1.0, want, "sample {k}");
        if sample.facet.dot(wi) < -1e-3 {
            assert_eq!(vm[k], 0.0, "sample {k}: light below the facet's plane");
            below_facet += 1;
        }
    }
    assert!(below_facet > 50, "{below_facet} below the facet's plane");
    assert!(
        back > 10 && back_lit_in_cycles > 0,
        "{back} seen from behind, {back_lit_in_cycles} lit in Cycles"
    );
}
