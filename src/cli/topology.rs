//! `oxvdb topology union|intersection|difference A B OUT`: the active set of A's first
//! grid combined with that of B's first grid (any two value types), written to OUT with
//! A's value type, name, transform, metadata, values, storage options and file metadata.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use oxvdb::io::AnyGrid;
use oxvdb::tools::{topology_difference, topology_intersection, topology_union};
use oxvdb::tree::{Tree543, ValueMask};

use super::CliResult;
use super::files::{read_first_grid, write_grid};

/// The topology boolean.
#[derive(ValueEnum, Clone, Copy, Debug)]
pub enum TopologyKind {
    /// Active in A or B.
    Union,
    /// Active in A and B.
    Intersection,
    /// Active in A and not in B.
    Difference,
}

/// Arguments of `oxvdb topology`.
#[derive(Args, Debug)]
pub struct TopologyArgs {
    /// The operation.
    #[arg(value_enum)]
    pub op: TopologyKind,
    /// The grid to change (the first grid of this file, any value type).
    #[arg(value_name = "A")]
    pub a: PathBuf,
    /// The grid whose active set is combined in (any value type).
    #[arg(value_name = "B")]
    pub b: PathBuf,
    /// The file to write.
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
}

/// Evaluates `$body` with `$g` bound to the typed grid inside the `AnyGrid` `$e`.
macro_rules! each_grid {
    ($e:expr, $g:ident => $body:expr) => {
        match $e {
            AnyGrid::Float($g) => $body,
            AnyGrid::Double($g) => $body,
            AnyGrid::Int32($g) => $body,
            AnyGrid::Int64($g) => $body,
            AnyGrid::Bool($g) => $body,
            AnyGrid::Vec3s($g) => $body,
            AnyGrid::Mask($g) => $body,
        }
    };
}

/// Runs `oxvdb topology`.
pub(crate) fn run(args: &TopologyArgs) -> CliResult {
    let (mut first, b) = (read_first_grid(&args.a)?, read_first_grid(&args.b)?.grid);
    // Only B's topology matters: as a mask tree, one instance of each operation per
    // type of A serves every type of B.
    let mut mask = Tree543::new(ValueMask);
    each_grid!(&b, y => topology_union(&mut mask, &y.tree));
    each_grid!(&mut first.grid, x => match args.op {
        TopologyKind::Union => topology_union(&mut x.tree, &mask),
        TopologyKind::Intersection => topology_intersection(&mut x.tree, &mask),
        TopologyKind::Difference => topology_difference(&mut x.tree, &mask),
    });
    write_grid(
        &args.output,
        &first.grid,
        Some(&first.info),
        first.file_metadata,
    )
}
