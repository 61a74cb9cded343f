//! `techniques`: the listing of every built-in technique.

use crate::common::{run_ok, stdout};
use terminator_core::Technique;

#[test]
fn techniques_lists_every_id_alias_formula_and_citation() {
    let o = run_ok(&["techniques"]);
    let out = stdout(&o);
    for t in Technique::ALL {
        assert!(
            out.contains(t.id()) && out.contains(t.formula()) && out.contains(t.citation()),
            "{t}"
        );
        for a in t.aliases() {
            assert!(out.contains(a), "{a}");
        }
    }
}
