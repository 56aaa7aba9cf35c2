//! The geodesic distance from a point through the tangent vertices only is the one
//! through every vertex it sees (the path the rate maps took before).

mod common;

use animat_cells::geodesic::Geodesic;
use animat_cells::shadow::Sight;
use animat_cells::{PlaceCellParams, PlaceCells, Population, Scratch, Shapes, WallGeometry};
use common::{world, PILLAR_ROOM, SPLIT_ROOM};

/// The benchmark's 7 × 7 m room with four interior walls.
const FOUR_WALLS: &str = "[arena]\nsize = [7.0, 7.0]\n\
    [[walls]]\nfrom = [1.5, 1.5]\nto = [1.5, 4.0]\n\
    [[walls]]\nfrom = [3.5, 5.5]\nto = [6.0, 5.5]\n\
    [[walls]]\nfrom = [5.0, 1.0]\nto = [5.0, 3.0]\n\
    [[walls]]\nfrom = [2.5, 3.5]\nto = [4.0, 3.5]\n\
    [robot]\nstart = [3.5, 2.0, 0.0]\n";

/// Two walls crossing and a slanted one touching the first, so that grown obstacles
/// overlap and some of their vertices are not free.
const CROSSED: &str = "[arena]\nsize = [5.0, 4.0]\n\
    [[walls]]\nfrom = [1.0, 2.0]\nto = [3.0, 2.0]\n\
    [[walls]]\nfrom = [2.0, 1.0]\nto = [2.0, 3.0]\n\
    [[walls]]\nfrom = [3.0, 2.0]\nto = [4.2, 3.4]\n\
    [robot]\nstart = [0.5, 0.5, 0.0]\n";

/// The least of `|p − v| + field(v)` over `seen`, as `PlaceCells` takes it (f32).
fn least(seen: &[(u32, f32)], field: &[f64]) -> f32 {
    seen.iter()
        .map(|&(v, l)| l + field[v as usize] as f32)
        .fold(f32::INFINITY, f32::min)
}

#[test]
fn tangent_vertices_give_the_distances_of_all_seen_vertices() {
    for (room, centres) in [
        (
            FOUR_WALLS,
            vec![[1.0, 2.0], [3.2, 4.0], [6.5, 6.5], [5.5, 2.0]],
        ),
        (SPLIT_ROOM, vec![[3.0, 0.5], [0.3, 1.9]]),
        (PILLAR_ROOM, vec![[3.6, 2.0], [2.8, 3.6]]),
        (CROSSED, vec![[2.5, 2.5], [1.5, 1.5], [4.5, 2.5]]),
    ] {
        let w = world(room);
        let shapes = Shapes::of(&w).unwrap();
        let g = Geodesic::new(&shapes).unwrap();
        let fields: Vec<Vec<f64>> = centres.iter().map(|&c| g.field(c)).collect();
        let (mut sight, mut all, mut tangents) = (Sight::default(), Vec::new(), Vec::new());
        let (mut points, mut hidden, mut same, mut fewer) = (0, 0, 0, 0);
        let [wx, wy] = shapes.size;
        for i in 0..(wx / 0.05) as usize {
            for j in 0..(wy / 0.05) as usize {
                let p = [(i as f64 + 0.5) * 0.05, (j as f64 + 0.5) * 0.05];
                if !shapes.is_free(p) {
                    continue;
                }
                g.visible(p, &mut sight, &mut all);
                assert!(g.tangents(p, &mut sight, &mut tangents), "{p:?}");
                // A subset of the seen vertices, with the same distances.
                assert!(tangents.iter().all(|t| all.contains(t)), "{p:?}");
                fewer += all.len() - tangents.len();
                points += 1;
                for (c, field) in centres.iter().zip(&fields) {
                    // A centre in sight is at its straight distance, and the vertices
                    // are for the others: a path to a centre in sight may bend at a
                    // vertex that is no tangent, but it is never the shortest.
                    let rel = [c[0] - p[0], c[1] - p[1]];
                    if !sight.hides(rel[0] as f32, rel[1] as f32) {
                        continue;
                    }
                    hidden += 1;
                    let (old, new) = (least(&all, field), least(&tangents, field));
                    assert!(old.is_finite() && new >= old, "{p:?}: {new} < {old}");
                    assert!(new - old <= 1e-6 * old.max(1.0), "{p:?}: {new} vs {old}");
                    same += (new.to_bits() == old.to_bits()) as usize;
                }
            }
        }
        assert!(
            points > 1000 && hidden > 100,
            "{points} points, {hidden} hidden"
        );
        // Nearly all the same bits; the others differ by an ulp or two (two vertices in
        // line with p give the same length, rounded apart).
        assert!(
            same * 1000 >= hidden * 999,
            "{same} of {hidden} the same bits"
        );
        assert!(
            fewer > points,
            "{fewer} vertices left out over {points} points"
        );
    }
}

#[test]
fn geodesic_place_cells_keep_their_closed_form_distances() {
    let w = world(FOUR_WALLS);
    let p = PlaceCellParams {
        n: 30,
        widths: 1.0,
        wall_geometry: WallGeometry::Geodesic,
        seed: 3,
        ..PlaceCellParams::default()
    };
    let cells = PlaceCells::new(p, &w).unwrap();
    let g = Geodesic::new(&cells.surroundings().shapes).unwrap();
    let mut s = Scratch::default();
    let mut out = vec![0.0; 30];
    for p in [
        [0.5, 0.5],
        [1.0, 2.7],
        [2.0, 2.0],
        [3.3, 3.9],
        [6.6, 6.0],
        [4.5, 1.2],
    ] {
        cells.rates_at([p[0], p[1], 0.0], &mut s, &mut out);
        for (c, &r) in cells.centres.iter().zip(&out) {
            // Geodesic::distance takes every seen vertex, in f64.
            let d = g.distance(p, *c);
            let want = (-d * d / 2.0).exp();
            assert!(
                (r as f64 - want).abs() < 1e-6,
                "{p:?} to {c:?}: {r} vs {want}"
            );
        }
    }
}
