//! The simulated Bittle: the shared gait model's kinematics ([`semnav_mission::motion`]) with seeded
//! motion noise on speed and heading, and a clock.

use serde::{Deserialize, Serialize};

use semnav_core::rng::SeededRng;
use semnav_core::scene::Pose2;
use semnav_mission::motion::{Command, GaitModel};

/// Motion noise, as standard deviations; all zero means exactly deterministic motion.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct MotionNoise {
    /// Relative speed error, drawn once per second of motion (0.1 = 10 %).
    pub speed_frac: f64,
    /// Heading drift while walking, rad per second of walking (a random walk).
    pub heading_drift_radps: f64,
}

impl MotionNoise {
    /// Noise of a Bittle on a smooth floor: 10 % speed spread, 3 deg/s heading drift (assumed).
    pub fn typical() -> Self {
        MotionNoise {
            speed_frac: 0.10,
            heading_drift_radps: 3f64.to_radians(),
        }
    }
}

/// A simulated Bittle.
#[derive(Debug, Clone)]
pub struct SimBittle {
    pose: Pose2,
    gait: GaitModel,
    noise: MotionNoise,
    rng: SeededRng,
    time_s: f64,
}

impl SimBittle {
    /// A robot at `pose` with this gait and noise; `seed` fixes the noise.
    pub fn new(pose: Pose2, gait: GaitModel, noise: MotionNoise, seed: u64) -> Self {
        SimBittle {
            pose,
            gait,
            noise,
            rng: SeededRng::new(seed),
            time_s: 0.0,
        }
    }

    /// Where it is.
    pub fn pose(&self) -> Pose2 {
        self.pose
    }

    /// Its gait model.
    pub fn gait(&self) -> GaitModel {
        self.gait
    }

    /// Simulated time so far, seconds.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Let time pass without motion (a reasoner thinking, say).
    pub fn wait(&mut self, dt_s: f64) {
        self.time_s += dt_s.max(0.0);
    }

    /// Carry out `command` for `dt_s` seconds and return the new pose.
    pub fn step(&mut self, command: Command, dt_s: f64) -> Pose2 {
        let speed_error = 1.0 + self.noise.speed_frac * dt_s.sqrt() * self.gaussian_if(self.noise.speed_frac);
        let speed_factor = speed_error.max(0.0);
        let drift_rad = if command == Command::WalkForward {
            self.noise.heading_drift_radps * dt_s.sqrt() * self.gaussian_if(self.noise.heading_drift_radps)
        } else {
            0.0
        };
        self.pose = self.gait.moved(self.pose, command, dt_s, speed_factor, drift_rad);
        self.time_s += dt_s;
        self.pose
    }

    /// A standard normal draw when `scale` is not zero; nothing is drawn otherwise, so zero noise leaves
    /// the stream untouched and the motion exact.
    fn gaussian_if(&mut self, scale: f64) -> f64 {
        if scale == 0.0 {
            0.0
        } else {
            self.rng.normal()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use semnav_core::geometry::Point2;

    fn start() -> Pose2 {
        Pose2 {
            position: Point2::new(0.1, 0.1),
            heading_rad: 0.0,
        }
    }

    #[test]
    fn noiseless_motion_is_exact() {
        let mut b = SimBittle::new(start(), GaitModel::default(), MotionNoise::default(), 1);
        for _ in 0..100 {
            b.step(Command::WalkForward, 0.1);
        }
        assert!((b.pose().position.x - 0.8).abs() < 1e-12 && (b.pose().position.y - 0.1).abs() < 1e-12);
        for _ in 0..20 {
            b.step(Command::TurnLeft, 0.1);
        }
        assert!((b.pose().heading_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((b.time_s() - 12.0).abs() < 1e-9);
    }

    #[test]
    fn seeded_noise_is_reproducible_and_real() {
        let run = |seed| {
            let mut b = SimBittle::new(start(), GaitModel::default(), MotionNoise::typical(), seed);
            for _ in 0..100 {
                b.step(Command::WalkForward, 0.1);
            }
            b.pose()
        };
        assert_eq!(run(5), run(5));
        assert_ne!(run(5), run(6));
        let p = run(5).position;
        assert!(p.distance(Point2::new(0.8, 0.1)) > 1e-4, "noise moved it");
        assert!(p.distance(Point2::new(0.8, 0.1)) < 0.2, "but not absurdly: {p:?}");
    }
}
