//! The trace's memory: refused up front when a run could never hold it, grown as it is
//! filled (never `steps` rows at once), and a failed growth is an error, not an abort.

use animat_world::World;

use crate::run_error::RunError;
use crate::run_options::RunOptions;
use crate::trace::Trace;

/// Rows the trace grows by when full.
pub const GROW_ROWS: usize = 4096;

/// Bytes of one trace row besides the range fans: step, time, pose, odometry pose,
/// command and bump.
const ROW_BYTES: u64 = 8 + 8 + 24 + 24 + 16 + 1;

/// The machine's physical memory (bytes), or `None` where it cannot be read.
pub fn physical_memory() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemTotal:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

/// What recording `steps` steps with `options` needs (bytes), at least.
pub fn trace_bytes(world: &World, steps: usize, options: &RunOptions) -> u64 {
    let steps = steps as u64;
    let rows = match options.record_every {
        0 => 0,
        k => steps.div_ceil(k as u64),
    };
    let rays: u64 = if options.record_range {
        world
            .config()
            .robot
            .range
            .iter()
            .map(|r| r.angles.len() as u64)
            .sum()
    } else {
        0
    };
    let frames = match options.camera_every {
        0 => 0,
        k => steps.div_ceil(k as u64),
    };
    let cam = world.camera().config();
    let frame_bytes = (cam.rows * cam.columns * 3 + cam.columns * 8) as u64;
    rows.saturating_mul(ROW_BYTES + 4 * rays)
        .saturating_add(frames.saturating_mul(frame_bytes))
}

/// Refuses a run whose trace could never fit in this machine's memory.
pub fn check_budget(world: &World, steps: usize, options: &RunOptions) -> Result<(), RunError> {
    let need = trace_bytes(world, steps, options);
    let have = physical_memory().unwrap_or(u64::MAX);
    if need <= have {
        return Ok(());
    }
    let gib = |b: u64| b as f64 / (1u64 << 30) as f64;
    Err(RunError::Memory(format!(
        "recording {steps} steps needs about {:.1} GiB, more than this machine's {:.1} GiB; \
         record fewer rows (record_every), fewer frames (camera_every), or run in chunks",
        gib(need),
        gib(have)
    )))
}

impl Trace {
    /// Makes room for `rows` more rows, or says why it could not.
    pub fn try_reserve(&mut self, rows: usize) -> Result<(), String> {
        let held = self.step.len();
        let fail = |e: std::collections::TryReserveError| {
            format!("the trace could not grow past {held} rows ({e}); record fewer rows")
        };
        self.step.try_reserve(rows).map_err(fail)?;
        self.time.try_reserve(rows).map_err(fail)?;
        self.pose.try_reserve(rows).map_err(fail)?;
        self.odometry_pose.try_reserve(rows).map_err(fail)?;
        self.command.try_reserve(rows).map_err(fail)?;
        self.bump.try_reserve(rows).map_err(fail)?;
        for r in self.range.values_mut() {
            r.values.try_reserve(rows * r.angles.len()).map_err(fail)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use animat_world::{ArenaConfig, WorldOptions};

    fn world() -> World {
        let cfg = ArenaConfig::from_toml("[arena]\nsize = [2.0, 2.0]\n").unwrap();
        World::new(cfg, WorldOptions::default()).unwrap()
    }

    #[test]
    fn a_trace_that_could_never_fit_is_refused() {
        let w = world();
        let opts = RunOptions::default();
        // 8 IR rays: 81 + 32 bytes a row.
        assert_eq!(trace_bytes(&w, 10, &opts), 10 * (81 + 32));
        let none = RunOptions {
            record_every: 0,
            ..opts
        };
        assert_eq!(trace_bytes(&w, usize::MAX, &none), 0);
        let every10 = RunOptions {
            record_every: 10,
            record_range: false,
            ..opts
        };
        assert_eq!(trace_bytes(&w, 95, &every10), 10 * 81);
        if physical_memory().is_some() {
            let e = check_budget(&w, 1 << 40, &opts).unwrap_err();
            assert!(matches!(e, RunError::Memory(_)));
            assert!(e.to_string().starts_with("steps: "));
            assert!(check_budget(&w, 1 << 40, &none).is_ok());
        }
    }
}
