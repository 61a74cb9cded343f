//! A scene render: the file's [`Stage`] applied to a view and a scene, so that the command
//! line, the window and Python draw a glTF file through its own camera, under its own light
//! and in its base colour, as Blender's importer sets the same file up (see
//! [`super::stage`]). What the caller keeps of its own (an orbit, a light) it says in
//! [`Keep`].

use super::camera::Projection;
use super::render::{MeshAsset, MeshView};
use super::stage::Stage;
use crate::shading::preview::Scene;
use crate::{Error, Light, Result};
use glam::Vec3;

/// What a scene render keeps of the caller's own settings instead of the file's.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Keep {
    /// Keep the orbit camera (the user gave one).
    pub camera: bool,
    /// Keep the light (the user gave one).
    pub light: bool,
}

/// What a scene render uses, in words, and what it leaves out.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Staged {
    /// The file's camera in words, if it is the one looked through.
    pub camera: Option<String>,
    /// The file's light in words, if it is the one drawn.
    pub light: Option<String>,
    /// The base colour texture in words, if it colours the render.
    pub texture: Option<String>,
    /// What the file stages that the render leaves out, one sentence each.
    pub notes: Vec<String>,
}

impl Staged {
    /// One line for a caption or a message: "camera 'Camera' (perspective, yfov 34.4°);
    /// directional light 'Sun', …", or the orbit's and the tool's light where the file gives
    /// neither.
    pub fn summary(&self) -> String {
        let camera = self.camera.as_deref().unwrap_or("the orbit camera");
        let light = self.light.as_deref().unwrap_or("the tool's light");
        match &self.texture {
            Some(texture) => format!("{camera}; {light}; {texture}"),
            None => format!("{camera}; {light}"),
        }
    }
}

/// Sets `scene` and `view` up to draw `asset` (read from `path`) as its file stages it: its
/// first camera and first light unless `keep` says otherwise, its base colour factor as the
/// tint (the material's albedo 1, so that the tint carries it) and its base colour texture as
/// each sample's albedo, and checks that the camera is not
/// inside the mesh and that the light is one the render can draw.
pub fn stage_scene(
    asset: &MeshAsset,
    path: &std::path::Path,
    scene: &mut Scene,
    view: &mut MeshView,
    keep: Keep,
) -> Result<Staged> {
    let stage: &Stage = &asset.mesh.stage;
    if let Some(fault) = stage.faults.first() {
        return Err(Error::MeshFile {
            path: path.to_path_buf(),
            message: fault.clone(),
        });
    }
    let mut staged = Staged {
        notes: stage.notes.clone(),
        ..Staged::default()
    };
    view.file_camera = !keep.camera && stage.camera().is_some();
    if let Some(c) = view.staged_camera(asset) {
        if inside(asset, c.camera.eye) {
            let e = c.camera.eye;
            return Err(Error::MeshFile {
                path: path.to_path_buf(),
                message: format!(
                    "its camera '{}' at ({}, {}, {}) is inside the mesh: a scene render needs a \
                     camera that sees the mesh from outside",
                    c.name,
                    short(e.x),
                    short(e.y),
                    short(e.z)
                ),
            });
        }
        staged.camera = Some(camera_words(&c.name, c.camera.projection));
    }
    let light = if keep.light { None } else { stage.light(path)? };
    view.lamp = None;
    if let Some(l) = light {
        let camera = view.camera(asset);
        // A point light's direction as the scene's own light says it: from the mesh's centre
        // (what the window's light controls then show); the shading takes each point's own.
        view.lamp = l.lamp();
        let wi = match &view.lamp {
            Some(lamp) => (lamp.position - asset.centre)
                .try_normalize()
                .unwrap_or(camera.back),
            None => l.wi,
        };
        scene.light = Light::from_direction(camera.to_camera(wi));
        staged.light = Some(l.describe());
        staged.notes.extend(stage.unused_lights());
    }
    scene.material.albedo = 1.0;
    view.tint = stage.tint(light).to_array();
    view.albedo_texture = asset.mesh.base_colour_texture.is_some();
    if let Some(t) = &asset.mesh.base_colour_texture {
        staged.texture = Some(t.describe());
    }
    Ok(staged)
}

/// Whether point `p` lies inside the mesh: most of six rays from it (along the axes, tilted
/// off them so as not to run along an axis-aligned mesh's edges) leave through the surface,
/// meeting it first where its vertex normals face along the ray. An open mesh the rays
/// escape from is outside.
pub fn inside(asset: &MeshAsset, p: Vec3) -> bool {
    const TILT: Vec3 = Vec3::new(0.0123, 0.0271, 0.0347);
    let mesh = &*asset.mesh;
    let exits = [Vec3::X, -Vec3::X, Vec3::Y, -Vec3::Y, Vec3::Z, -Vec3::Z]
        .into_iter()
        .filter(|&axis| {
            let dir = (axis + TILT).normalize();
            asset.bvh.closest(p, dir, 0.0).is_some_and(|hit| {
                let tri = mesh.triangles[hit.triangle as usize];
                let w = hit.weights;
                let n = mesh.normals[tri[0] as usize] * w.x
                    + mesh.normals[tri[1] as usize] * w.y
                    + mesh.normals[tri[2] as usize] * w.z;
                n.dot(dir) > 0.0
            })
        })
        .count();
    exits >= 4
}

/// A camera in words: "camera 'Camera' (perspective, yfov 34.4°)".
fn camera_words(name: &str, projection: Projection) -> String {
    match projection {
        Projection::Perspective { tan_half } => format!(
            "camera '{name}' (perspective, yfov {}°)",
            short((2.0 * tan_half.atan()).to_degrees())
        ),
        Projection::Orthographic { half } => {
            format!(
                "camera '{name}' (orthographic, {} across)",
                short(2.0 * half)
            )
        }
    }
}

fn short(v: f32) -> String {
    crate::text::short_number(v)
}
