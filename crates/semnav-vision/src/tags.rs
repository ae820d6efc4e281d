//! Fiducial tag detection in a grey image: the [`TagDetector`] trait, and its implementation on the
//! AprilRobotics C library (`apriltag` crate, tag36h11 by default). The trait keeps a pure-Rust
//! detector possible later.

use image::GrayImage;

use crate::error::VisionError;
use crate::homography::Homography;

/// One detected tag.
#[derive(Debug, Clone, PartialEq)]
pub struct TagDetection {
    /// The tag's id in its family.
    pub id: u32,
    /// Bits corrected to decode it.
    pub hamming: u32,
    /// The detector's decision margin (higher is surer).
    pub decision_margin: f32,
    /// Centre, image pixels.
    pub center_px: [f64; 2],
    /// The map from the tag's own square (x right, y down in the printed tag, corners at +-1) to image
    /// pixels.
    pub tag_to_image: Homography,
}

impl TagDetection {
    /// The image position of a point on the tag's square (x right, y down in the printed tag, +-1 at the
    /// black border's outer edge).
    pub fn image_point_px(&self, tag_xy: [f64; 2]) -> Option<[f64; 2]> {
        self.tag_to_image.apply(tag_xy)
    }
}

/// Finds tags in a grey image.
pub trait TagDetector {
    /// All tags found in `image`.
    fn detect(&mut self, image: &GrayImage) -> Result<Vec<TagDetection>, VisionError>;
}

/// Settings of the AprilTag detector.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AprilTagSettings {
    /// Quad detection on an image decimated by this factor (1 finds the smallest tags; corners are
    /// refined at full resolution either way). The default 2 with `sigma` 0.8 finds the 5-6 cm tags
    /// of a camera 1.5 m up in 15 ms instead of 110 ms on noisy frames.
    pub decimate: f32,
    /// Gaussian blur before quad detection, pixels (0 is none).
    pub sigma: f32,
    /// Snap quad edges to strong gradients.
    pub refine_edges: bool,
    /// Worker threads.
    pub threads: u8,
    /// Most bits corrected when decoding.
    pub max_hamming: u32,
}

impl Default for AprilTagSettings {
    fn default() -> Self {
        AprilTagSettings {
            decimate: 2.0,
            sigma: 0.8,
            refine_edges: true,
            threads: 1,
            max_hamming: 1,
        }
    }
}

/// The AprilRobotics detector for the tag36h11 family.
pub struct AprilTagDetector {
    detector: apriltag::Detector,
}

impl std::fmt::Debug for AprilTagDetector {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("AprilTagDetector(tag36h11)")
    }
}

impl AprilTagDetector {
    /// A tag36h11 detector with these settings.
    pub fn new(settings: AprilTagSettings) -> Result<Self, VisionError> {
        let mut detector = apriltag::DetectorBuilder::new()
            .add_family_bits(apriltag::Family::tag_36h11(), settings.max_hamming as usize)
            .build()
            .map_err(|e| VisionError::Detector(e.to_string()))?;
        detector.set_decimation(settings.decimate);
        detector.set_sigma(settings.sigma);
        detector.set_refine_edges(settings.refine_edges);
        detector.set_thread_number(settings.threads.max(1));
        Ok(AprilTagDetector { detector })
    }
}

impl TagDetector for AprilTagDetector {
    fn detect(&mut self, image: &GrayImage) -> Result<Vec<TagDetection>, VisionError> {
        let (w, h) = (image.width() as usize, image.height() as usize);
        let mut buf = apriltag::Image::zeros_with_alignment(w, h, apriltag::image_buf::DEFAULT_ALIGNMENT_U8)
            .map_err(|e| VisionError::Detector(e.to_string()))?;
        let stride = buf.stride();
        let dst = buf.as_slice_mut();
        for (y, row) in image.as_raw().chunks_exact(w).enumerate() {
            dst[y * stride..y * stride + w].copy_from_slice(row);
        }
        let found = self.detector.detect(&buf);
        let mut out = Vec::with_capacity(found.len());
        for d in found {
            let data = d.homography().data();
            if data.len() != 9 {
                return Err(VisionError::Detector(format!(
                    "tag {}: homography has {} entries, not 9",
                    d.id(),
                    data.len()
                )));
            }
            let m = nalgebra::Matrix3::from_row_slice(data);
            out.push(TagDetection {
                id: d.id() as u32,
                hamming: d.hamming() as u32,
                decision_margin: d.decision_margin(),
                center_px: d.center(),
                tag_to_image: Homography::new(m),
            });
        }
        Ok(out)
    }
}
