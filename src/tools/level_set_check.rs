//! Is a grid a valid narrow-band level set? OpenVDB's `tools::checkLevelSet`
//! (`CheckLevelSet::check`): the checks run in order and the first that fails is
//! reported, with the number of values that fail it.
//!
//! 1. value type floating point (always true here: the grid's type is a
//!    [`LevelSetValue`]); 2. grid class "level set"; 3. uniform voxels; 4. background at
//!    least 3 voxels (OpenVDB's `LEVEL_SET_HALF_WIDTH`); 5. no active tiles; 6. every
//!    value finite (background, tiles, voxels); 7. active voxels within
//!    [-background, background]; 8. inactive voxels and tiles of magnitude background;
//!    9. |grad| by WENO5 at zero crossings within [sqrt(0.5), sqrt(1.5)] (OpenVDB checks
//!    the squared norm within [0.5, 1.5]).
//!
//! The value checks run in parallel over chunks of leaves and sum their counts.

use rayon::prelude::*;

use crate::math::stencil::{Stencil, Weno19};
use crate::tree::{Block, Grid, Leaf, Upper, ValueFilter};

use super::level_set::LevelSetValue;

/// OpenVDB's `LEVEL_SET_HALF_WIDTH`: the least background, in voxels, of a level set.
pub const LEVEL_SET_HALF_WIDTH: f64 = 3.0;

/// The first failed check of [`check_level_set`].
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum LevelSetIssue {
    /// 2: the grid's "class" metadata is not "level set".
    NotLevelSetClass,
    /// 3: the voxels are not cubes.
    NonUniformVoxels,
    /// 4: the background is under [`LEVEL_SET_HALF_WIDTH`] voxels.
    NarrowBackground {
        /// The background value.
        background: f64,
    },
    /// 5: the tree has active tiles.
    ActiveTiles,
    /// 6: values (background, tiles or voxels) that are NaN or infinite.
    NonFinite {
        /// How many.
        count: u64,
    },
    /// 7: active voxels outside [-background, background].
    OutOfBand {
        /// How many.
        count: u64,
    },
    /// 8: inactive voxels or tiles whose magnitude is not the background.
    InactiveNotBackground {
        /// How many.
        count: u64,
    },
    /// 9: zero-crossing voxels whose squared gradient norm is outside [0.5, 1.5].
    Eikonal {
        /// How many.
        count: u64,
    },
}

impl std::fmt::Display for LevelSetIssue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LevelSetIssue::NotLevelSetClass => f.write_str("class type is not \"level set\""),
            LevelSetIssue::NonUniformVoxels => f.write_str("does not have uniform voxels"),
            LevelSetIssue::NarrowBackground { background } => write!(
                f,
                "the background value ({background}) is less than {LEVEL_SET_HALF_WIDTH} voxel units"
            ),
            LevelSetIssue::ActiveTiles => f.write_str("has active tile values"),
            LevelSetIssue::NonFinite { count } => write!(f, "{count} values are NaN or infinite"),
            LevelSetIssue::OutOfBand { count } => {
                write!(
                    f,
                    "{count} active voxels are outside [-background, background]"
                )
            }
            LevelSetIssue::InactiveNotBackground { count } => write!(
                f,
                "{count} inactive values do not have the magnitude of the background"
            ),
            LevelSetIssue::Eikonal { count } => write!(
                f,
                "{count} zero-crossing voxels have |grad|^2 outside [0.5, 1.5]"
            ),
        }
    }
}

impl std::error::Error for LevelSetIssue {}

/// OpenVDB's `math::Tolerance` of the value type: 1e-8 for f32, 1e-15 for f64.
fn tolerance<T: LevelSetValue>() -> f64 {
    if std::mem::size_of::<T>() == 4 {
        1e-8
    } else {
        1e-15
    }
}

/// Leaves per parallel chunk.
const CHUNK: usize = 64;

/// Counts, over the blocks of `grid` selected by `filter` (leaves, and tiles when
/// `tiles`), the voxels or tiles that `bad` flags (`bad(value, active)`).
fn count_bad<T: LevelSetValue>(
    grid: &Grid<T>,
    filter: ValueFilter,
    tiles: bool,
    bad: impl Fn(T) -> bool + Sync,
) -> u64 {
    let blocks: Vec<_> = grid.tree.root().blocks(tiles.then_some(filter)).collect();
    blocks
        .par_chunks(CHUNK)
        .map(|chunk| {
            let mut n = 0u64;
            for block in chunk {
                match block {
                    Block::Leaf(leaf) => {
                        n += leaf.voxels(filter).filter(|v| bad(v.value)).count() as u64
                    }
                    Block::Tile(tile) => n += bad(tile.value) as u64,
                }
            }
            n
        })
        .sum()
}

/// Counts the active voxels at a zero crossing (a face neighbour of the other sign)
/// whose squared WENO5 gradient norm is outside [0.5, 1.5] (OpenVDB's `CheckEikonal`).
fn count_eikonal<T: LevelSetValue>(grid: &Grid<T>, voxel_size: f64) -> u64 {
    let leaves: Vec<_> = grid.tree.leaves().collect();
    let zero = T::default();
    leaves
        .par_chunks(CHUNK)
        .map(|chunk| {
            let mut stencil = Stencil::<Upper<T>, Weno19>::new(&grid.tree, voxel_size);
            let mut n = 0u64;
            for leaf in chunk {
                for v in leaf.voxels(ValueFilter::On) {
                    stencil.move_to(v.coord);
                    let s = stencil.values();
                    let faces = [s[3], s[4], s[9], s[10], s[15], s[16]];
                    let crossing = if s[0] > zero {
                        faces.iter().any(|&f| f < zero)
                    } else {
                        faces.iter().any(|&f| f > zero)
                    };
                    if !crossing {
                        continue;
                    }
                    let g = stencil.norm_sq_grad(zero);
                    if g < T::from_f64(0.5) || g > T::from_f64(1.5) {
                        n += 1;
                    }
                }
            }
            n
        })
        .sum()
}

/// Runs the first `checks` (1 to 9) of OpenVDB's `checkLevelSet` on `grid`; returns the
/// first that fails, or `None` if the grid passes them all.
pub fn check_level_set<T: LevelSetValue>(grid: &Grid<T>, checks: usize) -> Option<LevelSetIssue> {
    let background = grid.tree.background();
    let bg = background.to_f64();
    let voxel = grid.transform.voxel_size();
    if checks > 1 && grid.metadata.get_str("class") != Some("level set") {
        return Some(LevelSetIssue::NotLevelSetClass);
    }
    if checks > 2 && !grid.transform.has_uniform_voxels() {
        return Some(LevelSetIssue::NonUniformVoxels);
    }
    if checks > 3 && bg / voxel.x < LEVEL_SET_HALF_WIDTH {
        return Some(LevelSetIssue::NarrowBackground { background: bg });
    }
    if checks > 4 && grid.tree.iter_value_on().any(|v| v.level > 0) {
        return Some(LevelSetIssue::ActiveTiles);
    }
    if checks > 5 {
        let count = count_bad(grid, ValueFilter::All, true, |v| !v.to_f64().is_finite())
            + !bg.is_finite() as u64;
        if count > 0 {
            return Some(LevelSetIssue::NonFinite { count });
        }
    }
    if checks > 6 {
        let count = count_bad(grid, ValueFilter::On, false, |v| {
            v < background.negative() || v > background
        });
        if count > 0 {
            return Some(LevelSetIssue::OutOfBand { count });
        }
    }
    if checks > 7 {
        let tol = tolerance::<T>();
        let count = count_bad(grid, ValueFilter::Off, true, |v| {
            (v.abs().to_f64() - bg.abs()).abs() > tol
        });
        if count > 0 {
            return Some(LevelSetIssue::InactiveNotBackground { count });
        }
    }
    if checks > 8 {
        let count = count_eikonal(grid, voxel.x);
        if count > 0 {
            return Some(LevelSetIssue::Eikonal { count });
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Coord;
    use crate::tools::level_set_sphere;
    use crate::tree::ValueWrite;

    #[test]
    fn sphere_passes_and_each_defect_is_caught() {
        let g = level_set_sphere::<f32>(10.0, [0.0; 3], 0.5, 3.0).unwrap();
        assert_eq!(check_level_set(&g, 9), None);
        let mut bad = g.clone();
        bad.metadata.insert("class", "fog volume");
        assert_eq!(
            check_level_set(&bad, 9),
            Some(LevelSetIssue::NotLevelSetClass)
        );
        assert_eq!(check_level_set(&bad, 1), None);
        let mut bad = g.clone();
        bad.tree.set_value(Coord::new(0, 0, 0), 7.0);
        assert_eq!(
            check_level_set(&bad, 9),
            Some(LevelSetIssue::OutOfBand { count: 1 })
        );
        let mut bad = g.clone();
        bad.tree.set_value_off_to(Coord::new(0, 0, 0), 0.25);
        assert_eq!(
            check_level_set(&bad, 9),
            Some(LevelSetIssue::InactiveNotBackground { count: 1 })
        );
        let mut bad = g.clone();
        bad.tree.set_value_off_to(Coord::new(1, 0, 0), f32::NAN);
        assert_eq!(
            check_level_set(&bad, 9),
            Some(LevelSetIssue::NonFinite { count: 1 })
        );
        let mut bad = g.clone();
        bad.tree
            .add_tile(1, Coord::new(4096, 0, 0), 1.0, true)
            .unwrap();
        assert_eq!(check_level_set(&bad, 9), Some(LevelSetIssue::ActiveTiles));
        let mut bad = g.clone();
        bad.tree.set_background(1.0);
        assert!(matches!(
            check_level_set(&bad, 9),
            Some(LevelSetIssue::NarrowBackground { .. })
        ));
        // A band scaled by 2 keeps its signs but breaks |grad| = 1.
        let mut bad = g.clone();
        for leaf in bad.tree.leaves_mut() {
            for i in 0..512 {
                if leaf.is_on_at(i) {
                    let v = leaf.value_at(i);
                    leaf.set_value_at(i, (2.0 * v).clamp(-1.5, 1.5));
                }
            }
        }
        assert!(matches!(
            check_level_set(&bad, 9),
            Some(LevelSetIssue::Eikonal { .. })
        ));
    }
}
