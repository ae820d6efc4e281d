//! The overhead camera node: the robot's pose located in every frame of a camera (or a folder of
//! frames) and published on the pose topic, at the source's own pace or a fixed rate. A frame without
//! the robot publishes nothing: the subscribers' staleness watchdogs decide when missing poses mean
//! stop, as they would with a real localisation stack.

use std::time::{Duration, Instant};

use semnav_vision::error::VisionError;
use semnav_vision::frames::FrameSource;
use semnav_vision::track::PoseStream;

use crate::node::RosError;
use crate::robot::PosePublisher;

/// What the camera node tells its operator about.
#[derive(Debug)]
pub enum CameraEvent<'a> {
    /// The robot is not seen in this frame (the first of a run of such frames).
    Lost {
        /// The frame.
        source: &'a str,
        /// Why.
        error: &'a VisionError,
    },
    /// The robot is seen again in this frame.
    SeenAgain {
        /// The frame.
        source: &'a str,
    },
}

/// How many frames the node read and how many poses it published.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct CameraReport {
    /// Frames read.
    pub frames: u64,
    /// Poses published (frames in which the robot was seen).
    pub published: u64,
}

/// Why the camera node stopped early.
#[derive(Debug, thiserror::Error)]
pub enum CameraError {
    /// The source could not give a frame.
    #[error(transparent)]
    Frames(#[from] VisionError),
    /// A pose could not be published.
    #[error(transparent)]
    Ros(#[from] RosError),
}

/// Publish the robot's pose of every frame of `stream` with `publisher`, one frame per `period` when
/// given, until the source ends.
pub fn run_camera_node<F: FrameSource>(
    mut stream: PoseStream<F>,
    publisher: &PosePublisher,
    period: Option<Duration>,
    report: &mut dyn FnMut(CameraEvent),
) -> Result<CameraReport, CameraError> {
    let mut tick = Instant::now();
    let mut counts = CameraReport::default();
    let mut lost = false;
    while let Some(frame) = stream.next_pose()? {
        counts.frames += 1;
        match &frame.pose {
            Ok(seen) => {
                publisher.publish(seen.pose)?;
                counts.published += 1;
                if std::mem::take(&mut lost) {
                    report(CameraEvent::SeenAgain {
                        source: &frame.source,
                    });
                }
            }
            Err(error) if !lost => {
                report(CameraEvent::Lost {
                    source: &frame.source,
                    error,
                });
                lost = true;
            }
            Err(_) => {}
        }
        if let Some(period) = period {
            tick += period;
            std::thread::sleep(tick.saturating_duration_since(Instant::now()));
        }
    }
    Ok(counts)
}
