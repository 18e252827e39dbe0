//! Display-list entry points (OpenGL 1.5, section 5.4). None of these is itself
//! compiled into a list except `glCallList`, `glCallLists` and `glListBase`.

use super::*;
use crate::core::dlist::ListMode;
use crate::core::GlError;
use crate::ffi::current::{command, outside, with_ctx};

const GL_COMPILE: GLenum = 0x1300;
const GL_COMPILE_AND_EXECUTE: GLenum = 0x1301;
const GL_2_BYTES: GLenum = 0x1407;
const GL_3_BYTES: GLenum = 0x1408;
const GL_4_BYTES: GLenum = 0x1409;

#[no_mangle]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    outside("glNewList", |c| {
        let mode = match mode {
            GL_COMPILE => ListMode::Compile,
            GL_COMPILE_AND_EXECUTE => ListMode::CompileAndExecute,
            _ => return Err(GlError::InvalidEnum),
        };
        c.new_list(list, mode)
    })
}

#[no_mangle]
pub extern "C" fn glEndList() {
    outside("glEndList", |c| c.end_list())
}

#[no_mangle]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    outside("glGenLists", |c| c.lists.gen(range))
}

#[no_mangle]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    outside("glDeleteLists", |c| c.lists.delete(list, range))
}

#[no_mangle]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    outside("glIsList", |c| Ok(c.lists.is_list(list) as GLboolean))
}

#[no_mangle]
pub extern "C" fn glListBase(base: GLuint) {
    command("glListBase", move |c| {
        c.lists.base = base;
        Ok(())
    })
}

/// `glCallList` is allowed between `glBegin` and `glEnd` (the list may hold only
/// commands allowed there).
#[no_mangle]
pub extern "C" fn glCallList(list: GLuint) {
    with_ctx("glCallList", |c| c.call_list(list))
}

/// Decodes `n` list names of `type_` from `lists` (section 5.4, table 5.2).
///
/// # Safety
/// `lists` must point to `n` names of the given type.
unsafe fn decode_names(n: usize, type_: GLenum, lists: *const GLvoid) -> Result<Vec<u32>, GlError> {
    let p = lists as *const u8;
    let mut out = Vec::with_capacity(n);
    // SAFETY (all reads below): the caller guarantees n names of this type at `lists`.
    unsafe {
        for i in 0..n {
            let v = match type_ {
                GL_BYTE => *(p.add(i) as *const i8) as i64 as u32,
                GL_UNSIGNED_BYTE => *p.add(i) as u32,
                GL_SHORT => (p.add(2 * i) as *const i16).read_unaligned() as i64 as u32,
                GL_UNSIGNED_SHORT => (p.add(2 * i) as *const u16).read_unaligned() as u32,
                GL_INT => (p.add(4 * i) as *const i32).read_unaligned() as u32,
                GL_UNSIGNED_INT => (p.add(4 * i) as *const u32).read_unaligned(),
                GL_FLOAT => (p.add(4 * i) as *const f32).read_unaligned() as i64 as u32,
                GL_2_BYTES => (*p.add(2 * i) as u32) << 8 | *p.add(2 * i + 1) as u32,
                GL_3_BYTES => {
                    (*p.add(3 * i) as u32) << 16
                        | (*p.add(3 * i + 1) as u32) << 8
                        | *p.add(3 * i + 2) as u32
                }
                GL_4_BYTES => {
                    (*p.add(4 * i) as u32) << 24
                        | (*p.add(4 * i + 1) as u32) << 16
                        | (*p.add(4 * i + 2) as u32) << 8
                        | *p.add(4 * i + 3) as u32
                }
                _ => return Err(GlError::InvalidEnum),
            };
            out.push(v);
        }
    }
    Ok(out)
}

/// # Safety
/// `lists` must be null or point to `n` names of type `type_`.
#[no_mangle]
pub unsafe extern "C" fn glCallLists(n: GLsizei, type_: GLenum, lists: *const GLvoid) {
    with_ctx("glCallLists", |c| {
        if n < 0 {
            return Err(GlError::InvalidValue);
        }
        if !matches!(
            type_,
            GL_BYTE
                | GL_UNSIGNED_BYTE
                | GL_SHORT
                | GL_UNSIGNED_SHORT
                | GL_INT
                | GL_UNSIGNED_INT
                | GL_FLOAT
                | GL_2_BYTES
                | GL_3_BYTES
                | GL_4_BYTES
        ) {
            return Err(GlError::InvalidEnum);
        }
        if n == 0 {
            return Ok(());
        }
        if lists.is_null() {
            return Err(GlError::InvalidValue);
        }
        // SAFETY: lists holds n names of type_ per the caller's contract.
        let ids = unsafe { decode_names(n as usize, type_, lists) }?;
        c.call_lists(ids)
    })
}
