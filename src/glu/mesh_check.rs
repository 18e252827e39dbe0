//! Test helpers: properties of a recorded triangle mesh (closed surface, winding consistent
//! with the normals, unit normals).

use super::sink::vec3::{cross, dot, len, sub};
use super::sink::RecordedVertex;
use std::collections::HashMap;

type Key = [i64; 3];

/// Positions closer than 1e-5 are the same point (freeglut's cone apex ring, for one, has
/// a radius of rounding noise instead of exactly 0).
fn key(p: [f32; 3]) -> Key {
    p.map(|c| (c as f64 * 1e5).round() as i64)
}

/// Twice the triangle's area vector (counter-clockwise positive).
pub fn face_normal(t: &[RecordedVertex; 3]) -> [f32; 3] {
    cross(
        sub(t[1].position, t[0].position),
        sub(t[2].position, t[0].position),
    )
}

/// Triangles whose corners are three distinct points (strips and fans at poles emit
/// degenerate ones).
pub fn proper(tris: &[[RecordedVertex; 3]]) -> Vec<[RecordedVertex; 3]> {
    tris.iter()
        .filter(|t| {
            let k = t.map(|v| key(v.position));
            k[0] != k[1] && k[1] != k[2] && k[0] != k[2] && len(face_normal(t)) > 0.0
        })
        .copied()
        .collect()
}

/// Directed edges that are not matched by exactly one opposite edge: zero for a closed,
/// consistently wound surface.
pub fn unmatched_edges(tris: &[[RecordedVertex; 3]]) -> usize {
    let mut edges: HashMap<(Key, Key), i32> = HashMap::new();
    for t in proper(tris) {
        for i in 0..3 {
            let (a, b) = (key(t[i].position), key(t[(i + 1) % 3].position));
            *edges.entry((a, b)).or_default() += 1;
        }
    }
    edges
        .iter()
        .filter(|((a, b), n)| edges.get(&(*b, *a)).copied().unwrap_or(0) != **n || **n != 1)
        .count()
}

/// Proper triangles whose winding disagrees with their vertex normals (face normal pointing
/// against the mean vertex normal).
pub fn misoriented(tris: &[[RecordedVertex; 3]]) -> usize {
    proper(tris)
        .iter()
        .filter(|t| {
            let n = [0, 1, 2].map(|k| t[0].normal[k] + t[1].normal[k] + t[2].normal[k]);
            dot(face_normal(t), n) <= 0.0
        })
        .count()
}

/// Largest deviation of a vertex normal's length from 1.
pub fn normal_error(verts: impl Iterator<Item = RecordedVertex>) -> f32 {
    verts
        .map(|v| (len(v.normal) - 1.0).abs())
        .fold(0.0, f32::max)
}
