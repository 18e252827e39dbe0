//! Faulting memory in before it is written: the framebuffer when a context is
//! bound to a client buffer, the client buffer itself, and `glReadPixels`'s
//! destination.
//!
//! A page first written takes a page fault, about 1.5 microseconds each on a
//! virtual machine; a 256 x 256 framebuffer with its depth buffer, the client
//! buffer and a read-back are about 260 of them, a tenth of a short process's
//! time. One `madvise(MADV_POPULATE_WRITE)` (Linux 5.14) maps the pages of a
//! range writable at once, at about half the cost, and keeps their contents.
//! It is a hint: an older kernel, another system, or an address range it does
//! not take leaves the pages to fault in as before.

/// The pages lying wholly within the `len` bytes at `ptr`, mapped writable now.
/// The bytes must be memory this process may write (a live allocation); they
/// are not changed. Returns whether the kernel took the hint (never for a
/// range of fewer than 64 KiB, not worth a system call).
pub fn for_write(ptr: *mut u8, len: usize) -> bool {
    #[cfg(target_os = "linux")]
    {
        // Below this the system calls cost more than the faults they save.
        const MIN_BYTES: usize = 64 * 1024;
        const PAGE: usize = 4096;
        let (start, end) = (ptr as usize, (ptr as usize).saturating_add(len));
        let first = start.div_ceil(PAGE) * PAGE;
        let last = end / PAGE * PAGE;
        if ptr.is_null() || last <= first || last - first < MIN_BYTES {
            return false;
        }
        // SAFETY: madvise with MADV_POPULATE_WRITE changes no byte of memory and
        // no mapping: it faults in pages of a range the caller may write, or
        // fails (a page size other than 4096 makes `first` misaligned:
        // EINVAL), which is ignored.
        let r = unsafe {
            libc::madvise(
                first as *mut libc::c_void,
                last - first,
                libc::MADV_POPULATE_WRITE,
            )
        };
        r == 0
    }
    #[cfg(not(target_os = "linux"))]
    {
        let _ = (ptr, len);
        false
    }
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;

    /// Which of the pages of `mem` are resident (`mincore`).
    fn resident(mem: &[u8]) -> Vec<bool> {
        let pages = mem.len().div_ceil(4096);
        let mut v = vec![0u8; pages];
        // SAFETY: `mem` starts on a page (the test maps it) and `v` has a byte
        // for each of its pages.
        let r =
            unsafe { libc::mincore(mem.as_ptr() as *mut libc::c_void, mem.len(), v.as_mut_ptr()) };
        assert_eq!(r, 0, "mincore");
        v.iter().map(|b| b & 1 == 1).collect()
    }

    /// Fresh pages become resident, keeping their bytes; a short, unaligned
    /// or null range is left alone.
    #[test]
    fn fresh_pages_are_mapped_and_keep_their_bytes() {
        let len = 64 * 4096;
        // SAFETY: an anonymous private mapping of `len` bytes, unmapped below.
        let p = unsafe {
            libc::mmap(
                std::ptr::null_mut(),
                len,
                libc::PROT_READ | libc::PROT_WRITE,
                libc::MAP_PRIVATE | libc::MAP_ANONYMOUS,
                -1,
                0,
            )
        };
        assert_ne!(p, libc::MAP_FAILED);
        let p = p as *mut u8;
        // SAFETY: the mapping is live until munmap below.
        let mem = unsafe { std::slice::from_raw_parts_mut(p, len) };
        mem[..4096].fill(7); // the first page written, the others untouched
        assert!(
            !resident(mem)[1..].iter().any(|&r| r),
            "pages resident before"
        );
        assert!(!for_write(p, 4096), "a page is too short to ask for");
        assert!(!for_write(std::ptr::null_mut(), len));
        // Unaligned: the pages wholly inside are taken.
        let took = for_write(p.wrapping_add(100), len - 100);
        let now = resident(mem);
        if took {
            assert!(now[1..].iter().all(|&r| r), "pages not resident: {now:?}");
        } else {
            eprintln!("MADV_POPULATE_WRITE not taken (kernel before 5.14?)");
        }
        assert!(mem[..4096].iter().all(|&b| b == 7) && mem[4096..].iter().all(|&b| b == 0));
        // SAFETY: the mapping made above, no longer used.
        assert_eq!(unsafe { libc::munmap(p as *mut libc::c_void, len) }, 0);
    }
}
