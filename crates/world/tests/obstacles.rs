//! Obstacles added at run time: seen by the very next sense, felt by the robot, avoided
//! by the person; bad ones are refused with the field named.

use animat_world::geometry::point_rectangle_distance;
use animat_world::{ArenaConfig, Blocks, ErrorKind, SenseRequest, WallConfig, World, WorldOptions};

fn room(extra: &str) -> World {
    let text = format!("[arena]\nsize = [6.0, 3.0]\n[robot]\nstart = [1.0, 1.5, 0.0]\n{extra}");
    World::new(
        ArenaConfig::from_toml(&text).unwrap(),
        WorldOptions::default(),
    )
    .unwrap()
}

const RANGE: SenseRequest = SenseRequest {
    camera: false,
    landmarks: false,
    range: true,
};

#[test]
fn the_next_sense_sees_an_added_obstacle_and_the_robot_collides_with_it() {
    let mut w = room("");
    w.step(0.0, 0.0).unwrap();
    let before = w.sense(SenseRequest::default());
    assert_eq!(before.range[0].values[0], 0.5, "nothing ahead yet");
    // A box whose west face is at x = 1.4: 0.25 m ahead of the robot's front.
    let id = w
        .add_obstacle(WallConfig::rectangle([1.5, 1.5], [0.2, 1.0]))
        .unwrap();
    let p = w.sense(SenseRequest::default());
    let ahead = p.range[0].values[0];
    assert!((ahead - 0.25).abs() < 1e-4, "the IR ray reads {ahead}");
    let pano = p.panorama.unwrap();
    let middle = pano.columns / 2;
    assert_eq!(pano.hit[middle], id as i32, "the camera sees it");
    assert!((pano.depth[middle] - 0.4).abs() < 1e-3);
    let hits = w.with_query(|qp| {
        let ray = rapier2d::prelude::Ray::new(
            rapier2d::prelude::Vector::new(1.0, 1.5),
            rapier2d::prelude::Vector::new(1.0, 0.0),
        );
        qp.cast_ray(&ray, 5.0, true).map(|(_, toi)| toi)
    });
    assert!((hits.unwrap() - 0.4).abs() < 1e-4);
    for k in 0..400 {
        w.step(0.5, 0.0).unwrap();
        let x = w.pose()[0];
        assert!(
            x <= 1.4 - 0.15 + 0.005,
            "step {k}: the robot at x = {x} entered it"
        );
    }
    assert!(w.sense(RANGE).bump, "it rests against the obstacle");
    assert_eq!(w.added_obstacles().len(), 1);
    assert_eq!(w.scene().entities[id].label, "obstacles[0]");
}

#[test]
fn the_person_walks_around_an_added_obstacle() {
    let mut w = room("[person]\nstart = [4.0, 1.5]\npause_probability = 0.0\n");
    for _ in 0..200 {
        w.step(0.0, 0.0).unwrap();
    }
    let p = w.person_pose().unwrap();
    // A wall across the east half, placed clear of where the person is now.
    let x = if p[0] > 4.0 { 3.0 } else { 5.0 };
    let wall = WallConfig::segment([x, 0.9], [x, 2.1]);
    w.add_obstacle(wall.clone()).unwrap();
    let radius = w.config().person.as_ref().unwrap().radius;
    let (mut west, mut east) = (false, false);
    for k in 0..8000 {
        w.step(0.0, 0.0).unwrap();
        let [px, py, _] = w.person_pose().unwrap();
        let d = point_rectangle_distance([px, py], wall.from, wall.to, 0.05);
        assert!(
            d >= radius - 1e-9,
            "step {k}: the person is in the new wall ({d} m)"
        );
        west |= px < x - 0.5;
        east |= px > x + 0.5;
    }
    assert!(
        west && east,
        "it still reaches both sides, around the wall's ends"
    );
}

#[test]
fn a_robot_only_obstacle_may_cover_the_person_but_not_the_robot() {
    let mut w = room("[person]\nstart = [4.0, 1.5]\nmode = \"stand\"\n");
    let mut rug = WallConfig::rectangle([4.0, 1.5], [1.0, 1.0]);
    let e = w.add_obstacle(rug.clone()).unwrap_err();
    assert_eq!(
        (e.kind, e.field.as_str()),
        (ErrorKind::Value, "obstacle"),
        "{e}"
    );
    rug.blocks = Blocks::Robot;
    w.add_obstacle(rug).unwrap();
    let on_robot = WallConfig::rectangle([1.1, 1.5], [0.5, 0.5]);
    let e = w.add_obstacle(on_robot).unwrap_err();
    assert_eq!(e.field, "obstacle", "{e}");
}

#[test]
fn bad_obstacles_name_their_field() {
    let mut w = room("");
    let base = WallConfig::segment([3.0, 0.5], [3.0, 2.5]);
    let mut cases: Vec<(WallConfig, &str)> = Vec::new();
    let mut c = base.clone();
    c.to = [3.0, 7.0];
    cases.push((c, "obstacle.to"));
    let mut c = base.clone();
    c.from = [f64::NAN, 1.0];
    cases.push((c, "obstacle.from[0]"));
    let mut c = base.clone();
    c.to = c.from;
    cases.push((c, "obstacle.to"));
    let mut c = base.clone();
    c.thickness = -0.1;
    cases.push((c, "obstacle.thickness"));
    let mut c = base.clone();
    c.height = Some(0.0);
    cases.push((c, "obstacle.height"));
    let mut c = base.clone();
    c.pattern = animat_world::Pattern::Glyph;
    cases.push((c, "obstacle.glyph"));
    for (wall, field) in cases {
        let e = w.add_obstacle(wall).unwrap_err();
        assert_eq!(e.field, field, "{e}");
    }
    assert!(w.added_obstacles().is_empty(), "nothing was added");
}

/// Found by `parser_properties`: a fast robot driven into the tip of a wedge between a
/// slanted wall and the boundary rests there within the contact tolerance, in a sliver
/// too narrow for any cell centre of the reachable grid; it is still free.
#[test]
fn the_tip_of_a_wedge_the_robot_was_pushed_into_is_free() {
    let text = "[arena]\nsize = [4.170962459767007, 3.04193208912628]\nwall_thickness = 0.02\n\
        [robot]\nradius = 0.14743925301637054\nstart = [1.133734390245348, 0.17517639281993114, 0.0]\n\
        [[walls]]\nfrom = [0.0, 0.5757463890450284]\nto = [3.729741937509554, 0.1765004229486455]\n\
        thickness = 0.15384164861563354\n";
    let cfg = ArenaConfig::from_toml(text).unwrap();
    let w = World::new(cfg, WorldOptions { seed: 0, dt: 0.05 }).unwrap();
    // 1.0 mm into the wall and 0.4 mm below the floor's edge: within the 5 mm tolerance.
    assert!(w.is_free(1.9068788290023804, 0.1470111906528473));
    // Deeper into the tip the body does not fit at all.
    assert!(!w.is_free(2.2, 0.147));
}

#[test]
fn added_obstacles_count_against_the_arenas_bound_on_walls() {
    use animat_world::limits::MAX_ITEMS;
    // A world holding the most walls an arena may: one more added is refused.
    let mut text = String::from("[arena]\nsize = [20.0, 20.0]\n[robot]\nstart = [1.0, 1.0, 0.0]\n");
    for k in 0..MAX_ITEMS {
        let (x, y) = (5.0 + (k % 100) as f64 * 0.1, 5.0 + (k / 100) as f64 * 0.1);
        text.push_str(&format!(
            "[[walls]]\nfrom = [{x:.2}, {y:.2}]\nto = [{:.2}, {y:.2}]\nthickness = 0.02\n",
            x + 0.05
        ));
    }
    let cfg = animat_world::ArenaConfig::from_toml(&text).unwrap_or_else(|e| panic!("{e}"));
    let mut w = animat_world::World::new(cfg, animat_world::WorldOptions { seed: 0, dt: 0.05 })
        .unwrap_or_else(|e| panic!("{e}"));
    let e = w
        .add_obstacle(animat_world::WallConfig::rectangle([2.0, 2.0], [3.0, 2.2]))
        .unwrap_err();
    assert_eq!(e.field, "obstacle", "{e}");
    assert!(e.message.contains("at most 10000"), "{e}");
}

#[test]
fn a_world_with_a_fixed_layout_refuses_an_obstacle() {
    let mut w = room("");
    w.fix_layout("a test's goal fields");
    let e = w
        .add_obstacle(WallConfig::rectangle([4.0, 1.5], [0.2, 1.0]))
        .unwrap_err();
    assert_eq!(e.kind, ErrorKind::Value);
    assert_eq!(e.field, "world");
    assert!(e.message.contains("a test's goal fields"), "{}", e.message);
}
