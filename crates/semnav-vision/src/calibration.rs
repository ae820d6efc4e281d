//! The arena's floor homography, fitted every frame from the corner tags (four corners and the centre
//! of each, so 20 points from four tags), and its reprojection error.

use crate::config::{tag_point_world, CornerTag};
use crate::error::VisionError;
use crate::homography::Homography;
use crate::tags::TagDetection;

/// The points of a tag's square used for fitting: corners and centre, tag coordinates.
pub const TAG_FIT_POINTS: [[f64; 2]; 5] = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0], [0.0, 0.0]];

/// The floor's calibration in one frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    /// World floor (metres) to image (pixels).
    pub floor_to_image: Homography,
    /// Image (pixels) to world floor (metres).
    pub image_to_floor: Homography,
    /// Root-mean-square distance between the detected tag points and the fitted map's projection of
    /// their known world positions, pixels.
    pub reprojection_rms_px: f64,
    /// The largest such distance, pixels.
    pub reprojection_max_px: f64,
    /// The corner tag ids used.
    pub tag_ids: Vec<u32>,
}

/// Fit the floor homography from the detections of the configured corner tags; every configured tag
/// must be seen.
pub fn calibrate(corners: &[CornerTag], detections: &[TagDetection]) -> Result<Calibration, VisionError> {
    let found = corners
        .iter()
        .filter(|t| detections.iter().any(|d| d.id == t.id))
        .count();
    let mut world = Vec::new();
    let mut image = Vec::new();
    for tag in corners {
        let det = detections
            .iter()
            .filter(|d| d.id == tag.id)
            .max_by(|a, b| a.decision_margin.total_cmp(&b.decision_margin))
            .ok_or(VisionError::CornerTagMissing {
                id: tag.id,
                found,
                needed: corners.len(),
            })?;
        for q in TAG_FIT_POINTS {
            let Some(px) = det.image_point_px(q) else {
                continue;
            };
            world.push(tag_point_world(tag.center_m, tag.angle_rad, tag.size_m, q));
            image.push(px);
        }
    }
    let floor_to_image = Homography::fit(&world, &image).ok_or(VisionError::Homography {
        what: "floor",
        reason: "the corner tags are degenerate (fewer than four, or collinear)",
    })?;
    let image_to_floor = floor_to_image.inverse().ok_or(VisionError::Homography {
        what: "floor",
        reason: "the fitted map is singular",
    })?;
    let mut sum_sq = 0.0;
    let mut max = 0.0_f64;
    for (w, i) in world.iter().zip(&image) {
        let e = floor_to_image
            .apply(*w)
            .map_or(f64::INFINITY, |p| (p[0] - i[0]).hypot(p[1] - i[1]));
        sum_sq += e * e;
        max = max.max(e);
    }
    Ok(Calibration {
        floor_to_image,
        image_to_floor,
        reprojection_rms_px: (sum_sq / world.len().max(1) as f64).sqrt(),
        reprojection_max_px: max,
        tag_ids: corners.iter().map(|t| t.id).collect(),
    })
}
