//! Level-set CSG on float and double grids: union, intersection, difference, in place
//! or into a new grid (`oxvdb_grid_f32_csg`, `_csg_move`, `_csg_copy`).

use crate::tools::{CsgOp, csg_borrowed, csg_copy, csg_steal};
use crate::tree::Grid;

use super::boundary::{Out, boundary};
use super::error::enum_arg;
use super::error::{Error, OXVDB_STATUS_INVALID_ARGUMENT, oxvdb_status};
use super::grid::{GridBody, oxvdb_grid_f32, oxvdb_grid_f64};
use super::handle::{body_mut, body_ref, new_handle};
use super::topology::{Operands, operands};

/// A CSG operation on two level sets (argument `op` of `oxvdb_grid_f32_csg` ...).
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_csg_op {
    /// Inside either grid: `min(a, b)`.
    OXVDB_CSG_UNION = 0,
    /// Inside both grids: `max(a, b)`.
    OXVDB_CSG_INTERSECTION = 1,
    /// Inside `a` and outside `b`: `max(a, -b)`.
    OXVDB_CSG_DIFFERENCE = 2,
}

fn csg_op(raw: u32) -> Result<CsgOp, Error> {
    use oxvdb_csg_op::*;
    enum_arg(
        raw,
        &[
            (OXVDB_CSG_UNION as u32, CsgOp::Union),
            (OXVDB_CSG_INTERSECTION as u32, CsgOp::Intersection),
            (OXVDB_CSG_DIFFERENCE as u32, CsgOp::Difference),
        ],
        "op",
        "an oxvdb_csg_op (0 union, 1 intersection, 2 difference)",
    )
}

fn csg_error(e: crate::tools::CsgError) -> Error {
    Error::new(OXVDB_STATUS_INVALID_ARGUMENT, e.to_string())
}

macro_rules! csg_api {
    ($s:ident, $t:ty) => {
        paste::paste! {
            /// Combines level set `b` into level set `a` in place (`op`, an `oxvdb_csg_op`),
            /// as OpenVDB's csgUnion / csgIntersection / csgDifference with pruning: where
            /// one grid's tile decides a region, the other's nodes there are dropped or
            /// copied whole; voxels are compared only where both grids have leaves; the
            /// result is pruned to inactive +-background tiles. Works in index space (the
            /// transforms are not compared); `b` is left unchanged and may be `a` itself.
            /// Fails with OXVDB_STATUS_INVALID_ARGUMENT if a background is not positive (no
            /// level set) and OXVDB_STATUS_INVALID_ENUM for an unknown `op`. Frees nodes of
            /// `a` (its accessors forget their caches; iterators and cursors go stale).
            ///
            /// Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _csg>](
                a: *mut [<oxvdb_grid_ $s>],
                b: *const [<oxvdb_grid_ $s>],
                op: u32,
            ) -> oxvdb_status {
                boundary(|| {
                    let op = csg_op(op)?;
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    match unsafe { operands(a, b)? } {
                        Operands::Same(mut g) => [<csg_self_ $s>](&mut g, op),
                        Operands::Distinct(mut g, other) => {
                            csg_borrowed(g.tree_mut(), &other.grid.tree, op).map_err(csg_error)
                        }
                    }
                })
            }

            /// `a op b` in place as `oxvdb_grid_..._csg` computes it, but `b`'s nodes move
            /// into `a` instead of being copied, and `b` is left an empty grid with its
            /// background, transform, name and metadata, as OpenVDB documents for its
            /// csgUnion / csgIntersection / csgDifference (10.0.1 itself leaves the nodes
            /// it did not take in `b`); the faster call where `b` is no longer needed. If `b` is `a`, as `_csg`. Fails as
            /// `_csg` does, and then changes neither grid. Frees nodes of both (their
            /// accessors forget their caches; iterators and cursors go stale).
            ///
            /// Ownership: borrows both grids for the call. Threads: writes `a` and `b`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _csg_move>](
                a: *mut [<oxvdb_grid_ $s>],
                b: *mut [<oxvdb_grid_ $s>],
                op: u32,
            ) -> oxvdb_status {
                boundary(|| {
                    let op = csg_op(op)?;
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    match unsafe { operands(a, b.cast_const())? } {
                        Operands::Same(mut g) => [<csg_self_ $s>](&mut g, op),
                        Operands::Distinct(mut g, _) => {
                            // SAFETY: header rules 1 and 2; `b` is not `a` (checked by
                            // `operands`) and its shared borrow there is not used again.
                            let mut other = unsafe { body_mut(b, "b")? };
                            csg_steal(g.tree_mut(), other.tree_mut(), op).map_err(csg_error)
                        }
                    }
                })
            }

            /// `a = a op a` for one grid passed as both operands.
            fn [<csg_self_ $s>](g: &mut GridBody<$t>, op: CsgOp) -> Result<(), Error> {
                let out = csg_copy(&g.grid.tree, &g.grid.tree, op).map_err(csg_error)?;
                *g.tree_mut() = out;
                Ok(())
            }

            /// A new grid holding `a op b` (`op`, an `oxvdb_csg_op`) with `a`'s transform,
            /// name and metadata: what `oxvdb_grid_..._csg` would leave in a copy of `a`.
            /// Fails as that function does.
            ///
            /// Ownership: `*grid_out` is a new handle owned by the caller; free it with
            /// `_free`. Threads: reads `a` and `b`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _csg_copy>](
                a: *const [<oxvdb_grid_ $s>],
                b: *const [<oxvdb_grid_ $s>],
                op: u32,
                grid_out: *mut *mut [<oxvdb_grid_ $s>],
            ) -> oxvdb_status {
                boundary(|| {
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    let (x, y, out) = unsafe {
                        (body_ref(a, "a")?, body_ref(b, "b")?, Out::new(grid_out, "grid_out")?)
                    };
                    let op = csg_op(op)?;
                    let tree = csg_copy(&x.grid.tree, &y.grid.tree, op).map_err(csg_error)?;
                    let grid = Grid::<$t> {
                        tree,
                        transform: x.grid.transform,
                        name: x.grid.name.clone(),
                        metadata: x.grid.metadata.clone(),
                    };
                    out.write(new_handle(GridBody::from_grid(grid)));
                    Ok(())
                })
            }
        }
    };
}

csg_api!(f32, f32);
csg_api!(f64, f64);
