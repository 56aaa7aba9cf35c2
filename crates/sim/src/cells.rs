//! Cell populations attached to a run: their rates at the robot's true pose are recorded
//! every row as channel `cells.<name>`. A run without cells does none of this work.

use animat_cells::{Population, Scratch};
use animat_world::World;

use crate::run_error::RunError;
use crate::run_options::RunOptions;
use crate::trace::Trace;

/// The populations of a run, their channel names and the buffers they are evaluated in.
pub struct Attached<'a, 'b> {
    cells: &'a mut [&'b mut dyn Population],
    names: Vec<String>,
    scratch: Scratch,
    rates: Vec<f32>,
}

impl<'a, 'b> Attached<'a, 'b> {
    /// Prepares `cells` for `world`'s obstacles; two populations of one name are an error
    /// (they would write one channel).
    pub fn new(cells: &'a mut [&'b mut dyn Population], world: &World) -> Result<Self, RunError> {
        let mut names: Vec<String> = Vec::with_capacity(cells.len());
        for (i, c) in cells.iter_mut().enumerate() {
            let name = format!("cells.{}", c.name());
            if names.contains(&name) {
                return Err(RunError::Cells(animat_cells::CellError::new(
                    format!("cells[{i}].name"),
                    format!("{:?} is already the name of another population", c.name()),
                )));
            }
            c.prepare(world)
                .map_err(|e| RunError::Cells(e.under(&format!("cells[{i}]"))))?;
            names.push(name);
        }
        Ok(Self {
            cells,
            names,
            scratch: Scratch::default(),
            rates: Vec::new(),
        })
    }

    /// Whether no population is attached.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// Records every population's rates at `pose` as the row of `step`.
    pub fn record(&mut self, pose: [f64; 3], step: u64, trace: &mut Trace) {
        for (c, name) in self.cells.iter().zip(&self.names) {
            self.rates.resize(c.len(), 0.0);
            c.rates_at(pose, &mut self.scratch, &mut self.rates);
            trace.push_channel(name, step, &self.rates);
        }
    }

    /// Makes room in `trace` for the rows of `steps` more steps from step `first`, exactly
    /// (a growing vector would hold up to twice the rates it records).
    pub fn reserve(
        &self,
        trace: &mut Trace,
        first: u64,
        steps: usize,
        options: &RunOptions,
    ) -> Result<(), RunError> {
        let rows = rows(first, steps, options.record_every);
        for (c, name) in self.cells.iter().zip(&self.names) {
            let ch = trace.channels.entry(name.clone()).or_default();
            let fail = |e: std::collections::TryReserveError| {
                RunError::Memory(format!(
                    "recording {rows} rows of {} cells ({name}) does not fit in memory ({e}); \
                     record fewer rows (record_every)",
                    c.len()
                ))
            };
            ch.data.try_reserve_exact(rows * c.len()).map_err(fail)?;
            ch.steps.try_reserve_exact(rows).map_err(fail)?;
            ch.offsets.try_reserve_exact(rows + 1).map_err(fail)?;
        }
        Ok(())
    }
}

/// The rows recorded over `steps` steps from step `first`, one every `every` (0: none).
pub fn rows(first: u64, steps: usize, every: usize) -> usize {
    if every == 0 {
        return 0;
    }
    let k = every as u64;
    let end = first + steps as u64;
    (end.div_ceil(k) - first.div_ceil(k)) as usize
}

#[cfg(test)]
mod tests {
    use super::rows;

    #[test]
    fn rows_count_the_multiples_of_the_stride() {
        assert_eq!(rows(0, 10, 1), 10);
        assert_eq!(rows(0, 10, 3), 4); // 0, 3, 6, 9
        assert_eq!(rows(1, 10, 3), 3); // 3, 6, 9
        assert_eq!(rows(5, 0, 1), 0);
        assert_eq!(rows(0, 10, 0), 0);
    }
}
