//! Texture image formats and the conversion of client pixels into texel arrays
//! (OpenGL 1.5, sections 3.6.4 "Unpacking", "Conversion to RGB" and 3.8.1
//! "Texture Image Specification", table 3.15).
//!
//! Texels are stored per level as RGBA already expanded to the texture source
//! colour of table 3.23 (a `LUMINANCE` texel is `(L, L, L, 1)`), quantized to the
//! precision Mesa 22.3 (llvmpipe) stores the internal format with: 4 bits per
//! channel for `GL_RGBA4`, 5 for `GL_RGB5`, 16 for `GL_RGBA16`, and so on. Values
//! of at most 8 bits are kept as 8-bit numbers with bit replication (how the
//! sampler widens a 4-bit value: `0xA` is `0xAA`); wider ones also keep their
//! exact value for the floating-point sampling path.

use crate::core::context::PixelStore;

/// Base internal formats (table 3.15).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
}

impl BaseFormat {
    /// The RGBA channels the format has (table 3.15; luminance and intensity count as red).
    pub fn has_channel(self, c: usize) -> bool {
        match self {
            BaseFormat::Alpha => c == 3,
            BaseFormat::Luminance | BaseFormat::Intensity => c == 0,
            BaseFormat::LuminanceAlpha => c == 0 || c == 3,
            BaseFormat::Rgb => c < 3,
            BaseFormat::Rgba => true,
        }
    }

    /// Expands the selected components `v` (red holds luminance or intensity) to
    /// the texture source colour of table 3.23; `one` is the value of 1.
    pub fn expand<T: Copy>(self, v: [T; 4], zero: T, one: T) -> [T; 4] {
        match self {
            BaseFormat::Alpha => [zero, zero, zero, v[3]],
            BaseFormat::Luminance => [v[0], v[0], v[0], one],
            BaseFormat::LuminanceAlpha => [v[0], v[0], v[0], v[3]],
            BaseFormat::Intensity => [v[0]; 4],
            BaseFormat::Rgb => [v[0], v[1], v[2], one],
            BaseFormat::Rgba => v,
        }
    }
}

/// A texture internal format: its base format, the bits stored per base
/// component and the `internalformat` value the application gave (returned by
/// `GL_TEXTURE_INTERNAL_FORMAT` and compared for mipmap completeness).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TexFormat {
    pub base: BaseFormat,
    /// Bits of the red (or luminance, intensity), green, blue and alpha components; 0 when absent.
    pub bits: [u8; 4],
    pub requested: i32,
}

impl TexFormat {
    /// A format with `bits` per present component (the others are set to 0).
    pub fn new(base: BaseFormat, bits: [u8; 4], requested: i32) -> Self {
        let mut b = bits;
        for (c, v) in b.iter_mut().enumerate() {
            if !base.has_channel(c) {
                *v = 0;
            }
        }
        TexFormat {
            base,
            bits: b,
            requested,
        }
    }

    /// Bits of each expanded RGBA channel (constant 0 and 1 channels count as 8).
    pub fn expanded_bits(&self) -> [u8; 4] {
        let b = self.bits;
        let e = self.base.expand(b, 8, 8);
        // Alpha textures: red, green and blue are the constant 0.
        if self.base == BaseFormat::Alpha {
            return [8, 8, 8, e[3]];
        }
        e
    }

    /// Whether every channel fits 8 bits (llvmpipe's 8-bit fixed-point sampling applies).
    pub fn fits8(&self) -> bool {
        self.bits.iter().all(|&b| b <= 8)
    }
}

/// Client pixel formats of `glTexImage` (table 3.6, without colour index and depth).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelFormat {
    Red,
    Green,
    Blue,
    Alpha,
    Rgb,
    Rgba,
    Bgr,
    Bgra,
    Luminance,
    LuminanceAlpha,
}

impl PixelFormat {
    pub fn components(self) -> usize {
        match self {
            PixelFormat::Red
            | PixelFormat::Green
            | PixelFormat::Blue
            | PixelFormat::Alpha
            | PixelFormat::Luminance => 1,
            PixelFormat::LuminanceAlpha => 2,
            PixelFormat::Rgb | PixelFormat::Bgr => 3,
            PixelFormat::Rgba | PixelFormat::Bgra => 4,
        }
    }

    /// "Conversion to RGB" (section 3.6.4): the RGBA value of one group.
    pub fn to_rgba<T: Copy>(self, g: &[T], zero: T, one: T) -> [T; 4] {
        match self {
            PixelFormat::Red => [g[0], zero, zero, one],
            PixelFormat::Green => [zero, g[0], zero, one],
            PixelFormat::Blue => [zero, zero, g[0], one],
            PixelFormat::Alpha => [zero, zero, zero, g[0]],
            PixelFormat::Luminance => [g[0], g[0], g[0], one],
            PixelFormat::LuminanceAlpha => [g[0], g[0], g[0], g[1]],
            PixelFormat::Rgb => [g[0], g[1], g[2], one],
            PixelFormat::Bgr => [g[2], g[1], g[0], one],
            PixelFormat::Rgba => [g[0], g[1], g[2], g[3]],
            PixelFormat::Bgra => [g[2], g[1], g[0], g[3]],
        }
    }
}

/// Client component types (table 3.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelType {
    U8,
    I8,
    U16,
    I16,
    U32,
    I32,
    F32,
    /// One of the packed types of OpenGL 1.2 (`GL_UNSIGNED_SHORT_5_6_5`, ...).
    Packed(Packed),
}

impl PixelType {
    /// Bytes of one element (the whole pixel for packed types).
    pub fn size(self) -> usize {
        match self {
            PixelType::U8 | PixelType::I8 => 1,
            PixelType::U16 | PixelType::I16 => 2,
            PixelType::U32 | PixelType::I32 | PixelType::F32 => 4,
            PixelType::Packed(p) => p.bytes as usize,
        }
    }
}

/// A packed pixel type (section 3.6.4, table 3.8): one 1-, 2- or 4-byte element
/// per pixel holding the components in bit fields of the given widths, the first
/// component in the most significant bits (or the least significant for `_REV` types).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Packed {
    pub bytes: u8,
    /// Field widths in component order; 3 fields for RGB-only types, 4 otherwise.
    pub fields: [u8; 4],
    pub components: u8,
    pub rev: bool,
}

impl Packed {
    /// The components of one element `v`, each in [0, 1].
    fn unpack(&self, v: u32) -> [f32; 4] {
        let n = self.components as usize;
        let total = self.bytes as u32 * 8;
        let mut out = [0.0; 4];
        let mut used = 0u32;
        for (k, o) in out.iter_mut().enumerate().take(n) {
            let bits = self.fields[k] as u32;
            let shift = if self.rev { used } else { total - used - bits };
            used += bits;
            let max = (1u64 << bits) - 1;
            *o = ((v >> shift) as u64 & max) as f32 / max as f32;
        }
        out
    }
}

/// Where an image's pixels are in client memory (section 3.6.4 "Unpacking").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientLayout {
    /// Byte offset of the first group.
    pub start: usize,
    /// Bytes from one row to the next.
    pub row_stride: usize,
    /// Bytes per group (pixel).
    pub group: usize,
    /// Bytes read in total (from the start of the buffer).
    pub len: usize,
}

/// The client memory a `width` x `height` image occupies under the unpack (or
/// pack) state `store` (section 3.6.4), or `None` when it could not fit in any
/// address space (more than `isize::MAX` bytes): huge row lengths and skips
/// must not wrap around into a small, wrong layout.
pub fn client_layout(
    width: usize,
    height: usize,
    format: PixelFormat,
    ty: PixelType,
    store: &PixelStore,
) -> Option<ClientLayout> {
    let size = ty.size();
    let group = match ty {
        PixelType::Packed(_) => size,
        _ => format.components().checked_mul(size)?,
    };
    let row_pixels = if store.row_length > 0 {
        store.row_length as usize
    } else {
        width
    };
    let align = store.alignment.max(1) as usize;
    let row_bytes = row_pixels.checked_mul(group)?;
    let row_stride = if size >= align {
        row_bytes
    } else {
        row_bytes.div_ceil(align).checked_mul(align)?
    };
    let start = (store.skip_rows.max(0) as usize)
        .checked_mul(row_stride)?
        .checked_add((store.skip_pixels.max(0) as usize).checked_mul(group)?)?;
    let len = if width == 0 || height == 0 {
        0
    } else {
        (height - 1)
            .checked_mul(row_stride)?
            .checked_add(width.checked_mul(group)?)?
            .checked_add(start)?
    };
    (len <= isize::MAX as usize).then_some(ClientLayout {
        start,
        row_stride,
        group,
        len,
    })
}

/// RGBA client pixels after unpacking and conversion to RGB(A), bottom row first:
/// exact 8-bit values for `GL_UNSIGNED_BYTE` data, floats in [0, 1] otherwise.
#[derive(Clone, Debug, PartialEq)]
pub enum Pixels {
    U8(Vec<[u8; 4]>),
    F32(Vec<[f32; 4]>),
}

/// An image ready to become (part of) a texture level.
#[derive(Clone, Debug, PartialEq)]
pub struct ClientImage {
    pub width: usize,
    pub height: usize,
    pub pixels: Pixels,
}

impl ClientImage {
    /// An image of zeros (`glTexImage` with a null pointer: the contents are undefined).
    pub fn zeroed(width: usize, height: usize) -> Self {
        ClientImage {
            width,
            height,
            pixels: Pixels::U8(vec![[0, 0, 0, 0]; width * height]),
        }
    }

    /// An image from RGBA8 pixels (the framebuffer, for `glCopyTexImage`).
    pub fn from_rgba8(width: usize, height: usize, px: Vec<[u8; 4]>) -> Self {
        debug_assert_eq!(px.len(), width * height);
        ClientImage {
            width,
            height,
            pixels: Pixels::U8(px),
        }
    }

    /// The sub-image of `self` starting at (`x`, `y`) of the given size (used to strip borders).
    pub fn crop(&self, x: usize, y: usize, width: usize, height: usize) -> ClientImage {
        fn pick<T: Copy>(v: &[T], w: usize, x: usize, y: usize, cw: usize, ch: usize) -> Vec<T> {
            let mut out = Vec::with_capacity(cw * ch);
            for j in 0..ch {
                let row = (y + j) * w + x;
                out.extend_from_slice(&v[row..row + cw]);
            }
            out
        }
        let pixels = match &self.pixels {
            Pixels::U8(v) => Pixels::U8(pick(v, self.width, x, y, width, height)),
            Pixels::F32(v) => Pixels::F32(pick(v, self.width, x, y, width, height)),
        };
        ClientImage {
            width,
            height,
            pixels,
        }
    }
}

fn read_u16(b: &[u8], swap: bool) -> u16 {
    let v = u16::from_ne_bytes([b[0], b[1]]);
    if swap {
        v.swap_bytes()
    } else {
        v
    }
}

fn read_u32(b: &[u8], swap: bool) -> u32 {
    let v = u32::from_ne_bytes([b[0], b[1], b[2], b[3]]);
    if swap {
        v.swap_bytes()
    } else {
        v
    }
}

/// One component as a float in [0, 1] (table 2.9 for integers; floats are clamped).
fn component(b: &[u8], ty: PixelType, swap: bool) -> f32 {
    let v = match ty {
        PixelType::U8 => b[0] as f32 / 255.0,
        PixelType::I8 => (2.0 * (b[0] as i8) as f32 + 1.0) / 255.0,
        PixelType::U16 => read_u16(b, swap) as f32 / 65535.0,
        PixelType::I16 => (2.0 * (read_u16(b, swap) as i16) as f32 + 1.0) / 65535.0,
        PixelType::U32 => (read_u32(b, swap) as f64 / 4294967295.0) as f32,
        PixelType::I32 => ((2.0 * (read_u32(b, swap) as i32) as f64 + 1.0) / 4294967295.0) as f32,
        PixelType::F32 => f32::from_bits(read_u32(b, swap)),
        PixelType::Packed(_) => unreachable!("packed types are unpacked whole"),
    };
    if v.is_nan() {
        0.0
    } else {
        v.clamp(0.0, 1.0)
    }
}

/// Unpacks a `width` x `height` image from client memory `src` (which must hold
/// [`client_layout`]`(..).len` bytes) and converts it to RGBA.
pub fn unpack(
    src: &[u8],
    width: usize,
    height: usize,
    format: PixelFormat,
    ty: PixelType,
    store: &PixelStore,
) -> ClientImage {
    // Callers pass `src` of the layout's length, so the layout exists; an
    // impossible one unpacks to nothing rather than panicking.
    let Some(l) = client_layout(width, height, format, ty, store) else {
        return ClientImage::zeroed(0, 0);
    };
    let n = format.components();
    let size = ty.size();
    let pixels = if ty == PixelType::U8 {
        let mut out = Vec::with_capacity(width * height);
        for j in 0..height {
            let row = l.start + j * l.row_stride;
            for i in 0..width {
                let g = &src[row + i * l.group..row + (i + 1) * l.group];
                out.push(format.to_rgba(g, 0u8, 255u8));
            }
        }
        Pixels::U8(out)
    } else {
        let mut out = Vec::with_capacity(width * height);
        let mut g = [0f32; 4];
        for j in 0..height {
            let row = l.start + j * l.row_stride;
            for i in 0..width {
                let at = row + i * l.group;
                if let PixelType::Packed(p) = ty {
                    let b = &src[at..at + size];
                    let v = match size {
                        1 => b[0] as u32,
                        2 => read_u16(b, store.swap_bytes) as u32,
                        _ => read_u32(b, store.swap_bytes),
                    };
                    let c = p.unpack(v);
                    out.push(format.to_rgba(&c[..n], 0.0, 1.0));
                    continue;
                }
                for (k, v) in g.iter_mut().enumerate().take(n) {
                    *v = component(
                        &src[at + k * size..at + (k + 1) * size],
                        ty,
                        store.swap_bytes,
                    );
                }
                out.push(format.to_rgba(&g[..n], 0.0, 1.0));
            }
        }
        Pixels::F32(out)
    };
    ClientImage {
        width,
        height,
        pixels,
    }
}

/// The largest value of an `n`-bit unsigned normalized number.
pub(crate) fn max_of(bits: u8) -> u32 {
    (1u32 << bits) - 1
}

/// An 8-bit value to `bits` bits as Mesa's texture store rounds it: `(x * max + 127) / 255`.
fn quantize_u8(x: u8, bits: u8) -> u32 {
    if bits == 8 {
        return x as u32;
    }
    (x as u32 * max_of(bits) + 127) / 255
}

/// A float in [0, 1] to `bits` bits, rounding to nearest even (`lrintf(x * max)`).
fn quantize_f32(x: f32, bits: u8) -> u32 {
    (x.clamp(0.0, 1.0) * max_of(bits) as f32).round_ties_even() as u32
}

/// Widens an `n`-bit value to 8 bits by bit replication (`n` <= 8).
pub(crate) fn replicate8(q: u32, bits: u8) -> u8 {
    match bits {
        0 => 0,
        8 => q as u8,
        _ => {
            let mut v = 0u32;
            let mut total = 0u32;
            while total < 8 {
                v = (v << bits) | q;
                total += bits as u32;
            }
            (v >> (total - 8)) as u8
        }
    }
}

/// One texture level: `width` x `height` texels, bottom row first.
#[derive(Clone, Debug, PartialEq)]
pub struct TexImage {
    pub width: usize,
    pub height: usize,
    pub format: TexFormat,
    /// Expanded RGBA texels as 8-bit values (wider channels rounded to 8 bits).
    pub rgba8: Vec<[u8; 4]>,
    /// The exact quantized values when a channel has more than 8 bits; empty otherwise.
    pub hi: Vec<[u16; 4]>,
}

impl TexImage {
    /// A level of `format` holding `img` converted to the internal format (table 3.15).
    pub fn new(format: TexFormat, img: &ClientImage) -> Self {
        let n = img.width * img.height;
        let mut t = TexImage {
            width: img.width,
            height: img.height,
            format,
            rgba8: vec![[0; 4]; n],
            hi: if format.fits8() {
                Vec::new()
            } else {
                vec![[0; 4]; n]
            },
        };
        t.store(0, 0, img);
        t
    }

    /// Replaces the texels of the rectangle at (`x`, `y`) with `img` (`glTexSubImage`);
    /// the caller has checked the rectangle lies inside the level.
    pub fn store(&mut self, x: usize, y: usize, img: &ClientImage) {
        let bits = self.format.expanded_bits();
        let base = self.format.base;
        let w = img.width;
        for j in 0..img.height {
            for i in 0..w {
                let src = j * w + i;
                let dst = (y + j) * self.width + x + i;
                // Quantized values of the selected components (table 3.15), then expanded.
                let q: [u32; 4] = match &img.pixels {
                    Pixels::U8(p) => {
                        let v = base.expand(p[src], 0, 255);
                        std::array::from_fn(|c| quantize_u8(v[c], bits[c]))
                    }
                    Pixels::F32(p) => {
                        let v = base.expand(p[src], 0.0, 1.0);
                        std::array::from_fn(|c| quantize_f32(v[c], bits[c]))
                    }
                };
                self.set_quantized(dst, q, bits);
            }
        }
    }

    fn set_quantized(&mut self, dst: usize, q: [u32; 4], bits: [u8; 4]) {
        let mut px = [0u8; 4];
        for c in 0..4 {
            px[c] = if bits[c] <= 8 {
                replicate8(q[c], bits[c])
            } else {
                // Nearest 8-bit value, for 8-bit readback.
                ((q[c] as u64 * 255 + max_of(bits[c]) as u64 / 2) / max_of(bits[c]) as u64) as u8
            };
        }
        self.rgba8[dst] = px;
        if !self.hi.is_empty() {
            self.hi[dst] = q.map(|v| v as u16);
        }
    }

    /// The quantized value of channel `c` of texel `idx`.
    #[inline]
    pub fn quantized(&self, idx: usize, c: usize, bits: u8) -> u32 {
        if bits > 8 {
            self.hi[idx][c] as u32
        } else {
            (self.rgba8[idx][c] >> (8 - bits)) as u32
        }
    }

    /// The texel at (`i`, `j`) as the base format's components (table 6.1 order:
    /// luminance and intensity in red, absent components 0, absent alpha 1), for `glGetTexImage`.
    pub fn components_f32(&self, i: usize, j: usize) -> [f32; 4] {
        let idx = j * self.width + i;
        let bits = self.format.expanded_bits();
        let base = self.format.base;
        let mut v = [0.0, 0.0, 0.0, 1.0];
        for (c, out) in v.iter_mut().enumerate() {
            if base.has_channel(c) {
                *out = self.quantized(idx, c, bits[c]) as f32 / max_of(bits[c]) as f32;
            }
        }
        v
    }
}
