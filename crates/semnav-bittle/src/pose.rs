//! Where the robot's poses come from: a small, pluggable source of the latest measured pose and when it
//! was measured (an overhead camera's tag detection, a ROS topic, the simulated device in tests).

use std::sync::{Arc, Mutex, PoisonError};
use std::time::Instant;

use semnav_core::scene::Pose2;

/// A pose and the moment it was measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StampedPose {
    /// The pose (world frame, metres and radians).
    pub pose: Pose2,
    /// When it was measured (not when it was read).
    pub measured_at: Instant,
}

/// Gives the latest pose measured, if any. Called from the control loop, so it must not block for long.
pub trait PoseSource: Send {
    /// The most recent measurement, or `None` before the first.
    fn latest(&self) -> Option<StampedPose>;
}

/// A pose slot shared between a producer (a subscriber callback, a perception thread) and the body:
/// clones share the slot.
#[derive(Debug, Clone, Default)]
pub struct SharedPose {
    slot: Arc<Mutex<Option<StampedPose>>>,
}

impl SharedPose {
    /// An empty slot.
    pub fn new() -> Self {
        SharedPose::default()
    }

    /// Make `pose` the latest.
    pub fn publish(&self, pose: StampedPose) {
        *self.slot.lock().unwrap_or_else(PoisonError::into_inner) = Some(pose);
    }
}

impl PoseSource for SharedPose {
    fn latest(&self) -> Option<StampedPose> {
        *self.slot.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use semnav_core::geometry::Point2;

    #[test]
    fn clones_share_the_latest_pose() {
        let producer = SharedPose::new();
        let reader = producer.clone();
        assert_eq!(reader.latest(), None);
        let p = StampedPose {
            pose: Pose2 {
                position: Point2::new(0.3, 0.4),
                heading_rad: 1.0,
            },
            measured_at: Instant::now(),
        };
        producer.publish(p);
        assert_eq!(reader.latest(), Some(p));
    }
}
