//! Recording a `HippocampusBrain` (for a Rerun recording or a figure): starting and
//! stopping, and taking what it kept (`log.rs`).

use super::brain::HippocampusBrain;
use super::log::{Log, Look};
use crate::check::{Checked, FieldError};
use crate::senses::Image;

impl HippocampusBrain {
    /// Starts recording the activity of `areas` after every cycle, and the images the
    /// brain looks at in its trials (`None` stops and clears); the error (field
    /// `areas`) names an unknown area.
    pub fn set_recording(&mut self, areas: Option<Vec<String>>) -> Checked {
        if let Some(names) = &areas {
            for a in names {
                self.network
                    .area_index(a)
                    .map_err(|e| FieldError::new("areas", e.to_string()))?;
            }
        }
        self.log = Log {
            areas,
            ..Log::default()
        };
        Ok(())
    }

    /// The recorded areas' names.
    pub fn recorded_areas(&self) -> &[String] {
        self.log.areas.as_deref().unwrap_or(&[])
    }

    /// Takes the snapshots recorded since the last call: (cycle count, one activity
    /// vector per recorded area).
    pub fn take_cycles(&mut self) -> Vec<(u64, Vec<Vec<f32>>)> {
        std::mem::take(&mut self.log.cycles)
    }

    /// Takes the looks recorded since the last call.
    pub fn take_looks(&mut self) -> Vec<Look> {
        std::mem::take(&mut self.log.looks)
    }

    /// A snapshot of the recorded areas, while recording.
    pub(super) fn snapshot(&mut self) {
        if let Some(areas) = &self.log.areas {
            let frame = areas
                .iter()
                .map(|a| {
                    self.network
                        .activity(a)
                        .map(<[f32]>::to_vec)
                        .unwrap_or_default()
                })
                .collect();
            self.log.cycles.push((self.network.cycle_count(), frame));
        }
    }

    /// Keeps `image`, perceived at `heading` (degrees) from cycle `cycle` on, with
    /// the C2 it gave, while recording.
    pub(super) fn keep_look(
        &mut self,
        what: &'static str,
        heading: f64,
        cycle: u64,
        image: &Image,
    ) {
        if self.log.areas.is_some() {
            self.log.looks.push(Look {
                what,
                heading,
                cycle,
                image: image.clone(),
                c2: self.hmax.c2().to_vec(),
            });
        }
    }
}
