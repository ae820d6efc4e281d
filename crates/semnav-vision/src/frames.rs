//! Where frames come from: the [`FrameSource`] trait, image files (a directory or a list, PNG or JPEG),
//! the synthetic renderer, and (feature `camera`) a V4L2 camera.

use std::path::{Path, PathBuf};

use image::RgbImage;
use semnav_core::scene::Scene;

use crate::config::VisionConfig;
use crate::error::VisionError;
use crate::render::{render, RenderOptions};

/// One frame and where it came from.
#[derive(Debug, Clone)]
pub struct Frame {
    /// The image.
    pub image: RgbImage,
    /// A file path, a device and frame number, or a seed.
    pub source: String,
}

/// A stream of frames.
pub trait FrameSource {
    /// The next frame; `None` when the source is exhausted.
    fn next_frame(&mut self) -> Result<Option<Frame>, VisionError>;
}

impl<F: FrameSource + ?Sized> FrameSource for Box<F> {
    fn next_frame(&mut self) -> Result<Option<Frame>, VisionError> {
        (**self).next_frame()
    }
}

/// Read one image file as RGB.
pub fn read_image(path: &Path) -> Result<RgbImage, VisionError> {
    image::open(path)
        .map(|i| i.to_rgb8())
        .map_err(|source| VisionError::ReadImage {
            path: path.to_path_buf(),
            source,
        })
}

/// Image files, in the given order (a directory's in name order).
#[derive(Debug, Clone)]
pub struct FileFrames {
    paths: Vec<PathBuf>,
    next: usize,
}

impl FileFrames {
    /// These files.
    pub fn from_paths(paths: Vec<PathBuf>) -> Self {
        FileFrames { paths, next: 0 }
    }

    /// Every PNG and JPEG file of a directory, in name order.
    pub fn from_dir(dir: &Path) -> Result<Self, VisionError> {
        let list_err = |source| VisionError::ListFrames {
            path: dir.to_path_buf(),
            source,
        };
        let mut paths = Vec::new();
        for entry in std::fs::read_dir(dir).map_err(list_err)? {
            let path = entry.map_err(list_err)?.path();
            let ext = path
                .extension()
                .and_then(|e| e.to_str())
                .map(str::to_ascii_lowercase);
            if matches!(ext.as_deref(), Some("png" | "jpg" | "jpeg")) {
                paths.push(path);
            }
        }
        if paths.is_empty() {
            return Err(VisionError::NoFrames {
                path: dir.to_path_buf(),
            });
        }
        paths.sort();
        Ok(Self::from_paths(paths))
    }
}

impl FrameSource for FileFrames {
    fn next_frame(&mut self) -> Result<Option<Frame>, VisionError> {
        let Some(path) = self.paths.get(self.next) else {
            return Ok(None);
        };
        self.next += 1;
        Ok(Some(Frame {
            image: read_image(path)?,
            source: path.display().to_string(),
        }))
    }
}

/// Rendered frames of one scene, one per seed.
#[derive(Debug, Clone)]
pub struct SyntheticFrames {
    scene: Scene,
    config: VisionConfig,
    options: RenderOptions,
    seeds: std::ops::Range<u64>,
}

impl SyntheticFrames {
    /// Frames of `scene` for each seed in `seeds`, rendered with `options` (its seed is replaced).
    pub fn new(
        scene: Scene,
        config: VisionConfig,
        options: RenderOptions,
        seeds: std::ops::Range<u64>,
    ) -> Self {
        SyntheticFrames {
            scene,
            config,
            options,
            seeds,
        }
    }
}

impl FrameSource for SyntheticFrames {
    fn next_frame(&mut self) -> Result<Option<Frame>, VisionError> {
        let Some(seed) = self.seeds.next() else {
            return Ok(None);
        };
        let options = RenderOptions {
            seed,
            ..self.options.clone()
        };
        Ok(Some(Frame {
            image: render(&self.scene, &self.config, &options).image,
            source: format!("synthetic seed {seed}"),
        }))
    }
}

/// A frame already taken (to look at its size before setting perception up), then the rest of its
/// source.
#[derive(Debug)]
pub struct Prepended<F> {
    first: Option<Frame>,
    rest: F,
}

impl<F: FrameSource> Prepended<F> {
    /// `first`, then the frames of `rest`.
    pub fn new(first: Frame, rest: F) -> Self {
        Prepended {
            first: Some(first),
            rest,
        }
    }
}

impl<F: FrameSource> FrameSource for Prepended<F> {
    fn next_frame(&mut self) -> Result<Option<Frame>, VisionError> {
        match self.first.take() {
            Some(frame) => Ok(Some(frame)),
            None => self.rest.next_frame(),
        }
    }
}
