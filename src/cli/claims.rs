//! `metrics --claims`: the talk's claims checked at the given parameters, as a table of
//! ✓ and ✗ with the number behind each, or as JSON (see [`terminator_core::claims`]).

use terminator_core::claims::{self, Verdict};
use terminator_core::renderer::Renderer;
use terminator_core::{GridSize, Params};

/// The claims report: a table, or a JSON object with the parameters and the verdicts.
pub fn claims_report(params: &Params, size: GridSize, guard: f32, json: bool) -> String {
    let verdicts = claims::judge_all(params, size, guard);
    if json {
        let report = Report {
            renderer: (params.renderer != Renderer::Paper).then(|| params.renderer.id()),
            alpha: params.alpha,
            delta: params.delta,
            guard,
            size: size.width,
            hold: verdicts.iter().filter(|v| v.holds).count(),
            claims: verdicts,
        };
        return serde_json::to_string_pretty(&report).unwrap_or_default() + "\n";
    }
    let at = if params.renderer == Renderer::Paper {
        format!("alpha = {} rad, delta = {} rad", params.alpha, params.delta)
    } else {
        // A technique the renderer does not ship is judged by the paper's formula, which
        // reads α and δ: then they are stated too.
        let angles = claims::TECHNIQUES.iter().any(|&t| {
            terminator_core::TechniqueRef::from(t)
                .uses_under(params.renderer)
                .alpha_delta
        });
        let with = if angles {
            format!(
                " (alpha = {} rad, delta = {} rad where the paper's formula stands in)",
                params.alpha, params.delta
            )
        } else {
            String::new()
        };
        format!(
            "the techniques as {} ships them{with}",
            params.renderer.name()
        )
    };
    let mut out = format!("The talk's claims at {at}, guard = {guard} rad, grid {size}\n\n");
    for v in &verdicts {
        let mark = if v.holds { "✓" } else { "✗" };
        out += &format!("{mark} {}\n    {}\n", v.statement, v.check());
    }
    let hold = verdicts.iter().filter(|v| v.holds).count();
    out += &format!("\n{hold} of {} hold.\n", verdicts.len());
    out
}

/// `metrics --claims --json`.
#[derive(serde::Serialize)]
struct Report {
    /// The renderer profile, when not the paper's.
    #[serde(skip_serializing_if = "Option::is_none")]
    renderer: Option<&'static str>,
    alpha: f32,
    delta: f32,
    guard: f32,
    /// Grid cells per side.
    size: u32,
    /// How many claims hold.
    hold: usize,
    claims: Vec<Verdict>,
}
