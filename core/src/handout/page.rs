//! The handout's page: the talk's argument in eight short topics, each a `<section>` that
//! prints on a page of its own, around the figures written beside it and the claims checked
//! at the handout's parameters. Plain HTML and CSS, no scripts, no fonts or anything else
//! fetched: it opens offline and prints as it shows.

use super::{Handout, SECTION_X, escape, math};
use crate::claims::Verdict;
use crate::renderer::Renderer;
use crate::snippet::{Lang, snippet};
use crate::{Params, Preset, Technique, TechniqueRef};

/// The page's style: a readable column on screen; in print, one topic a page, no links'
/// colours, figures scaled to the page.
const STYLE: &str = "
:root { color-scheme: light; }
body { font: 16px/1.5 system-ui, sans-serif; color: #1b1b1b; background: #fff;
  max-width: 62rem; margin: 0 auto; padding: 1.5rem; }
h1 { font-size: 1.9rem; margin: 0 0 .3rem; }
h2 { font-size: 1.35rem; border-bottom: 1px solid #ccc; padding-bottom: .2rem; }
section { margin: 2.5rem 0; }
figure { margin: 1rem 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; box-sizing: border-box; }
figcaption { font-size: .9rem; color: #444; }
.params { background: #f4f4f4; padding: .6rem 1rem; border-radius: 4px; }
.eq { display: flex; align-items: center; gap: 1rem; margin: .6rem 0; font-size: 1.15rem; }
.eq math { flex: 1; min-width: 0; }
.eq-n { color: #555; }
pre { background: #f6f6f6; padding: .6rem; overflow-x: auto; font-size: .8rem; }
table { border-collapse: collapse; width: 99.5%; font-size: .92rem; table-layout: fixed; }
col.mark { width: 2.5rem; } col.claim { width: 48%; }
th, td { border: 1px solid #ccc; padding: .35rem .5rem; text-align: left; vertical-align: top; }
td.mark { font-size: 1.2rem; text-align: center; }
tr.holds td.mark { color: #2b8a3e; }
tr.fails td.mark { color: #c92a2a; }
td.num { font-family: ui-monospace, monospace; overflow-wrap: anywhere; }
code { font-family: ui-monospace, monospace; font-size: .9em; }
@page { margin: 16mm; }
@media print {
  body { max-width: none; padding: 0; font-size: 11pt; }
  nav { display: none; }
  section { break-before: page; margin: 0; }
  figure, table, .eq, pre { break-inside: avoid; }
  pre { white-space: pre-wrap; overflow-wrap: anywhere; }
  table { font-size: 9.5pt; }
  a { color: inherit; text-decoration: none; }
}
";

/// The preset whose α and δ `p` has, other than the paper's (whose flags are the plain
/// numbers).
fn preset_of(p: &Params) -> Option<Preset> {
    Preset::ALL
        .into_iter()
        .filter(|&pr| pr != Preset::Paper)
        .find(|pr| pr.alpha() == p.alpha && pr.delta() == p.delta)
}

/// The flags that give α and δ (or the renderer): what DreamWorks' snippet reads.
pub fn angle_flags(p: &Params) -> String {
    match (p.renderer, preset_of(p)) {
        (Renderer::Paper, Some(pr)) => format!("--preset {}", pr.id()),
        (Renderer::Paper, None) => format!("--alpha {} --delta {}", p.alpha, p.delta),
        (r, _) => format!("--renderer {}", r.id()),
    }
}

/// The command-line flags that give `p`, for the page's "made with" lines.
pub fn flags(p: &Params) -> String {
    match p.renderer {
        Renderer::Paper => {
            let mut f = angle_flags(p);
            if !p.smoothing {
                f += " --no-smoothing";
            }
            if !p.clamp_alpha2 {
                f += " --no-clamp";
            }
            f
        }
        r => format!("--renderer {}", r.id()),
    }
}

/// The parameters in words.
fn parameters(p: &Params) -> String {
    let option = |on: bool, eq: &str| {
        if on {
            "on, as published".to_owned()
        } else {
            format!("off, the talk's {eq}")
        }
    };
    let from = preset_of(p).map_or_else(String::new, |pr| format!("{}: ", pr.label()));
    match p.renderer {
        Renderer::Paper => format!(
            "{from}α = {:.4} rad ({:.2}°), δ = {:.4} rad ({:.2}°); Chiang's smoothing {}; \
             Conty Estevez's α² clamp {}.",
            p.alpha,
            p.alpha.to_degrees(),
            p.delta,
            p.delta.to_degrees(),
            option(p.smoothing, "Eq. 1"),
            option(p.clamp_alpha2, "Eq. 2")
        ),
        r => format!(
            "Every technique as {} ships it, with its own constants built in.",
            r.name()
        ),
    }
}

/// One claim as a table row.
fn claim_row(v: &Verdict) -> String {
    let (class, mark, word) = if v.holds {
        ("holds", "✓", "holds")
    } else {
        ("fails", "✗", "does not hold")
    };
    format!(
        "<tr class=\"{class}\" id=\"claim-{id}\"><td class=\"mark\" title=\"{word}\">{mark}</td>\
         <td>{statement}<br><small>{source}</small></td><td class=\"num\">{check}</td></tr>\n",
        id = escape(v.id),
        statement = escape(v.statement),
        source = escape(v.source),
        check = escape(&v.check()),
    )
}

/// The listing of DreamWorks' fix at `p`, C++, the function alone (as `snippet` writes it).
fn listing(p: &Params) -> String {
    let code = snippet(Technique::DreamWorks, p, Lang::Cpp);
    let start = code.find("inline float shadow_terminator").unwrap_or(0);
    code[start..].trim_end().to_owned()
}

/// The page's context: the handout and the flags that give its parameters.
struct Ctx<'a> {
    h: &'a Handout,
    flags: String,
    /// The claims at the handout's parameters.
    verdicts: &'a [Verdict],
    /// The panels the figures show.
    panels: Vec<TechniqueRef>,
}

impl Ctx<'_> {
    /// Whether the figures show `t`.
    fn shows(&self, t: Technique) -> bool {
        self.panels.iter().any(|p| p.is(t))
    }

    /// Whether the claim `id` holds at the handout's parameters.
    fn holds(&self, id: &str) -> bool {
        self.verdicts.iter().any(|v| v.id == id && v.holds)
    }

    /// DreamWorks leaves the light away from the horizon alone at these parameters.
    fn targeted(&self) -> bool {
        self.holds("dreamworks-leaves-light-away-from-the-horizon-alone")
    }

    /// Under a renderer, what the figures are: its own techniques.
    fn under(&self) -> String {
        match self.h.params.renderer {
            Renderer::Paper => String::new(),
            r => format!(
                "Every panel is the technique as {} ships it; those it does not ship are left \
                 out. ",
                r.name()
            ),
        }
    }

    /// What each shown panel of Figure 1 is, in a sentence each.
    fn panel_lines(&self) -> String {
        let width = (self.h.params.alpha + self.h.params.delta).to_degrees();
        self.panels
            .iter()
            .map(|t| {
                let l = escape(&t.panel_label());
                match t.builtin() {
                    Some(Technique::None) => {
                        format!("{l} is no fix at all: light leaks below the horizon.")
                    }
                    Some(Technique::Harsh) => format!(
                        "{l} culls the light below the horizon with a hard line at <em>x</em> \
                         + <em>y</em> = π/2: the black fringe on a bumpy surface."
                    ),
                    Some(Technique::Estevez) => {
                        format!("{l} is Conty Estevez et al.'s softening.")
                    }
                    Some(Technique::Chiang) => format!("{l} is Chiang et al.'s softening."),
                    Some(Technique::DreamWorks) if self.targeted() => format!(
                        "{l} is the talk's targeted smoothstep: a band along the line and \
                         nothing elsewhere."
                    ),
                    Some(Technique::DreamWorks) => format!(
                        "{l} is the talk's targeted smoothstep, here with a band so wide (up to \
                         α + δ = {width:.1}°) that it dims light away from the horizon too."
                    ),
                    _ => format!("{l} is {}.", escape(t.name())),
                }
            })
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// The head, the title block and the contents.
fn head(c: &Ctx<'_>, difference: bool) -> String {
    format!(
        r##"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="generator" content="{software}">
<title>The shadow terminator: a lesson on Deshmukh &amp; Green 2020</title>
<style>{STYLE}</style>
</head>
<body>
<header>
<h1>The shadow terminator, in one framework</h1>
<p>A lesson on Deshmukh &amp; Green 2020, “Predictable and Targeted Softening of the Shadow
Terminator” (SIGGRAPH 2020 Talks, DreamWorks Animation; the fix MoonRay ships).</p>
<p class="params"><strong>Parameters.</strong> {parameters}<br>
Every figure and number on these pages was computed by {software} at these parameters; the
last page says how to make each again.</p>
</header>
<nav><ol>
<li><a href="#framework">The framework</a></li>
<li><a href="#figure-1">Every fix as a picture</a></li>
<li><a href="#equations">The fixes as equations</a></li>
<li><a href="#spheres">On a bumpy sphere</a></li>
<li><a href="#cross-section">A cross-section</a></li>
<li><a href="#claims">The talk's claims, checked</a></li>
{difference_nav}<li><a href="#sources">Where the numbers come from</a></li>
</ol></nav>

"##,
        software = escape(&c.h.software),
        parameters = escape(&parameters(&c.h.params)),
        difference_nav = if difference {
            "<li><a href=\"#difference\">Where two fixes differ</a></li>\n"
        } else {
            ""
        },
    )
}

/// 1: the framework and its diagram.
const FRAMEWORK: &str = r##"<section id="framework"><h2>1. The framework</h2>
<p>A bump or normal map gives a shading normal N<sub>s</sub> that leans away from the
geometric normal N<sub>g</sub>. Light is shaded about N<sub>s</sub>, but light from below the
geometric horizon must be culled, or it leaks through the surface. The talk puts every fix in
one picture with two angles:</p>
<ul>
<li><em>x</em> = ∠(N<sub>s</sub>, N<sub>g</sub>), from 0 to π/2: how far the shading normal leans;</li>
<li><em>y</em> = signed ∠(N<sub>s</sub>, ω<sub>i</sub>), from −π/2 to π/2: where the light is,
negative toward N<sub>g</sub>.</li>
</ul>
<p>With the three vectors in one plane, ∠(N<sub>g</sub>, ω<sub>i</sub>) = <em>x</em> + <em>y</em>,
and light is below the geometric horizon exactly where <em>x</em> + <em>y</em> ≥ π/2. The red
wedge is what the shading hemisphere lets in but the geometry does not: where the terminator
lives.</p>
<figure><img src="framework.svg" alt="Ng, Ns and the light direction with the angles x and y"
width="380"><figcaption>The talk's Figure 2, at x = 30° and y = 45°.</figcaption></figure>
</section>

"##;

/// 2: Figure 1 as G and as G · cos y.
fn figures(c: &Ctx<'_>) -> String {
    let (under, lines) = (c.under(), c.panel_lines());
    format!(
        r##"<section id="figure-1"><h2>2. Every fix as a picture</h2>
<p>Each fix is a factor G(N<sub>g</sub>, N<sub>s</sub>, ω<sub>i</sub>) on the light, drawn over
the square of (<em>x</em>, <em>y</em>): yellow lets the light through, dark blue removes it.
{under}{lines}</p>
<figure><img src="figure-1.png" alt="Figure 1, G of the five techniques over the square">
<figcaption>G. Made with <code>terminator-explorer figure --panel-size {n} {flags} --out
figure-1.png</code>.</figcaption></figure>
<p>Times the cosine cos <em>y</em> a diffuse surface shows, the same fixes look as a render does:</p>
<figure><img src="figure-1-shaded.png" alt="Figure 1 shaded, G times cos y">
<figcaption>G · cos y. Made with <code>terminator-explorer figure --quantity shaded
--panel-size {n} {flags} --out figure-1-shaded.png</code>.</figcaption></figure>
</section>

"##,
        n = c.h.panel_size,
        flags = escape(&c.flags)
    )
}

/// 3: the three equations, and the fix as code where the renderer ships it.
fn equations(c: &Ctx<'_>) -> String {
    let p = &c.h.params;
    // The snippet reads α and δ only (the published options are Chiang's and Estevez's).
    let flags = escape(&angle_flags(p));
    let listing_part = if p.renderer.ships().contains(&Technique::DreamWorks) {
        format!(
            "<p>The fix as code at these parameters (C++; <code>terminator-explorer snippet -t \
             dreamworks --lang cpp {flags}</code> prints it with the types it needs):</p>\
             <pre><code>{}</code></pre>",
            escape(&listing(p))
        )
    } else {
        format!(
            "<p>{} ships no DreamWorks fix, so there is no code for it here.</p>",
            p.renderer.name()
        )
    };
    let smoothing = if p.smoothing {
        "the panel adds the published smoothing −g³ + g² + g to the talk's form"
    } else {
        "the panel draws it exactly, the published smoothing off"
    };
    let clamp = if p.clamp_alpha2 {
        "the panel clamps α² = ⅛ tan²x to [0, 1], as published"
    } else {
        "the panel draws it exactly, the clamp off"
    };
    format!(
        r##"<section id="equations"><h2>3. The fixes as equations</h2>
<p>Chiang et al. 2019 as the talk writes it (Figure 1 d; {smoothing}):</p>
{chiang}
<p>Conty Estevez et al. 2019 (Figure 1 c; {clamp}):</p>
{estevez}
<p>The talk's own fix (Figure 1 e): a ramp of the cosine to the geometric normal over a band
of width α at the horizon,</p>
{dreamworks}
<p>which the talk's listing widens by δ as N<sub>s</sub> leans, putting d in place of
sin α, and smooths with a cubic Hermite step:</p>
{dreamworks_listing}
{listing_part}
</section>

"##,
        chiang = math::chiang(),
        estevez = math::estevez(),
        dreamworks = math::dreamworks(),
        dreamworks_listing = math::dreamworks_listing(),
    )
}

/// 4: the spheres and their close-ups.
fn spheres(c: &Ctx<'_>) -> String {
    let scene = &c.h.scene;
    let mut notes = Vec::new();
    if c.shows(Technique::Harsh) {
        notes.push("(b) Harsh shows the black fringe.".to_owned());
    }
    if c.shows(Technique::Estevez) || c.shows(Technique::Chiang) {
        notes.push("The published softenings soften it but also dim the bumps' lit sides.".into());
    }
    if c.shows(Technique::DreamWorks) {
        notes.push(if c.targeted() {
            "(e) DreamWorks softens only the fringe.".into()
        } else {
            "(e) DreamWorks softens the fringe and, with a band this wide, dims the bumps' lit \
             sides too."
                .into()
        });
    }
    let notes = notes.join(" ");
    format!(
        r##"<section id="spheres"><h2>4. On a bumpy sphere</h2>
<p>The same factors on a bump-mapped sphere lit from the side, with a close-up of the
terminator under each. {notes} (The talk's Figure 3 shows this comparison as (a) the artifact,
(b) Conty Estevez, (c) Chiang and (d) its own fix.)</p>
<figure><img src="spheres.png" alt="Five spheres, one per technique, with close-ups">
<figcaption>{scene_summary}, {size} pixels, {spp} samples a pixel. Made with
<code>terminator-explorer sphere --row --size {size} --spp {spp} {flags} --out spheres.png</code>.</figcaption></figure>
</section>

"##,
        scene_summary = escape(&scene.surface.summary()),
        size = scene.size,
        spp = scene.spp,
        flags = escape(&c.flags),
    )
}

/// 5: the cross-section.
fn cross_section() -> String {
    let x_deg = SECTION_X.to_degrees();
    format!(
        r##"<section id="cross-section"><h2>5. A cross-section</h2>
<p>G against <em>y</em> at <em>x</em> = {x_deg:.0}°, a shading normal leaning 30°: the horizon
is at <em>y</em> = {horizon:.0}°. Where a curve drops below 1 left of the dashed line, that fix
dims light that needed no softening.</p>
<figure><img src="cross-section.svg" alt="G against y at x = 30 degrees for each technique">
<figcaption>Each curve is the technique's G at 481 values of <em>y</em>; the red dashed line is
the horizon.</figcaption></figure>
</section>

"##,
        horizon = 90.0 - x_deg
    )
}

/// 6: the claims table.
fn claims(c: &Ctx<'_>) -> String {
    let verdicts = c.verdicts;
    let hold = verdicts.iter().filter(|v| v.holds).count();
    let rows: String = verdicts.iter().map(claim_row).collect();
    format!(
        r##"<section id="claims"><h2>6. The talk's claims, checked</h2>
<p>{hold} of {total} hold at these parameters. Each claim is a number from the metrics
(computed on a {grid} grid; the losses away from the horizon leave out the light within
β = {guard} rad of it) held against a limit or against another fix's number.{renderer}</p>
<table>
<colgroup><col class="mark"><col class="claim"><col></colgroup>
<thead><tr><th></th><th>Claim</th><th>The number behind it</th></tr></thead>
<tbody>
{rows}</tbody>
</table>
</section>

"##,
        total = verdicts.len(),
        grid = c.h.grid,
        guard = c.h.guard,
        renderer = match c.h.params.renderer {
            Renderer::Paper => String::new(),
            r => format!(
                " Under {}, a technique it does not ship is checked with the paper's formula at \
                 the paper's α and δ.",
                r.name()
            ),
        },
    )
}

/// 7: the difference map, where one was made.
fn difference(c: &Ctx<'_>, made: bool) -> String {
    let Some((a, b)) = c.h.difference_pair().filter(|_| made) else {
        return String::new();
    };
    // The talk's point, where these two show it.
    let point = if a.is(Technique::DreamWorks) && b.is(Technique::Chiang) && c.targeted() {
        " Away from the horizon the difference is what the talk's §2 says Chiang costs: light \
         dimmed where nothing needed softening."
    } else {
        ""
    };
    format!(
        "<section id=\"difference\"><h2>7. Where two fixes differ</h2>\
         <p>{a} and {b} side by side, and A − B in a diverging map: red where {a} lets more \
         light through, blue where {b} does, white where they agree.{point}</p>\
         <figure><img src=\"difference.png\" alt=\"{a}, {b} and their difference over the \
         square\"><figcaption>Made with <code>terminator-explorer figure --compare {a_id},{b_id} \
         --panel-size {n} {flags} --out difference.png</code>.</figcaption></figure>\
         </section>\n",
        n = c.h.panel_size,
        flags = escape(&c.flags),
        a = escape(&a.panel_label()),
        b = escape(&b.panel_label()),
        a_id = escape(a.id()),
        b_id = escape(b.id()),
    )
}

/// The last: where the numbers come from.
fn sources(c: &Ctx<'_>, number: usize) -> String {
    let h = c.h;
    format!(
        r##"<section id="sources"><h2>{sources_n}. Where the numbers come from</h2>
<p>Everything here was made by {software} with these parameters: <code>{flags}</code>. The
claims table is <code>terminator-explorer metrics --claims --size {grid_n} --guard {guard}
{flags}</code>; this page is <code>terminator-explorer handout --panel-size {n} --size {size} --spp {spp}
{flags} --out DIR</code>. The
talk's text is quoted under each claim; the equations are the talk's Eq. 1–3 and its listing.
The framework drawing and the cross-section are drawn by the handout itself, from the same
techniques.</p>
<p>References: Deshmukh &amp; Green 2020, “Predictable and Targeted Softening of the Shadow
Terminator”, SIGGRAPH 2020 Talks. Chiang, Li &amp; Burley 2019, “Taming the Shadow
Terminator”, SIGGRAPH 2019 Talks. Conty Estevez, Lecocq &amp; Stein 2019, “A Microfacet-Based
Shadowing Function to Solve the Bump Terminator Problem”, Ray Tracing Gems.</p>
</section>
"##,
        software = escape(&h.software),
        flags = escape(&c.flags),
        grid_n = h.grid.width,
        guard = h.guard,
        n = h.panel_size,
        size = h.scene.size,
        spp = h.scene.spp,
        sources_n = number,
    )
}

/// The whole page. `difference` says whether the difference map was made.
pub fn page(h: &Handout, verdicts: &[Verdict], difference_made: bool) -> String {
    let c = Ctx {
        h,
        flags: flags(&h.params),
        verdicts,
        panels: h.panels(),
    };
    let diff = difference(&c, difference_made);
    let number = if diff.is_empty() { 7 } else { 8 };
    [
        head(&c, !diff.is_empty()),
        FRAMEWORK.to_owned(),
        figures(&c),
        equations(&c),
        spheres(&c),
        cross_section(),
        claims(&c),
        diff,
        sources(&c, number),
        "</body>\n</html>\n".to_owned(),
    ]
    .concat()
}
