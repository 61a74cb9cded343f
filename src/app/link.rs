//! A view as a link: the fragment of the page's address, `#technique=chiang&alpha=0.05&…`, that
//! the browser build keeps up to date as the user works and reads when a link is opened, so a
//! teacher can send a class to one view and an artist can send a colleague the α they chose.
//!
//! The fragment names the view, the technique and α and δ always, then only what differs from
//! the defaults, in a fixed order: `compare` (B, in the Compare view), `smoothing=off`,
//! `clamp=off`, `offset`, `renderer`, `quantity`, `colormap`, `extras=on`, `true-angle=on` and
//! `window` (the zoom, `X0:X1,Y0:Y1` in radians as `figure --window` takes it). `preset=NAME`
//! is read too (α and δ in the same link override it). Numbers are written as the shortest
//! text that reads back to the same value, so a link reopens exactly the view it was made from.
//! User techniques have no link of their own: a link made while one is selected names the
//! technique the window falls back to, and says so.

use super::state::{Settings, View};
use super::user::TechniqueId;
use terminator_core::renderer::Renderer;
use terminator_core::{Colormap, Params, Preset, Quantity, Technique, Window};

/// The keys a link may hold, in the order they are written.
pub const KEYS: [&str; 14] = [
    "view",
    "technique",
    "alpha",
    "delta",
    "compare",
    "smoothing",
    "clamp",
    "offset",
    "renderer",
    "quantity",
    "colormap",
    "extras",
    "true-angle",
    "window",
];

/// The id a view has in a link.
fn view_id(view: View) -> &'static str {
    match view {
        View::Single => "single",
        View::Figure1 => "figure-1",
        View::Compare => "compare",
    }
}

/// The fragment (without `#`) for the settings and zoom shown.
pub fn fragment(settings: &Settings, window: &Window) -> String {
    let d = Settings::default();
    let (p, dp) = (settings.params, Params::default());
    let id = |t: TechniqueId| t.builtin().unwrap_or(Technique::DreamWorks).id();
    let on_off = |on: bool| if on { "on" } else { "off" };
    let mut pairs: Vec<(&str, String)> = vec![
        ("view", view_id(settings.view).to_owned()),
        ("technique", id(settings.technique).to_owned()),
        ("alpha", p.alpha.to_string()),
        ("delta", p.delta.to_string()),
    ];
    if settings.view == View::Compare {
        pairs.push(("compare", id(settings.compare_with).to_owned()));
    }
    if p.smoothing != dp.smoothing {
        pairs.push(("smoothing", on_off(p.smoothing).to_owned()));
    }
    if p.clamp_alpha2 != dp.clamp_alpha2 {
        pairs.push(("clamp", on_off(p.clamp_alpha2).to_owned()));
    }
    if p.offset != dp.offset {
        pairs.push(("offset", p.offset.to_string()));
    }
    if p.renderer != dp.renderer {
        pairs.push(("renderer", p.renderer.id().to_owned()));
    }
    if settings.quantity != d.quantity {
        pairs.push(("quantity", settings.quantity.id().to_owned()));
    }
    if settings.colormap != d.colormap {
        pairs.push(("colormap", settings.colormap.name().to_owned()));
    }
    if settings.extras != d.extras {
        pairs.push(("extras", on_off(settings.extras).to_owned()));
    }
    if settings.true_angle != d.true_angle {
        pairs.push(("true-angle", on_off(settings.true_angle).to_owned()));
    }
    if !window.is_full() {
        let w = window;
        pairs.push(("window", format!("{}:{},{}:{}", w.x0, w.x1, w.y0, w.y1)));
    }
    let pairs: Vec<String> = pairs
        .into_iter()
        .map(|(k, v)| format!("{k}={}", encode(&v)))
        .collect();
    pairs.join("&")
}

/// Whether the link of these settings leaves something out: a user technique selected (or
/// compared), which no link carries.
pub fn leaves_out(settings: &Settings) -> Option<String> {
    let user = |t: TechniqueId| t.builtin().is_none();
    let compared = settings.view == View::Compare && user(settings.compare_with);
    (user(settings.technique) || compared).then(|| {
        "a link cannot carry a user technique; it shows DreamWorks in its place".to_owned()
    })
}

/// Applies a fragment (with or without its `#`) to the settings and zoom. What can be read is
/// applied; each key or value that cannot is left as it was and gets one line saying what is
/// allowed. α and δ that together pass what the sliders allow keep the values there were.
pub fn apply(fragment: &str, settings: &mut Settings, window: &mut Window) -> Vec<String> {
    let mut notes = Vec::new();
    let mut params = settings.params;
    let (mut alpha, mut delta) = (None, None);
    for pair in fragment.trim_start_matches('#').split('&') {
        if pair.is_empty() {
            continue;
        }
        let (key, raw) = pair.split_once('=').unwrap_or((pair, ""));
        let value = decode(raw);
        let result = match key {
            "view" => parse_view(&value).map(|v| settings.view = v),
            "technique" => parse(&value).map(|t: Technique| settings.technique = t.into()),
            "compare" => parse(&value).map(|t: Technique| settings.compare_with = t.into()),
            "alpha" => angle("alpha", &value).map(|a| alpha = Some(a)),
            "delta" => angle("delta", &value).map(|a| delta = Some(a)),
            "preset" => parse(&value).map(|p: Preset| {
                (params.alpha, params.delta) = (p.alpha(), p.delta());
            }),
            "smoothing" => on_off(&value).map(|b| params.smoothing = b),
            "clamp" => on_off(&value).map(|b| params.clamp_alpha2 = b),
            "offset" => offset(&value).map(|s| params.offset = s),
            "renderer" => parse(&value).map(|r: Renderer| params.renderer = r),
            "quantity" => parse(&value).map(|q: Quantity| settings.quantity = q),
            "colormap" => parse(&value).map(|c: Colormap| settings.colormap = c),
            "extras" => on_off(&value).map(|b| settings.extras = b),
            "true-angle" => on_off(&value).map(|b| settings.true_angle = b),
            "window" => parse(&value).map(|w: Window| *window = w),
            _ => Err(format!(
                "unknown key '{key}' (a link takes {} and preset)",
                KEYS.join(", ")
            )),
        };
        if let Err(why) = result {
            notes.push(format!("link: {why}"));
        }
    }
    params.alpha = alpha.unwrap_or(params.alpha);
    params.delta = delta.unwrap_or(params.delta);
    match params.validate() {
        Ok(()) => settings.params = params,
        Err(e) => notes.push(format!("link: {e}; α and δ left as they were")),
    }
    notes
}

/// A value the core parses, its error as one line.
fn parse<T: std::str::FromStr<Err = terminator_core::Error>>(value: &str) -> Result<T, String> {
    value
        .parse()
        .map_err(|e: terminator_core::Error| e.to_string())
}

fn parse_view(value: &str) -> Result<View, String> {
    View::ALL
        .into_iter()
        .find(|&v| view_id(v) == value)
        .ok_or_else(|| format!("view '{value}' is not one of single, figure-1, compare"))
}

/// α or δ: radians on the sliders' range.
fn angle(name: &str, value: &str) -> Result<f32, String> {
    let range = Settings::ANGLE_RANGE;
    match value.parse::<f32>() {
        Ok(v) if range.contains(&v) => Ok(v),
        _ => Err(format!(
            "{name} '{value}' is not radians from {} to {}",
            range.start(),
            range.end()
        )),
    }
}

fn offset(value: &str) -> Result<f32, String> {
    match value.parse::<f32>() {
        Ok(v) if (0.0..=1.0).contains(&v) => Ok(v),
        _ => Err(format!("offset '{value}' is not a number from 0 to 1")),
    }
}

fn on_off(value: &str) -> Result<bool, String> {
    match value {
        "on" => Ok(true),
        "off" => Ok(false),
        _ => Err(format!("'{value}' is not on or off")),
    }
}

/// Percent-encodes what a fragment may not hold as it is (everything but letters, digits and
/// `-._~:,`).
fn encode(value: &str) -> String {
    let mut out = String::with_capacity(value.len());
    for b in value.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~:,".contains(&b) {
            out.push(char::from(b));
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Undoes [`encode`] (and any other percent-encoding); a stray `%` stays as it is.
fn decode(value: &str) -> String {
    let bytes = value.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = bytes
            .get(i + 1..i + 3)
            .and_then(|h| std::str::from_utf8(h).ok())
            .and_then(|h| u8::from_str_radix(h, 16).ok());
        match (bytes[i], hex) {
            (b'%', Some(b)) => {
                out.push(b);
                i += 3;
            }
            (b, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn opened(fragment: &str) -> (Settings, Window, Vec<String>) {
        let (mut s, mut w) = (Settings::default(), Window::FULL);
        let notes = apply(fragment, &mut s, &mut w);
        (s, w, notes)
    }

    #[test]
    fn the_default_view_has_a_short_link() {
        let s = Settings::default();
        assert_eq!(
            fragment(&s, &Window::FULL),
            "view=single&technique=dreamworks&alpha=0.05&delta=0.1"
        );
    }

    #[test]
    fn a_link_reopens_the_view_it_was_made_from() {
        let mut s = Settings {
            view: View::Compare,
            technique: Technique::Chiang.into(),
            compare_with: Technique::Estevez.into(),
            quantity: Quantity::Shaded,
            colormap: Colormap::Magma,
            extras: true,
            true_angle: true,
            ..Settings::default()
        };
        s.params = Params {
            alpha: 0.123_456_79,
            delta: 0.017,
            smoothing: false,
            clamp_alpha2: false,
            offset: 0.25,
            renderer: Renderer::MoonRay,
        };
        let w = Window::new(0.5, 0.500_01, 0.9, 1.1).unwrap();
        let link = fragment(&s, &w);
        let (t, v, notes) = opened(&link);
        assert!(notes.is_empty(), "{notes:?}");
        assert_eq!(
            (t.view, t.technique, t.compare_with),
            (s.view, s.technique, s.compare_with)
        );
        assert_eq!(t.params, s.params);
        assert_eq!((t.quantity, t.colormap), (s.quantity, s.colormap));
        assert_eq!((t.extras, t.true_angle), (true, true));
        assert_eq!(v, w);
        // And the link of what it opened is the same link.
        assert_eq!(fragment(&t, &v), link);
    }

    #[test]
    fn the_issue_example_and_a_preset_open() {
        let (s, _, notes) = opened("#technique=chiang&alpha=0.05");
        assert!(notes.is_empty());
        assert_eq!(s.technique, Technique::Chiang.into());
        let (s, _, _) = opened("preset=moonray&delta=0.2");
        assert_eq!(
            (s.params.alpha, s.params.delta),
            (Preset::MoonRay.alpha(), 0.2)
        );
    }

    #[test]
    fn bad_keys_and_values_are_named_and_the_rest_applies() {
        let (s, w, notes) =
            opened("alpha=abc&technique=nope&colour=red&window=1:0,0:1&view=big&delta=0.2");
        assert_eq!(s.params.alpha, Params::default().alpha);
        assert_eq!(s.params.delta, 0.2);
        assert_eq!(s.technique, Settings::default().technique);
        assert!(w.is_full());
        assert_eq!(notes.len(), 5, "{notes:?}");
        assert!(notes[0].contains("alpha 'abc'") && notes[0].contains("0 to 0.5"));
        assert!(notes[1].contains("nope"));
        assert!(notes[2].contains("unknown key 'colour'"));
        assert!(notes[4].contains("view 'big'"));
        for n in &notes {
            assert!(n.starts_with("link: ") && !n.contains('\n'), "{n}");
        }
        // Past the sliders' range, or α + δ too large together: nothing changes.
        let (s, _, notes) = opened("alpha=0.9");
        assert_eq!(s.params, Params::default());
        assert_eq!(notes.len(), 1);
    }

    #[test]
    fn a_user_technique_is_said_to_be_left_out() {
        let mut s = Settings::default();
        assert!(leaves_out(&s).is_none());
        s.technique = TechniqueId::User { user: 1 };
        assert!(leaves_out(&s).is_some());
        assert!(fragment(&s, &Window::FULL).contains("technique=dreamworks"));
    }

    #[test]
    fn encoding_round_trips() {
        for v in ["0.5:0.6,0.9:1.1", "a b&c=d#e%", "ω-fix", "%zz"] {
            assert_eq!(decode(&encode(v)), v);
        }
        assert!(!encode("a b&c=d#e").contains(['&', '=', '#', ' ']));
    }

    proptest! {
        #[test]
        fn any_alpha_and_delta_on_the_sliders_round_trip(
            alpha in 0.0f32..=0.5, delta in 0.0f32..=0.5
        ) {
            let mut s = Settings::default();
            s.params.alpha = alpha;
            s.params.delta = delta;
            let (t, _, notes) = opened(&fragment(&s, &Window::FULL));
            if s.params.validate().is_ok() {
                prop_assert!(notes.is_empty());
                prop_assert_eq!(t.params, s.params);
            }
        }

        #[test]
        fn any_fragment_gives_valid_settings(text in ".{0,80}") {
            let (s, w, _) = opened(&text);
            prop_assert!(s.params.validate().is_ok());
            prop_assert!(w.x1 > w.x0 && w.y1 > w.y0);
        }
    }
}
