//! The user's mesh as a file: one technique's image, or a row of them labelled like the
//! sphere's row, as PNG with the scene in text chunks; or one technique's image as OpenEXR
//! with the framework per pixel ([`crate::mesh::channels`]), Ng the reference normal of the
//! renderer profile's pipeline ([`crate::renderer::Pipeline`]).

use super::sphere::{RowLayout, push_shading, row_description, technique_metadata};
use super::{Format, Output};
use crate::canvas::Canvas;
use crate::mesh::channels::render_channels;
use crate::mesh::render::{MeshAsset, MeshView, render_streamed, render_streamed_into};
use crate::params::Params;
use crate::raster::text::{HAlign, VAlign};
use crate::shading::preview::{BACKGROUND, Progress};
use crate::shading::{Scene, srgb};
use crate::technique_ref::TechniqueRef;
use crate::{Error, Result};
use image::{Rgb, RgbImage};
use std::path::Path;

/// Renders the mesh — one technique, or a labelled row when given several — and writes it as
/// PNG with its settings in text chunks, or (one technique, `.exr`) as linear float channels
/// with the framework per pixel and the settings in the header. Atomic. Returns what was
/// drawn, e.g. "chiang" or "row (a)–(e)". Memory: the image plus a row of samples per worker
/// thread, at any sample count. The file goes to `out` (a file or memory).
pub fn export_mesh(
    out: &mut Output<'_>,
    asset: &MeshAsset,
    techniques: &[TechniqueRef],
    params: &Params,
    (scene, view): (&Scene, &MeshView),
    progress: Progress,
) -> Result<String> {
    let format = mesh_format(out.path(), techniques.len())?;
    params.validate()?;
    scene.validate()?;
    view.validate()?;
    let meta = metadata(asset, techniques, params, scene, view);
    if let (Format::Exr, [t]) = (format, techniques) {
        let m = render_channels(asset, t, params, scene, view, progress);
        let size = (m.channels.size as usize, m.channels.size as usize);
        let planes = m.into_exr_planes(view.tint);
        super::exr::write_exr_planes(out, size, planes, &meta)?;
        return Ok(t.id().to_owned());
    }
    let (canvas, what) = match techniques {
        [t] => (
            Canvas::of_image(render_streamed(asset, t, params, scene, view, progress)),
            t.id().to_owned(),
        ),
        row => (
            draw_row(asset, row, params, (scene, view), progress),
            row_description(row),
        ),
    };
    super::figure::write_figure(out, format, canvas, &meta)?;
    Ok(what)
}

/// The mesh export's format: `.png`, `.svg` or `.pdf`, or `.exr` for one technique.
pub fn mesh_format(path: &Path, images: usize) -> Result<Format> {
    match (Format::from_path(path), images) {
        (Ok(f @ (Format::Png | Format::Svg | Format::Pdf)), _) => Ok(f),
        (Ok(Format::Exr), 1) => Ok(Format::Exr),
        (Ok(Format::Exr), _) => Err(Error::UnsupportedExtension {
            path: path.to_path_buf(),
            allowed: ".png, .svg or .pdf (a row has no .exr; .exr writes one technique)",
        }),
        _ => Err(Error::UnsupportedExtension {
            path: path.to_path_buf(),
            allowed: ".png, .svg or .pdf, or .exr for one technique",
        }),
    }
}

/// A row of mesh images, one per technique, labelled (a), (b), … over each and captioned
/// with the shadow rays' setting beneath, streamed ([`render_streamed_into`]).
pub fn render_row(
    asset: &MeshAsset,
    techniques: &[TechniqueRef],
    params: &Params,
    (scene, view): (&Scene, &MeshView),
    progress: Progress,
) -> RgbImage {
    draw_row(asset, techniques, params, (scene, view), progress).into_image()
}

/// [`render_row`] as marks: the images as one, the labels and caption over it.
pub fn draw_row(
    asset: &MeshAsset,
    techniques: &[TechniqueRef],
    params: &Params,
    (scene, view): (&Scene, &MeshView),
    progress: Progress,
) -> Canvas {
    let layout = RowLayout::new(scene.size, techniques.len() as u32, false);
    let bg = srgb::encode_u8(BACKGROUND);
    let caption_h = layout.top;
    let mut img = RgbImage::from_pixel(layout.width, layout.height + caption_h, Rgb([bg; 3]));
    let lefts = layout.lefts();
    render_streamed_into(
        &mut img,
        (layout.top, &lefts),
        asset,
        techniques,
        params,
        scene,
        view,
        progress,
    );
    let mut canvas = Canvas::of_image(img);
    for (t, &x0) in techniques.iter().zip(&lefts) {
        layout.label(&mut canvas, &t.panel_label(), x0, layout.gap);
    }
    let centre = (
        layout.width as f32 / 2.0,
        (layout.height + caption_h / 2) as f32 - layout.gap as f32 / 2.0,
    );
    let px = (scene.size as f32 / 14.0).clamp(11.0, 28.0);
    let align = (HAlign::Center, VAlign::Middle);
    canvas.text(&caption(asset, scene, view), centre, px, align, [200; 3]);
    canvas
}

/// What the row shows beneath it: the mesh, its map and how its shadow rays start.
fn caption(asset: &MeshAsset, scene: &Scene, view: &MeshView) -> String {
    let rays = match view.geometry_offset {
        Some(c) => format!("shadow rays from the geometry offset (cutoff {c})"),
        None => "plain shadow rays".to_owned(),
    };
    format!("{}, {rays}", summary(asset, scene))
}

/// The mesh in a line, naming the map it is rendered with: its own normal texture
/// ("rivets-sphere.glb: 960 triangles, normal map 512×512"), or the user's in its place
/// ("icosphere-2.obj: 320 triangles, your normal map rivets-normal.png (512×512, gl),
/// strength 1").
pub fn summary(asset: &MeshAsset, scene: &Scene) -> String {
    let Some(m) = &scene.surface.map else {
        return asset.mesh.summary();
    };
    let t = &m.texture;
    let what = match t.kind {
        crate::shading::MapKind::Normal(y) => format!(
            "your normal map {} ({}×{}, {y}), strength {}",
            t.name, t.width, t.height, m.strength
        ),
        crate::shading::MapKind::Height => format!(
            "your bump map {} ({}×{}), strength {}°",
            t.name, t.width, t.height, scene.surface.strength
        ),
    };
    let tiles = if m.tiles > 1 {
        format!(", {} tiles", m.tiles)
    } else {
        String::new()
    };
    let n = asset.mesh.triangles.len();
    let s = if n == 1 { "" } else { "s" };
    format!("{}: {n} triangle{s}, {what}{tiles}", asset.mesh.name)
}

/// The settings a mesh file carries: software, techniques, parameters, mesh, camera, shadow
/// rays, light, material and sampling.
fn metadata(
    asset: &MeshAsset,
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
    view: &MeshView,
) -> super::Metadata {
    let mut meta = technique_metadata(techniques, params);
    meta.push("Mesh", &asset.mesh.summary());
    if let Some(m) = &scene.surface.map {
        let map = format!(
            "{} (strength {}, tiles {}), in place of the mesh's own",
            m.texture.name, m.strength, m.tiles
        );
        meta.push("Map", &map);
    }
    let camera = match view.staged_camera(asset) {
        Some(c) => format!("the file's camera '{}'", c.name),
        None => format!(
            "azimuth={} elevation={}",
            view.orbit.azimuth, view.orbit.elevation
        ),
    };
    meta.push("Camera", &camera);
    if view.tint != [1.0; 3] {
        let [r, g, b] = view.tint;
        meta.push(
            "Tint",
            &format!("R={r} G={g} B={b} (the file's base colour and light)"),
        );
    }
    let rays = match view.geometry_offset {
        Some(c) => format!("geometry offset, cutoff={c}"),
        None => "plain".to_owned(),
    };
    meta.push("Shadow rays", &rays);
    meta.push("Pipeline", &params.renderer.pipeline().describe());
    let decode = scene
        .surface
        .map
        .as_ref()
        .map(|m| m.texture.decode)
        .or(asset.mesh.normal_texture.as_ref().map(|t| t.texture.decode));
    if let Some(d) = decode {
        meta.push("Map decoding", d.describe());
    }
    let light = format!(
        "azimuth={} elevation={} (camera space)",
        scene.light.azimuth, scene.light.elevation
    );
    meta.push("Light", &light);
    push_shading(&mut meta, scene);
    meta
}
