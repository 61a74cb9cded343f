//! `metrics`: the table and the JSON rows, checked against the core, and its bad input.

use crate::common::{assert_fails, json_rows, run, run_ok, stdout};
use terminator_core::{GridSize, Params, Technique};

#[test]
fn metrics_prints_a_table_and_json() {
    let o = run_ok(&["metrics", "--size", "64"]);
    let out = stdout(&o);
    for t in Technique::ALL {
        assert!(out.contains(t.id()), "{out}");
    }
    assert!(out.contains("loss_away_from_horizon") && out.contains("energy_kept"));
    let o = run_ok(&[
        "metrics", "-t", "cosine", "--json", "--size", "64", "--guard", "0.3",
    ]);
    let rows = json_rows(&o);
    assert_eq!(rows.len(), 1);
    let row = rows[0].as_object().unwrap();
    let keys: Vec<&str> = row.keys().map(String::as_str).collect();
    for k in [
        "technique",
        "alpha",
        "delta",
        "loss_away_from_horizon",
        "loss_ng_side",
        "loss_small_deviation",
        "band_width_deg",
        "max_slope_per_rad",
        "energy_kept",
    ] {
        assert!(keys.contains(&k), "{k} missing from {keys:?}");
    }
    assert_eq!(row["technique"], "chiang");
    let core = terminator_core::metrics::compute(
        Technique::Chiang,
        &Params::default(),
        GridSize::square(64).unwrap(),
        0.3,
    );
    assert!((row["energy_kept"].as_f64().unwrap() - core.energy_kept as f64).abs() < 1e-6);
    assert_fails(&run(&["metrics", "-t", "phong"]), 2, &["'phong'", "all"]);
    assert_fails(&run(&["metrics", "--guard", "2"]), 2, &["guard 2", "π/2"]);
    assert_fails(&run(&["metrics", "--size", "0"]), 2, &["'0x0'", "8192"]);
}
