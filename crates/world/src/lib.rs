//! animat-world: arenas, rapier2d physics, a differential-drive robot and its ray-cast
//! senses (panoramic camera, landmark sensor, range fans, compass, odometry, bump,
//! zones), a walking person seen by a fish-eye ceiling camera, obstacles added at run
//! time, and geodesic distances for metrics. Knows nothing of brains or Python.

#![warn(missing_docs)]

mod bounds;
pub mod camera;
pub mod caster;
pub mod ceiling;
pub mod color;
pub mod config;
pub mod error;
pub mod free_flight;
pub mod geodesic;
pub mod geometry;
pub mod glyph;
pub mod limits;
mod locate;
pub mod material;
pub mod metrics;
pub mod obstacle;
pub mod odometry;
pub mod outline;
pub mod parse;
pub mod path;
pub mod person;
mod person_body;
mod person_check;
pub mod person_config;
mod placement;
mod ray_shapes;
pub mod reach;
pub mod rng;
mod robot_body;
mod robot_check;
pub mod robot_config;
pub mod scene;
pub mod sensors;
mod substep;
pub mod validate;
pub mod world;
pub mod world_free_flight;
pub mod world_person;
pub mod world_sense;

pub use camera::{Camera, Panorama, NO_HIT};
pub use ceiling::{CeilingCamera, CeilingCameraConfig, CeilingDetections};
pub use color::Rgb;
pub use config::{
    ArenaConfig, Blocks, LandmarkConfig, LandmarkKind, Pattern, RoomConfig, WallConfig, ZoneConfig,
    ZoneKind,
};
pub use error::{Error, ErrorKind, Result};
pub use geodesic::{FreeGrid, Moves};
pub use odometry::Odometry;
pub use person::{PersonMode, Walker};
pub use person_config::{PersonConfig, PersonModeKind};
pub use robot_config::{CameraConfig, NoiseConfig, RangeConfig, RobotConfig};
pub use scene::{EntityKind, Scene};
pub use sensors::{LandmarkSighting, RangeReading};
pub use world::{World, WorldOptions};
pub use world_sense::{Percept, SenseRequest};
