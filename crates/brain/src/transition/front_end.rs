//! The interchangeable place-code front ends: visual, landmark azimuths, ideal.

use serde::{Deserialize, Serialize};

use super::consistency::same;
use super::params::{FrontEndKind, TransitionParams};
use super::place_cells::{Code, IdealPlaceCells, PlaceCells, ProductSpace};
use crate::check::{nested, Checked, Validate};
use crate::senses::{Needs, Senses};
use crate::vision::{Sighting, VisualLandmarks};

/// A place-code front end and its place cells.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum FrontEnd {
    /// Panorama → landmarks × azimuths → place cells.
    Visual {
        /// The visual system (focus points, local views, landmark neurons).
        vision: VisualLandmarks,
        /// What × where merging.
        product: ProductSpace,
        /// Place cells.
        cells: PlaceCells,
    },
    /// Landmark sensor → landmarks × azimuths → place cells.
    Landmarks {
        /// What × where merging.
        product: ProductSpace,
        /// Place cells.
        cells: PlaceCells,
    },
    /// Gaussian cells of the true position.
    Ideal(IdealPlaceCells),
}

/// Scratch buffers of a front end (not part of the learned state).
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    sightings: Vec<Sighting>,
    /// The last place code (product space), for display.
    pub code: Code,
}

impl Validate for FrontEnd {
    fn validate(&self) -> Checked {
        match self {
            FrontEnd::Visual {
                vision,
                product,
                cells,
            } => {
                nested("Visual.vision", vision)?;
                nested("Visual.product", product)?;
                nested("Visual.cells", cells)
            }
            FrontEnd::Landmarks { product, cells } => {
                nested("Landmarks.product", product)?;
                nested("Landmarks.cells", cells)
            }
            FrontEnd::Ideal(cells) => nested("Ideal", cells),
        }
    }
}

impl FrontEnd {
    /// Which front end this is.
    pub fn kind(&self) -> FrontEndKind {
        match self {
            FrontEnd::Visual { .. } => FrontEndKind::Visual,
            FrontEnd::Landmarks { .. } => FrontEndKind::Landmarks,
            FrontEnd::Ideal(_) => FrontEndKind::Ideal,
        }
    }

    /// The parameters it was built with still those of `p` (paths from the front end).
    pub fn agrees(&self, p: &TransitionParams) -> Checked {
        let cells = |name: &str, cells: &PlaceCells, product: &ProductSpace| {
            same(
                &format!("{name}.product"),
                product,
                &p.product,
                "params.product",
            )?;
            let c = |f: &str| format!("{name}.cells.{f}");
            same(
                &c("vigilance"),
                &cells.vigilance,
                &p.vigilance,
                "params.vigilance",
            )?;
            same(
                &c("max_cells"),
                &cells.max_cells,
                &p.max_places,
                "params.max_places",
            )?;
            same(&c("cosine"), &cells.cosine, &p.cosine, "params.cosine")
        };
        match self {
            FrontEnd::Visual {
                product, cells: c, ..
            } => cells("Visual", c, product),
            FrontEnd::Landmarks { product, cells: c } => cells("Landmarks", c, product),
            FrontEnd::Ideal(c) => {
                same(
                    "Ideal.sigma",
                    &c.sigma,
                    &p.ideal_sigma,
                    "params.ideal_sigma",
                )?;
                same(
                    "Ideal.vigilance",
                    &c.vigilance,
                    &p.vigilance,
                    "params.vigilance",
                )?;
                same(
                    "Ideal.max_cells",
                    &c.max_cells,
                    &p.max_places,
                    "params.max_places",
                )
            }
        }
    }

    /// A front end with no place learned.
    pub fn new(p: &TransitionParams) -> Self {
        match p.front_end {
            FrontEndKind::Visual => FrontEnd::Visual {
                vision: VisualLandmarks::new(p.vision),
                product: p.product,
                cells: PlaceCells::new(p.vigilance, p.max_places).with_cosine(p.cosine),
            },
            FrontEndKind::Landmarks => FrontEnd::Landmarks {
                product: p.product,
                cells: PlaceCells::new(p.vigilance, p.max_places).with_cosine(p.cosine),
            },
            FrontEndKind::Ideal => FrontEnd::Ideal(IdealPlaceCells {
                sigma: p.ideal_sigma,
                vigilance: p.vigilance,
                max_cells: p.max_places,
                centres: Vec::new(),
            }),
        }
    }

    /// The senses it reads.
    pub fn needs(&self) -> Needs {
        match self {
            FrontEnd::Visual { .. } => Needs {
                camera: true,
                ..Needs::default()
            },
            FrontEnd::Landmarks { .. } => Needs {
                landmarks: true,
                ..Needs::default()
            },
            FrontEnd::Ideal(_) => Needs {
                position: true,
                ..Needs::default()
            },
        }
    }

    /// Number of place cells.
    pub fn places(&self) -> usize {
        match self {
            FrontEnd::Visual { cells, .. } | FrontEnd::Landmarks { cells, .. } => cells.len(),
            FrontEnd::Ideal(c) => c.centres.len(),
        }
    }

    /// Number of learned visual landmarks (0 for the other front ends).
    pub fn landmarks(&self) -> usize {
        match self {
            FrontEnd::Visual { vision, .. } => vision.landmark_count(),
            _ => 0,
        }
    }

    /// Place-cell activities for `senses` into `out`; with `learn`, recruits landmarks
    /// and a place cell under the vigilance. Returns the recruited cell, if any.
    /// `force` recruits a cell unless one already reads above 0.95 (goal discovery).
    /// `gate` acts on the activities before the winner and the vigilance read them
    /// (path integration's, for the visual and landmark codes).
    pub fn perceive(
        &mut self,
        senses: &Senses,
        learn: bool,
        force: bool,
        s: &mut Scratch,
        out: &mut Vec<f32>,
        gate: &dyn Fn(&mut [f32]),
    ) -> Option<usize> {
        let compass = senses.compass as f32;
        match self {
            FrontEnd::Visual {
                vision,
                product,
                cells,
            } => {
                s.sightings.clear();
                if let Some(img) = &senses.camera {
                    vision.perceive(img, senses.camera_fov, compass, learn, &mut s.sightings);
                }
                product.encode(
                    s.sightings.iter().map(|x| (x.id, x.level, x.azimuth)),
                    &mut s.code,
                );
                cells.activities(&s.code, out);
                gate(out);
                learn_cells(cells, &s.code, learn, force, out)
            }
            FrontEnd::Landmarks { product, cells } => {
                let sightings = senses
                    .landmarks
                    .iter()
                    .map(|l| (l.id, 1.0, compass + l.azimuth));
                product.encode(sightings, &mut s.code);
                cells.activities(&s.code, out);
                gate(out);
                learn_cells(cells, &s.code, learn, force, out)
            }
            FrontEnd::Ideal(cells) => {
                let p = senses
                    .position
                    .map(|p| [p[0] as f32, p[1] as f32])
                    .unwrap_or([f32::NAN; 2]);
                if p[0].is_nan() {
                    out.clear();
                    out.resize(cells.centres.len(), 0.0);
                    return None;
                }
                cells.activities(p, out);
                if !learn {
                    return None;
                }
                if force && out.iter().all(|&a| a < 0.95) {
                    cells.centres.push(p);
                    out.push(1.0);
                    return Some(cells.centres.len() - 1);
                }
                cells.learn(p, out)
            }
        }
    }
}

fn learn_cells(
    cells: &mut PlaceCells,
    code: &Code,
    learn: bool,
    force: bool,
    out: &mut Vec<f32>,
) -> Option<usize> {
    if !learn {
        return None;
    }
    if force && out.iter().all(|&a| a < 0.95) && !code.is_empty() {
        let v = cells.vigilance;
        cells.vigilance = f32::INFINITY;
        let r = cells.learn(code, out);
        cells.vigilance = v;
        return r;
    }
    cells.learn(code, out)
}
