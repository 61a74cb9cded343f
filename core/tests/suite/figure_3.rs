//! The default scene makes the talk's Figure 3 point at a glance: just outside DreamWorks'
//! band, Chiang darkens the bump detail and DreamWorks leaves it alone; below the horizon
//! `harsh` cuts a black fringe where the bumps would be lit. The README quotes these numbers;
//! `cargo test -p terminator-core --test figure_3 -- --nocapture` prints them.

use terminator_core::shading::changes::{baseline, changes};
use terminator_core::{Geometry, Params, Scene, Technique, TechniqueRef};

/// The band just outside DreamWorks' smoothing range at the paper's α and δ (d ≤ sin 0.15 ≈
/// 0.149): lit, and untouched by a targeted fix.
const BAND: (f32, f32) = (0.16, 0.3);

/// The default scene at the preview's size and one sample per pixel, with its geometry.
fn default_scene() -> (Scene, Geometry) {
    let scene = Scene::default();
    let g = Geometry::build(&scene.surface, scene.size, 1);
    (scene, g)
}

/// Pixel indices whose centre has lo < Ng·ωi < hi.
fn band(g: &Geometry, scene: &Scene, (lo, hi): (f32, f32)) -> Vec<usize> {
    let wi = scene.light.direction();
    (0..(scene.size * scene.size) as usize)
        .filter(|&k| {
            let c = g.centre(k as u32 % scene.size, k as u32 / scene.size);
            let d = c.ng.dot(wi);
            c.hit() && d > lo && d < hi
        })
        .collect()
}

fn mean(img: &[f32], pixels: &[usize]) -> f64 {
    pixels.iter().map(|&k| f64::from(img[k])).sum::<f64>() / pixels.len() as f64
}

#[test]
fn chiang_darkens_the_band_and_dreamworks_leaves_it() {
    let (scene, g) = default_scene();
    let p = Params::default();
    let pixels = band(&g, &scene, BAND);
    assert!(pixels.len() > 2000, "{} pixels in the band", pixels.len());
    let harsh = mean(&g.shade(Technique::Harsh, &p, &scene), &pixels);
    let change = |t: Technique| (mean(&g.shade(t, &p, &scene), &pixels) - harsh) / harsh;
    let (chiang, estevez, dw) = (
        change(Technique::Chiang),
        change(Technique::Estevez),
        change(Technique::DreamWorks),
    );
    println!(
        "band {:.2} < Ng·ωi < {:.2}, {} pixels: mean luminance against harsh: chiang {:+.1} %, \
         estevez {:+.1} %, dreamworks {:+.2} %",
        BAND.0,
        BAND.1,
        pixels.len(),
        100.0 * chiang,
        100.0 * estevez,
        100.0 * dw
    );
    assert!(chiang <= -0.08, "chiang changes the band by {chiang}");
    assert!(dw.abs() < 0.005, "dreamworks changes the band by {dw}");
    assert!(estevez < 0.0, "estevez darkens it too: {estevez}");
}

#[test]
fn harsh_shows_its_black_fringe() {
    let (scene, g) = default_scene();
    let p = Params::default();
    // Just below the geometric horizon, where `harsh` is black by definition: a clear share
    // of the bumps still face the light there, and `none` lights them.
    let below = band(&g, &scene, (-0.15, 0.0));
    let none = g.shade(Technique::None, &p, &scene);
    let harsh = g.shade(Technique::Harsh, &p, &scene);
    let lit = below.iter().filter(|&&k| none[k] > 0.01).count();
    let share = lit as f64 / below.len() as f64;
    println!(
        "fringe: {lit} of {} pixels just below the horizon ({:.0} %) lit by none, black in harsh",
        below.len(),
        100.0 * share
    );
    assert!(share > 0.2, "{share}");
    assert!(below.iter().all(|&k| harsh[k] == 0.0));
}

#[test]
fn the_bumps_lean_well_away_from_ng() {
    let (scene, g) = default_scene();
    let wi = scene.light.direction();
    let lit: Vec<f32> = g
        .samples
        .iter()
        .filter(|s| s.hit() && s.ng.dot(wi) > 0.0)
        .map(|s| s.ng.dot(s.ns).clamp(-1.0, 1.0).acos().to_degrees())
        .collect();
    let within_10 = lit.iter().filter(|&&a| a <= 10.0).count() as f64 / lit.len() as f64;
    let over_20 = lit.iter().filter(|&&a| a > 20.0).count() as f64 / lit.len() as f64;
    println!(
        "lit pixels: {:.0} % within 10° of Ng, {:.0} % beyond 20°",
        100.0 * within_10,
        100.0 * over_20
    );
    // The issue that asked for this scene: 90 % within 10° is too gentle.
    assert!(within_10 < 0.6 && over_20 > 0.1, "{within_10} {over_20}");
}

#[test]
fn the_changes_table_of_the_default_scene() {
    let (scene, g) = default_scene();
    let p = Params::default();
    let harsh = baseline(&g, &p, &scene);
    for t in Technique::FIGURE_1 {
        let t: TechniqueRef = t.into();
        let c = changes(&g, &t, &p, &scene, &g.shade(&t, &p, &scene), &harsh);
        let band = c
            .outside_band
            .map_or_else(|| "no band".to_owned(), |n| format!("{n} outside its band"));
        println!(
            "{:<11} changes {:>5.1} % of {} lit pixels, reaching {:>4.1}° above the horizon; {band}",
            t.id(),
            100.0 * c.share(),
            c.lit,
            c.reach_deg
        );
        if t.is(Technique::DreamWorks) {
            assert_eq!(c.outside_band, Some(0));
            assert!(c.share() < 0.1 && c.reach_deg <= (p.alpha + p.delta).to_degrees() + 0.01);
        }
        if t.is(Technique::Chiang) {
            assert!(c.share() > 0.2, "{c:?}");
        }
    }
}
