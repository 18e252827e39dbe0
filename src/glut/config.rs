//! The environment that steers a headless GLUT run (documented in README):
//!
//! - `GL_LITE_OUTPUT`: PNG path. A printf-style frame-number pattern (`%d`, `%04d`, ...)
//!   writes every frame (frames are numbered from 1); a plain path writes the last frame.
//!   Default [`DEFAULT_OUTPUT`] in the current directory.
//! - `GL_LITE_FRAMES`: frames to run before exiting with status 0 (default 1).
//! - `GL_LITE_KEYS`: keys delivered to the keyboard callback before the first frame; `<UP>`,
//!   `<DOWN>`, `<LEFT>`, `<RIGHT>`, `<F1>`..`<F12>`, `<PAGE_UP>`, `<PAGE_DOWN>`, `<HOME>`,
//!   `<END>`, `<INSERT>` go to the special-key callback, and `<ESC>`, `<ENTER>`, `<TAB>`,
//!   `<SPACE>`, `<BACKSPACE>`, `<DEL>`, `<LT>` stand for those ASCII keys.
//! - `GL_LITE_SIZE`: `WxH` overriding the size of every window created.

pub const DEFAULT_OUTPUT: &str = "gl_lite_out.png";

/// A key press to deliver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    /// To the keyboard callback.
    Ascii(u8),
    /// To the special callback (GLUT_KEY_* code).
    Special(i32),
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Config {
    pub output: String,
    pub frames: u32,
    pub keys: Vec<Key>,
    pub size: Option<(i32, i32)>,
}

impl Config {
    /// Builds the configuration from the four variables' values (`None` when unset).
    /// Unparsable values fall back to the defaults with a warning on stderr.
    pub fn from_values(
        output: Option<&str>,
        frames: Option<&str>,
        keys: Option<&str>,
        size: Option<&str>,
    ) -> Config {
        let output = match output {
            Some(o) if !o.is_empty() => o.to_string(),
            _ => DEFAULT_OUTPUT.to_string(),
        };
        let frames = match frames.map(|f| f.trim().parse::<u32>()) {
            None => 1,
            Some(Ok(n)) if n >= 1 => n,
            Some(_) => {
                eprintln!("gl_lite: GL_LITE_FRAMES must be a positive integer; using 1");
                1
            }
        };
        let size = size.and_then(|s| {
            let p = parse_size(s);
            if p.is_none() {
                eprintln!("gl_lite: GL_LITE_SIZE must look like 640x480; ignored");
            }
            p
        });
        Config {
            output,
            frames,
            keys: keys.map(parse_keys).unwrap_or_default(),
            size,
        }
    }

    /// Reads the process environment.
    pub fn from_env() -> Config {
        let get = |k: &str| std::env::var(k).ok();
        let (o, f, k, s) = (
            get("GL_LITE_OUTPUT"),
            get("GL_LITE_FRAMES"),
            get("GL_LITE_KEYS"),
            get("GL_LITE_SIZE"),
        );
        Config::from_values(o.as_deref(), f.as_deref(), k.as_deref(), s.as_deref())
    }

    /// Whether every frame is written (the output names a frame-number pattern).
    pub fn per_frame(&self) -> bool {
        find_pattern(&self.output).is_some()
    }

    /// The file for `frame` (1-based).
    pub fn frame_path(&self, frame: u32) -> String {
        match find_pattern(&self.output) {
            Some((start, end, zero, width)) => {
                let num = if zero {
                    format!("{frame:0width$}")
                } else {
                    format!("{frame:width$}")
                };
                format!("{}{}{}", &self.output[..start], num, &self.output[end..])
            }
            None => self.output.clone(),
        }
    }
}

/// `WxH` with both positive.
pub fn parse_size(s: &str) -> Option<(i32, i32)> {
    let (w, h) = s.trim().split_once(['x', 'X'])?;
    let (w, h) = (w.trim().parse::<i32>().ok()?, h.trim().parse::<i32>().ok()?);
    (w > 0 && h > 0 && w <= 16384 && h <= 16384).then_some((w, h))
}

/// The first `%[0][width]d` in `s`: (start, end, zero-padded, width).
fn find_pattern(s: &str) -> Option<(usize, usize, bool, usize)> {
    let b = s.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let mut j = i + 1;
            let zero = j < b.len() && b[j] == b'0';
            if zero {
                j += 1;
            }
            let ws = j;
            while j < b.len() && b[j].is_ascii_digit() {
                j += 1;
            }
            if j < b.len() && b[j] == b'd' {
                let width = s[ws..j].parse::<usize>().unwrap_or(0).min(32);
                return Some((i, j + 1, zero, width));
            }
        }
        i += 1;
    }
    None
}

const NAMED: &[(&str, Key)] = &[
    ("F1", Key::Special(1)),
    ("F2", Key::Special(2)),
    ("F3", Key::Special(3)),
    ("F4", Key::Special(4)),
    ("F5", Key::Special(5)),
    ("F6", Key::Special(6)),
    ("F7", Key::Special(7)),
    ("F8", Key::Special(8)),
    ("F9", Key::Special(9)),
    ("F10", Key::Special(10)),
    ("F11", Key::Special(11)),
    ("F12", Key::Special(12)),
    ("LEFT", Key::Special(0x64)),
    ("UP", Key::Special(0x65)),
    ("RIGHT", Key::Special(0x66)),
    ("DOWN", Key::Special(0x67)),
    ("PAGE_UP", Key::Special(0x68)),
    ("PAGE_DOWN", Key::Special(0x69)),
    ("HOME", Key::Special(0x6A)),
    ("END", Key::Special(0x6B)),
    ("INSERT", Key::Special(0x6C)),
    ("ESC", Key::Ascii(27)),
    ("ENTER", Key::Ascii(13)),
    ("TAB", Key::Ascii(9)),
    ("SPACE", Key::Ascii(b' ')),
    ("BACKSPACE", Key::Ascii(8)),
    ("DEL", Key::Ascii(127)),
    ("LT", Key::Ascii(b'<')),
];

/// Splits a GL_LITE_KEYS value into key presses (see the module documentation).
pub fn parse_keys(s: &str) -> Vec<Key> {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'<' {
            if let Some(len) = s[i + 1..].find('>') {
                let name = &s[i + 1..i + 1 + len];
                if let Some((_, k)) = NAMED.iter().find(|(n, _)| n.eq_ignore_ascii_case(name)) {
                    out.push(*k);
                    i += len + 2;
                    continue;
                }
            }
        }
        out.push(Key::Ascii(b[i]));
        i += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults() {
        let c = Config::from_values(None, None, None, None);
        assert_eq!(c.output, "gl_lite_out.png");
        assert_eq!(c.frames, 1);
        assert!(c.keys.is_empty());
        assert_eq!(c.size, None);
        assert!(!c.per_frame());
        assert_eq!(c.frame_path(3), "gl_lite_out.png");
    }

    #[test]
    fn patterns() {
        let c = Config::from_values(Some("out/f%04d.png"), Some("12"), None, Some("640x480"));
        assert!(c.per_frame());
        assert_eq!(c.frame_path(7), "out/f0007.png");
        assert_eq!(c.frames, 12);
        assert_eq!(c.size, Some((640, 480)));
        let c = Config::from_values(Some("a%d_b.png"), None, None, None);
        assert_eq!(c.frame_path(12), "a12_b.png");
        let c = Config::from_values(Some("100%.png"), None, None, None);
        assert!(!c.per_frame());
    }

    #[test]
    fn bad_values_fall_back() {
        let c = Config::from_values(Some(""), Some("zero"), None, Some("big"));
        assert_eq!(c.output, DEFAULT_OUTPUT);
        assert_eq!(c.frames, 1);
        assert_eq!(c.size, None);
        assert_eq!(parse_size("0x5"), None);
        assert_eq!(parse_size(" 32 X 16 "), Some((32, 16)));
    }

    #[test]
    fn keys() {
        assert_eq!(
            parse_keys("a<UP>b<f2><esc><x>"),
            vec![
                Key::Ascii(b'a'),
                Key::Special(0x65),
                Key::Ascii(b'b'),
                Key::Special(2),
                Key::Ascii(27),
                Key::Ascii(b'<'),
                Key::Ascii(b'x'),
                Key::Ascii(b'>'),
            ]
        );
    }
}
