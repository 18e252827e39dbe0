//! Reading the binary PPM (P6) images the scene programs write, and writing PNGs for viewing.

use std::path::Path;

/// An 8-bit RGB image, top row first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rgb {
    pub width: usize,
    pub height: usize,
    pub data: Vec<u8>,
}

/// Parses a P6 PPM with maxval 255 (comments after `#` allowed in the header).
pub fn parse(bytes: &[u8]) -> Result<Rgb, String> {
    let mut fields = Vec::new();
    let mut i = 0;
    while fields.len() < 4 {
        while i < bytes.len() && bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        if i < bytes.len() && bytes[i] == b'#' {
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        let start = i;
        while i < bytes.len() && !bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        if start == i {
            return Err("truncated PPM header".into());
        }
        fields.push(String::from_utf8_lossy(&bytes[start..i]).into_owned());
    }
    if fields[0] != "P6" {
        return Err(format!("not a binary PPM (magic {:?})", fields[0]));
    }
    let num = |s: &str| {
        s.parse::<usize>()
            .map_err(|e| format!("PPM header {s:?}: {e}"))
    };
    let (width, height, maxval) = (num(&fields[1])?, num(&fields[2])?, num(&fields[3])?);
    if maxval != 255 || width == 0 || height == 0 || width > 16384 || height > 16384 {
        return Err(format!("unsupported PPM {width}x{height} maxval {maxval}"));
    }
    // Exactly one whitespace byte separates the header from the pixels.
    let body = bytes.get(i + 1..).unwrap_or(&[]);
    let n = width * height * 3;
    if body.len() < n {
        return Err(format!("PPM pixel data short: {} of {n} bytes", body.len()));
    }
    Ok(Rgb {
        width,
        height,
        data: body[..n].to_vec(),
    })
}

pub fn read(path: &Path) -> Result<Rgb, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    parse(&bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// Saves an RGB image (top row first) as PNG.
pub fn save_png(path: &Path, width: usize, height: usize, rgb: &[u8]) -> Result<(), String> {
    let img = image::RgbImage::from_raw(width as u32, height as u32, rgb.to_vec())
        .ok_or("image size mismatch")?;
    img.save(path)
        .map_err(|e| format!("{}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_p6_and_rejects_bad_input() {
        let mut f = b"P6\n# made by hand\n2 1\n255\n".to_vec();
        f.extend_from_slice(&[1, 2, 3, 4, 5, 6]);
        let img = parse(&f).unwrap();
        assert_eq!((img.width, img.height), (2, 1));
        assert_eq!(img.data, vec![1, 2, 3, 4, 5, 6]);
        assert!(parse(b"P3\n1 1\n255\n1 2 3").is_err());
        assert!(parse(b"P6\n2 2\n255\n\x01\x02").is_err());
        assert!(parse(b"P6\n1 1\n65535\n\0\0\0\0\0\0").is_err());
        assert!(parse(b"P6\n1").is_err());
        assert!(parse(b"").is_err());
    }
}
