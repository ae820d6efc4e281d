//! The pose-staleness watchdog: a pose older than the allowed age (or none at all for that long since
//! the watch began) means the robot is driving blind and must be stopped.

use std::time::{Duration, Instant};

use crate::pose::StampedPose;

/// Whether the latest pose can be steered by.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Freshness {
    /// It is recent enough.
    Fresh(StampedPose),
    /// There is none yet, but the watch began less than the allowed age ago.
    Waiting,
    /// It is too old, or there has been none for too long.
    Stale {
        /// How old it is (or how long the watch has gone without one), seconds.
        age_s: f64,
    },
}

/// Judges poses by their age.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Watchdog {
    stale_after: Duration,
    since: Instant,
}

impl Watchdog {
    /// A watchdog from `since` on that allows poses up to `stale_after_s` old.
    pub fn new(stale_after_s: f64, since: Instant) -> Self {
        Watchdog {
            stale_after: crate::link::duration(stale_after_s),
            since,
        }
    }

    /// The allowed age, seconds.
    pub fn stale_after_s(&self) -> f64 {
        self.stale_after.as_secs_f64()
    }

    /// How `latest` stands at `now`. A pose measured before the watch began still counts by its age;
    /// with none, the watch's own age is the pose's.
    pub fn check(&self, latest: Option<StampedPose>, now: Instant) -> Freshness {
        let age = now.saturating_duration_since(latest.map_or(self.since, |p| p.measured_at));
        match latest {
            _ if age > self.stale_after => Freshness::Stale {
                age_s: age.as_secs_f64(),
            },
            Some(pose) => Freshness::Fresh(pose),
            None => Freshness::Waiting,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use semnav_core::geometry::Point2;
    use semnav_core::scene::Pose2;

    fn at(measured_at: Instant) -> StampedPose {
        StampedPose {
            pose: Pose2 {
                position: Point2::new(0.1, 0.1),
                heading_rad: 0.0,
            },
            measured_at,
        }
    }

    #[test]
    fn poses_older_than_the_allowance_are_stale() {
        let t0 = Instant::now();
        let ms = Duration::from_millis;
        let dog = Watchdog::new(0.5, t0);
        assert_eq!(dog.check(None, t0 + ms(100)), Freshness::Waiting);
        assert!(
            matches!(dog.check(None, t0 + ms(600)), Freshness::Stale { age_s } if (age_s - 0.6).abs() < 1e-9)
        );
        let p = at(t0 + ms(200));
        assert_eq!(dog.check(Some(p), t0 + ms(700)), Freshness::Fresh(p));
        assert!(matches!(
            dog.check(Some(p), t0 + ms(701)),
            Freshness::Stale { .. }
        ));
        // A pose from before the watch began counts by its own age.
        let dog = Watchdog::new(0.5, t0 + ms(1000));
        assert!(matches!(
            dog.check(Some(p), t0 + ms(1000)),
            Freshness::Stale { .. }
        ));
        // A stamp after `now` (another clock's rounding) is not stale.
        assert_eq!(
            dog.check(Some(at(t0 + ms(2000))), t0 + ms(1500)),
            Freshness::Fresh(at(t0 + ms(2000)))
        );
    }
}
