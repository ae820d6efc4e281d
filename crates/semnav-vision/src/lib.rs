//! semnav-vision: overhead camera frames to semnav scenes.
//!
//! A frame comes from a [`frames::FrameSource`] (image files, the synthetic [`render`]er, a V4L2 camera
//! with the `camera` feature, module `v4l2`). The four corner AprilTags give the floor's homography
//! ([`calibration`]), the robot's tag its pose ([`pose`], corrected for the tag's height when the
//! intrinsics are known), and a classical detector ([`segment`], [`shapes`]) the obstacles (dark) and
//! goals (green) of a top-down view, with no trained weights. [`perceive::Perceiver`] puts it together
//! into a [`semnav_core::scene::Scene`]; [`merge`] turns that into a scenario; [`track`] follows the
//! robot's pose frame by frame. A YOLOv8 ONNX detector is behind the `yolo` feature.

pub mod calibration;
pub mod camera;
pub mod config;
pub mod coverage;
pub mod edges;
pub mod error;
pub mod family;
pub mod frames;
pub mod homography;
pub mod merge;
pub mod perceive;
pub mod pose;
pub mod render;
pub mod segment;
pub mod shapes;
pub mod tags;
pub mod track;
#[cfg(feature = "camera")]
pub mod v4l2;
pub mod yolo;

pub use config::VisionConfig;
pub use error::VisionError;
pub use perceive::{Located, Perceiver, Perception};
