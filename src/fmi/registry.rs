//! Which pointers this layer has handed to C and not yet freed: the live instances (`fmi2Component`,
//! [`INSTANCES`]) and the live FMU states (`fmi2FMUstate`, [`FMU_STATES`]).
//!
//! A pointer is live from [`Registry::into_raw`] (fmi2Instantiate, fmi2GetFMUstate or fmi2DeSerializeFMUstate
//! with a NULL `*FMUstate`) until [`Registry::take`] (fmi2FreeInstance, fmi2FreeFMUstate). Checking a pointer
//! the importer passes is a look-up of its address in a set: an unknown pointer (freed, foreign, misaligned,
//! an instance passed as an FMU state or the other way round) is never read through, so detecting it is not
//! undefined behaviour. Freeing removes the address under the lock before the memory is released, so of two
//! frees of one pointer exactly one frees it.
//!
//! This is process-wide bookkeeping of addresses, not model state: every instance still owns all of its state,
//! and instances stay independent (`canBeInstantiatedOnlyOncePerProcess = false`). Each loaded copy of the
//! shared library has its own registry, so a pointer of another copy is foreign.
//!
//! What the registry cannot tell, and what therefore remains the importer's duty (abi.rs, `# Safety`):
//! - That no other call uses the pointer at the same time. The look-up and the use are not one atomic step, so
//!   one instance must not be called from two threads at once, and an instance or FMU state must not be freed
//!   (or an FMU state overwritten by fmi2GetFMUstate/fmi2DeSerializeFMUstate) while another call uses it.
//! - That a live address is the object the importer means: after a free the allocator may hand the same address
//!   to a new instance or FMU state, which is then live — a use of the old pointer reaches the new object (memory
//!   safe, but the importer's mistake).

use super::instance::Instance;
use super::snapshot::Snapshot;
use std::collections::BTreeSet;
use std::marker::PhantomData;
use std::sync::{PoisonError, RwLock};

/// The live instances: every fmi2Component this layer returned and did not free.
pub static INSTANCES: Registry<Instance> = Registry::new();

/// The live FMU states: every fmi2FMUstate this layer returned and did not free.
pub static FMU_STATES: Registry<Snapshot> = Registry::new();

/// The addresses of the `Box<T>` handed to C and not yet taken back.
///
/// Invariant: an address is in the set only if it was returned by `Box::into_raw` in [`Registry::into_raw`] of
/// this registry and has not been removed by [`Registry::take`] since, so it points to a valid `T` that the
/// registry owns. The set is private and changed only by those two functions.
pub struct Registry<T> {
    addrs: RwLock<BTreeSet<usize>>,
    /// The registry owns the `T`s at its addresses (without being `Send`/`Sync`-restricted by them: the
    /// addresses are plain numbers; the `T`s are reached only through the unsafe accessors).
    _owns: PhantomData<fn() -> T>,
}

impl<T> Default for Registry<T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T> Registry<T> {
    pub const fn new() -> Registry<T> {
        Registry { addrs: RwLock::new(BTreeSet::new()), _owns: PhantomData }
    }

    // A panic cannot happen while the lock is held (set operations only; allocation failure aborts), so a
    // poisoned lock still guards a consistent set.
    fn read(&self) -> std::sync::RwLockReadGuard<'_, BTreeSet<usize>> {
        self.addrs.read().unwrap_or_else(PoisonError::into_inner)
    }

    fn write(&self) -> std::sync::RwLockWriteGuard<'_, BTreeSet<usize>> {
        self.addrs.write().unwrap_or_else(PoisonError::into_inner)
    }

    /// Hands `b` to C: leaks it and records its address, which is live until [`Registry::take`].
    pub fn into_raw(&self, b: Box<T>) -> *mut T {
        // Distinct live boxes have distinct addresses only if T is not zero-sized.
        const { assert!(size_of::<T>() > 0) };
        let p = Box::into_raw(b);
        self.write().insert(p as usize);
        p
    }

    /// Whether `p` is live (handed out and not taken back). Only compares the address; `p` may be anything.
    pub fn is_live(&self, p: *const T) -> bool {
        !p.is_null() && self.read().contains(&(p as usize))
    }

    /// The `T` behind `p` if `p` is live, else None.
    ///
    /// # Safety
    /// While the reference is used (`'a`), `p` must not be passed to [`Registry::take`] and no other reference
    /// to `*p` may be used (the importer's duty: one call at a time per instance or FMU state).
    pub unsafe fn get_mut<'a>(&self, p: *mut T) -> Option<&'a mut T> {
        if self.is_live(p) {
            // SAFETY: p is live, so (invariant) it came from Box::into_raw and was not freed: a valid, aligned,
            // initialised T. It stays valid and unaliased for 'a by this function's contract.
            Some(unsafe { &mut *p })
        } else {
            None
        }
    }

    /// The `T` behind `p`, shared, if `p` is live, else None.
    ///
    /// # Safety
    /// While the reference is used (`'a`), `p` must not be passed to [`Registry::take`] and no `&mut` to `*p`
    /// (from [`Registry::get_mut`]) may be used.
    pub unsafe fn get<'a>(&self, p: *const T) -> Option<&'a T> {
        if self.is_live(p) {
            // SAFETY: p is live, so (invariant) it points to a valid, aligned, initialised T; no &mut to it is
            // used and it is not freed during 'a by this function's contract.
            Some(unsafe { &*p })
        } else {
            None
        }
    }

    /// Takes the `T` behind `p` back (for freeing) if `p` is live; then `p` is no longer live. None (and
    /// nothing happens) if `p` is not live: NULL, foreign, or already taken.
    ///
    /// # Safety
    /// No reference to `*p` obtained from [`Registry::get_mut`] or [`Registry::get`] may be used afterwards.
    pub unsafe fn take(&self, p: *mut T) -> Option<Box<T>> {
        let removed = !p.is_null() && self.write().remove(&(p as usize));
        if removed {
            // SAFETY: p was live, so (invariant) it came from Box::into_raw of a Box<T> and was not freed; this
            // call removed it from the set under the write lock, so no other take can rebuild the Box, and no
            // reference to *p is used any more (this function's contract).
            Some(unsafe { Box::from_raw(p) })
        } else {
            None
        }
    }

    /// How many pointers are live (for tests and diagnostics).
    pub fn len(&self) -> usize {
        self.read().len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn live_from_into_raw_until_take() {
        let r: Registry<String> = Registry::new();
        let p = r.into_raw(Box::new("a".to_string()));
        assert!(r.is_live(p));
        assert!(!r.is_live(std::ptr::null()));
        assert!(!r.is_live(p.wrapping_byte_add(1)), "an address inside the allocation is not live");
        // SAFETY: p is live and no other reference to it exists.
        assert_eq!(unsafe { r.get(p) }.map(String::as_str), Some("a"));
        // SAFETY: as above.
        unsafe { r.get_mut(p) }.unwrap().push('b');
        // SAFETY: no reference from get/get_mut is used after this.
        let b = unsafe { r.take(p) }.expect("live");
        assert_eq!(*b, "ab");
        assert!(!r.is_live(p), "not live once taken (the Box still holds the memory, so the address is not reused)");
        // SAFETY: p is not live: take only looks it up.
        assert!(unsafe { r.take(p) }.is_none(), "a second take does nothing");
        // SAFETY: p is not live: get only looks it up.
        assert!(unsafe { r.get(p) }.is_none());
        drop(b);
        assert!(r.is_empty());
    }

    #[test]
    fn foreign_pointers_are_not_live() {
        let r: Registry<u64> = Registry::new();
        let other: Registry<u64> = Registry::new();
        let q = other.into_raw(Box::new(7));
        let on_stack = [0u64; 4];
        assert!(!r.is_live(q), "another registry's pointer");
        assert!(!r.is_live(on_stack.as_ptr()));
        // SAFETY: not live in r: only looked up, never dereferenced.
        assert!(unsafe { r.take(on_stack.as_ptr().cast_mut()) }.is_none());
        assert_eq!(on_stack, [0; 4]);
        // SAFETY: q is live in `other` and unused elsewhere.
        drop(unsafe { other.take(q) });
    }

    #[test]
    fn shared_between_threads() {
        static R: Registry<[u64; 3]> = Registry::new();
        let handles: Vec<_> = (0..4u64)
            .map(|t| {
                std::thread::spawn(move || {
                    let mine: Vec<usize> = (0..50).map(|k| R.into_raw(Box::new([t, k, t * k])) as usize).collect();
                    mine
                })
            })
            .collect();
        let all: Vec<usize> = handles.into_iter().flat_map(|h| h.join().unwrap()).collect();
        assert_eq!(R.len(), 200);
        // Taken back on other threads, in another order; each exactly once.
        let (even, odd): (Vec<usize>, Vec<usize>) = all.iter().rev().partition(|a| (*a / 8) % 2 == 0);
        let takers: Vec<_> = [even, odd]
            .into_iter()
            .map(|part| {
                std::thread::spawn(move || {
                    for a in part {
                        let p = a as *mut [u64; 3];
                        // SAFETY: live, and used by no other thread (each address is in one part).
                        let b = unsafe { R.take(p) }.expect("live");
                        assert_eq!(b[2], b[0] * b[1]);
                        // SAFETY: no longer live: only looked up.
                        assert!(unsafe { R.take(p) }.is_none());
                    }
                })
            })
            .collect();
        for h in takers {
            h.join().unwrap();
        }
        assert!(R.is_empty());
    }
}
