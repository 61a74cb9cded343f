//! One colour and one line style per technique for line plots and legends.
//!
//! The built-ins take the Okabe–Ito colours (Okabe & Ito 2008, the set made to stay apart for
//! colour-blind readers) without its black, which vanishes on the dark background, plus a grey
//! and an off-white: nine colours for nine techniques. Each technique's colour is its own
//! (`Info::colour` in its file in `core/src/techniques/`). The line style is a second cue that
//! does not depend on colour at all: Figure 1's fixes (b)–(e) are solid, the no-fix baseline
//! (a) is dotted, the extra panels (f)–(i) are dashed and user techniques dash densely (then dot,
//! once their four colours come round again). The tests below check, in CIELAB, that every two
//! colours stay apart for normal vision and, under simulated deuteranopia and protanopia, every
//! two that share a line style.

use super::user::TechniqueId;
use egui::Color32;
use egui_plot::LineStyle;
use terminator_core::Technique;

/// Colours of user techniques, in turn: saturated, apart from the built-ins' Okabe–Ito set.
const USER: [Color32; 4] = [
    Color32::from_rgb(255, 80, 160),
    Color32::from_rgb(150, 255, 90),
    Color32::from_rgb(180, 130, 255),
    Color32::from_rgb(170, 120, 50),
];

/// Line styles of user techniques: one per round of [`USER`]'s colours, so that two user
/// techniques with the same colour differ in style (up to eight of them).
const USER_STYLES: [LineStyle; 2] = [
    LineStyle::Dashed { length: 4.0 },
    LineStyle::Dotted { spacing: 4.0 },
];

/// The line colour of a technique.
pub fn technique_color(t: TechniqueId) -> Color32 {
    match t {
        TechniqueId::Builtin(t) => builtin_color(t),
        TechniqueId::User { user } => USER[user as usize % USER.len()],
    }
}

/// The line colour of a built-in technique: its own (see [`Technique::colour`]).
pub fn builtin_color(t: Technique) -> Color32 {
    let [r, g, b] = t.colour();
    Color32::from_rgb(r, g, b)
}

/// The line style of a technique (see the module's documentation).
pub fn technique_style(t: TechniqueId) -> LineStyle {
    match t {
        // A technique that culls nothing (G = 1, light leaks) is the reference: dotted.
        TechniqueId::Builtin(t) if !t.spec().info().culls => LineStyle::Dotted { spacing: 6.0 },
        TechniqueId::Builtin(t) if t.in_figure_1() => LineStyle::Solid,
        TechniqueId::Builtin(_) => LineStyle::Dashed { length: 10.0 },
        TechniqueId::User { user } => USER_STYLES[(user as usize / USER.len()) % USER_STYLES.len()],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// sRGB (0–255) to linear light.
    fn linear(c: u8) -> f64 {
        let c = f64::from(c) / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    }

    /// Linear RGB to CIELAB (D65).
    fn lab([r, g, b]: [f64; 3]) -> [f64; 3] {
        let x = 0.412_456_4 * r + 0.357_576_1 * g + 0.180_437_5 * b;
        let y = 0.212_672_9 * r + 0.715_152_2 * g + 0.072_175_0 * b;
        let z = 0.019_333_9 * r + 0.119_192_0 * g + 0.950_304_1 * b;
        let f = |t: f64| {
            let d: f64 = 6.0 / 29.0;
            if t > d.powi(3) {
                t.cbrt()
            } else {
                t / (3.0 * d * d) + 4.0 / 29.0
            }
        };
        let (fx, fy, fz) = (f(x / 0.950_47), f(y), f(z / 1.088_83));
        [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
    }

    /// Colour-vision deficiencies, as Machado, Oliveira & Fernandes 2009 simulate them at full
    /// severity (matrices on linear RGB).
    #[derive(Clone, Copy, Debug)]
    enum Vision {
        Normal,
        Deuteranopia,
        Protanopia,
    }

    impl Vision {
        fn matrix(self) -> [[f64; 3]; 3] {
            match self {
                Vision::Normal => [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
                Vision::Deuteranopia => [
                    [0.367_322, 0.860_646, -0.227_968],
                    [0.280_085, 0.672_501, 0.047_413],
                    [-0.011_820, 0.042_940, 0.968_881],
                ],
                Vision::Protanopia => [
                    [0.152_286, 1.052_583, -0.204_868],
                    [0.114_503, 0.786_281, 0.099_216],
                    [-0.003_882, -0.048_116, 1.051_998],
                ],
            }
        }

        /// The colour as this reader sees it, in CIELAB.
        fn lab(self, c: Color32) -> [f64; 3] {
            let rgb = [linear(c.r()), linear(c.g()), linear(c.b())];
            let m = self.matrix();
            lab(m.map(|row| (row[0] * rgb[0] + row[1] * rgb[1] + row[2] * rgb[2]).clamp(0.0, 1.0)))
        }
    }

    /// CIE76 ΔE between two colours as `vision` sees them.
    fn delta_e(vision: Vision, a: Color32, b: Color32) -> f64 {
        let (a, b) = (vision.lab(a), vision.lab(b));
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    }

    /// The least ΔE the test asks of two line colours: clearly different at a glance.
    const MIN_DELTA_E: f64 = 20.0;

    fn ids() -> Vec<TechniqueId> {
        let users = (0..USER.len() as u32).map(|user| TechniqueId::User { user });
        Technique::ALL
            .map(TechniqueId::from)
            .into_iter()
            .chain(users)
            .collect()
    }

    #[test]
    fn the_okabe_ito_values_are_exact() {
        let hex = |t: Technique| {
            let [r, g, b] = t.colour();
            format!("#{r:02X}{g:02X}{b:02X}")
        };
        for (t, want) in [
            (Technique::Estevez, "#56B4E9"),
            (Technique::Chiang, "#009E73"),
            (Technique::DreamWorks, "#E69F00"),
            (Technique::Sine, "#CC79A7"),
            (Technique::Schussler, "#D55E00"),
            (Technique::ShadingOffset, "#0072B2"),
            (Technique::EstevezSmooth, "#F0E442"),
        ] {
            assert_eq!(hex(t), want, "{t}");
        }
    }

    #[test]
    fn every_two_technique_colours_stay_apart() {
        let ids = ids();
        let mut worst = (f64::INFINITY, String::new());
        for (i, &a) in ids.iter().enumerate() {
            for &b in &ids[i + 1..] {
                let (ca, cb) = (technique_color(a), technique_color(b));
                // Everyone must tell every two apart by colour.
                let mut visions = vec![Vision::Normal];
                // Colour-blind readers must tell apart by colour the two that share a style.
                if technique_style(a) == technique_style(b) {
                    visions.extend([Vision::Deuteranopia, Vision::Protanopia]);
                }
                for v in visions {
                    let d = delta_e(v, ca, cb);
                    if d < worst.0 {
                        worst = (d, format!("{a:?} / {b:?} ({v:?})"));
                    }
                }
            }
        }
        assert!(
            worst.0 >= MIN_DELTA_E,
            "ΔE {:.1} < {MIN_DELTA_E}: {}",
            worst.0,
            worst.1
        );
    }

    #[test]
    fn the_distance_is_computed_not_assumed() {
        // The old pair of blues (Conty Estevez and Estevez (smooth N)) fails the test's bar,
        // and a colour against itself is 0 apart.
        let old = (
            Color32::from_rgb(86, 180, 233),
            Color32::from_rgb(120, 200, 255),
        );
        assert!(delta_e(Vision::Normal, old.0, old.1) < MIN_DELTA_E);
        // Grey and the reddish purple look alike to a deuteranope.
        let (grey, purple) = (Color32::from_gray(153), Color32::from_rgb(204, 121, 167));
        assert!(delta_e(Vision::Normal, grey, purple) > MIN_DELTA_E);
        assert!(delta_e(Vision::Deuteranopia, grey, purple) < 10.0);
        assert_eq!(delta_e(Vision::Protanopia, grey, grey), 0.0);
        // Black and white are 100 apart in lightness.
        let bw = delta_e(Vision::Normal, Color32::BLACK, Color32::WHITE);
        assert!((bw - 100.0).abs() < 0.1, "{bw}");
    }

    #[test]
    fn styles_separate_what_colour_alone_cannot() {
        use TechniqueId::User;
        // A fifth user technique comes round to the first one's colour, in another style.
        assert_eq!(
            technique_color(User { user: 0 }),
            technique_color(User { user: 4 })
        );
        assert_ne!(
            technique_style(User { user: 0 }),
            technique_style(User { user: 4 })
        );
        // The baseline (a) is dotted, the fixes of Figure 1 solid, the extras dashed.
        assert!(matches!(
            technique_style(Technique::None.into()),
            LineStyle::Dotted { .. }
        ));
        assert_eq!(
            technique_style(Technique::DreamWorks.into()),
            LineStyle::Solid
        );
        assert!(matches!(
            technique_style(Technique::EstevezSmooth.into()),
            LineStyle::Dashed { .. }
        ));
    }
}
