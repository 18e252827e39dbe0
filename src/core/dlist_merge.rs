//! Display-list geometry merged at `glEndList` (OpenGL 1.5, section 5.4: a list
//! may be stored in whatever form draws the same).
//!
//! A run of consecutive filled-triangle batches in a list (triangles, strips
//! and fans with no `glMaterial` inside and no command between them: a mesh
//! drawn as one `glBegin`/`glEnd` per strip) is stored once more as a single
//! indexed batch of independent triangles in which each distinct vertex
//! appears once, so that calling the list transforms and lights every vertex
//! once instead of once per strip that shares it (as glDrawElements does).
//!
//! The merged batch lists the triangles in the order, with the vertex order and
//! the provoking vertex (the last, section 2.6.1 and table 2.2), that the
//! separate batches assemble them, so it draws the same pixels when every
//! polygon is filled: edge flags (which strips and fans ignore) and stipple and
//! quad-split decisions do not apply then. Where they could differ, under a
//! non-fill polygon mode, or with `GL_COLOR_MATERIAL` (whose tracking of the
//! current colour between the batches the merged draw would skip), the batches
//! are drawn one by one as recorded.
//!
//! Two vertices merge only when every attribute is equal bit for bit and the
//! same attributes are unknown at compile time (taken from the current values
//! when the list runs); the unknown ones stay a prefix of the merged vertices.

use super::assemble::{assemble, Assembled, QuadSplit};
use super::batch::{Batch, BATCH_CHUNK};
use super::context::Context;
use super::dlist::{KnownFrom, ListItem, RecordedBatch};
use super::types::{PolygonMode, Primitive};
use std::collections::HashMap;

/// A run of batches of a list and the same geometry merged.
pub struct MergedBatches {
    /// The merged batch: independent triangles through `batch.indices`.
    pub merged: RecordedBatch,
    /// The batches as recorded, drawn one by one when the merged form does not apply.
    pub parts: Vec<RecordedBatch>,
}

/// True for a recorded batch that may join a merged run.
fn mergeable(rb: &RecordedBatch) -> bool {
    matches!(
        rb.prim,
        Primitive::Triangles | Primitive::TriangleStrip | Primitive::TriangleFan
    ) && rb.batch.material_events.is_empty()
        && rb.batch.indices.is_none()
        && rb.batch.is_settled()
}

/// Replaces runs of at least two mergeable batches in `items` by
/// [`ListItem::Merged`], each holding at most [`BATCH_CHUNK`] distinct vertices.
pub fn merge_items(items: Vec<ListItem>) -> Vec<ListItem> {
    let mut out = Vec::with_capacity(items.len());
    let mut run: Vec<RecordedBatch> = Vec::new();
    for item in items {
        match item {
            ListItem::Batch(rb) if mergeable(&rb) => {
                if rb.batch.len() > BATCH_CHUNK {
                    flush_run(&mut run, &mut out);
                    out.push(ListItem::Batch(rb));
                    continue;
                }
                // A run's distinct vertices are at most its vertices.
                let total: usize = run.iter().map(|b| b.batch.len()).sum();
                if total + rb.batch.len() > BATCH_CHUNK {
                    flush_run(&mut run, &mut out);
                }
                run.push(*rb);
            }
            other => {
                flush_run(&mut run, &mut out);
                out.push(other);
            }
        }
    }
    flush_run(&mut run, &mut out);
    out
}

/// Ends the current run: merged if it has two batches or more and merges.
fn flush_run(run: &mut Vec<RecordedBatch>, out: &mut Vec<ListItem>) {
    let parts = std::mem::take(run);
    if parts.len() >= 2 {
        if let Some(merged) = merge(&parts) {
            out.push(ListItem::Merged(Box::new(MergedBatches { merged, parts })));
            return;
        }
    }
    out.extend(parts.into_iter().map(|p| ListItem::Batch(Box::new(p))));
}

/// Which attributes of vertex `j` of `rb` are unknown at compile time (bit 0
/// colour, 1 normal, 2 texture coordinates, 3 edge flag).
fn unknown_mask(k: &KnownFrom, j: usize) -> u32 {
    (j < k.color) as u32
        | ((j < k.normal) as u32) << 1
        | ((j < k.texcoord) as u32) << 2
        | ((j < k.edge_flag) as u32) << 3
}

/// The merged batch of `parts`, or `None` where the unknown attributes would
/// not form a prefix of its vertices (never for lists compiled here).
fn merge(parts: &[RecordedBatch]) -> Option<RecordedBatch> {
    let mut b = Batch::default();
    let mut indices = Vec::new();
    let mut seen: HashMap<[u32; 17], u32> = HashMap::new();
    // Per attribute: the merged vertex count while every vertex so far is
    // unknown (the prefix), and whether a known one has been added.
    let mut prefix = [0usize; 4];
    let mut known_seen = [false; 4];
    let mut local: Vec<u32> = Vec::new();
    for rb in parts {
        let src = &rb.batch;
        local.clear();
        for j in 0..src.len() {
            let mask = unknown_mask(&rb.known_from, j);
            let (p, n, c, t, e) = src.vertex(j);
            // Unknown attributes take the current value at execution: their
            // recorded values do not matter, only that they are unknown.
            let keep = |bit: u32, v: [f32; 4]| {
                if mask & bit != 0 {
                    [0; 4]
                } else {
                    v.map(f32::to_bits)
                }
            };
            let (kc, kn, kt) = (
                keep(1, c.to_array()),
                keep(2, n.extend(0.0).to_array()),
                keep(4, t.to_array()),
            );
            let ke = if mask & 8 != 0 { 2 } else { e as u32 };
            let mut key = [0u32; 17];
            key[..4].copy_from_slice(&p.to_array().map(f32::to_bits));
            key[4..8].copy_from_slice(&kc);
            key[8..11].copy_from_slice(&kn[..3]);
            key[11..15].copy_from_slice(&kt);
            key[15] = ke;
            key[16] = mask;
            let next = b.len() as u32;
            let id = *seen.entry(key).or_insert_with(|| {
                b.push(p, n, c, t, e);
                next
            });
            if id == next {
                for (bit, (pre, known)) in prefix.iter_mut().zip(known_seen.iter_mut()).enumerate()
                {
                    if mask & (1 << bit) != 0 {
                        if *known {
                            return None;
                        }
                        *pre += 1;
                    } else {
                        *known = true;
                    }
                }
            }
            local.push(id);
        }
        let mut ok = true;
        assemble(
            rb.prim,
            src.len(),
            QuadSplit::Diagonal02,
            |_| true,
            |a| match a {
                Assembled::Triangle(v, provoking, _) if provoking == v[2] => {
                    indices.extend(v.map(|i| local[i]));
                }
                _ => ok = false,
            },
        );
        if !ok {
            return None;
        }
    }
    b.indices = Some(indices);
    let from = |bit: usize| {
        if known_seen[bit] {
            prefix[bit]
        } else {
            usize::MAX
        }
    };
    Some(RecordedBatch {
        prim: Primitive::Triangles,
        batch: b,
        known_from: KnownFrom {
            color: from(0),
            normal: from(1),
            texcoord: from(2),
            edge_flag: from(3),
        },
        final_current: parts.last()?.final_current,
        filled_with: None,
    })
}

impl Context {
    /// Draws a merged run: the merged batch where it draws the same as the
    /// parts (see the module documentation), else the parts one by one.
    pub(crate) fn run_merged(&mut self, m: &mut MergedBatches) {
        let filled = self.raster.polygon_mode_front == PolygonMode::Fill
            && self.raster.polygon_mode_back == PolygonMode::Fill;
        if filled && !self.lighting().color_material.enabled {
            self.run_recorded(&mut m.merged);
        } else {
            for rb in m.parts.iter_mut() {
                self.run_recorded(rb);
            }
        }
    }
}

#[cfg(test)]
#[path = "dlist_merge_tests.rs"]
mod tests;
