//! animat._animat: thin PyO3 bindings over animat-world, animat-brain and animat-sim.
//! The public API is the `animat` Python package; this module is private.

use pyo3::prelude::*;

mod arena;
mod args;
mod brain_maps;
mod brains;
mod cells;
mod convert;
mod errors;
mod follow;
mod hippocampus;
mod map_brain;
mod native;
mod params;
mod perac;
mod persist;
mod policy;
mod rate_network;
mod senses;
mod shared;
mod simulate;
mod survival;
mod trace;
mod transition;
mod vector_env;
mod world;

#[pymodule]
fn _animat(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<arena::Arena>()?;
    m.add_class::<world::World>()?;
    m.add_class::<senses::Senses>()?;
    m.add_class::<trace::Trace>()?;
    m.add_class::<brains::RandomWalk>()?;
    m.add_class::<brains::Commands>()?;
    m.add_class::<transition::TransitionBrain>()?;
    m.add_class::<perac::PerAcBrain>()?;
    m.add_class::<map_brain::MapBrain>()?;
    m.add_class::<survival::SurvivalBrain>()?;
    m.add_class::<hippocampus::HippocampusBrain>()?;
    m.add_class::<rate_network::RateNetwork>()?;
    m.add_function(wrap_pyfunction!(rate_network::paper003_network, m)?)?;
    m.add_class::<follow::FollowPersonBrain>()?;
    cells::register(m)?;
    m.add_function(wrap_pyfunction!(brain_maps::brain_rate_map, m)?)?;
    m.add_function(wrap_pyfunction!(arena::presets, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::run_batch, m)?)?;
    m.add_class::<vector_env::NavigateVector>()?;
    m.add("NAVIGATE_SENSES", vector_env::sense_names())?;
    m.add_function(wrap_pyfunction!(policy::decide, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
