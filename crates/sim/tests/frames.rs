//! The frames a trace keeps are the camera's renders at their steps, byte for byte, in
//! runs continued in pieces, and for a brain that reads the camera as for one that does
//! not.

use animat_brain::{Brain, BrainError, Motor, Needs, RandomWalk, RandomWalkParams, Senses};
use animat_sim::{run, run_into, RunOptions, Trace};
use animat_world::{ArenaConfig, World, WorldOptions};

fn world() -> World {
    let path = format!(
        "{}/../../python/animat/arenas/open-field.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let cfg = ArenaConfig::from_toml(&std::fs::read_to_string(path).unwrap()).unwrap();
    World::new(cfg, WorldOptions { seed: 2, dt: 0.05 }).unwrap()
}

fn walker() -> RandomWalk {
    RandomWalk::new(RandomWalkParams::default(), 4)
}

/// A random walk that also asks for the camera (so the frame comes from its senses).
struct Looking(RandomWalk);

impl Brain for Looking {
    fn name(&self) -> &str {
        "looking"
    }
    fn needs(&self) -> Needs {
        Needs {
            camera: true,
            ..self.0.needs()
        }
    }
    fn step(&mut self, senses: &Senses) -> Result<Motor, BrainError> {
        assert!(senses.camera.is_some());
        self.0.step(senses)
    }
    fn reset(&mut self) {
        self.0.reset()
    }
}

/// Replays `trace`'s commands from a fresh world and checks every frame against a
/// render at its step.
fn assert_frames_are_renders(trace: &Trace, every: u64) {
    let mut w = world();
    let mut frames = trace.frames.iter();
    for (k, cmd) in trace.command.iter().enumerate() {
        if (k as u64).is_multiple_of(every) {
            let (step, f) = frames.next().expect("a frame at every k-th step");
            let pano = w.render();
            assert_eq!(*step, k as u64);
            assert_eq!((f.rows, f.columns), (pano.rows, pano.columns));
            assert_eq!(f.pixels, pano.pixels, "pixels of step {k}");
            assert_eq!(f.depth, pano.depth, "depths of step {k}");
            assert_eq!(f.hit, pano.hit, "hits of step {k}");
        }
        w.step(cmd[0], cmd[1]).unwrap();
    }
    assert!(frames.next().is_none());
}

#[test]
fn frames_are_the_renders_at_their_steps() {
    let opts = RunOptions {
        camera_every: 1,
        ..RunOptions::default()
    };
    let t = run(&mut world(), &mut walker(), 60, &opts).unwrap();
    assert_eq!(t.frames.len(), 60);
    let steps: Vec<u64> = t.frames.iter().map(|f| f.0).collect();
    assert_eq!(steps, (0..60).collect::<Vec<u64>>());
    assert_frames_are_renders(&t, 1);
    let every3 = RunOptions {
        camera_every: 3,
        ..RunOptions::default()
    };
    let t3 = run(&mut world(), &mut walker(), 61, &every3).unwrap();
    assert_eq!(t3.frames.len(), 21);
    assert_frames_are_renders(&t3, 3);
    // A brain that reads the camera walks the same and keeps the same frames.
    let looking = run(&mut world(), &mut Looking(walker()), 60, &opts).unwrap();
    assert_eq!(looking.frames, t.frames);
}

#[test]
fn a_run_in_pieces_keeps_the_frames_of_one_run() {
    let opts = RunOptions {
        camera_every: 2,
        ..RunOptions::default()
    };
    let whole = run(&mut world(), &mut walker(), 90, &opts).unwrap();
    let (mut w, mut b) = (world(), walker());
    let mut pieces = Trace::default();
    for n in [7, 30, 53] {
        run_into(&mut w, &mut b, n, &opts, &mut pieces).unwrap();
    }
    assert_eq!(pieces.frames, whole.frames);
    // And appended as later chunks of a trace (`Trace::extend`).
    let (mut w, mut b) = (world(), walker());
    let mut joined = Trace::default();
    for n in [41, 49] {
        let mut t = Trace::default();
        run_into(&mut w, &mut b, n, &opts, &mut t).unwrap();
        joined.extend(t);
    }
    assert_eq!(joined.frames, whole.frames);
}
