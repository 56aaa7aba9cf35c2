//! The network description file: areas (Table A1) and projections (Tables A2–A3) as
//! serde structs, parsed from TOML with errors that name the field path, and validated
//! before a [`crate::rate::Network`] is built from them.

use std::collections::HashMap;
use std::fmt;

use serde::{Deserialize, Serialize};

use super::plasticity::{BcmParams, TdParams};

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

/// The receptive field of a projection (Fig. 3), in units of the presynaptic grid.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub enum Topology {
    /// "[] h × w": a block of round(h) × round(w) presynaptic units (at least 1 × 1).
    Rectangular {
        /// Height h.
        h: f32,
        /// Width w.
        w: f32,
    },
    /// "Θ r1 × r2": presynaptic units at a distance d with r1 ≤ d ≤ r2.
    Doughnut {
        /// Inner radius r1.
        r1: f32,
        /// Outer radius r2.
        r2: f32,
    },
    /// "nontopo": every presynaptic unit is a candidate.
    Nontopo,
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
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DescriptionError {
    /// Path of the offending field.
    pub field: String,
    /// What is wrong with it.
    pub message: String,
}

impl DescriptionError {
    fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for DescriptionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

impl std::error::Error for DescriptionError {}

impl NetworkDescription {
    /// Parse a TOML description and validate it.
    pub fn from_toml(text: &str) -> Result<Self, DescriptionError> {
        let de = toml::Deserializer::parse(text)
            .map_err(|e| DescriptionError::new("(toml)", e.to_string()))?;
        let desc: Self = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            DescriptionError::new(path, e.into_inner().message().to_string())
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

    /// Check every field; the first error names its path.
    pub fn validate(&self) -> Result<(), DescriptionError> {
        if self.cycles_per_input == 0 {
            return Err(DescriptionError::new(
                "cycles_per_input",
                "must be positive",
            ));
        }
        let mut names = HashMap::new();
        for (i, a) in self.areas.iter().enumerate() {
            let f = |s: &str| format!("areas[{i}].{s}");
            if a.name.is_empty() {
                return Err(DescriptionError::new(f("name"), "empty"));
            }
            if names.insert(a.name.as_str(), i).is_some() {
                return Err(DescriptionError::new(
                    f("name"),
                    format!("duplicate area {:?}", a.name),
                ));
            }
            if a.rows == 0 {
                return Err(DescriptionError::new(f("rows"), "must be positive"));
            }
            if a.cols == 0 {
                return Err(DescriptionError::new(f("cols"), "must be positive"));
            }
            for (name, v) in [
                ("g", a.g),
                ("fire_threshold", a.fire_threshold),
                ("vdep_threshold", a.vdep_threshold),
                ("persistence", a.persistence),
            ] {
                if !v.is_finite() {
                    return Err(DescriptionError::new(f(name), "must be finite"));
                }
            }
            if a.g <= 0.0 {
                return Err(DescriptionError::new(f("g"), "must be positive"));
            }
        }
        for (i, p) in self.projections.iter().enumerate() {
            p.validate(i, &names, &self.areas)?;
        }
        if let Some(v) = &self.value_area {
            if !names.contains_key(v.as_str()) {
                return Err(DescriptionError::new(
                    "value_area",
                    format!("unknown area {v:?}"),
                ));
            }
        }
        Ok(())
    }
}

impl ProjectionDescription {
    fn validate(
        &self,
        i: usize,
        names: &HashMap<&str, usize>,
        areas: &[AreaDescription],
    ) -> Result<(), DescriptionError> {
        let f = |s: &str| format!("projections[{i}].{s}");
        let from = *names.get(self.from.as_str()).ok_or_else(|| {
            DescriptionError::new(f("from"), format!("unknown area {:?}", self.from))
        })?;
        let to = *names
            .get(self.to.as_str())
            .ok_or_else(|| DescriptionError::new(f("to"), format!("unknown area {:?}", self.to)))?;
        if areas[to].role != AreaRole::Neural {
            return Err(DescriptionError::new(
                f("to"),
                format!(
                    "area {:?} is driven from outside, not by projections",
                    self.to
                ),
            ));
        }
        for (name, v) in [
            ("probability", self.probability),
            ("strength", self.strength),
            ("variation", self.variation),
            ("persistence", self.persistence),
            ("gain", self.gain),
        ] {
            if !v.is_finite() {
                return Err(DescriptionError::new(f(name), "must be finite"));
            }
        }
        if self.gain < 0.0 {
            return Err(DescriptionError::new(f("gain"), "must be ≥ 0"));
        }
        if !(0.0..=1.0).contains(&self.probability) {
            return Err(DescriptionError::new(f("probability"), "must be in [0, 1]"));
        }
        if self.variation < 0.0 {
            return Err(DescriptionError::new(f("variation"), "must be ≥ 0"));
        }
        if !(0.0..=1.0).contains(&self.persistence) {
            return Err(DescriptionError::new(f("persistence"), "must be in [0, 1]"));
        }
        if areas[from].inhibitory && self.strength > 0.0 {
            return Err(DescriptionError::new(
                f("strength"),
                format!("area {:?} is inhibitory: strength must be ≤ 0", self.from),
            ));
        }
        if !areas[from].inhibitory && self.strength < 0.0 {
            return Err(DescriptionError::new(
                f("strength"),
                format!("area {:?} is excitatory: strength must be ≥ 0", self.from),
            ));
        }
        match self.topology {
            Topology::Rectangular { h, w } => {
                if !(h.is_finite() && h > 0.0) {
                    return Err(DescriptionError::new(f("topology.h"), "must be positive"));
                }
                if !(w.is_finite() && w > 0.0) {
                    return Err(DescriptionError::new(f("topology.w"), "must be positive"));
                }
            }
            Topology::Doughnut { r1, r2 } => {
                if !(r1.is_finite() && r1 >= 0.0) {
                    return Err(DescriptionError::new(f("topology.r1"), "must be ≥ 0"));
                }
                if !(r2.is_finite() && r2 >= r1) {
                    return Err(DescriptionError::new(f("topology.r2"), "must be ≥ r1"));
                }
            }
            Topology::Nontopo => {}
        }
        match self.plasticity {
            Plasticity::None => {}
            Plasticity::Bcm(b) => b.validate().map_err(|(field, m)| {
                DescriptionError::new(f(&format!("plasticity.{field}")), m)
            })?,
            Plasticity::Td(t) => t.validate().map_err(|(field, m)| {
                DescriptionError::new(f(&format!("plasticity.{field}")), m)
            })?,
        }
        Ok(())
    }
}
