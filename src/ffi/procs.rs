//! Entry-point lookup for `OSMesaGetProcAddress` and `glXGetProcAddress[ARB]`.
//!
//! Rather than a hand-kept table that could miss a function, the lookup asks the
//! dynamic linker for the symbol in this very shared object (found with `dladdr`
//! on one of its own functions), so every exported entry point resolves and
//! nothing else does. Only the GL, GLU, GLUT, GLX and OSMesa name spaces are looked up.

use std::ffi::{c_void, CString};
use std::sync::OnceLock;

fn own_handle() -> Option<usize> {
    static HANDLE: OnceLock<Option<usize>> = OnceLock::new();
    *HANDLE.get_or_init(|| {
        let mut info: libc::Dl_info = unsafe_zeroed_info();
        // SAFETY: dladdr only reads the address and fills `info`.
        let ok = unsafe { libc::dladdr(lookup as *const c_void, &mut info) };
        if ok == 0 || info.dli_fname.is_null() {
            return None;
        }
        // SAFETY: dli_fname is a NUL-terminated path owned by the loader; RTLD_NOLOAD
        // only returns a handle to the already-loaded object (ourselves).
        let h = unsafe { libc::dlopen(info.dli_fname, libc::RTLD_NOW | libc::RTLD_NOLOAD) };
        (!h.is_null()).then_some(h as usize)
    })
}

fn unsafe_zeroed_info() -> libc::Dl_info {
    libc::Dl_info {
        dli_fname: std::ptr::null(),
        dli_fbase: std::ptr::null_mut(),
        dli_sname: std::ptr::null(),
        dli_saddr: std::ptr::null_mut(),
    }
}

/// The entry point called `name` in this library, or `None` for anything unknown.
pub fn lookup(name: &[u8]) -> Option<unsafe extern "C" fn()> {
    let ours = [&b"gl"[..], b"OSMesa"].iter().any(|p| name.starts_with(p));
    if !ours {
        return None;
    }
    let cname = CString::new(name).ok()?;
    let handle = own_handle()?;
    // SAFETY: handle is a live dlopen handle (never closed); cname is NUL-terminated.
    let sym = unsafe { libc::dlsym(handle as *mut c_void, cname.as_ptr()) };
    if sym.is_null() {
        return None;
    }
    // Only accept symbols defined in this object, not ones found in its dependencies.
    let mut info = unsafe_zeroed_info();
    let mut me = unsafe_zeroed_info();
    // SAFETY: dladdr only reads the addresses and fills the structs.
    let (a, b) = unsafe {
        (
            libc::dladdr(sym, &mut info),
            libc::dladdr(lookup as *const c_void, &mut me),
        )
    };
    if a == 0 || b == 0 || info.dli_fbase != me.dli_fbase {
        return None;
    }
    // SAFETY: the symbol is one of our exported extern "C" functions; callers cast
    // it to the right prototype as with any GetProcAddress.
    Some(unsafe { std::mem::transmute::<*mut c_void, unsafe extern "C" fn()>(sym) })
}

/// `glXGetProcAddress`: any exported entry point by name, NULL for anything unknown.
///
/// # Safety
/// `name` must be null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddress(
    name: *const libc::c_uchar,
) -> Option<unsafe extern "C" fn()> {
    if name.is_null() {
        return None;
    }
    // SAFETY: NUL-terminated per the caller's contract.
    let n = unsafe { std::ffi::CStr::from_ptr(name as *const libc::c_char) };
    lookup(n.to_bytes())
}

/// `glXGetProcAddressARB`: the same as `glXGetProcAddress`.
///
/// # Safety
/// `name` must be null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddressARB(
    name: *const libc::c_uchar,
) -> Option<unsafe extern "C" fn()> {
    // SAFETY: forwarded caller contract.
    unsafe { glXGetProcAddress(name) }
}
