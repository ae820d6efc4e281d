//! What perception needs to know about the set-up: the arena, where the calibration tags are, the
//! robot's tag and body, the thresholds of obstacle and goal detection. Every value has a default that
//! matches the synthetic renderer's set-up; a YAML or JSON file may override any of them.

use serde::{Deserialize, Serialize};

use crate::camera::Intrinsics;
use crate::tags::AprilTagSettings;

/// A tag lying flat on the floor at a known place.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CornerTag {
    /// Its id in tag36h11.
    pub id: u32,
    /// Centre, world frame, metres.
    pub center_m: [f64; 2],
    /// Black border's outer edge, metres.
    pub size_m: f64,
    /// Rotation of the printed tag's x axis from world +x, radians.
    #[serde(default)]
    pub angle_rad: f64,
}

/// The robot's tag and body.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotTag {
    /// Its id in tag36h11.
    pub id: u32,
    /// Black border's outer edge, metres.
    pub size_m: f64,
    /// Height of the tag above the floor, metres.
    pub height_m: f64,
    /// The body's length (along the heading) and width, metres: masked out of obstacle detection.
    pub body_m: [f64; 2],
    /// The footprint radius written into the scene, metres (Bittle's inscribed radius).
    pub footprint_radius_m: f64,
}

impl Default for RobotTag {
    fn default() -> Self {
        RobotTag {
            id: 10,
            size_m: 0.05,
            height_m: 0.08,
            body_m: [0.20, 0.11],
            footprint_radius_m: 0.06,
        }
    }
}

/// Thresholds of the classical obstacle and goal detector.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SegmentConfig {
    /// Top-down image scale, metres per pixel.
    pub rectified_m_per_px: f64,
    /// A pixel is dark (an obstacle) below this fraction of the local floor brightness.
    pub dark_ratio: f64,
    /// A pixel is green (a goal) when G - max(R, B) exceeds this (0-255).
    pub green_margin: f64,
    /// Radius of the neighbourhood the floor brightness is estimated over, metres (more than half the
    /// widest obstacle).
    pub floor_radius_m: f64,
    /// Regions smaller than this are noise, square metres.
    pub min_obstacle_area_m2: f64,
    /// Goal markers smaller than this are noise, square metres.
    pub min_goal_area_m2: f64,
    /// Extra margin masked around the robot's body and the calibration tags, metres.
    pub mask_margin_m: f64,
    /// In the grid of obstacle pixels, a cell is occupied when at least this fraction of it is obstacle.
    pub grid_cover: f64,
    /// In the grid of perceived shapes, a cell is occupied when a shape reaches this far into it, metres.
    pub grid_tolerance_m: f64,
    /// The obstacles written into the scene are grown by this much, metres: more than the measurement's
    /// error, so that what the planner keeps clear of contains the real obstacle.
    pub safety_margin_m: f64,
}

impl Default for SegmentConfig {
    fn default() -> Self {
        SegmentConfig {
            rectified_m_per_px: 0.002,
            dark_ratio: 0.45,
            green_margin: 35.0,
            floor_radius_m: 0.15,
            min_obstacle_area_m2: 1.5e-4,
            min_goal_area_m2: 1.0e-4,
            mask_margin_m: 0.01,
            grid_cover: 0.25,
            grid_tolerance_m: 0.0005,
            safety_margin_m: 0.001,
        }
    }
}

/// Everything perception is configured with.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VisionConfig {
    /// Arena width and height, metres (the world origin is its lower-left corner).
    pub arena_m: [f64; 2],
    /// Grid cell size of the scene written, metres.
    pub resolution_m: f64,
    /// The calibration tags (at least four).
    pub corner_tags: Vec<CornerTag>,
    /// The robot's tag.
    pub robot: RobotTag,
    /// Camera intrinsics: when given, the robot's tag is read on its own height's plane.
    pub intrinsics: Option<Intrinsics>,
    /// The AprilTag detector's settings.
    pub apriltag: AprilTagSettings,
    /// Refit each tag's outline to sub-pixel edges of its black border (module `edges`).
    pub refine_tag_edges: bool,
    /// The obstacle and goal detector's thresholds.
    pub segment: SegmentConfig,
}

impl Default for VisionConfig {
    fn default() -> Self {
        VisionConfig::for_arena([1.0, 1.0])
    }
}

impl VisionConfig {
    /// The default set-up for an arena of this size: four 6 cm tags (ids 0-3, counter-clockwise from the
    /// lower-left) just outside its corners, the robot's 5 cm tag 10 on an 8 cm high body.
    pub fn for_arena(arena_m: [f64; 2]) -> Self {
        let (size, off) = (0.06, 0.045);
        let [w, h] = arena_m;
        let corner = |id, x, y| CornerTag {
            id,
            center_m: [x, y],
            size_m: size,
            angle_rad: 0.0,
        };
        VisionConfig {
            arena_m,
            resolution_m: 0.01,
            corner_tags: vec![
                corner(0, -off, -off),
                corner(1, w + off, -off),
                corner(2, w + off, h + off),
                corner(3, -off, h + off),
            ],
            robot: RobotTag::default(),
            intrinsics: None,
            apriltag: AprilTagSettings::default(),
            refine_tag_edges: true,
            segment: SegmentConfig::default(),
        }
    }
}

/// The world position of a point on a flat tag's square (x right, y down in the printed tag, +-1 at the
/// black border's outer edge) for a tag centred at `center_m`, rotated by `angle_rad`, of `size_m`.
pub fn tag_point_world(center_m: [f64; 2], angle_rad: f64, size_m: f64, tag_xy: [f64; 2]) -> [f64; 2] {
    let (s, c) = angle_rad.sin_cos();
    let half = size_m / 2.0;
    // The printed tag's x axis is (c, s); its y axis (down in the print) is (s, -c).
    let (u, v) = (tag_xy[0] * half, tag_xy[1] * half);
    [center_m[0] + u * c + v * s, center_m[1] + u * s - v * c]
}

/// Positive and not NaN.
fn positive(v: f64) -> bool {
    v > 0.0
}

impl VisionConfig {
    /// Check what perception relies on: a positive arena and resolution, at least four corner tags with
    /// distinct ids and positive sizes, a robot tag whose id is no corner's, positive robot sizes, and
    /// thresholds in range. The error names the offending value.
    pub fn validate(&self) -> Result<(), crate::VisionError> {
        let bad = |what: String| Err(crate::VisionError::Config(what));
        if !(self.arena_m[0] > 0.0 && self.arena_m[1] > 0.0) {
            return bad(format!("arena_m {:?} must be positive", self.arena_m));
        }
        if !positive(self.resolution_m) {
            return bad(format!("resolution_m {} must be positive", self.resolution_m));
        }
        if self.corner_tags.len() < 4 {
            return bad(format!(
                "{} corner tags: the floor homography needs at least four",
                self.corner_tags.len()
            ));
        }
        for (i, t) in self.corner_tags.iter().enumerate() {
            if !positive(t.size_m) {
                return bad(format!(
                    "corner tag {}: size_m {} must be positive",
                    t.id, t.size_m
                ));
            }
            if self.corner_tags[..i].iter().any(|u| u.id == t.id) {
                return bad(format!("corner tag id {} is used twice", t.id));
            }
        }
        let r = &self.robot;
        if self.corner_tags.iter().any(|t| t.id == r.id) {
            return bad(format!("robot tag id {} is also a corner tag's", r.id));
        }
        if !(r.size_m > 0.0
            && r.height_m >= 0.0
            && r.body_m[0] > 0.0
            && r.body_m[1] > 0.0
            && r.footprint_radius_m > 0.0)
        {
            return bad(format!(
                "robot tag {}: size_m {}, body_m {:?} and footprint_radius_m {} must be positive, height_m {} not negative",
                r.id, r.size_m, r.body_m, r.footprint_radius_m, r.height_m
            ));
        }
        let s = &self.segment;
        if !(s.rectified_m_per_px > 0.0 && s.rectified_m_per_px <= self.arena_m[0].min(self.arena_m[1])) {
            return bad(format!(
                "segment.rectified_m_per_px {} must be positive and within the arena",
                s.rectified_m_per_px
            ));
        }
        if !(s.dark_ratio > 0.0 && s.dark_ratio < 1.0) {
            return bad(format!(
                "segment.dark_ratio {} must be between 0 and 1",
                s.dark_ratio
            ));
        }
        if !(s.grid_cover > 0.0 && s.grid_cover <= 1.0) {
            return bad(format!("segment.grid_cover {} must be in (0, 1]", s.grid_cover));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_is_valid_and_mistakes_are_named() {
        assert!(VisionConfig::default().validate().is_ok());
        let mut c = VisionConfig::default();
        c.robot.id = 2;
        let e = c.validate().err().map(|e| e.to_string()).unwrap_or_default();
        assert!(e.contains("robot tag id 2"), "{e}");
        let mut c = VisionConfig::default();
        c.corner_tags.pop();
        let e = c.validate().err().map(|e| e.to_string()).unwrap_or_default();
        assert!(e.contains("3 corner tags"), "{e}");
    }
}
