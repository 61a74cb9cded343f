//! Text that comes from outside (technique names, descriptions, expressions, paths) on its way
//! into messages, generated code and file metadata: one line, printable, bounded.

/// The longest technique name accepted, in characters.
pub const MAX_NAME: usize = 64;
/// The longest technique description accepted, in characters.
pub const MAX_DESCRIPTION: usize = 1024;

/// `s` on one line with every control character (newlines, tabs, NUL, escapes) shown as a
/// space, cut to at most `max` characters with "…" where it was cut: safe to print in a
/// one-line message.
pub fn excerpt(s: &str, max: usize) -> String {
    let mut out: String = s
        .chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .take(max.saturating_add(1))
        .collect();
    if out.chars().count() > max {
        out = out.chars().take(max.saturating_sub(1)).collect();
        out.push('…');
    }
    out
}

/// `s` around character `pos`, at most `max` characters, with "…" on each side that was cut:
/// where an error in a long expression is, without echoing all of it.
pub fn excerpt_at(s: &str, pos: usize, max: usize) -> String {
    let len = s.chars().count();
    if len <= max {
        return excerpt(s, max);
    }
    let half = max / 2;
    let start = pos.saturating_sub(half).min(len.saturating_sub(max));
    let window: String = s.chars().skip(start).take(max).collect();
    let lead = if start > 0 { "…" } else { "" };
    let tail = if start + max < len { "…" } else { "" };
    format!("{lead}{}{tail}", excerpt(&window, max))
}

/// `s` as the text of a `//` or `#` comment line in generated code: one line, no control
/// characters, and no `*/` that could end an enclosing block comment.
pub fn comment_safe(s: &str) -> String {
    excerpt(s, usize::MAX).replace("*/", "* /")
}

/// What is wrong with a technique's name or description, as [`check_name`] and
/// [`check_description`] find it.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TextFault {
    /// The name is empty or only white space.
    #[error("the name is empty")]
    EmptyName,
    /// The name is longer than [`MAX_NAME`] characters.
    #[error("the name '{excerpt}' is {len} characters long: at most {MAX_NAME} are allowed")]
    LongName {
        /// The start of the name, on one line.
        excerpt: String,
        /// Its length in characters.
        len: usize,
    },
    /// The name holds a control character.
    #[error(
        "the name '{excerpt}' holds a control character (a newline, tab or NUL): names are one line of printable text"
    )]
    ControlInName {
        /// The start of the name, control characters shown as spaces.
        excerpt: String,
    },
    /// The description is longer than [`MAX_DESCRIPTION`] characters.
    #[error("the description is {len} characters long: at most {MAX_DESCRIPTION} are allowed")]
    LongDescription {
        /// Its length in characters.
        len: usize,
    },
    /// The description holds a control character other than a newline or tab.
    #[error("the description holds a control character other than a newline or tab")]
    ControlInDescription,
}

/// Checks a technique's name: printable, on one line, not empty, at most [`MAX_NAME`]
/// characters.
pub fn check_name(name: &str) -> Result<(), TextFault> {
    let len = name.chars().count();
    if name.trim().is_empty() {
        return Err(TextFault::EmptyName);
    }
    if len > MAX_NAME {
        return Err(TextFault::LongName {
            excerpt: excerpt(name, 24),
            len,
        });
    }
    if name.chars().any(char::is_control) {
        return Err(TextFault::ControlInName {
            excerpt: excerpt(name, 24),
        });
    }
    Ok(())
}

/// Checks a technique's description: at most [`MAX_DESCRIPTION`] characters, no control
/// characters other than newlines and tabs.
pub fn check_description(description: &str) -> Result<(), TextFault> {
    let len = description.chars().count();
    if len > MAX_DESCRIPTION {
        return Err(TextFault::LongDescription { len });
    }
    if description
        .chars()
        .any(|c| c.is_control() && c != '\n' && c != '\t')
    {
        return Err(TextFault::ControlInDescription);
    }
    Ok(())
}

/// How close to 1 a G may be and still print as 1: the last few bits of an f32 near 1 (its
/// spacing there is 6e-8), below what the formulas resolve.
pub const ONE_WITHIN: f64 = 5e-7;

/// G printed with as many decimals as it takes (three to six) not to round a value short of 1
/// up to 1, or one above 0 down to 0: a "dimmed" or "smoothstep" verdict never sits beside a
/// printed 1.000 (unless G is within [`ONE_WITHIN`] of 1). A value closer to 0 than six
/// decimals show is written in scientific notation, e.g. "1.0e-9".
pub fn g_text(g: f32) -> String {
    let g64 = f64::from(g);
    if !g.is_finite() {
        return format!("{g}");
    }
    if (1.0 - g64).abs() < ONE_WITHIN {
        return "1.000".to_owned();
    }
    for decimals in 3..=6 {
        let scale = 10f64.powi(decimals);
        let rounded = (g64 * scale).round() / scale;
        if (rounded != 0.0 || g == 0.0) && rounded != 1.0 {
            return format!("{g:.prec$}", prec = decimals as usize);
        }
    }
    format!("{g64:.1e}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn excerpts_are_one_bounded_line() {
        assert_eq!(excerpt("short", 10), "short");
        assert_eq!(excerpt("a\nb\0c", 10), "a b c");
        assert_eq!(excerpt("abcdefghijkl", 5), "abcd…");
        assert_eq!(excerpt("abcdefghijkl", 5).chars().count(), 5);
        let long = "x+".repeat(50_000);
        let e = excerpt_at(&long, 70_000, 40);
        assert!(
            e.starts_with('…') && e.ends_with('…') && e.chars().count() <= 42,
            "{e}"
        );
        assert_eq!(excerpt_at("1 +", 3, 40), "1 +");
    }

    #[test]
    fn g_is_printed_with_the_digits_its_verdict_needs() {
        assert_eq!(g_text(0.5), "0.500");
        assert_eq!(g_text(1.0), "1.000");
        assert_eq!(g_text(0.0), "0.000");
        assert_eq!(g_text(0.9999), "0.9999");
        assert_eq!(g_text(0.99996), "0.99996");
        assert_eq!(g_text(0.999_999_4), "0.999999");
        assert_eq!(g_text(0.0004), "0.0004");
        assert_eq!(g_text(1e-9), "1.0e-9");
        // Within f32 rounding of 1, it is 1.
        assert_eq!(g_text(0.999_999_94), "1.000");
        // Wherever it is short of 1 (beyond rounding) or above 0, the printing says so.
        for k in 0..=100_000u32 {
            let g = 1.0 - k as f32 * 1e-7;
            let s = g_text(g);
            let one = 1.0 - f64::from(g) < ONE_WITHIN;
            assert_eq!(s == "1.000", one, "{g} → {s}");
            assert!(s.starts_with("0.") || one, "{g} → {s}");
            let g = k as f32 * 1e-7;
            let s = g_text(g);
            assert_eq!(s.trim_start_matches(['0', '.']).is_empty(), k == 0, "{s}");
            let v: f64 = s.parse().unwrap();
            assert!(
                (v - f64::from(g)).abs() <= 5e-4 && (v > 0.0) == (k > 0),
                "{g} → {s}"
            );
        }
    }

    #[test]
    fn comments_cannot_escape() {
        let evil = "x */\n#error boom\r\n/*";
        let c = comment_safe(evil);
        assert!(
            !c.contains("*/") && !c.contains('\n') && !c.contains('\r'),
            "{c}"
        );
    }

    #[test]
    fn names_are_checked() {
        assert!(check_name("mine v2").is_ok());
        assert!(check_name("").is_err());
        assert!(check_name("   ").is_err());
        assert!(
            check_name("a\nb")
                .unwrap_err()
                .to_string()
                .contains("control")
        );
        assert!(check_name("nul\0").is_err());
        assert!(
            check_name(&"n".repeat(65))
                .unwrap_err()
                .to_string()
                .contains("at most 64")
        );
        assert!(check_description("line one\nline two").is_ok());
        assert!(check_description("bell\u{7}").is_err());
        assert!(check_description(&"d".repeat(1025)).is_err());
    }
}
