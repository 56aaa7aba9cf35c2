//! The brain argument of `simulate`, `run_batch`, `decide` and `brain_rate_map`: one of
//! this module's native brain classes, locked for the call, or a Python object with
//! `step`.

use std::sync::MutexGuard;

use animat_brain::Brain;
use pyo3::prelude::*;

use crate::brains::{Commands, PyBrain, RandomWalk};
use crate::errors::{Error, Result};
use crate::follow::FollowPersonBrain;
use crate::hippocampus::HippocampusBrain;
use crate::map_brain::MapBrain;
use crate::perac::PerAcBrain;
use crate::survival::SurvivalBrain;
use crate::transition::TransitionBrain;

/// Every native brain class of this module: each has `lock()` giving a guard of a
/// `Brain`. A new brain is one more name here.
macro_rules! native_brains {
    ($apply:ident) => {
        $apply!(
            RandomWalk,
            Commands,
            TransitionBrain,
            PerAcBrain,
            MapBrain,
            SurvivalBrain,
            FollowPersonBrain,
            HippocampusBrain
        )
    };
}

/// The brain argument: a native brain of this module, or a Python object with `step`.
pub(crate) enum BrainArg {
    /// A native brain: lock it with [`lock_native`].
    Native,
    /// A Python brain, wrapped.
    Python(PyBrain),
}

/// Whether `obj` is one of this module's native brains.
pub(crate) fn is_native(obj: &Bound<'_, PyAny>) -> bool {
    macro_rules! any_of {
        ($($t:ty),*) => { false $(|| obj.cast::<$t>().is_ok())* };
    }
    native_brains!(any_of)
}

/// Sorts the brain argument `obj` into native or Python (wrapped; the error says what a
/// Python brain lacks).
pub(crate) fn brain_arg(obj: &Bound<'_, PyAny>) -> PyResult<BrainArg> {
    if is_native(obj) {
        Ok(BrainArg::Native)
    } else {
        Ok(BrainArg::Python(PyBrain::new(obj)?))
    }
}

/// A locked native brain.
trait Locked {
    fn brain(&mut self) -> &mut dyn Brain;
}

impl<T: Brain> Locked for MutexGuard<'_, T> {
    fn brain(&mut self) -> &mut dyn Brain {
        &mut **self
    }
}

/// A locked native brain.
pub(crate) struct Guard<'a>(Box<dyn Locked + 'a>);

impl Guard<'_> {
    /// The brain.
    pub(crate) fn brain(&mut self) -> &mut dyn Brain {
        self.0.brain()
    }
}

/// Locks a native brain (the caller checked `is_native`).
pub(crate) fn lock_native<'a>(obj: &'a Bound<'_, PyAny>) -> Result<Guard<'a>> {
    macro_rules! first_of {
        ($($t:ty),*) => {
            $(
                if let Ok(b) = obj.cast::<$t>() {
                    return Ok(Guard(Box::new(b.get().lock()?)));
                }
            )*
        };
    }
    native_brains!(first_of);
    Err(Error::parameter("brain", "not a native brain"))
}
