//! Grids of any value type a file can hold, owned ([`AnyGrid`]) or borrowed ([`GridRef`]).

use glam::Vec3;

use crate::math::{CoordBBox, Transform};
use crate::tree::{Grid, MetaMap, ValueMask};

/// The value types `.vdb` files hold that oxvdb reads and writes, by OpenVDB's names.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
pub enum ValueType {
    /// `float` (f32).
    Float,
    /// `double` (f64).
    Double,
    /// `int32` (i32).
    Int32,
    /// `int64` (i64).
    Int64,
    /// `bool`.
    Bool,
    /// `vec3s` (three f32, [`glam::Vec3`]).
    Vec3s,
    /// `mask` (topology only, [`ValueMask`]).
    Mask,
}

impl ValueType {
    /// Every value type.
    pub const ALL: [ValueType; 7] = [
        ValueType::Float,
        ValueType::Double,
        ValueType::Int32,
        ValueType::Int64,
        ValueType::Bool,
        ValueType::Vec3s,
        ValueType::Mask,
    ];

    /// OpenVDB's name: `float`, `double`, `int32`, `int64`, `bool`, `vec3s` or `mask`.
    pub fn name(self) -> &'static str {
        match self {
            ValueType::Float => "float",
            ValueType::Double => "double",
            ValueType::Int32 => "int32",
            ValueType::Int64 => "int64",
            ValueType::Bool => "bool",
            ValueType::Vec3s => "vec3s",
            ValueType::Mask => "mask",
        }
    }

    /// The value type of an OpenVDB name.
    pub fn from_name(name: &str) -> Option<ValueType> {
        ValueType::ALL.into_iter().find(|t| t.name() == name)
    }

    /// True for floating-point types, which can be saved as 16-bit floats.
    pub fn is_real(self) -> bool {
        matches!(
            self,
            ValueType::Float | ValueType::Double | ValueType::Vec3s
        )
    }
}

impl std::fmt::Display for ValueType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A grid of any value type a file can hold.
#[derive(Clone)]
pub enum AnyGrid {
    /// A `float` grid.
    Float(Grid<f32>),
    /// A `double` grid.
    Double(Grid<f64>),
    /// An `int32` grid.
    Int32(Grid<i32>),
    /// An `int64` grid.
    Int64(Grid<i64>),
    /// A `bool` grid.
    Bool(Grid<bool>),
    /// A `vec3s` grid.
    Vec3s(Grid<Vec3>),
    /// A `mask` grid.
    Mask(Grid<ValueMask>),
}

/// A borrowed grid of any value type a file can hold: what the writer takes.
#[derive(Clone, Copy)]
pub enum GridRef<'a> {
    /// A `float` grid.
    Float(&'a Grid<f32>),
    /// A `double` grid.
    Double(&'a Grid<f64>),
    /// An `int32` grid.
    Int32(&'a Grid<i32>),
    /// An `int64` grid.
    Int64(&'a Grid<i64>),
    /// A `bool` grid.
    Bool(&'a Grid<bool>),
    /// A `vec3s` grid.
    Vec3s(&'a Grid<Vec3>),
    /// A `mask` grid.
    Mask(&'a Grid<ValueMask>),
}

/// Evaluates `$body` with `$g` bound to the typed grid inside `$e` (an `AnyGrid` or
/// `GridRef`, by value or reference).
macro_rules! with_grid {
    ($kind:ident, $e:expr, $g:ident => $body:expr) => {
        match $e {
            $kind::Float($g) => $body,
            $kind::Double($g) => $body,
            $kind::Int32($g) => $body,
            $kind::Int64($g) => $body,
            $kind::Bool($g) => $body,
            $kind::Vec3s($g) => $body,
            $kind::Mask($g) => $body,
        }
    };
}
pub(crate) use with_grid;

macro_rules! conversions {
    ($($variant:ident($t:ty)),*) => {$(
        impl From<Grid<$t>> for AnyGrid {
            fn from(g: Grid<$t>) -> Self {
                AnyGrid::$variant(g)
            }
        }
        impl<'a> From<&'a Grid<$t>> for GridRef<'a> {
            fn from(g: &'a Grid<$t>) -> Self {
                GridRef::$variant(g)
            }
        }
        impl TryFrom<AnyGrid> for Grid<$t> {
            type Error = AnyGrid;
            /// The typed grid, or the grid back if it holds another type.
            fn try_from(g: AnyGrid) -> Result<Self, AnyGrid> {
                match g {
                    AnyGrid::$variant(g) => Ok(g),
                    other => Err(other),
                }
            }
        }
    )*};
}

conversions!(
    Float(f32),
    Double(f64),
    Int32(i32),
    Int64(i64),
    Bool(bool),
    Vec3s(Vec3),
    Mask(ValueMask)
);

impl PartialEq for AnyGrid {
    /// Same value type, name, metadata, transform and tree (values, states, topology).
    fn eq(&self, other: &Self) -> bool {
        let (a, b) = (self.as_ref(), other.as_ref());
        a.name() == b.name()
            && a.metadata() == b.metadata()
            && a.transform() == b.transform()
            && a.same_tree(&b)
    }
}

impl std::fmt::Debug for AnyGrid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.as_ref().fmt(f)
    }
}

impl std::fmt::Debug for GridRef<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Grid")
            .field("value_type", &self.value_type())
            .field("name", &self.name())
            .field("active_voxel_count", &self.active_voxel_count())
            .field("leaf_count", &self.leaf_count())
            .field("metadata", self.metadata())
            .field("transform", self.transform())
            .finish()
    }
}

impl<'a> From<&'a AnyGrid> for GridRef<'a> {
    fn from(g: &'a AnyGrid) -> Self {
        g.as_ref()
    }
}

impl AnyGrid {
    /// The grid, borrowed.
    pub fn as_ref(&self) -> GridRef<'_> {
        match self {
            AnyGrid::Float(g) => GridRef::Float(g),
            AnyGrid::Double(g) => GridRef::Double(g),
            AnyGrid::Int32(g) => GridRef::Int32(g),
            AnyGrid::Int64(g) => GridRef::Int64(g),
            AnyGrid::Bool(g) => GridRef::Bool(g),
            AnyGrid::Vec3s(g) => GridRef::Vec3s(g),
            AnyGrid::Mask(g) => GridRef::Mask(g),
        }
    }

    /// The value type.
    pub fn value_type(&self) -> ValueType {
        self.as_ref().value_type()
    }

    /// The grid's name.
    pub fn name(&self) -> &str {
        with_grid!(AnyGrid, self, g => &g.name)
    }

    /// Renames the grid.
    pub fn set_name(&mut self, name: impl Into<String>) {
        let name = name.into();
        with_grid!(AnyGrid, self, g => g.name = name)
    }

    /// The grid's metadata.
    pub fn metadata(&self) -> &MetaMap {
        with_grid!(AnyGrid, self, g => &g.metadata)
    }

    /// The grid's metadata, mutable.
    pub fn metadata_mut(&mut self) -> &mut MetaMap {
        with_grid!(AnyGrid, self, g => &mut g.metadata)
    }

    /// The grid's transform.
    pub fn transform(&self) -> &Transform {
        with_grid!(AnyGrid, self, g => &g.transform)
    }
}

impl<'a> GridRef<'a> {
    /// The value type.
    pub fn value_type(&self) -> ValueType {
        match self {
            GridRef::Float(_) => ValueType::Float,
            GridRef::Double(_) => ValueType::Double,
            GridRef::Int32(_) => ValueType::Int32,
            GridRef::Int64(_) => ValueType::Int64,
            GridRef::Bool(_) => ValueType::Bool,
            GridRef::Vec3s(_) => ValueType::Vec3s,
            GridRef::Mask(_) => ValueType::Mask,
        }
    }

    /// The grid's name.
    pub fn name(&self) -> &'a str {
        with_grid!(GridRef, *self, g => &g.name)
    }

    /// The grid's metadata.
    pub fn metadata(&self) -> &'a MetaMap {
        with_grid!(GridRef, *self, g => &g.metadata)
    }

    /// The grid's transform.
    pub fn transform(&self) -> &'a Transform {
        with_grid!(GridRef, *self, g => &g.transform)
    }

    /// Number of active voxels, tiles counted by their extent.
    pub fn active_voxel_count(&self) -> u64 {
        with_grid!(GridRef, *self, g => g.tree.active_voxel_count())
    }

    /// Number of leaf nodes.
    pub fn leaf_count(&self) -> u64 {
        with_grid!(GridRef, *self, g => g.tree.leaf_count())
    }

    /// The box of active voxels and tiles, if any.
    pub fn active_bbox(&self) -> Option<CoordBBox> {
        with_grid!(GridRef, *self, g => g.tree.active_bbox())
    }

    /// Bytes of memory the tree uses.
    pub fn mem_usage(&self) -> usize {
        with_grid!(GridRef, *self, g => g.tree.mem_usage())
    }

    /// True if both grids hold the same value type and equal trees (values, states,
    /// tiles and topology).
    pub fn same_tree(&self, other: &GridRef<'_>) -> bool {
        match (self, other) {
            (GridRef::Float(a), GridRef::Float(b)) => a.tree == b.tree,
            (GridRef::Double(a), GridRef::Double(b)) => a.tree == b.tree,
            (GridRef::Int32(a), GridRef::Int32(b)) => a.tree == b.tree,
            (GridRef::Int64(a), GridRef::Int64(b)) => a.tree == b.tree,
            (GridRef::Bool(a), GridRef::Bool(b)) => a.tree == b.tree,
            (GridRef::Vec3s(a), GridRef::Vec3s(b)) => a.tree == b.tree,
            (GridRef::Mask(a), GridRef::Mask(b)) => a.tree == b.tree,
            _ => false,
        }
    }
}
