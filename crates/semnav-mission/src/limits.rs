//! The bounds on one stage's execution, so that no valid scenario can make a run walk, simulate or log
//! without end (`docs/limits.md`): a path longer than the arena can reasonably need is not executed,
//! and every body gives up after a robot time that follows from the path and its walking speed, never
//! more than [`MAX_STAGE_TIME_S`]. The pose samples a stage keeps and logs are bounded by that time
//! over the body's sampling period (the simulator's: 18,000 at 0.2 s).

use semnav_core::geometry::Point2;
use semnav_core::scene::Arena;

/// Longest robot time one stage may take, seconds (an hour).
pub const MAX_STAGE_TIME_S: f64 = 3600.0;

/// A body gets this many times the walk at its full speed before it gives up.
pub const WALK_TIME_ALLOWANCE: f64 = 3.0;

/// A stage's path may be at most this many times the arena's width plus height.
pub const MAX_PATH_ARENA_SPANS: f64 = 10.0;
/// How many times a stage re-plans from where the collision monitor stopped the robot.
pub const MAX_MONITOR_REPLANS: usize = 5;

/// The longest path a stage in `arena` may execute, metres.
pub fn max_path_m(arena: &Arena) -> f64 {
    MAX_PATH_ARENA_SPANS * (arena.size_m[0] + arena.size_m[1])
}

/// Length of the polyline `path`, metres.
pub fn path_length_m(path: &[Point2]) -> f64 {
    path.windows(2).map(|w| w[0].distance(w[1])).sum()
}

/// How long a body may take to walk a path of `length_m` at `walk_speed_mps`, seconds: the
/// allowance over the walk, at least `floor_s` (the body's own timeout), at most
/// [`MAX_STAGE_TIME_S`].
pub fn execution_time_limit_s(floor_s: f64, length_m: f64, walk_speed_mps: f64) -> f64 {
    let walk_s = length_m / walk_speed_mps;
    let limit = floor_s.max(WALK_TIME_ALLOWANCE * walk_s);
    if limit.is_nan() {
        MAX_STAGE_TIME_S
    } else {
        limit.min(MAX_STAGE_TIME_S)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_time_limit_follows_the_walk_and_is_capped() {
        assert_eq!(execution_time_limit_s(120.0, 1.0, 0.1), 120.0);
        assert!((execution_time_limit_s(120.0, 10.0, 0.1) - 300.0).abs() < 1e-9);
        // Without it, a 1000 km path at a Bittle's 7 cm/s was given 490 days and 2.3 GB of track.
        assert_eq!(execution_time_limit_s(120.0, 1.0e6, 0.07), MAX_STAGE_TIME_S);
        assert_eq!(execution_time_limit_s(120.0, 1.0, 0.0), MAX_STAGE_TIME_S);
        assert_eq!(execution_time_limit_s(f64::NAN, f64::NAN, 0.1), MAX_STAGE_TIME_S);
    }

    #[test]
    fn the_path_limit_is_ten_spans_of_the_arena() {
        let arena = Arena {
            size_m: [1.0, 2.0],
            resolution_m: 0.01,
        };
        assert_eq!(max_path_m(&arena), 30.0);
        let path = [
            Point2::new(0.0, 0.0),
            Point2::new(3.0, 4.0),
            Point2::new(3.0, 0.0),
        ];
        assert_eq!(path_length_m(&path), 9.0);
    }
}
