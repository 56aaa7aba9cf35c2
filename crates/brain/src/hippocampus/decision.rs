//! The choice at the intersection: the decoded direction and the view nearest it.

use serde::{Deserialize, Serialize};

/// What [`super::HippocampusBrain::decide`] chose.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Decision {
    /// The readout's direction of the summed Mhdg (degrees in [0, 360)), if any
    /// activity.
    pub decoded: Option<f32>,
    /// Index of the chosen view (of those given to `view` since the last decision).
    pub choice: usize,
    /// The chosen view's compass heading (degrees).
    pub heading: f32,
    /// The summed Mhdg.
    pub mhdg: Vec<f32>,
}
