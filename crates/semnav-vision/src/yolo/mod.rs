//! A YOLOv8 detector: letterboxing a frame to the network's square input, decoding its output
//! (`[1, 4 + classes, anchors]`: box centre x, y, width, height in input pixels, then one score per
//! class), non-maximum suppression, and the mapping of class ids to obstacles, goals and the robot.
//! Running the network needs ONNX Runtime (feature `yolo`, module [`onnx`]); the rest is plain Rust.

pub mod decode;
#[cfg(feature = "yolo")]
pub mod onnx;

pub use decode::{decode, letterbox, non_max_suppression, ClassRole, Detection, Letterbox, YoloConfig};

use semnav_core::geometry::{Point2, Shape};
use semnav_core::scene::{Goal, Obstacle};

use crate::calibration::Calibration;

/// Obstacles (each box's floor outline, a quadrilateral) and goals (each box's centre on the floor) of
/// `detections`, through the floor calibration; robot and ignored boxes are left out.
pub fn scene_parts(detections: &[Detection], calibration: &Calibration) -> (Vec<Obstacle>, Vec<Goal>) {
    let floor = |p: [f64; 2]| {
        calibration
            .image_to_floor
            .apply(p)
            .map(|q| Point2::new(q[0], q[1]))
    };
    let mut obstacles = Vec::new();
    let mut goals = Vec::new();
    for d in detections {
        match d.role {
            ClassRole::Obstacle => {
                let corners: Option<Vec<Point2>> = d.corners_px().into_iter().map(floor).collect();
                if let Some(corners) = corners {
                    obstacles.push(Obstacle {
                        id: format!("obstacle-{}", obstacles.len() + 1),
                        shape: Shape::Polygon(corners),
                        label: None,
                    });
                }
            }
            ClassRole::Goal => {
                if let Some(position) = floor(d.center_px) {
                    goals.push(Goal {
                        id: format!("G{}", goals.len() + 1),
                        position,
                        label: None,
                    });
                }
            }
            ClassRole::Robot | ClassRole::Ignore => {}
        }
    }
    (obstacles, goals)
}
