//! The vertex batch: what `glBegin`/`glEnd` (and later vertex arrays) collect,
//! in structure-of-arrays form, so that transform and lighting run once over the
//! whole batch when it is flushed instead of once per API call.

use super::light::MaterialParam;
use super::types::{Face, Primitive};
use glam::{Vec3, Vec4};

/// Vertices of one primitive batch with their attributes.
#[derive(Clone, Debug, Default)]
pub struct Batch {
    pub positions: Vec<Vec4>,
    pub normals: Vec<Vec3>,
    pub colors: Vec<Vec4>,
    pub texcoords: Vec<Vec4>,
    pub edge_flags: Vec<bool>,
    /// `glMaterial` calls between `glBegin` and `glEnd`: they apply from vertex `.0` on.
    pub material_events: Vec<(usize, Face, MaterialParam)>,
    /// For an indexed draw: the primitive stream as indices into the vertices.
    pub indices: Option<Vec<u32>>,
}

impl Batch {
    pub fn clear(&mut self) {
        self.positions.clear();
        self.normals.clear();
        self.colors.clear();
        self.texcoords.clear();
        self.edge_flags.clear();
        self.material_events.clear();
        if let Some(v) = &mut self.indices {
            v.clear();
        }
        self.indices = None;
    }

    pub fn len(&self) -> usize {
        self.positions.len()
    }

    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    #[inline]
    pub fn push(&mut self, pos: Vec4, normal: Vec3, color: Vec4, texcoord: Vec4, edge: bool) {
        self.positions.push(pos);
        self.normals.push(normal);
        self.colors.push(color);
        self.texcoords.push(texcoord);
        self.edge_flags.push(edge);
    }
}

/// An open `glBegin`: the primitive type being collected.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Open {
    pub prim: Primitive,
}
