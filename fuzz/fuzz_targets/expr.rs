//! Any bytes as an expression and as a technique file: never a panic, every value in [0, 1].
#![no_main]

use libfuzzer_sys::fuzz_target;
use terminator_core::expr::UserTechnique;
use terminator_core::{GridSize, Params, Point};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(t) = UserTechnique::new("fuzz", text, vec![], "") {
        let v = t.g_planar(Point::new(0.3, 0.2), &Params::default(), &[]);
        assert!((0.0..=1.0).contains(&v));
        let (g, _) = t.evaluate(GridSize::new(4, 4).unwrap(), &Params::default(), &[]);
        assert!(g.values.iter().all(|v| (0.0..=1.0).contains(v)));
    }
    let _ = UserTechnique::from_toml(text, std::path::Path::new("fuzz.toml"));
});
