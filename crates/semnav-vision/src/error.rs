//! The crate's typed errors: what went wrong and where (file, tag id).

use std::path::PathBuf;

/// Everything that can go wrong between a frame and a scene.
#[derive(Debug, thiserror::Error)]
pub enum VisionError {
    /// An image file could not be read or decoded.
    #[error("{}: cannot read image: {source}", path.display())]
    ReadImage {
        /// The file.
        path: PathBuf,
        /// Why.
        source: image::ImageError,
    },
    /// An image could not be written.
    #[error("{}: cannot write image: {source}", path.display())]
    WriteImage {
        /// The file.
        path: PathBuf,
        /// Why.
        source: image::ImageError,
    },
    /// A directory of frames could not be listed.
    #[error("{}: cannot list frames: {source}", path.display())]
    ListFrames {
        /// The directory.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A directory holds no PNG or JPEG file.
    #[error("{}: no PNG or JPEG frames", path.display())]
    NoFrames {
        /// The directory.
        path: PathBuf,
    },
    /// A calibration tag was not found in the frame.
    #[error("calibration tag {id} not found in the frame ({found} of {needed} corner tags seen)")]
    CornerTagMissing {
        /// The tag's id.
        id: u32,
        /// Corner tags seen.
        found: usize,
        /// Corner tags configured.
        needed: usize,
    },
    /// The robot's tag was not found in the frame.
    #[error("robot tag {id} not found in the frame")]
    RobotTagMissing {
        /// The tag's id.
        id: u32,
    },
    /// The homography could not be fitted (degenerate points).
    #[error("cannot fit the {what} homography: {reason}")]
    Homography {
        /// Which homography.
        what: &'static str,
        /// Why.
        reason: &'static str,
    },
    /// The frame is too small for the tag detector (whose C library would crash on it).
    #[error(
        "the frame is {width_px}x{height_px} px: decimated by {decimate} that is {}x{} px, and the tag detector needs at least {} px on each side (a larger frame, or a smaller apriltag.decimate)",
        segmented_px.0, segmented_px.1, crate::tags::MIN_SEGMENTED_SIDE_PX
    )]
    FrameTooSmall {
        /// Frame width.
        width_px: u32,
        /// Frame height.
        height_px: u32,
        /// The detector's decimation factor.
        decimate: f32,
        /// The size the detector would segment.
        segmented_px: (u32, u32),
    },
    /// The AprilTag detector could not be created or run.
    #[error("AprilTag detector: {0}")]
    Detector(String),
    /// A configuration value is unusable.
    #[error("vision configuration: {0}")]
    Config(String),
    /// The ONNX model could not be loaded or run.
    #[error("{}: YOLO model: {reason}", path.display())]
    Model {
        /// The model file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// The camera could not be opened or read.
    #[error("camera {device}: {reason}")]
    Camera {
        /// The device.
        device: String,
        /// Why.
        reason: String,
    },
}
