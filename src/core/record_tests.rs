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

/// `Kept` yields exactly the set bits below its count, in order.
#[test]
fn kept_bits_are_yielded_in_order_and_bounded() {
    let kept = [0b1000_0101u8, 0, 0xff, 0b0000_0001];
    let all: Vec<usize> = Kept::new(&kept, 32).collect();
    assert_eq!(all, [0, 2, 7, 16, 17, 18, 19, 20, 21, 22, 23, 24]);
    assert_eq!(Kept::new(&kept, 18).collect::<Vec<_>>(), [0, 2, 7, 16, 17]);
    assert_eq!(Kept::new(&kept, 0).count(), 0);
    assert_eq!(Kept::new(&[], 40).count(), 0);
    // Bits past the slice's end are not there.
    assert_eq!(Kept::new(&kept[..1], 40).collect::<Vec<_>>(), [0, 2, 7]);
}
