//! Mipmap construction as Mesa's libGLU does it for `gluBuild2DMipmaps`
//! (libGLU `mipmap.c`; the GLU 1.3 specification, section 3.1).
//!
//! The image is processed in the client's format (one value per component):
//! a size that is not a power of two is first rescaled to the nearest power of two
//! (libGLU's `nearestPower`: a value whose two leading bits are `11` rounds up,
//! others round down), with the area-weighted box filter of `gluScaleImage`
//! computed in single precision and truncated; then each level is the previous
//! one halved by a 2x2 box filter, `(a + b + c + d + 2) / 4` for bytes, or a
//! 2-tap `(a + b) / 2` once one side is 1. Floats use the same filters without
//! rounding.

use super::object::MAX_TEXTURE_SIZE;

/// A component type the GLU filters work on.
pub trait GluComponent: Copy + Default {
    fn to_f32(self) -> f32;
    /// The result of the scaling box filter: `total / area` converted like C does.
    fn from_box(total: f32, area: f32) -> Self;
    fn avg4(a: Self, b: Self, c: Self, d: Self) -> Self;
    fn avg2(a: Self, b: Self) -> Self;
}

impl GluComponent for u8 {
    fn to_f32(self) -> f32 {
        self as f32
    }
    fn from_box(total: f32, area: f32) -> Self {
        // C's float to GLubyte conversion: truncation (via int on x86-64).
        (total / area) as i32 as u8
    }
    fn avg4(a: Self, b: Self, c: Self, d: Self) -> Self {
        ((a as u32 + b as u32 + c as u32 + d as u32 + 2) / 4) as u8
    }
    fn avg2(a: Self, b: Self) -> Self {
        ((a as u32 + b as u32) / 2) as u8
    }
}

impl GluComponent for f32 {
    fn to_f32(self) -> f32 {
        self
    }
    fn from_box(total: f32, area: f32) -> Self {
        total / area
    }
    fn avg4(a: Self, b: Self, c: Self, d: Self) -> Self {
        (a + b + c + d) / 4.0
    }
    fn avg2(a: Self, b: Self) -> Self {
        (a + b) / 2.0
    }
}

/// An image as GLU processes it: `components` values per pixel, rows tightly packed,
/// first row first (the bottom row in GL's convention).
#[derive(Clone, Debug, PartialEq)]
pub struct GluImage<T> {
    pub width: usize,
    pub height: usize,
    pub components: usize,
    pub data: Vec<T>,
}

/// libGLU's `nearestPower`: the power of two nearest `value` (>= 1) by its two leading bits.
pub fn nearest_power(value: usize) -> usize {
    let mut v = value.max(1);
    let mut i = 1;
    loop {
        if v == 1 {
            return i;
        } else if v == 3 {
            return i * 4;
        }
        v >>= 1;
        i *= 2;
    }
}

/// libGLU's `closestFit` for this implementation: the nearest powers of two,
/// halved together until level 1 fits the maximum texture size.
pub fn closest_fit(width: usize, height: usize) -> (usize, usize) {
    let (mut w, mut h) = (nearest_power(width), nearest_power(height));
    loop {
        let w1 = if w > 1 { w >> 1 } else { w };
        let h1 = if h > 1 { h >> 1 } else { h };
        let fits = w1 <= MAX_TEXTURE_SIZE >> 1 && h1 <= MAX_TEXTURE_SIZE >> 1;
        if fits || (w == 1 && h == 1) {
            return (w, h);
        }
        w = w1;
        h = h1;
    }
}

/// Halves an image (libGLU `halveImage_*` and `halve1Dimage_*`). Not for 1x1 images.
pub fn halve<T: GluComponent>(img: &GluImage<T>) -> GluImage<T> {
    let (w, h, n) = (img.width, img.height, img.components);
    let d = &img.data;
    let row = w * n;
    if w == 1 || h == 1 {
        // One row: pairs along x; one column: pairs along y.
        let (count, step) = if h == 1 { (w / 2, n) } else { (h / 2, row) };
        let mut out = Vec::with_capacity(count * n);
        for p in 0..count {
            let at = p * 2 * step;
            for k in 0..n {
                out.push(T::avg2(d[at + k], d[at + step + k]));
            }
        }
        let (ow, oh) = if h == 1 { (count, 1) } else { (1, count) };
        return GluImage {
            width: ow,
            height: oh,
            components: n,
            data: out,
        };
    }
    let (ow, oh) = (w / 2, h / 2);
    let mut out = Vec::with_capacity(ow * oh * n);
    for y in 0..oh {
        for x in 0..ow {
            let at = 2 * y * row + 2 * x * n;
            for k in 0..n {
                let t = at + k;
                out.push(T::avg4(d[t], d[t + n], d[t + row], d[t + row + n]));
            }
        }
    }
    GluImage {
        width: ow,
        height: oh,
        components: n,
        data: out,
    }
}

/// Rescales an image to `wout` x `hout` with libGLU's `scale_internal_*` box filter
/// (including its single-precision accumulation and its habit of drifting along
/// the row in the middle rows of a box).
pub fn scale<T: GluComponent>(img: &GluImage<T>, wout: usize, hout: usize) -> GluImage<T> {
    let (win, hin, comps) = (img.width, img.height, img.components);
    if win == wout * 2 && hin == hout * 2 {
        return halve(img);
    }
    let data = &img.data;
    let rd = |off: isize| -> f32 {
        if off >= 0 && (off as usize) < data.len() {
            data[off as usize].to_f32()
        } else {
            0.0
        }
    };
    let group = comps as isize;
    let ysize = (win * comps) as isize;
    let convy = hin as f32 / hout as f32;
    let convx = win as f32 / wout as f32;
    let convy_int = convy.floor() as i32;
    let convy_float = convy - convy_int as f32;
    let convx_int = convx.floor() as i32;
    let convx_float = convx - convx_int as f32;
    let area = convx * convy;
    let mut out = vec![T::default(); wout * hout * comps];

    let mut lowy_int = 0i32;
    let mut lowy_float = 0f32;
    let mut highy_int = convy_int;
    let mut highy_float = convy_float;
    for i in 0..hout {
        if highy_int >= hin as i32 {
            highy_int = hin as i32 - 1;
        }
        let mut lowx_int = 0i32;
        let mut lowx_float = 0f32;
        let mut highx_int = convx_int;
        let mut highx_float = convx_float;
        for j in 0..wout {
            let mut totals = [0f32; 4];
            let xindex = lowx_int as isize * group;
            let (ly, hy, lx, hx) = (lowy_int as isize, highy_int as isize, lowx_int, highx_int);
            if highy_int > lowy_int && highx_int > lowx_int {
                // First row of the box.
                let y_percent = 1.0 - lowy_float;
                let mut temp = xindex + ly * ysize;
                let percent = y_percent * (1.0 - lowx_float);
                for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                    *tot += rd(temp + k as isize) * percent;
                }
                let mut left = temp;
                for _ in lx + 1..hx {
                    temp += group;
                    for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                        *tot += rd(temp + k as isize) * y_percent;
                    }
                }
                temp += group;
                let mut right = temp;
                let percent = y_percent * highx_float;
                for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                    *tot += rd(temp + k as isize) * percent;
                }
                // Last row.
                let y_percent = highy_float;
                let percent = y_percent * (1.0 - lowx_float);
                temp = xindex + hy * ysize;
                for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                    *tot += rd(temp + k as isize) * percent;
                }
                for _ in lx + 1..hx {
                    temp += group;
                    for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                        *tot += rd(temp + k as isize) * y_percent;
                    }
                }
                temp += group;
                let percent = y_percent * highx_float;
                for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                    *tot += rd(temp + k as isize) * percent;
                }
                // Left and right columns of the middle rows (the pointers keep
                // advancing by one pixel per row, as in libGLU).
                for _ in ly + 1..hy {
                    left += ysize;
                    right += ysize;
                    for tot in totals.iter_mut().take(comps) {
                        *tot += rd(left) * (1.0 - lowx_float) + rd(right) * highx_float;
                        left += 1;
                        right += 1;
                    }
                }
            } else if highy_int > lowy_int {
                let x_percent = highx_float - lowx_float;
                let percent = (1.0 - lowy_float) * x_percent;
                let mut temp = xindex + ly * ysize;
                for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                    *tot += rd(temp + k as isize) * percent;
                }
                for _ in ly + 1..hy {
                    temp += ysize;
                    for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                        *tot += rd(temp + k as isize) * x_percent;
                    }
                }
                let percent = x_percent * highy_float;
                temp += ysize;
                for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                    *tot += rd(temp + k as isize) * percent;
                }
            } else if highx_int > lowx_int {
                let y_percent = highy_float - lowy_float;
                let percent = (1.0 - lowx_float) * y_percent;
                let mut temp = xindex + ly * ysize;
                for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                    *tot += rd(temp + k as isize) * percent;
                }
                for _ in lx + 1..hx {
                    temp += group;
                    for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                        *tot += rd(temp + k as isize) * y_percent;
                    }
                }
                temp += group;
                let percent = y_percent * highx_float;
                for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                    *tot += rd(temp + k as isize) * percent;
                }
            } else {
                let percent = (highy_float - lowy_float) * (highx_float - lowx_float);
                let temp = xindex + ly * ysize;
                for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                    *tot += rd(temp + k as isize) * percent;
                }
            }
            // Pixels wholly inside the box.
            let mut temp0 = xindex + group + (ly + 1) * ysize;
            for _ in ly + 1..hy {
                let mut temp = temp0;
                for _ in lx + 1..hx {
                    for (k, tot) in totals.iter_mut().enumerate().take(comps) {
                        *tot += rd(temp + k as isize);
                    }
                    temp += group;
                }
                temp0 += ysize;
            }
            let at = (j + i * wout) * comps;
            for k in 0..comps {
                out[at + k] = T::from_box(totals[k], area);
            }
            lowx_int = highx_int;
            lowx_float = highx_float;
            highx_int += convx_int;
            highx_float += convx_float;
            if highx_float > 1.0 {
                highx_float -= 1.0;
                highx_int += 1;
            }
        }
        lowy_int = highy_int;
        lowy_float = highy_float;
        highy_int += convy_int;
        highy_float += convy_float;
        if highy_float > 1.0 {
            highy_float -= 1.0;
            highy_int += 1;
        }
    }
    GluImage {
        width: wout,
        height: hout,
        components: comps,
        data: out,
    }
}

/// `gluBuild2DMipmaps`' images: level 0 at the closest power-of-two size, then
/// every level down to 1x1. `img` must be at least 1x1.
pub fn build_mipmaps<T: GluComponent>(img: &GluImage<T>) -> Vec<GluImage<T>> {
    let (w, h) = closest_fit(img.width, img.height);
    let levels = w.ilog2().max(h.ilog2()) as usize;
    let mut out = Vec::with_capacity(levels + 1);
    out.push(if img.width == w && img.height == h {
        img.clone()
    } else {
        scale(img, w, h)
    });
    for l in 1..=levels {
        let next = halve(&out[l - 1]);
        out.push(next);
    }
    out
}
