//! The robot's pose from every frame of a [`FrameSource`]: what a controller, or the ROS `/pose`
//! publisher of `semnav ros camera`, follows the robot by. Only the tags are read (no obstacles, no
//! goals). A frame in which the robot's tag or a corner tag is not seen is reported as that frame's
//! error and the stream goes on: the consumer's staleness watchdog decides when missing poses mean stop.

use crate::error::VisionError;
use crate::frames::FrameSource;
use crate::perceive::Perceiver;
use crate::pose::RobotPose;

/// The outcome of one frame.
#[derive(Debug)]
pub struct FramePose {
    /// Where the frame came from (a file path, a device and frame number, a seed).
    pub source: String,
    /// The robot's pose, or why it was not found in this frame.
    pub pose: Result<RobotPose, VisionError>,
}

/// Poses from a frame source, one per frame.
#[derive(Debug)]
pub struct PoseStream<F> {
    frames: F,
    perceiver: Perceiver,
}

impl<F: FrameSource> PoseStream<F> {
    /// Locate the robot in each frame of `frames` with `perceiver`.
    pub fn new(frames: F, perceiver: Perceiver) -> Self {
        PoseStream { frames, perceiver }
    }

    /// The next frame's pose; `Ok(None)` when the source is exhausted, `Err` when it cannot give a
    /// frame at all (an unreadable file, a camera gone).
    pub fn next_pose(&mut self) -> Result<Option<FramePose>, VisionError> {
        let Some(frame) = self.frames.next_frame()? else {
            return Ok(None);
        };
        let pose = self.perceiver.locate(&frame.image).map(|l| l.robot);
        Ok(Some(FramePose {
            source: frame.source,
            pose,
        }))
    }
}
