//! Text that comes from outside (technique names, descriptions, expressions, paths) on its way
//! into messages, generated code and file metadata: one line, printable, bounded.

/// The longest technique name accepted, in characters.
pub const MAX_NAME: usize = 64;
/// The longest technique description accepted, in characters.
pub const MAX_DESCRIPTION: usize = 1024;

/// Whether `c` must not reach a terminal, a generated comment or metadata as it is: a control
/// character (newline, tab, NUL, ESC, BEL, DEL, C1) or an invisible one that changes how the
/// text around it reads (zero-width characters, the bidirectional overrides and isolates, line
/// and paragraph separators, the soft hyphen, the byte-order mark).
pub fn is_hidden(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{00AD}'
                | '\u{061C}'
                | '\u{180E}'
                | '\u{200B}'..='\u{200F}'
                | '\u{2028}'..='\u{202E}'
                | '\u{2060}'..='\u{2069}'
                | '\u{FEFF}'
        )
}

/// The longest run of characters without a space that [`message_line`] prints whole.
pub const MAX_RUN: usize = 60;

/// `s` as one line for a terminal: every control or invisible character ([`is_hidden`]) shown
/// as a space; a number written with more than 20 characters (`1e308` typed out, a long
/// fraction) in scientific notation; and any other run of more than [`MAX_RUN`] characters
/// without a space cut to its first 40 and last 16 around "…". A value, path or name of any
/// length, from any file, prints as one readable line.
pub fn message_line(s: &str) -> String {
    let clean: String = s
        .chars()
        .map(|c| if is_hidden(c) { ' ' } else { c })
        .collect();
    let mut out = String::with_capacity(clean.len().min(4096));
    for (k, word) in clean.split(' ').enumerate() {
        if k > 0 {
            out.push(' ');
        }
        out.push_str(&short_word(word));
    }
    out
}

/// One word of [`message_line`].
fn short_word(word: &str) -> String {
    let n = word.chars().count();
    if n <= 20 {
        return word.to_owned();
    }
    // A long number at the start of the word (its punctuation after it kept).
    let lead = word
        .char_indices()
        .take_while(|&(i, c)| c.is_ascii_digit() || c == '.' || ((c == '-' || c == '+') && i == 0))
        .last()
        .map_or(0, |(i, c)| i + c.len_utf8());
    if lead > 20
        && let Ok(v) = word[..lead].parse::<f64>()
        && v.is_finite()
    {
        let sci = format!("{v:.6e}");
        let (mantissa, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
        let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
        return short_word(&format!("{mantissa}e{exp}{}", &word[lead..]));
    }
    if n <= MAX_RUN {
        return word.to_owned();
    }
    let head: String = word.chars().take(40).collect();
    let tail: String = word.chars().skip(n - 16).collect();
    format!("{head}…{tail}")
}

/// `s` on one line with every control character (newlines, tabs, NUL, escapes) shown as a
/// space, cut to at most `max` characters with "…" where it was cut: safe to print in a
/// one-line message.
pub fn excerpt(s: &str, max: usize) -> String {
    let mut out: String = s
        .chars()
        .map(|c| if is_hidden(c) { ' ' } else { c })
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
    #[error("the name is empty: a name is 1 to {MAX_NAME} printable characters on one line")]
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
        "the name '{excerpt}' holds a control character or an invisible one (a newline, tab, NUL, escape or direction override): names are one line of printable text"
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
    #[error(
        "the description holds a control character (or an invisible one) other than a newline or tab"
    )]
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
    if name.chars().any(is_hidden) {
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
        .any(|c| is_hidden(c) && c != '\n' && c != '\t')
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

/// A number for a sentence: at most three decimals, trailing zeros dropped ("3.142", "0.9",
/// "2146"); not finite values as Rust writes them ("NaN", "inf").
pub fn short_number(v: f32) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let text = format!("{v:.3}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".to_owned()
    } else {
        text.to_owned()
    }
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
    fn messages_are_one_readable_line() {
        let evil = "x\u{1b}]0;PWNED\u{7}\u{1b}[2J\nerror: fake\u{202E}dlrow";
        let m = message_line(evil);
        assert!(!m.chars().any(is_hidden), "{m:?}");
        assert!(!m.contains('\n') && m.contains("error: fake"), "{m:?}");
        let long = format!(
            "unknown colormap '{}': expected one of viridis",
            "a".repeat(5000)
        );
        let m = message_line(&long);
        assert!(m.chars().count() < 120, "{m}");
        assert!(m.starts_with("unknown colormap 'aaaa") && m.ends_with("expected one of viridis"));
        assert!(m.contains('…'));
        let huge = format!(
            "invalid alpha {}: expected",
            "1".to_owned() + &"0".repeat(308)
        );
        assert_eq!(message_line(&huge), "invalid alpha 1e308: expected");
        let tiny = format!("window 0:0.{}1,0:1 is bad", "0".repeat(309));
        assert!(
            message_line(&tiny).chars().count() < 100,
            "{}",
            message_line(&tiny)
        );
        let n = format!("{}: not a number", "-0.".to_owned() + &"3".repeat(30));
        assert_eq!(message_line(&n), "-3.333333e-1: not a number");
        // Short words and ordinary numbers stay as written.
        assert_eq!(
            message_line("alpha 0.05 rad, 1.5707964"),
            "alpha 0.05 rad, 1.5707964"
        );
        assert!(is_hidden('\u{202E}') && is_hidden('\u{200B}') && !is_hidden('é'));
        assert!(check_name("ab\u{202E}cd").is_err());
        assert!(check_description("x\u{2066}y").is_err());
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

    #[test]
    fn short_numbers_drop_trailing_zeros() {
        for (v, want) in [
            (1.23456, "1.235"),
            (0.9, "0.9"),
            (2145.75, "2145.75"),
            (1.0, "1"),
            (-1.0, "-1"),
            (-0.0001, "0"),
            (f32::NAN, "NaN"),
            (f32::INFINITY, "inf"),
        ] {
            assert_eq!(short_number(v), want);
        }
    }
}
