//! What the robot senses: the request, the percept, and [`World::sense_into`] (compass,
//! odometry, range fans, landmarks, camera, bump, zones, the ceiling camera), with the
//! noise of each from the world's streams; [`World::render`] without noise.

use rapier2d::prelude::*;

use crate::camera::Panorama;
use crate::caster::Caster;
use crate::ceiling::CeilingDetections;
use crate::geometry::wrap_angle;
use crate::odometry::Odometry;
use crate::rng::normal;
use crate::sensors::{self, LandmarkSighting, RangeReading};
use crate::World;

/// Which senses to compute on a `sense` call (the camera is by far the dearest).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SenseRequest {
    /// Render the panoramic camera.
    pub camera: bool,
    /// Run the landmark sensor.
    pub landmarks: bool,
    /// Cast the range fans.
    pub range: bool,
}

impl Default for SenseRequest {
    fn default() -> Self {
        Self {
            camera: true,
            landmarks: true,
            range: true,
        }
    }
}

/// Everything the robot senses at one instant.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Percept {
    /// Simulated time (s).
    pub time: f64,
    /// Compass heading (rad, in (−π, π]), with noise.
    pub compass: f64,
    /// Odometry.
    pub odometry: Odometry,
    /// Range fans, in the order of `robot.range`.
    pub range: Vec<RangeReading>,
    /// Landmarks in line of sight.
    pub landmarks: Vec<LandmarkSighting>,
    /// The panorama, when requested.
    pub panorama: Option<Panorama>,
    /// Touching an obstacle now.
    pub bump: bool,
    /// Indices of the zones the robot's centre is in.
    pub zones: Vec<u32>,
    /// The ceiling camera's detections, on every `sense` of an arena that has a
    /// `[ceiling_camera]` (it is cheap and draws from its own stream); `None` otherwise.
    pub ceiling: Option<CeilingDetections>,
}

impl World {
    /// Senses the world now, into `out` (its buffers are reused).
    pub fn sense_into(&mut self, request: SenseRequest, out: &mut Percept) {
        let pose = self.pose();
        let origin = Vector::new(pose[0] as f32, pose[1] as f32);
        let heading = pose[2] as f32;
        let noise = self.config.robot.noise;
        let radius = self.config.robot.radius as f32;
        // Borrow the physics immutably and the generator mutably at the same time.
        let qp = self
            .physics
            .query_pipeline_with_filter(QueryFilter::default().exclude_rigid_body(self.robot));
        let rng = &mut self.rng;
        out.time = self.time;
        out.compass = pose[2];
        if noise.compass > 0.0 {
            out.compass = wrap_angle(pose[2] + noise.compass.to_radians() * normal(rng));
        }
        out.odometry = self.odometry;
        if request.range {
            if out.range.len() != self.range_template.len() {
                out.range = self.range_template.clone();
            }
            // The fans cast through the camera's caster (see `caster.rs`), reading only
            // the colliders within their reach.
            let reach = radius + self.range_reach;
            let caster = Caster::near(&qp, origin, reach);
            for g in out.range.iter_mut() {
                sensors::range_fan(&caster, heading, radius, noise.range as f32, rng, g);
            }
        } else {
            out.range.clear();
        }
        if request.landmarks {
            let range = self.config.robot.camera.range as f32;
            let az_noise = noise.landmark_azimuth.to_radians() as f32;
            sensors::landmarks(
                &self.scene,
                &qp,
                origin,
                heading,
                range,
                az_noise,
                rng,
                &mut out.landmarks,
            );
        } else {
            out.landmarks.clear();
        }
        if request.camera {
            let pano = out.panorama.get_or_insert_with(Panorama::default);
            let caster = Caster::new(&qp, origin);
            self.camera.render(&self.scene, &caster, heading, pano);
            if noise.camera > 0.0 {
                for p in pano.pixels.iter_mut() {
                    *p = (*p as f64 + noise.camera * normal(rng))
                        .round()
                        .clamp(0.0, 255.0) as u8;
                }
            }
        } else {
            out.panorama = None;
        }
        out.bump = sensors::bump(&qp, origin, radius);
        sensors::zones_at(&self.config.zones, [pose[0], pose[1]], &mut out.zones);
        out.ceiling = match &mut self.ceiling {
            Some((cam, rng)) => {
                let person = self.person.as_ref().map(|p| p.walker.position());
                Some(CeilingDetections {
                    person: cam.detect(person, rng),
                    robot: cam.detect(Some([pose[0], pose[1]]), rng),
                    image_size: cam.config().image_size,
                })
            }
            None => None,
        };
    }

    /// Senses the world now.
    pub fn sense(&mut self, request: SenseRequest) -> Percept {
        let mut p = Percept::default();
        self.sense_into(request, &mut p);
        p
    }

    /// Renders the robot's camera without touching any noise stream.
    pub fn render(&self) -> Panorama {
        let pose = self.pose();
        let mut pano = Panorama::default();
        let origin = Vector::new(pose[0] as f32, pose[1] as f32);
        let caster = self.caster_at(origin);
        self.camera
            .render(&self.scene, &caster, pose[2] as f32, &mut pano);
        pano
    }

    /// The camera's view of the colliders from `origin`, read from the physics now: all
    /// but the robot's own, those [`World::query`] casts see (see `caster.rs`).
    pub(crate) fn caster_at(&self, origin: Vector) -> Caster<'_> {
        Caster::new(&self.query(), origin)
    }
}
