//! The colour buffer's pixels: storage of the framebuffer's own, or the client's
//! memory lent to it.
//!
//! OSMesa's colour buffer is the client's buffer (`OSMesaMakeCurrent`): when that
//! buffer's layout is the framebuffer's (RGBA8, bottom row first, rows `width`
//! pixels apart) the context draws into it directly, so `glFinish` has nothing
//! left to copy and the frame touches one colour buffer instead of two. Any
//! other layout (another format, `OSMESA_Y_UP` 0, a longer `OSMESA_ROW_LENGTH`)
//! keeps pixels here, copied out on `glFlush`/`glFinish`.
//!
//! Either way the buffer is a `[[u8; 4]]` slice ([`Deref`]) of one address and
//! length, so reaching a pixel costs the same whichever memory it is in.

use std::ops::{Deref, DerefMut};
use std::ptr::NonNull;

/// RGBA8 pixels, row `y` (bottom = 0) at `y * width`.
pub struct ColorBuffer {
    /// The first pixel: `owned`'s, or the client's when `lent`.
    ptr: NonNull<[u8; 4]>,
    len: usize,
    /// The storage when the pixels are not lent (never reallocated while
    /// `ptr` points into it; empty while they are).
    owned: Vec<[u8; 4]>,
    lent: bool,
}

// SAFETY: the pixels are either `owned`'s (a `Vec`, `Send` and `Sync`) or
// client memory lent for as long as this buffer stands for it (`lend`'s
// contract); they are reached only through `&self` (shared) and `&mut self`
// (exclusive), as a `Vec`'s are.
unsafe impl Send for ColorBuffer {}
// SAFETY: as for `Send`.
unsafe impl Sync for ColorBuffer {}

impl ColorBuffer {
    /// `n` pixels of the buffer's own, all zero (fresh zeroed pages from the
    /// system: nothing is written before the first clear).
    pub fn zeroed(n: usize) -> Self {
        Self::own(vec![[0; 4]; n])
    }

    fn own(mut owned: Vec<[u8; 4]>) -> Self {
        ColorBuffer {
            ptr: NonNull::new(owned.as_mut_ptr()).unwrap_or(NonNull::dangling()),
            len: owned.len(),
            owned,
            lent: false,
        }
    }

    /// The `n` pixels at `ptr` as the colour buffer. Pixels of the buffer's own,
    /// `n` of them, are copied there first (the image stays what it was);
    /// otherwise the memory's contents are the colour buffer's (the client's
    /// memory is then the GL's colour buffer, as in Mesa's OSMesa), and memory
    /// lent before is not read again: the client may have freed it. The
    /// buffer's own storage is freed. Lending the pixels already lent changes
    /// nothing.
    ///
    /// # Safety
    /// `ptr` must be valid for reads and writes of `n` pixels, reached by
    /// nothing else while this buffer stands for them: until it is dropped,
    /// lent other memory, or [`ColorBuffer::keep`]s its pixels.
    pub unsafe fn lend(&mut self, ptr: NonNull<[u8; 4]>, n: usize) {
        if self.lent && self.ptr == ptr && self.len == n {
            return;
        }
        if !self.lent && self.len == n {
            // SAFETY: `ptr` has room for `n` pixels (the caller's contract),
            // none of them `owned`'s, which holds `n`.
            unsafe { std::ptr::copy_nonoverlapping(self.owned.as_ptr(), ptr.as_ptr(), n) };
        }
        *self = ColorBuffer {
            ptr,
            len: n,
            owned: Vec::new(),
            lent: true,
        };
    }

    /// Whether the pixels are the client's ([`ColorBuffer::lend`]).
    pub fn is_lent(&self) -> bool {
        self.lent
    }

    /// Gives lent pixels back: copies them into storage of the buffer's own,
    /// which then stands for them (nothing when they are not lent). The lent
    /// memory must still be valid, as [`ColorBuffer::lend`] requires.
    pub fn keep(&mut self) {
        if self.lent {
            *self = Self::own(self.to_vec());
        }
    }

    /// Makes the buffer `n` zero pixels of its own; keeps its storage when that
    /// holds them. Lent pixels are left to the client untouched (not read).
    pub fn zero_fill(&mut self, n: usize) {
        if self.lent || self.owned.capacity() < n {
            // `vec!` of zeros allocates zeroed memory (`calloc`): past the
            // capacity that is cheaper than writing every zero.
            *self = Self::zeroed(n);
        } else {
            let mut owned = std::mem::take(&mut self.owned);
            owned.clear();
            owned.resize(n, [0; 4]);
            *self = Self::own(owned);
        }
    }
}

impl Deref for ColorBuffer {
    type Target = [[u8; 4]];

    #[inline(always)]
    fn deref(&self) -> &[[u8; 4]] {
        // SAFETY: `ptr` and `len` are `owned`'s pixels or lent ones valid for
        // reads (`lend`'s contract); `&self` shares them.
        unsafe { std::slice::from_raw_parts(self.ptr.as_ptr(), self.len) }
    }
}

impl DerefMut for ColorBuffer {
    #[inline(always)]
    fn deref_mut(&mut self) -> &mut [[u8; 4]] {
        // SAFETY: as in `deref`, valid for writes too, and `&mut self` is the
        // only way to them.
        unsafe { std::slice::from_raw_parts_mut(self.ptr.as_ptr(), self.len) }
    }
}

impl Clone for ColorBuffer {
    /// A copy of the pixels in storage of its own (a snapshot of lent ones).
    fn clone(&self) -> Self {
        Self::own(self.to_vec())
    }
}

impl PartialEq for ColorBuffer {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
}

impl PartialEq<Vec<[u8; 4]>> for ColorBuffer {
    fn eq(&self, other: &Vec<[u8; 4]>) -> bool {
        **self == other[..]
    }
}

impl PartialEq<ColorBuffer> for Vec<[u8; 4]> {
    fn eq(&self, other: &ColorBuffer) -> bool {
        self[..] == **other
    }
}

impl std::fmt::Debug for ColorBuffer {
    /// The pixels, as a `Vec`'s.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lent_pixels_are_the_clients_and_kept_ones_a_copy() {
        let mut client = vec![[1u8, 2, 3, 4]; 6];
        let mut other = vec![[5u8; 4]; 6];
        let mut c = ColorBuffer::zeroed(4);
        assert!(c.iter().all(|p| *p == [0; 4]) && !c.is_lent());
        // SAFETY: `client` and `other` outlive every use of `c` below and are
        // read here only while not lent.
        unsafe { c.lend(NonNull::new(client.as_mut_ptr()).unwrap(), 6) };
        assert!(c.is_lent());
        assert_eq!(
            c[5],
            [1, 2, 3, 4],
            "another size: the client's contents are the buffer's"
        );
        c[2] = [9, 9, 9, 9];
        let snapshot = c.clone();
        c.keep();
        assert!(!c.is_lent() && c == snapshot);
        c[3] = [7, 7, 7, 7];
        assert_eq!(
            client[2],
            [9, 9, 9, 9],
            "drawn while lent: in the client's memory"
        );
        assert_eq!(client[3], [1, 2, 3, 4], "drawn after keep: not");
        // SAFETY: as above.
        unsafe { c.lend(NonNull::new(client.as_mut_ptr()).unwrap(), 6) };
        assert_eq!(
            client[3],
            [7, 7, 7, 7],
            "pixels of its own, as many: copied over"
        );
        // SAFETY: as above.
        unsafe { c.lend(NonNull::new(other.as_mut_ptr()).unwrap(), 6) };
        assert_eq!(
            c[3], [5; 4],
            "from lent memory to other memory: the new memory's"
        );
        c.zero_fill(4);
        assert_eq!(&c[..], &[[0; 4]; 4]);
        assert_eq!(
            (other[3], client[3]),
            ([5; 4], [7; 4]),
            "both left as they were"
        );
    }
}
