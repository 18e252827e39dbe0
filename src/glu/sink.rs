//! The small vertex-stream interface every GLU and GLUT geometry generator emits into.
//!
//! Generators are pure safe Rust; the exported `glu*`/`glut*` functions drive them with
//! [`super::gl_sink::GlSink`], which forwards each call to the library's own GL entry points
//! (glBegin/glNormal3f/glTexCoord2f/glVertex3f/glEnd, OpenGL 1.5 section 2.6). Unit tests
//! drive them with [`Recorder`].

/// Primitive modes (OpenGL 1.5 table 2.2 / `glBegin`).
pub mod mode {
    pub const POINTS: u32 = 0x0000;
    pub const LINES: u32 = 0x0001;
    pub const LINE_LOOP: u32 = 0x0002;
    pub const LINE_STRIP: u32 = 0x0003;
    pub const TRIANGLES: u32 = 0x0004;
    pub const TRIANGLE_STRIP: u32 = 0x0005;
    pub const TRIANGLE_FAN: u32 = 0x0006;
    pub const QUADS: u32 = 0x0007;
    pub const QUAD_STRIP: u32 = 0x0008;
    pub const POLYGON: u32 = 0x0009;
}

/// Receiver of an immediate-mode vertex stream: the calls a generator would make between
/// `glBegin` and `glEnd`.
pub trait Sink {
    fn begin(&mut self, mode: u32);
    fn normal(&mut self, n: [f32; 3]);
    fn texcoord(&mut self, t: [f32; 2]);
    fn vertex(&mut self, v: [f32; 3]);
    fn end(&mut self);
}

/// One vertex as recorded: the current normal and texture coordinate when it was issued.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RecordedVertex {
    pub normal: [f32; 3],
    pub texcoord: [f32; 2],
    pub position: [f32; 3],
}

/// One `glBegin`/`glEnd` pair as recorded.
#[derive(Clone, Debug, PartialEq)]
pub struct Primitive {
    pub mode: u32,
    pub vertices: Vec<RecordedVertex>,
}

/// A [`Sink`] that stores the stream, tracking the current normal and texture coordinate the
/// way GL does (section 2.7: they persist until changed). Used by the unit tests.
#[derive(Clone, Debug)]
pub struct Recorder {
    pub prims: Vec<Primitive>,
    pub current_normal: [f32; 3],
    pub current_texcoord: [f32; 2],
    open: bool,
}

impl Default for Recorder {
    fn default() -> Self {
        Recorder {
            prims: Vec::new(),
            current_normal: [0.0, 0.0, 1.0],
            current_texcoord: [0.0, 0.0],
            open: false,
        }
    }
}

impl Recorder {
    pub fn new() -> Self {
        Self::default()
    }

    /// Total number of vertices over all primitives.
    pub fn vertex_count(&self) -> usize {
        self.prims.iter().map(|p| p.vertices.len()).sum()
    }

    /// Every filled primitive decomposed into triangles (section 2.6.1 decomposition rules,
    /// with the orientation each triangle has when rasterized: strips alternate, quads split
    /// as (v0,v1,v2),(v0,v2,v3), quad strips as (v2i, v2i+1, v2i+3),(v2i, v2i+3, v2i+2)).
    pub fn triangles(&self) -> Vec<[RecordedVertex; 3]> {
        let mut out = Vec::new();
        for p in &self.prims {
            let v = &p.vertices;
            match p.mode {
                mode::TRIANGLES => {
                    for t in v.chunks_exact(3) {
                        out.push([t[0], t[1], t[2]]);
                    }
                }
                mode::TRIANGLE_STRIP => {
                    for i in 2..v.len() {
                        if i % 2 == 0 {
                            out.push([v[i - 2], v[i - 1], v[i]]);
                        } else {
                            out.push([v[i - 1], v[i - 2], v[i]]);
                        }
                    }
                }
                mode::TRIANGLE_FAN | mode::POLYGON => {
                    for i in 2..v.len() {
                        out.push([v[0], v[i - 1], v[i]]);
                    }
                }
                mode::QUADS => {
                    for q in v.chunks_exact(4) {
                        out.push([q[0], q[1], q[2]]);
                        out.push([q[0], q[2], q[3]]);
                    }
                }
                mode::QUAD_STRIP => {
                    let mut i = 0;
                    while i + 3 < v.len() {
                        out.push([v[i], v[i + 1], v[i + 3]]);
                        out.push([v[i], v[i + 3], v[i + 2]]);
                        i += 2;
                    }
                }
                _ => {}
            }
        }
        out
    }
}

impl Sink for Recorder {
    fn begin(&mut self, mode: u32) {
        assert!(!self.open, "nested begin");
        self.open = true;
        self.prims.push(Primitive {
            mode,
            vertices: Vec::new(),
        });
    }
    fn normal(&mut self, n: [f32; 3]) {
        self.current_normal = n;
    }
    fn texcoord(&mut self, t: [f32; 2]) {
        self.current_texcoord = t;
    }
    fn vertex(&mut self, v: [f32; 3]) {
        assert!(self.open, "vertex outside begin/end");
        let rv = RecordedVertex {
            normal: self.current_normal,
            texcoord: self.current_texcoord,
            position: v,
        };
        self.prims
            .last_mut()
            .expect("open primitive")
            .vertices
            .push(rv);
    }
    fn end(&mut self) {
        assert!(self.open, "end without begin");
        self.open = false;
    }
}

/// Small vector helpers shared by the generators' tests.
pub mod vec3 {
    pub fn sub(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
    }
    pub fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }
    pub fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }
    pub fn len(a: [f32; 3]) -> f32 {
        dot(a, a).sqrt()
    }
}
