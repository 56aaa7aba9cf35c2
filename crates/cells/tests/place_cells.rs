//! Place cells against closed forms: straight, occluded, and around a wall.

mod common;

use animat_cells::{
    rate_map, Centres, Description, PlaceCellParams, PlaceCells, Population, Scratch, WallGeometry,
};
use common::{close, world, SPLIT_ROOM};

fn params(geometry: WallGeometry, widths: f64) -> PlaceCellParams {
    PlaceCellParams {
        wall_geometry: geometry,
        widths,
        min_fr: 0.5,
        max_fr: 10.0,
        ..PlaceCellParams::default()
    }
}

fn rate_at(cells: &PlaceCells, pose: [f64; 3]) -> Vec<f32> {
    let mut out = vec![0.0; cells.len()];
    cells.rates_at(pose, &mut Scratch::default(), &mut out);
    out
}

/// The shortest path of a centre kept `r` from the split room's wall, from a = (1, 0.5)
/// to b = (3, 0.5): around the wall's top end, two tangents, two arcs and the top; and
/// the arcs' length.
fn around_the_wall(a: [f64; 2], r: f64) -> (f64, f64) {
    let corner = [1.95, 1.5];
    let v = [a[0] - corner[0], a[1] - corner[1]];
    let d = v[0].hypot(v[1]);
    let tangent = (d * d - r * r).sqrt();
    // The tangent point on the corner's circle, on the side away from the wall.
    let at = v[1].atan2(v[0]) - (r / d).acos() + std::f64::consts::TAU;
    let arc = r * (at - std::f64::consts::FRAC_PI_2);
    (2.0 * (tangent + arc) + 0.1, 2.0 * arc)
}

#[test]
fn gaussian_fields_have_their_closed_form() {
    let w = world(SPLIT_ROOM);
    let centres = vec![[1.2, 0.7], [0.4, 1.6], [1.0, 0.5]];
    let p = params(WallGeometry::Euclidean, 0.3);
    let cells = PlaceCells::with_centres(p, centres.clone(), &w).unwrap();
    for pose in [[1.0, 0.5, 0.0], [0.7, 1.2, 2.0], [1.5, 1.75, -1.0]] {
        let r = rate_at(&cells, pose);
        for (c, got) in centres.iter().zip(&r) {
            let d2 = (pose[0] - c[0]).powi(2) + (pose[1] - c[1]).powi(2);
            let want = 0.5 + 9.5 * (-d2 / (2.0 * 0.09)).exp();
            assert!(close(*got as f64, want, 1e-5), "{got} vs {want}");
        }
    }
}

#[test]
fn descriptions_have_their_closed_forms() {
    let w = world(SPLIT_ROOM);
    let c = vec![[1.0, 0.9]];
    let d: f64 = 0.4; // from the robot at (1, 0.5)
    let w2 = 0.3f64 * 0.3;
    let g = |s: f64| (-d * d / (2.0 * s * s)).exp();
    let cases = [
        (Description::GaussianThreshold, {
            let f = (-0.5f64).exp();
            ((g(0.3) - f).max(0.0)) / (1.0 - f)
        }),
        (Description::DiffOfGaussians, {
            let r2 = 2.25;
            (g(0.3) - (-d * d / (2.0 * w2 * r2)).exp() / r2) * r2 / (r2 - 1.0)
        }),
        (Description::TopHat, 0.0),
        (Description::OneHot, 1.0),
    ];
    for (description, f) in cases {
        let p = PlaceCellParams {
            description,
            ..params(WallGeometry::Euclidean, 0.3)
        };
        let cells = PlaceCells::with_centres(p, c.clone(), &w).unwrap();
        let got = rate_at(&cells, [1.0, 0.5, 0.0])[0] as f64;
        assert!(close(got, 0.5 + 9.5 * f, 1e-5), "{description:?}: {got}");
    }
}

#[test]
fn a_wall_in_between_silences_a_cell_with_line_of_sight() {
    let w = world(SPLIT_ROOM);
    // Behind the wall, and in plain view over its end.
    let centres = vec![[3.0, 0.5], [3.0, 1.8]];
    let los = PlaceCells::with_centres(params(WallGeometry::LineOfSight, 2.0), centres.clone(), &w)
        .unwrap();
    let straight =
        PlaceCells::with_centres(params(WallGeometry::Euclidean, 2.0), centres, &w).unwrap();
    let (a, b) = (
        rate_at(&los, [1.0, 0.5, 0.0]),
        rate_at(&straight, [1.0, 0.5, 0.0]),
    );
    assert_eq!(a[0], 0.5, "behind the wall: min_fr");
    assert!(b[0] > 3.0, "through the wall: {}", b[0]);
    // Over the wall's end (the sight line passes at y ≥ 1.5 past x = 2): seen.
    let high = rate_at(&los, [1.0, 1.8, 0.0]);
    assert!(close(
        high[1] as f64,
        0.5 + 9.5 * (-4.0f64 / 8.0).exp(),
        1e-5
    ));
}

#[test]
fn geodesic_fields_wrap_around_the_wall() {
    let w = world(SPLIT_ROOM);
    let cells = PlaceCells::with_centres(params(WallGeometry::Geodesic, 2.0), vec![[3.0, 0.5]], &w)
        .unwrap();
    let r = 0.1 - animat_cells::geodesic::SLACK;
    let (path, arcs) = around_the_wall([1.0, 0.5], r);
    let got = rate_at(&cells, [1.0, 0.5, 0.0])[0] as f64;
    // The path's polygon replaces the arcs by tangent steps of 22.5°, which are at most
    // 2 % longer than the arcs (3 mm here).
    let longest = path + 0.02 * arcs;
    let rate = |l: f64| 0.5 + 9.5 * (-l * l / 8.0).exp();
    assert!(
        got <= rate(path) + 1e-5 && got >= rate(longest) - 1e-5,
        "rate {got}, closed form {} (path {path} m)",
        rate(path)
    );
    // In plain view the geodesic is the straight line.
    let near = rate_at(&cells, [2.9, 0.3, 0.0])[0] as f64;
    assert!(close(near, rate(0.2f64.hypot(0.1) * 1.0), 1e-5), "{near}");
    let gd = cells.surroundings().shapes.clone();
    let g = animat_cells::geodesic::Geodesic::new(&gd).unwrap();
    let d = g.distance([1.0, 0.5], [3.0, 0.5]);
    assert!(d >= path - 1e-9 && d <= longest, "{d} vs {path}");
}

#[test]
fn centres_are_seeded_and_in_the_reachable_free_space() {
    let w = world(SPLIT_ROOM);
    for how in [Centres::Random, Centres::Uniform, Centres::UniformJitter] {
        let p = PlaceCellParams {
            n: 60,
            place_cell_centres: how,
            seed: 5,
            ..PlaceCellParams::default()
        };
        let a = PlaceCells::new(p.clone(), &w).unwrap();
        let b = PlaceCells::new(p.clone(), &w).unwrap();
        assert_eq!(a.centres, b.centres, "{how:?}");
        assert_eq!(a.centres.len(), 60);
        let other = PlaceCells::new(PlaceCellParams { seed: 6, ..p }, &w).unwrap();
        if how != Centres::Uniform {
            assert_ne!(a.centres, other.centres);
        }
        let shapes = &a.surroundings().shapes;
        assert!(a.centres.iter().all(|&c| shapes.is_free(c)), "{how:?}");
        // Both sides of the wall get centres.
        assert!(a.centres.iter().any(|c| c[0] < 1.9) && a.centres.iter().any(|c| c[0] > 2.1));
    }
}

#[test]
fn rate_maps_are_rates_on_a_grid_whatever_the_threads() {
    let w = world(SPLIT_ROOM);
    let p = PlaceCellParams {
        n: 25,
        seed: 1,
        ..PlaceCellParams::default()
    };
    let mut cells = PlaceCells::new(p, &w).unwrap();
    let one = animat_cells::rate_map::rate_map(&mut cells, &w, 0.1, 0.0, 1).unwrap();
    let two = rate_map(&mut cells, &w, 0.1, 0.0, 2).unwrap();
    assert_eq!((one.nx, one.ny, one.units), (40, 20, 25));
    let bits = |m: &animat_cells::RateMap| m.data.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&one), bits(&two));
    // Inside the wall and within the robot's radius of it: NaN.
    assert!(one.at(0, 5, 20).is_nan());
    assert!(one.at(0, 0, 0).is_nan());
    for (iy, ix) in [(5, 10), (3, 30), (17, 19), (12, 2)] {
        let (x, y) = ((ix as f64 + 0.5) * 0.1, (iy as f64 + 0.5) * 0.1);
        let r = rate_at(&cells, [x, y, 0.0]);
        for (u, want) in r.iter().enumerate() {
            assert_eq!(
                one.at(u, iy, ix).to_bits(),
                want.to_bits(),
                "({x}, {y}) cell {u}"
            );
        }
    }
}

#[test]
fn bad_parameters_are_named() {
    let w = world(SPLIT_ROOM);
    let bad = |p: PlaceCellParams| PlaceCells::new(p, &w).unwrap_err().field;
    let d = PlaceCellParams::default;
    assert_eq!(
        bad(PlaceCellParams {
            widths: -1.0,
            ..d()
        }),
        "widths"
    );
    assert_eq!(
        bad(PlaceCellParams {
            widths: f64::NAN,
            ..d()
        }),
        "widths"
    );
    assert_eq!(bad(PlaceCellParams { n: 0, ..d() }), "n");
    assert_eq!(bad(PlaceCellParams { min_fr: 2.0, ..d() }), "min_fr");
    assert_eq!(
        bad(PlaceCellParams {
            max_fr: -1.0,
            ..d()
        }),
        "max_fr"
    );
    assert_eq!(
        bad(PlaceCellParams {
            name: "a b".into(),
            ..d()
        }),
        "name"
    );
    let given = PlaceCellParams {
        place_cell_centres: Centres::Given,
        ..d()
    };
    assert_eq!(bad(given), "place_cell_centres");
    let e = PlaceCells::with_centres(d(), vec![[1.0, 1.0], [f64::INFINITY, 0.0]], &w).unwrap_err();
    assert_eq!(e.field, "centres[1][0]");
    // Inside the arena's frame: (20, 1) is past its side.
    let e = PlaceCells::with_centres(d(), vec![[20.0, 1.0]], &w).unwrap_err();
    assert_eq!(e.field, "centres[0][0]");
}

#[test]
fn a_maps_grid_is_kept_for_the_next_map_at_its_resolution() {
    let w = world(SPLIT_ROOM);
    let cells = PlaceCells::new(PlaceCellParams::default(), &w).unwrap();
    let s = cells.surroundings();
    let a = s.grid([1.0, 0.5], 0.1).unwrap();
    // The same region from another point: the same grid, not made again.
    let b = s.grid([1.5, 1.0], 0.1).unwrap();
    assert!(std::sync::Arc::ptr_eq(&a, &b));
    assert_eq!(
        *a,
        animat_cells::MapGrid::new(&s.shapes, s.free(), [1.0, 0.5], 0.1).unwrap()
    );
    // Another resolution, or the other side of the wall (connected over its top end, so
    // the same region here), gives the grid of its own.
    let c = s.grid([1.0, 0.5], 0.2).unwrap();
    assert_eq!((c.nx, c.ny), (20, 10));
    assert_eq!(*s.grid([3.0, 0.5], 0.1).unwrap(), *a);
}
