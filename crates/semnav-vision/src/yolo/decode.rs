//! YOLOv8 pre- and post-processing without any runtime: letterbox, output decoding, per-class
//! non-maximum suppression, class roles.

use image::RgbImage;
use serde::{Deserialize, Serialize};

use crate::error::VisionError;

/// What a class id stands for in the scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ClassRole {
    /// An obstacle: its box becomes a polygon on the floor.
    Obstacle,
    /// A goal: its box centre becomes a goal position.
    Goal,
    /// The robot (its pose still comes from its tag).
    Robot,
    /// Not used.
    Ignore,
}

/// The detector's settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct YoloConfig {
    /// The network's square input side, pixels.
    pub input_px: u32,
    /// Boxes scoring below this are dropped.
    pub score_threshold: f32,
    /// Of two boxes of one class overlapping by more than this IoU, the lower-scoring one is dropped.
    pub iou_threshold: f32,
    /// The role of each class id (index); ids beyond the list are ignored.
    pub classes: Vec<ClassRole>,
}

impl Default for YoloConfig {
    fn default() -> Self {
        YoloConfig {
            input_px: 640,
            score_threshold: 0.25,
            iou_threshold: 0.45,
            classes: vec![ClassRole::Obstacle, ClassRole::Goal, ClassRole::Robot],
        }
    }
}

/// One detection, in the frame's pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Detection {
    /// The class id.
    pub class_id: usize,
    /// Its role.
    pub role: ClassRole,
    /// The class score.
    pub score: f32,
    /// Box centre, frame pixels.
    pub center_px: [f64; 2],
    /// Box width and height, frame pixels.
    pub size_px: [f64; 2],
}

impl Detection {
    /// Corners, counter-clockwise from the top-left as the image shows it: frame pixels.
    pub fn corners_px(&self) -> [[f64; 2]; 4] {
        let ([cx, cy], [w, h]) = (self.center_px, self.size_px);
        let (x0, y0, x1, y1) = (cx - w / 2.0, cy - h / 2.0, cx + w / 2.0, cy + h / 2.0);
        [[x0, y0], [x0, y1], [x1, y1], [x1, y0]]
    }
}

/// How a frame was fitted into the network's square input: `input = frame * scale + pad`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Letterbox {
    /// Scale from frame to input pixels.
    pub scale: f64,
    /// Left padding, input pixels.
    pub pad_x: f64,
    /// Top padding, input pixels.
    pub pad_y: f64,
}

impl Letterbox {
    /// A point in input pixels back in frame pixels.
    pub fn to_frame(&self, p: [f64; 2]) -> [f64; 2] {
        [(p[0] - self.pad_x) / self.scale, (p[1] - self.pad_y) / self.scale]
    }
}

/// The frame scaled (keeping its aspect, bilinear) and padded with grey (114) into a square of `side`
/// pixels, as planar RGB floats in 0-1 (`[1, 3, side, side]`, row-major), and how it was fitted.
pub fn letterbox(frame: &RgbImage, side: u32) -> (Vec<f32>, Letterbox) {
    let (w, h) = (f64::from(frame.width()), f64::from(frame.height()));
    let scale = f64::from(side) / w.max(h);
    let (nw, nh) = (
        ((w * scale).round() as u32).max(1),
        ((h * scale).round() as u32).max(1),
    );
    let resized = image::imageops::resize(frame, nw, nh, image::imageops::FilterType::Triangle);
    let pad_x = f64::from((side - nw.min(side)) / 2);
    let pad_y = f64::from((side - nh.min(side)) / 2);
    let n = (side * side) as usize;
    let mut data = vec![114.0 / 255.0; 3 * n];
    for (x, y, p) in resized.enumerate_pixels() {
        let (ix, iy) = (x + pad_x as u32, y + pad_y as u32);
        if ix >= side || iy >= side {
            continue;
        }
        let i = (iy * side + ix) as usize;
        for k in 0..3 {
            data[k * n + i] = f32::from(p.0[k]) / 255.0;
        }
    }
    (data, Letterbox { scale, pad_x, pad_y })
}

/// Decode a YOLOv8 output of `shape` `[1, 4 + classes, anchors]`: for each anchor its best class, kept
/// when it scores at least the threshold, mapped back to frame pixels through `letterbox`. Not yet
/// suppressed (see [`non_max_suppression`]).
pub fn decode(
    output: &[f32],
    shape: &[i64],
    config: &YoloConfig,
    letterbox: &Letterbox,
) -> Result<Vec<Detection>, VisionError> {
    let bad = |why: String| VisionError::Config(format!("YOLOv8 output {shape:?}: {why}"));
    let &[batch, rows, anchors] = shape else {
        return Err(bad("expected three dimensions [1, 4 + classes, anchors]".into()));
    };
    if batch != 1 || rows < 5 || anchors < 1 {
        return Err(bad(
            "expected [1, 4 + classes, anchors] with at least one class".into()
        ));
    }
    let (rows, anchors) = (rows as usize, anchors as usize);
    if output.len() != rows * anchors {
        return Err(bad(format!("{} values for {} x {}", output.len(), rows, anchors)));
    }
    let at = |r: usize, a: usize| output[r * anchors + a];
    let mut out = Vec::new();
    for a in 0..anchors {
        let (class_id, score) = (4..rows)
            .map(|r| (r - 4, at(r, a)))
            .max_by(|x, y| x.1.total_cmp(&y.1))
            .unwrap_or((0, f32::NEG_INFINITY));
        if score < config.score_threshold {
            continue;
        }
        let role = config.classes.get(class_id).copied().unwrap_or(ClassRole::Ignore);
        let centre = letterbox.to_frame([f64::from(at(0, a)), f64::from(at(1, a))]);
        out.push(Detection {
            class_id,
            role,
            score,
            center_px: centre,
            size_px: [
                f64::from(at(2, a)) / letterbox.scale,
                f64::from(at(3, a)) / letterbox.scale,
            ],
        });
    }
    Ok(out)
}

fn iou(a: &Detection, b: &Detection) -> f64 {
    let ([ax, ay], [aw, ah]) = (a.center_px, a.size_px);
    let ([bx, by], [bw, bh]) = (b.center_px, b.size_px);
    let ix = ((ax + aw / 2.0).min(bx + bw / 2.0) - (ax - aw / 2.0).max(bx - bw / 2.0)).max(0.0);
    let iy = ((ay + ah / 2.0).min(by + bh / 2.0) - (ay - ah / 2.0).max(by - bh / 2.0)).max(0.0);
    let inter = ix * iy;
    let union = aw * ah + bw * bh - inter;
    if union <= 0.0 {
        0.0
    } else {
        inter / union
    }
}

/// Greedy per-class non-maximum suppression: best score first, dropping boxes of the same class that
/// overlap a kept one by more than `iou_threshold`. Sorted by descending score.
pub fn non_max_suppression(mut boxes: Vec<Detection>, iou_threshold: f32) -> Vec<Detection> {
    boxes.sort_by(|a, b| b.score.total_cmp(&a.score));
    let mut kept: Vec<Detection> = Vec::new();
    for b in boxes {
        if kept
            .iter()
            .all(|k| k.class_id != b.class_id || iou(k, &b) <= f64::from(iou_threshold))
        {
            kept.push(b);
        }
    }
    kept
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn decodes_and_suppresses() {
        // Two classes, three anchors: a box, its weaker duplicate, and a low score.
        let (rows, anchors) = (6usize, 3usize);
        let mut out = vec![0.0f32; rows * anchors];
        let mut set = |r: usize, a: usize, v: f32| out[r * anchors + a] = v;
        for (a, [x, y, w, h, s0, s1]) in [
            [100.0, 200.0, 40.0, 20.0, 0.9, 0.1],
            [102.0, 201.0, 40.0, 20.0, 0.8, 0.0],
            [300.0, 300.0, 10.0, 10.0, 0.1, 0.2],
        ]
        .into_iter()
        .enumerate()
        {
            for (r, v) in [x, y, w, h, s0, s1].into_iter().enumerate() {
                set(r, a, v);
            }
        }
        let lb = Letterbox {
            scale: 0.5,
            pad_x: 0.0,
            pad_y: 140.0,
        };
        let config = YoloConfig::default();
        let boxes = decode(&out, &[1, rows as i64, anchors as i64], &config, &lb).unwrap();
        assert_eq!(boxes.len(), 2);
        let kept = non_max_suppression(boxes, config.iou_threshold);
        assert_eq!(kept.len(), 1);
        assert_eq!(kept[0].center_px, [200.0, 120.0]);
        assert_eq!(kept[0].size_px, [80.0, 40.0]);
        assert_eq!(kept[0].role, ClassRole::Obstacle);
        assert!(decode(&out, &[1, 6], &config, &lb).is_err());
    }
}
