//! The metrics table: the six analysis metrics for every technique at the current parameters,
//! updated live and sortable; hovering a metric's header shades the region it sums over on the
//! heatmaps.

use super::palette::technique_color;
use super::state::Settings;
use super::user::TechniqueId;
use egui::{Grid, RichText, Slider, Ui};
use std::collections::HashMap;
use terminator_core::metrics::{self, Metric, Metrics, Region};
use terminator_core::{GridSize, Params, TechniqueRef};

/// Cells per side of the grid the metrics are computed on.
pub const METRICS_SIZE: u32 = 512;

/// Metrics per technique, cached behind the parameters each technique reads and the guard.
#[derive(Default)]
pub struct MetricsCache {
    entries: HashMap<TechniqueId, (super::textures::Key, u32, Metrics)>,
    /// How many times a technique's metrics were computed (for tests).
    pub computations: u64,
}

impl MetricsCache {
    /// The metrics of each technique, recomputing only what changed.
    pub fn get(
        &mut self,
        techniques: &[(TechniqueId, TechniqueRef)],
        params: &Params,
        guard: f32,
    ) -> Vec<(TechniqueId, Metrics)> {
        techniques
            .iter()
            .map(|(t, technique)| {
                let t = *t;
                let key = super::textures::Key::new(
                    technique.clone(),
                    *params,
                    terminator_core::Quantity::G,
                    terminator_core::Colormap::Viridis,
                    METRICS_SIZE,
                );
                let guard_bits = guard.to_bits();
                if let Some((k, g, m)) = self.entries.get(&t)
                    && *k == key
                    && *g == guard_bits
                {
                    return (t, *m);
                }
                let size = GridSize::square(METRICS_SIZE).expect("in range");
                let m = metrics::compute(&key.technique, &key.params, size, guard);
                self.computations += 1;
                self.entries.insert(t, (key, guard_bits, m));
                (t, m)
            })
            .collect()
    }
}

/// The rows in display order: sorted by `sort` (descending unless `ascending`), else as listed.
pub fn sorted(
    mut rows: Vec<(TechniqueId, Metrics)>,
    sort: Option<Metric>,
    ascending: bool,
) -> Vec<(TechniqueId, Metrics)> {
    if let Some(m) = sort {
        rows.sort_by(|a, b| {
            let o = m.of(&a.1).total_cmp(&m.of(&b.1));
            if ascending { o } else { o.reverse() }
        });
    }
    rows
}

/// Draws the table; returns the region of the metric header under the pointer.
pub fn metrics_ui(
    ui: &mut Ui,
    settings: &mut Settings,
    cache: &mut MetricsCache,
) -> Option<Region> {
    ui.horizontal(|ui| {
        ui.add(
            Slider::new(&mut settings.metrics.guard, 0.0..=1.2)
                .text("guard band β")
                .suffix(" rad"),
        )
        .on_hover_text("The loss metrics skip the band x + y > π/2 − β next to the horizon.");
        ui.label(
            RichText::new(format!(
                "on a {METRICS_SIZE}² grid; click a header to sort, hover it to see its region"
            ))
            .weak(),
        );
    });
    let guard = settings.metrics.guard;
    let techniques = settings.resolved(settings.listed_techniques());
    let rows = sorted(
        cache.get(&techniques, &settings.params, guard),
        settings.metrics.sort,
        settings.metrics.ascending,
    );
    let mut hovered = None;
    egui::ScrollArea::horizontal().show(ui, |ui| {
        Grid::new("metrics")
            .striped(true)
            .num_columns(7)
            .show(ui, |ui| {
                ui.label(RichText::new("technique").strong());
                for m in Metric::ALL {
                    let active = settings.metrics.sort == Some(m);
                    let arrow = match (active, settings.metrics.ascending) {
                        (true, true) => " ⏶",
                        (true, false) => " ⏷",
                        _ => "",
                    };
                    let r = ui
                        .selectable_label(active, format!("{}{arrow}", m.heading()))
                        .on_hover_text(format!(
                            "{}\n(its key in files and code: {})",
                            m.description(),
                            m.name()
                        ));
                    if r.hovered() {
                        hovered = m.region(guard);
                    }
                    if r.clicked() {
                        if active {
                            settings.metrics.ascending = !settings.metrics.ascending;
                        } else {
                            settings.metrics.sort = Some(m);
                            settings.metrics.ascending = false;
                        }
                    }
                }
                ui.end_row();
                for (t, m) in &rows {
                    let name = RichText::new(settings.resolve(*t).panel_label())
                        .color(technique_color(*t));
                    ui.label(if *t == settings.technique {
                        name.strong()
                    } else {
                        name
                    });
                    for metric in Metric::ALL {
                        let v = metric.of(m);
                        ui.label(match metric {
                            Metric::BandWidthDeg => format!("{v:.2}°"),
                            Metric::MaxSlopePerRad => format!("{v:.1}"),
                            _ => format!("{v:.4}"),
                        });
                    }
                    ui.end_row();
                }
            });
    });
    hovered
}

#[cfg(test)]
mod tests {
    use super::*;
    use terminator_core::Technique;

    fn builtins() -> Vec<(TechniqueId, TechniqueRef)> {
        Technique::ALL.map(|t| (t.into(), t.into())).to_vec()
    }

    #[test]
    fn only_changed_techniques_are_recomputed() {
        let mut cache = MetricsCache::default();
        let p = Params::default();
        let n = Technique::ALL.len() as u64;
        cache.get(&builtins(), &p, 0.25);
        assert_eq!(cache.computations, n);
        cache.get(&builtins(), &p, 0.25);
        assert_eq!(cache.computations, n);
        cache.get(&builtins(), &Params { alpha: 0.2, ..p }, 0.25);
        assert_eq!(cache.computations, n + 1, "only dreamworks reads α");
        cache.get(
            &builtins(),
            &Params {
                alpha: 0.2,
                offset: 0.9,
                ..p
            },
            0.25,
        );
        assert_eq!(cache.computations, n + 2, "only shading-offset reads s");
        cache.get(
            &builtins(),
            &Params {
                alpha: 0.2,
                offset: 0.9,
                ..p
            },
            0.3,
        );
        assert_eq!(cache.computations, 2 * n + 2);
    }

    #[test]
    fn sorting_orders_rows() {
        let mut cache = MetricsCache::default();
        let rows = cache.get(&builtins(), &Params::default(), 0.25);
        let by = sorted(rows.clone(), Some(Metric::EnergyKept), false);
        assert_eq!(by[0].0, Technique::None.into());
        let up = sorted(rows.clone(), Some(Metric::EnergyKept), true);
        assert_eq!(up.last().unwrap().0, Technique::None.into());
        assert_eq!(sorted(rows.clone(), None, false), rows);
    }
}
