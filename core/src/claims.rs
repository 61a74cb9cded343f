//! The talk's claims about the techniques, as checks at given parameters.
//!
//! Deshmukh & Green 2020 (§2 and §3) make qualitative claims about Figure 1: the two earlier
//! fixes dim light away from the terminator, Chiang spares the Ng side where Conty Estevez
//! does not, Chiang penalises small deviations from Ng, and the targeted smoothstep touches
//! only the harsh edge. Each claim here is one of the [`crate::metrics`] of one
//! technique held against a fixed limit or against another technique's value, so that a
//! student who drags α far enough sees a claim fail, with the number behind it.

use crate::grid::GridSize;
use crate::metrics::{self, Metric, Metrics};
use crate::params::Params;
use crate::technique::Technique;
use rayon::prelude::*;
use serde::Serialize;

/// What a claim holds its number against.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Test {
    /// The value is below this limit.
    Below(f32),
    /// The value is above this limit.
    Above(f32),
    /// The value is above the same metric of another technique.
    AboveOf(Technique),
}

/// One of the talk's claims: `metric` of `technique`, under `test`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Claim {
    /// A short stable name, for JSON and tests.
    pub id: &'static str,
    /// The claim, in a sentence a student can read off the heatmaps.
    pub statement: &'static str,
    /// The talk's own words it rests on, with the section.
    pub source: &'static str,
    /// The technique it is about.
    pub technique: Technique,
    /// The number that bears it out.
    pub metric: Metric,
    /// What that number is held against.
    pub test: Test,
}

/// The light dimmed, on the cos y-weighted mean of 1 − G, that counts as leaving a region
/// alone: a thousandth.
pub const ALONE: f32 = 1e-3;
/// The light dimmed that counts as dimming a region: a hundredth.
pub const DIMS: f32 = 1e-2;

/// The steepest slope of G that counts as a soft edge, per radian: from 0 to 1 in a degree.
/// (The harsh cut's measured slope is one cell's step, 1/Δy: 163 per radian at 512 cells.)
pub const SOFT: f32 = 180.0 / std::f32::consts::PI;

/// The claims, in the order the talk makes them.
pub const CLAIMS: [Claim; 7] = [
    Claim {
        id: "estevez-dims-away-from-the-terminator",
        statement: "Conty Estevez dims light away from the terminator",
        source: "§2: both factors \"have an influence away from the shadow terminator, dampening highlights from the BRDF\"",
        technique: Technique::Estevez,
        metric: Metric::LossAwayFromHorizon,
        test: Test::Above(DIMS),
    },
    Claim {
        id: "chiang-dims-away-from-the-terminator",
        statement: "Chiang dims light away from the terminator, in the lit shading hemisphere (y > 0)",
        source: "§2: Chiang \"excessively dampens highlights in the visible shading hemisphere when y > 0 and (x + y) ≤ π/2\"",
        technique: Technique::Chiang,
        metric: Metric::LossAwayFromHorizon,
        test: Test::Above(DIMS),
    },
    Claim {
        id: "chiang-leaves-the-ng-side-alone",
        statement: "Chiang leaves the Ng side (y ≤ 0) alone",
        source: "§2: Chiang performs better \"in the valid geometric hemisphere when y ≤ 0, by not dampening the highlights at all\"",
        technique: Technique::Chiang,
        metric: Metric::LossNgSide,
        test: Test::Below(ALONE),
    },
    Claim {
        id: "estevez-dims-the-ng-side",
        statement: "Conty Estevez dims the Ng side (y ≤ 0), where Chiang does not",
        source: "§2: \"the technique in [Chiang et al. 2019] performs better than the one in [Estevez et al. 2019] … when y ≤ 0\"",
        technique: Technique::Estevez,
        metric: Metric::LossNgSide,
        test: Test::Above(DIMS),
    },
    Claim {
        id: "chiang-penalises-small-deviations",
        statement: "Chiang dims small bumps (x ≤ 0.1 rad) more than DreamWorks does",
        source: "§2: \"small deviations from Ng are penalized heavily in [Chiang et al. 2019]\" (the Figure 3 loss of detail)",
        technique: Technique::Chiang,
        metric: Metric::LossSmallDeviation,
        test: Test::AboveOf(Technique::DreamWorks),
    },
    Claim {
        id: "dreamworks-leaves-light-away-from-the-horizon-alone",
        statement: "DreamWorks leaves light away from the horizon alone",
        source: "§3: \"our soft shadow terminator only affects the harsh-shadow edge and preserves desired highlights\"",
        technique: Technique::DreamWorks,
        metric: Metric::LossAwayFromHorizon,
        test: Test::Below(ALONE),
    },
    Claim {
        id: "dreamworks-softens-the-edge",
        statement: "DreamWorks softens the edge: G never climbs faster than from 0 to 1 in a degree",
        source: "§3: \"a cubic Hermite interpolator to avoid any sharp discontinuities\"",
        technique: Technique::DreamWorks,
        metric: Metric::MaxSlopePerRad,
        test: Test::Below(SOFT),
    },
];

/// The techniques the claims read, each once.
pub const TECHNIQUES: [Technique; 4] = [
    Technique::Harsh,
    Technique::Estevez,
    Technique::Chiang,
    Technique::DreamWorks,
];

/// A claim checked: the number, what it was held against, and whether it holds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Verdict {
    /// The claim's id.
    pub id: &'static str,
    /// The claim.
    pub statement: &'static str,
    /// The technique's id.
    pub technique: &'static str,
    /// The metric's name.
    pub metric: &'static str,
    /// The metric's value.
    pub value: f32,
    /// `<` or `>`.
    pub relation: &'static str,
    /// What the value is held against: the limit, or the other technique's value scaled.
    pub threshold: f32,
    /// The other technique the threshold comes from, if any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub against: Option<&'static str>,
    /// Whether the claim holds.
    pub holds: bool,
    /// The talk's words.
    pub source: &'static str,
}

impl Verdict {
    /// The check as one line of text: "loss_ng_side(chiang) = 0.000000 < 0.001", or where it
    /// fails, "loss_away_from_horizon(dreamworks) = 0.024231, not < 0.001" (never a false
    /// inequality).
    pub fn check(&self) -> String {
        let against = match self.against {
            Some(t) => format!(" (that of {t})"),
            None => String::new(),
        };
        let relation = if self.holds {
            format!(" {}", self.relation)
        } else {
            format!(", not {}", self.relation)
        };
        format!(
            "{}({}) = {:.6}{relation} {}{against}",
            self.metric,
            self.technique,
            self.value,
            trim(self.threshold)
        )
    }
}

/// A threshold with the digits it needs and no trailing zeros: 0.001, 40.74, 0.000022.
pub fn trim(v: f32) -> String {
    let s = if v != 0.0 && v.abs() < 0.01 {
        format!("{v:.6}")
    } else {
        format!("{v:.4}")
    };
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s.is_empty() || s == "-" {
        "0".to_owned()
    } else {
        s.to_owned()
    }
}

impl Claim {
    /// The claim checked against the metrics `of` each technique.
    pub fn judge(&self, of: impl Fn(Technique) -> Metrics) -> Verdict {
        let value = self.metric.of(&of(self.technique));
        let (below, threshold, against) = match self.test {
            Test::Below(limit) => (true, limit, None),
            Test::Above(limit) => (false, limit, None),
            Test::AboveOf(t) => (false, self.metric.of(&of(t)), Some(t)),
        };
        let (relation, holds) = if below {
            ("<", value < threshold)
        } else {
            (">", value > threshold)
        };
        Verdict {
            id: self.id,
            statement: self.statement,
            technique: self.technique.id(),
            metric: self.metric.name(),
            value,
            relation,
            threshold,
            against: against.map(Technique::id),
            holds,
            source: self.source,
        }
    }
}

/// Every claim checked at `params` on an N×N grid with guard band β (the metrics' grid and
/// band), the techniques' metrics computed once each, in parallel.
pub fn judge_all(params: &Params, size: GridSize, guard: f32) -> Vec<Verdict> {
    let computed: Vec<(Technique, Metrics)> = TECHNIQUES
        .par_iter()
        .map(|&t| (t, metrics::compute(t, params, size, guard)))
        .collect();
    judge_with(|t| {
        computed
            .iter()
            .find(|(u, _)| *u == t)
            .map(|(_, m)| *m)
            .unwrap_or_default()
    })
}

/// Every claim checked against the metrics `of` each of [`TECHNIQUES`] (from a cache).
pub fn judge_with(of: impl Fn(Technique) -> Metrics) -> Vec<Verdict> {
    CLAIMS.iter().map(|c| c.judge(&of)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::metrics::DEFAULT_GUARD;

    fn at(params: Params) -> Vec<Verdict> {
        judge_all(&params, GridSize::square(256).unwrap(), DEFAULT_GUARD)
    }

    fn verdict<'a>(v: &'a [Verdict], id: &str) -> &'a Verdict {
        v.iter().find(|v| v.id == id).expect("a claim of that id")
    }

    /// At the talk's own parameters every claim holds.
    #[test]
    fn every_claim_holds_at_the_talks_parameters() {
        for v in at(Params::default()) {
            assert!(v.holds, "{}: {}", v.statement, v.check());
        }
    }

    /// Each claim reads only techniques the list computes, and the ids are distinct.
    #[test]
    fn the_claims_read_the_listed_techniques() {
        for c in CLAIMS {
            assert!(TECHNIQUES.contains(&c.technique), "{}", c.id);
            if let Test::AboveOf(t) = c.test {
                assert!(TECHNIQUES.contains(&t), "{}", c.id);
            }
            assert_eq!(CLAIMS.iter().filter(|d| d.id == c.id).count(), 1);
        }
    }

    /// A wide band (α = 0.45 rad, past the 0.25 rad guard) dims light away from the horizon:
    /// DreamWorks' claim fails, with its number above the limit; a narrow one keeps it.
    #[test]
    fn dreamworks_claim_flips_when_alpha_passes_the_guard() {
        let id = "dreamworks-leaves-light-away-from-the-horizon-alone";
        let wide = at(Params {
            alpha: 0.45,
            ..Params::default()
        });
        let v = verdict(&wide, id);
        assert!(!v.holds && v.value > ALONE, "{}", v.check());
        let narrow = at(Params {
            alpha: 0.15,
            ..Params::default()
        });
        assert!(
            verdict(&narrow, id).holds,
            "{}",
            verdict(&narrow, id).check()
        );
    }

    /// A claim against another technique takes that technique's number as its threshold.
    #[test]
    fn a_claim_against_another_technique_uses_its_value() {
        let of = |t: Technique| Metrics {
            loss_small_deviation: match t {
                Technique::Chiang => 0.2,
                Technique::DreamWorks => 0.3,
                _ => 0.0,
            },
            ..Metrics::default()
        };
        let v = judge_with(of);
        let small = verdict(&v, "chiang-penalises-small-deviations");
        assert_eq!(
            (small.value, small.threshold, small.holds),
            (0.2, 0.3, false)
        );
        assert_eq!(small.against, Some("dreamworks"));
        assert_eq!(
            small.check(),
            "loss_small_deviation(chiang) = 0.200000, not > 0.3 (that of dreamworks)"
        );
    }

    /// The softness claim holds at the talk's α on any grid fine enough to see its band: it
    /// reads a slope, where the harsh cut's measured slope (one cell's step) grows with the grid.
    #[test]
    fn the_softness_claim_does_not_depend_on_the_grid() {
        for n in [128, 256, 1024] {
            let v = judge_all(
                &Params::default(),
                GridSize::square(n).unwrap(),
                DEFAULT_GUARD,
            );
            let soft = verdict(&v, "dreamworks-softens-the-edge");
            assert!(soft.holds, "{n}: {}", soft.check());
        }
    }

    /// A small α makes DreamWorks' edge hard: at α = 0.01 rad (δ = 0) G climbs over about
    /// half a degree.
    #[test]
    fn a_small_alpha_hardens_dreamworks_edge() {
        let v = at(Params {
            alpha: 0.01,
            delta: 0.0,
            ..Params::default()
        });
        let soft = verdict(&v, "dreamworks-softens-the-edge");
        assert!(!soft.holds, "{}", soft.check());
    }

    #[test]
    fn thresholds_read_cleanly() {
        assert_eq!(trim(0.001), "0.001");
        assert_eq!(trim(0.01), "0.01");
        assert_eq!(trim(40.743_68), "40.7437");
        assert_eq!(trim(0.000_022), "0.000022");
        assert_eq!(trim(0.0), "0");
    }
}
