//! The voxel write operations shared by trees and write accessors, all built on one
//! primitive: apply a closure to a voxel's value and active state.

use crate::math::Coord;

use super::value::Value;

/// Voxel writes (OpenVDB's `setValue`, `setValueOnly`, `setValueOff`, `setActiveState`,
/// `modifyValue`). Tiles are split only when a write changes them.
pub trait ValueWrite {
    /// The value type.
    type Value: Value;

    /// Applies `f` to the value and active state at `xyz`.
    fn modify_value_and_state<F: FnOnce(&mut Self::Value, &mut bool)>(&mut self, xyz: Coord, f: F);

    /// Sets the value at `xyz` and marks it active.
    #[inline(always)]
    fn set_value(&mut self, xyz: Coord, value: Self::Value) {
        self.modify_value_and_state(xyz, |v, on| (*v, *on) = (value, true));
    }

    /// Sets the value at `xyz` and leaves its active state as it is.
    #[inline(always)]
    fn set_value_only(&mut self, xyz: Coord, value: Self::Value) {
        self.modify_value_and_state(xyz, |v, _| *v = value);
    }

    /// Marks the voxel at `xyz` inactive, keeping its value.
    #[inline(always)]
    fn set_value_off(&mut self, xyz: Coord) {
        self.modify_value_and_state(xyz, |_, on| *on = false);
    }

    /// Sets the value at `xyz` and marks it inactive.
    #[inline(always)]
    fn set_value_off_to(&mut self, xyz: Coord, value: Self::Value) {
        self.modify_value_and_state(xyz, |v, on| (*v, *on) = (value, false));
    }

    /// Sets the active state at `xyz`, keeping its value.
    #[inline(always)]
    fn set_active_state(&mut self, xyz: Coord, active: bool) {
        self.modify_value_and_state(xyz, |_, on| *on = active);
    }

    /// Applies `f` to the value at `xyz` and marks it active (as OpenVDB's `modifyValue`).
    #[inline(always)]
    fn modify_value<F: FnOnce(&mut Self::Value)>(&mut self, xyz: Coord, f: F) {
        self.modify_value_and_state(xyz, |v, on| {
            f(v);
            *on = true;
        });
    }
}
