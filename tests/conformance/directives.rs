//! Comment directives read from a C test program's source.
//!
//! - The first comment line is the program's description in the report.
//! - `// BACKGROUND r g b` (8-bit values) replaces the standard background key colour.
//! - `// TOLERANCE mean=<f> over2=<percent> coverage=<percent> : <reason>` replaces the default
//!   tolerance of the llvmpipe pairs. Keys may be given in any order; a key left out keeps its
//!   default. The reason after the colon is required: a line without one is a failure.
//! - `// LINK -lNAME ...` adds libraries to the Mesa build of the program (read by
//!   `process.rs`; e.g. `// LINK -lGLU`, since Mesa's libGLU is separate from libOSMesa while
//!   gl_lite exports GLU itself).

use crate::metrics::{Tolerance, DEFAULT_BACKGROUND};

/// A tolerance override together with the reason the program gives for it.
#[derive(Clone, Debug, PartialEq)]
pub struct ToleranceOverride {
    pub tolerance: Tolerance,
    pub reason: String,
}

/// Everything the harness reads from one program's comments.
#[derive(Clone, Debug, PartialEq)]
pub struct Directives {
    pub description: String,
    pub background: [u8; 3],
    pub tolerance: Option<ToleranceOverride>,
    /// Malformed directives; each one fails the program.
    pub errors: Vec<String>,
}

/// Reads the directives of a C source text.
pub fn parse(src: &str) -> Directives {
    let mut d = Directives {
        description: String::new(),
        background: DEFAULT_BACKGROUND,
        tolerance: None,
        errors: Vec::new(),
    };
    let mut seen_background = false;
    for (i, line) in src.lines().enumerate() {
        let lineno = i + 1;
        let Some(body) = line.trim_start().strip_prefix("//") else {
            continue;
        };
        let body = body.trim();
        if let Some(rest) = directive(body, "BACKGROUND") {
            if seen_background {
                d.errors
                    .push(format!("line {lineno}: second BACKGROUND line"));
            }
            seen_background = true;
            match parse_background(rest) {
                Ok(rgb) => d.background = rgb,
                Err(e) => d
                    .errors
                    .push(format!("line {lineno}: {e}: `{}`", line.trim())),
            }
        } else if let Some(rest) = directive(body, "TOLERANCE") {
            if d.tolerance.is_some() {
                d.errors
                    .push(format!("line {lineno}: second TOLERANCE line"));
            }
            match parse_tolerance(rest) {
                Ok(t) => d.tolerance = Some(t),
                Err(e) => d
                    .errors
                    .push(format!("line {lineno}: {e}: `{}`", line.trim())),
            }
        }
    }
    d.description = description(src);
    d
}

/// `body` minus the directive keyword when it starts with it as a whole word.
fn directive<'a>(body: &'a str, keyword: &str) -> Option<&'a str> {
    let rest = body.strip_prefix(keyword)?;
    (rest.is_empty() || rest.starts_with(char::is_whitespace)).then_some(rest)
}

fn parse_background(rest: &str) -> Result<[u8; 3], String> {
    let parts: Vec<&str> = rest.split_whitespace().collect();
    if parts.len() != 3 {
        return Err("BACKGROUND needs exactly three 8-bit values".into());
    }
    let mut rgb = [0u8; 3];
    for (slot, p) in rgb.iter_mut().zip(&parts) {
        *slot = p
            .parse()
            .map_err(|_| format!("BACKGROUND value `{p}` is not an integer 0-255"))?;
    }
    Ok(rgb)
}

fn parse_tolerance(rest: &str) -> Result<ToleranceOverride, String> {
    let Some((limits, reason)) = rest.split_once(':') else {
        return Err("TOLERANCE needs a reason after a colon".into());
    };
    let reason = reason.trim();
    if reason.is_empty() {
        return Err("TOLERANCE needs a reason after the colon".into());
    }
    let mut t = Tolerance::LLVMPIPE;
    let mut any = false;
    for item in limits.split_whitespace() {
        let Some((key, value)) = item.split_once('=') else {
            return Err(format!("TOLERANCE item `{item}` is not key=value"));
        };
        let value = value.strip_suffix('%').unwrap_or(value);
        let v: f64 = value
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite() && *v >= 0.0)
            .ok_or_else(|| format!("TOLERANCE value `{item}` is not a non-negative number"))?;
        match key {
            "mean" => t.mean = v,
            "over2" => t.over2_pct = v,
            "coverage" => t.coverage_pct = v,
            _ => {
                return Err(format!(
                    "unknown TOLERANCE key `{key}` (mean, over2, coverage)"
                ))
            }
        }
        any = true;
    }
    if !any {
        return Err("TOLERANCE gives no limits".into());
    }
    Ok(ToleranceOverride {
        tolerance: t,
        reason: reason.to_string(),
    })
}

/// The text of the first comment line that is not a directive, without comment markers.
fn description(src: &str) -> String {
    let mut in_block = false;
    for line in src.lines() {
        let t = line.trim();
        let text = if in_block {
            let (inner, closed) = match t.find("*/") {
                Some(end) => (&t[..end], true),
                None => (t, false),
            };
            in_block = !closed;
            inner.trim_start_matches('*').trim()
        } else if let Some(body) = t.strip_prefix("//") {
            let body = body.trim();
            if directive(body, "BACKGROUND").is_some() || directive(body, "TOLERANCE").is_some() {
                continue;
            }
            body
        } else if let Some(body) = t.strip_prefix("/*") {
            let (inner, closed) = match body.find("*/") {
                Some(end) => (&body[..end], true),
                None => (body, false),
            };
            in_block = !closed;
            inner.trim_start_matches('*').trim()
        } else {
            continue;
        };
        if !text.is_empty() {
            return strip_file_name(text).to_string();
        }
    }
    String::new()
}

/// `text` without a leading `name.c - ` / `name.c: ` (the description, not the file name).
fn strip_file_name(text: &str) -> &str {
    let Some((first, rest)) = text.split_once(char::is_whitespace) else {
        return text;
    };
    if let Some(stem) = first.strip_suffix(".c:") {
        if !stem.is_empty() {
            return rest.trim_start();
        }
    }
    if first.len() > 2 && first.ends_with(".c") {
        for dash in ["- ", "-- ", "— ", "– ", ": "] {
            if let Some(r) = rest.strip_prefix(dash) {
                let r = r.trim_start();
                if !r.is_empty() {
                    return r;
                }
            }
        }
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_without_directives() {
        let d = parse("#include \"common.h\"\nint main(void) { return 0; }\n");
        assert_eq!(d.background, DEFAULT_BACKGROUND);
        assert_eq!(d.tolerance, None);
        assert!(d.errors.is_empty());
        assert_eq!(d.description, "");
    }

    #[test]
    fn reads_description_background_and_tolerance() {
        let src = "// BACKGROUND 0 0 0\n\
                   // Two-sided lighting of a sphere.\n\
                   // TOLERANCE mean=0.8 over2=0.5% coverage=0.1 : specular exponent rounding\n\
                   int main(void) { return 0; }\n";
        let d = parse(src);
        assert!(d.errors.is_empty(), "{:?}", d.errors);
        assert_eq!(d.description, "Two-sided lighting of a sphere.");
        assert_eq!(d.background, [0, 0, 0]);
        let t = d.tolerance.unwrap();
        assert_eq!(
            t.tolerance,
            Tolerance {
                mean: 0.8,
                over2_pct: 0.5,
                coverage_pct: 0.1
            }
        );
        assert_eq!(t.reason, "specular exponent rounding");
    }

    #[test]
    fn missing_keys_keep_defaults() {
        let d = parse("// TOLERANCE over2=1 : dithering\n");
        let t = d.tolerance.unwrap().tolerance;
        assert_eq!(t.mean, Tolerance::LLVMPIPE.mean);
        assert_eq!(t.over2_pct, 1.0);
        assert_eq!(t.coverage_pct, Tolerance::LLVMPIPE.coverage_pct);
    }

    #[test]
    fn tolerance_without_reason_is_an_error() {
        for src in [
            "// TOLERANCE mean=1 over2=1 coverage=1\n",
            "// TOLERANCE mean=1 over2=1 coverage=1 :   \n",
        ] {
            let d = parse(src);
            assert_eq!(d.tolerance, None);
            assert_eq!(d.errors.len(), 1, "{src}");
            assert!(d.errors[0].contains("reason"), "{:?}", d.errors);
        }
    }

    #[test]
    fn malformed_directives_are_errors() {
        for src in [
            "// BACKGROUND 1 2\n",
            "// BACKGROUND 1 2 300\n",
            "// TOLERANCE mean=x : r\n",
            "// TOLERANCE mean=-1 : r\n",
            "// TOLERANCE speed=1 : r\n",
            "// TOLERANCE : r\n",
        ] {
            assert_eq!(parse(src).errors.len(), 1, "{src}");
        }
        // A word that merely starts with the keyword is not a directive.
        assert!(parse("// BACKGROUNDS are cleared first\n")
            .errors
            .is_empty());
    }

    #[test]
    fn description_from_block_comments() {
        assert_eq!(
            parse("/* Spot light cutoff. */\n").description,
            "Spot light cutoff."
        );
        assert_eq!(
            parse("/*\n * Fog, linear mode.\n */\nint x;\n").description,
            "Fog, linear mode."
        );
        assert_eq!(
            parse("#include <stdio.h>\n// after code\n").description,
            "after code"
        );
    }

    #[test]
    fn description_drops_a_leading_file_name() {
        for src in [
            "/* lit_fog.c - linear fog */",
            "// lit_fog.c: linear fog",
            "// lit_fog.c — linear fog",
            "// linear fog",
        ] {
            assert_eq!(parse(src).description, "linear fog", "{src}");
        }
        assert_eq!(parse("// lit_fog.c").description, "lit_fog.c");
        assert_eq!(parse("// x.c -").description, "x.c -");
    }
}
