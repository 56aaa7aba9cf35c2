//! The network description file: areas (Table A1) and projections (Tables A2–A3) as
//! serde structs, parsed from TOML with errors that name the field path, and validated
//! before a [`crate::rate::Network`] is built from them.

use std::collections::HashMap;

use serde::{Deserialize, Serialize};

use super::plasticity::{BcmParams, TdParams};
use super::wiring::Shape;
use crate::check::{count, finite, in_range, nested, non_negative, positive};
use crate::check::{Checked, FieldError, Validate};

/// A projection's receptive field, as its `topology` key gives it.
pub use super::topology::Topology;

/// The paper's default description: Tables A1–A3 of paper 003 (see docs/reproduction.md, paper 003).
pub const PAPER003_TOML: &str = include_str!("paper003.toml");

/// A whole network: its areas and the projections between them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetworkDescription {
    /// A name for the description (free text).
    #[serde(default)]
    pub name: String,
    /// Cycles per input (Section 2.5: "the neuron network runs for 13 cycles"); also the
    /// period of the theta rhythm (eq 5) and the delay of the TD rule (eq 9).
    #[serde(default = "thirteen")]
    pub cycles_per_input: u32,
    /// The areas, in order (Table A1).
    pub areas: Vec<AreaDescription>,
    /// The projections (Tables A2–A3).
    #[serde(default)]
    pub projections: Vec<ProjectionDescription>,
    /// The value system S of eq 9: the area whose mean activity is S(t). Without one,
    /// S ≡ 0 and the TD signal is ±1 on reward and 0 otherwise.
    #[serde(default)]
    pub value_area: Option<String>,
}

fn thirteen() -> u32 {
    13
}
fn one() -> f32 {
    1.0
}

/// What drives an area's activity.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AreaRole {
    /// Updated every cycle by eqs 2–4.
    #[default]
    Neural,
    /// Set from outside with `Network::set_input` (V1color, V1shape, HD).
    Input,
    /// Driven by the theta rhythm TR(n) of eq 5 (every unit has the same activity).
    Theta,
}

/// One neural area (a row of Table A1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AreaDescription {
    /// The area's name as in the paper ("CA3", "ECII&III", ...).
    pub name: String,
    /// Number of rows of the area's grid.
    pub rows: u32,
    /// Number of columns of the area's grid.
    pub cols: u32,
    /// Scaling factor g (Table A1).
    #[serde(default = "one")]
    pub g: f32,
    /// Firing threshold δfire of eq 4.
    #[serde(default)]
    pub fire_threshold: f32,
    /// Voltage-dependent threshold δvdep (Table A1): voltage-dependent projections
    /// count only where the voltage-independent input reaches it.
    #[serde(default)]
    pub vdep_threshold: f32,
    /// Persistence ω of the unit activity (ε of eq 3).
    #[serde(default)]
    pub persistence: f32,
    /// Whether the area's units are inhibitory (their projections must be negative).
    #[serde(default)]
    pub inhibitory: bool,
    /// What drives the area.
    #[serde(default)]
    pub role: AreaRole,
}

/// Which learning rule changes a projection's weights.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "rule", rename_all = "lowercase")]
pub enum Plasticity {
    /// Fixed weights (Table A2).
    #[default]
    None,
    /// The modified BCM rule (eqs 6–7, Table A3).
    Bcm(BcmParams),
    /// The TD reward rule (eqs 8–9).
    Td(TdParams),
}

/// One projection (a row of Table A2 or A3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProjectionDescription {
    /// Presynaptic area.
    pub from: String,
    /// Postsynaptic area.
    pub to: String,
    /// Receptive field.
    pub topology: Topology,
    /// Connection probability P of each candidate pair.
    pub probability: f32,
    /// Basic strength (negative: inhibitory).
    pub strength: f32,
    /// Variation range: weights are uniform in strength ± variation / 2.
    #[serde(default)]
    pub variation: f32,
    /// Synaptic persistence φ: I(t) = φ·W s(t) + (1 − φ)·I(t − 1); 1 is eq 2 as printed.
    #[serde(default = "one")]
    pub persistence: f32,
    /// Whether the projection is voltage-dependent (gated by the target's δvdep).
    #[serde(default)]
    pub voltage_dependent: bool,
    /// The learning rule.
    #[serde(default)]
    pub plasticity: Plasticity,
    /// Input gain: multiplies the projection's input Σ_j w_ij s_j (default 1, ≥ 0). It
    /// amplifies a pathway without changing its weights or how they learn
    /// (docs/reproduction.md, paper 003, "input gain").
    #[serde(default = "one")]
    pub gain: f32,
}

/// A description error: the field path ("projections[3].to") and what is wrong.
pub type DescriptionError = FieldError;

/// The most areas a description may have (the paper's has 20).
pub const MAX_AREAS: usize = 256;
/// The most projections (the paper's has 38).
pub const MAX_PROJECTIONS: usize = 4_096;
/// The most units an area may have: 65,536 (the paper's largest has 900).
pub const MAX_AREA_UNITS: usize = 65_536;
/// The most candidate synapses (postsynaptic units × receptive field) over all the
/// projections: 2^24, 11 times the paper's 1.5 million. Wiring draws one number per
/// candidate, and with probability 1 each becomes a synapse (16 bytes with its index).
pub const MAX_CANDIDATES: u64 = 1 << 24;
/// The longest period of the theta rhythm and the cycles of one view (the paper's 13).
pub const MAX_CYCLES_PER_INPUT: u32 = 1_000;

impl NetworkDescription {
    /// Parse a TOML description and validate it.
    pub fn from_toml(text: &str) -> Result<Self, DescriptionError> {
        let de = toml::Deserializer::parse(text)
            .map_err(|e| FieldError::new("(toml)", e.to_string()))?;
        let desc: Self = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            FieldError::new(path, e.into_inner().message().to_string())
        })?;
        desc.validate()?;
        Ok(desc)
    }

    /// The paper's Tables A1–A3 (`paper003.toml`).
    pub fn paper003() -> Self {
        Self::from_toml(PAPER003_TOML).expect("paper003.toml is valid")
    }

    /// Index of the area called `name`.
    pub fn area_index(&self, name: &str) -> Option<usize> {
        self.areas.iter().position(|a| a.name == name)
    }
}

impl Validate for NetworkDescription {
    /// Every field; the first error names its path. Sizes are bounded: areas, units,
    /// projections and candidate synapses (see the constants).
    fn validate(&self) -> Checked {
        count(
            "cycles_per_input",
            self.cycles_per_input,
            1,
            MAX_CYCLES_PER_INPUT as u64,
        )?;
        count("areas", self.areas.len(), 0, MAX_AREAS as u64)?;
        count(
            "projections",
            self.projections.len(),
            0,
            MAX_PROJECTIONS as u64,
        )?;
        let mut names = HashMap::new();
        for (i, a) in self.areas.iter().enumerate() {
            a.validate().map_err(|e| e.under(&format!("areas[{i}]")))?;
            if names.insert(a.name.as_str(), i).is_some() {
                return Err(FieldError::new(
                    format!("areas[{i}].name"),
                    format!("duplicate area {:?}", a.name),
                ));
            }
        }
        let mut candidates = 0u64;
        for (i, p) in self.projections.iter().enumerate() {
            p.validate(i, &names, &self.areas)?;
            let (from, to) = (
                &self.areas[names[p.from.as_str()]],
                &self.areas[names[p.to.as_str()]],
            );
            candidates += p.candidates(from.shape(), to.shape());
            if candidates > MAX_CANDIDATES {
                return Err(FieldError::new(
                    format!("projections[{i}]"),
                    format!(
                        "the projections up to this one have {candidates} candidate synapses \
                         (postsynaptic units × receptive field), more than {MAX_CANDIDATES}"
                    ),
                ));
            }
        }
        if let Some(v) = &self.value_area {
            if !names.contains_key(v.as_str()) {
                return Err(FieldError::new("value_area", format!("unknown area {v:?}")));
            }
        }
        Ok(())
    }
}

impl Validate for AreaDescription {
    fn validate(&self) -> Checked {
        if self.name.is_empty() {
            return Err(FieldError::new("name", "empty"));
        }
        count("rows", self.rows, 1, MAX_AREA_UNITS as u64)?;
        count("cols", self.cols, 1, MAX_AREA_UNITS as u64)?;
        let units = self.rows as u64 * self.cols as u64;
        if units > MAX_AREA_UNITS as u64 {
            return Err(FieldError::new(
                "cols",
                format!(
                    "{} × {} = {units} units, more than {MAX_AREA_UNITS}",
                    self.rows, self.cols
                ),
            ));
        }
        positive("g", self.g)?;
        finite("fire_threshold", self.fire_threshold)?;
        finite("vdep_threshold", self.vdep_threshold)?;
        finite("persistence", self.persistence)
    }
}

impl AreaDescription {
    /// The area's grid.
    pub fn shape(&self) -> Shape {
        Shape::new(self.rows as usize, self.cols as usize)
    }
}

impl ProjectionDescription {
    /// Its rules, named from the description (`projections[i].…`).
    fn validate(
        &self,
        i: usize,
        names: &HashMap<&str, usize>,
        areas: &[AreaDescription],
    ) -> Checked {
        self.check(names, areas)
            .map_err(|e| e.under(&format!("projections[{i}]")))
    }

    fn check(&self, names: &HashMap<&str, usize>, areas: &[AreaDescription]) -> Checked {
        let from = *names
            .get(self.from.as_str())
            .ok_or_else(|| FieldError::new("from", format!("unknown area {:?}", self.from)))?;
        let to = *names
            .get(self.to.as_str())
            .ok_or_else(|| FieldError::new("to", format!("unknown area {:?}", self.to)))?;
        if areas[to].role != AreaRole::Neural {
            return Err(FieldError::new(
                "to",
                format!(
                    "area {:?} is driven from outside, not by projections",
                    self.to
                ),
            ));
        }
        in_range("probability", self.probability, 0.0, 1.0)?;
        finite("strength", self.strength)?;
        non_negative("variation", self.variation)?;
        in_range("persistence", self.persistence, 0.0, 1.0)?;
        non_negative("gain", self.gain)?;
        if areas[from].inhibitory && self.strength > 0.0 {
            return Err(FieldError::new(
                "strength",
                format!("area {:?} is inhibitory: strength must be ≤ 0", self.from),
            ));
        }
        if !areas[from].inhibitory && self.strength < 0.0 {
            return Err(FieldError::new(
                "strength",
                format!("area {:?} is excitatory: strength must be ≥ 0", self.from),
            ));
        }
        match self.topology {
            Topology::Rectangular { h, w } => {
                positive("topology.h", h)?;
                positive("topology.w", w)?;
            }
            Topology::Doughnut { r1, r2 } => {
                non_negative("topology.r1", r1)?;
                if !(r2.is_finite() && r2 >= r1) {
                    return Err(FieldError::new(
                        "topology.r2",
                        format!("must be finite and ≥ r1 ({r1}), got {r2}"),
                    ));
                }
            }
            Topology::Nontopo => {}
        }
        match &self.plasticity {
            Plasticity::None => Ok(()),
            Plasticity::Bcm(b) => nested("plasticity", b),
            Plasticity::Td(t) => nested("plasticity", t),
        }
    }

    /// An upper bound on the candidate synapses from an area of shape `pre` onto one of
    /// shape `post`: the postsynaptic units times the receptive field's size (clipped
    /// to the presynaptic grid).
    pub fn candidates(&self, pre: Shape, post: Shape) -> u64 {
        let side = |n: f32, len: usize| (n.round().max(1.0) as u64).min(len as u64);
        let field = match self.topology {
            Topology::Rectangular { h, w } => side(h, pre.rows) * side(w, pre.cols),
            Topology::Doughnut { r2, .. } => {
                let span = 2.0 * r2.floor() + 1.0;
                side(span, pre.rows) * side(span, pre.cols)
            }
            Topology::Nontopo => pre.len() as u64,
        };
        post.len() as u64 * field
    }
}
