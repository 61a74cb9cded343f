//! The cross-section: the current quantity along one line of the square, every technique
//! overlaid in its own colour and line style, and beside the plot (not over the curves) a
//! legend in panel order.

use super::palette::{technique_color, technique_style};
use super::state::{Section, Settings};
use super::ticks::{pi_label, pi_marks, rad_deg};
use super::user::TechniqueId;
use egui::{
    Align2, Color32, Context, FontId, Id, Pos2, Rect, Response, ScrollArea, Sense, Shape, Stroke,
    TextStyle, Ui, Vec2, WidgetInfo, WidgetType, pos2, vec2,
};
use egui_plot::{Line, LineStyle, Plot, PlotPoints, VLine};
use std::f32::consts::FRAC_PI_2;
use terminator_core::{Point, TechniqueRef};

/// Samples per curve.
const SAMPLES: usize = 256;

/// The samples of one technique's curve through `at` along `section`: (coordinate, value).
pub fn curve(
    technique: &TechniqueRef,
    settings: &Settings,
    section: Section,
    at: Point,
) -> Vec<[f64; 2]> {
    (0..SAMPLES)
        .map(|k| {
            let u = (k as f32 + 0.5) / SAMPLES as f32;
            let (coord, point) = match section {
                Section::AlongY => {
                    let y = -FRAC_PI_2 + u * std::f32::consts::PI;
                    (y, Point::new(at.x, y))
                }
                Section::AlongX => {
                    let x = u * FRAC_PI_2;
                    (x, Point::new(x, at.y))
                }
            };
            let v = technique.value_planar(settings.quantity, point, &settings.params);
            [coord as f64, v as f64]
        })
        .collect()
}

/// Where [`cross_section_ui`] put the plot and its legend.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SectionLayout {
    /// The plot.
    pub plot: Rect,
    /// The legend beside it (the part on screen, if it scrolls).
    pub legend: Rect,
}

/// One row of the legend.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// The technique.
    pub id: TechniqueId,
    /// Its name, as the row shows it.
    pub name: String,
    /// Its line colour.
    pub color: Color32,
    /// Its line style.
    pub style: LineStyle,
}

/// The legend's rows: the listed techniques in panel order, (a)–(e), (f)–(i) with them on,
/// then the user techniques in the order they were added (see
/// [`Settings::listed_techniques`]).
pub fn legend_entries(settings: &Settings) -> Vec<Entry> {
    settings
        .listed_techniques()
        .into_iter()
        .map(|id| Entry {
            id,
            name: settings.resolve(id).panel_label(),
            color: technique_color(id),
            style: technique_style(id),
        })
        .collect()
}

/// The key of the techniques whose curves the legend hid, in the context's temporary memory.
fn hidden_key() -> Id {
    Id::new("cross-section-hidden")
}

/// The techniques whose curves are hidden (by a click on their legend row).
pub fn hidden(ctx: &Context) -> Vec<TechniqueId> {
    ctx.data(|d| d.get_temp::<Vec<TechniqueId>>(hidden_key()))
        .unwrap_or_default()
}

/// The width of a curve: the selected technique's stands out.
fn line_width(id: TechniqueId, settings: &Settings) -> f32 {
    if id == settings.technique { 3.0 } else { 1.5 }
}

/// Draws the cross-section through `at`; `source` says whether that is the hovered or the
/// pinned point or a default, for the caption. The plot fills the room left of a legend of
/// every technique, one row each in panel order, in as many columns as the height needs (and
/// the width allows; past that it scrolls). Clicking a row hides or shows its curve.
pub fn cross_section_ui(
    ui: &mut Ui,
    settings: &mut Settings,
    at: Point,
    source: super::point_source::PointSource,
) -> SectionLayout {
    ui.horizontal(|ui| {
        ui.selectable_value(&mut settings.section, Section::AlongY, "Against y");
        ui.selectable_value(&mut settings.section, Section::AlongX, "Against x");
        let what = match settings.section {
            Section::AlongY => format!("at x = {}", rad_deg(at.x)),
            Section::AlongX => format!("at y = {}", rad_deg(at.y)),
        };
        let source = source.caption(settings.section);
        ui.label(format!("{} {what} ({source})", settings.quantity.label()));
    });
    let entries = legend_entries(settings);
    let mut hidden = hidden(ui.ctx());
    let height = ui.available_height().max(MIN_PLOT_HEIGHT);
    let grid = LegendGrid::new(ui, &entries, height);
    let layout = ui
        .horizontal_top(|ui| {
            let room = ui.available_width() - grid.width() - ui.spacing().item_spacing.x;
            let plot = plot_ui(ui, settings, at, room.max(MIN_PLOT_WIDTH), height, &hidden);
            let legend = grid.ui(ui, &entries, settings, &mut hidden);
            SectionLayout { plot, legend }
        })
        .inner;
    ui.data_mut(|d| d.insert_temp(hidden_key(), hidden));
    layout
}

/// The plot itself, `width` × `height`, without the hidden curves; returns its rect.
fn plot_ui(
    ui: &mut Ui,
    settings: &Settings,
    at: Point,
    width: f32,
    height: f32,
    hidden: &[TechniqueId],
) -> Rect {
    let section = settings.section;
    let axis = match section {
        Section::AlongY => "y = ∠(Ns, ωi)",
        Section::AlongX => "x = ∠(Ns, Ng)",
    };
    Plot::new("cross-section")
        .width(width)
        .height(height)
        .x_axis_label(axis)
        .x_grid_spacer(pi_marks)
        .x_axis_formatter(|m, _| pi_label(m.value))
        .include_y(0.0)
        .include_y(1.0)
        .allow_scroll(false)
        .show(ui, |plot_ui| {
            for id in settings.listed_techniques() {
                if hidden.contains(&id) {
                    continue;
                }
                let t = settings.resolve(id);
                plot_ui.line(
                    Line::new(
                        t.panel_label(),
                        PlotPoints::from(curve(&t, settings, section, at)),
                    )
                    .color(technique_color(id))
                    .style(technique_style(id))
                    .width(line_width(id, settings)),
                );
            }
            // Where the horizon crosses the section.
            let horizon = match section {
                Section::AlongY => FRAC_PI_2 - at.x,
                Section::AlongX => FRAC_PI_2 - at.y,
            };
            plot_ui.vline(VLine::new("horizon", horizon as f64).color(Color32::GRAY));
        })
        .response
        .rect
}

/// The least size of the plot, points.
const MIN_PLOT_HEIGHT: f32 = 80.0;
const MIN_PLOT_WIDTH: f32 = 160.0;
/// The line sample at the start of a legend row.
const SWATCH_WIDTH: f32 = 28.0;
/// The room between a row's swatch and its name, and between columns.
const GAP: f32 = 6.0;
/// The most of the tab's width the legend may take before it scrolls instead of adding columns.
const MAX_LEGEND_FRACTION: f32 = 0.45;

/// How the legend's rows are laid out: `rows` to a column, `cols` columns of `col_width`, the
/// names in `font`.
#[derive(Clone, Debug, PartialEq)]
struct LegendGrid {
    rows: usize,
    cols: usize,
    col_width: f32,
    row_height: f32,
    height: f32,
    font: FontId,
}

impl LegendGrid {
    /// The grid for `entries` beside a plot `height` tall, in the room `ui` has: in the body
    /// font, or the small one where only that keeps every row in sight.
    fn new(ui: &Ui, entries: &[Entry], height: f32) -> Self {
        let body = Self::in_font(ui, entries, height, TextStyle::Body);
        if body.fits() {
            return body;
        }
        let small = Self::in_font(ui, entries, height, TextStyle::Small);
        if small.fits() { small } else { body }
    }

    /// The grid with the names in `style`.
    fn in_font(ui: &Ui, entries: &[Entry], height: f32, style: TextStyle) -> Self {
        let font = style.resolve(ui.style());
        let painter = ui.painter();
        let name_width = entries
            .iter()
            .map(|e| {
                let galley = painter.layout_no_wrap(e.name.clone(), font.clone(), Color32::WHITE);
                galley.size().x
            })
            .fold(0.0, f32::max);
        let row_height = ui.fonts_mut(|f| f.row_height(&font)) + 4.0;
        let col_width = SWATCH_WIDTH + GAP + name_width + GAP;
        let max_width = ui.available_width() * MAX_LEGEND_FRACTION;
        let (cols, rows) = grid_shape(entries.len(), height, row_height, col_width, max_width);
        LegendGrid {
            rows,
            cols,
            col_width,
            row_height,
            height,
            font,
        }
    }

    /// Whether every row is in sight, without scrolling.
    fn fits(&self) -> bool {
        self.rows as f32 * self.row_height <= self.height
    }

    /// The legend's width.
    fn width(&self) -> f32 {
        self.cols as f32 * self.col_width
    }

    /// Draws the rows, toggling `hidden` on a click; returns the legend's rect on screen.
    fn ui(
        &self,
        ui: &mut Ui,
        entries: &[Entry],
        settings: &Settings,
        hidden: &mut Vec<TechniqueId>,
    ) -> Rect {
        ScrollArea::vertical()
            .id_salt("cross-section-legend")
            .max_height(self.height)
            .show(ui, |ui| {
                ui.spacing_mut().item_spacing = Vec2::ZERO;
                ui.horizontal_top(|ui| {
                    for column in entries.chunks(self.rows.max(1)) {
                        ui.vertical(|ui| {
                            for e in column {
                                let shown = !hidden.contains(&e.id);
                                let width = line_width(e.id, settings);
                                let size = vec2(self.col_width, self.row_height);
                                let font = self.font.clone();
                                if entry_ui(ui, e, shown, width, size, font).clicked() {
                                    toggle(hidden, e.id);
                                }
                            }
                        });
                    }
                });
            })
            .inner_rect
    }
}

/// How many columns and rows `n` legend rows take beside a plot `height` tall: as few columns
/// as keep every row in sight, but no more than fit in `max_width` (then it scrolls).
fn grid_shape(n: usize, height: f32, row: f32, col: f32, max_width: f32) -> (usize, usize) {
    let fit_rows = ((height / row).floor() as usize).max(1);
    let want = n.div_ceil(fit_rows).max(1);
    let room = ((max_width / col).floor() as usize).max(1);
    let cols = want.min(room);
    (cols, n.div_ceil(cols).max(1))
}

/// Shows `id` if hidden, else hides it.
fn toggle(hidden: &mut Vec<TechniqueId>, id: TechniqueId) {
    if let Some(k) = hidden.iter().position(|&h| h == id) {
        hidden.remove(k);
    } else {
        hidden.push(id);
    }
}

/// One legend row: a sample of the curve's line and the technique's name, in its colour (both
/// greyed and struck through when hidden). A checkbox to assistive technology, ticked when the
/// curve is shown.
fn entry_ui(ui: &mut Ui, e: &Entry, shown: bool, width: f32, size: Vec2, font: FontId) -> Response {
    let (rect, response) = ui.allocate_exact_size(size, Sense::click());
    response.widget_info(|| WidgetInfo::selected(WidgetType::Checkbox, true, shown, &e.name));
    let painter = ui.painter_at(rect);
    let visuals = ui.visuals();
    if response.hovered() {
        painter.rect_filled(rect, 2.0, visuals.widgets.hovered.weak_bg_fill);
    }
    let color = if shown {
        e.color
    } else {
        visuals.weak_text_color()
    };
    let y = rect.center().y;
    let line = [
        pos2(rect.left() + 2.0, y),
        pos2(rect.left() + SWATCH_WIDTH - 2.0, y),
    ];
    painter.extend(styled_line(&line, e.style, Stroke::new(width, color)));
    let text = painter.text(
        pos2(rect.left() + SWATCH_WIDTH + GAP, y),
        Align2::LEFT_CENTER,
        &e.name,
        font,
        color,
    );
    if !shown {
        painter.line_segment(
            [text.left_center(), text.right_center()],
            Stroke::new(1.0, color),
        );
    }
    response.on_hover_text(if shown {
        "Click to hide this curve"
    } else {
        "Click to show this curve"
    })
}

/// The shapes of a polyline in a plot line style, as egui_plot draws them.
fn styled_line(line: &[Pos2], style: LineStyle, stroke: Stroke) -> Vec<Shape> {
    match style {
        LineStyle::Solid => vec![Shape::line(line.to_vec(), stroke)],
        LineStyle::Dotted { spacing } => {
            Shape::dotted_line(line, stroke.color, spacing, stroke.width)
        }
        LineStyle::Dashed { length } => {
            let gap = length * (std::f32::consts::GOLDEN_RATIO - 1.0);
            Shape::dashed_line(line, stroke, length, gap)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use terminator_core::Technique;

    fn with_users(n: usize) -> Settings {
        use crate::app::user::UserSource;
        let file =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("techniques/cosine-power.toml");
        let t = terminator_core::UserTechnique::load(&file).unwrap();
        let mut s = Settings::default();
        for _ in 0..n {
            s.add_user(UserSource::of(&t)).unwrap();
        }
        s
    }

    #[test]
    fn the_legend_lists_the_panels_in_order_then_the_user_techniques() {
        let mut s = with_users(2);
        s.extras = true;
        let entries = legend_entries(&s);
        let ids: Vec<TechniqueId> = entries.iter().map(|e| e.id).collect();
        // (a)–(i) as the Figure 1 view lays its panels out with the extras on, then the users.
        let users = [TechniqueId::User { user: 0 }, TechniqueId::User { user: 1 }];
        assert_eq!(ids, terminator_core::panels::<TechniqueId>(true, users));
        let letters: String = entries
            .iter()
            .filter_map(|e| match e.id {
                TechniqueId::Builtin(t) => Some(t.figure_letter()),
                TechniqueId::User { .. } => None,
            })
            .collect();
        assert_eq!(letters, "abcdefghi");
        // Each row under the technique's one name, its panel label.
        for e in &entries {
            assert_eq!(e.name, s.resolve(e.id).panel_label());
        }
        // With (f)–(i) off, only (a)–(e), the selected technique and the users.
        s.extras = false;
        let ids: Vec<TechniqueId> = legend_entries(&s).iter().map(|e| e.id).collect();
        assert_eq!(ids, terminator_core::panels::<TechniqueId>(false, users));
        s.technique = Technique::Sine.into();
        let ids: Vec<TechniqueId> = legend_entries(&s).iter().map(|e| e.id).collect();
        assert!(
            ids.contains(&Technique::Sine.into()),
            "the selected extra is listed"
        );
        assert_eq!(ids.len(), 8);
        for e in &entries {
            assert_eq!(e.color, technique_color(e.id));
            assert_eq!(e.style, technique_style(e.id));
        }
    }

    #[test]
    fn the_legend_takes_columns_before_it_scrolls() {
        // Nine rows of 20 beside a plot 100 tall: two columns of five.
        assert_eq!(grid_shape(9, 100.0, 20.0, 150.0, 600.0), (2, 5));
        // Tall enough: one column.
        assert_eq!(grid_shape(9, 200.0, 20.0, 150.0, 600.0), (1, 9));
        // Twelve rows in a plot 50 tall want six columns; room for three, which then scroll.
        assert_eq!(grid_shape(12, 50.0, 20.0, 150.0, 460.0), (3, 4));
        // Never fewer than one row or column.
        assert_eq!(grid_shape(3, 5.0, 20.0, 150.0, 10.0), (1, 3));
        assert_eq!(grid_shape(0, 100.0, 20.0, 150.0, 600.0), (1, 1));
    }

    #[test]
    fn a_click_hides_and_a_second_shows() {
        let mut hidden = vec![];
        toggle(&mut hidden, Technique::Chiang.into());
        toggle(&mut hidden, Technique::Harsh.into());
        assert_eq!(hidden, [Technique::Chiang.into(), Technique::Harsh.into()]);
        toggle(&mut hidden, Technique::Chiang.into());
        assert_eq!(hidden, [TechniqueId::from(Technique::Harsh)]);
    }

    #[test]
    fn the_swatch_is_drawn_in_the_curve_style() {
        let line = [pos2(0.0, 0.0), pos2(40.0, 0.0)];
        let stroke = Stroke::new(1.5, Color32::RED);
        assert_eq!(styled_line(&line, LineStyle::Solid, stroke).len(), 1);
        assert!(styled_line(&line, LineStyle::Dashed { length: 10.0 }, stroke).len() >= 2);
        assert!(styled_line(&line, LineStyle::Dotted { spacing: 6.0 }, stroke).len() >= 5);
    }

    #[test]
    fn curves_span_the_axis_and_stay_in_range() {
        let s = Settings::default();
        for section in [Section::AlongY, Section::AlongX] {
            for t in Technique::ALL {
                let c = curve(&t.into(), &s, section, Point::new(0.7, 0.2));
                assert_eq!(c.len(), SAMPLES);
                assert!(c.iter().all(|p| (0.0..=1.0).contains(&p[1])));
                assert!(c.windows(2).all(|w| w[0][0] < w[1][0]));
            }
        }
        // Along y at x = 0.7, harsh is 1 below the horizon y = π/2 − 0.7 and 0 above.
        let c = curve(
            &Technique::Harsh.into(),
            &s,
            Section::AlongY,
            Point::new(0.7, 0.0),
        );
        for [y, v] in c {
            assert_eq!(
                v,
                if y < (FRAC_PI_2 - 0.7) as f64 {
                    1.0
                } else {
                    0.0
                },
                "y = {y}"
            );
        }
    }
}
