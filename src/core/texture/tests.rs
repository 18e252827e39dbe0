//! Unit tests of the texture module. Expected sampling values marked "llvmpipe"
//! were read back from Mesa 22.3 OSMesa renders of the same texture and coordinates.

use super::format::{client_layout, unpack, Packed};
use super::mipmap::{self, GluImage};
use super::sample::{fast_log2, lerp8};
use super::*;
use crate::core::context::PixelStore;
use glam::{Mat4, Vec3, Vec4};

fn to8(v: f32) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8
}

fn to8v(c: Vec4) -> [u8; 4] {
    [to8(c.x), to8(c.y), to8(c.z), to8(c.w)]
}

fn rgba8() -> TexFormat {
    TexFormat::new(BaseFormat::Rgba, [8; 4], 0x1908)
}

fn image(fmt: TexFormat, w: usize, h: usize, px: &[[u8; 4]]) -> TexImage {
    TexImage::new(fmt, &ClientImage::from_rgba8(w, h, px.to_vec()))
}

/// The 2x2 texture of the llvmpipe comparisons: texel (i, j) at index j * 2 + i.
const TEX2X2: [[u8; 4]; 4] = [
    [0, 0, 0, 255],
    [255, 7, 100, 255],
    [10, 250, 33, 255],
    [200, 128, 1, 255],
];

fn object(levels: Vec<TexImage>, min: MinFilter, mag: Filter, wrap: Wrap) -> TextureObject {
    let mut o = TextureObject::new(Some(Target::Tex2D));
    for (l, img) in levels.into_iter().enumerate() {
        o.levels[l] = Some(img);
    }
    o.params.min_filter = min;
    o.params.mag_filter = mag;
    o.params.wrap_s = wrap;
    o.params.wrap_t = wrap;
    o
}

// ---- formats and unpacking ----

#[test]
fn base_format_conversion_selects_table_3_15_components() {
    let px = [[200u8, 100, 50, 150]];
    let img = ClientImage::from_rgba8(1, 1, px.to_vec());
    let case = |base, bits, expect: [u8; 4]| {
        let t = TexImage::new(TexFormat::new(base, bits, 0), &img);
        assert_eq!(t.rgba8[0], expect, "{base:?}");
    };
    case(BaseFormat::Rgba, [8; 4], [200, 100, 50, 150]);
    case(BaseFormat::Rgb, [8; 4], [200, 100, 50, 255]);
    // Luminance and intensity take red (table 3.15), expanded as table 3.23 says.
    case(BaseFormat::Luminance, [8; 4], [200, 200, 200, 255]);
    case(BaseFormat::LuminanceAlpha, [8; 4], [200, 200, 200, 150]);
    case(BaseFormat::Intensity, [8; 4], [200, 200, 200, 200]);
    case(BaseFormat::Alpha, [8; 4], [0, 0, 0, 150]);
}

#[test]
fn low_precision_formats_quantize_like_mesa() {
    // GL_RGBA4: (x * 15 + 127) / 255, widened by bit replication: 200 -> 12 -> 0xCC.
    let img = ClientImage::from_rgba8(1, 1, vec![[200, 100, 50, 150]]);
    let t = TexImage::new(TexFormat::new(BaseFormat::Rgba, [4; 4], 0x8056), &img);
    assert_eq!(t.rgba8[0], [0xCC, 0x66, 0x33, 0x99]);
    // GL_RGB5: 3/31 widens to 24 (bit replication), not round(3 * 255 / 31) = 25.
    let img = ClientImage::from_rgba8(1, 1, vec![[25, 0, 255, 0]]);
    let t = TexImage::new(TexFormat::new(BaseFormat::Rgb, [5, 5, 5, 0], 0x8050), &img);
    assert_eq!(t.rgba8[0], [24, 0, 255, 255]);
    // 16-bit formats keep the exact value: 8-bit x is x * 257.
    let t = TexImage::new(TexFormat::new(BaseFormat::Rgba, [16; 4], 0x805B), &img);
    assert_eq!(t.hi[0], [25 * 257, 0, 65535, 0]);
    assert_eq!(t.rgba8[0], [25, 0, 255, 0]);
}

#[test]
fn float_pixels_round_to_nearest_even() {
    let store = PixelStore {
        alignment: 1,
        ..PixelStore::default()
    };
    let vals: [f32; 4] = [0.5 / 255.0 * 3.0, 1.5, -0.2, 0.5];
    let bytes: Vec<u8> = vals.iter().flat_map(|v| v.to_ne_bytes()).collect();
    let img = unpack(&bytes, 1, 1, PixelFormat::Rgba, PixelType::F32, &store);
    let t = TexImage::new(rgba8(), &img);
    // 1.5 -> 2 (ties to even), clamped 1 and 0, 127.5 -> 128.
    assert_eq!(t.rgba8[0], [2, 255, 0, 128]);
}

#[test]
fn unpack_alignment_row_length_and_skips() {
    // 3x2 RGB bytes with the default alignment 4: rows of 9 bytes padded to 12.
    let store = PixelStore::default();
    let l = client_layout(3, 2, PixelFormat::Rgb, PixelType::U8, &store).unwrap();
    assert_eq!((l.row_stride, l.len), (12, 21));
    let mut src = vec![0u8; 24];
    for i in 0..9 {
        src[i] = i as u8 + 1;
        src[12 + i] = i as u8 + 101;
    }
    let img = unpack(&src, 3, 2, PixelFormat::Rgb, PixelType::U8, &store);
    let Pixels::U8(px) = img.pixels else {
        panic!("bytes stay bytes")
    };
    assert_eq!(px[0], [1, 2, 3, 255]);
    assert_eq!(px[2], [7, 8, 9, 255]);
    assert_eq!(px[3], [101, 102, 103, 255]);
    // Alignment 1: tightly packed rows.
    let store1 = PixelStore {
        alignment: 1,
        ..PixelStore::default()
    };
    assert_eq!(
        client_layout(3, 2, PixelFormat::Rgb, PixelType::U8, &store1)
            .unwrap()
            .row_stride,
        9
    );
    // Row length 5, skip 1 row and 2 pixels, luminance-alpha shorts with alignment 8.
    let store2 = PixelStore {
        alignment: 8,
        row_length: 5,
        skip_rows: 1,
        skip_pixels: 2,
        ..PixelStore::default()
    };
    let l = client_layout(2, 2, PixelFormat::LuminanceAlpha, PixelType::U16, &store2).unwrap();
    assert_eq!(l.row_stride, 24); // 5 * 4 = 20 bytes, padded to 24
    assert_eq!(l.start, 24 + 8);
    assert_eq!(l.len, 32 + 24 + 8);
    // BGRA and luminance conversion to RGBA.
    let img = unpack(
        &[10, 20, 30, 40],
        1,
        1,
        PixelFormat::Bgra,
        PixelType::U8,
        &store1,
    );
    assert_eq!(img.pixels, Pixels::U8(vec![[30, 20, 10, 40]]));
    let img = unpack(&[77], 1, 1, PixelFormat::Luminance, PixelType::U8, &store1);
    assert_eq!(img.pixels, Pixels::U8(vec![[77, 77, 77, 255]]));
}

#[test]
fn packed_types_unpack_fields_in_component_order() {
    let store = PixelStore {
        alignment: 1,
        ..PixelStore::default()
    };
    // GL_UNSIGNED_SHORT_5_6_5: red in the top 5 bits.
    let v: u16 = (31 << 11) | 16; // red 31, green 0, blue 16
    let p = PixelType::Packed(Packed {
        bytes: 2,
        fields: [5, 6, 5, 0],
        components: 3,
        rev: false,
    });
    let img = unpack(&v.to_ne_bytes(), 1, 1, PixelFormat::Rgb, p, &store);
    let t = TexImage::new(rgba8(), &img);
    assert_eq!(t.rgba8[0], [255, 0, 132, 255]);
    // GL_UNSIGNED_INT_8_8_8_8_REV with BGRA: the usual little-endian BGRA bytes.
    let v: u32 = 0x80_10_20_30; // A=0x80 R=0x10 G=0x20 B=0x30 in BGRA component order reversed
    let p = PixelType::Packed(Packed {
        bytes: 4,
        fields: [8; 4],
        components: 4,
        rev: true,
    });
    let img = unpack(&v.to_ne_bytes(), 1, 1, PixelFormat::Bgra, p, &store);
    let t = TexImage::new(rgba8(), &img);
    assert_eq!(t.rgba8[0], [0x10, 0x20, 0x30, 0x80]);
}

// ---- wrap modes and filters ----

#[test]
fn nearest_wrap_modes() {
    let px: Vec<[u8; 4]> = (0..4).map(|i| [i * 60, 0, 0, 255]).collect();
    let at = |wrap, s: f32| {
        let o = object(
            vec![image(rgba8(), 4, 1, &px)],
            MinFilter::Nearest,
            Filter::Nearest,
            wrap,
        );
        to8v(Sampler::new(&o, 2, 0.0).unwrap().sample(s, 0.5, 0.0))[0]
    };
    assert_eq!(at(Wrap::Repeat, -0.1), 180); // texel 3
    assert_eq!(at(Wrap::Repeat, 1.3), 60); // texel 1
    assert_eq!(at(Wrap::ClampToEdge, -0.1), 0);
    assert_eq!(at(Wrap::ClampToEdge, 1.3), 180);
    // GL_CLAMP with a nearest filter never reaches the border.
    assert_eq!(at(Wrap::Clamp, -5.0), 0);
    assert_eq!(at(Wrap::Clamp, 5.0), 180);
    assert_eq!(at(Wrap::MirroredRepeat, 1.1), 180); // mirrored back onto texel 3
}

#[test]
fn linear_2x2_matches_llvmpipe_bit_for_bit() {
    let o = object(
        vec![image(rgba8(), 2, 2, &TEX2X2)],
        MinFilter::Linear,
        Filter::Linear,
        Wrap::Repeat,
    );
    let smp = Sampler::new(&o, 2, 0.0).unwrap();
    assert!(smp.is_fixed_point());
    let c = |x: f32, y: f32| to8v(smp.sample((x + 0.5) / 256.0, (y + 0.5) / 256.0, -8.0));
    // llvmpipe: a 256x256 quad with texture coordinates 0..1, pixels (0,0), (1,0), (0,128).
    assert_eq!(c(0.0, 0.0), [116, 95, 34, 255]);
    assert_eq!(c(1.0, 0.0), [114, 96, 33, 255]);
    assert_eq!(c(0.0, 128.0), [115, 97, 33, 255]);
    // Texel centres give the texels exactly.
    assert_eq!(to8v(smp.sample(0.75, 0.25, -8.0)), TEX2X2[1]);
}

#[test]
fn nearest_2x2() {
    let o = object(
        vec![image(rgba8(), 2, 2, &TEX2X2)],
        MinFilter::Nearest,
        Filter::Nearest,
        Wrap::Repeat,
    );
    let smp = Sampler::new(&o, 2, 0.0).unwrap();
    assert_eq!(to8v(smp.sample(0.1, 0.9, 0.0)), TEX2X2[2]);
    assert_eq!(to8v(smp.sample(0.6, 0.4, 0.0)), TEX2X2[1]);
    assert_eq!(to8v(smp.sample(1.6, -0.4, 0.0)), TEX2X2[3]);
}

#[test]
fn clamp_blends_the_border_colour_like_llvmpipe() {
    let mut o = object(
        vec![image(rgba8(), 2, 2, &TEX2X2)],
        MinFilter::Linear,
        Filter::Linear,
        Wrap::Clamp,
    );
    o.params.border_color = Vec4::new(1.0, 0.5, 0.25, 1.0);
    let smp = Sampler::new(&o, 2, 0.0).unwrap();
    assert!(!smp.is_fixed_point());
    let t = -0.5 + 2.0 * 100.5 / 256.0;
    let c = |x: f32| to8v(smp.sample(-0.5 + 2.0 * (x + 0.5) / 256.0, t, 0.0));
    // llvmpipe, quad with coordinates -0.5..1.5, row 100.
    assert_eq!(c(59.0), [128, 73, 33, 255]);
    assert_eq!(c(129.0), [132, 16, 50, 255]);
    assert_eq!(c(249.0), [253, 72, 78, 255]);
    // Far outside, the coordinates clamp to the corner: 3/4 border, 1/4 texel (0, 0)
    // (llvmpipe's value at the quad's corner).
    assert_eq!(to8v(smp.sample(-3.0, -3.0, 0.0)), [191, 96, 48, 255]);
}

#[test]
fn clamp_to_edge_never_uses_the_border() {
    let mut o = object(
        vec![image(rgba8(), 2, 2, &TEX2X2)],
        MinFilter::Linear,
        Filter::Linear,
        Wrap::ClampToEdge,
    );
    o.params.border_color = Vec4::ONE;
    let smp = Sampler::new(&o, 2, 0.0).unwrap();
    assert_eq!(to8v(smp.sample(-3.0, -3.0, 0.0)), TEX2X2[0]);
    assert_eq!(to8v(smp.sample(3.0, 3.0, 0.0)), TEX2X2[3]);
}

#[test]
fn lerp8_rounds_like_pmulhrsw() {
    assert_eq!(lerp8(128, 0, 255), 128);
    assert_eq!(lerp8(128, 255, 0), 128);
    assert_eq!(lerp8(0, 17, 99), 17);
    assert_eq!(lerp8(255, 0, 255), 254);
    assert_eq!(lerp8(1, 0, 128), 1); // 0.5 rounds up
    assert_eq!(lerp8(1, 128, 0), 128); // -0.5 rounds up too
}

// ---- level of detail and mipmaps ----

fn mip_object(min: MinFilter) -> TextureObject {
    let colors = [
        [255, 0, 0, 255],
        [0, 255, 0, 255],
        [0, 0, 255, 255],
        [255, 255, 255, 255],
    ];
    let levels = (0..4).map(|l| {
        let n = 8 >> l;
        image(rgba8(), n, n, &vec![colors[l]; n * n])
    });
    object(levels.collect(), min, Filter::Nearest, Wrap::Repeat)
}

#[test]
fn mipmap_level_selection() {
    let o = mip_object(MinFilter::NearestMipmapNearest);
    let smp = Sampler::new(&o, 2, 0.0).unwrap();
    let level = |rho: f32| {
        let c = to8v(smp.sample_rho2(0.3, 0.3, rho * rho));
        match c {
            [255, 0, 0, _] => 0,
            [0, 255, 0, _] => 1,
            [0, 0, 255, _] => 2,
            _ => 3,
        }
    };
    assert_eq!(level(0.7), 0); // magnified
    assert_eq!(level(1.4), 0); // log2 1.4 = 0.49 rounds to 0
    assert_eq!(level(1.5), 1);
    assert_eq!(level(2.0), 1);
    assert_eq!(level(3.0), 2);
    assert_eq!(level(100.0), 3); // clamped to the last level
                                 // Through the lod form: log2(rho) = 2 picks level 2.
    assert_eq!(to8v(smp.sample(0.3, 0.3, 2.0)), [0, 0, 255, 255]);
}

#[test]
fn linear_mipmap_blends_by_gallivm_fast_log2() {
    assert_eq!(fast_log2(8.0), 3.0);
    assert_eq!(fast_log2(100.0), 6.5625); // exponent 6 - 1 + mantissa 1.5625
    let o = mip_object(MinFilter::NearestMipmapLinear);
    let smp = Sampler::new(&o, 2, 0.0).unwrap();
    // rho² = 8: lod 1.5, levels 1 and 2 at weight 128/256.
    assert_eq!(to8v(smp.sample_rho2(0.3, 0.3, 8.0)), [0, 128, 128, 255]);
    // rho² = 4: lod 1 exactly, level 1 only.
    assert_eq!(to8v(smp.sample_rho2(0.3, 0.3, 4.0)), [0, 255, 0, 255]);
    // Beyond the last level.
    assert_eq!(to8v(smp.sample_rho2(0.3, 0.3, 100.0)), [255; 4]);
}

#[test]
fn rho2_uses_the_longer_derivative_vector() {
    let o = mip_object(MinFilter::NearestMipmapLinear);
    let smp = Sampler::new(&o, 2, 0.0).unwrap();
    // 8x8 base: d(s)/dx = 0.25 -> 2 texels per pixel in x; dt/dy = 0.125 -> 1.
    assert_eq!(smp.rho2(0.25, 0.0, 0.0, 0.125), 4.0);
    assert_eq!(smp.rho2(0.25, 0.25, 0.0, 0.0), 8.0);
    assert!(smp.uses_lod());
}

#[test]
fn completeness_rules() {
    let mut o = TextureObject::new(Some(Target::Tex2D));
    assert!(o.complete_range().is_none()); // no image
    o.levels[0] = Some(image(rgba8(), 4, 2, &[[0; 4]; 8]));
    // The initial minification filter needs mipmaps.
    assert!(o.complete_range().is_none());
    o.params.min_filter = MinFilter::Linear;
    assert_eq!(o.complete_range(), Some((0, 0)));
    o.params.min_filter = MinFilter::LinearMipmapLinear;
    o.levels[1] = Some(image(rgba8(), 2, 1, &[[0; 4]; 2]));
    assert!(o.complete_range().is_none());
    o.levels[2] = Some(image(rgba8(), 1, 1, &[[0; 4]; 1]));
    assert_eq!(o.complete_range(), Some((0, 2)));
    // A level of another internal format breaks completeness.
    o.levels[2] = Some(image(
        TexFormat::new(BaseFormat::Rgb, [8; 4], 0x1907),
        1,
        1,
        &[[0; 4]; 1],
    ));
    assert!(o.complete_range().is_none());
    // The maximum level limits the chain.
    o.params.max_level = 1;
    assert_eq!(o.complete_range(), Some((0, 1)));
}

#[test]
fn texture_state_objects_and_samplers() {
    let mut ts = TextureState::default();
    let names = ts.gen_names(2);
    assert_eq!(names, vec![1, 2]);
    assert!(!ts.is_texture(1)); // generated, not yet bound
    ts.bind(Target::Tex2D, 1).unwrap();
    assert!(ts.is_texture(1));
    assert_eq!(ts.bind(Target::Tex1D, 1), Err(GlError::InvalidOperation));
    ts.tex_image(Target::Tex2D, 0, rgba8(), 0, &ClientImage::zeroed(2, 2));
    assert!(ts.sampler(true).is_none()); // incomplete with the default filter
    ts.set_param(Target::Tex2D, TexParam::MinFilter(MinFilter::Nearest))
        .unwrap();
    assert!(ts.sampler(true).is_some());
    assert!(ts.sampler(false).is_none());
    assert_eq!(
        ts.set_param(Target::Tex2D, TexParam::BaseLevel(-1)),
        Err(GlError::InvalidValue)
    );
    // Deleting the bound texture reverts to the default texture.
    ts.delete(&[1]);
    assert_eq!(ts.binding(Target::Tex2D), 0);
    assert!(ts.sampler(true).is_none());
    assert_eq!(ts.are_resident(&[2]), Err(GlError::InvalidValue));
}

#[test]
fn border_texels_are_stripped() {
    let mut ts = TextureState::default();
    let px: Vec<[u8; 4]> = (0..16).map(|i| [i as u8, 0, 0, 255]).collect();
    ts.tex_image(
        Target::Tex2D,
        0,
        rgba8(),
        1,
        &ClientImage::from_rgba8(4, 4, px),
    );
    let img = ts.bound(Target::Tex2D).level(0).unwrap();
    assert_eq!((img.width, img.height), (2, 2));
    assert_eq!(img.rgba8[0][0], 5);
    assert_eq!(img.rgba8[3][0], 10);
}

#[test]
fn sub_image_and_generate_mipmap() {
    let mut ts = TextureState::default();
    ts.set_param(Target::Tex2D, TexParam::GenerateMipmap(true))
        .unwrap();
    let px = vec![
        [10, 20, 30, 40],
        [50, 60, 70, 80],
        [90, 100, 110, 120],
        [130, 140, 150, 161],
    ];
    ts.tex_image(
        Target::Tex2D,
        0,
        rgba8(),
        0,
        &ClientImage::from_rgba8(2, 2, px),
    );
    // llvmpipe's blit: two 8-bit lerps at weight 1/2 ((10 + 50) / 2 = 30, then with 110: 70).
    let l1 = ts.bound(Target::Tex2D).level(1).unwrap().rgba8[0];
    assert_eq!(l1, [70, 80, 90, 101]);
    assert_eq!(
        ts.tex_sub_image(
            Target::Tex2D,
            0,
            1,
            1,
            &ClientImage::from_rgba8(2, 1, vec![[0; 4]; 2])
        ),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        ts.tex_sub_image(
            Target::Tex2D,
            3,
            0,
            0,
            &ClientImage::from_rgba8(1, 1, vec![[0; 4]])
        ),
        Err(GlError::InvalidOperation)
    );
    ts.tex_sub_image(
        Target::Tex2D,
        0,
        1,
        1,
        &ClientImage::from_rgba8(1, 1, vec![[255, 255, 255, 255]]),
    )
    .unwrap();
    assert_eq!(ts.bound(Target::Tex2D).level(0).unwrap().rgba8[3], [255; 4]);
    assert_ne!(ts.bound(Target::Tex2D).level(1).unwrap().rgba8[0], l1);
}

#[test]
fn image_size_checks() {
    assert!(check_image_size(Target::Tex2D, 0, 64, 32, 0).is_ok());
    assert!(check_image_size(Target::Tex2D, 0, 0, 0, 0).is_ok());
    assert!(check_image_size(Target::Tex2D, 0, 66, 34, 1).is_ok());
    assert_eq!(
        check_image_size(Target::Tex2D, 0, 48, 32, 0),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        check_image_size(Target::Tex2D, 0, 4096, 1, 0),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        check_image_size(Target::Tex2D, 1, 2048, 1, 0),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        check_image_size(Target::Tex2D, 12, 1, 1, 0),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        check_image_size(Target::Tex2D, 0, 4, 4, 2),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        check_image_size(Target::Tex1D, 0, 4, 2, 0),
        Err(GlError::InvalidValue)
    );
}

// ---- texture environment ----

#[test]
fn tex_env_modes_match_llvmpipe() {
    let cf = Vec4::new(0.5, 0.25, 0.75, 0.5);
    let cc = Vec4::new(0.3, 0.6, 0.9, 0.4);
    let texel = [200u8, 100, 50, 150];
    use BaseFormat::*;
    use EnvMode::*;
    let bases = [Alpha, Luminance, LuminanceAlpha, Intensity, Rgb, Rgba];
    let modes = [Replace, Modulate, Decal, Blend, Add];
    // llvmpipe, fragment (0.5, 0.25, 0.75, 0.5), texel (200, 100, 50, 150) in each base format.
    let expect: [[[u8; 4]; 5]; 6] = [
        [
            [128, 64, 191, 150],
            [128, 64, 191, 75],
            [128, 64, 191, 128],
            [128, 64, 191, 75],
            [128, 64, 191, 75],
        ],
        [
            [200, 200, 200, 128],
            [100, 50, 150, 128],
            [128, 64, 191, 128],
            [88, 134, 221, 128],
            [255, 255, 255, 128],
        ],
        [
            [200, 200, 200, 150],
            [100, 50, 150, 75],
            [128, 64, 191, 128],
            [88, 134, 221, 75],
            [255, 255, 255, 75],
        ],
        [
            [200, 200, 200, 200],
            [100, 50, 150, 100],
            [128, 64, 191, 128],
            [88, 134, 221, 108],
            [255, 255, 255, 255],
        ],
        [
            [200, 100, 50, 128],
            [100, 25, 38, 128],
            [200, 100, 50, 128],
            [88, 99, 199, 128],
            [255, 164, 241, 128],
        ],
        [
            [200, 100, 50, 150],
            [100, 25, 38, 75],
            [170, 85, 108, 128],
            [88, 99, 199, 75],
            [255, 164, 241, 75],
        ],
    ];
    for (b, base) in bases.iter().enumerate() {
        let t = TexImage::new(
            TexFormat::new(*base, [8; 4], 0),
            &ClientImage::from_rgba8(1, 1, vec![texel]),
        );
        let tex = Vec4::from_array(t.rgba8[0].map(|v| v as f32 / 255.0));
        for (m, mode) in modes.iter().enumerate() {
            let got = to8v(tex_env(*mode, *base, cf, tex, cc));
            assert_eq!(got, expect[b][m], "{base:?} {mode:?}");
        }
    }
}

// ---- coordinate generation ----

#[test]
fn texgen_object_and_eye_planes() {
    let mut ts = TextureState::default();
    ts.gen.coords[0].mode = GenMode::ObjectLinear;
    ts.gen.coords[0].object_plane = Vec4::new(1.0, 2.0, 3.0, 4.0);
    let obj = Vec4::new(0.5, -1.0, 2.0, 1.0);
    let cur = Vec4::new(9.0, 8.0, 7.0, 6.0);
    let out = ts.texgen(obj, Vec4::ZERO, Vec3::Z, cur, [true, false, false, false]);
    assert_eq!(out, Vec4::new(0.5 - 2.0 + 6.0 + 4.0, 8.0, 7.0, 6.0));
    // An eye plane given under a modelview M evaluates on eye = M * obj like the
    // object plane did on obj.
    let mv = Mat4::from_translation(Vec3::new(3.0, -2.0, 5.0)) * Mat4::from_rotation_y(0.7);
    ts.gen.coords[1].mode = GenMode::EyeLinear;
    ts.set_eye_plane(1, Vec4::new(1.0, 2.0, 3.0, 4.0), &mv);
    let eye = mv * obj;
    let out = ts.texgen(obj, eye, Vec3::Z, cur, [false, true, false, false]);
    assert!((out.y - 8.5).abs() < 1e-5, "{}", out.y);
    // Defaults: eye-linear with s = x and t = y planes.
    let d = TextureState::default();
    let out = d.texgen(
        obj,
        Vec4::new(1.5, 2.5, 3.5, 1.0),
        Vec3::Z,
        cur,
        [true, true, true, true],
    );
    assert_eq!(out, Vec4::new(1.5, 2.5, 0.0, 0.0));
}

#[test]
fn sphere_map_on_known_normals() {
    let mut ts = TextureState::default();
    ts.gen.coords[0].mode = GenMode::SphereMap;
    ts.gen.coords[1].mode = GenMode::SphereMap;
    let en = [true, true, false, false];
    let eye = Vec4::new(0.0, 0.0, -1.0, 1.0);
    // Facing the viewer: the centre of the map.
    let out = ts.texgen(Vec4::ZERO, eye, Vec3::Z, Vec4::ZERO, en);
    assert_eq!((out.x, out.y), (0.5, 0.5));
    // Normal at 45 degrees about y: r = (1, 0, 0), m = 2 sqrt(2).
    let n = Vec3::new(1.0, 0.0, 1.0).normalize();
    let out = ts.texgen(Vec4::ZERO, eye, n, Vec4::ZERO, en);
    assert!((out.x - (0.5 + 1.0 / (2.0 * 2f32.sqrt()))).abs() < 1e-6);
    assert!((out.y - 0.5).abs() < 1e-6);
}

// ---- gluBuild2DMipmaps ----

#[test]
fn glu_nearest_power_and_fit() {
    let np: Vec<usize> = [1, 2, 3, 4, 5, 6, 7, 8, 12, 100, 640]
        .iter()
        .map(|&v| mipmap::nearest_power(v))
        .collect();
    assert_eq!(np, vec![1, 2, 4, 4, 4, 8, 8, 8, 16, 128, 512]);
    // Too large: both sides halve together until level 1 fits (1024).
    assert_eq!(mipmap::closest_fit(5000, 3), (2048, 2));
}

#[test]
fn glu_halving_rounds_like_libglu() {
    let img = GluImage {
        width: 2,
        height: 2,
        components: 1,
        data: vec![1u8, 2, 2, 2],
    };
    assert_eq!(mipmap::halve(&img).data, vec![2]); // (7 + 2) / 4
    let row = GluImage {
        width: 2,
        height: 1,
        components: 1,
        data: vec![1u8, 2],
    };
    assert_eq!(mipmap::halve(&row).data, vec![1]); // (1 + 2) / 2, truncated
}

#[test]
fn glu_build_mipmaps_matches_libglu() {
    // libGLU 9.0 (Debian 12): gluBuild2DMipmaps of a 5x3 RGB image read back with glGetTexImage.
    let input = [
        103u8, 198, 105, 115, 81, 255, 74, 236, 41, 205, 186, 171, 242, 251, 227, 70, 124, 194, 84,
        248, 27, 232, 231, 141, 118, 90, 46, 99, 51, 159, 201, 154, 102, 50, 13, 183, 49, 88, 163,
        90, 37, 93, 5, 23, 88,
    ];
    let img = GluImage {
        width: 5,
        height: 3,
        components: 3,
        data: input.to_vec(),
    };
    let levels = mipmap::build_mipmaps(&img);
    assert_eq!(levels.len(), 3);
    assert_eq!((levels[0].width, levels[0].height), (4, 4));
    assert_eq!(
        levels[0].data,
        vec![
            105, 174, 135, 98, 143, 169, 152, 206, 119, 234, 238, 215, 83, 157, 152, 128, 208, 104,
            159, 166, 95, 146, 118, 162, 105, 141, 146, 112, 175, 106, 133, 116, 96, 75, 47, 120,
            170, 125, 118, 49, 43, 175, 73, 57, 121, 22, 25, 89
        ]
    );
    assert_eq!(
        levels[1].data,
        vec![104, 171, 140, 173, 182, 148, 109, 121, 136, 76, 61, 107]
    );
    assert_eq!(levels[2].data, vec![116, 134, 133]);
}

#[test]
fn one_dimensional_textures_ignore_t() {
    let mut ts = TextureState::default();
    let px = vec![
        [0, 0, 0, 255],
        [100, 0, 0, 255],
        [200, 0, 0, 255],
        [50, 0, 0, 255],
    ];
    ts.tex_image(
        Target::Tex1D,
        0,
        rgba8(),
        0,
        &ClientImage::from_rgba8(4, 1, px),
    );
    ts.set_param(Target::Tex1D, TexParam::MinFilter(MinFilter::Linear))
        .unwrap();
    assert!(ts.sampler(true).is_none()); // the 2D texture is incomplete
                                         // With both enabled, 2D has precedence and its incompleteness disables texturing.
    assert!(ts.active_sampler(true, true).is_none());
    assert!(ts.active_sampler(true, false).is_some());
    let s1 = ts.sampler_1d(true).unwrap();
    assert_eq!(to8v(s1.sample(0.375, 5.0, 0.0))[0], 100);
    assert_eq!(to8v(s1.sample(0.5, -3.0, 0.0))[0], 150);
    assert_eq!(s1.rho2(0.5, 9.0, 0.25, 9.0), 4.0);
}

#[test]
fn impossible_client_layouts_are_refused_not_wrapped() {
    let m = i32::MAX;
    // Row length and skip rows at the top of the GLint range: 2^31 rows of 2^31
    // 16-byte groups is 2^66 bytes, past any address space (it wrapped before).
    let huge = PixelStore {
        row_length: m,
        skip_rows: m,
        ..PixelStore::default()
    };
    assert_eq!(
        client_layout(1, 1, PixelFormat::Rgba, PixelType::F32, &huge),
        None
    );
    // Large but representable layouts are computed exactly.
    let big = PixelStore {
        row_length: m,
        ..PixelStore::default()
    };
    let l = client_layout(1, 2, PixelFormat::Rgba, PixelType::U8, &big).unwrap();
    assert_eq!(l.row_stride as u64, m as u64 * 4);
    assert_eq!(l.len as u64, m as u64 * 4 + 4);
    // Widths past the address space (not reachable from GLsizei) are refused too.
    assert_eq!(
        client_layout(
            usize::MAX / 2,
            1,
            PixelFormat::Rgba,
            PixelType::U8,
            &PixelStore::default()
        ),
        None
    );
}
