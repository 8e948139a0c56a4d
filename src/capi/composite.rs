//! Composites of two grids of one type (`oxvdb_grid_f32_composite` ...): voxel-wise
//! max, min, sum, product and replacement, as OpenVDB's compMax, compMin, compSum,
//! compMul and compReplace.

use crate::tools::{CompositeOp, comp_replace, composite_borrowed};

use super::boundary::boundary;
use super::error::enum_arg;
use super::error::{Error, oxvdb_status};
use super::grid::{
    oxvdb_grid_bool, oxvdb_grid_f32, oxvdb_grid_f64, oxvdb_grid_i32, oxvdb_grid_i64,
    oxvdb_grid_vec3f,
};
use super::topology::{Operands, operands};

/// A composite of two grids (argument `op` of `oxvdb_grid_f32_composite` ...).
#[repr(u32)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum oxvdb_composite_op {
    /// The larger value (vectors: the longer one), OpenVDB's compMax.
    OXVDB_COMPOSITE_MAX = 0,
    /// The smaller value (vectors: the shorter one), compMin.
    OXVDB_COMPOSITE_MIN = 1,
    /// The sum (bool: or; integers wrap), compSum.
    OXVDB_COMPOSITE_SUM = 2,
    /// The product (vectors per component; bool: and; integers wrap), compMul.
    OXVDB_COMPOSITE_MUL = 3,
    /// `b`'s active values written over `a`, compReplace.
    OXVDB_COMPOSITE_REPLACE = 4,
}

/// The operation `raw` names: a combining op, or `None` for replace.
fn composite_op(raw: u32) -> Result<Option<CompositeOp>, Error> {
    use oxvdb_composite_op::*;
    enum_arg(
        raw,
        &[
            (OXVDB_COMPOSITE_MAX as u32, Some(CompositeOp::Max)),
            (OXVDB_COMPOSITE_MIN as u32, Some(CompositeOp::Min)),
            (OXVDB_COMPOSITE_SUM as u32, Some(CompositeOp::Sum)),
            (OXVDB_COMPOSITE_MUL as u32, Some(CompositeOp::Mul)),
            (OXVDB_COMPOSITE_REPLACE as u32, None),
        ],
        "op",
        "an oxvdb_composite_op (0 max ... 4 replace)",
    )
}

macro_rules! composite_api {
    ($s:ident) => {
        paste::paste! {
            /// Combines `b` into `a` in place (`op`, an `oxvdb_composite_op`). Max, min, sum
            /// and product combine every value and tile of `a` with `b`'s at the same place
            /// (OpenVDB's combineExtended, no pruning): the result is active where either
            /// grid is, and the backgrounds combine too. Replace makes the active set the
            /// union of both and writes `b`'s active values (tiles as tiles) over `a`'s.
            /// `b` is left unchanged and may be `a` itself. Frees nodes of `a` (its
            /// accessors forget their caches; iterators and cursors go stale).
            ///
            /// Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn [<oxvdb_grid_ $s _composite>](
                a: *mut [<oxvdb_grid_ $s>],
                b: *const [<oxvdb_grid_ $s>],
                op: u32,
            ) -> oxvdb_status {
                boundary(|| {
                    let op = composite_op(op)?;
                    let apply = |tree: &mut _, other: &_| match op {
                        Some(op) => composite_borrowed(tree, other, op),
                        None => comp_replace(tree, other),
                    };
                    // SAFETY: header rules 1 and 2: valid pointers, handles checked.
                    match unsafe { operands(a, b)? } {
                        Operands::Same(mut g) => {
                            let other = g.grid.tree.clone();
                            apply(g.tree_mut(), &other);
                        }
                        Operands::Distinct(mut g, other) => apply(g.tree_mut(), &other.grid.tree),
                    }
                    Ok(())
                })
            }
        }
    };
}

composite_api!(f32);
composite_api!(f64);
composite_api!(i32);
composite_api!(i64);
composite_api!(bool);
composite_api!(vec3f);
