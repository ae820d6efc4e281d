//! The YOLOv8 path on a tiny ONNX graph in the YOLOv8 output layout with boxes known exactly
//! (`tests/data/yolo-tiny.onnx`, written by `scripts/make_tiny_yolo.py` with the expected boxes in
//! `tests/data/yolo-tiny.json`): letterbox, run, decode and suppress give exactly those boxes.
//!
//! Needs ONNX Runtime: `ORT_DYLIB_PATH="$(scripts/onnxruntime)" cargo test -p semnav-vision --features
//! yolo --test yolo`. Without `ORT_DYLIB_PATH` the test skips with a message, unless
//! `SEMNAV_REQUIRE_ORT=1`, when it fails.
#![cfg(feature = "yolo")]
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::Path;

use semnav_vision::yolo::onnx::{YoloDetector, ORT_DYLIB_ENV};
use semnav_vision::yolo::{ClassRole, YoloConfig};

fn runtime_available() -> bool {
    if std::env::var_os(ORT_DYLIB_ENV).is_some() {
        return true;
    }
    let msg = format!(
        "{ORT_DYLIB_ENV} is not set: run ORT_DYLIB_PATH=\"$(scripts/onnxruntime)\" cargo test -p semnav-vision \
         --features yolo --test yolo"
    );
    assert!(
        std::env::var("SEMNAV_REQUIRE_ORT").as_deref() != Ok("1"),
        "{msg} (SEMNAV_REQUIRE_ORT=1)"
    );
    eprintln!("skipped: {msg}");
    false
}

#[test]
fn tiny_graph_decodes_to_its_known_boxes() {
    if !runtime_available() {
        return;
    }
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    let expected: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data.join("yolo-tiny.json")).unwrap()).unwrap();
    let mut detector = YoloDetector::load(&data.join("yolo-tiny.onnx"), YoloConfig::default()).unwrap();
    // A 1280 x 720 frame fits the 640 input at scale 0.5 with 140 px of padding above and below.
    let frame = image::RgbImage::new(1280, 720);
    let boxes = detector.detect(&frame).unwrap();
    let want = expected["boxes"].as_array().unwrap();
    assert_eq!(boxes.len(), want.len(), "{boxes:?}");
    for (got, want) in boxes.iter().zip(want) {
        let f = |v: &serde_json::Value, i: usize| v.as_array().unwrap()[i].as_f64().unwrap();
        let (c, s) = (&want["center_px"], &want["size_px"]);
        assert_eq!(got.class_id as u64, want["class_id"].as_u64().unwrap());
        assert!(
            (f64::from(got.score) - want["score"].as_f64().unwrap()).abs() < 1e-6,
            "{got:?}"
        );
        let centre = [f(c, 0) / 0.5, (f(c, 1) - 140.0) / 0.5];
        let size = [f(s, 0) / 0.5, f(s, 1) / 0.5];
        for k in 0..2 {
            assert!(
                (got.center_px[k] - centre[k]).abs() < 1e-3,
                "{got:?} vs {centre:?}"
            );
            assert!((got.size_px[k] - size[k]).abs() < 1e-3, "{got:?} vs {size:?}");
        }
    }
    let roles: Vec<ClassRole> = boxes.iter().map(|b| b.role).collect();
    assert_eq!(
        roles,
        [
            ClassRole::Robot,
            ClassRole::Obstacle,
            ClassRole::Goal,
            ClassRole::Obstacle,
            ClassRole::Goal
        ]
    );
}

#[test]
fn a_missing_model_is_named() {
    if !runtime_available() {
        return;
    }
    let err = YoloDetector::load(Path::new("no-such-model.onnx"), YoloConfig::default()).unwrap_err();
    assert!(err.to_string().contains("no-such-model.onnx"), "{err}");
}
