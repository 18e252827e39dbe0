//! The scene parameters, mirrored from `scenes/params.h` (the C side's one place for them).
//!
//! [`DEFINES`] lists every `#define` of the header with its values; the test
//! `params_h_matches_rust` parses the header and fails on any difference, so the analytic truth
//! and the C programs cannot drift apart. The layouts are described in the header.

/// `glFrustum(left, right, bottom, top, near, far)`.
pub const FRUSTUM: [f64; 6] = [-0.5, 0.5, -0.5, 0.5, 1.0, 20.0];
pub const CLEAR_RGB: [f64; 3] = [0.0, 0.0, 0.0];

/// Scene (a): distance, tilt (degrees), radius.
pub const SPH_GEOM: [f64; 3] = [3.0, -60.0, 1.0];
pub const SPH_SLICES: [f64; 1] = [16.0];
pub const SPH_NLIGHTS: [f64; 1] = [1.0];
#[rustfmt::skip]
pub const SPH_LIGHTS: [f64; 24] = [
    1.2, 1.0, -1.2, 1.0,   0.0, 0.0, 0.0, 1.0,   0.8, 0.8, 0.8, 1.0,   1.0, 1.0, 1.0, 1.0,
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.0, 0.0,
];
#[rustfmt::skip]
pub const SPH_MATERIAL: [f64; 17] = [
    0.2, 0.1, 0.1, 1.0,   0.7, 0.2, 0.2, 1.0,   0.9, 0.9, 0.9, 1.0,   0.0, 0.0, 0.0, 1.0,   80.0,
];
pub const SPH_MODEL: [f64; 6] = [0.2, 0.2, 0.2, 1.0, 1.0, 0.0];

/// Scene (b): distance, tilt (degrees), half extent, quads per side.
pub const PLN_GEOM: [f64; 4] = [3.0, -55.0, 2.0, 2.0];
pub const PLN_NLIGHTS: [f64; 1] = [2.0];
#[rustfmt::skip]
pub const PLN_LIGHTS: [f64; 48] = [
    0.3, 0.5, -2.7, 1.0,   0.0, 0.0, 0.0, 1.0,   0.9, 0.8, 0.6, 1.0,   1.0, 1.0, 1.0, 1.0,
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.0, 0.5,
    -1.0, 1.5, -2.0, 1.0,   0.0, 0.0, 0.0, 1.0,   0.2, 0.4, 0.9, 1.0,   0.5, 0.5, 0.5, 1.0,
    0.2, -1.156, -1.49, 8.0, 25.0,   1.0, 0.0, 0.0,
];
#[rustfmt::skip]
pub const PLN_MATERIAL: [f64; 17] = [
    0.2, 0.2, 0.2, 1.0,   0.6, 0.6, 0.6, 1.0,   0.8, 0.8, 0.8, 1.0,   0.0, 0.0, 0.0, 1.0,   40.0,
];
pub const PLN_MODEL: [f64; 6] = [0.2, 0.2, 0.2, 1.0, 1.0, 0.0];

/// Scene (c): distance, tilt (degrees), radius, slices.
pub const EGT_GEOM: [f64; 4] = [3.0, -30.0, 1.0, 32.0];
pub const EGT_NLIGHTS: [f64; 1] = [8.0];
#[rustfmt::skip]
pub const EGT_LIGHTS: [f64; 192] = [
    0.5, 0.5, 1.0, 0.0,    0.05, 0.05, 0.05, 1.0,  0.3, 0.3, 0.3, 1.0,  0.5, 0.5, 0.5, 1.0,
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.0, 0.0,
    -1.5, 1.0, -1.5, 1.0,  0.05, 0.0, 0.0, 1.0,    0.7, 0.2, 0.1, 1.0,  0.6, 0.3, 0.3, 1.0,
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.3, 0.0,
    1.5, -1.0, -1.0, 1.0,  0.0, 0.05, 0.0, 1.0,    0.1, 0.7, 0.2, 1.0,  0.3, 0.6, 0.3, 1.0,
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.0, 0.2,
    0.0, 2.0, -1.0, 1.0,   0.0, 0.0, 0.05, 1.0,    0.2, 0.3, 0.9, 1.0,  0.4, 0.4, 0.9, 1.0,
    0.0, -1.0, -1.0, 4.0, 30.0,   1.0, 0.0, 0.0,
    -1.0, 0.0, 0.3, 0.0,   0.0, 0.0, 0.0, 1.0,     0.3, 0.3, 0.0, 1.0,  0.2, 0.2, 0.0, 1.0,
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 1.0,    0.0, 0.0, 0.0, 1.0,     0.1, 0.1, 0.1, 1.0,  0.4, 0.4, 0.4, 1.0,
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.0, 0.0,
    2.0, 2.0, -3.0, 1.0,   0.0, 0.0, 0.0, 1.0,     0.6, 0.1, 0.6, 1.0,  0.6, 0.2, 0.6, 1.0,
    -2.0, -2.0, 0.0, 2.0, 45.0,   1.0, 0.0, 0.0,
    0.0, -2.0, -2.0, 1.0,  0.0, 0.03, 0.03, 1.0,   0.1, 0.5, 0.5, 1.0,  0.2, 0.5, 0.5, 1.0,
    0.0, 0.0, -1.0, 0.0, 180.0,   0.5, 0.2, 0.1,
];
#[rustfmt::skip]
pub const EGT_MATERIAL: [f64; 17] = [
    0.3, 0.3, 0.3, 1.0,   0.6, 0.6, 0.6, 1.0,   0.7, 0.7, 0.7, 1.0,   0.05, 0.0, 0.05, 1.0,   30.0,
];
pub const EGT_MODEL: [f64; 6] = [0.1, 0.1, 0.1, 1.0, 1.0, 1.0];

/// Every `#define` of `scenes/params.h` (except the include guard) with its values.
pub const DEFINES: &[(&str, &[f64])] = &[
    ("FRUSTUM", &FRUSTUM),
    ("CLEAR_RGB", &CLEAR_RGB),
    ("SPH_GEOM", &SPH_GEOM),
    ("SPH_SLICES", &SPH_SLICES),
    ("SPH_NLIGHTS", &SPH_NLIGHTS),
    ("SPH_LIGHTS", &SPH_LIGHTS),
    ("SPH_MATERIAL", &SPH_MATERIAL),
    ("SPH_MODEL", &SPH_MODEL),
    ("PLN_GEOM", &PLN_GEOM),
    ("PLN_NLIGHTS", &PLN_NLIGHTS),
    ("PLN_LIGHTS", &PLN_LIGHTS),
    ("PLN_MATERIAL", &PLN_MATERIAL),
    ("PLN_MODEL", &PLN_MODEL),
    ("EGT_GEOM", &EGT_GEOM),
    ("EGT_NLIGHTS", &EGT_NLIGHTS),
    ("EGT_LIGHTS", &EGT_LIGHTS),
    ("EGT_MATERIAL", &EGT_MATERIAL),
    ("EGT_MODEL", &EGT_MODEL),
];

/// Parses the `#define NAME v, v, ...` lines of a C header (backslash continuations joined,
/// `/* */` comments dropped, an `f` suffix allowed). Lines whose value is empty (include guards)
/// are skipped; a value that is not a number is an error naming the define.
pub fn parse_defines(header: &str) -> Result<Vec<(String, Vec<f64>)>, String> {
    let mut text = String::new();
    let mut rest = header;
    while let Some(start) = rest.find("/*") {
        text.push_str(&rest[..start]);
        rest = match rest[start..].find("*/") {
            Some(end) => &rest[start + end + 2..],
            None => return Err("unterminated comment".into()),
        };
    }
    text.push_str(rest);
    let joined = text.replace("\\\n", " ");
    let mut out = Vec::new();
    for line in joined.lines() {
        let Some(body) = line.trim().strip_prefix("#define") else {
            continue;
        };
        let mut words = body.trim().splitn(2, char::is_whitespace);
        let name = words.next().unwrap_or("").to_string();
        let value = words.next().unwrap_or("").trim();
        if value.is_empty() {
            continue;
        }
        let nums = value
            .split(',')
            .map(|v| {
                let v = v.trim();
                v.strip_suffix('f')
                    .unwrap_or(v)
                    .parse::<f64>()
                    .map_err(|e| format!("{name}: {v:?}: {e}"))
            })
            .collect::<Result<Vec<_>, _>>()?;
        out.push((name, nums));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn params_h_matches_rust() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/params.h");
        let header = std::fs::read_to_string(path).expect("read scenes/params.h");
        let c = parse_defines(&header).expect("parse params.h");
        for (name, values) in &c {
            let rust = DEFINES
                .iter()
                .find(|(n, _)| n == name)
                .unwrap_or_else(|| panic!("{name} is in params.h but not in params.rs DEFINES"));
            assert_eq!(
                &values[..],
                rust.1,
                "{name} differs between params.h and params.rs"
            );
        }
        for (name, _) in DEFINES {
            assert!(
                c.iter().any(|(n, _)| n == name),
                "{name} is in params.rs but not in params.h"
            );
        }
    }

    #[test]
    fn parser_handles_continuations_and_rejects_garbage() {
        let h = "#define A 1.0f, -2 /* c */ \\\n , 3e1\n#ifndef G\n#define G\n";
        assert_eq!(
            parse_defines(h).unwrap(),
            vec![("A".to_string(), vec![1.0, -2.0, 30.0])]
        );
        assert!(parse_defines("#define B 1, x\n").is_err());
        assert!(parse_defines("/* open").is_err());
    }
}
