use animat_world::{ArenaConfig, World};

use super::*;

/// A 6 × 3 m room split at x = 3 by a wall from the floor to y = 2 (a door above it).
fn two_rooms() -> ArenaConfig {
    ArenaConfig::from_toml(
        r##"
        [arena]
        size = [6.0, 3.0]
        [[walls]]
        from = [3.0, 0.0]
        to = [3.0, 2.0]
        [[landmarks]]
        kind = "pillar"
        at = [1.0, 2.5]
        color = "#ff0000"
        [[zones]]
        kind = "goal"
        name = "east"
        at = [5.0, 1.0]
        radius = 0.3
        [robot]
        start = [1.0, 1.0, 0.0]
        "##,
    )
    .unwrap()
}

/// Observation buffers owned by a test.
struct Buffers {
    pano: Vec<u8>,
    floats: Vec<Vec<f32>>,
}

impl Buffers {
    fn new(task: &Task, n: usize) -> Self {
        let mut floats = vec![Vec::new(); FLOAT_SENSES];
        let mut pano = Vec::new();
        for &s in &task.layout.senses {
            match float_slot(s) {
                Some(k) => floats[k] = vec![0.0; task.layout.len(s) * n],
                None => pano = vec![0; task.layout.len(s) * n],
            }
        }
        Self { pano, floats }
    }

    fn views(&mut self) -> Observations<'_> {
        let mut obs = Observations::default();
        if !self.pano.is_empty() {
            obs.panorama = Some(&mut self.pano);
        }
        for (slot, v) in obs.floats.iter_mut().zip(self.floats.iter_mut()) {
            if !v.is_empty() {
                *slot = Some(v);
            }
        }
        obs
    }
}

fn params(goal: Goal) -> NavigateParams {
    NavigateParams {
        goal,
        observations: vec![
            Sense::Range,
            Sense::Position,
            Sense::GoalVector,
            Sense::Landmarks,
        ],
        ..NavigateParams::default()
    }
}

struct Vector {
    nav: Navigator,
    worlds: Vec<World>,
    buf: Buffers,
}

impl Vector {
    fn new(p: NavigateParams, n: usize, threads: usize) -> Self {
        let task = Task::new(two_rooms(), p).unwrap();
        let buf = Buffers::new(&task, n);
        let nav = Navigator::new(task, n, threads).unwrap();
        let worlds = nav.make_worlds().unwrap();
        Self { nav, worlds, buf }
    }

    fn reset(&mut self, seeds: &[u64]) {
        let mut w: Vec<&mut World> = self.worlds.iter_mut().collect();
        let mask = vec![true; seeds.len()];
        self.nav
            .reset(&mut w, &mask, seeds, self.buf.views())
            .unwrap();
    }

    fn step(&mut self, actions: &[f32], reset: &[bool], seeds: &[u64]) {
        let mut w: Vec<&mut World> = self.worlds.iter_mut().collect();
        self.nav
            .step(&mut w, actions, reset, seeds, self.buf.views())
            .unwrap();
    }
}

#[test]
fn resets_are_deterministic_and_starts_keep_their_distance() {
    let p = params(Goal::Zone("east".into()));
    let mut a = Vector::new(p.clone(), 4, 1);
    a.reset(&[1, 2, 3, 4]);
    let first = a.buf.floats.clone();
    let poses: Vec<[f64; 3]> = a.worlds.iter().map(|w| w.pose()).collect();
    a.reset(&[1, 2, 3, 4]);
    assert_eq!(a.buf.floats, first);
    assert_ne!(poses[0], poses[1], "different seeds draw different starts");
    for e in a.nav.episodes() {
        assert!(
            e.distance >= p.min_goal_distance,
            "start {} m away",
            e.distance
        );
        assert_eq!(e.goal(), [5.0, 1.0]);
    }
}

#[test]
fn a_steered_robot_reaches_the_goal_and_the_shaping_sums_to_the_progress() {
    let mut p = params(Goal::Point([1.0, 1.0]));
    p.shaping = 0.5;
    p.goal_reward = 2.0;
    // Without the dividing wall, steering straight at the goal always gets there.
    let mut cfg = two_rooms();
    cfg.walls.clear();
    let task = Task::new(cfg, p).unwrap();
    let buf = Buffers::new(&task, 1);
    let nav = Navigator::new(task, 1, 1).unwrap();
    let worlds = nav.make_worlds().unwrap();
    let mut v = Vector { nav, worlds, buf };
    v.reset(&[7]);
    let d0 = v.nav.episodes()[0].distance;
    let (mut total, mut steps) = (0.0, 0);
    while steps < 2000 {
        // Steer along the goal vector (obs slot 6: ahead, leftward).
        let g = &v.buf.floats[6];
        let turn = (g[1].atan2(g[0]) * 3.0).clamp(-1.5, 1.5);
        v.step(&[0.3, turn], &[false], &[0]);
        let e = &v.nav.episodes()[0];
        total += e.reward;
        steps += 1;
        if e.terminated {
            break;
        }
    }
    let e = &v.nav.episodes()[0];
    assert!(e.terminated, "the goal was not reached in {steps} steps");
    let expected = 0.5 * (d0 - e.distance) + 2.0;
    assert!((total - expected).abs() < 1e-9, "{total} vs {expected}");
}

#[test]
fn episodes_truncate_at_the_time_limit_and_autoreset_starts_anew() {
    let mut p = params(Goal::Random);
    p.max_episode_steps = Some(5);
    let mut v = Vector::new(p, 2, 1);
    v.reset(&[1, 2]);
    for k in 1..=5 {
        v.step(&[0.0, 0.5, 0.0, -0.5], &[false, false], &[0, 0]);
        let e = &v.nav.episodes()[0];
        assert_eq!((e.steps, e.truncated), (k, k == 5));
    }
    let before = v.worlds[1].pose();
    v.step(&[0.1, 0.0, 0.1, 0.0], &[true, false], &[9, 0]);
    let (e0, e1) = (&v.nav.episodes()[0], &v.nav.episodes()[1]);
    assert_eq!((e0.steps, e0.reward, e0.truncated), (0, 0.0, false));
    assert_eq!(e1.steps, 6, "world 1 was stepped, not reset");
    assert_ne!(v.worlds[1].pose(), before);
    // The reset world is the one seed 9 gives.
    let mut fresh = Vector::new(v.nav.task().params.clone(), 1, 1);
    fresh.reset(&[9]);
    assert_eq!(fresh.worlds[0].pose(), v.worlds[0].pose());
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let run = |threads| {
        let mut v = Vector::new(params(Goal::Random), 6, threads);
        v.reset(&[10, 11, 12, 13, 14, 15]);
        for k in 0..200 {
            let actions: Vec<f32> = (0..12)
                .map(|j| ((k * 7 + j * 3) % 11) as f32 / 5.0 - 1.0)
                .collect();
            let reset: Vec<bool> = v.nav.episodes().iter().map(|e| e.terminated).collect();
            v.step(&actions, &reset, &[k as u64; 6]);
        }
        (
            v.buf.floats,
            v.worlds.iter().map(|w| w.pose()).collect::<Vec<_>>(),
        )
    };
    assert_eq!(run(1), run(2));
}

#[test]
fn drawn_goals_are_far_enough_from_the_start() {
    let mut p = params(Goal::Random);
    p.min_goal_distance = 3.0;
    let mut v = Vector::new(p, 8, 1);
    v.reset(&[1, 2, 3, 4, 5, 6, 7, 8]);
    let goals: Vec<[f64; 2]> = v.nav.episodes().iter().map(|e| e.goal()).collect();
    for e in v.nav.episodes() {
        assert!(e.distance >= 3.0 - 0.15, "{}", e.distance);
    }
    assert!(goals.windows(2).any(|w| w[0] != w[1]));
}

#[test]
fn the_distance_is_the_straight_line_in_the_open_and_detours_through_the_door() {
    let task = Task::new(two_rooms(), params(Goal::Point([1.0, 1.0]))).unwrap();
    let field = &task.fixed.as_ref().unwrap().0.field;
    let d = task.distance(field, [2.0, 1.0]).unwrap();
    assert!((d - 1.0).abs() < 0.05, "{d}");
    // From (4, 1), around the wall's end: the robot's centre passes (3, 2.2), 0.05 m of
    // half thickness and 0.15 m of radius above the end at (3, 2).
    let d = task.distance(field, [4.0, 1.0]).unwrap();
    let around = 1.0f64.hypot(1.2) + 2.0f64.hypot(1.2);
    assert!(d > around * 0.99 && d < around * 1.04, "{d} vs {around}");
}

#[test]
fn bad_tasks_name_their_field() {
    let field = |p: NavigateParams| match Task::new(two_rooms(), p) {
        Err(NavigateError::Parameter(e)) => e.field,
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("accepted"),
    };
    assert_eq!(field(params(Goal::Point([7.0, 1.0]))), "goal");
    let mut p = params(Goal::Point([3.0, 1.0]));
    p.goal_radius = 0.1;
    assert_eq!(
        field(p),
        "goal",
        "a goal on the wall that no robot can reach"
    );
    let mut p = params(Goal::Point([3.0, 1.0]));
    p.goal_radius = 0.3;
    assert!(
        Task::new(two_rooms(), p).is_ok(),
        "a goal beside the wall is reachable"
    );
    assert_eq!(field(params(Goal::Zone("west".into()))), "goal");
    let mut p = params(Goal::Random);
    p.min_goal_distance = 50.0;
    assert_eq!(field(p), "min_goal_distance");
    // A goal covering the whole arena is the radius's fault, whatever the distance.
    for goal in [Goal::Random, Goal::Point([3.0, 1.0])] {
        let mut p = params(goal);
        p.goal_radius = 1000.0;
        p.min_goal_distance = 0.0;
        assert_eq!(field(p), "goal_radius");
    }
    let mut p = params(Goal::Random);
    p.observations = vec![Sense::Range, Sense::Range];
    assert_eq!(field(p), "observations[1]");
    let mut p = params(Goal::Random);
    p.goal_radius = -1.0;
    assert_eq!(field(p), "goal_radius");
    let mut cfg = two_rooms();
    cfg.landmarks.clear();
    match Task::new(cfg, params(Goal::Random)) {
        Err(NavigateError::Parameter(e)) => assert_eq!(e.field, "observations[3]"),
        _ => panic!("landmarks without landmarks accepted"),
    }
    let task = Task::new(two_rooms(), params(Goal::Random)).unwrap();
    assert!(Navigator::new(task, 0, 1).is_err());
}
