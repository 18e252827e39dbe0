//! The closed forms `record_triangles` uses are the triangles `assemble::triangles`
//! emits, in its order.

use super::*;

#[test]
fn closed_form_triangles_are_the_assembled_ones() {
    type Form = fn(usize) -> ([usize; 3], usize);
    type Count = fn(usize) -> usize;
    let forms: [(Primitive, Form, Count); 4] = [
        (Primitive::Triangles, list_triangle, |n| n / 3),
        (Primitive::TriangleStrip, strip_triangle, |n| {
            n.saturating_sub(2)
        }),
        (Primitive::TriangleFan, fan_triangle, |n| {
            n.saturating_sub(2)
        }),
        (Primitive::Polygon, polygon_triangle, |n| {
            n.saturating_sub(2)
        }),
    ];
    for (prim, form, count) in forms {
        for n in 0..14 {
            let mut want = Vec::new();
            triangles(prim, n, QuadSplit::Diagonal02, |v, p| want.push((v, p)));
            let got: Vec<_> = (0..count(n)).map(form).collect();
            assert_eq!(got, want, "{prim:?} of {n} vertices");
        }
    }
}
