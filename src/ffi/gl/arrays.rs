//! Vertex arrays (OpenGL 1.5, section 2.8): client-side pointers, and the draw
//! calls that read them.
//!
//! Array state holds raw client pointers, so it lives here in the C layer, not in
//! the core. Every array element is decoded with the component conversions of
//! table 2.9. A draw fills the batch one attribute array at a time (the common
//! float layouts read directly); while a display list is compiled the elements go
//! through the same current-attribute and `glVertex` path immediate mode uses
//! ("arrays compiled into a list take their values at compile time"), so drawing,
//! lighting and compilation behave exactly as for `glBegin`.

use super::*;
use crate::core::types::Primitive;
use crate::core::{Context, GlError};
use crate::ffi::current::{outside, with_os};
use glam::{Vec3, Vec4};

pub const GL_VERTEX_ARRAY: GLenum = 0x8074;
pub const GL_NORMAL_ARRAY: GLenum = 0x8075;
pub const GL_COLOR_ARRAY: GLenum = 0x8076;
pub const GL_INDEX_ARRAY: GLenum = 0x8077;
pub const GL_TEXTURE_COORD_ARRAY: GLenum = 0x8078;
pub const GL_EDGE_FLAG_ARRAY: GLenum = 0x8079;

/// One client array.
#[derive(Clone, Copy, Debug)]
pub struct ClientArray {
    pub enabled: bool,
    pub size: i32,
    pub ty: GLenum,
    pub stride: i32,
    pub ptr: *const u8,
}

impl ClientArray {
    const fn new(size: i32, ty: GLenum) -> Self {
        ClientArray {
            enabled: false,
            size,
            ty,
            stride: 0,
            ptr: std::ptr::null(),
        }
    }

    fn elem_bytes(&self) -> usize {
        let t = match self.ty {
            GL_BYTE | GL_UNSIGNED_BYTE => 1,
            GL_SHORT | GL_UNSIGNED_SHORT => 2,
            GL_DOUBLE => 8,
            _ => 4,
        };
        t * self.size as usize
    }

    fn step(&self) -> usize {
        if self.stride > 0 {
            self.stride as usize
        } else {
            self.elem_bytes()
        }
    }

    /// Reads element `i` as up to four floats (missing ones from `default`).
    ///
    /// # Safety
    /// The array's pointer must cover element `i`.
    unsafe fn read(&self, i: usize, normalized: bool, default: [f32; 4]) -> [f32; 4] {
        let base = self.ptr.wrapping_add(i * self.step());
        let mut out = default;
        for (k, o) in out.iter_mut().enumerate().take(self.size as usize) {
            // SAFETY: the caller guarantees element i lies in the client's array.
            *o = unsafe {
                match self.ty {
                    GL_BYTE => {
                        let v = *(base.add(k) as *const i8);
                        if normalized {
                            v.unit()
                        } else {
                            v as f32
                        }
                    }
                    GL_UNSIGNED_BYTE => {
                        let v = *base.add(k);
                        if normalized {
                            v.unit()
                        } else {
                            v as f32
                        }
                    }
                    GL_SHORT => {
                        let v = (base.add(2 * k) as *const i16).read_unaligned();
                        if normalized {
                            v.unit()
                        } else {
                            v as f32
                        }
                    }
                    GL_UNSIGNED_SHORT => {
                        let v = (base.add(2 * k) as *const u16).read_unaligned();
                        if normalized {
                            v.unit()
                        } else {
                            v as f32
                        }
                    }
                    GL_INT => {
                        let v = (base.add(4 * k) as *const i32).read_unaligned();
                        if normalized {
                            v.unit()
                        } else {
                            v as f32
                        }
                    }
                    GL_UNSIGNED_INT => {
                        let v = (base.add(4 * k) as *const u32).read_unaligned();
                        if normalized {
                            v.unit()
                        } else {
                            v as f32
                        }
                    }
                    GL_DOUBLE => (base.add(8 * k) as *const f64).read_unaligned() as f32,
                    _ => (base.add(4 * k) as *const f32).read_unaligned(),
                }
            };
        }
        out
    }
}

/// All client arrays of a context (`glPushClientAttrib` saves this).
#[derive(Clone, Copy, Debug)]
pub struct ClientArrays {
    pub vertex: ClientArray,
    pub normal: ClientArray,
    pub color: ClientArray,
    pub texcoord: ClientArray,
    pub edge_flag: ClientArray,
    pub index: ClientArray,
}

impl Default for ClientArrays {
    fn default() -> Self {
        ClientArrays {
            vertex: ClientArray::new(4, GL_FLOAT),
            normal: ClientArray::new(3, GL_FLOAT),
            color: ClientArray::new(4, GL_FLOAT),
            texcoord: ClientArray::new(4, GL_FLOAT),
            edge_flag: ClientArray::new(1, GL_UNSIGNED_BYTE),
            index: ClientArray::new(1, GL_FLOAT),
        }
    }
}

impl ClientArrays {
    fn get_mut(&mut self, cap: GLenum) -> Option<&mut ClientArray> {
        Some(match cap {
            GL_VERTEX_ARRAY => &mut self.vertex,
            GL_NORMAL_ARRAY => &mut self.normal,
            GL_COLOR_ARRAY => &mut self.color,
            GL_TEXTURE_COORD_ARRAY => &mut self.texcoord,
            GL_EDGE_FLAG_ARRAY => &mut self.edge_flag,
            GL_INDEX_ARRAY => &mut self.index,
            _ => return None,
        })
    }

    pub(crate) fn get(&self, cap: GLenum) -> Option<&ClientArray> {
        Some(match cap {
            GL_VERTEX_ARRAY => &self.vertex,
            GL_NORMAL_ARRAY => &self.normal,
            GL_COLOR_ARRAY => &self.color,
            GL_TEXTURE_COORD_ARRAY => &self.texcoord,
            GL_EDGE_FLAG_ARRAY => &self.edge_flag,
            GL_INDEX_ARRAY => &self.index,
            _ => return None,
        })
    }

    /// Enabled arrays must have a pointer; a null one is `GL_INVALID_OPERATION` here
    /// (real drivers would read address 0).
    fn check(&self) -> Result<(), GlError> {
        for a in [
            &self.vertex,
            &self.normal,
            &self.color,
            &self.texcoord,
            &self.edge_flag,
        ] {
            if a.enabled && a.ptr.is_null() {
                return Err(GlError::InvalidOperation);
            }
        }
        Ok(())
    }

    /// Transfers element `i` (section 2.8, `ArrayElement`).
    ///
    /// # Safety
    /// Every enabled array must cover element `i`.
    unsafe fn element(&self, c: &mut Context, i: usize) {
        // SAFETY (each read): forwarded caller contract.
        unsafe {
            if self.edge_flag.enabled {
                c.edge_flag_command(*self.edge_flag.ptr.add(i * self.edge_flag.step()) != 0);
            }
            if self.texcoord.enabled {
                c.texcoord_command(Vec4::from_array(self.texcoord.read(
                    i,
                    false,
                    [0.0, 0.0, 0.0, 1.0],
                )));
            }
            if self.color.enabled {
                c.color_command(Vec4::from_array(self.color.read(
                    i,
                    true,
                    [0.0, 0.0, 0.0, 1.0],
                )));
            }
            if self.normal.enabled {
                let n = self.normal.read(i, true, [0.0; 4]);
                c.normal_command(Vec3::new(n[0], n[1], n[2]));
            }
            if self.vertex.enabled {
                c.vertex(Vec4::from_array(self.vertex.read(
                    i,
                    false,
                    [0.0, 0.0, 0.0, 1.0],
                )));
            }
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn set_pointer(
    name: &str,
    which: GLenum,
    size: i32,
    ty: GLenum,
    stride: i32,
    ptr: *const GLvoid,
    sizes: &[i32],
    types: &[GLenum],
) {
    with_os(name, |os| {
        if !sizes.contains(&size) || stride < 0 {
            return Err(GlError::InvalidValue);
        }
        if !types.contains(&ty) {
            return Err(GlError::InvalidEnum);
        }
        let a = os.arrays.get_mut(which).expect("known array");
        a.size = size;
        a.ty = ty;
        a.stride = stride;
        a.ptr = ptr as *const u8;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glVertexPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    set_pointer(
        "glVertexPointer",
        GL_VERTEX_ARRAY,
        size,
        ty,
        stride,
        ptr,
        &[2, 3, 4],
        &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE],
    )
}

#[no_mangle]
pub extern "C" fn glNormalPointer(ty: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    set_pointer(
        "glNormalPointer",
        GL_NORMAL_ARRAY,
        3,
        ty,
        stride,
        ptr,
        &[3],
        &[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE],
    )
}

#[no_mangle]
pub extern "C" fn glColorPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    let types = [
        GL_BYTE,
        GL_UNSIGNED_BYTE,
        GL_SHORT,
        GL_UNSIGNED_SHORT,
        GL_INT,
        GL_UNSIGNED_INT,
        GL_FLOAT,
        GL_DOUBLE,
    ];
    set_pointer(
        "glColorPointer",
        GL_COLOR_ARRAY,
        size,
        ty,
        stride,
        ptr,
        &[3, 4],
        &types,
    )
}

#[no_mangle]
pub extern "C" fn glTexCoordPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    set_pointer(
        "glTexCoordPointer",
        GL_TEXTURE_COORD_ARRAY,
        size,
        ty,
        stride,
        ptr,
        &[1, 2, 3, 4],
        &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE],
    )
}

#[no_mangle]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, ptr: *const GLvoid) {
    set_pointer(
        "glEdgeFlagPointer",
        GL_EDGE_FLAG_ARRAY,
        1,
        GL_UNSIGNED_BYTE,
        stride,
        ptr,
        &[1],
        &[GL_UNSIGNED_BYTE],
    )
}

/// Colour-index arrays are accepted (RGBA mode never reads them).
#[no_mangle]
pub extern "C" fn glIndexPointer(ty: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    set_pointer(
        "glIndexPointer",
        GL_INDEX_ARRAY,
        1,
        ty,
        stride,
        ptr,
        &[1],
        &[GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE],
    )
}

fn client_state(name: &str, cap: GLenum, on: bool) {
    with_os(name, |os| {
        let a = os.arrays.get_mut(cap).ok_or(GlError::InvalidEnum)?;
        a.enabled = on;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glEnableClientState(cap: GLenum) {
    client_state("glEnableClientState", cap, true)
}

#[no_mangle]
pub extern "C" fn glDisableClientState(cap: GLenum) {
    client_state("glDisableClientState", cap, false)
}

/// `glArrayElement`: allowed between `glBegin` and `glEnd`.
///
/// # Safety
/// The enabled arrays must cover element `i`.
#[no_mangle]
pub unsafe extern "C" fn glArrayElement(i: GLint) {
    with_os("glArrayElement", |os| {
        if i < 0 {
            return Err(GlError::InvalidValue);
        }
        os.arrays.check()?;
        let arrays = os.arrays;
        // SAFETY: the caller's arrays cover element i.
        unsafe { arrays.element(&mut os.gl, i as usize) };
        Ok(())
    })
}

/// Where a draw call's array elements come from.
#[derive(Clone, Copy)]
enum Source {
    /// `glDrawArrays`: elements `first ..`.
    Range(usize),
    /// `glDrawElements`: an index array of type `ty` (checked by the caller).
    Indices(*const u8, GLenum),
}

impl Source {
    /// The element number of vertex `k` of the draw.
    ///
    /// # Safety
    /// For `Indices`, the array must hold more than `k` indices.
    unsafe fn element(self, k: usize) -> usize {
        match self {
            Source::Range(first) => first + k,
            // SAFETY: forwarded caller contract.
            Source::Indices(p, ty) => unsafe { index_at(p, ty, k) },
        }
    }
}

/// The elements the vertices of a batch are fetched from, in order.
#[derive(Clone, Copy)]
enum Fetch<'a> {
    /// `count` consecutive elements from `first`.
    Range(usize, usize),
    /// The listed elements.
    List(&'a [u32]),
}

impl Fetch<'_> {
    fn len(&self) -> usize {
        match self {
            Fetch::Range(_, n) => *n,
            Fetch::List(l) => l.len(),
        }
    }

    #[inline(always)]
    fn for_each(self, mut f: impl FnMut(usize)) {
        match self {
            Fetch::Range(first, n) => (first..first + n).for_each(f),
            Fetch::List(l) => l.iter().for_each(|&i| f(i as usize)),
        }
    }
}

impl ClientArray {
    /// Appends the elements of `fetch` to `out`, each as [`ClientArray::read`]
    /// decodes it and `conv` converts it; the common float layouts are read
    /// directly, without the per-component type dispatch.
    ///
    /// # Safety
    /// The array's pointer must cover every element of `fetch`.
    unsafe fn gather<T>(
        &self,
        fetch: Fetch,
        normalized: bool,
        default: [f32; 4],
        out: &mut Vec<T>,
        conv: impl Fn([f32; 4]) -> T,
    ) {
        out.reserve(fetch.len());
        let step = self.step();
        let at = |i: usize| self.ptr.wrapping_add(i * step);
        // SAFETY (each read): forwarded caller contract; unaligned reads of the
        // element's components, which lie in the client's array.
        match (self.ty, self.size) {
            (GL_FLOAT, 3) => fetch.for_each(|i| {
                let v = unsafe { (at(i) as *const [f32; 3]).read_unaligned() };
                out.push(conv([v[0], v[1], v[2], default[3]]));
            }),
            (GL_FLOAT, 4) => fetch.for_each(|i| {
                let v = unsafe { (at(i) as *const [f32; 4]).read_unaligned() };
                out.push(conv(v));
            }),
            (GL_FLOAT, 2) => fetch.for_each(|i| {
                let v = unsafe { (at(i) as *const [f32; 2]).read_unaligned() };
                out.push(conv([v[0], v[1], default[2], default[3]]));
            }),
            _ => fetch.for_each(|i| out.push(conv(unsafe { self.read(i, normalized, default) }))),
        }
    }
}

/// Reads `n` indices of type `ty` into `out`, returning the smallest and largest.
///
/// # Safety
/// `p` must hold `n` indices of type `ty`.
unsafe fn read_indices(p: *const u8, ty: GLenum, n: usize, out: &mut Vec<u32>) -> (u32, u32) {
    out.clear();
    out.reserve(n);
    // SAFETY (each read): forwarded caller contract.
    match ty {
        GL_UNSIGNED_BYTE => out.extend((0..n).map(|k| unsafe { *p.add(k) } as u32)),
        GL_UNSIGNED_SHORT => out.extend(
            (0..n).map(|k| unsafe { (p.add(2 * k) as *const u16).read_unaligned() } as u32),
        ),
        _ => out.extend((0..n).map(|k| unsafe { (p.add(4 * k) as *const u32).read_unaligned() })),
    }
    min_max(out)
}

/// The smallest and largest of `v` (`(u32::MAX, 0)` when empty).
fn min_max(v: &[u32]) -> (u32, u32) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked just above).
        return unsafe { min_max_avx2(v) };
    }
    min_max_plain(v)
}

/// [`min_max`] as plain loops: lane-wise minima and maxima the compiler
/// vectorizes where unsigned 32-bit minimum instructions exist.
#[inline(always)]
fn min_max_plain(v: &[u32]) -> (u32, u32) {
    let (mut lo, mut hi) = ([u32::MAX; 8], [0u32; 8]);
    let chunks = v.chunks_exact(8);
    let rest = chunks.remainder();
    for c in chunks {
        for k in 0..8 {
            lo[k] = lo[k].min(c[k]);
            hi[k] = hi[k].max(c[k]);
        }
    }
    for (k, &i) in rest.iter().enumerate() {
        lo[k] = lo[k].min(i);
        hi[k] = hi[k].max(i);
    }
    (
        lo.iter().fold(u32::MAX, |a, &b| a.min(b)),
        hi.iter().fold(0, |a, &b| a.max(b)),
    )
}

/// [`min_max_plain`] compiled for AVX2 (x86-64's baseline SSE2 has no unsigned
/// 32-bit minimum).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn min_max_avx2(v: &[u32]) -> (u32, u32) {
    min_max_plain(v)
}

/// Draws `count` vertices from `src` as `mode`. An indexed draw whose
/// referenced elements are compact fetches each of them once (Mesa's vertex
/// cache does the same: each is transformed and lit once) and assembles the
/// primitives through the index stream.
fn draw(name: &str, mode: GLenum, count: i32, src: Source) {
    with_os(name, |os| {
        let prim = Primitive::from_gl(mode).ok_or(GlError::InvalidEnum)?;
        if count < 0 {
            return Err(GlError::InvalidValue);
        }
        if os.gl.in_begin_end() {
            return Err(GlError::InvalidOperation);
        }
        os.arrays.check()?;
        if count == 0 || !os.arrays.vertex.enabled {
            return Ok(());
        }
        let arrays = os.arrays;
        let c = &mut os.gl;
        // The current attributes are left as they were (as Mesa does; the spec
        // leaves them undefined after a vertex-array draw).
        let saved = c.current;
        c.begin(prim)?;
        let n = count as usize;
        if c.is_compiling() {
            for k in 0..n {
                // SAFETY: the GL contract for DrawArrays/DrawElements: every enabled
                // array covers every element the call references.
                unsafe { arrays.element(c, src.element(k)) };
            }
        } else {
            // SAFETY: as above, the index array holds `count` indices and every
            // enabled array covers every element referenced.
            unsafe { gather_batch(c, &arrays, src, n) };
        }
        let r = c.end();
        if !c.is_compiling() {
            c.current = saved;
        }
        r
    })
}

/// Fills the open batch of `c` with the `n` vertices of `src`, one attribute
/// array at a time; disabled arrays take the current values.
///
/// # Safety
/// For `Source::Indices` the index array holds `n` indices; every enabled array
/// covers every element referenced.
unsafe fn gather_batch(c: &mut Context, arrays: &ClientArrays, src: Source, n: usize) {
    let cur = c.current;
    c.batch.settle();
    let mut list = Vec::new();
    let fetch = match src {
        Source::Range(first) => Fetch::Range(first, n),
        Source::Indices(p, ty) => {
            list = c.batch.take_spare_indices();
            // SAFETY: forwarded caller contract.
            let (lo, hi) = unsafe { read_indices(p, ty, n, &mut list) };
            // Index only when the referenced range is compact enough to be worth it.
            if ((hi - lo) as usize) < 4 * n + 64 {
                if lo != 0 {
                    list.iter_mut().for_each(|i| *i -= lo);
                }
                Fetch::Range(lo as usize, (hi - lo) as usize + 1)
            } else {
                Fetch::List(&list)
            }
        }
    };
    let m = fetch.len();
    let b = &mut c.batch;
    // SAFETY (each gather): forwarded caller contract.
    unsafe {
        arrays.vertex.gather(
            fetch,
            false,
            [0.0, 0.0, 0.0, 1.0],
            &mut b.positions,
            Vec4::from_array,
        );
        if arrays.normal.enabled {
            arrays
                .normal
                .gather(fetch, true, [0.0; 4], &mut b.normals, |n| {
                    Vec3::new(n[0], n[1], n[2])
                });
        } else {
            b.normals.resize(m, cur.normal);
        }
        if arrays.color.enabled {
            let d = [0.0, 0.0, 0.0, 1.0];
            arrays
                .color
                .gather(fetch, true, d, &mut b.colors, Vec4::from_array);
        } else {
            b.colors.resize(m, cur.color);
        }
        if arrays.texcoord.enabled {
            let d = [0.0, 0.0, 0.0, 1.0];
            arrays
                .texcoord
                .gather(fetch, false, d, &mut b.texcoords, Vec4::from_array);
        } else {
            b.texcoords.resize(m, cur.texcoord);
        }
        if arrays.edge_flag.enabled {
            let e = &arrays.edge_flag;
            let step = e.step();
            b.edge_flags.reserve(m);
            fetch.for_each(|i| b.edge_flags.push(*e.ptr.add(i * step) != 0));
        } else {
            b.edge_flags.resize(m, cur.edge_flag);
        }
    }
    if matches!(fetch, Fetch::Range(..)) && matches!(src, Source::Indices(..)) {
        b.indices = Some(list);
    }
}

/// # Safety
/// The enabled arrays must cover elements `first .. first + count`.
#[no_mangle]
pub unsafe extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    if first < 0 {
        outside("glDrawArrays", |_| Err::<(), _>(GlError::InvalidValue));
        return;
    }
    draw("glDrawArrays", mode, count, Source::Range(first as usize))
}

/// Reads index `k` of an index array of type `ty`.
///
/// # Safety
/// `indices` must hold at least `k + 1` indices of type `ty`.
unsafe fn index_at(indices: *const u8, ty: GLenum, k: usize) -> usize {
    // SAFETY: forwarded caller contract.
    unsafe {
        match ty {
            GL_UNSIGNED_BYTE => *indices.add(k) as usize,
            GL_UNSIGNED_SHORT => (indices.add(2 * k) as *const u16).read_unaligned() as usize,
            _ => (indices.add(4 * k) as *const u32).read_unaligned() as usize,
        }
    }
}

/// # Safety
/// `indices` must hold `count` indices of type `ty`, each covered by the enabled arrays.
#[no_mangle]
pub unsafe extern "C" fn glDrawElements(
    mode: GLenum,
    count: GLsizei,
    ty: GLenum,
    indices: *const GLvoid,
) {
    if !matches!(ty, GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_UNSIGNED_INT) {
        outside("glDrawElements", |_| Err::<(), _>(GlError::InvalidEnum));
        return;
    }
    if indices.is_null() && count > 0 {
        outside("glDrawElements", |_| Err::<(), _>(GlError::InvalidValue));
        return;
    }
    draw(
        "glDrawElements",
        mode,
        count,
        Source::Indices(indices as *const u8, ty),
    )
}

/// # Safety
/// As `glDrawElements`.
#[no_mangle]
pub unsafe extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    ty: GLenum,
    indices: *const GLvoid,
) {
    if end < start {
        outside("glDrawRangeElements", |_| {
            Err::<(), _>(GlError::InvalidValue)
        });
        return;
    }
    // SAFETY: forwarded caller contract.
    unsafe { glDrawElements(mode, count, ty, indices) }
}

/// # Safety
/// `first` and `count` must hold `primcount` values, each range covered by the arrays.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawArrays(
    mode: GLenum,
    first: *const GLint,
    count: *const GLsizei,
    primcount: GLsizei,
) {
    if primcount < 0 || (primcount > 0 && (first.is_null() || count.is_null())) {
        outside("glMultiDrawArrays", |_| Err::<(), _>(GlError::InvalidValue));
        return;
    }
    for i in 0..primcount.max(0) as usize {
        // SAFETY: first and count hold primcount values per the caller's contract.
        unsafe { glDrawArrays(mode, *first.add(i), *count.add(i)) };
    }
}

/// # Safety
/// `count` and `indices` must hold `primcount` entries, as for `glDrawElements` each.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    ty: GLenum,
    indices: *const *const GLvoid,
    primcount: GLsizei,
) {
    if primcount < 0 || (primcount > 0 && (count.is_null() || indices.is_null())) {
        outside("glMultiDrawElements", |_| {
            Err::<(), _>(GlError::InvalidValue)
        });
        return;
    }
    for i in 0..primcount.max(0) as usize {
        // SAFETY: count and indices hold primcount entries per the caller's contract.
        unsafe { glDrawElements(mode, *count.add(i), ty, *indices.add(i)) };
    }
}

/// `glInterleavedArrays` (section 2.8, table 2.5): sets and enables the arrays of `format`.
///
/// # Safety
/// `pointer` is stored as the arrays' base; it is read only when drawing.
#[no_mangle]
pub unsafe extern "C" fn glInterleavedArrays(
    format: GLenum,
    stride: GLsizei,
    pointer: *const GLvoid,
) {
    with_os("glInterleavedArrays", |os| {
        if stride < 0 {
            return Err(GlError::InvalidValue);
        }
        const F: usize = 4;
        // (texcoord size, color size, color is ubyte, normal, vertex size)
        let (et, ec, ub, en, v) = match format {
            0x2A20 => (0, 0, false, false, 2), // GL_V2F
            0x2A21 => (0, 0, false, false, 3), // GL_V3F
            0x2A22 => (0, 4, true, false, 2),  // GL_C4UB_V2F
            0x2A23 => (0, 4, true, false, 3),  // GL_C4UB_V3F
            0x2A24 => (0, 3, false, false, 3), // GL_C3F_V3F
            0x2A25 => (0, 0, false, true, 3),  // GL_N3F_V3F
            0x2A26 => (0, 4, false, true, 3),  // GL_C4F_N3F_V3F
            0x2A27 => (2, 0, false, false, 3), // GL_T2F_V3F
            0x2A28 => (4, 0, false, false, 4), // GL_T4F_V4F
            0x2A29 => (2, 4, true, false, 3),  // GL_T2F_C4UB_V3F
            0x2A2A => (2, 3, false, false, 3), // GL_T2F_C3F_V3F
            0x2A2B => (2, 0, false, true, 3),  // GL_T2F_N3F_V3F
            0x2A2C => (2, 4, false, true, 3),  // GL_T2F_C4F_N3F_V3F
            0x2A2D => (4, 4, false, true, 4),  // GL_T4F_C4F_N3F_V4F
            _ => return Err(GlError::InvalidEnum),
        };
        let pc = et * F;
        let pn = pc + if ub { 4 } else { ec * F };
        let pv = pn + if en { 3 * F } else { 0 };
        let s = if stride == 0 {
            (pv + v * F) as i32
        } else {
            stride
        };
        let base = pointer as *const u8;
        let a = &mut os.arrays;
        a.edge_flag.enabled = false;
        a.index.enabled = false;
        a.texcoord.enabled = et > 0;
        if et > 0 {
            a.texcoord = ClientArray {
                enabled: true,
                size: et as i32,
                ty: GL_FLOAT,
                stride: s,
                ptr: base,
            };
        }
        a.color.enabled = ec > 0;
        if ec > 0 {
            let ty = if ub { GL_UNSIGNED_BYTE } else { GL_FLOAT };
            a.color = ClientArray {
                enabled: true,
                size: ec as i32,
                ty,
                stride: s,
                ptr: base.wrapping_add(pc),
            };
        }
        a.normal.enabled = en;
        if en {
            a.normal = ClientArray {
                enabled: true,
                size: 3,
                ty: GL_FLOAT,
                stride: s,
                ptr: base.wrapping_add(pn),
            };
        }
        a.vertex = ClientArray {
            enabled: true,
            size: v as i32,
            ty: GL_FLOAT,
            stride: s,
            ptr: base.wrapping_add(pv),
        };
        Ok(())
    })
}

/// `glGetPointerv` for the array pointers.
///
/// # Safety
/// `params` must be null or writable for one pointer.
#[no_mangle]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut GLvoid) {
    let p = with_os("glGetPointerv", |os| {
        let which = match pname {
            0x808E => GL_VERTEX_ARRAY,
            0x808F => GL_NORMAL_ARRAY,
            0x8090 => GL_COLOR_ARRAY,
            0x8091 => GL_INDEX_ARRAY,
            0x8092 => GL_TEXTURE_COORD_ARRAY,
            0x8093 => GL_EDGE_FLAG_ARRAY,
            _ => return Err(GlError::InvalidEnum),
        };
        if params.is_null() {
            return Err(GlError::InvalidValue);
        }
        Ok(Some(os.arrays.get(which).expect("known").ptr as usize))
    });
    if let Some(p) = p {
        // SAFETY: params is non-null and writable per the caller's contract.
        unsafe { *params = p as *mut GLvoid };
    }
}

/// `glPushClientAttrib`/`glPopClientAttrib` stack depth (`GL_MAX_CLIENT_ATTRIB_STACK_DEPTH`).
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: usize = 16;
const GL_CLIENT_PIXEL_STORE_BIT: GLbitfield = 0x1;
const GL_CLIENT_VERTEX_ARRAY_BIT: GLbitfield = 0x2;

/// One saved client state: the groups in `mask`.
#[derive(Clone, Copy)]
pub struct ClientAttribs {
    mask: GLbitfield,
    arrays: ClientArrays,
    pack: crate::core::context::PixelStore,
    unpack: crate::core::context::PixelStore,
}

#[no_mangle]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    with_os("glPushClientAttrib", |os| {
        if os.client_stack.len() >= MAX_CLIENT_ATTRIB_STACK_DEPTH {
            return Err(GlError::StackOverflow);
        }
        let saved = ClientAttribs {
            mask,
            arrays: os.arrays,
            pack: os.gl.pack,
            unpack: os.gl.unpack,
        };
        os.client_stack.push(saved);
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glPopClientAttrib() {
    with_os("glPopClientAttrib", |os| {
        let s = os.client_stack.pop().ok_or(GlError::StackUnderflow)?;
        if s.mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0 {
            os.arrays = s.arrays;
        }
        if s.mask & GL_CLIENT_PIXEL_STORE_BIT != 0 {
            os.gl.pack = s.pack;
            os.gl.unpack = s.unpack;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn array(size: i32, ty: GLenum, stride: i32, data: &[u8]) -> ClientArray {
        ClientArray {
            enabled: true,
            size,
            ty,
            stride,
            ptr: data.as_ptr(),
        }
    }

    #[test]
    fn fetches_every_component_type_packed_and_strided() {
        // Element 1 of each array holds (1, -2, 3) in the given type.
        let f: Vec<u8> = [0.0f32, 0.0, 0.0, 1.0, -2.0, 3.0]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let d: Vec<u8> = [0.0f64, 0.0, 0.0, 1.0, -2.0, 3.0]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let s: Vec<u8> = [0i16, 0, 0, 1, -2, 3]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let i: Vec<u8> = [0i32, 0, 0, 1, -2, 3]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        for (ty, data) in [
            (GL_FLOAT, &f),
            (GL_DOUBLE, &d),
            (GL_SHORT, &s),
            (GL_INT, &i),
        ] {
            let a = array(3, ty, 0, data);
            // SAFETY: element 1 lies inside `data`.
            let v = unsafe { a.read(1, false, [0.0, 0.0, 0.0, 1.0]) };
            assert_eq!(v, [1.0, -2.0, 3.0, 1.0], "type {ty:#x}");
        }
        // Strided: 3 floats of payload then 1 float of padding per element.
        let padded: Vec<u8> = [9.0f32, 9.0, 9.0, 7.0, 1.0, -2.0, 3.0, 7.0]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let a = array(3, GL_FLOAT, 16, &padded);
        // SAFETY: element 1 lies inside `padded`.
        assert_eq!(unsafe { a.read(1, false, [0.0; 4]) }, [1.0, -2.0, 3.0, 0.0]);
    }

    #[test]
    fn normalized_fetch_uses_table_2_9() {
        let ub = [0u8, 255, 51, 0];
        let a = array(3, GL_UNSIGNED_BYTE, 0, &ub);
        // SAFETY: element 0 lies inside `ub`.
        let v = unsafe { a.read(0, true, [0.0, 0.0, 0.0, 1.0]) };
        assert_eq!(v, [0.0, 1.0, 0.2, 1.0]);
        let b = [127i8 as u8, 128u8, 0];
        let a = array(3, GL_BYTE, 0, &b);
        // SAFETY: element 0 lies inside `b`.
        let v = unsafe { a.read(0, true, [0.0; 4]) };
        assert_eq!(v[0], 1.0);
        assert_eq!(v[1], -1.0);
        assert_eq!(v[2], 1.0 / 255.0);
    }

    #[test]
    fn gather_reads_what_read_reads_for_every_layout() {
        // 12 elements' worth of bytes: each layout reads its elements from it.
        let bytes: Vec<u8> = (0..12 * 32).map(|i| (i * 37 % 251) as u8).collect();
        let floats: Vec<u8> = (0..12 * 8)
            .flat_map(|i| (i as f32 * 0.37 - 3.0).to_ne_bytes())
            .collect();
        let lists: [&[u32]; 2] = [&[3, 0, 7, 7, 2], &[]];
        for (ty, data) in [
            (GL_FLOAT, &floats),
            (GL_BYTE, &bytes),
            (GL_UNSIGNED_SHORT, &bytes),
            (GL_INT, &bytes),
            (GL_DOUBLE, &bytes),
        ] {
            for size in 2..=4 {
                for stride in [0, 28] {
                    let a = array(size, ty, stride, data);
                    for normalized in [false, true] {
                        let d = [0.5, 0.25, 0.125, 2.0];
                        let mut fetches = vec![Fetch::Range(0, 8), Fetch::Range(2, 3)];
                        fetches.extend(lists.iter().map(|l| Fetch::List(l)));
                        for fetch in fetches {
                            let mut got = Vec::new();
                            // SAFETY: every element fetched lies inside `data`.
                            unsafe { a.gather(fetch, normalized, d, &mut got, |v| v) };
                            let mut want = Vec::new();
                            // SAFETY: as above.
                            fetch.for_each(|i| want.push(unsafe { a.read(i, normalized, d) }));
                            let bits = |v: &[[f32; 4]]| {
                                v.iter().map(|e| e.map(f32::to_bits)).collect::<Vec<_>>()
                            };
                            assert_eq!(
                                bits(&got),
                                bits(&want),
                                "{ty:#x} size {size} stride {stride}"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn indices_are_read_with_their_range() {
        let b = [5u8, 2, 9, 2];
        let s: Vec<u8> = [700u16, 3, 65535]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let i: Vec<u8> = [4_000_000_000u32, 7]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let mut out = vec![99];
        // SAFETY: each array holds the number of indices read.
        unsafe {
            assert_eq!(
                read_indices(b.as_ptr(), GL_UNSIGNED_BYTE, 4, &mut out),
                (2, 9)
            );
            assert_eq!(out, [5, 2, 9, 2]);
            // Misaligned index arrays read the same values.
            let mut s1 = vec![0u8];
            s1.extend_from_slice(&s);
            let mut i1 = vec![0u8];
            i1.extend_from_slice(&i);
            let mut out2 = Vec::new();
            let r = read_indices(s1.as_ptr().add(1), GL_UNSIGNED_SHORT, 3, &mut out2);
            assert_eq!((r, &out2[..]), ((3, 65535), &[700, 3, 65535][..]));
            let r = read_indices(i1.as_ptr().add(1), GL_UNSIGNED_INT, 2, &mut out2);
            assert_eq!(
                (r, &out2[..]),
                ((7, 4_000_000_000), &[4_000_000_000, 7][..])
            );
            assert_eq!(
                read_indices(s.as_ptr().wrapping_add(0), GL_UNSIGNED_SHORT, 3, &mut out),
                (3, 65535)
            );
            assert_eq!(out, [700, 3, 65535]);
            assert_eq!(
                read_indices(i.as_ptr(), GL_UNSIGNED_INT, 2, &mut out),
                (7, 4_000_000_000)
            );
            assert_eq!(out, [4_000_000_000, 7]);
        }
    }

    #[test]
    fn enabled_array_without_pointer_is_an_error() {
        let mut arrays = ClientArrays::default();
        arrays.normal.enabled = true;
        assert_eq!(arrays.check(), Err(GlError::InvalidOperation));
    }
}
