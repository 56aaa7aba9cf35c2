//! The person's walker alone, on an open grid (no physics): pause statistics and modes.

use animat_world::rng::{stream, Stream};
use animat_world::{FreeGrid, PersonConfig, PersonMode, Walker};

fn walker(pause_probability: f64) -> Walker {
    let grid = FreeGrid::new([6.0, 6.0], 0.05, |x, y| {
        x > 0.3 && y > 0.3 && x < 5.7 && y < 5.7
    });
    let mut cfg = PersonConfig::at([3.0, 3.0]);
    cfg.pause_probability = pause_probability;
    cfg.pause_seconds = [0.5, 1.5];
    Walker::new(cfg, grid, stream(5, Stream::Person))
}

const FAR: ([f64; 2], f64) = ([-100.0, -100.0], 0.15);

#[test]
fn pauses_follow_the_configured_probability_and_lengths() {
    let mut w = walker(0.5);
    let (mut arrivals, mut pauses, mut paused_steps) = (0, 0, 0);
    let (mut had_path, mut was_pausing) = (false, false);
    for _ in 0..100_000 {
        w.step(0.05, FAR);
        let has_path = !w.path().is_empty();
        arrivals += (had_path && !has_path) as usize;
        had_path = has_path;
        pauses += (w.pausing() && !was_pausing) as usize;
        paused_steps += w.pausing() as usize;
        was_pausing = w.pausing();
    }
    let p = pauses as f64 / arrivals as f64;
    assert!(arrivals > 500, "{arrivals} arrivals");
    assert!(
        (p - 0.5).abs() < 0.07,
        "paused at {p} of {arrivals} arrivals"
    );
    // Uniform in [0.5, 1.5] s: 1 s, i.e. about 20 steps, on average.
    let mean = paused_steps as f64 / pauses as f64;
    assert!((mean - 20.0).abs() < 1.5, "mean pause {mean} steps");
}

#[test]
fn a_walker_waits_for_a_robot_standing_on_its_way() {
    let mut w = walker(0.0);
    w.walk_to([5.0, 3.0]);
    // The robot sits at (4, 3): the person stops short of it, then walks round it.
    let robot = ([4.0, 3.0], 0.15);
    let mut closest = f64::INFINITY;
    for _ in 0..400 {
        w.step(0.05, robot);
        let p = w.position();
        closest = closest.min((p[0] - 4.0).hypot(p[1] - 3.0));
    }
    assert!(
        closest >= 0.25 + 0.15,
        "it came within {closest} m of the robot's centre"
    );
    let p = w.position();
    assert!(
        (p[0] - 5.0).hypot(p[1] - 3.0) < 1e-9,
        "it arrived round the robot: {p:?}"
    );
    assert_eq!(w.mode(), &PersonMode::Stand);
}
