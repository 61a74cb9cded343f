//! Numbers for the talk's qualitative claims, computed on a cell-centre grid.
//!
//! With G the technique's factor, V = [cos(x + y) > 0], cells of height Δy = π/H, and
//! `mean_w[R](f)` = Σ_R cos y · f / Σ_R cos y (0 for an empty region):
//!
//! | metric | definition |
//! |---|---|
//! | `loss_away_from_horizon` | mean_w(1 − G) over x + y ≤ π/2 − β: dimming of light never near the terminator |
//! | `loss_ng_side` | mean_w(1 − G) over y ≤ 0: light between Ns and Ng |
//! | `loss_small_deviation` | mean_w(1 − G) over x ≤ 0.1 rad and x + y ≤ π/2 − β: small bumps |
//! | `band_width_deg` | median over columns of (number of cells with 0.05 < G < 0.95) · Δy, degrees |
//! | `max_slope_per_rad` | max over vertically adjacent cells of |G_j − G_{j+1}| / Δy |
//! | `energy_kept` | Σ cos y · G / Σ cos y · V |
//!
//! β is the guard band (default 0.25 rad).

use crate::field::Field;
use crate::grid::{Grid, GridSize};
use crate::params::{Params, Quantity};
use crate::technique_ref::TechniqueRef;
use crate::{Error, Point, Result};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::f32::consts::{FRAC_PI_2, PI};

/// The default guard band β, radians.
pub const DEFAULT_GUARD: f32 = 0.25;
/// The largest x of the small-deviation region, radians.
pub const SMALL_DEVIATION_X: f32 = 0.1;

/// The six metrics of one technique.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// cos y–weighted mean of 1 − G where x + y ≤ π/2 − β.
    pub loss_away_from_horizon: f32,
    /// cos y–weighted mean of 1 − G where y ≤ 0.
    pub loss_ng_side: f32,
    /// cos y–weighted mean of 1 − G where x ≤ 0.1 and x + y ≤ π/2 − β.
    pub loss_small_deviation: f32,
    /// Median over x of the width in y of 0.05 < G < 0.95, degrees.
    pub band_width_deg: f32,
    /// Largest |∂G/∂y| by finite differences, per radian.
    pub max_slope_per_rad: f32,
    /// Σ cos y · G / Σ cos y · V.
    pub energy_kept: f32,
}

/// A region of the square a metric sums over.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Region {
    /// x + y ≤ π/2 − β.
    AwayFromHorizon {
        /// β.
        guard: f32,
    },
    /// y ≤ 0.
    NgSide,
    /// x ≤ 0.1 and x + y ≤ π/2 − β.
    SmallDeviation {
        /// β.
        guard: f32,
    },
    /// Above the geometric horizon: x + y < π/2.
    Visible,
}

impl Region {
    /// Whether a point lies in the region.
    pub fn contains(&self, p: Point) -> bool {
        match *self {
            Region::AwayFromHorizon { guard } => p.x + p.y <= FRAC_PI_2 - guard,
            Region::NgSide => p.y <= 0.0,
            Region::SmallDeviation { guard } => {
                p.x <= SMALL_DEVIATION_X && p.x + p.y <= FRAC_PI_2 - guard
            }
            Region::Visible => p.is_visible(),
        }
    }

    /// The region's outline in the square, counter-clockwise, for drawing.
    pub fn polygon(&self) -> Vec<[f32; 2]> {
        let (lo, hi) = (-FRAC_PI_2, FRAC_PI_2);
        match *self {
            Region::AwayFromHorizon { guard } => {
                let top = (hi - guard).clamp(lo, hi);
                vec![[0.0, lo], [hi, lo], [hi, (top - hi).max(lo)], [0.0, top]]
            }
            Region::NgSide => vec![[0.0, lo], [hi, lo], [hi, 0.0], [0.0, 0.0]],
            Region::SmallDeviation { guard } => {
                let top = hi - guard;
                let x = SMALL_DEVIATION_X;
                vec![
                    [0.0, lo],
                    [x, lo],
                    [x, (top - x).max(lo)],
                    [0.0, top.max(lo)],
                ]
            }
            Region::Visible => vec![[0.0, lo], [hi, lo], [hi, 0.0], [0.0, hi]],
        }
    }
}

/// Names, descriptions and regions of the metrics, in table order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// See [`Metrics::loss_away_from_horizon`].
    LossAwayFromHorizon,
    /// See [`Metrics::loss_ng_side`].
    LossNgSide,
    /// See [`Metrics::loss_small_deviation`].
    LossSmallDeviation,
    /// See [`Metrics::band_width_deg`].
    BandWidthDeg,
    /// See [`Metrics::max_slope_per_rad`].
    MaxSlopePerRad,
    /// See [`Metrics::energy_kept`].
    EnergyKept,
}

impl Metric {
    /// Every metric, in table order.
    pub const ALL: [Metric; 6] = [
        Metric::LossAwayFromHorizon,
        Metric::LossNgSide,
        Metric::LossSmallDeviation,
        Metric::BandWidthDeg,
        Metric::MaxSlopePerRad,
        Metric::EnergyKept,
    ];

    /// The key used in JSON and table headers.
    pub fn name(self) -> &'static str {
        match self {
            Metric::LossAwayFromHorizon => "loss_away_from_horizon",
            Metric::LossNgSide => "loss_ng_side",
            Metric::LossSmallDeviation => "loss_small_deviation",
            Metric::BandWidthDeg => "band_width_deg",
            Metric::MaxSlopePerRad => "max_slope_per_rad",
            Metric::EnergyKept => "energy_kept",
        }
    }

    /// Its column heading for a person, in words with its unit, on two lines: the losses are
    /// means of 1 − G (0 to 1), the band in degrees, the slope per radian, the light kept a
    /// multiple of harsh's (the key [`Metric::name`] is for files and code).
    pub fn heading(self) -> &'static str {
        match self {
            Metric::LossAwayFromHorizon => "mean 1 − G away\nfrom the horizon",
            Metric::LossNgSide => "mean 1 − G, ωi\non Ng's side",
            Metric::LossSmallDeviation => "mean 1 − G\non small bumps",
            Metric::BandWidthDeg => "band width\n(°)",
            Metric::MaxSlopePerRad => "steepest edge\n(per radian)",
            Metric::EnergyKept => "light kept\n(× harsh's)",
        }
    }

    /// What it measures, in words and formula.
    pub fn description(self) -> &'static str {
        match self {
            Metric::LossAwayFromHorizon => {
                "How much light that was never near the terminator is dimmed: the cos y-weighted mean of 1 − G over x + y ≤ π/2 − β."
            }
            Metric::LossNgSide => {
                "Dimming with the light between Ns and Ng: the cos y-weighted mean of 1 − G over y ≤ 0."
            }
            Metric::LossSmallDeviation => {
                "Dimming of small bumps: the cos y-weighted mean of 1 − G over x ≤ 0.1 rad and x + y ≤ π/2 − β."
            }
            Metric::BandWidthDeg => {
                "How wide the softening is: the median over x of the width in y where 0.05 < G < 0.95, in degrees."
            }
            Metric::MaxSlopePerRad => {
                "How hard the edge is: the largest |∂G/∂y| between neighbouring cells, per radian."
            }
            Metric::EnergyKept => {
                "Light kept relative to the harsh cut: Σ cos y · G / Σ cos y · V."
            }
        }
    }

    /// The region it sums over, if it has one.
    pub fn region(self, guard: f32) -> Option<Region> {
        match self {
            Metric::LossAwayFromHorizon => Some(Region::AwayFromHorizon { guard }),
            Metric::LossNgSide => Some(Region::NgSide),
            Metric::LossSmallDeviation => Some(Region::SmallDeviation { guard }),
            Metric::EnergyKept => Some(Region::Visible),
            Metric::BandWidthDeg | Metric::MaxSlopePerRad => None,
        }
    }

    /// The metric's value in a set.
    pub fn of(self, m: &Metrics) -> f32 {
        match self {
            Metric::LossAwayFromHorizon => m.loss_away_from_horizon,
            Metric::LossNgSide => m.loss_ng_side,
            Metric::LossSmallDeviation => m.loss_small_deviation,
            Metric::BandWidthDeg => m.band_width_deg,
            Metric::MaxSlopePerRad => m.max_slope_per_rad,
            Metric::EnergyKept => m.energy_kept,
        }
    }
}

/// Checks a guard band: finite, 0 ≤ β < π/2.
pub fn validate_guard(guard: f32) -> Result<()> {
    if guard.is_finite() && (0.0..FRAC_PI_2).contains(&guard) {
        Ok(())
    } else {
        Err(Error::OutOfRange {
            name: "guard",
            value: guard.to_string(),
            allowed: "a finite angle from 0 to below π/2 radians",
        })
    }
}

/// The metrics of a technique on an N×N grid with guard band β.
pub fn compute(
    technique: impl Into<TechniqueRef>,
    params: &Params,
    size: GridSize,
    guard: f32,
) -> Metrics {
    let grid = Field::new(technique, *params, Quantity::G).evaluate(size);
    from_grid(&grid, guard)
}

/// The metrics of a grid of G values.
///
/// One pass over the rows, in parallel: every region is a run of columns from x = 0 in each
/// row (its bounds grow with x), found by a binary search over the columns' x with the
/// region's own test, so a row's sums are prefix sums of G; band cells are counted per column
/// and slopes taken against the row above, row-major throughout.
pub fn from_grid(grid: &Grid, guard: f32) -> Metrics {
    let size = grid.size;
    let w = size.width as usize;
    let dy = PI / size.height as f32;
    let xs: Vec<f32> = (0..size.width).map(|i| size.x(i)).collect();
    let acc = grid
        .values
        .par_chunks(w)
        .enumerate()
        .fold(
            || Sums::new(w),
            |mut acc, (j, row)| {
                let above = j.checked_sub(1).map(|k| &grid.values[k * w..(k + 1) * w]);
                acc.add_row(row, above, &xs, size.y(j as u32), guard, dy);
                acc
            },
        )
        .reduce(|| Sums::new(w), Sums::merge);
    let mean = |(num, den): (f64, f64)| if den > 0.0 { (num / den) as f32 } else { 0.0 };
    let mut widths: Vec<f32> = acc
        .band
        .iter()
        .map(|&n| n as f32 * dy.to_degrees())
        .collect();
    widths.sort_by(f32::total_cmp);
    let median = match widths.len() {
        0 => 0.0,
        n if n % 2 == 1 => widths[n / 2],
        n => 0.5 * (widths[n / 2 - 1] + widths[n / 2]),
    };
    Metrics {
        loss_away_from_horizon: mean(acc.loss[0]),
        loss_ng_side: mean(acc.loss[1]),
        loss_small_deviation: mean(acc.loss[2]),
        band_width_deg: median,
        max_slope_per_rad: acc.slope,
        energy_kept: if acc.visible > 0.0 {
            (acc.kept / acc.visible) as f32
        } else {
            0.0
        },
    }
}

/// The running sums of [`from_grid`]: per region Σ cos y · (1 − G) and Σ cos y, Σ cos y · G,
/// Σ cos y · V, band cells per column, and the steepest step.
struct Sums {
    loss: [(f64, f64); 3],
    kept: f64,
    visible: f64,
    band: Vec<u32>,
    slope: f32,
}

impl Sums {
    fn new(width: usize) -> Self {
        Self {
            loss: [(0.0, 0.0); 3],
            kept: 0.0,
            visible: 0.0,
            band: vec![0; width],
            slope: 0.0,
        }
    }

    /// Adds one row of G at height `y`, `above` the row before it.
    fn add_row(
        &mut self,
        row: &[f32],
        above: Option<&[f32]>,
        xs: &[f32],
        y: f32,
        guard: f32,
        dy: f32,
    ) {
        let weight = f64::from(y.cos().max(0.0));
        // The regions' tests, as `Region::contains` and `Point::is_visible` write them; each
        // holds for a run of columns from x = 0.
        let away = Region::AwayFromHorizon { guard };
        let small = Region::SmallDeviation { guard };
        let run = |r: Region| xs.partition_point(|&x| r.contains(Point::new(x, y)));
        let (k_away, k_small) = (run(away), run(small));
        let k_visible = xs.partition_point(|&x| Point::new(x, y).is_visible());
        let ng_side = Region::NgSide.contains(Point::new(0.0, y));
        let (mut sum, mut sum_away, mut sum_small) = (0.0f64, 0.0f64, 0.0f64);
        for (i, (&g, band)) in row.iter().zip(self.band.iter_mut()).enumerate() {
            if i == k_away {
                sum_away = sum;
            }
            if i == k_small {
                sum_small = sum;
            }
            sum += f64::from(g);
            *band += u32::from(g > 0.05 && g < 0.95);
        }
        if k_away == row.len() {
            sum_away = sum;
        }
        if k_small == row.len() {
            sum_small = sum;
        }
        let cells = |k: usize| k as f64;
        let mut add = |r: usize, k: usize, s: f64| {
            self.loss[r].0 += weight * (cells(k) - s);
            self.loss[r].1 += weight * cells(k);
        };
        add(0, k_away, sum_away);
        if ng_side {
            add(1, row.len(), sum);
        }
        add(2, k_small, sum_small);
        self.kept += weight * sum;
        self.visible += weight * cells(k_visible);
        if let Some(above) = above {
            let step = above
                .iter()
                .zip(row)
                .fold(0.0f32, |m, (a, b)| m.max((a - b).abs()));
            self.slope = self.slope.max(step / dy);
        }
    }

    fn merge(mut self, other: Self) -> Self {
        for (a, b) in self.loss.iter_mut().zip(other.loss) {
            a.0 += b.0;
            a.1 += b.1;
        }
        self.kept += other.kept;
        self.visible += other.visible;
        for (a, b) in self.band.iter_mut().zip(&other.band) {
            *a += b;
        }
        self.slope = self.slope.max(other.slope);
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::technique::Technique;

    /// Headings are words on two lines, one per metric; each unit the key names is in its
    /// heading.
    #[test]
    fn headings_say_each_metric_in_words_with_its_unit() {
        let mut seen = std::collections::HashSet::new();
        for m in Metric::ALL {
            let h = m.heading();
            assert_eq!(h.lines().count(), 2, "{h:?}");
            assert!(!h.contains('_'), "{h:?} is a key, not words");
            assert!(seen.insert(h), "{h:?} twice");
            if m.name().ends_with("_deg") {
                assert!(h.contains('°'), "{h:?}");
            }
            if m.name().ends_with("_per_rad") {
                assert!(h.contains("per radian"), "{h:?}");
            }
            if m.name().starts_with("loss_") {
                assert!(h.contains("1 − G"), "{h:?}");
            }
        }
    }

    fn m(t: Technique) -> Metrics {
        compute(
            t,
            &Params::default(),
            GridSize::square(256).unwrap(),
            DEFAULT_GUARD,
        )
    }

    #[test]
    fn none_and_harsh_lose_nothing_away_from_the_horizon() {
        for t in [Technique::None, Technique::Harsh] {
            let v = m(t);
            assert_eq!(v.loss_away_from_horizon, 0.0, "{t}");
            assert_eq!(v.loss_ng_side, 0.0, "{t}");
            assert_eq!(v.loss_small_deviation, 0.0, "{t}");
            assert_eq!(v.band_width_deg, 0.0, "{t}");
        }
        // The harsh cut keeps exactly the visible light; none keeps more (the leak).
        assert!((m(Technique::Harsh).energy_kept - 1.0).abs() < 1e-6);
        assert!(m(Technique::None).energy_kept > 1.0);
        // A unit step across one cell: slope = 1 / Δy = 256 / π.
        assert!((m(Technique::Harsh).max_slope_per_rad - 256.0 / PI).abs() < 1e-3);
        assert_eq!(m(Technique::None).max_slope_per_rad, 0.0);
    }

    #[test]
    fn the_talks_claims_hold() {
        let (est, chi, dw) = (
            m(Technique::Estevez),
            m(Technique::Chiang),
            m(Technique::DreamWorks),
        );
        // Estevez and Chiang dampen light far from the terminator; DreamWorks does not.
        assert!(est.loss_away_from_horizon > 0.01 && chi.loss_away_from_horizon > 0.01);
        // (Its only loss there is the far corner x + y → −π/2, where ωi nears the horizon on the
        // other side of Ng and cos y → 0 weighs it away.)
        assert!(
            dw.loss_away_from_horizon < 1e-5,
            "{}",
            dw.loss_away_from_horizon
        );
        // Chiang does not dampen on the Ng side.
        assert!(chi.loss_ng_side < 1e-6);
        // Chiang penalises small deviations more than DreamWorks.
        assert!(chi.loss_small_deviation > dw.loss_small_deviation);
        // All three soften the edge somewhere. Only DreamWorks softens it everywhere: Estevez
        // is the harsh cut at x → 0 (α² → 0) and Chiang's band closes at x → π/2, so their
        // steepest step is as steep as the harsh cut's.
        let harsh = m(Technique::Harsh);
        for v in [est, chi, dw] {
            assert!(v.band_width_deg > 0.0);
        }
        assert!(dw.max_slope_per_rad < harsh.max_slope_per_rad / 2.0);
        assert!(est.max_slope_per_rad > harsh.max_slope_per_rad / 2.0);
    }

    #[test]
    fn analytic_values_on_a_coarse_grid() {
        // 2×2 grid: x ∈ {π/8, 3π/8}, y ∈ {π/4, −π/4}, cos y = √2/2 for every cell.
        // harsh: cells (x, y) = (π/8, π/4): x + y = 3π/8 visible; (3π/8, π/4): π/2 + π/8 hidden;
        // bottom row visible. With β = 0.25 the region x + y ≤ π/2 − 0.25 = 1.32 holds
        // (π/8, π/4) (1.178), (π/8, −π/4) and (3π/8, −π/4) (0.393): all have G = 1 → loss 0.
        let size = GridSize::square(2).unwrap();
        let grid = Field::new(Technique::Harsh, Params::default(), Quantity::G).evaluate(size);
        assert_eq!(grid.values, vec![1.0, 0.0, 1.0, 1.0]);
        let v = from_grid(&grid, 0.25);
        assert_eq!(v.loss_away_from_horizon, 0.0);
        // energy: Σ w G / Σ w V = 3w / 3w.
        assert_eq!(v.energy_kept, 1.0);
        // Column 1 steps 0 → 1 over Δy = π/2: slope 2/π.
        assert!((v.max_slope_per_rad - 2.0 / PI).abs() < 1e-6);
        // A made-up grid: G = 0.5 everywhere. Loss anywhere = 0.5, band width = 2 cells · 90°
        // in each column = 180°, energy = Σ 0.5 w / Σ w V = 4 · 0.5 / 3.
        let half = Grid {
            size,
            values: vec![0.5; 4],
        };
        let v = from_grid(&half, 0.25);
        assert!((v.loss_away_from_horizon - 0.5).abs() < 1e-6);
        assert!((v.loss_ng_side - 0.5).abs() < 1e-6);
        assert!((v.band_width_deg - 180.0).abs() < 1e-3);
        assert!((v.energy_kept - 2.0 / 3.0).abs() < 1e-6);
        assert_eq!(v.max_slope_per_rad, 0.0);
    }

    #[test]
    fn dreamworks_band_matches_its_analytic_width() {
        // Between G = 0.05 and G = 0.95 the smoothstep's t runs from t₁ to t₂ (t²(3 − 2t) = 0.05,
        // 0.95: t₁ = 0.13535, t₂ = 0.86465), i.e. cos(x + y) from d t₁ to d t₂, a width in y of
        // acos(d t₁) − acos(d t₂). Its median over x, at a fine grid, is that at the median x.
        let p = Params::default();
        let size = GridSize::new(64, 4096).unwrap();
        let v = compute(Technique::DreamWorks, &p, size, DEFAULT_GUARD);
        let x = size.x(32);
        let d = crate::techniques::dreamworks::threshold(x.cos(), &p);
        let (t1, t2) = (0.135_35f32, 0.864_65f32);
        let want = ((d * t1).acos() - (d * t2).acos()).to_degrees();
        let cell = (PI / 4096.0).to_degrees();
        assert!(
            (v.band_width_deg - want).abs() < 2.0 * cell,
            "{} vs {want}",
            v.band_width_deg
        );
    }

    /// The metrics cell by cell, straight from their definitions (the module's table).
    fn by_definition(grid: &Grid, guard: f32) -> Metrics {
        let size = grid.size;
        let dy = PI / size.height as f32;
        let regions = [
            Region::AwayFromHorizon { guard },
            Region::NgSide,
            Region::SmallDeviation { guard },
        ];
        let mut loss = [(0.0f64, 0.0f64); 3];
        let (mut kept, mut visible) = (0.0f64, 0.0f64);
        for j in 0..size.height {
            let y = size.y(j);
            let w = y.cos().max(0.0) as f64;
            for i in 0..size.width {
                let p = Point::new(size.x(i), y);
                let g = grid.at(i, j) as f64;
                for (r, acc) in regions.iter().zip(loss.iter_mut()) {
                    if r.contains(p) {
                        acc.0 += w * (1.0 - g);
                        acc.1 += w;
                    }
                }
                kept += w * g;
                if p.is_visible() {
                    visible += w;
                }
            }
        }
        let mean = |(n, d): (f64, f64)| if d > 0.0 { (n / d) as f32 } else { 0.0 };
        let mut widths: Vec<f32> = (0..size.width)
            .map(|i| {
                let n = (0..size.height)
                    .filter(|&j| grid.at(i, j) > 0.05 && grid.at(i, j) < 0.95)
                    .count();
                n as f32 * dy.to_degrees()
            })
            .collect();
        widths.sort_by(f32::total_cmp);
        let n = widths.len();
        let median = if n % 2 == 1 {
            widths[n / 2]
        } else {
            0.5 * (widths[n / 2 - 1] + widths[n / 2])
        };
        let mut slope = 0.0f32;
        for i in 0..size.width {
            for j in 1..size.height {
                slope = slope.max((grid.at(i, j - 1) - grid.at(i, j)).abs() / dy);
            }
        }
        Metrics {
            loss_away_from_horizon: mean(loss[0]),
            loss_ng_side: mean(loss[1]),
            loss_small_deviation: mean(loss[2]),
            band_width_deg: median,
            max_slope_per_rad: slope,
            energy_kept: (kept / visible) as f32,
        }
    }

    /// The one-pass, row-parallel metrics are the definitions', technique by technique, on
    /// square and oblong grids, for guards from 0 to 0.5.
    #[test]
    fn the_fast_pass_is_the_definition() {
        for size in [
            GridSize::square(96).unwrap(),
            GridSize::new(37, 211).unwrap(),
        ] {
            for p in Params::spread() {
                for t in Technique::ALL {
                    let grid = Field::new(t, p, Quantity::G).evaluate(size);
                    for guard in [0.0, 0.25, 0.5] {
                        let (a, b) = (from_grid(&grid, guard), by_definition(&grid, guard));
                        for m in Metric::ALL {
                            let (x, y) = (m.of(&a), m.of(&b));
                            assert!(
                                (x - y).abs() <= 1e-6 * y.abs().max(1.0),
                                "{t} {m:?} {size} guard {guard}: {x} vs {y}"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn regions_and_guard() {
        let r = Region::AwayFromHorizon { guard: 0.25 };
        assert!(r.contains(Point::new(0.5, 0.8)));
        assert!(!r.contains(Point::new(0.5, 0.9)));
        assert!(Region::SmallDeviation { guard: 0.25 }.contains(Point::new(0.05, 1.0)));
        assert!(!Region::SmallDeviation { guard: 0.25 }.contains(Point::new(0.2, 0.0)));
        assert_eq!(Region::NgSide.polygon().len(), 4);
        assert!(validate_guard(0.25).is_ok());
        for bad in [-0.1, 1.6, f32::NAN] {
            assert!(
                validate_guard(bad)
                    .unwrap_err()
                    .to_string()
                    .contains("guard")
            );
        }
    }
}
