//! What a saved `FollowPersonBrain` must satisfy before it steps, and what it needs of
//! the arena: the rules of its parameters, each kernel's state consistent with them, and
//! every index it keeps (the followed link, the last winner) inside the map.

use std::f32::consts::TAU;

use super::{FollowPersonBrain, Mode};
use crate::brain::ArenaInfo;
use crate::check::{all_finite, all_finite64, in_range, index, nested, non_negative};
use crate::check::{Checked, FieldError, Validate};

/// The range fan whose first two rays are the chest sonars (left, right).
pub const SONAR: &str = "sonar";

/// `field` must hold what `params.kernels.<of>` holds: the kernels keep their own copy.
fn same<T: PartialEq>(field: &str, value: &T, params: &T, of: &str) -> Checked {
    if value == params {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            format!("must equal params.kernels.{of}, the brain's parameters"),
        ))
    }
}

impl Validate for FollowPersonBrain {
    fn validate(&self) -> Checked {
        nested("params", &self.params)?;
        let k = &self.params.kernels;
        nested("person", &self.person)?;
        same(
            "person.params",
            self.person.params(),
            &k.particles,
            "particles",
        )?;
        nested("robot", &self.robot)?;
        same(
            "robot.params",
            self.robot.params(),
            &k.particles,
            "particles",
        )?;
        same("robot.camera", self.robot.camera(), &k.camera, "camera")?;
        nested("field", &self.field)?;
        same("field.params", self.field.params(), &k.field, "field")?;
        same(
            "sigma_pi.params",
            self.sigma_pi.params(),
            &k.sigma_pi,
            "sigma_pi",
        )?;
        let it = self.interaction.params();
        same("interaction.params", it, &k.interaction, "interaction")?;
        let (slots, edges) = match &self.gng {
            Some(g) => {
                nested("gng", g)?;
                same("gng.params", g.params(), &k.gng, "gng")?;
                let weights = 2 * k.sigma_pi.outputs;
                for (e, edge) in g.edges().iter().enumerate() {
                    let n = edge.sigma_pi.len();
                    if n != 0 && n != weights {
                        return Err(FieldError::new(
                            format!("gng.edges[{e}].sigma_pi"),
                            format!("must be empty or hold 2 × sigma_pi.outputs = {weights} weights, got {n}"),
                        ));
                    }
                }
                (g.slots(), g.edges().len())
            }
            None => (0, 0),
        };
        all_finite64("last", &self.last)?;
        non_negative("elapsed", self.elapsed)?;
        non_negative("since_reflex", self.since_reflex)?;
        if ![-1.0, 0.0, 1.0].contains(&self.turn_side) {
            return Err(FieldError::new(
                "turn_side",
                format!("must be -1, 0 or 1, got {}", self.turn_side),
            ));
        }
        if let Some(d) = self.desired {
            in_range("desired", d, 0.0, TAU as f64)?;
        }
        if let Some((i, j, e)) = self.followed {
            index("followed[0]", i, slots)?;
            index("followed[1]", j, slots)?;
            index("followed[2]", e, edges)?;
            let ends = self.gng.as_ref().map(|g| g.edges()[e].ends());
            if ends != Some((i.min(j), i.max(j))) {
                return Err(FieldError::new(
                    "followed[2]",
                    format!("must be the link {i}–{j}, got {ends:?}"),
                ));
            }
        }
        if self.recent.len() > self.params.motion_window {
            return Err(FieldError::new(
                "recent",
                format!(
                    "holds {} estimates, more than motion_window ({})",
                    self.recent.len(),
                    self.params.motion_window
                ),
            ));
        }
        for (n, p) in self.recent.iter().enumerate() {
            all_finite(&format!("recent[{n}]"), p)?;
        }
        if let Some(w) = self.last_winner {
            index("last_winner", w, slots)?;
        }
        nested("avoidance", &self.avoidance)
    }
}

impl FollowPersonBrain {
    /// The ceiling camera (always), and in the approach phase the range fan `sonar`
    /// (eqs 21–22 and the reflex read its first two rays).
    pub(super) fn check_arena_for(&self, arena: &ArenaInfo) -> Checked {
        let Some([w, h]) = arena.ceiling_camera else {
            return Err(FieldError::new(
                "ceiling_camera",
                "the brain watches the person and the robot through a ceiling camera, \
                 and this arena has no [ceiling_camera]",
            ));
        };
        let [bw, bh] = self.params.image_size;
        if bw != w as f32 || bh != h as f32 {
            return Err(FieldError::new(
                "image_size",
                format!(
                    "the brain reads a ceiling image of {bw} × {bh} px, and this arena's \
                     ceiling camera gives {w} × {h} px (ceiling_camera.image_size)"
                ),
            ));
        }
        if self.mode == Mode::Approach && !arena.range.iter().any(|r| r == SONAR) {
            return Err(FieldError::new(
                "mode",
                format!(
                    "the approach phase reads the range fan {SONAR:?} (the two chest sonars \
                     of eqs 21–22), and this arena's fans are {:?}",
                    arena.range
                ),
            ));
        }
        Ok(())
    }
}
