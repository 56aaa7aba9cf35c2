//! `decide`: one decision of a brain in a world, without stepping it (a brain as the
//! policy of an environment that steps the world itself).

use animat_brain::Senses as RustSenses;
use animat_world::Percept;
use pyo3::prelude::*;

use crate::errors::Error;
use crate::native::{brain_arg, lock_native, BrainArg};
use crate::world::World;

/// Senses `world` as `brain` needs (its `needs`: camera, landmarks, range, position) and
/// returns its command (forward m/s, turn rad/s) without stepping the world. `brain` is a
/// native brain or a Python object with `step(senses)`. Sensing draws from the world's
/// noise stream, as a simulation's does.
#[pyfunction]
pub fn decide(
    py: Python<'_>,
    #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
    brain: &Bound<'_, PyAny>,
) -> PyResult<(f64, f64)> {
    let arg = brain_arg(brain)?;
    let mut w = world.lock()?;
    let mut percept = Percept::default();
    let mut senses = RustSenses::default();
    let motor = match arg {
        BrainArg::Python(mut b) => {
            let r = animat_sim::decide(&mut w, &mut b, &mut percept, &mut senses);
            match r {
                Ok(m) => m,
                Err(e) => {
                    // The brain's own exception, unchanged, as `simulate` re-raises it.
                    if let Some(err) = b.error.take() {
                        return Err(err);
                    }
                    return Err(Error::from(e).into());
                }
            }
        }
        BrainArg::Native => {
            let mut guard = lock_native(brain)?;
            let b = guard.brain();
            let wr: &mut animat_world::World = &mut w;
            py.detach(|| {
                crate::shared::guarded("brain", || {
                    animat_sim::decide(wr, b, &mut percept, &mut senses).map_err(Error::from)
                })
            })?
        }
    };
    Ok((motor.forward, motor.turn))
}
