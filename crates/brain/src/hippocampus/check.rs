//! What the brain needs of its network and of the arena, and what a saved
//! `HippocampusBrain` must satisfy before it perceives, decides or learns.

use super::{HippocampusBrain, HippocampusParams, REQUIRED_AREAS};
use crate::brain::ArenaInfo;
use crate::check::{all_finite, in_range, length, nested, Checked, FieldError, Validate};
use crate::hippocampus::drive::{has_ray, IR};
use crate::rate::{AreaRole, Network};

/// What Algorithm 1 does with the IR rays it needs (for the arena errors).
const IR_USE: &str = "paper 003's robot finds the intersection when its IR rays at \
                      ±90° lose the side walls and an arm's end with its IR ray ahead";

/// The areas the brain drives with `set_input`.
const INPUTS: [&str; 3] = ["V1shape", "V1color", "HD"];

/// The units of `area` (the caller checked it exists).
fn units(network: &Network, area: &str) -> usize {
    network.activity(area).map_or(0, <[f32]>::len)
}

/// `network` has the areas the brain reads and drives (the three inputs as input
/// areas), and `params` fit it: no more prototypes than V1shape's units, no more colour
/// values than V1color's, and a readout of Mhdg's size. Errors name `network` or the
/// parameter.
pub(super) fn fits(params: &HippocampusParams, network: &Network) -> Checked {
    for name in REQUIRED_AREAS {
        let i = network
            .area_index(name)
            .map_err(|_| FieldError::new("network", format!("needs an area named {name:?}")))?;
        let input = network.areas()[i].role == AreaRole::Input;
        if INPUTS.contains(&name) != input {
            return Err(FieldError::new(
                format!("network.areas[{i}].role"),
                format!(
                    "area {name:?} must be {}",
                    if input {
                        "a neural area"
                    } else {
                        "an input area"
                    }
                ),
            ));
        }
    }
    let shape = units(network, "V1shape");
    if params.prototypes > shape {
        return Err(FieldError::new(
            "prototypes",
            format!(
                "must be at most V1shape's {shape} units (more would be dropped), got {}",
                params.prototypes
            ),
        ));
    }
    let colour = units(network, "V1color");
    if params.hmax.colour.len() > colour {
        return Err(FieldError::new(
            "hmax.colour.grid_rows",
            format!(
                "4 channels × {} × {} cells is more than V1color's {colour} units",
                params.hmax.colour.grid_rows, params.hmax.colour.grid_columns
            ),
        ));
    }
    let mhdg = units(network, "Mhdg");
    if params.readout.n != mhdg {
        return Err(FieldError::new(
            "readout.n",
            format!("must be Mhdg's {mhdg} units, got {}", params.readout.n),
        ));
    }
    Ok(())
}

impl HippocampusBrain {
    /// The arena has what Algorithm 1 uses: the platform zone `platform_zone` (the
    /// reward), and a range fan named "ir" with rays ahead and at ±90° (the
    /// intersection and the arms' ends). The error names `platform_zone` or `drive`.
    pub(crate) fn check_arena_for(&self, arena: &ArenaInfo) -> Checked {
        let k = self.params.platform_zone;
        let platforms: Vec<String> = (arena.zones.iter().enumerate())
            .filter(|(_, z)| *z == "platform")
            .map(|(i, _)| i.to_string())
            .collect();
        let have = if platforms.is_empty() {
            "the arena has no platform zone: add a [[zones]] of kind \"platform\" at an \
             arm's end"
                .to_string()
        } else {
            format!("its platform zones: {}", platforms.join(", "))
        };
        match arena.zones.get(k) {
            None => {
                return Err(FieldError::new(
                    "platform_zone",
                    format!(
                        "zone {k} does not exist (the arena has {} zones); the reward is \
                         the hidden platform under the robot ({have})",
                        arena.zones.len()
                    ),
                ))
            }
            Some(kind) if kind != "platform" => {
                return Err(FieldError::new(
                    "platform_zone",
                    format!("zone {k} is of kind {kind}, not the hidden platform ({have})"),
                ))
            }
            Some(_) => {}
        }
        let Some(i) = arena.range.iter().position(|r| r == IR) else {
            let fans = if arena.range.is_empty() {
                "none".to_string()
            } else {
                arena.range.join(", ")
            };
            return Err(FieldError::new(
                "robot.range",
                format!("the robot has no range fan named {IR:?} (its fans: {fans}); {IR_USE}"),
            ));
        };
        let angles = arena.range_angles.get(i).map_or(&[][..], Vec::as_slice);
        for (direction, name) in [(0.0, "0° (ahead)"), (90.0, "+90°"), (-90.0, "−90°")] {
            if !has_ray(angles, direction) {
                let list: Vec<String> = angles.iter().map(|a| format!("{a}°")).collect();
                return Err(FieldError::new(
                    "robot.range",
                    format!(
                        "the {IR:?} fan has no ray at {name} (its rays: {}); {IR_USE}",
                        list.join(", ")
                    ),
                ));
            }
        }
        Ok(())
    }
}

impl Validate for HippocampusBrain {
    /// Its parameters and network, as the constructor checks them; the front end and
    /// the readout holding those parameters (at most `prototypes` prototypes); the
    /// decision under way: Σ Mhdg of Mhdg's size, finite, and the viewed and decoded
    /// directions in [0, 360].
    fn validate(&self) -> Checked {
        nested("params", &self.params)?;
        nested("network", &self.network)?;
        fits(&self.params, &self.network).map_err(|e| {
            if e.field.starts_with("network") {
                e
            } else {
                e.under("params")
            }
        })?;
        nested("hmax", &self.hmax)?;
        if self.hmax.params() != self.params.hmax {
            return Err(FieldError::new("hmax.params", "must equal params.hmax"));
        }
        let sampled = self.hmax.prototypes().len();
        if sampled > self.params.prototypes {
            return Err(FieldError::new(
                "hmax.prototypes.patches",
                format!(
                    "holds {sampled} prototypes, more than params.prototypes ({})",
                    self.params.prototypes
                ),
            ));
        }
        nested("readout", &self.readout)?;
        if self.readout.params != self.params.readout {
            return Err(FieldError::new(
                "readout.params",
                "must equal params.readout",
            ));
        }
        let mhdg = self.params.readout.n;
        length("mhdg_sum", self.mhdg_sum.len(), mhdg, "Mhdg's units")?;
        all_finite("mhdg_sum", &self.mhdg_sum)?;
        for (k, &h) in self.view_headings.iter().enumerate() {
            in_range(&format!("view_headings[{k}]"), h, 0.0, 360.0)?;
        }
        if let Some(d) = self.decoded {
            in_range("decoded", d, 0.0, 360.0)?;
        }
        nested("trial", &self.trial)?;
        if let Some(d) = &self.trial.decision {
            length("trial.decision.mhdg", d.mhdg.len(), mhdg, "Mhdg's units")?;
        }
        nested("avoidance", &self.avoidance)
    }
}
