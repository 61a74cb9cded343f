//! Any bytes as a technique file (TOML → technique): never a panic; what loads has a printable
//! one-line name, and evaluates, and prints as a snippet, within [0, 1].
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;
use terminator_core::expr::UserTechnique;
use terminator_core::snippet::{Lang, snippet};
use terminator_core::{GridSize, Params, UserRef};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(t) = UserTechnique::from_toml(text, Path::new("fuzz.toml")) else { return };
    assert!(terminator_core::text::check_name(&t.name).is_ok());
    let values = t.defaults();
    let (g, _) = t.evaluate(GridSize::new(4, 4).unwrap(), &Params::default(), &values);
    assert!(g.values.iter().all(|v| (0.0..=1.0).contains(v)));
    for lang in Lang::ALL {
        let code = snippet(UserRef::new(t.clone()), &Params::default(), lang);
        assert!(!code.contains('\0'));
    }
});
