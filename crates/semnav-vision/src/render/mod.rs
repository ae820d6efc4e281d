//! A synthetic overhead camera for tests and demos: from a scene, a 1280 x 720 frame seen by a pinhole
//! camera about 1.5 m up, with the corner calibration tags, the robot's tag on its raised body, green
//! goal markers, dark obstacles, and the lighting of a [`Light`] preset. Seeded: one seed, one frame.

pub mod lighting;

use image::{Rgb, Rgb32FImage, RgbImage};
use nalgebra::{Matrix3, Rotation3, Vector3};
use semnav_core::geometry::{point_in_polygon, segment_meets_open_box, Aabb, Point2, Shape};
use semnav_core::rng::SeededRng;
use semnav_core::scene::Scene;

pub use lighting::{Light, Lighting};

use crate::camera::Intrinsics;
use crate::config::VisionConfig;
use crate::family::{Tag36h11, TagPattern};

/// Radius of the green disc drawn at each goal, metres.
pub const GOAL_MARKER_RADIUS_M: f64 = 0.025;

const FLOOR: [f64; 3] = [188.0, 180.0, 168.0];
const GOAL: [f64; 3] = [15.0, 215.0, 35.0];
const TAG_BLACK: [f64; 3] = [25.0, 25.0, 25.0];
const TAG_WHITE: [f64; 3] = [235.0, 235.0, 232.0];
const ROBOT_TOP: [f64; 3] = [200.0, 110.0, 45.0];
const ROBOT_SIDE: [f64; 3] = [140.0, 75.0, 30.0];

/// Where the camera is and how it looks: world-to-camera rotation, centre, intrinsics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraPose {
    /// Rotation taking world directions to camera directions (camera x right, y down, z forward).
    pub camera_from_world: Matrix3<f64>,
    /// The optical centre, world frame, metres.
    pub center_m: [f64; 3],
    /// Intrinsics.
    pub intrinsics: Intrinsics,
}

impl CameraPose {
    /// The image position of a world point; `None` behind the camera.
    pub fn project(&self, p_m: [f64; 3]) -> Option<[f64; 2]> {
        let c = self.camera_from_world
            * Vector3::new(
                p_m[0] - self.center_m[0],
                p_m[1] - self.center_m[1],
                p_m[2] - self.center_m[2],
            );
        (c.z > 1e-9).then(|| {
            let k = &self.intrinsics;
            [k.fx_px * c.x / c.z + k.cx_px, k.fy_px * c.y / c.z + k.cy_px]
        })
    }

    /// Where the ray through image point `(u, v)` meets the floor.
    pub fn floor_point(&self, u: f64, v: f64) -> Option<[f64; 2]> {
        let d = self.ray(u, v);
        (d.z < -1e-9).then(|| {
            let t = -self.center_m[2] / d.z;
            [self.center_m[0] + t * d.x, self.center_m[1] + t * d.y]
        })
    }

    /// The world direction of the ray through image point `(u, v)`.
    fn ray(&self, u: f64, v: f64) -> Vector3<f64> {
        let k = &self.intrinsics;
        self.camera_from_world.transpose()
            * Vector3::new((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px, 1.0)
    }
}

/// What to render.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderOptions {
    /// Frame width, pixels.
    pub width_px: u32,
    /// Frame height, pixels.
    pub height_px: u32,
    /// Focal length, pixels.
    pub focal_px: f64,
    /// Camera height above the floor, metres; `None` picks the lowest from 1.5 m up that sees the
    /// whole arena and its tags.
    pub camera_height_m: Option<f64>,
    /// The lighting preset.
    pub light: Light,
    /// Seed of the camera's small offsets and tilts, the lighting and the noise.
    pub seed: u64,
    /// Anti-aliasing: `supersample`^2 samples per pixel, in an n-rooks pattern.
    pub supersample: u32,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            width_px: 1280,
            height_px: 720,
            focal_px: 850.0,
            camera_height_m: None,
            light: Light::Clean,
            seed: 0,
            supersample: 3,
        }
    }
}

/// A rendered frame and the truth behind it.
#[derive(Debug, Clone)]
pub struct RenderedFrame {
    /// The image.
    pub image: RgbImage,
    /// The camera it was seen with.
    pub camera: CameraPose,
}

/// A flat tag to draw: its pattern and placement.
struct PlacedTag {
    pattern: TagPattern,
    center_m: [f64; 2],
    angle_rad: f64,
    size_m: f64,
}

impl PlacedTag {
    /// The colour at world point `p` if it is on the tag's paper (white ring included).
    fn colour_at(&self, p: [f64; 2]) -> Option<[f64; 3]> {
        let (s, c) = self.angle_rad.sin_cos();
        let (dx, dy) = (p[0] - self.center_m[0], p[1] - self.center_m[1]);
        // Tag coordinates: x along the print's x, y down the print; +-1 at the black border's edge.
        let half = self.size_m / 2.0;
        let tx = (dx * c + dy * s) / half;
        let ty = (dx * s - dy * c) / half;
        let tw = self.pattern.total_width as f64;
        let wb = self.pattern.width_at_border as f64;
        // Cell coordinates, 0..total_width.
        let cx = (tx + 1.0) * wb / 2.0 + (tw - wb) / 2.0;
        let cy = (ty + 1.0) * wb / 2.0 + (tw - wb) / 2.0;
        if cx < 0.0 || cy < 0.0 || cx >= tw || cy >= tw {
            return None;
        }
        Some(if self.pattern.is_white(cx as usize, cy as usize) {
            TAG_WHITE
        } else {
            TAG_BLACK
        })
    }
}

/// The camera for a scene: above the arena's centre at the height that sees it all, with small seeded
/// offsets and tilts.
pub fn camera_for(
    scene: &Scene,
    config: &VisionConfig,
    options: &RenderOptions,
    rng: &mut SeededRng,
) -> CameraPose {
    let [w, h] = scene.arena.size_m;
    // The extent to see: arena and calibration tags (with their white ring).
    let (mut x0, mut y0, mut x1, mut y1) = (0.0_f64, 0.0_f64, w, h);
    for t in &config.corner_tags {
        let r = t.size_m * 0.625 * std::f64::consts::SQRT_2;
        x0 = x0.min(t.center_m[0] - r);
        y0 = y0.min(t.center_m[1] - r);
        x1 = x1.max(t.center_m[0] + r);
        y1 = y1.max(t.center_m[1] + r);
    }
    let need = ((x1 - x0) * options.focal_px / f64::from(options.width_px))
        .max((y1 - y0) * options.focal_px / f64::from(options.height_px))
        * 1.12;
    let height = options.camera_height_m.unwrap_or(need.max(1.5));
    let mut small = |max: f64| (rng.next_f64() * 2.0 - 1.0) * max;
    let offset = [small(0.02), small(0.02)];
    let (tilt_x, tilt_y, yaw) = (
        small(1.2_f64.to_radians()),
        small(1.2_f64.to_radians()),
        small(1.5_f64.to_radians()),
    );
    // Looking straight down, image x along world x, image y along world -y.
    let down = Matrix3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0);
    let tilt = Rotation3::from_euler_angles(tilt_x, tilt_y, yaw);
    CameraPose {
        camera_from_world: tilt.matrix() * down,
        center_m: [(x0 + x1) / 2.0 + offset[0], (y0 + y1) / 2.0 + offset[1], height],
        intrinsics: Intrinsics::centred(options.focal_px, options.width_px, options.height_px),
    }
}

/// Render `scene` as the overhead camera sees it, with the calibration tags and robot of `config`.
pub fn render(scene: &Scene, config: &VisionConfig, options: &RenderOptions) -> RenderedFrame {
    let mut rng = SeededRng::new(options.seed);
    let camera = camera_for(scene, config, options, &mut rng);
    let lighting = Lighting::draw(options.light, scene.arena.size_m, &mut rng);
    let family = Tag36h11::load();
    let tags: Vec<PlacedTag> = config
        .corner_tags
        .iter()
        .filter_map(|t| {
            Some(PlacedTag {
                pattern: family.pattern(t.id)?,
                center_m: t.center_m,
                angle_rad: t.angle_rad,
                size_m: t.size_m,
            })
        })
        .collect();
    let pose = scene.robot.pose;
    let robot_tag = family.pattern(config.robot.id).map(|pattern| PlacedTag {
        pattern,
        center_m: [pose.position.x, pose.position.y],
        angle_rad: pose.heading_rad,
        size_m: config.robot.size_m,
    });
    let obstacles = scene
        .obstacles
        .iter()
        .enumerate()
        .map(|(i, o)| {
            let v = 30.0 + (i * 7 % 25) as f64;
            (
                o.shape.aabb(),
                o.shape.clone(),
                o.shape.vertices(),
                [v, v * 0.95, v * 1.05],
            )
        })
        .collect();
    let world = World {
        scene,
        obstacles,
        tags,
        robot_tag,
        body_m: config.robot.body_m,
        body_height_m: config.robot.height_m,
    };
    let (w, h) = (options.width_px, options.height_px);
    let n = options.supersample.max(1);
    let mut float = Rgb32FImage::new(w, h);
    for (x, y, px) in float.enumerate_pixels_mut() {
        let mut acc = [0.0; 3];
        for sy in 0..n {
            for sx in 0..n {
                // An n-rooks pattern: n^2 distinct positions along each axis, so an edge nearly
                // parallel to the pixel grid still gets n^2 + 1 coverage levels.
                let nn = f64::from(n * n);
                let u = f64::from(x) + (f64::from(sx * n + sy) + 0.5) / nn;
                let v = f64::from(y) + (f64::from(sy * n + sx) + 0.5) / nn;
                let c = world.colour(&camera, u, v);
                for k in 0..3 {
                    acc[k] += c[k];
                }
            }
        }
        let (uc, vc) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
        // Light varies slowly: once per pixel, where its centre meets the floor.
        let lit = camera.floor_point(uc, vc).map_or(1.0, |p| lighting.at(p));
        let vig = lit * lighting.vignette(uc, vc, f64::from(w), f64::from(h));
        let scale = vig / f64::from(n * n);
        *px = Rgb([
            (acc[0] * scale) as f32,
            (acc[1] * scale) as f32,
            (acc[2] * scale) as f32,
        ]);
    }
    if lighting.blur_px > 0.0 {
        float = imageproc::filter::gaussian_blur_f32(&float, lighting.blur_px);
    }
    let mut image = RgbImage::new(w, h);
    for (dst, src) in image.pixels_mut().zip(float.pixels()) {
        for k in 0..3 {
            let noisy =
                f64::from(src.0[k]) + lighting.noise * if lighting.noise > 0.0 { rng.normal() } else { 0.0 };
            dst.0[k] = noisy.round().clamp(0.0, 255.0) as u8;
        }
    }
    RenderedFrame { image, camera }
}

/// An obstacle ready for drawing: bounding box, shape, vertices, colour.
type DrawnObstacle = (Aabb, Shape, Vec<Point2>, [f64; 3]);

struct World<'a> {
    scene: &'a Scene,
    obstacles: Vec<DrawnObstacle>,
    tags: Vec<PlacedTag>,
    robot_tag: Option<PlacedTag>,
    body_m: [f64; 2],
    body_height_m: f64,
}

impl World<'_> {
    /// The colour seen along the ray through image point `(u, v)`.
    fn colour(&self, camera: &CameraPose, u: f64, v: f64) -> [f64; 3] {
        let d = camera.ray(u, v);
        let c = camera.center_m;
        if d.z >= -1e-9 {
            return [0.0; 3];
        }
        let at_height = |z: f64| {
            let t = (z - c[2]) / d.z;
            [c[0] + t * d.x, c[1] + t * d.y]
        };
        let top = at_height(self.body_height_m);
        let floor = at_height(0.0);
        let pose = self.scene.robot.pose;
        let (s, co) = pose.heading_rad.sin_cos();
        let local = |p: [f64; 2]| {
            let (dx, dy) = (p[0] - pose.position.x, p[1] - pose.position.y);
            Point2::new(dx * co + dy * s, -dx * s + dy * co)
        };
        let half = Point2::new(self.body_m[0] / 2.0, self.body_m[1] / 2.0);
        let lt = local(top);
        if lt.x.abs() <= half.x && lt.y.abs() <= half.y {
            let col = self
                .robot_tag
                .as_ref()
                .and_then(|t| t.colour_at(top))
                .unwrap_or(ROBOT_TOP);
            return col;
        }
        if segment_meets_open_box(lt, local(floor), Point2::new(-half.x, -half.y), half) {
            return ROBOT_SIDE;
        }
        self.floor_colour(floor)
    }

    /// The colour of the floor (with what lies on it) at world point `p`.
    fn floor_colour(&self, p: [f64; 2]) -> [f64; 3] {
        for t in &self.tags {
            if let Some(c) = t.colour_at(p) {
                return c;
            }
        }
        let pt = Point2::new(p[0], p[1]);
        for g in &self.scene.goals {
            if g.position.distance(pt) <= GOAL_MARKER_RADIUS_M {
                return GOAL;
            }
        }
        for (bb, shape, vertices, colour) in &self.obstacles {
            if pt.x < bb.min.x || pt.y < bb.min.y || pt.x > bb.max.x || pt.y > bb.max.y {
                continue;
            }
            let inside = match shape {
                Shape::Circle { center, radius_m } => center.distance(pt) <= *radius_m,
                _ => point_in_polygon(pt, vertices),
            };
            if inside {
                return *colour;
            }
        }
        if !self.scene.arena.contains(pt) {
            // Outside the arena: a slightly darker floor.
            return [FLOOR[0] * 0.9, FLOOR[1] * 0.9, FLOOR[2] * 0.9];
        }
        FLOOR
    }
}

/// Whether world point `p` lies inside `shape`.
pub fn shape_contains(shape: &Shape, p: Point2) -> bool {
    let bb = shape.aabb();
    if p.x < bb.min.x || p.y < bb.min.y || p.x > bb.max.x || p.y > bb.max.y {
        return false;
    }
    match shape {
        Shape::Circle { center, radius_m } => center.distance(p) <= *radius_m,
        _ => point_in_polygon(p, &shape.vertices()),
    }
}
