//! The VDB tree: masks, leaves, internal nodes, root, accessors and iterators.

mod accessor;
mod internal;
mod iter;
mod leaf;
mod mask;
mod metadata;
mod node;
mod prefetch;
mod root;
#[allow(clippy::module_inception)]
mod tree;
mod value;
mod write;

pub use accessor::{CacheChain, CacheEnd, Level, ReadAccessor, TreeCache, WriteAccessor};
pub use internal::InternalNode;
pub(crate) use iter::BoxedBlocks;
pub use iter::{Block, LeafVoxels, NodeInfo, ValueFilter, ValueItem, ValueIter};
pub use leaf::{Leaf3, LeafNode};
pub use mask::{BitIter, Mask};
pub use metadata::{MetaMap, MetaValue};
pub use node::{Leaf, Node};
pub use root::{MAX_FILL_REGIONS, RootNode, RootSlot, TreeError};
pub use tree::{Grid, Lower, Tree, Tree543, Tree6543, Upper};
pub use value::{LeafBuffer, Value, ValueMask};
pub use write::ValueWrite;
