//! The Claims tab: the talk's claims checked live at the window's parameters, each ✓ or ✗
//! with its number; a claim flips when α crosses its threshold, and hovering one shades the
//! region its metric sums over.

use egui_kittest::kittest::Queryable;
use terminator_core::claims::CLAIMS;
use terminator_core::metrics::Region;
use terminator_explorer::app::ExplorerApp;
use terminator_explorer::app::claims_panel::claim_line;
use terminator_explorer::app::state::BottomTab;

use crate::harness::harness;

#[test]
fn a_claim_flips_when_alpha_crosses_its_threshold() {
    let mut app = ExplorerApp::default();
    app.settings.bottom_tab = BottomTab::Claims;
    let mut h = harness(app);
    // At the talk's parameters every claim holds.
    for c in CLAIMS {
        h.get_by_label(&claim_line(true, c.statement));
    }
    h.get_by_label_contains("7 of 7 of the talk's claims hold");
    // A band wider than the guard band dims light away from the horizon.
    let claim = "DreamWorks leaves light away from the horizon alone";
    h.state_mut().settings.params.alpha = 0.45;
    h.run();
    h.get_by_label(&claim_line(false, claim));
    assert!(h.query_by_label(&claim_line(true, claim)).is_none());
    h.get_by_label_contains("α = 0.4500 rad");
    // The number behind it is the core's, from the Metrics tab's grid and band.
    let core = terminator_core::metrics::compute(
        terminator_core::Technique::DreamWorks,
        &h.state().settings.params,
        terminator_core::GridSize::square(512).expect("a grid"),
        h.state().settings.metrics.guard,
    );
    h.get_by_label(&format!("{:.6}", core.loss_away_from_horizon));
    // Held against the limit (the Ng-side claim has the same one).
    let limit = format!("< {}", terminator_core::claims::ALONE);
    assert_eq!(h.query_all_by_label(&limit).count(), 2);
    // Back inside the guard band it holds again.
    h.state_mut().settings.params.alpha = 0.15;
    h.run();
    h.get_by_label(&claim_line(true, claim));
}

#[test]
fn hovering_a_claim_shades_its_region() {
    let mut app = ExplorerApp::default();
    app.settings.bottom_tab = BottomTab::Claims;
    let mut h = harness(app);
    let statement = CLAIMS
        .iter()
        .find(|c| c.id == "chiang-leaves-the-ng-side-alone")
        .expect("the claim")
        .statement;
    let at = h.get_by_label(&claim_line(true, statement)).rect().center();
    h.hover_at(at);
    h.run();
    assert_eq!(h.state().metric_region, Some(Region::NgSide));
}
