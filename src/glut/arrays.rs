//! Vertex/normal/texture-coordinate arrays and the draw calls freeglut issues on them
//! (glDrawArrays/glDrawElements, OpenGL 1.5 section 2.8), replayed as immediate-mode
//! primitives into a [`Sink`].

use crate::glu::sink::{mode, Sink};

/// Shape data as freeglut builds it before drawing.
#[derive(Clone, Debug, Default)]
pub struct Arrays {
    pub vertices: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    pub texcoords: Option<Vec<[f32; 2]>>,
}

impl Arrays {
    fn emit<S: Sink>(&self, s: &mut S, i: usize) {
        if let Some(t) = &self.texcoords {
            s.texcoord(t[i]);
        }
        s.normal(self.normals[i]);
        s.vertex(self.vertices[i]);
    }

    /// `glDrawArrays(mode, first, count)`.
    pub fn draw_arrays<S: Sink>(&self, s: &mut S, mode: u32, first: usize, count: usize) {
        s.begin(mode);
        for i in first..first + count {
            self.emit(s, i);
        }
        s.end();
    }

    /// `glDrawElements(mode, indices)`.
    pub fn draw_elements<S: Sink>(&self, s: &mut S, mode: u32, indices: &[u16]) {
        s.begin(mode);
        for &i in indices {
            self.emit(s, i as usize);
        }
        s.end();
    }

    /// freeglut's solid drawing: one triangle list when `parts == 1`, else `parts` triangle
    /// strips of equal length; `None` indices means every vertex in order as triangles.
    pub fn draw_solid<S: Sink>(&self, s: &mut S, indices: Option<&[u16]>, parts: usize) {
        match indices {
            None => self.draw_arrays(s, mode::TRIANGLES, 0, self.vertices.len()),
            Some(idx) if parts > 1 => {
                let per = idx.len() / parts;
                for p in idx.chunks_exact(per) {
                    self.draw_elements(s, mode::TRIANGLE_STRIP, p);
                }
            }
            Some(idx) => self.draw_elements(s, mode::TRIANGLES, idx),
        }
    }

    /// freeglut's wire drawing: `parts` primitives of `mode` (consecutive vertices when
    /// `indices` is `None`), then `parts2` line loops over `indices2`.
    #[allow(clippy::too_many_arguments)]
    pub fn draw_wire<S: Sink>(
        &self,
        s: &mut S,
        indices: Option<&[u16]>,
        parts: usize,
        per_part: usize,
        prim: u32,
        indices2: Option<&[u16]>,
        parts2: usize,
        per_part2: usize,
    ) {
        match indices {
            None => {
                for i in 0..parts {
                    self.draw_arrays(s, prim, i * per_part, per_part);
                }
            }
            Some(idx) => {
                for i in 0..parts {
                    self.draw_elements(s, prim, &idx[i * per_part..(i + 1) * per_part]);
                }
            }
        }
        if let Some(idx2) = indices2 {
            for i in 0..parts2 {
                self.draw_elements(
                    s,
                    mode::LINE_LOOP,
                    &idx2[i * per_part2..(i + 1) * per_part2],
                );
            }
        }
    }
}
