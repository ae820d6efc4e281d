//! Frames from a V4L2 camera (feature `camera`): MJPEG or YUYV capture through memory-mapped buffers,
//! converted to RGB.

use std::path::{Path, PathBuf};

use image::RgbImage;
use v4l::buffer::Type;
use v4l::io::mmap::Stream;
use v4l::io::traits::CaptureStream;
use v4l::video::Capture;
use v4l::{Device, FourCC};

use crate::error::VisionError;
use crate::frames::{Frame, FrameSource};

/// A V4L2 capture device streaming frames.
pub struct V4l2Camera {
    path: PathBuf,
    stream: Stream<'static>,
    width: u32,
    height: u32,
    fourcc: FourCC,
    count: u64,
}

impl std::fmt::Debug for V4l2Camera {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("V4l2Camera")
            .field("path", &self.path)
            .field("width", &self.width)
            .field("height", &self.height)
            .field("fourcc", &self.fourcc.to_string())
            .finish()
    }
}

impl V4l2Camera {
    /// Open `path` (such as `/dev/video0`) asking for `width` x `height`, MJPEG if the camera offers
    /// it, else YUYV.
    pub fn open(path: &Path, width: u32, height: u32) -> Result<Self, VisionError> {
        let err = |reason: String| VisionError::Camera {
            device: path.display().to_string(),
            reason,
        };
        let dev = Device::with_path(path).map_err(|e| err(e.to_string()))?;
        let mut format = dev.format().map_err(|e| err(e.to_string()))?;
        format.width = width;
        format.height = height;
        format.fourcc = FourCC::new(b"MJPG");
        let mut format = dev.set_format(&format).map_err(|e| err(e.to_string()))?;
        if format.fourcc != FourCC::new(b"MJPG") {
            format.fourcc = FourCC::new(b"YUYV");
            format = dev.set_format(&format).map_err(|e| err(e.to_string()))?;
        }
        if format.fourcc != FourCC::new(b"MJPG") && format.fourcc != FourCC::new(b"YUYV") {
            return Err(err(format!(
                "offers neither MJPG nor YUYV (got {})",
                format.fourcc
            )));
        }
        let stream = Stream::with_buffers(&dev, Type::VideoCapture, 4).map_err(|e| err(e.to_string()))?;
        Ok(V4l2Camera {
            path: path.to_path_buf(),
            stream,
            width: format.width,
            height: format.height,
            fourcc: format.fourcc,
            count: 0,
        })
    }
}

/// YUYV 4:2:2 (BT.601, limited range) to RGB.
fn yuyv_to_rgb(data: &[u8], width: u32, height: u32) -> Option<RgbImage> {
    let (w, h) = (width as usize, height as usize);
    if data.len() < w * h * 2 {
        return None;
    }
    let mut rgb = vec![0u8; w * h * 3];
    for (i, px) in data[..w * h * 2].chunks_exact(4).enumerate() {
        let (y0, u, y1, v) = (px[0], px[1], px[2], px[3]);
        for (k, y) in [y0, y1].into_iter().enumerate() {
            let c = 1.164 * (f32::from(y) - 16.0);
            let (d, e) = (f32::from(u) - 128.0, f32::from(v) - 128.0);
            let o = (2 * i + k) * 3;
            rgb[o] = (c + 1.596 * e).clamp(0.0, 255.0) as u8;
            rgb[o + 1] = (c - 0.392 * d - 0.813 * e).clamp(0.0, 255.0) as u8;
            rgb[o + 2] = (c + 2.017 * d).clamp(0.0, 255.0) as u8;
        }
    }
    RgbImage::from_raw(width, height, rgb)
}

impl FrameSource for V4l2Camera {
    fn next_frame(&mut self) -> Result<Option<Frame>, VisionError> {
        let device = self.path.display().to_string();
        let (buf, meta) = self.stream.next().map_err(|e| VisionError::Camera {
            device: device.clone(),
            reason: e.to_string(),
        })?;
        let used = (meta.bytesused as usize).min(buf.len());
        let data = &buf[..used];
        let image = if self.fourcc == FourCC::new(b"MJPG") {
            image::load_from_memory_with_format(data, image::ImageFormat::Jpeg)
                .map(|i| i.to_rgb8())
                .map_err(|e| VisionError::Camera {
                    device: device.clone(),
                    reason: format!("bad MJPEG frame: {e}"),
                })?
        } else {
            yuyv_to_rgb(data, self.width, self.height).ok_or_else(|| VisionError::Camera {
                device: device.clone(),
                reason: format!("short YUYV frame: {used} bytes"),
            })?
        };
        self.count += 1;
        Ok(Some(Frame {
            image,
            source: format!("{device} frame {}", self.count),
        }))
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn yuyv_grey_is_grey_and_a_missing_device_is_named() {
        let img = yuyv_to_rgb(&[126, 128, 126, 128], 2, 1).unwrap();
        assert!(
            img.pixels()
                .all(|p| p.0.iter().all(|&c| (c as i32 - 128).abs() <= 2)),
            "{img:?}"
        );
        let err = V4l2Camera::open(Path::new("/dev/no-such-video"), 1280, 720).unwrap_err();
        assert!(err.to_string().contains("/dev/no-such-video"), "{err}");
    }
}
