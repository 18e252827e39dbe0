//! Display lists (OpenGL 1.5, section 5.4).
//!
//! A list is a sequence of [`ListItem`]s. State-changing commands are stored as
//! closures over their already-decoded arguments (the C layer has read every
//! pointer by then), so executing one costs a call. Geometry is stored
//! pre-decoded: the batch a `glBegin`/`glEnd` (or a vertex-array draw) produced
//! at compile time, in the same structure-of-arrays form the pipeline consumes,
//! so calling a list costs no more than drawing its batches.
//!
//! Vertex attributes not specified inside the list before a vertex take the
//! current value at execution time, as the spec requires; a recorded batch
//! keeps, per attribute, the index of the first vertex whose value is known at
//! compile time and fills the earlier ones when it runs.
//!
//! At `glEndList`, runs of triangle batches are also merged into one indexed
//! batch with each distinct vertex once (`src/core/dlist_merge.rs`).

use super::batch::Batch;
use super::context::{Context, Current};
pub use super::dlist_merge::MergedBatches;
use super::error::{GlError, GlResult};
use super::types::Primitive;
use glam::{Vec3, Vec4};
use std::collections::HashMap;

/// `GL_MAX_LIST_NESTING`.
pub const MAX_LIST_NESTING: usize = 64;

/// A recorded state command.
pub type ListCommand = Box<dyn Fn(&mut Context) -> GlResult + Send>;

/// One element of a display list.
pub enum ListItem {
    Command(ListCommand),
    Batch(Box<RecordedBatch>),
    CallList(u32),
    /// `glCallLists`: the ids before adding the list base (added at execution).
    CallLists(Vec<u32>),
    /// Consecutive triangle batches, with their merged form (`dlist_merge.rs`).
    Merged(Box<MergedBatches>),
}

/// For each current attribute, the first vertex of a batch whose value was known
/// when the list was compiled (`usize::MAX` when it was never specified).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KnownFrom {
    pub color: usize,
    pub normal: usize,
    pub texcoord: usize,
    pub edge_flag: usize,
}

impl KnownFrom {
    pub const NONE: KnownFrom = KnownFrom {
        color: usize::MAX,
        normal: usize::MAX,
        texcoord: usize::MAX,
        edge_flag: usize::MAX,
    };
}

/// A batch compiled into a list.
pub struct RecordedBatch {
    pub prim: Primitive,
    pub batch: Batch,
    pub known_from: KnownFrom,
    /// Current attributes the list specified by the end of the batch, to become current after it.
    pub final_current: FinalCurrent,
    /// The current attributes the unknown prefixes were last filled with
    /// (`None` before the first run): an unchanged current needs no refill.
    pub filled_with: Option<Current>,
}

/// Attributes a list leaves current, each `None` when the list never set it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FinalCurrent {
    pub color: Option<Vec4>,
    pub normal: Option<Vec3>,
    pub texcoord: Option<Vec4>,
    pub edge_flag: Option<bool>,
}

/// `glNewList` mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ListMode {
    Compile,
    CompileAndExecute,
}

/// A list being compiled.
pub struct Compiling {
    pub id: u32,
    pub mode: ListMode,
    pub items: Vec<ListItem>,
    /// Current attributes as the list has specified them so far.
    pub current: Current,
    /// Which of `current` the list has specified (the rest are unknown until execution).
    pub known: FinalCurrent,
    /// `known_from` of the batch being compiled.
    pub batch_known: KnownFrom,
}

/// The display-list name space and storage of a context.
#[derive(Default)]
pub struct DisplayLists {
    lists: HashMap<u32, Vec<ListItem>>,
    /// Names handed out by `glGenLists` (and defined lists), so they are not
    /// reused: disjoint half-open ranges `start -> end`, kept sorted. Ranges keep
    /// `glGenLists`/`glDeleteLists` of two billion names as cheap as of one.
    reserved: std::collections::BTreeMap<u64, u64>,
    pub base: u32,
    pub depth: usize,
    /// Keeps the batches of lists defined from now on apart (no merged form);
    /// for tests comparing the merged and the separate draws.
    pub(crate) keep_batches_apart: bool,
}

impl DisplayLists {
    /// `glGenLists(range)`: the first of `range` consecutive unused names, 0 if none.
    pub fn gen(&mut self, range: i32) -> GlResult<u32> {
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        if range == 0 {
            return Ok(0);
        }
        let range = range as u64;
        let mut start: u64 = 1;
        for (&s, &e) in self.reserved.iter() {
            if s >= start + range {
                break;
            }
            start = start.max(e);
        }
        if start + range - 1 > u32::MAX as u64 {
            return Ok(0);
        }
        self.reserve(start, start + range);
        Ok(start as u32)
    }

    /// Marks `[s, e)` as used, merging with neighbouring ranges.
    fn reserve(&mut self, mut s: u64, mut e: u64) {
        let overlapping: Vec<(u64, u64)> = self
            .reserved
            .range(..=e)
            .filter(|(&rs, &re)| re >= s && rs <= e)
            .map(|(&rs, &re)| (rs, re))
            .collect();
        for (rs, re) in overlapping {
            self.reserved.remove(&rs);
            s = s.min(rs);
            e = e.max(re);
        }
        self.reserved.insert(s, e);
    }

    /// Frees `[s, e)`, splitting ranges that straddle it.
    fn unreserve(&mut self, s: u64, e: u64) {
        let overlapping: Vec<(u64, u64)> = self
            .reserved
            .range(..e)
            .filter(|(_, &re)| re > s)
            .map(|(&rs, &re)| (rs, re))
            .collect();
        for (rs, re) in overlapping {
            self.reserved.remove(&rs);
            if rs < s {
                self.reserved.insert(rs, s);
            }
            if re > e {
                self.reserved.insert(e, re);
            }
        }
    }

    /// `glIsList`: true for a defined list and for a name `glGenLists` reserved,
    /// whose list is empty until defined (section 5.4, as Mesa 22.3 answers).
    pub fn is_list(&self, id: u32) -> bool {
        let id64 = id as u64;
        self.lists.contains_key(&id)
            || self
                .reserved
                .range(..=id64)
                .next_back()
                .is_some_and(|(_, &e)| id64 < e)
    }

    pub fn delete(&mut self, first: u32, range: i32) -> GlResult {
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        let (s, e) = (first as u64, first as u64 + range as u64);
        // Visit the defined lists, not every name of the range.
        self.lists
            .retain(|&id, _| !((id as u64) >= s && (id as u64) < e));
        self.unreserve(s, e);
        Ok(())
    }

    pub fn define(&mut self, id: u32, items: Vec<ListItem>) {
        self.reserve(id as u64, id as u64 + 1);
        self.lists.insert(id, items);
    }

    /// Takes a list out for execution (put back with [`DisplayLists::restore`]).
    pub fn take(&mut self, id: u32) -> Option<Vec<ListItem>> {
        self.lists.remove(&id)
    }

    pub fn restore(&mut self, id: u32, items: Vec<ListItem>) {
        // A list may have been redefined or deleted while it ran (not allowed by the
        // spec during its own execution); keep the newer definition then.
        self.lists.entry(id).or_insert(items);
    }
}

impl Context {
    /// `glNewList`.
    pub fn new_list(&mut self, id: u32, mode: ListMode) -> GlResult {
        if id == 0 {
            return Err(GlError::InvalidValue);
        }
        if self.compiling.is_some() || self.in_begin_end() {
            return Err(GlError::InvalidOperation);
        }
        self.compiling = Some(Compiling {
            id,
            mode,
            items: Vec::new(),
            current: self.current,
            known: FinalCurrent::default(),
            batch_known: KnownFrom::NONE,
        });
        Ok(())
    }

    /// `glEndList`.
    pub fn end_list(&mut self) -> GlResult {
        if self.in_begin_end() {
            return Err(GlError::InvalidOperation);
        }
        let Some(c) = self.compiling.take() else {
            return Err(GlError::InvalidOperation);
        };
        let items = if self.lists.keep_batches_apart {
            c.items
        } else {
            super::dlist_merge::merge_items(c.items)
        };
        self.lists.define(c.id, items);
        Ok(())
    }

    /// `GL_LIST_INDEX`: the list being compiled, or 0.
    pub fn list_index(&self) -> u32 {
        self.compiling.as_ref().map_or(0, |c| c.id)
    }

    /// `GL_LIST_MODE`: `GL_COMPILE` or `GL_COMPILE_AND_EXECUTE` while compiling, else 0.
    pub fn list_mode_gl(&self) -> u32 {
        match self.compiling.as_ref().map(|c| c.mode) {
            Some(ListMode::Compile) => 0x1300,
            Some(ListMode::CompileAndExecute) => 0x1301,
            None => 0,
        }
    }

    /// True while `glNewList` is open.
    pub fn is_compiling(&self) -> bool {
        self.compiling.is_some()
    }

    /// True when commands must be executed now (not compiling, or compile-and-execute).
    pub fn executes(&self) -> bool {
        self.compiling
            .as_ref()
            .is_none_or(|c| c.mode == ListMode::CompileAndExecute)
    }

    /// Records `cmd` if a list is being compiled, and runs it unless the mode is `GL_COMPILE`.
    pub fn submit(&mut self, cmd: impl Fn(&mut Context) -> GlResult + Send + 'static) -> GlResult {
        match &mut self.compiling {
            None => cmd(self),
            Some(c) => {
                let run = c.mode == ListMode::CompileAndExecute;
                if run {
                    // Errors of compile-and-execute surface now, as for immediate execution.
                    cmd(self)?;
                }
                if let Some(c) = &mut self.compiling {
                    c.items.push(ListItem::Command(Box::new(cmd)));
                }
                Ok(())
            }
        }
    }

    /// `glCallList`: runs list `id` (nothing if it does not exist), at most 64 deep.
    pub fn call_list(&mut self, id: u32) -> GlResult {
        if let Some(c) = &mut self.compiling {
            c.items.push(ListItem::CallList(id));
            if c.mode == ListMode::Compile {
                return Ok(());
            }
        }
        self.execute_list(id)
    }

    /// `glCallLists` with already-decoded ids (the list base is added here).
    pub fn call_lists(&mut self, ids: Vec<u32>) -> GlResult {
        if let Some(c) = &mut self.compiling {
            let run = c.mode == ListMode::CompileAndExecute;
            if run {
                for &id in &ids {
                    self.execute_list(self.lists.base.wrapping_add(id))?;
                }
            }
            if let Some(c) = &mut self.compiling {
                c.items.push(ListItem::CallLists(ids));
            }
            return Ok(());
        }
        for id in ids {
            self.execute_list(self.lists.base.wrapping_add(id))?;
        }
        Ok(())
    }

    fn execute_list(&mut self, id: u32) -> GlResult {
        if self.lists.depth >= MAX_LIST_NESTING {
            return Ok(());
        }
        let Some(mut items) = self.lists.take(id) else {
            return Ok(());
        };
        self.lists.depth += 1;
        for item in items.iter_mut() {
            let r = match item {
                ListItem::Command(f) => f(self),
                ListItem::Batch(b) => {
                    self.run_recorded(b);
                    Ok(())
                }
                ListItem::Merged(m) => {
                    self.run_merged(m);
                    Ok(())
                }
                ListItem::CallList(id) => self.execute_list(*id),
                ListItem::CallLists(ids) => {
                    let base = self.lists.base;
                    let mut r = Ok(());
                    for &i in ids.iter() {
                        r = r.and(self.execute_list(base.wrapping_add(i)));
                    }
                    r
                }
            };
            // An error inside a list is recorded and the list goes on, as each
            // command would have on its own.
            if let Err(e) = r {
                self.record_error(e);
            }
        }
        self.lists.depth -= 1;
        self.lists.restore(id, items);
        Ok(())
    }

    /// Draws a recorded batch: attributes unknown at compile time take the current values now.
    pub(crate) fn run_recorded(&mut self, rb: &mut RecordedBatch) {
        let n = rb.batch.len();
        let cur = self.current;
        let k = rb.known_from;
        if !rb.filled_with.is_some_and(|f| same_bits(&f, &cur)) {
            fill_prefix(&mut rb.batch.colors, k.color.min(n), cur.color);
            fill_prefix(&mut rb.batch.normals, k.normal.min(n), cur.normal);
            fill_prefix(&mut rb.batch.texcoords, k.texcoord.min(n), cur.texcoord);
            fill_prefix(&mut rb.batch.edge_flags, k.edge_flag.min(n), cur.edge_flag);
            rb.filled_with = Some(cur);
        }
        // Material events are consumed by drawing; keep the recorded ones.
        let events = rb.batch.material_events.clone();
        std::mem::swap(&mut self.batch, &mut rb.batch);
        self.draw_current_batch(rb.prim);
        std::mem::swap(&mut self.batch, &mut rb.batch);
        rb.batch.material_events = events;
        let f = rb.final_current;
        if let Some(c) = f.color {
            self.set_color(c);
        }
        if let Some(nrm) = f.normal {
            self.current.normal = nrm;
        }
        if let Some(t) = f.texcoord {
            self.set_texcoord(t);
        }
        if let Some(e) = f.edge_flag {
            self.set_edge_flag(e);
        }
    }
}

/// True when `a` and `b` hold the same bits (unlike `==`: 0 and -0 differ, NaN equals itself).
fn same_bits(a: &Current, b: &Current) -> bool {
    let bits = |c: &Current| {
        let mut v = [0u32; 12];
        v[..4].copy_from_slice(&c.color.to_array().map(f32::to_bits));
        v[4..7].copy_from_slice(&c.normal.to_array().map(f32::to_bits));
        v[7..11].copy_from_slice(&c.texcoord.to_array().map(f32::to_bits));
        v[11] = c.edge_flag as u32;
        v
    };
    bits(a) == bits(b)
}

fn fill_prefix<T: Copy + PartialEq>(v: &mut [T], upto: usize, value: T) {
    for x in &mut v[..upto] {
        *x = value;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::context::Cap;
    use crate::core::light::{LightParam, MaterialParam};
    use crate::core::types::Face;

    fn ctx() -> Context {
        Context::new(16, 16, 24)
    }

    #[test]
    fn gen_lists_returns_consecutive_unused_names() {
        let mut c = ctx();
        let a = c.lists.gen(3).unwrap();
        let b = c.lists.gen(2).unwrap();
        assert_eq!(a, 1);
        assert_eq!(b, 4);
        assert_eq!(c.lists.gen(0), Ok(0));
        assert_eq!(c.lists.gen(-1), Err(GlError::InvalidValue));
    }

    #[test]
    fn compile_records_without_executing_and_call_replays_in_order() {
        let mut c = ctx();
        c.new_list(1, ListMode::Compile).unwrap();
        c.submit(|c| c.set_enabled(Cap::Lighting, true)).unwrap();
        c.submit(|c| c.light(0, LightParam::Diffuse(glam::Vec4::new(1.0, 0.0, 0.0, 1.0))))
            .unwrap();
        c.material_command(Face::Front, MaterialParam::Shininess(7.0))
            .unwrap();
        assert!(!c.lighting().enabled, "GL_COMPILE must not execute");
        assert_eq!(c.lighting().materials.front.shininess, 0.0);
        c.end_list().unwrap();
        assert!(c.lists.is_list(1));
        c.call_list(1).unwrap();
        assert!(c.lighting().enabled);
        assert_eq!(c.lighting().lights[0].diffuse.x, 1.0);
        assert_eq!(c.lighting().materials.front.shininess, 7.0);
    }

    #[test]
    fn compile_and_execute_runs_now_and_later() {
        let mut c = ctx();
        c.new_list(2, ListMode::CompileAndExecute).unwrap();
        c.submit(|c| c.set_enabled(Cap::Normalize, true)).unwrap();
        c.end_list().unwrap();
        assert!(c.normalize);
        c.normalize = false;
        c.call_list(2).unwrap();
        assert!(c.normalize);
    }

    #[test]
    fn geometry_is_stored_as_a_batch_and_unset_attributes_come_from_execution_time() {
        let mut c = ctx();
        c.new_list(3, ListMode::Compile).unwrap();
        c.begin(Primitive::Triangles).unwrap();
        c.vertex(glam::Vec4::new(-1.0, -1.0, 0.0, 1.0));
        c.color_command(glam::Vec4::new(0.0, 1.0, 0.0, 1.0));
        c.vertex(glam::Vec4::new(1.0, -1.0, 0.0, 1.0));
        c.vertex(glam::Vec4::new(-1.0, 1.0, 0.0, 1.0));
        c.end().unwrap();
        c.end_list().unwrap();
        // Nothing was drawn while compiling.
        assert!(c.fb.get().color.iter().all(|p| *p == [0, 0, 0, 0]));
        let items = c.lists.take(3).unwrap();
        match &items[0] {
            ListItem::Batch(b) => {
                assert_eq!(b.batch.len(), 3);
                assert_eq!(b.known_from.color, 1, "vertex 0 had no colour of its own");
                assert_eq!(
                    b.final_current.color,
                    Some(glam::Vec4::new(0.0, 1.0, 0.0, 1.0))
                );
            }
            _ => panic!("expected a recorded batch"),
        }
        c.lists.restore(3, items);
        c.set_color(glam::Vec4::new(1.0, 0.0, 0.0, 1.0));
        c.call_list(3).unwrap();
        // The list's glColor stays current afterwards.
        assert_eq!(c.current.color, glam::Vec4::new(0.0, 1.0, 0.0, 1.0));
        assert!(
            c.fb.get().color.iter().any(|p| p[0] > 0),
            "vertex 0 took the red current at execution"
        );
    }

    #[test]
    fn unset_attributes_follow_the_current_values_at_every_call() {
        let mut c = ctx();
        c.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0).unwrap();
        c.new_list(4, ListMode::Compile).unwrap();
        for _ in 0..2 {
            c.begin(Primitive::TriangleStrip).unwrap();
            for v in [[-1.0, -1.0], [1.0, -1.0], [-1.0, 1.0], [1.0, 1.0]] {
                c.vertex(glam::Vec4::new(v[0], v[1], 0.0, 1.0));
            }
            c.end().unwrap();
        }
        c.end_list().unwrap();
        let red = glam::Vec4::new(1.0, 0.0, 0.0, 1.0);
        let green = glam::Vec4::new(0.0, 1.0, 0.0, 1.0);
        // The recorded prefixes are refilled whenever the current values changed
        // since the last call, also by a change of sign of zero.
        for (colour, want) in [(red, [255, 0, 0]), (green, [0, 255, 0]), (red, [255, 0, 0])] {
            c.set_color(colour);
            c.call_list(4).unwrap();
            assert_eq!(c.fb.get().color[8 * 16 + 8][..3], want);
            let before = c.current;
            c.set_texcoord(glam::Vec4::new(-0.0, 0.0, 0.0, 1.0));
            c.call_list(4).unwrap();
            let items = c.lists.take(4).unwrap();
            for item in &items {
                if let ListItem::Merged(m) = item {
                    let t = m.merged.batch.texcoords[0];
                    assert_eq!(t.x.to_bits(), (-0.0f32).to_bits());
                }
            }
            c.lists.restore(4, items);
            c.set_texcoord(before.texcoord);
        }
    }

    #[test]
    fn nesting_is_bounded_and_errors_are_recorded() {
        let mut c = ctx();
        c.new_list(5, ListMode::Compile).unwrap();
        c.call_list(5).unwrap(); // calls itself: stopped at the nesting limit
        c.submit(|c| c.pop_matrix()).unwrap();
        c.end_list().unwrap();
        c.call_list(5).unwrap();
        assert_eq!(c.take_error(), Some(GlError::StackUnderflow));
        assert_eq!(c.lists.depth, 0);
    }

    #[test]
    fn huge_gen_and_delete_ranges_are_cheap_and_names_are_reused_after_delete() {
        let mut c = ctx();
        let a = c.lists.gen(i32::MAX).unwrap();
        assert_eq!(a, 1);
        assert_eq!(c.lists.gen(i32::MAX), Ok(1 << 31));
        assert_eq!(c.lists.gen(2), Ok(0), "one name is left");
        c.lists.delete(1, i32::MAX).unwrap();
        assert_eq!(c.lists.gen(2), Ok(1));
        c.lists.delete(2, 1).unwrap();
        assert_eq!(c.lists.gen(1), Ok(2));
        assert_eq!(c.lists.gen(1), Ok(3));
    }

    #[test]
    fn new_list_misuse_is_rejected() {
        let mut c = ctx();
        assert_eq!(c.new_list(0, ListMode::Compile), Err(GlError::InvalidValue));
        assert_eq!(c.end_list(), Err(GlError::InvalidOperation));
        c.new_list(1, ListMode::Compile).unwrap();
        assert_eq!(
            c.new_list(2, ListMode::Compile),
            Err(GlError::InvalidOperation)
        );
    }

    #[test]
    fn reserved_names_are_lists_until_deleted_and_can_be_defined() {
        let mut c = ctx();
        assert!(!c.lists.is_list(1), "nothing reserved yet");
        let first = c.lists.gen(3).unwrap();
        assert_eq!(first, 1);
        // Section 5.4: each list glGenLists reserves is empty, but it is a list.
        for id in 1..=3 {
            assert!(c.lists.is_list(id), "reserved name {id}");
        }
        assert!(!c.lists.is_list(0));
        assert!(!c.lists.is_list(4), "past the reserved range");
        // Calling an empty reserved list does nothing and raises nothing.
        c.call_list(2).unwrap();
        // glNewList on a reserved name defines it.
        c.new_list(2, ListMode::Compile).unwrap();
        c.submit(|c| c.set_enabled(Cap::Lighting, true)).unwrap();
        c.end_list().unwrap();
        assert!(!c.lighting().enabled);
        c.call_list(2).unwrap();
        assert!(
            c.lighting().enabled,
            "the list defined on the reserved name runs"
        );
        // glDeleteLists frees defined and merely reserved names alike.
        c.lists.delete(1, 2).unwrap();
        assert!(!c.lists.is_list(1));
        assert!(!c.lists.is_list(2));
        assert!(c.lists.is_list(3), "outside the deleted range");
        c.lists.delete(3, 1).unwrap();
        assert!(!c.lists.is_list(3));
        assert_eq!(
            c.lists.gen(1).unwrap(),
            1,
            "freed names are handed out again"
        );
    }
}
