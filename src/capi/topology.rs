//! Topology booleans between grids of any two value types
//! (`oxvdb_grid_f32_topology_i32` ...), as OpenVDB's Tree::topologyUnion,
//! topologyIntersection and topologyDifference.

use crate::tools::{topology_difference, topology_intersection, topology_union};

use crate::tree::{Tree543, Value, ValueMask};

use super::boundary::boundary;
use super::error::enum_arg;
use super::error::{Error, oxvdb_status};
use super::grid::*;
use super::handle::{Kind, MutGuard, body_mut, body_ref};

/// The checked operands of a two-grid function (topology booleans, CSG, composites):
/// `a` to write, `b` to read.
pub(super) enum Operands<'a, A, B> {
    /// `a` and `b` are one handle: its body, exclusively (read `b` from it).
    Same(MutGuard<'a, A>),
    /// Two handles: `a`'s body exclusively, `b`'s shared.
    Distinct(MutGuard<'a, A>, &'a B),
}

/// Checks handles `a` and `b` (named so in errors) and borrows their bodies. One handle
/// as both operands is checked as `b` (its type may not be `b`'s), then taken as `a`
/// alone, so that no shared borrow aliases the exclusive one.
///
/// # Safety
/// As for [`body_ref`] and [`body_mut`] (header rules 1 and 2); no other borrow of either
/// body may be alive.
pub(super) unsafe fn operands<'a, KA: Kind, KB: Kind>(
    a: *mut KA,
    b: *const KB,
) -> Result<Operands<'a, KA::Body, KB::Body>, Error> {
    if std::ptr::eq(a.cast_const().cast::<u8>(), b.cast::<u8>()) {
        // SAFETY: forwarded from the caller; the borrow ends at once.
        unsafe { body_ref(b, "b")? };
        // SAFETY: forwarded; no other borrow of the handle is alive.
        return Ok(Operands::Same(unsafe { body_mut(a, "a")? }));
    }
    // SAFETY: forwarded; `a` and `b` are distinct handles, so the borrows do not alias.
    let (other, g) = unsafe { (body_ref(b, "b")?, body_mut(a, "a")?) };
    Ok(Operands::Distinct(g, other))
}

/// A topology boolean (argument `op` of `oxvdb_grid_f32_topology_f32` ...).
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_topology_op {
    /// Active where either grid is active.
    OXVDB_TOPOLOGY_UNION = 0,
    /// Active where both grids are active.
    OXVDB_TOPOLOGY_INTERSECTION = 1,
    /// Active where `a` is active and `b` is not.
    OXVDB_TOPOLOGY_DIFFERENCE = 2,
}

fn topology_op(raw: u32) -> Result<oxvdb_topology_op, Error> {
    use oxvdb_topology_op::*;
    enum_arg(
        raw,
        &[
            (OXVDB_TOPOLOGY_UNION as u32, OXVDB_TOPOLOGY_UNION),
            (
                OXVDB_TOPOLOGY_INTERSECTION as u32,
                OXVDB_TOPOLOGY_INTERSECTION,
            ),
            (OXVDB_TOPOLOGY_DIFFERENCE as u32, OXVDB_TOPOLOGY_DIFFERENCE),
        ],
        "op",
        "an oxvdb_topology_op (0 union, 1 intersection, 2 difference)",
    )
}

/// The topology of `tree` as a mask tree (its children, active tiles and active voxels).
fn mask_of<T: Value>(tree: &Tree543<T>) -> Tree543<ValueMask> {
    let mut mask = Tree543::new(ValueMask);
    topology_union(&mut mask, tree);
    mask
}

/// Applies `op` to `a` with `b`'s topology.
fn apply<T: Value>(a: &mut Tree543<T>, b: &Tree543<ValueMask>, op: oxvdb_topology_op) {
    use oxvdb_topology_op::*;
    match op {
        OXVDB_TOPOLOGY_UNION => topology_union(a, b),
        OXVDB_TOPOLOGY_INTERSECTION => topology_intersection(a, b),
        OXVDB_TOPOLOGY_DIFFERENCE => topology_difference(a, b),
    }
}

macro_rules! topology_fn {
    ($sa:ident, $sb:ident) => { paste::paste! {
        #[doc = concat!(" Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; ",
                        "`b` a ", stringify!($sb), " grid), as OpenVDB's topologyUnion / ")]
        /// topologyIntersection / topologyDifference: only active states change; where
        /// a node or tile appears in `a` it takes `a`'s value there (a tile's value or
        /// the background). Nothing is pruned. `b` is left unchanged and may be `a`
        /// itself. Frees nodes of `a` (its accessors forget their caches; iterators and
        /// cursors go stale).
        ///
        /// Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn [<oxvdb_grid_ $sa _topology_ $sb>](
            a: *mut [<oxvdb_grid_ $sa>],
            b: *const [<oxvdb_grid_ $sb>],
            op: u32,
        ) -> oxvdb_status {
            boundary(|| {
                let op = topology_op(op)?;
                // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                match unsafe { operands(a, b)? } {
                    Operands::Same(mut g) => {
                        let mask = mask_of(&g.grid.tree);
                        apply(g.tree_mut(), &mask, op);
                    }
                    Operands::Distinct(mut g, other) => {
                        // Only b's topology matters: as a mask tree, one instance of each
                        // operation per type of `a` serves every type of `b`.
                        let mask = mask_of(&other.grid.tree);
                        apply(g.tree_mut(), &mask, op);
                    }
                }
                Ok(())
            })
        }
    }};
}

/// Stamps `topology_fn!(a, b)` for `a` and every `b` of the list.
macro_rules! topology_row {
    ($sa:ident, [$($sb:ident),*]) => { $( topology_fn!($sa, $sb); )* };
}

/// Stamps `topology_fn!(a, b)` for every pair of the list.
macro_rules! topology_pairs {
    ([$($sa:ident),*], $all:tt) => { $( topology_row!($sa, $all); )* };
}

topology_pairs!(
    [f32, f64, i32, i64, bool, vec3f, mask],
    [f32, f64, i32, i64, bool, vec3f, mask]
);
