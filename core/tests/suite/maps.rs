//! The user's own maps, with maps the tests make: what they do to Ns, that the conventions and
//! bit depths agree, and that bad files are refused with one line before they cost memory.

// Test helpers unwrap: a panic here is the failure report.
#![allow(clippy::unwrap_used)]

use image::{DynamicImage, ImageBuffer, Luma, Rgb, RgbImage};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use terminator_core::renderer::MapDecode;
use terminator_core::{
    Error, Geometry, MapKind, NormalMap, Params, Scene, Surface, SurfaceKind, SurfaceMap,
    Technique, YConvention,
};

const SIZE: u32 = 64;

/// A tangent-space normal map of 32×32 texels from a function of the texel, 16-bit.
fn normal_map_16(f: impl Fn(u32, u32) -> [f32; 3]) -> DynamicImage {
    let img = ImageBuffer::from_fn(32, 32, |x, y| {
        Rgb(f(x, y).map(|c| ((c * 0.5 + 0.5) * 65535.0).round() as u16))
    });
    DynamicImage::ImageRgb16(img)
}

/// Writes `img` into `dir` as `name` and loads it as a map of `kind`.
fn load(dir: &Path, name: &str, img: &DynamicImage, kind: MapKind) -> Arc<NormalMap> {
    let path = dir.join(name);
    img.save(&path).unwrap();
    Arc::new(NormalMap::load(&path, kind).unwrap())
}

fn scene_with(kind: SurfaceKind, map: Arc<NormalMap>, tiles: u32) -> Scene {
    Scene {
        surface: Surface {
            kind,
            map: Some(SurfaceMap {
                tiles,
                ..SurfaceMap::new(map)
            }),
            ..Surface::default()
        },
        size: SIZE,
        ..Scene::default()
    }
}

/// A wavy map: the lean varies across s and t, so a flipped or swapped axis shows.
fn wavy(x: u32, y: u32) -> [f32; 3] {
    let (a, b) = ((x as f32 * 0.4).sin() * 0.5, (y as f32 * 0.7).cos() * 0.4);
    let z = (1.0 - a * a - b * b).sqrt();
    [a, b, z]
}

/// A baker's flat texel (128, 128, 255) read as glTF and the renderers read it (2c − 1) leans
/// every Ns by the same 0.318° (atan(√2 / 255)), the lean Cycles shows; read symmetrically it
/// leaves Ns equal to Ng.
#[test]
fn a_flat_map_leans_ns_a_third_of_a_degree_unless_read_symmetrically() {
    let dir = tempfile::tempdir().unwrap();
    let flat = DynamicImage::ImageRgb8(RgbImage::from_pixel(8, 8, Rgb([128, 128, 255])));
    let gltf = load(
        dir.path(),
        "flat.png",
        &flat,
        MapKind::Normal(YConvention::Gl),
    );
    let symmetric = Arc::new((*gltf).clone().with_decode(MapDecode::Symmetric));
    let lean = (2f32.sqrt() / 255.0).atan().sin();
    for (map, sin_x) in [(gltf, lean), (symmetric, 0.0)] {
        for kind in [SurfaceKind::Bumps, SurfaceKind::Plane] {
            let s = scene_with(kind, map.clone(), 3);
            let g = Geometry::build(&s.surface, SIZE, 2);
            let hits: Vec<_> = g.samples.iter().filter(|s| s.hit()).collect();
            assert!(hits.len() > 1000, "{kind}");
            for h in hits {
                assert!((h.sin_x - sin_x).abs() < 2e-5, "{kind}: {h:?}");
            }
        }
    }
}

#[test]
fn a_directx_map_read_as_dx_renders_as_its_opengl_twin() {
    let dir = tempfile::tempdir().unwrap();
    let gl = normal_map_16(wavy);
    let dx = normal_map_16(|x, y| {
        let [a, b, z] = wavy(x, y);
        [a, -b, z]
    });
    let gl = load(dir.path(), "gl.png", &gl, MapKind::Normal(YConvention::Gl));
    let dx_right = load(dir.path(), "dx.png", &dx, MapKind::Normal(YConvention::Dx));
    let dx_wrong = Arc::new(
        NormalMap::load(&dir.path().join("dx.png"), MapKind::Normal(YConvention::Gl)).unwrap(),
    );
    let p = Params::default();
    for kind in [SurfaceKind::Bumps, SurfaceKind::Plane] {
        let render = |m: &Arc<NormalMap>| {
            let s = scene_with(kind, m.clone(), 2);
            Geometry::build(&s.surface, SIZE, 1).render(Technique::DreamWorks, &p, &s)
        };
        // Equal but for the last bit of the 16-bit encoding, which rounds +v and −v apart.
        let same = largest_difference(&render(&gl), &render(&dx_right));
        assert!(same <= 1, "{kind}: {same} levels apart");
        let wrong = largest_difference(&render(&gl), &render(&dx_wrong));
        assert!(
            wrong > 10,
            "{kind}: the convention matters, yet only {wrong} levels apart"
        );
    }
}

#[test]
fn eight_and_sixteen_bit_copies_of_a_map_agree() {
    let dir = tempfile::tempdir().unwrap();
    let sixteen = normal_map_16(wavy);
    let eight = DynamicImage::ImageRgb8(sixteen.to_rgb8());
    let kind = MapKind::Normal(YConvention::Gl);
    let a = load(dir.path(), "16.png", &sixteen, kind);
    let b = load(dir.path(), "8.png", &eight, kind);
    let tiff = load(dir.path(), "16.tif", &sixteen, kind);
    let exr = load(
        dir.path(),
        "f.exr",
        &DynamicImage::ImageRgb32F(sixteen.to_rgb32f()),
        kind,
    );
    let s = scene_with(SurfaceKind::Bumps, a, 1);
    let ga = Geometry::build(&s.surface, SIZE, 1);
    // 8 bits step by 1/127 per channel: up to about 0.65° between the copies.
    for (other, tolerance_deg) in [(b, 1.0f32), (tiff, 0.05), (exr, 0.05)] {
        let s = scene_with(SurfaceKind::Bumps, other.clone(), 1);
        let gb = Geometry::build(&s.surface, SIZE, 1);
        for (x, y) in ga.samples.iter().zip(&gb.samples).filter(|(x, _)| x.hit()) {
            let angle = x.ns.dot(y.ns).clamp(-1.0, 1.0).acos().to_degrees();
            assert!(angle < tolerance_deg, "{}: {angle}°", other.name);
        }
    }
}

#[test]
fn a_known_tilt_gives_its_x_at_every_pixel() {
    let dir = tempfile::tempdir().unwrap();
    for (theta, kind) in [(25f32, SurfaceKind::Bumps), (60.0, SurfaceKind::Plane)] {
        let (s, c) = theta.to_radians().sin_cos();
        // Leaning along s, then along t: x is the same.
        for lean in [[s, 0.0, c], [0.0, -s, c]] {
            let img = normal_map_16(|_, _| lean);
            let map = load(
                dir.path(),
                "tilt.png",
                &img,
                MapKind::Normal(YConvention::Gl),
            );
            let scene = scene_with(kind, map, 1);
            let g = Geometry::build(&scene.surface, SIZE, 1);
            let mut n = 0;
            for h in g.samples.iter().filter(|s| s.hit()) {
                let x = h.sin_x.atan2(h.cos_x).to_degrees();
                assert!((x - theta).abs() < 0.05, "{kind}: x = {x}, want {theta}");
                n += 1;
            }
            assert!(n > 500);
        }
    }
}

#[test]
fn the_map_strength_and_a_height_maps_strength_set_the_lean() {
    let dir = tempfile::tempdir().unwrap();
    // A height map of one sine period across: the steepest texel leans exactly `strength`.
    let wave = ImageBuffer::from_fn(64, 8, |x, _| {
        let h = (2.0 * std::f32::consts::PI * x as f32 / 64.0).sin();
        Luma([((0.5 + 0.4 * h) * 65535.0).round() as u16])
    });
    let map = load(
        dir.path(),
        "h.png",
        &DynamicImage::ImageLuma16(wave),
        MapKind::Height,
    );
    for strength in [10.0f32, 45.0] {
        let mut scene = scene_with(SurfaceKind::Plane, map.clone(), 1);
        scene.surface.strength = strength;
        let g = Geometry::build(&scene.surface, 128, 1);
        let max = g
            .samples
            .iter()
            .filter(|s| s.hit())
            .map(|s| s.sin_x.atan2(s.cos_x).to_degrees())
            .fold(0.0f32, f32::max);
        assert!((max - strength).abs() < 0.5, "{max} vs {strength}");
    }
    // K = 0 flattens a normal map.
    let img = normal_map_16(wavy);
    let map = load(dir.path(), "w.png", &img, MapKind::Normal(YConvention::Gl));
    let mut scene = scene_with(SurfaceKind::Bumps, map, 1);
    scene.surface.map.as_mut().unwrap().strength = 0.0;
    let g = Geometry::build(&scene.surface, SIZE, 1);
    assert!(g.samples.iter().filter(|s| s.hit()).all(|s| s.sin_x < 1e-3));
}

#[test]
fn every_output_stays_in_range_with_a_wild_map() {
    let dir = tempfile::tempdir().unwrap();
    // Texels pointing anywhere, below the surface included.
    let img = normal_map_16(|x, y| {
        let a = x as f32 * 1.7 + y as f32 * 0.3;
        [a.sin(), (a * 1.3).cos(), (a * 0.7).sin()]
    });
    let map = load(
        dir.path(),
        "wild.png",
        &img,
        MapKind::Normal(YConvention::Gl),
    );
    let p = Params::default();
    for kind in [SurfaceKind::Bumps, SurfaceKind::Plane] {
        let mut s = scene_with(kind, map.clone(), 5);
        s.surface.map.as_mut().unwrap().strength = 8.0;
        let g = Geometry::build(&s.surface, SIZE, 2);
        for t in Technique::ALL {
            let img = g.shade(t, &p, &s);
            assert!(img.iter().all(|v| v.is_finite() && *v >= 0.0), "{kind} {t}");
        }
    }
}

/// The largest difference of two renders of one size, in levels.
fn largest_difference(a: &RgbImage, b: &RgbImage) -> u8 {
    assert_eq!(a.dimensions(), b.dimensions());
    a.as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0)
}

fn err(path: &Path) -> Error {
    NormalMap::load(path, MapKind::Normal(YConvention::Gl)).unwrap_err()
}

/// CRC-32 (IEEE), for hand-made PNG chunks.
fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = 0xFFFF_FFFFu32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

/// A PNG whose header claims `w`×`h` pixels, with no image data worth the name.
fn png_claiming(w: u32, h: u32) -> Vec<u8> {
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let chunk = |out: &mut Vec<u8>, kind: &[u8], data: &[u8]| {
        out.extend((data.len() as u32).to_be_bytes());
        let mut body = kind.to_vec();
        body.extend(data);
        out.extend(&body);
        out.extend(crc32(&body).to_be_bytes());
    };
    let mut ihdr = Vec::new();
    ihdr.extend(w.to_be_bytes());
    ihdr.extend(h.to_be_bytes());
    ihdr.extend([8, 2, 0, 0, 0]);
    chunk(&mut out, b"IHDR", &ihdr);
    chunk(
        &mut out,
        b"IDAT",
        &[0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01],
    );
    chunk(&mut out, b"IEND", &[]);
    out
}

#[test]
fn bad_files_are_refused_with_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let at = |name: &str, bytes: &[u8]| -> PathBuf {
        let p = dir.path().join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    };
    let garbage = err(&at("garbage.png", b"this is not an image at all"));
    assert!(garbage.to_string().contains("garbage.png"), "{garbage}");
    assert!(!garbage.is_usage());

    // A real PNG cut short.
    let mut good = Vec::new();
    normal_map_16(wavy)
        .write_to(
            &mut std::io::Cursor::new(&mut good),
            image::ImageFormat::Png,
        )
        .unwrap();
    let truncated = err(&at("cut.png", &good[..good.len() / 2]));
    assert!(truncated.to_string().contains("cut.png"), "{truncated}");

    let bomb = err(&at("bomb.png", &png_claiming(60_000, 60_000))).to_string();
    assert!(
        bomb.contains("60000×60000") && bomb.contains("at most"),
        "{bomb}"
    );
    let zero = err(&at("zero.png", &png_claiming(0, 16))).to_string();
    assert!(zero.contains("zero.png"), "{zero}");

    let empty = err(&at("empty.png", b"")).to_string();
    assert!(empty.contains("empty.png"), "{empty}");
    let missing = err(&dir.path().join("missing.png"));
    assert!(missing.to_string().contains("missing.png") && !missing.is_usage());
    let folder = err(dir.path()).to_string();
    assert!(folder.contains("not a regular file"), "{folder}");
    for e in [
        garbage.to_string(),
        truncated.to_string(),
        bomb,
        empty,
        folder,
    ] {
        assert_eq!(e.lines().count(), 1, "{e}");
    }
}

#[cfg(unix)]
#[test]
fn a_fifo_is_refused_without_hanging() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("map.png");
    let status = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(status.success());
    let e = err(&fifo).to_string();
    assert!(e.contains("not a regular file"), "{e}");
}

mod fuzz {
    use super::*;
    use proptest::prelude::*;

    /// A small valid map file of each format, to mutate.
    fn seeds() -> Vec<(&'static str, Vec<u8>)> {
        let img = normal_map_16(wavy);
        [
            (
                "png",
                image::ImageFormat::Png,
                DynamicImage::ImageRgb8(img.to_rgb8()),
            ),
            ("png", image::ImageFormat::Png, img.clone()),
            ("tif", image::ImageFormat::Tiff, img.clone()),
            (
                "jpg",
                image::ImageFormat::Jpeg,
                DynamicImage::ImageRgb8(img.to_rgb8()),
            ),
            (
                "exr",
                image::ImageFormat::OpenExr,
                DynamicImage::ImageRgb32F(img.to_rgb32f()),
            ),
        ]
        .into_iter()
        .map(|(ext, format, img)| {
            let mut bytes = Vec::new();
            img.write_to(&mut std::io::Cursor::new(&mut bytes), format)
                .unwrap();
            (ext, bytes)
        })
        .collect()
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, failure_persistence: None, ..ProptestConfig::default() })]

        /// Flipped bytes, cut files and junk: the loader answers, never panics, and a map it
        /// accepts samples to unit normals.
        #[test]
        fn mutated_map_files_never_panic(
            which in 0usize..5,
            flips in prop::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 0..8),
            cut in any::<prop::sample::Index>(),
            junk in prop::collection::vec(any::<u8>(), 0..64),
            height in any::<bool>(),
        ) {
            let (ext, mut bytes) = seeds().swap_remove(which);
            for (at, v) in flips {
                let i = at.index(bytes.len());
                bytes[i] ^= v;
            }
            bytes.truncate(cut.index(bytes.len() + 1));
            bytes.extend(junk);
            let dir = tempfile::tempdir().unwrap();
            let path = dir.path().join(format!("m.{ext}"));
            std::fs::write(&path, &bytes).unwrap();
            let kind = if height { MapKind::Height } else { MapKind::Normal(YConvention::Dx) };
            match NormalMap::load(&path, kind) {
                Ok(m) => {
                    for st in [glam::Vec2::ZERO, glam::Vec2::new(0.3, 0.9)] {
                        let n = m.sample(st, 1.0);
                        prop_assert!(n.is_finite() && (n.length() - 1.0).abs() < 1e-4 && n.z > 0.0);
                    }
                }
                Err(e) => prop_assert_eq!(e.to_string().lines().count(), 1),
            }
        }
    }
}
