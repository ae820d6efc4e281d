//! Running a YOLOv8 ONNX model on ONNX Runtime (`ort`, loaded at run time from the library named by
//! `ORT_DYLIB_PATH`, such as the one `scripts/onnxruntime` prints).

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use image::RgbImage;
use ort::session::Session;
use ort::value::Tensor;

use super::decode::{decode, letterbox, non_max_suppression, Detection, YoloConfig};
use crate::error::VisionError;

/// The environment variable naming `libonnxruntime.so`.
pub const ORT_DYLIB_ENV: &str = "ORT_DYLIB_PATH";

static ENVIRONMENT: OnceLock<Result<ort::environment::Environment, String>> = OnceLock::new();

fn environment() -> Result<&'static ort::environment::Environment, String> {
    ENVIRONMENT
        .get_or_init(|| {
            let path = std::env::var_os(ORT_DYLIB_ENV).ok_or_else(|| {
                format!("{ORT_DYLIB_ENV} is not set: export {ORT_DYLIB_ENV}=\"$(scripts/onnxruntime)\"")
            })?;
            let path = PathBuf::from(path);
            ort::init_from(&path)
                .map_err(|e| format!("{ORT_DYLIB_ENV}={}: {e}", path.display()))?
                .with_name("semnav-vision")
                .build()
                .map_err(|e| e.to_string())
        })
        .as_ref()
        .map_err(Clone::clone)
}

/// A YOLOv8 network in an ONNX Runtime session.
#[derive(Debug)]
pub struct YoloDetector {
    session: Session,
    config: YoloConfig,
    path: PathBuf,
}

impl YoloDetector {
    /// Load the model at `path` (one input `[1, 3, side, side]`, one output `[1, 4 + classes, anchors]`),
    /// on one thread.
    pub fn load(path: &Path, config: YoloConfig) -> Result<Self, VisionError> {
        let err = |reason: String| VisionError::Model {
            path: path.to_path_buf(),
            reason,
        };
        let env = environment().map_err(err)?;
        let session = Session::builder(env)
            .map_err(|e| err(e.to_string()))?
            .with_intra_threads(1)
            .map_err(|e| err(e.to_string()))?
            .commit_from_file(path)
            .map_err(|e| err(e.to_string()))?;
        Ok(YoloDetector {
            session,
            config,
            path: path.to_path_buf(),
        })
    }

    /// The detections in a frame, suppressed, in frame pixels.
    pub fn detect(&mut self, frame: &RgbImage) -> Result<Vec<Detection>, VisionError> {
        let err = |reason: String| VisionError::Model {
            path: self.path.clone(),
            reason,
        };
        let side = self.config.input_px;
        let (data, fit) = letterbox(frame, side);
        let input = Tensor::from_array(([1usize, 3, side as usize, side as usize], data.into_boxed_slice()))
            .map_err(|e| err(e.to_string()))?;
        let outputs = self
            .session
            .run(ort::inputs![input])
            .map_err(|e| err(e.to_string()))?;
        let (shape, values) = outputs[0]
            .try_extract_tensor::<f32>()
            .map_err(|e| err(e.to_string()))?;
        let shape: Vec<i64> = shape.to_vec();
        let boxes = decode(values, &shape, &self.config, &fit)?;
        Ok(non_max_suppression(boxes, self.config.iou_threshold))
    }
}
