//! Lighting presets of the synthetic renderer: a gradient across the floor, soft shadows, vignetting,
//! blur and sensor noise, drawn from a seed.

use semnav_core::rng::SeededRng;

/// How hard the lighting is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Light {
    /// Even light, a little blur, no noise.
    Clean,
    /// A gentle gradient, some vignetting, blur and noise: a room with a window.
    Real,
    /// A strong gradient, a soft shadow, strong vignetting, more blur and noise.
    Hard,
}

impl Light {
    /// All three, mildest first.
    pub const ALL: [Light; 3] = [Light::Clean, Light::Real, Light::Hard];

    /// The preset's name as the command line spells it.
    pub fn name(&self) -> &'static str {
        match self {
            Light::Clean => "clean",
            Light::Real => "real",
            Light::Hard => "hard",
        }
    }

    /// The preset of a name (`clean`, `real` or `realistic`, `hard`).
    pub fn from_name(name: &str) -> Option<Light> {
        match name {
            "clean" => Some(Light::Clean),
            "real" | "realistic" => Some(Light::Real),
            "hard" => Some(Light::Hard),
            _ => None,
        }
    }
}

/// A soft round shadow on the floor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shadow {
    /// Centre, world frame, metres.
    pub center_m: [f64; 2],
    /// Gaussian radius, metres.
    pub radius_m: f64,
    /// Light removed at the centre, 0-1.
    pub depth: f64,
}

/// One frame's lighting, drawn from a preset and a seed.
#[derive(Debug, Clone, PartialEq)]
pub struct Lighting {
    /// Light at the arena's centre.
    pub base: f64,
    /// Change of light per metre along `gradient_dir`.
    pub gradient_per_m: f64,
    /// Unit direction of the gradient, world frame.
    pub gradient_dir: [f64; 2],
    /// Where the gradient is `base`, world frame, metres.
    pub center_m: [f64; 2],
    /// Soft shadows.
    pub shadows: Vec<Shadow>,
    /// Light lost at the image corners (radial, quadratic).
    pub vignetting: f64,
    /// Gaussian blur, pixels (0 none).
    pub blur_px: f32,
    /// Sensor noise standard deviation, 0-255 units.
    pub noise: f64,
}

impl Lighting {
    /// The lighting of `light` for a frame of an arena of `arena_m`, varied by `rng`.
    pub fn draw(light: Light, arena_m: [f64; 2], rng: &mut SeededRng) -> Lighting {
        let angle = rng.next_f64() * std::f64::consts::TAU;
        let center_m = [arena_m[0] / 2.0, arena_m[1] / 2.0];
        let span = arena_m[0].max(arena_m[1]);
        let mut shadow = |depth: f64| Shadow {
            center_m: [rng.next_f64() * arena_m[0], rng.next_f64() * arena_m[1]],
            radius_m: 0.12 * span + 0.08 * span * rng.next_f64(),
            depth,
        };
        let (base, gradient, shadows, vignetting, blur_px, noise) = match light {
            Light::Clean => (1.0, 0.0, vec![], 0.0, 0.6, 0.0),
            Light::Real => (0.92, 0.25 / span, vec![shadow(0.15)], 0.2, 0.9, 3.0),
            Light::Hard => (0.82, 0.55 / span, vec![shadow(0.3)], 0.35, 1.3, 7.0),
        };
        Lighting {
            base,
            gradient_per_m: gradient,
            gradient_dir: [angle.cos(), angle.sin()],
            center_m,
            shadows,
            vignetting,
            blur_px,
            noise,
        }
    }

    /// The light falling on the floor at `p_m` (world frame).
    pub fn at(&self, p_m: [f64; 2]) -> f64 {
        let d = [p_m[0] - self.center_m[0], p_m[1] - self.center_m[1]];
        let mut l =
            self.base + self.gradient_per_m * (d[0] * self.gradient_dir[0] + d[1] * self.gradient_dir[1]);
        for s in &self.shadows {
            let r2 = (p_m[0] - s.center_m[0]).powi(2) + (p_m[1] - s.center_m[1]).powi(2);
            l *= 1.0 - s.depth * (-r2 / (2.0 * s.radius_m * s.radius_m)).exp();
        }
        l.max(0.05)
    }

    /// The lens's falloff at image point `(u, v)` of a `width` x `height` frame.
    pub fn vignette(&self, u: f64, v: f64, width: f64, height: f64) -> f64 {
        let (dx, dy) = (u - width / 2.0, v - height / 2.0);
        let r2 = (dx * dx + dy * dy) / ((width / 2.0).powi(2) + (height / 2.0).powi(2));
        1.0 - self.vignetting * r2
    }
}
