//! One frame to a [`Scene`]: tags, calibration, the robot's pose, the robot and tag masks, obstacles and
//! goals, and the 1 cm occupancy grid of what was seen.

use image::RgbImage;
use semnav_core::geometry::{Point2, Shape};
use semnav_core::grid::{CellState, OccupancyGrid};
use semnav_core::raster::rasterize;
use semnav_core::scene::{Arena, Footprint, Goal, Obstacle, Robot, Scene};

use crate::calibration::{calibrate, Calibration};
use crate::camera::raised_plane;
use crate::config::{tag_point_world, VisionConfig};
use crate::coverage::coverage_moments;
use crate::error::VisionError;
use crate::pose::{robot_pose, RobotPose};
use crate::segment::{rectify, segment, RegionKind, Segmentation, TopDown};
use crate::shapes::{outline, pixel_hull, Outline};
use crate::tags::{AprilTagDetector, TagDetection, TagDetector};

/// An obstacle as perception found it.
#[derive(Debug, Clone, PartialEq)]
pub struct DetectedObstacle {
    /// Its outline and sizes.
    pub outline: Outline,
    /// Centroid, world frame, metres.
    pub centroid_m: Point2,
    /// Pixels in the top-down image.
    pub pixels: usize,
}

/// A goal marker as perception found it.
#[derive(Debug, Clone, PartialEq)]
pub struct DetectedGoal {
    /// Centroid, world frame, metres.
    pub position_m: Point2,
    /// Area, square metres.
    pub area_m2: f64,
}

/// Everything seen in one frame.
#[derive(Debug, Clone)]
pub struct Perception {
    /// The world part of a scenario: arena, robot, obstacles (`obstacle-1`, ...; grown by the safety
    /// margin), goals (`G1`, ...).
    pub scene: Scene,
    /// The floor calibration and its reprojection error.
    pub calibration: Calibration,
    /// The robot's pose.
    pub robot: RobotPose,
    /// The obstacles, in the scene's order.
    pub obstacles: Vec<DetectedObstacle>,
    /// The goals, in the scene's order.
    pub goals: Vec<DetectedGoal>,
    /// The grid at the scene's resolution straight from the obstacle pixels: a cell is occupied when at
    /// least `grid_cover` of it is.
    pub pixel_grid: OccupancyGrid,
    /// The grid at the scene's resolution of the measured shapes (before the safety margin), each
    /// shrunk by `grid_tolerance_m` first: a cell is occupied when a shape covers it by more than the
    /// measurement's own uncertainty (a scene's own grid counts any touch, and an edge on a cell
    /// boundary measured a fraction of a millimetre out would add a row of cells).
    pub grid: OccupancyGrid,
    /// All tags detected.
    pub tags: Vec<TagDetection>,
}

/// The robot's place in one frame.
#[derive(Debug, Clone)]
pub struct Located {
    /// All tags detected.
    pub tags: Vec<TagDetection>,
    /// The floor calibration and its reprojection error.
    pub calibration: Calibration,
    /// The robot's pose.
    pub robot: RobotPose,
}

/// Perception with one configuration and one tag detector.
pub struct Perceiver {
    config: VisionConfig,
    detector: Box<dyn TagDetector>,
}

impl std::fmt::Debug for Perceiver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Perceiver")
            .field("config", &self.config)
            .finish_non_exhaustive()
    }
}

impl Perceiver {
    /// A perceiver using the AprilRobotics detector; the configuration is validated first.
    pub fn new(config: VisionConfig) -> Result<Self, VisionError> {
        config.validate()?;
        let detector = AprilTagDetector::new(config.apriltag)?;
        Ok(Self::with_detector(config, Box::new(detector)))
    }

    /// A perceiver using any tag detector.
    pub fn with_detector(config: VisionConfig, detector: Box<dyn TagDetector>) -> Self {
        Perceiver { config, detector }
    }

    /// The configuration.
    pub fn config(&self) -> &VisionConfig {
        &self.config
    }

    /// Detect the tags of a frame, their outlines refined to sub-pixel edges (when
    /// `refine_tag_edges`).
    pub fn detect_tags(&mut self, frame: &RgbImage) -> Result<Vec<TagDetection>, VisionError> {
        let gray = image::imageops::grayscale(frame);
        let mut tags = self.detector.detect(&gray)?;
        if self.config.refine_tag_edges {
            for t in &mut tags {
                if let Some(h) = crate::edges::refine(&gray, t, 8.0) {
                    t.tag_to_image = h;
                }
            }
        }
        Ok(tags)
    }

    /// Where the robot is in one frame: the tags, the floor calibration and the robot's pose, without
    /// looking for obstacles and goals (what a pose stream needs from each frame).
    pub fn locate(&mut self, frame: &RgbImage) -> Result<Located, VisionError> {
        let tags = self.detect_tags(frame)?;
        let cfg = &self.config;
        let calibration = calibrate(&cfg.corner_tags, &tags)?;
        let robot_det = tags
            .iter()
            .filter(|d| d.id == cfg.robot.id)
            .max_by(|a, b| a.decision_margin.total_cmp(&b.decision_margin))
            .ok_or(VisionError::RobotTagMissing { id: cfg.robot.id })?;
        let robot = robot_pose(
            &calibration,
            cfg.intrinsics.as_ref(),
            cfg.robot.height_m,
            robot_det,
        )?;
        Ok(Located {
            tags,
            calibration,
            robot,
        })
    }

    /// Everything in one frame.
    pub fn perceive(&mut self, frame: &RgbImage) -> Result<Perception, VisionError> {
        let Located {
            tags,
            calibration,
            robot,
        } = self.locate(frame)?;
        let cfg = &self.config;
        let mut top = rectify(
            frame,
            &calibration.floor_to_image,
            cfg.arena_m,
            cfg.segment.rectified_m_per_px,
        );
        self.mask(&mut top, &calibration, &robot);
        let seg = segment(&top, &cfg.segment);
        let (obstacles, goals) = describe(&top, &seg);
        let pixel_grid = grid_of(&top, &seg, cfg);
        let scene = Scene {
            arena: Arena {
                size_m: cfg.arena_m,
                resolution_m: cfg.resolution_m,
            },
            robot: Robot {
                pose: robot.pose,
                footprint: Footprint::Circle {
                    radius_m: cfg.robot.footprint_radius_m,
                },
            },
            obstacles: obstacles
                .iter()
                .enumerate()
                .map(|(i, o)| Obstacle {
                    id: format!("obstacle-{}", i + 1),
                    shape: grown(&o.outline.shape, cfg.segment.safety_margin_m),
                    label: None,
                    keepout_m: None,
                })
                .collect(),
            goals: goals
                .iter()
                .enumerate()
                .map(|(i, g)| Goal {
                    id: format!("G{}", i + 1),
                    position: g.position_m,
                    label: None,
                })
                .collect(),
        };
        let grid = shrunk_grid(&obstacles, &scene, cfg.segment.grid_tolerance_m);
        Ok(Perception {
            pixel_grid,
            scene,
            calibration,
            robot,
            obstacles,
            goals,
            grid,
            tags,
        })
    }

    /// Ignore the calibration tags and the robot (its body on the floor and raised, as the camera sees it).
    fn mask(&self, top: &mut TopDown, calibration: &Calibration, robot: &RobotPose) {
        let cfg = &self.config;
        let margin = cfg.segment.mask_margin_m;
        for t in &cfg.corner_tags {
            // The paper reaches a quarter of the tag's size beyond the black border (tag36h11's white ring).
            let k = 1.25 + 2.0 * margin / t.size_m;
            let square: Vec<Point2> = [[-k, -k], [k, -k], [k, k], [-k, k]]
                .iter()
                .map(|&q| {
                    let p = tag_point_world(t.center_m, t.angle_rad, t.size_m, q);
                    Point2::new(p[0], p[1])
                })
                .collect();
            top.ignore_polygon(&square);
        }
        let pose = robot.pose;
        // Without intrinsics the pose itself is centimetres off: mask more.
        let extra = if robot.height_corrected { 0.0 } else { 0.03 };
        let half = [
            cfg.robot.body_m[0] / 2.0 + margin + extra,
            cfg.robot.body_m[1] / 2.0 + margin + extra,
        ];
        let corners: Vec<Point2> = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]
            .iter()
            .map(|q| {
                pose.position
                    .plus(Point2::new(q[0] * half[0], q[1] * half[1]).rotated(pose.heading_rad))
            })
            .collect();
        let mut points = corners.clone();
        // The raised body's top, seen from the camera, lands on the floor here.
        let raised = cfg
            .intrinsics
            .as_ref()
            .and_then(|k| raised_plane(&calibration.floor_to_image, k, cfg.robot.height_m));
        if let Some(raised) = raised {
            for c in &corners {
                if let Some(px) = raised.apply([c.x, c.y]) {
                    if let Some(f) = calibration.image_to_floor.apply(px) {
                        points.push(Point2::new(f[0], f[1]));
                    }
                }
            }
        }
        top.ignore_polygon(&convex_hull(&points));
    }
}

/// The convex hull of a few points (monotone chain), counter-clockwise.
fn convex_hull(points: &[Point2]) -> Vec<Point2> {
    let mut p = points.to_vec();
    p.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    if p.len() < 3 {
        return p;
    }
    let mut hull: Vec<Point2> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &Point2>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while hull.len() >= start + 2 {
                let (a, b) = (hull[hull.len() - 2], hull[hull.len() - 1]);
                if b.minus(a).cross(q.minus(a)) <= 0.0 {
                    hull.pop();
                } else {
                    break;
                }
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

/// Outlines of the obstacle regions, centroids of the goal regions.
fn describe(top: &TopDown, seg: &Segmentation) -> (Vec<DetectedObstacle>, Vec<DetectedGoal>) {
    let px_area = top.m_per_px * top.m_per_px;
    let mut obstacles = Vec::new();
    let mut goals = Vec::new();
    for (k, region) in seg.regions.iter().enumerate() {
        let n = region.pixels.len();
        let (sx, sy) = region.pixels.iter().fold((0.0, 0.0), |(sx, sy), &(x, y)| {
            (sx + f64::from(x) + 0.5, sy + f64::from(y) + 0.5)
        });
        let centroid = top.world_of(sx / n as f64, sy / n as f64);
        let area_m2 = n as f64 * px_area;
        match region.kind {
            RegionKind::Goal => goals.push(DetectedGoal {
                position_m: centroid,
                area_m2,
            }),
            RegionKind::Obstacle => {
                let hull = pixel_hull(&region.pixels, |x, y| top.world_of(x, y));
                let own = k as u32 + 1;
                let moments = coverage_moments(top, &region.pixels, &seg.luma, &seg.floor, |i| {
                    seg.owner[i] != 0 && seg.owner[i] != own
                });
                if let Some(outline) = outline(&hull, area_m2, centroid, top.m_per_px, moments.as_ref()) {
                    obstacles.push(DetectedObstacle {
                        centroid_m: moments.map_or(centroid, |m| m.centroid),
                        outline,
                        pixels: n,
                    });
                }
            }
        }
    }
    (obstacles, goals)
}

/// The grid of the measured obstacles (not grown by the safety margin) each shrunk by `tolerance_m`.
fn shrunk_grid(obstacles: &[DetectedObstacle], scene: &Scene, tolerance_m: f64) -> OccupancyGrid {
    let mut shrunk = scene.clone();
    for (o, d) in shrunk.obstacles.iter_mut().zip(obstacles) {
        o.shape = grown(&d.outline.shape, -tolerance_m);
    }
    rasterize(&shrunk)
}

/// `shape` grown outwards by `d` (shrunk for negative `d`); polygons are convex hulls here.
fn grown(shape: &Shape, d: f64) -> Shape {
    match shape {
        Shape::Rect {
            center,
            size,
            angle_rad,
        } => Shape::Rect {
            center: *center,
            size: [(size[0] + 2.0 * d).max(0.0), (size[1] + 2.0 * d).max(0.0)],
            angle_rad: *angle_rad,
        },
        Shape::Circle { center, radius_m } => Shape::Circle {
            center: *center,
            radius_m: (radius_m + d).max(0.0),
        },
        Shape::Polygon(v) => Shape::Polygon(shrink_convex(v, -d)),
    }
}

/// A convex polygon with every edge moved inwards by `d`.
fn shrink_convex(v: &[Point2], d: f64) -> Vec<Point2> {
    let n = v.len();
    if n < 3 {
        return v.to_vec();
    }
    let area2: f64 = (0..n).map(|i| v[i].cross(v[(i + 1) % n])).sum();
    let sign = if area2 >= 0.0 { 1.0 } else { -1.0 };
    // Inward normal of edge i (from v[i] to v[i+1]).
    let offset_line = |i: usize| {
        let (a, b) = (v[i], v[(i + 1) % n]);
        let e = b.minus(a);
        let len = e.norm().max(1e-12);
        let normal = Point2::new(-e.y, e.x).scale(sign / len);
        (a.plus(normal.scale(d)), e)
    };
    (0..n)
        .map(|i| {
            let (p0, e0) = offset_line((i + n - 1) % n);
            let (p1, e1) = offset_line(i);
            let den = e0.cross(e1);
            if den.abs() < 1e-12 {
                return p1;
            }
            let t = p1.minus(p0).cross(e1) / den;
            p0.plus(e0.scale(t))
        })
        .collect()
}

/// The occupancy grid of the accepted obstacle regions' pixels.
fn grid_of(top: &TopDown, seg: &Segmentation, cfg: &VisionConfig) -> OccupancyGrid {
    let res = cfg.resolution_m;
    let arena = Arena {
        size_m: cfg.arena_m,
        resolution_m: res,
    };
    let (cols, rows) = arena.grid_dims();
    let mut count = vec![0u32; cols * rows];
    let mut total = vec![0u32; cols * rows];
    let (w, h) = (top.width(), top.height());
    let mut accepted = vec![false; (w * h) as usize];
    for r in seg.regions.iter().filter(|r| r.kind == RegionKind::Obstacle) {
        for &(x, y) in &r.pixels {
            accepted[(y * w + x) as usize] = true;
        }
    }
    for y in 0..h {
        for x in 0..w {
            let p = top.world_of(f64::from(x) + 0.5, f64::from(y) + 0.5);
            let (cx, cy) = ((p.x / res).floor(), (p.y / res).floor());
            if cx < 0.0 || cy < 0.0 || cx as usize >= cols || cy as usize >= rows {
                continue;
            }
            let i = cy as usize * cols + cx as usize;
            total[i] += 1;
            if accepted[(y * w + x) as usize] {
                count[i] += 1;
            }
        }
    }
    let mut grid = OccupancyGrid::new(cols, rows, res, Point2::default(), CellState::Free);
    for i in 0..cols * rows {
        if total[i] > 0 && f64::from(count[i]) >= cfg.segment.grid_cover * f64::from(total[i]) {
            grid.set(i, CellState::Occupied);
        }
    }
    grid
}
