//! The arena file: plain serde structs, parsed strictly (unknown keys are errors).
//!
//! Units are metres and degrees; colours are `"#rrggbb"`. The keys of DESIGN.md
//! (`arena.size`, `arena.wall_height`, `walls[].from/to/color/pattern`,
//! `landmarks[].kind/at/radius/color`, `zones[].kind/at/radius`, `robot.start/radius`)
//! are a contract: keys may be added, never renamed.

use serde::{Deserialize, Serialize};

use crate::ceiling::CeilingCameraConfig;
use crate::color::Rgb;
use crate::person_config::PersonConfig;
use crate::robot_config::RobotConfig;

/// A whole arena file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArenaConfig {
    /// The room: its size and the look of its outer wall, floor and sky.
    pub arena: RoomConfig,
    /// Straight interior wall segments.
    #[serde(default)]
    pub walls: Vec<WallConfig>,
    /// Visual cues with an identity: pillars or cue cards.
    #[serde(default)]
    pub landmarks: Vec<LandmarkConfig>,
    /// Floor regions that the robot feels but does not see.
    #[serde(default)]
    pub zones: Vec<ZoneConfig>,
    /// The robot, its limits and its sensors.
    #[serde(default)]
    pub robot: RobotConfig,
    /// A person walking through the free space (paper 002); none by default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub person: Option<PersonConfig>,
    /// A fish-eye camera on the ceiling that detects the person and the robot in its
    /// image (paper 002); none by default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ceiling_camera: Option<CeilingCameraConfig>,
}

/// The `[arena]` table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoomConfig {
    /// A short name, shown in figures and recordings.
    #[serde(default = "default_name")]
    pub name: String,
    /// Width (x) and height (y) in metres; an outer wall is added whose inner faces lie on
    /// x = 0, x = width, y = 0 and y = height.
    pub size: [f64; 2],
    /// Height of every wall unless a wall says otherwise (m).
    #[serde(default = "default_wall_height")]
    pub wall_height: f64,
    /// Thickness of the outer wall, which lies outside the room (m).
    #[serde(default = "default_thickness")]
    pub wall_thickness: f64,
    /// Look of the outer wall.
    #[serde(default = "default_outer_color")]
    pub wall_color: Rgb,
    /// Pattern of the outer wall.
    #[serde(default)]
    pub wall_pattern: Pattern,
    /// Floor colour seen by the cameras.
    #[serde(default = "default_floor")]
    pub floor_color: Rgb,
    /// Sky (ceiling) colour seen by the cameras.
    #[serde(default = "default_sky")]
    pub sky_color: Rgb,
    /// A simple polygon `[[x, y], ...]` (m, inside `size`, either winding) that the outer
    /// wall follows instead of the rectangle: an L-shaped or irregular room. `size`
    /// stays the frame of grids and figures. See `crate::outline`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outline: Option<Vec<[f64; 2]>>,
}

/// Surface patterns painted on walls, pillars and cards.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Pattern {
    /// One colour.
    #[default]
    Solid,
    /// Vertical stripes of `period` metres, alternating `color` and `color2`.
    Stripes,
    /// Squares of `period` metres, alternating `color` and `color2`.
    Checker,
    /// One glyph (`glyph`: a letter, a digit or a shape name) in `color2` on `color`.
    Glyph,
}

/// A `[[walls]]` entry: a straight segment with a thickness.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallConfig {
    /// Start of the segment's centre line (m).
    pub from: [f64; 2],
    /// End of the segment's centre line (m).
    pub to: [f64; 2],
    /// Main colour.
    #[serde(default = "default_wall_color")]
    pub color: Rgb,
    /// Surface pattern.
    #[serde(default)]
    pub pattern: Pattern,
    /// Second colour of the pattern (default: a contrasting shade of `color`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub color2: Option<Rgb>,
    /// Period of stripes and checkers (m).
    #[serde(default = "default_period")]
    pub period: f64,
    /// The glyph drawn by the `glyph` pattern: `A`–`Z`, `0`–`9`, or one of
    /// `circle`, `square`, `triangle`, `cross`, `diamond`, `bar`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub glyph: Option<String>,
    /// Thickness (m); the segment is its centre line.
    #[serde(default = "default_thickness")]
    pub thickness: f64,
    /// Height (m), default `arena.wall_height`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
    /// Whom the wall stops: everyone (default) or only the robot (a sofa, a rug: the
    /// person walks over or around it at will, the robot cannot cross it).
    #[serde(default, skip_serializing_if = "Blocks::is_all")]
    pub blocks: Blocks,
}

/// Whom an obstacle stops.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Blocks {
    /// The robot and the person.
    #[default]
    All,
    /// Only the robot; the person's path planner ignores it.
    Robot,
}

impl Blocks {
    /// Whether this is the default, [`Blocks::All`].
    pub fn is_all(&self) -> bool {
        *self == Blocks::All
    }
}

/// What kind of landmark.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LandmarkKind {
    /// A disc-shaped column standing on the floor: an obstacle, visible from all sides.
    Pillar,
    /// A panel painted on a wall face; it is not an obstacle.
    Card,
}

/// A `[[landmarks]]` entry.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LandmarkConfig {
    /// Pillar or card.
    pub kind: LandmarkKind,
    /// Centre of a pillar, or a point on the wall face a card is painted on (m).
    pub at: [f64; 2],
    /// Radius of a pillar (m).
    #[serde(default = "default_pillar_radius")]
    pub radius: f64,
    /// Width of a card along its wall (m).
    #[serde(default = "default_card_width")]
    pub width: f64,
    /// Height of a pillar, or of a card's top edge (m); default `arena.wall_height` for a
    /// pillar and 0.8 × `arena.wall_height` for a card.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
    /// Height of a card's bottom edge (m); default 0.2 × `arena.wall_height`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bottom: Option<f64>,
    /// Main colour.
    pub color: Rgb,
    /// Surface pattern.
    #[serde(default)]
    pub pattern: Pattern,
    /// Second colour of the pattern.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub color2: Option<Rgb>,
    /// Period of stripes and checkers (m).
    #[serde(default = "default_period")]
    pub period: f64,
    /// Glyph of the `glyph` pattern.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub glyph: Option<String>,
    /// A label for figures (default: `kind` and index).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
}

/// What a zone means to the robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ZoneKind {
    /// A food source.
    Food,
    /// A water source.
    Water,
    /// The nest, where the animat rests.
    Nest,
    /// A dangerous area.
    Danger,
    /// A goal.
    Goal,
    /// A hidden platform (paper 003).
    Platform,
    /// The end of a maze's arm: a starting place, and a place the platform may be
    /// hidden (paper 003's plus maze).
    Arm,
}

impl ZoneKind {
    /// The lowercase name used in arena files.
    pub fn name(self) -> &'static str {
        match self {
            ZoneKind::Food => "food",
            ZoneKind::Water => "water",
            ZoneKind::Nest => "nest",
            ZoneKind::Danger => "danger",
            ZoneKind::Goal => "goal",
            ZoneKind::Platform => "platform",
            ZoneKind::Arm => "arm",
        }
    }
}

/// A `[[zones]]` entry: a disc (`radius`) or a rectangle (`size`) centred at `at`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ZoneConfig {
    /// What the zone is.
    pub kind: ZoneKind,
    /// Centre (m).
    pub at: [f64; 2],
    /// Radius of a disc zone (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Width and height of a rectangular zone (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub size: Option<[f64; 2]>,
    /// A label for figures.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
}

fn default_name() -> String {
    "arena".into()
}
fn default_wall_height() -> f64 {
    1.0
}
fn default_thickness() -> f64 {
    0.1
}
fn default_outer_color() -> Rgb {
    Rgb([200, 200, 200])
}
fn default_wall_color() -> Rgb {
    Rgb([128, 128, 128])
}
fn default_floor() -> Rgb {
    Rgb([110, 96, 80])
}
fn default_sky() -> Rgb {
    Rgb([190, 215, 240])
}
fn default_period() -> f64 {
    0.25
}
/// A pillar's radius when none is given (m).
pub const DEFAULT_PILLAR_RADIUS: f64 = 0.1;
/// A card's width when none is given (m).
pub const DEFAULT_CARD_WIDTH: f64 = 0.5;

fn default_pillar_radius() -> f64 {
    DEFAULT_PILLAR_RADIUS
}
fn default_card_width() -> f64 {
    DEFAULT_CARD_WIDTH
}
