//! Native stack growth for the recursive walks over input-sized terms.
//!
//! Reading, compiling, printing and the term utilities walk terms recursively. A term is
//! as deep as its input (a list of 100,000 elements is a right-nested chain of 100,000
//! cells), so a fixed thread stack cannot hold every walk. Each recursive step that can go
//! one level deeper calls [`grow`]: when less than [`RED_ZONE`] bytes of the current stack
//! are left, the closure runs on a fresh heap-allocated segment of [`SEGMENT`] bytes
//! (`stacker`), so depth is bounded by memory, not by the thread's stack, and no input
//! ends the process by a stack overflow.

/// Stack left below which [`grow`] switches to a new segment. Larger than the biggest
/// single frame between two [`grow`] calls in a debug build.
pub const RED_ZONE: usize = 256 * 1024;

/// Size of each new stack segment.
pub const SEGMENT: usize = 16 << 20;

/// Runs `f`, on a new stack segment if the current one is nearly used up.
#[inline]
pub fn grow<R>(f: impl FnOnce() -> R) -> R {
    stacker::maybe_grow(RED_ZONE, SEGMENT, f)
}
