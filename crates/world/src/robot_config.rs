//! The `[robot]` table: body, motor limits and sensors (checked in `robot_check.rs`).

use serde::{Deserialize, Serialize};

use crate::color::Rgb;

/// The robot: a differential-drive disc.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotConfig {
    /// Start pose: x, y (m) and heading (degrees, counter-clockwise from +x);
    /// default: the centre of the arena, heading +x.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<[f64; 3]>,
    /// Body radius (m).
    #[serde(default = "default_radius")]
    pub radius: f64,
    /// Height of the body, as other cameras see it (m).
    #[serde(default = "default_height")]
    pub height: f64,
    /// Body colour, as other cameras see it.
    #[serde(default = "default_color")]
    pub color: Rgb,
    /// Largest forward speed (m/s); commands beyond it are clamped to ±max_speed.
    #[serde(default = "default_max_speed")]
    pub max_speed: f64,
    /// Largest turn rate (degrees/s); commands beyond it are clamped.
    #[serde(default = "default_max_turn")]
    pub max_turn: f64,
    /// The panoramic camera.
    #[serde(default)]
    pub camera: CameraConfig,
    /// Fans of range rays (IR, sonar). Default: a ring of 8 IR sensors.
    #[serde(default = "default_range")]
    pub range: Vec<RangeConfig>,
    /// Sensor noise; zero everywhere by default.
    #[serde(default)]
    pub noise: NoiseConfig,
}

/// The 2.5-D panoramic ray-cast camera.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraConfig {
    /// Image columns, one ray each.
    pub columns: usize,
    /// Image rows.
    pub rows: usize,
    /// Horizontal field of view (degrees, ≤ 360), centred on the heading.
    pub fov: f64,
    /// Vertical field of view (degrees, < 180), centred on the horizon.
    pub vfov: f64,
    /// Height of the camera above the floor (m).
    pub height: f64,
    /// Farthest distance seen (m).
    pub range: f64,
}

impl Default for CameraConfig {
    fn default() -> Self {
        Self {
            columns: 360,
            rows: 48,
            fov: 360.0,
            vfov: 60.0,
            height: 0.3,
            range: 30.0,
        }
    }
}

/// A named fan of range rays, measured from the body's surface.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RangeConfig {
    /// Name of the group (`ir`, `sonar`, …).
    pub name: String,
    /// Ray directions relative to the heading (degrees, counter-clockwise).
    pub angles: Vec<f64>,
    /// Largest distance reported (m); a ray that hits nothing reads this.
    pub max_range: f64,
}

/// Standard deviations of the sensors' Gaussian noise.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoiseConfig {
    /// Compass (degrees).
    #[serde(default)]
    pub compass: f64,
    /// Odometry distance, relative to the distance travelled (0.05 = 5 %).
    #[serde(default)]
    pub odometry_distance: f64,
    /// Odometry rotation, relative to the angle turned.
    #[serde(default)]
    pub odometry_turn: f64,
    /// Odometry heading drift per step, independent of motion (degrees).
    #[serde(default)]
    pub odometry_drift: f64,
    /// Range readings (m).
    #[serde(default)]
    pub range: f64,
    /// Landmark azimuths (degrees).
    #[serde(default)]
    pub landmark_azimuth: f64,
    /// Camera pixels (grey levels, 0–255).
    #[serde(default)]
    pub camera: f64,
}

impl Default for RobotConfig {
    fn default() -> Self {
        Self {
            start: None,
            radius: default_radius(),
            height: default_height(),
            color: default_color(),
            max_speed: default_max_speed(),
            max_turn: default_max_turn(),
            camera: CameraConfig::default(),
            range: default_range(),
            noise: NoiseConfig::default(),
        }
    }
}

fn default_radius() -> f64 {
    0.15
}
fn default_height() -> f64 {
    0.3
}
fn default_color() -> Rgb {
    Rgb([40, 70, 200])
}
fn default_max_speed() -> f64 {
    0.5
}
fn default_max_turn() -> f64 {
    180.0
}

/// A ring of 8 IR sensors, as on a Koala-like robot.
pub fn default_range() -> Vec<RangeConfig> {
    vec![RangeConfig {
        name: "ir".into(),
        angles: vec![0.0, 45.0, 90.0, 135.0, 180.0, -135.0, -90.0, -45.0],
        max_range: 0.5,
    }]
}
