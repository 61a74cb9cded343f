//! The glTF file's stage: its cameras (§3.10), its `KHR_lights_punctual` lights, each placed
//! by its node's world matrix, and the first triangle primitive's base colour factor
//! (§3.9.2), read into a [`Stage`] (see there for how they are drawn).

use super::{Instance, Msg, Placed};
use crate::mesh::camera::{Camera, Projection};
use crate::mesh::fault::Fault;
use crate::mesh::stage::{
    LightKind, MAX_CAMERAS, MAX_LIGHTS, Stage, StagedCamera, StagedLight, colour_words,
};
use glam::{Vec3, Vec4Swizzles};
use gltf::json::extensions::scene::khr_lights_punctual::Type;
use gltf::json::validation::Checked;
use gltf::mesh::Mode;

/// Reads the stage of the nodes `placed` and the meshes `instances` place. What is wrong
/// with a camera or a light is kept in [`Stage::faults`], not returned: only a scene render
/// reads them, and a mesh render of the same file goes ahead.
pub(super) fn read(doc: &gltf::Document, placed: &[Placed], instances: &[Instance]) -> Stage {
    let mut stage = Stage::default();
    let lights = doc.lights().map_or(0, |l| l.len());
    let cameras = doc.cameras().len();
    if lights > MAX_LIGHTS {
        stage.faults.push(format!(
            "it declares {lights} lights, and at most {MAX_LIGHTS} are read"
        ));
    } else if cameras > MAX_CAMERAS {
        stage.faults.push(format!(
            "it declares {cameras} cameras, and at most {MAX_CAMERAS} are read"
        ));
    } else {
        for p in placed {
            if let Some(camera) = p.node.camera() {
                match read_camera(&camera, p) {
                    Ok(c) => stage.cameras.push(c),
                    Err(f) => stage.faults.push(f.to_string()),
                }
            }
            if let Some(light) = p.node.light() {
                match read_light(doc, &light, p) {
                    Ok(l) => stage.lights.push(l),
                    Err(f) => stage.faults.push(f.to_string()),
                }
            }
        }
    }
    read_base_colour(instances, &mut stage);
    stage
}

/// A camera at its node, its projection checked (§3.10.2–3: yfov in (0, π), xmag and ymag
/// non-zero; znear ≥ 0).
fn read_camera(camera: &gltf::Camera, p: &Placed) -> Msg<StagedCamera> {
    let name = camera
        .name()
        .map_or_else(|| format!("camera {}", camera.index()), str::to_owned);
    let bad = |what: String| Fault::Malformed(format!("its camera '{name}' has {what}"));
    let (projection, znear) = match camera.projection() {
        gltf::camera::Projection::Perspective(p) => {
            let yfov = p.yfov();
            if !(yfov.is_finite() && yfov > 0.0 && yfov < std::f32::consts::PI) {
                return Err(bad(format!(
                    "yfov {yfov}: a perspective camera's field of view is above 0 and below π \
                     radians"
                )));
            }
            let tan_half = (yfov / 2.0).tan();
            (Projection::Perspective { tan_half }, p.znear())
        }
        gltf::camera::Projection::Orthographic(o) => {
            // Blender's importer: ortho_scale = 2 · max(xmag, ymag) across the larger side.
            let half = o.xmag().max(o.ymag());
            if !(half.is_finite() && half > 0.0 && o.xmag().is_finite() && o.ymag().is_finite()) {
                return Err(bad(format!(
                    "xmag {} and ymag {}: an orthographic camera's magnifications are finite \
                     and one of them above 0",
                    o.xmag(),
                    o.ymag()
                )));
            }
            (Projection::Orthographic { half }, o.znear())
        }
    };
    if !(znear.is_finite() && znear >= 0.0) {
        return Err(bad(format!("znear {znear}: it is 0 or more")));
    }
    let camera = Camera::from_node(p.world, projection).ok_or_else(|| {
        bad("a node matrix that gives it no position or no view direction".to_owned())
    })?;
    Ok(StagedCamera {
        name,
        camera,
        znear,
    })
}

/// A light at its node: ωi is the node's +z (lights shine down their local −z).
fn read_light(
    doc: &gltf::Document,
    light: &gltf::khr_lights_punctual::Light,
    p: &Placed,
) -> Msg<StagedLight> {
    let name = light
        .name()
        .map_or_else(|| format!("light {}", light.index()), str::to_owned);
    let wi = p.world.z_axis.xyz().try_normalize().ok_or_else(|| {
        Fault::Malformed(format!(
            "its light '{name}' has a node matrix that gives it no direction"
        ))
    })?;
    // From the JSON, not `Light::kind`, which unwraps a spot's `spot` object unchecked: a spot
    // without one takes glTF's default cone (outer π/4, inner 0).
    let json = doc
        .as_json()
        .extensions
        .as_ref()
        .and_then(|e| e.khr_lights_punctual.as_ref())
        .and_then(|l| l.lights.get(light.index()));
    let (kind, cone) = match json.map(|j| (&j.type_, &j.spot)) {
        Some((Checked::Valid(Type::Spot), spot)) => (
            LightKind::Spot,
            Some(
                spot.as_ref()
                    .map_or((std::f32::consts::FRAC_PI_4, 0.0), |s| {
                        (s.outer_cone_angle, s.inner_cone_angle)
                    }),
            ),
        ),
        Some((Checked::Valid(Type::Point), _)) => (LightKind::Point, None),
        Some((Checked::Valid(Type::Directional), _)) => (LightKind::Directional, None),
        _ => {
            return Err(Fault::Malformed(format!(
                "its light '{name}' has no type this tool reads: KHR_lights_punctual's are \
                 directional, point and spot"
            )));
        }
    };
    Ok(StagedLight {
        name,
        kind,
        wi,
        position: p.world.w_axis.xyz(),
        cone,
        colour: Vec3::from_array(light.color()),
        intensity: light.intensity(),
    })
}

/// The base colour factor of the first triangle primitive's material (its texture is read
/// with the mesh, in `textures.rs`), with a note for primitives whose material has another
/// factor.
fn read_base_colour(instances: &[Instance], stage: &mut Stage) {
    let mut first: Option<(usize, Vec3)> = None;
    let mut others = 0usize;
    for inst in instances {
        for prim in inst.mesh.primitives() {
            if prim.mode() != Mode::Triangles {
                continue;
            }
            let material = prim.material();
            let pbr = material.pbr_metallic_roughness();
            let colour = Vec3::from_slice(&pbr.base_color_factor()[..3]);
            let index = material.index().unwrap_or(usize::MAX);
            match first {
                None => first = Some((index, colour)),
                Some((i, c)) if i != index && c != colour => others += 1,
                Some(_) => {}
            }
        }
    }
    if let Some((_, colour)) = first {
        if colour.is_finite() && colour.min_element() >= 0.0 {
            stage.base_colour = colour;
        } else {
            stage.notes.push(format!(
                "the base colour {} is not a colour: white is used",
                colour_words(colour)
            ));
        }
    }
    if others > 0 {
        stage.notes.push(format!(
            "{others} primitive(s) have another base colour: only the first one's colours a \
             scene render"
        ));
    }
}
