//! The talk's three equations as MathML, which browsers typeset offline: Chiang et al. 2019
//! as the talk writes it (Eq. 1), Conty Estevez et al. 2019 (Eq. 2) and the targeted
//! smoothstep (Eq. 3, with the listing's lerp of the width). Deshmukh & Green 2020, §2–§3.

/// A function name, upright.
fn f(name: &str) -> String {
    format!("<mi mathvariant=\"normal\">{name}</mi>")
}

/// The thin space between a function's name and its argument, and between factors.
const THIN: &str = "<mspace width=\"0.17em\"></mspace>";

/// (x + y), in parentheses that keep their size.
fn sum() -> String {
    "<mrow><mo stretchy=\"false\">(</mo><mi>x</mi><mo>+</mo><mi>y</mi>\
     <mo stretchy=\"false\">)</mo></mrow>"
        .to_owned()
}

/// cos(x + y), the cosine to the geometric normal.
fn cos_xy() -> String {
    format!("<mrow>{}<mo>&#x2061;</mo>{}</mrow>", f("cos"), sum())
}

/// `name` of `arg`, as in cos x.
fn of(name: &str, arg: &str) -> String {
    format!(
        "<mrow>{}<mo>&#x2061;</mo>{THIN}<mi>{arg}</mi></mrow>",
        f(name)
    )
}

/// A block equation with its number at the right.
fn block(body: &str, number: u32) -> String {
    format!(
        "<div class=\"eq\"><math display=\"block\">{body}</math><span class=\"eq-n\">({number})</span></div>"
    )
}

/// Eq. 1, Chiang et al. 2019 in the framework: G = min[1, cos(x + y) / (cos x cos y)].
pub fn chiang() -> String {
    let body = format!(
        "<mi>G</mi><mo>=</mo>{}<mrow><mo>[</mo><mn>1</mn><mo>,</mo>\
         <mfrac>{}<mrow>{}<mo>&#x2062;</mo>{THIN}{}</mrow></mfrac><mo>]</mo></mrow>",
        f("min"),
        cos_xy(),
        of("cos", "x"),
        of("cos", "y"),
    );
    block(&body, 1)
}

/// Eq. 2, Conty Estevez et al. 2019 in the framework:
/// G = 2 / (1 + √(1 + ⅛ tan²x tan²(x + y))).
pub fn estevez() -> String {
    let tan2 = |arg: &str| {
        format!(
            "<mrow><msup>{}<mn>2</mn></msup><mo>&#x2061;</mo>{THIN}{arg}</mrow>",
            f("tan")
        )
    };
    let body = format!(
        "<mi>G</mi><mo>=</mo><mfrac><mn>2</mn><mrow><mn>1</mn><mo>+</mo><msqrt><mn>1</mn>\
         <mo>+</mo><mfrac><mn>1</mn><mn>8</mn></mfrac>{THIN}{}<mo>&#x2062;</mo>{THIN}{}</msqrt></mrow>\
         </mfrac>",
        tan2("<mi>x</mi>"),
        tan2(&sum()),
    );
    block(&body, 2)
}

/// Eq. 3, the targeted ramp as the talk writes it: t = min[max[cos(x + y) / sin α, 0], 1].
pub fn dreamworks() -> String {
    let t = format!(
        "<mi>t</mi><mo>=</mo>{}<mrow><mo>[</mo>{}<mrow><mo>[</mo><mfrac>{}{}</mfrac><mo>,</mo>\
         <mn>0</mn><mo>]</mo></mrow><mo>,</mo><mn>1</mn><mo>]</mo></mrow>",
        f("min"),
        f("max"),
        cos_xy(),
        of("sin", "α"),
    );
    block(&t, 3)
}

/// The talk's listing: d = lerp(sin(α + δ), sin α, cos x) in place of sin α, so that
/// t = clamp(cos(x + y) / d, 0, 1), and G = t²(3 − 2t).
pub fn dreamworks_listing() -> String {
    let d = format!(
        "<mi>d</mi><mo>=</mo>{}<mo>&#x2061;</mo><mrow><mo stretchy=\"false\">(</mo>{}\
         <mo>&#x2061;</mo><mrow><mo stretchy=\"false\">(</mo><mi>α</mi><mo>+</mo><mi>δ</mi>\
         <mo stretchy=\"false\">)</mo></mrow><mo>,</mo>{}<mo>,</mo>{}<mo stretchy=\"false\">)</mo>\
         </mrow>",
        f("lerp"),
        f("sin"),
        of("sin", "α"),
        of("cos", "x"),
    );
    let t = format!(
        "<mi>t</mi><mo>=</mo>{}<mo>&#x2061;</mo><mrow><mo>(</mo><mfrac>{}<mi>d</mi></mfrac>\
         <mo>,</mo><mn>0</mn><mo>,</mo><mn>1</mn><mo>)</mo></mrow>",
        f("clamp"),
        cos_xy(),
    );
    let g = "<mi>G</mi><mo>=</mo><msup><mi>t</mi><mn>2</mn></msup><mo>&#x2062;</mo>\
             <mrow><mo>(</mo><mn>3</mn><mo>−</mo><mn>2</mn><mi>t</mi><mo>)</mo></mrow>";
    [d, t, g.to_owned()]
        .map(|body| format!("<div class=\"eq\"><math display=\"block\">{body}</math></div>"))
        .concat()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each equation is one balanced MathML element with the talk's number.
    #[test]
    fn each_equation_is_balanced_mathml_with_its_number() {
        for (eq, n) in [(chiang(), 1), (estevez(), 2), (dreamworks(), 3)] {
            assert!(eq.contains(&format!("({n})")), "{eq}");
            for tag in ["math", "mrow", "mfrac", "msup", "msqrt", "div"] {
                let open = eq.matches(&format!("<{tag}>")).count()
                    + eq.matches(&format!("<{tag} ")).count();
                let close = eq.matches(&format!("</{tag}>")).count();
                assert_eq!(open, close, "<{tag}> in equation {n}: {eq}");
            }
        }
        assert!(estevez().contains("<msqrt>") && chiang().contains("min"));
        assert!(dreamworks().contains("sin") && dreamworks().contains("max"));
        let listing = dreamworks_listing();
        assert!(listing.contains("lerp") && listing.contains("δ") && listing.contains("clamp"));
        for tag in ["math", "mrow", "mfrac", "msup"] {
            let open = listing.matches(&format!("<{tag}>")).count()
                + listing.matches(&format!("<{tag} ")).count();
            assert_eq!(
                open,
                listing.matches(&format!("</{tag}>")).count(),
                "<{tag}>"
            );
        }
    }
}
