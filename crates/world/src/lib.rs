//! animat-world: arenas, rapier2d physics, a differential-drive robot and its ray-cast
//! senses (panoramic camera, landmark sensor, range fans, compass, odometry, bump,
//! zones), and geodesic distances for metrics. Knows nothing of brains or Python.

#![warn(missing_docs)]

pub mod camera;
pub mod color;
pub mod config;
pub mod error;
pub mod geodesic;
pub mod geometry;
pub mod glyph;
pub mod material;
pub mod metrics;
pub mod odometry;
mod parse;
pub mod rng;
pub mod robot_config;
pub mod scene;
pub mod sensors;
pub mod validate;
pub mod world;

pub use camera::{Camera, Panorama, NO_HIT};
pub use color::Rgb;
pub use config::{
    ArenaConfig, LandmarkConfig, LandmarkKind, Pattern, RoomConfig, WallConfig, ZoneConfig,
    ZoneKind,
};
pub use error::{Error, ErrorKind, Result};
pub use geodesic::FreeGrid;
pub use odometry::Odometry;
pub use robot_config::{CameraConfig, NoiseConfig, RangeConfig, RobotConfig};
pub use scene::{EntityKind, Scene};
pub use sensors::{LandmarkSighting, RangeReading};
pub use world::{Percept, SenseRequest, World, WorldOptions};
