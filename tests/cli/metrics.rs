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

/// `metrics --claims`: the talk's claims with ✓ at its parameters, the DreamWorks claim ✗ once
/// α passes the guard band, the JSON the same verdicts as the core's, and `--claims` refused
/// beside a technique (the claims name their own).
#[test]
fn metrics_checks_the_talks_claims() {
    let out = stdout(&run_ok(&["metrics", "--claims", "--size", "256"]));
    let claims = terminator_core::claims::CLAIMS;
    assert_eq!(out.matches('✓').count(), claims.len(), "{out}");
    assert!(out.contains("7 of 7 hold"), "{out}");
    for c in claims {
        assert!(out.contains(c.statement), "{} missing from {out}", c.id);
    }
    let wide = stdout(&run_ok(&[
        "metrics", "--claims", "--size", "256", "--alpha", "0.45",
    ]));
    let line = wide
        .lines()
        .find(|l| l.contains("DreamWorks leaves light away from the horizon alone"))
        .expect("the claim's line");
    assert!(line.starts_with('✗'), "{wide}");
    let o = run_ok(&[
        "metrics", "--claims", "--json", "--size", "128", "--alpha", "0.45",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let params = Params {
        alpha: 0.45,
        ..Params::default()
    };
    let core = terminator_core::claims::judge_all(
        &params,
        GridSize::square(128).unwrap(),
        terminator_core::metrics::DEFAULT_GUARD,
    );
    let rows = v["claims"].as_array().expect("a claims array");
    assert_eq!(rows.len(), core.len());
    for (row, c) in rows.iter().zip(&core) {
        assert_eq!(row["id"], c.id);
        assert_eq!(row["holds"], c.holds, "{}", c.id);
        // serde_json writes an f32 in the fewest digits that read back as the same f32.
        assert_eq!(row["value"].as_f64().unwrap() as f32, c.value, "{}", c.id);
    }
    assert_eq!(
        v["hold"].as_u64(),
        Some(core.iter().filter(|c| c.holds).count() as u64)
    );
    assert_eq!(v["alpha"].as_f64(), Some(0.45));
    assert_fails(
        &run(&["metrics", "--claims", "-t", "chiang"]),
        2,
        &["--claims", "--technique"],
    );
}
