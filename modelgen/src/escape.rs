//! One escaping function per output format, for every user string (a layout's
//! `doc:` and `unit:` texts, file names) written into generated text. Names are
//! identifiers by the name policy and need none, but go through the same
//! functions where they share a place with free text.
//!
//! - Rust comments (`//`, `///`, doc attributes): [`rust_comment`] — one line.
//! - XML (URDF) attribute values and text: [`xml_text`]; comments: [`xml_comment`].
//! - LaTeX text: [`latex_text`]; `%` comments: [`latex_comment`].
//! - Markdown text and table cells: [`markdown_text`]; code spans:
//!   [`markdown_code`]; HTML comments: [`xml_comment`].
//! - CSV and JSON are written by the `csv` and `serde_json` crates, which quote
//!   and escape every field and string themselves.
//!
//! Common rule: line breaks (`\n`, `\r`, U+2028, U+2029) and tabs become a
//! space; every other control character, and the Unicode bidirectional
//! overrides and isolates (which rustc denies in comments and which reorder
//! what a reader sees), become a visible `\u{…}` escape. Other non-ASCII text
//! is kept as it is.

/// `c` as the common rule writes it, or `None` to keep it.
fn common(c: char) -> Option<String> {
    match c {
        '\n' | '\r' | '\t' | '\u{2028}' | '\u{2029}' => Some(" ".into()),
        c if c.is_control() || is_bidi_control(c) => Some(format!("\\u{{{:x}}}", u32::from(c))),
        _ => None,
    }
}

/// The bidirectional embedding, override and isolate controls (and marks)
/// that rustc's `text_direction_codepoint_in_comment` lint denies.
fn is_bidi_control(c: char) -> bool {
    matches!(c, '\u{200e}' | '\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}' | '\u{061c}')
}

fn map(text: &str, special: impl Fn(char) -> Option<&'static str>) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if let Some(s) = common(c) {
            // The escape's own backslash and braces are text too.
            for c in s.chars() {
                match special(c) {
                    Some(s) => out.push_str(s),
                    None => out.push(c),
                }
            }
        } else if let Some(s) = special(c) {
            out.push_str(s);
        } else {
            out.push(c);
        }
    }
    out
}

/// Text for one line of a Rust comment or doc attribute. prettyplease writes a
/// one-line doc attribute as `///`, so nothing else needs escaping: `*/` and
/// `/*` are plain text there.
pub fn rust_comment(text: &str) -> String {
    map(text, |_| None)
}

/// Text for an XML attribute value (double- or single-quoted) or element text.
pub fn xml_text(text: &str) -> String {
    map(text, |c| match c {
        '&' => Some("&amp;"),
        '<' => Some("&lt;"),
        '>' => Some("&gt;"),
        '"' => Some("&quot;"),
        '\'' => Some("&apos;"),
        _ => None,
    })
}

/// Text for an XML or HTML comment `<!-- … -->`: no `--` (which XML forbids
/// inside a comment and which would let `-->` end it), and no trailing `-`.
pub fn xml_comment(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in rust_comment(text).chars() {
        if c == '-' && out.ends_with('-') {
            out.push(' ');
        }
        out.push(c);
    }
    if out.ends_with('-') {
        out.push(' ');
    }
    out
}

/// Text for LaTeX's text mode: each of `\ { } $ & # ^ _ % ~` as its command.
pub fn latex_text(text: &str) -> String {
    map(text, latex_special)
}

fn latex_special(c: char) -> Option<&'static str> {
    Some(match c {
        '\\' => "\\textbackslash{}",
        '{' => "\\{",
        '}' => "\\}",
        '$' => "\\$",
        '&' => "\\&",
        '#' => "\\#",
        '^' => "\\^{}",
        '_' => "\\_",
        '%' => "\\%",
        '~' => "\\~{}",
        _ => return None,
    })
}

/// Text for the rest of a LaTeX `%` comment line (one line; a comment needs nothing else).
pub fn latex_comment(text: &str) -> String {
    rust_comment(text)
}

/// Text for Markdown (a paragraph or a table cell): the characters that
/// mark up inline text anywhere (`` \ ` * _ [ ] < | & ~ ``) are
/// backslash-escaped, as CommonMark allows for any ASCII punctuation, and so is
/// a leading `#`, `>`, `-`, `+` or `=`, which would start a heading, a quote or
/// a list; others (`->`, `a > b`) are plain text where they stand.
pub fn markdown_text(text: &str) -> String {
    let out = map(text, |c| {
        Some(match c {
            '\\' => "\\\\",
            '`' => "\\`",
            '*' => "\\*",
            '_' => "\\_",
            '[' => "\\[",
            ']' => "\\]",
            '<' => "\\<",
            '|' => "\\|",
            '&' => "\\&",
            '~' => "\\~",
            _ => return None,
        })
    });
    match out.chars().next() {
        Some(c @ ('#' | '>' | '-' | '+' | '=')) => format!("\\{c}{}", &out[1..]),
        _ => out,
    }
}

/// `text` as a Markdown code span: fenced by one backtick more than its
/// longest run of backticks (padded with a space where it starts or ends with
/// one, as CommonMark asks), on one line by the common rule.
pub fn markdown_code(text: &str) -> String {
    let body = rust_comment(text);
    let mut longest = 0;
    let mut run = 0;
    for c in body.chars() {
        run = if c == '`' { run + 1 } else { 0 };
        longest = longest.max(run);
    }
    let fence = "`".repeat(longest + 1);
    let pad = if body.starts_with('`') || body.ends_with('`') { " " } else { "" };
    format!("{fence}{pad}{body}{pad}{fence}")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hostile texts: every class the issue lists, and their combinations.
    fn hostile() -> Vec<String> {
        let atoms = [
            "\n",
            "\r",
            "\r\n",
            "\t",
            "\u{0}",
            "\u{7}",
            "\u{1b}[31m",
            "\u{7f}",
            "\u{85}",
            "\u{2028}",
            "*/",
            "/*",
            "-->",
            "--",
            "-",
            "<!--",
            "\"",
            "'",
            "\\",
            "`",
            "$",
            "&",
            "%",
            "#",
            "_",
            "^",
            "~",
            "{",
            "}",
            "|",
            "<",
            ">",
            "é",
            "ω",
            "中",
            "\u{202e}",
            "\u{2066}",
            "🦀",
            "]]>",
            "fn main() {}",
            " ",
        ];
        let mut out: Vec<String> = atoms.iter().map(|s| s.to_string()).collect();
        for a in atoms {
            for b in atoms {
                out.push(format!("x{a}{b}y"));
                out.push(format!("{a}{b}"));
            }
        }
        out
    }

    #[test]
    fn rust_comments_stay_one_comment_line() {
        for text in hostile() {
            let e = rust_comment(&text);
            assert!(!e.chars().any(|c| c.is_control() || is_bidi_control(c) || c == '\u{2028}'), "{text:?} → {e:?}");
            // As prettyplease writes it, the text is one doc comment: the file
            // parses and holds exactly that doc string and one item.
            let source = format!("///{e}\npub const X: u8 = 0;\n// {e}\n");
            let file = syn::parse_file(&source).unwrap_or_else(|err| panic!("{text:?}: {err}"));
            assert_eq!(file.items.len(), 1, "{text:?}");
        }
    }

    #[test]
    fn markdown_code_spans_hold_any_text() {
        assert_eq!(markdown_code("upper_limb.yaml"), "`upper_limb.yaml`");
        for text in hostile() {
            let span = markdown_code(&text);
            let fence = span.chars().take_while(|&c| c == '`').count();
            assert!(span.len() >= 2 * fence && span.ends_with(&"`".repeat(fence)), "{text:?} → {span:?}");
            let inner = &span[fence..span.len() - fence];
            // No run of `fence` backticks inside, so the span ends where it should.
            assert!(!inner.contains(&"`".repeat(fence)), "{text:?} → {span:?}");
            let body = rust_comment(&text);
            let padded = if body.starts_with('`') || body.ends_with('`') { format!(" {body} ") } else { body };
            assert_eq!(inner, padded, "{text:?}");
        }
    }

    #[test]
    fn xml_comments_and_text_are_well_formed() {
        for text in hostile() {
            let c = xml_comment(&text);
            assert!(!c.contains("--") && !c.ends_with('-'), "{text:?} → {c:?}");
            let t = xml_text(&text);
            assert!(!t.contains(['<', '>', '"', '\'']), "{text:?} → {t:?}");
            assert!(t
                .replace("&amp;", "")
                .replace("&lt;", "")
                .replace("&gt;", "")
                .replace("&quot;", "")
                .replace("&apos;", "")
                .find('&')
                .is_none());
            for s in [&c, &t] {
                // Only characters XML 1.0 allows (tab, LF, CR and from U+0020), and no line break.
                assert!(s.chars().all(|ch| ch >= ' ' && ch != '\u{7f}'), "{text:?} → {s:?}");
            }
        }
    }

    /// Undoes [`latex_text`] / [`markdown_text`]: what is left of the text.
    fn undo(escaped: &str, pairs: &[(&str, char)]) -> String {
        let mut out = String::new();
        let mut rest = escaped;
        'outer: while let Some(c) = rest.chars().next() {
            for (seq, ch) in pairs {
                if let Some(r) = rest.strip_prefix(seq) {
                    out.push(*ch);
                    rest = r;
                    continue 'outer;
                }
            }
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
        out
    }

    #[test]
    fn latex_and_markdown_escape_every_special_character_reversibly() {
        let latex: Vec<(&str, char)> = "\\{}$&#^_%~".chars().map(|c| (latex_special(c).unwrap(), c)).collect();
        for text in hostile() {
            let e = latex_text(&text);
            let plain = rust_comment(&text);
            assert_eq!(undo(&e, &latex), plain, "{text:?} → {e:?}");
            let unescaped = latex.iter().fold(e.clone(), |acc, (seq, _)| acc.replace(seq, ""));
            assert!(!unescaped.contains(['\\', '{', '}', '$', '&', '#', '^', '_', '%', '~', '\n']), "{text:?} → {e:?}");
            let m = markdown_text(&text);
            let md: Vec<(String, char)> = "\\`*_[]<|&~#>-+=".chars().map(|c| (format!("\\{c}"), c)).collect();
            let md: Vec<(&str, char)> = md.iter().map(|(s, c)| (s.as_str(), *c)).collect();
            assert_eq!(undo(&m, &md), plain, "{text:?} → {m:?}");
            assert!(!m.contains('\n'));
        }
    }
}
