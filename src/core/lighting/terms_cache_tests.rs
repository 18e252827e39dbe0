//! The per-light terms a [`super::Scratch`] keeps across batches (`TermsKey`)
//! must never outlive the state they were computed from. A sequence of small
//! strips, each in its own cell of the framebuffer, is drawn with one piece of
//! lighting state (or the modelview) changed before every strip; the compiled
//! path, which reuses the terms while nothing they depend on changes, must give
//! the bytes of the general path (section 2.14.1 evaluated from scratch for
//! every vertex, no cache).

use crate::core::context::{Cap, Context, LightingPath};
use crate::core::light::{LightParam, MaterialParam};
use crate::core::types::{ColorMaterialMode, Face, Primitive};
use glam::{Mat4, Vec3, Vec4};

const SIZE: i32 = 128;
/// Cells per row (and rows) of the framebuffer.
const CELLS: usize = 8;

/// A state change made between two strips.
type Change = fn(&mut Context);

/// The changes, in order: every piece of state the lighting terms (or the
/// vertices they light) depend on, some twice so that a change back is seen.
fn changes() -> Vec<(&'static str, Change)> {
    vec![
        ("nothing (the cached terms are reused)", |_| {}),
        ("light 0 position", |c| {
            c.light(0, LightParam::Position(Vec4::new(-0.6, 0.4, 0.8, 1.0)))
                .unwrap()
        }),
        ("modelview", |c| {
            c.mult_matrix(Mat4::from_rotation_z(0.4) * Mat4::from_scale(Vec3::splat(1.1)))
        }),
        ("light 1 position after the modelview", |c| {
            c.light(1, LightParam::Position(Vec4::new(0.2, -0.7, 0.9, 0.0)))
                .unwrap()
        }),
        ("front material diffuse", |c| {
            c.material(
                Face::Front,
                MaterialParam::Diffuse(Vec4::new(0.9, 0.2, 0.1, 1.0)),
            )
            .unwrap()
        }),
        ("front material ambient", |c| {
            c.material(
                Face::Front,
                MaterialParam::Ambient(Vec4::new(0.6, 0.6, 0.0, 1.0)),
            )
            .unwrap()
        }),
        ("front material specular", |c| {
            c.material(
                Face::Front,
                MaterialParam::Specular(Vec4::new(0.1, 0.9, 0.9, 1.0)),
            )
            .unwrap()
        }),
        ("shininess", |c| {
            c.material(Face::Front, MaterialParam::Shininess(3.0))
                .unwrap()
        }),
        ("light 1 disabled", |c| {
            c.set_enabled(Cap::Light(1), false).unwrap()
        }),
        ("light 2 enabled", |c| {
            c.set_enabled(Cap::Light(2), true).unwrap()
        }),
        ("light 0 diffuse", |c| {
            c.light(0, LightParam::Diffuse(Vec4::new(0.2, 1.0, 0.4, 1.0)))
                .unwrap()
        }),
        ("light 0 specular", |c| {
            c.light(0, LightParam::Specular(Vec4::new(1.0, 0.1, 0.1, 1.0)))
                .unwrap()
        }),
        ("light 2 ambient", |c| {
            c.light(2, LightParam::Ambient(Vec4::new(0.3, 0.0, 0.5, 1.0)))
                .unwrap()
        }),
        ("light 0 attenuation", |c| {
            c.light(0, LightParam::LinearAttenuation(0.7)).unwrap()
        }),
        ("light 2 spot cutoff", |c| {
            c.light(2, LightParam::SpotCutoff(40.0)).unwrap()
        }),
        ("light 2 spot exponent", |c| {
            c.light(2, LightParam::SpotExponent(7.0)).unwrap()
        }),
        ("local viewer on", |c| {
            c.lighting_mut().model.local_viewer = true
        }),
        ("local viewer off", |c| {
            c.lighting_mut().model.local_viewer = false
        }),
        ("model ambient", |c| {
            c.lighting_mut().model.ambient = Vec4::new(0.4, 0.1, 0.3, 1.0)
        }),
        ("separate specular on", |c| {
            c.lighting_mut().model.separate_specular = true
        }),
        ("colour material on", |c| {
            c.color_material(Face::Front, ColorMaterialMode::Diffuse);
            c.set_enabled(Cap::ColorMaterial, true).unwrap()
        }),
        ("colour material mode", |c| {
            c.color_material(Face::Front, ColorMaterialMode::Specular)
        }),
        ("colour material off", |c| {
            c.set_enabled(Cap::ColorMaterial, false).unwrap()
        }),
        ("two-sided on", |c| c.lighting_mut().model.two_side = true),
        ("back material diffuse", |c| {
            c.material(
                Face::Back,
                MaterialParam::Diffuse(Vec4::new(0.1, 0.3, 1.0, 1.0)),
            )
            .unwrap()
        }),
        ("front material diffuse again", |c| {
            c.material(
                Face::Front,
                MaterialParam::Diffuse(Vec4::new(0.3, 0.8, 0.2, 1.0)),
            )
            .unwrap()
        }),
        ("two-sided off", |c| c.lighting_mut().model.two_side = false),
        ("lighting off", |c| {
            c.set_enabled(Cap::Lighting, false).unwrap()
        }),
        ("lighting on", |c| {
            c.set_enabled(Cap::Lighting, true).unwrap()
        }),
        ("front material diffuse back to the first", |c| {
            c.material(
                Face::Front,
                MaterialParam::Diffuse(Vec4::new(0.9, 0.2, 0.1, 1.0)),
            )
            .unwrap()
        }),
    ]
}

/// A strip in cell `cell`: half its triangles face the viewer, half away
/// (the strip folds over), with varied normals and colours.
fn strip(c: &mut Context, cell: usize, inside: Option<MaterialParam>) {
    let (cx, cy) = ((cell % CELLS) as f32, (cell / CELLS) as f32);
    let size = 2.0 / CELLS as f32;
    let (x0, y0) = (-1.0 + cx * size, -1.0 + cy * size);
    c.begin(Primitive::TriangleStrip).unwrap();
    for i in 0..14 {
        let t = i as f32;
        if i == 7 {
            if let Some(m) = inside {
                c.material(Face::FrontAndBack, m).unwrap();
            }
        }
        c.set_color(Vec4::new(
            0.5 + 0.5 * (0.7 * t).sin(),
            0.5 + 0.5 * (0.3 * t).cos(),
            0.4,
            1.0,
        ));
        c.set_normal(Vec3::new(0.5 * (0.9 * t).sin(), 0.4 * (1.3 * t).cos(), 1.0));
        // Columns of two, folding back over the middle of the cell.
        let col = (i / 2) as f32;
        let fold = if col < 4.0 { col } else { 7.0 - col };
        let x = x0 + size * (0.1 + 0.2 * fold);
        let y = y0 + size * if i % 2 == 0 { 0.1 } else { 0.9 };
        c.vertex(Vec4::new(x, y, 0.2 * (0.5 * t).sin(), 1.0));
    }
    c.end().unwrap();
}

/// The image of every change followed by two strips (the second under the
/// same state, so the cache is hit), one cell each, lit by `path`.
fn render(path: LightingPath, upto: usize) -> Vec<[u8; 4]> {
    let mut c = Context::new(SIZE, SIZE, 24);
    c.lighting_path = path;
    c.ortho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0).unwrap();
    c.set_enabled(Cap::Lighting, true).unwrap();
    c.set_enabled(Cap::Normalize, true).unwrap();
    for k in 0..2 {
        c.set_enabled(Cap::Light(k), true).unwrap();
    }
    c.light(0, LightParam::Position(Vec4::new(0.5, 0.5, 1.0, 1.0)))
        .unwrap();
    c.light(0, LightParam::Specular(Vec4::new(0.9, 0.9, 0.7, 1.0)))
        .unwrap();
    c.light(1, LightParam::Diffuse(Vec4::new(0.5, 0.2, 0.7, 1.0)))
        .unwrap();
    c.light(2, LightParam::Position(Vec4::new(0.0, 0.0, 1.5, 1.0)))
        .unwrap();
    c.light(2, LightParam::Diffuse(Vec4::new(0.8, 0.8, 0.1, 1.0)))
        .unwrap();
    c.material(
        Face::FrontAndBack,
        MaterialParam::Specular(Vec4::splat(0.6)),
    )
    .unwrap();
    c.material(Face::FrontAndBack, MaterialParam::Shininess(20.0))
        .unwrap();
    let mut cell = 0;
    for (name, change) in changes().into_iter().take(upto) {
        change(&mut c);
        // A glMaterial inside the strip splits its lighting in two segments.
        let inside = name
            .contains("shininess")
            .then_some(MaterialParam::Emission(Vec4::new(0.0, 0.2, 0.1, 1.0)));
        strip(&mut c, cell % (CELLS * CELLS), inside);
        strip(&mut c, (cell + 1) % (CELLS * CELLS), None);
        cell += 2;
        assert_eq!(c.take_error(), None, "{name}");
    }
    c.fb.get().color.to_vec()
}

#[test]
fn cached_light_terms_follow_every_state_change() {
    let n = changes().len();
    assert!(2 * n <= CELLS * CELLS);
    // Prefix by prefix, so that a failure names the change whose strip is wrong.
    for upto in 1..=n {
        let compiled = render(LightingPath::Compiled, upto);
        let general = render(LightingPath::General, upto);
        assert!(
            compiled == general,
            "the strips after `{}` differ between the compiled and the general path",
            changes()[upto - 1].0
        );
    }
    // The test sees something: the changes change the image.
    let first = render(LightingPath::General, 1);
    let all = render(LightingPath::General, n);
    let lit = |img: &[[u8; 4]]| img.iter().filter(|p| p[..3] != [0, 0, 0]).count();
    assert!(lit(&first) > 100, "the first strips are drawn");
    assert!(first != all);
}
