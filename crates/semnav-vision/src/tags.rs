//! Fiducial tag detection in a grey image: the [`TagDetector`] trait, and its implementation on the
//! AprilRobotics C library (`apriltag` crate, tag36h11 by default). The trait keeps a pure-Rust
//! detector possible later.
//!
//! The C library crashes (or reads outside its tables) on an image too small to segment, so a frame is
//! checked first ([`check_segmentable`]): after decimation each side must hold one 4 px threshold tile,
//! and each worker's cluster table at least one bucket.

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

/// The shortest side, pixels, of the image the C library segments (the frame after decimation): its
/// threshold step works in tiles of this size and indexes outside its tables below one tile.
pub const MIN_SEGMENTED_SIDE_PX: u32 = 4;

/// The largest decimation factor accepted.
pub const MAX_DECIMATE: f32 = 64.0;

/// The size (width, height) of the image the C library segments: the frame decimated by `decimate` as
/// `image_u8_decimate` does it (1.5 is a special case; other factors are truncated to integers).
pub fn segmented_size_px(frame_px: (u32, u32), decimate: f32) -> (u32, u32) {
    let (w, h) = frame_px;
    if decimate.is_nan() || decimate <= 1.0 {
        (w, h)
    } else if decimate == 1.5 {
        (w / 3 * 2, h / 3 * 2)
    } else {
        let f = decimate as u32;
        (1 + w.saturating_sub(1) / f, 1 + h.saturating_sub(1) / f)
    }
}

/// Whether the C library can segment a frame of `frame_px` decimated by `decimate` with `threads`
/// workers: each side at least [`MIN_SEGMENTED_SIDE_PX`] after decimation, and at least one bucket in
/// each worker's cluster table (`gradient_clusters` divides `0.2 w h` buckets among its row tasks and
/// takes hashes modulo the share).
pub fn check_segmentable(frame_px: (u32, u32), decimate: f32, threads: u8) -> Result<(), VisionError> {
    let (w, h) = segmented_size_px(frame_px, decimate);
    let too_small = || VisionError::FrameTooSmall {
        width_px: frame_px.0,
        height_px: frame_px.1,
        decimate,
        segmented_px: (w, h),
    };
    if w < MIN_SEGMENTED_SIDE_PX || h < MIN_SEGMENTED_SIDE_PX {
        return Err(too_small());
    }
    let rows = u64::from(h) - 1;
    let chunk = 1 + rows / u64::from(threads.max(1));
    let buckets = (0.2 * f64::from(w) * f64::from(h)) as u64;
    if buckets / (rows / chunk + 1) == 0 {
        return Err(too_small());
    }
    Ok(())
}

/// The AprilRobotics detector for the tag36h11 family.
pub struct AprilTagDetector {
    detector: apriltag::Detector,
    decimate: f32,
    threads: u8,
}

impl std::fmt::Debug for AprilTagDetector {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("AprilTagDetector(tag36h11)")
    }
}

impl AprilTagDetector {
    /// A tag36h11 detector with these settings.
    pub fn new(settings: AprilTagSettings) -> Result<Self, VisionError> {
        if !(1.0..=MAX_DECIMATE).contains(&settings.decimate) {
            return Err(VisionError::Config(format!(
                "apriltag.decimate {} must be from 1 to {MAX_DECIMATE}",
                settings.decimate
            )));
        }
        let mut detector = apriltag::DetectorBuilder::new()
            .add_family_bits(apriltag::Family::tag_36h11(), settings.max_hamming as usize)
            .build()
            .map_err(|e| VisionError::Detector(e.to_string()))?;
        detector.set_decimation(settings.decimate);
        detector.set_sigma(settings.sigma);
        detector.set_refine_edges(settings.refine_edges);
        detector.set_thread_number(settings.threads.max(1));
        Ok(AprilTagDetector {
            detector,
            decimate: settings.decimate,
            threads: settings.threads.max(1),
        })
    }
}

impl TagDetector for AprilTagDetector {
    fn detect(&mut self, image: &GrayImage) -> Result<Vec<TagDetection>, VisionError> {
        check_segmentable(image.dimensions(), self.decimate, self.threads)?;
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A frame with edges everywhere, so the C library's clustering has work (and buckets to hash into).
    fn textured(w: u32, h: u32) -> GrayImage {
        GrayImage::from_fn(w, h, |x, y| {
            image::Luma([if (x * 7 + y * 13) % 5 < 2 { 20 } else { 230 }])
        })
    }

    #[test]
    fn frames_too_small_to_segment_are_refused_and_the_rest_run() {
        let mut refused = 0;
        for decimate in [1.0, 1.5, 2.0, 3.0] {
            for threads in [1, 4] {
                let mut detector = AprilTagDetector::new(AprilTagSettings {
                    decimate,
                    threads,
                    ..AprilTagSettings::default()
                })
                .unwrap();
                for w in 1..=14 {
                    for h in 1..=14 {
                        match detector.detect(&textured(w, h)) {
                            Ok(found) => assert!(found.is_empty()),
                            Err(VisionError::FrameTooSmall { segmented_px, .. }) => {
                                assert_eq!(segmented_px, segmented_size_px((w, h), decimate));
                                refused += 1;
                            }
                            Err(e) => panic!("{w}x{h} at {decimate}: {e}"),
                        }
                    }
                }
            }
        }
        assert!(refused > 0);
        // The crashes once seen: any frame 4 px tall or less at the default decimation of 2.
        let mut detector = AprilTagDetector::new(AprilTagSettings::default()).unwrap();
        for (w, h) in [(1, 1), (640, 4), (640, 1), (4, 480)] {
            let e = detector.detect(&textured(w, h)).unwrap_err();
            assert!(e.to_string().contains("needs at least 4 px on each side"), "{e}");
        }
        // The smallest frames that run at decimation 2: 7 px (4 px after decimation).
        assert!(detector.detect(&textured(7, 7)).is_ok());
        assert!(detector.detect(&textured(6, 7)).is_err());
    }

    #[test]
    fn the_cluster_table_needs_a_bucket_per_worker() {
        // 4x4 px with 8 workers: 3 buckets shared among 4 row tasks.
        assert!(check_segmentable((4, 4), 1.0, 8).is_err());
        assert!(check_segmentable((4, 4), 1.0, 1).is_ok());
        assert_eq!(segmented_size_px((640, 480), 2.0), (320, 240));
        assert_eq!(segmented_size_px((640, 480), 1.5), (426, 320));
    }

    #[test]
    fn a_decimation_out_of_range_is_a_configuration_error() {
        for decimate in [0.5, f32::NAN, f32::INFINITY, 1e9] {
            let e = AprilTagDetector::new(AprilTagSettings {
                decimate,
                ..AprilTagSettings::default()
            })
            .unwrap_err();
            assert!(matches!(e, VisionError::Config(_)), "{decimate}: {e}");
        }
    }
}
