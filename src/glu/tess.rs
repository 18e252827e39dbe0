//! The GLU polygon tessellator (GLU 1.3 chapter 5), pure safe Rust.
//!
//! [`Tessellator`] is the object behind a `GLUtesselator*`: its properties (section 5.3), the
//! begin/contour/vertex/end state machine with the error recovery every GLU implementation
//! performs (a missing begin or end is reported through the error callback and then supplied),
//! and the contours of the polygon being defined. [`tessellate`] turns the contours into
//! output primitives:
//!
//! 1. the polygon normal is the one given with gluTessNormal, else computed (Newell's method,
//!    oriented so that the polygon's total signed area is positive), and the vertices are
//!    projected onto the coordinate plane most perpendicular to it and snapped to a fine
//!    integer grid, on which every geometric test is exact ([`geometry`]);
//! 2. the contours are snap rounded into a planar arrangement, split at every vertex lying
//!    on an edge and at every crossing, whose edges carry the net number of contour edges
//!    running along them ([`arrangement`]); each crossing becomes a new vertex, made by the
//!    combine callback;
//! 3. a sweep over the arrangement gives the winding number of the regions on both sides of
//!    every edge ([`sweep::windings`]); the winding rule decides which regions are interior,
//!    and the edges between an interior and an exterior region are the polygon's boundary;
//! 4. for GLU_TESS_BOUNDARY_ONLY, the boundary cycles are the output (GL_LINE_LOOP, exterior
//!    contours counter-clockwise and holes clockwise with respect to the normal); otherwise a
//!    second sweep adds diagonals until every interior region is monotone
//!    ([`sweep::regularize`]), the regions are traced ([`faces`]) and triangulated
//!    ([`monotone`]). Triangles are output counter-clockwise with respect to the normal, as
//!    one GL_TRIANGLES primitive, each vertex carrying the edge flag of the edge that follows
//!    it (true on the polygon boundary, false on the added diagonals).
//!
//! The C entry points (`gluNewTess` ...) are in [`super::exports_tess`].

pub mod arrangement;
pub mod faces;
pub mod geometry;
pub mod monotone;
pub mod sweep;
#[cfg(test)]
mod tests;

// Callback names (GLU 1.3 section 5.2); the GLU 1.1 names are aliases.
pub const GLU_TESS_BEGIN: u32 = 100100;
pub const GLU_TESS_VERTEX: u32 = 100101;
pub const GLU_TESS_END: u32 = 100102;
pub const GLU_TESS_ERROR: u32 = 100103;
pub const GLU_TESS_EDGE_FLAG: u32 = 100104;
pub const GLU_TESS_COMBINE: u32 = 100105;
pub const GLU_TESS_BEGIN_DATA: u32 = 100106;
pub const GLU_TESS_VERTEX_DATA: u32 = 100107;
pub const GLU_TESS_END_DATA: u32 = 100108;
pub const GLU_TESS_ERROR_DATA: u32 = 100109;
pub const GLU_TESS_EDGE_FLAG_DATA: u32 = 100110;
pub const GLU_TESS_COMBINE_DATA: u32 = 100111;

// Properties (section 5.3).
pub const GLU_TESS_WINDING_RULE: u32 = 100140;
pub const GLU_TESS_BOUNDARY_ONLY: u32 = 100141;
pub const GLU_TESS_TOLERANCE: u32 = 100142;

// Winding rules.
pub const GLU_TESS_WINDING_ODD: u32 = 100130;
pub const GLU_TESS_WINDING_NONZERO: u32 = 100131;
pub const GLU_TESS_WINDING_POSITIVE: u32 = 100132;
pub const GLU_TESS_WINDING_NEGATIVE: u32 = 100133;
pub const GLU_TESS_WINDING_ABS_GEQ_TWO: u32 = 100134;

// Errors (section 5.6, GLU_TESS_ERROR1..6), plus the general GLU errors.
pub const GLU_TESS_MISSING_BEGIN_POLYGON: u32 = 100151;
pub const GLU_TESS_MISSING_BEGIN_CONTOUR: u32 = 100152;
pub const GLU_TESS_MISSING_END_POLYGON: u32 = 100153;
pub const GLU_TESS_MISSING_END_CONTOUR: u32 = 100154;
pub const GLU_TESS_COORD_TOO_LARGE: u32 = 100155;
pub const GLU_TESS_NEED_COMBINE_CALLBACK: u32 = 100156;
pub const GLU_INVALID_ENUM: u32 = 100900;
pub const GLU_INVALID_VALUE: u32 = 100901;

/// The largest coordinate magnitude accepted by gluTessVertex (`GLU_TESS_MAX_COORD`); larger
/// ones are clamped and reported as GLU_TESS_COORD_TOO_LARGE.
pub const GLU_TESS_MAX_COORD: f64 = 1.0e150;

/// `GL_TRIANGLES` and `GL_LINE_LOOP`, the output primitive types.
pub const GL_TRIANGLES: u32 = 0x0004;
pub const GL_LINE_LOOP: u32 = 0x0002;

/// Which regions are interior, from their winding number (section 5.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WindingRule {
    Odd,
    NonZero,
    Positive,
    Negative,
    AbsGeqTwo,
}

impl WindingRule {
    pub fn from_glu(value: u32) -> Option<Self> {
        Some(match value {
            GLU_TESS_WINDING_ODD => WindingRule::Odd,
            GLU_TESS_WINDING_NONZERO => WindingRule::NonZero,
            GLU_TESS_WINDING_POSITIVE => WindingRule::Positive,
            GLU_TESS_WINDING_NEGATIVE => WindingRule::Negative,
            GLU_TESS_WINDING_ABS_GEQ_TWO => WindingRule::AbsGeqTwo,
            _ => return None,
        })
    }

    pub fn to_glu(self) -> u32 {
        match self {
            WindingRule::Odd => GLU_TESS_WINDING_ODD,
            WindingRule::NonZero => GLU_TESS_WINDING_NONZERO,
            WindingRule::Positive => GLU_TESS_WINDING_POSITIVE,
            WindingRule::Negative => GLU_TESS_WINDING_NEGATIVE,
            WindingRule::AbsGeqTwo => GLU_TESS_WINDING_ABS_GEQ_TWO,
        }
    }

    /// Whether a region of winding number `w` is interior.
    pub fn inside(self, w: i32) -> bool {
        match self {
            WindingRule::Odd => w % 2 != 0,
            WindingRule::NonZero => w != 0,
            WindingRule::Positive => w > 0,
            WindingRule::Negative => w < 0,
            WindingRule::AbsGeqTwo => w.unsigned_abs() >= 2,
        }
    }
}

/// One vertex given with gluTessVertex: its coordinates and its number in the polygon (the
/// n-th vertex of the polygon has id n; the caller keeps the vertex data by id).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputVertex {
    pub coords: [f64; 3],
    pub id: usize,
}

/// What [`tessellate`] needs besides the contours.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    pub rule: WindingRule,
    pub boundary_only: bool,
    /// The gluTessNormal normal; all zero means "compute it".
    pub normal: [f64; 3],
}

/// An output vertex: one of the input vertices, or the k-th new (combined) vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VRef {
    Input(usize),
    New(usize),
}

/// A vertex the tessellator creates at an edge intersection. The combine callback receives
/// `coords`, the data of the four endpoints of the two crossing edges (`sources`, input ids)
/// and `weights` (summing to 1, with `coords` = the weighted sum of the endpoints).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewVertex {
    pub coords: [f64; 3],
    pub sources: [usize; 4],
    pub weights: [f32; 4],
}

/// One begin/end pair of output: its type and its vertices, each with the edge flag of the
/// edge that follows it (meaningful for GL_TRIANGLES only).
#[derive(Clone, Debug, PartialEq)]
pub struct Primitive {
    pub mode: u32,
    pub vertices: Vec<(VRef, bool)>,
}

/// Everything one gluTessEndPolygon produces: the new vertices, to be combined first, then
/// the primitives.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Output {
    pub new_vertices: Vec<NewVertex>,
    pub primitives: Vec<Primitive>,
}

/// Tessellates `contours` (section 5.1): see the module documentation for the method.
pub fn tessellate(contours: &[Vec<InputVertex>], opts: &Options) -> Output {
    let normal = geometry::choose_normal(contours, opts.normal);
    let axes = geometry::projection_axes(normal);
    let graph = arrangement::build(contours, axes);
    let windings = sweep::windings(&graph.pos, &graph.edges);

    // The boundary: edges with an interior region on one side only, directed with the
    // interior on their left.
    let boundary: Vec<sweep::BoundaryEdge> = graph
        .edges
        .iter()
        .zip(&windings)
        .filter_map(|(e, w)| {
            let left_of_up = opts.rule.inside(w[0]);
            let left_of_down = opts.rule.inside(w[1]);
            (left_of_up != left_of_down).then_some(sweep::BoundaryEdge {
                lo: e.lo,
                hi: e.hi,
                up: left_of_up,
            })
        })
        .collect();

    let mut out = Output {
        new_vertices: graph.new_vertices.clone(),
        primitives: Vec::new(),
    };
    if boundary.is_empty() {
        return out;
    }
    if opts.boundary_only {
        for cycle in faces::interior_cycles(&graph.pos, &boundary, &[]) {
            out.primitives.push(Primitive {
                mode: GL_LINE_LOOP,
                vertices: cycle.iter().map(|c| (graph.vref[c.vertex], true)).collect(),
            });
        }
        return out;
    }
    let diagonals = sweep::regularize(&graph.pos, &boundary);
    let mut triangles: Vec<(VRef, bool)> = Vec::new();
    for cycle in faces::interior_cycles(&graph.pos, &boundary, &diagonals) {
        for tri in monotone::triangulate(&graph.pos, &cycle) {
            triangles.extend(tri.iter().map(|&(v, flag)| (graph.vref[v], flag)));
        }
    }
    if !triangles.is_empty() {
        out.primitives.push(Primitive {
            mode: GL_TRIANGLES,
            vertices: triangles,
        });
    }
    out
}

/// Where the polygon definition stands (section 5.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum State {
    Dormant,
    InPolygon,
    InContour,
}

/// The tessellation object: properties, definition state and the polygon being defined.
/// Errors are queued and taken by the caller ([`Tessellator::take_errors`]), which reports
/// them through the error callback.
#[derive(Clone, Debug)]
pub struct Tessellator {
    state: State,
    pub rule: WindingRule,
    pub boundary_only: bool,
    /// GLU_TESS_TOLERANCE: kept and reported. Feature merging is optional (section 5.3);
    /// vertices merge only when they fall on one cell of the snapping grid, 2^-40 of the
    /// polygon's size.
    pub tolerance: f64,
    pub normal: [f64; 3],
    contours: Vec<Vec<InputVertex>>,
    vertex_count: usize,
    errors: Vec<u32>,
}

impl Default for Tessellator {
    /// The initial values of section 5.3: GLU_TESS_WINDING_ODD, not boundary only, tolerance
    /// 0, normal (0, 0, 0).
    fn default() -> Self {
        Tessellator {
            state: State::Dormant,
            rule: WindingRule::Odd,
            boundary_only: false,
            tolerance: 0.0,
            normal: [0.0; 3],
            contours: Vec::new(),
            vertex_count: 0,
            errors: Vec::new(),
        }
    }
}

impl Tessellator {
    pub fn state(&self) -> State {
        self.state
    }

    /// Queues an error raised outside the tessellator (an unknown callback name).
    pub fn raise(&mut self, code: u32) {
        self.errors.push(code);
    }

    /// The errors raised since the last call, oldest first.
    pub fn take_errors(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.errors)
    }

    fn start_polygon(&mut self) {
        self.state = State::InPolygon;
        self.contours.clear();
        self.vertex_count = 0;
    }

    /// Moves to `target` the way a correct program would have, reporting each missing call:
    /// a missing begin is supplied; a missing gluTessEndContour is supplied; a missing
    /// gluTessEndPolygon discards the polygon.
    fn require(&mut self, target: State) {
        while self.state != target {
            match (self.state < target, self.state) {
                (true, State::Dormant) => {
                    self.errors.push(GLU_TESS_MISSING_BEGIN_POLYGON);
                    self.start_polygon();
                }
                (true, _) => {
                    self.errors.push(GLU_TESS_MISSING_BEGIN_CONTOUR);
                    self.contours.push(Vec::new());
                    self.state = State::InContour;
                }
                (false, State::InContour) => {
                    self.errors.push(GLU_TESS_MISSING_END_CONTOUR);
                    self.state = State::InPolygon;
                }
                (false, _) => {
                    self.errors.push(GLU_TESS_MISSING_END_POLYGON);
                    self.contours.clear();
                    self.state = State::Dormant;
                }
            }
        }
    }

    pub fn begin_polygon(&mut self) {
        self.require(State::Dormant);
        self.start_polygon();
    }

    pub fn begin_contour(&mut self) {
        self.require(State::InPolygon);
        self.contours.push(Vec::new());
        self.state = State::InContour;
    }

    /// Adds a vertex to the current contour and returns its id. Coordinates beyond
    /// ±[`GLU_TESS_MAX_COORD`] are clamped (GLU_TESS_COORD_TOO_LARGE); a NaN is taken as 0.
    pub fn vertex(&mut self, coords: [f64; 3]) -> usize {
        self.require(State::InContour);
        let mut too_large = false;
        let coords = coords.map(|c| {
            if c.is_nan() {
                0.0
            } else if c.abs() > GLU_TESS_MAX_COORD {
                too_large = true;
                c.clamp(-GLU_TESS_MAX_COORD, GLU_TESS_MAX_COORD)
            } else {
                c
            }
        });
        if too_large {
            self.errors.push(GLU_TESS_COORD_TOO_LARGE);
        }
        let id = self.vertex_count;
        self.vertex_count += 1;
        if let Some(c) = self.contours.last_mut() {
            c.push(InputVertex { coords, id });
        }
        id
    }

    pub fn end_contour(&mut self) {
        self.require(State::InContour);
        self.state = State::InPolygon;
    }

    /// Ends the polygon and tessellates it.
    pub fn end_polygon(&mut self) -> Output {
        self.require(State::InPolygon);
        self.state = State::Dormant;
        let contours = std::mem::take(&mut self.contours);
        tessellate(
            &contours,
            &Options {
                rule: self.rule,
                boundary_only: self.boundary_only,
                normal: self.normal,
            },
        )
    }

    /// Before deletion: a polygon still being defined is abandoned, with the errors a missing
    /// end raises.
    pub fn abandon(&mut self) {
        self.require(State::Dormant);
    }

    /// gluTessProperty: GLU_INVALID_ENUM for an unknown property, GLU_INVALID_VALUE for a
    /// value out of range (the property then keeps its value).
    pub fn set_property(&mut self, which: u32, value: f64) {
        match which {
            GLU_TESS_WINDING_RULE => {
                let rule = (value.fract() == 0.0 && (0.0..=u32::MAX as f64).contains(&value))
                    .then(|| WindingRule::from_glu(value as u32))
                    .flatten();
                match rule {
                    Some(r) => self.rule = r,
                    None => self.errors.push(GLU_INVALID_VALUE),
                }
            }
            GLU_TESS_BOUNDARY_ONLY => self.boundary_only = value != 0.0,
            GLU_TESS_TOLERANCE => {
                if (0.0..=1.0).contains(&value) {
                    self.tolerance = value;
                } else {
                    self.errors.push(GLU_INVALID_VALUE);
                }
            }
            _ => self.errors.push(GLU_INVALID_ENUM),
        }
    }

    /// gluGetTessProperty: the value, or 0 and GLU_INVALID_ENUM for an unknown property.
    pub fn get_property(&mut self, which: u32) -> f64 {
        match which {
            GLU_TESS_WINDING_RULE => self.rule.to_glu() as f64,
            GLU_TESS_BOUNDARY_ONLY => f64::from(u8::from(self.boundary_only)),
            GLU_TESS_TOLERANCE => self.tolerance,
            _ => {
                self.errors.push(GLU_INVALID_ENUM);
                0.0
            }
        }
    }
}
