//! Quick timings of the loop with and without 100 place cells (not a test): `cargo run
//! --release -p animat-sim --example loop_timing [box|interior]`.

use std::time::Instant;

use animat_brain::random_walk::{RandomWalk, RandomWalkParams};
use animat_cells::{PlaceCellParams, PlaceCells, Population};
use animat_sim::{run_with_cells, RunOptions, Trace};
use animat_world::{ArenaConfig, World, WorldOptions};

const WALLS: &str = "[[walls]]\nfrom = [1.5, 1.5]\nto = [1.5, 4.0]\n\
    [[walls]]\nfrom = [3.5, 5.5]\nto = [6.0, 5.5]\n\
    [[walls]]\nfrom = [5.0, 1.0]\nto = [5.0, 3.0]\n\
    [[walls]]\nfrom = [2.5, 3.5]\nto = [4.0, 3.5]\n";

fn main() {
    let only: Option<String> = std::env::args().nth(1);
    let steps = 20_000;
    for (room, walls) in [("box", ""), ("interior", WALLS)] {
        if only.as_deref().is_some_and(|o| o != room) {
            continue;
        }
        let toml = format!("[arena]\nsize = [7.0, 7.0]\n{walls}[robot]\nstart = [3.5, 2.0, 0.0]\n");
        let config = ArenaConfig::from_toml(&toml).unwrap();
        let mut world = World::new(config, WorldOptions::default()).unwrap();
        let params = PlaceCellParams {
            n: 100,
            ..Default::default()
        };
        let mut pc = PlaceCells::new(params, &world).unwrap();
        let mut walk = RandomWalk::new(RandomWalkParams::default(), 0);
        let options = RunOptions {
            record_range: false,
            ..RunOptions::default()
        };
        for with in [false, true] {
            let mut best = f64::INFINITY;
            for _ in 0..5 {
                let mut trace = Trace::default();
                let mut cells: Vec<&mut dyn Population> = Vec::new();
                if with {
                    cells.push(&mut pc);
                }
                let t = Instant::now();
                run_with_cells(
                    &mut world, &mut walk, steps, &options, &mut trace, &mut cells,
                )
                .unwrap();
                best = best.min(t.elapsed().as_secs_f64());
            }
            let what = if with { "with 100 cells" } else { "no cells" };
            println!(
                "{room} {what}: {:.0} steps/s, {:.2} us a step",
                steps as f64 / best,
                best / steps as f64 * 1e6
            );
        }
        let mut steps_only = f64::INFINITY;
        for _ in 0..5 {
            let t = Instant::now();
            for _ in 0..steps {
                world.step(0.2, 0.3).unwrap();
            }
            steps_only = steps_only.min(t.elapsed().as_secs_f64());
        }
        println!(
            "{room} World::step alone: {:.0} steps/s, {:.2} us a step",
            steps as f64 / steps_only,
            steps_only / steps as f64 * 1e6
        );
    }
}
