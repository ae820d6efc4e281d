//! semnav-viz: PNG pictures of semnav plans.
//!
//! [`render_plan`] draws a scene as the planner sees it (occupied cells from the occupancy grid, the
//! inflated zones of the footprint at buffer 0 and at the largest buffer), the obstacles' outlines with
//! their ids and labels, the goals, the robot's start and every candidate path in its own colour, with a
//! legend to the right; [`save_png`] writes it. The pieces ([`Canvas`], [`Legend`], [`text`]) are public
//! so that other pictures (a run's executed track, say) are built the same way.
//!
//! ```no_run
//! use semnav_core::candidates::plan_from_start;
//! use semnav_core::planner::Planner;
//! use semnav_core::scenario::{parse, ParseOptions};
//! use semnav_viz::{render_plan, save_png, RenderOptions};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let text = std::fs::read_to_string("scenario.yaml")?;
//! let scenario = parse(&text, "scenario.yaml", "scenario", &ParseOptions::default())?;
//! let scene = &scenario.scene;
//! let mut planner = Planner::new(scene);
//! let set = plan_from_start(&mut planner, &scenario);
//! let options = RenderOptions { title: Some(scenario.name.clone()), ..RenderOptions::default() };
//! save_png(&render_plan(scene, &planner, &set, &options)?, "plan.png")?;
//! # Ok(())
//! # }
//! ```

pub mod canvas;
pub mod chart;
pub mod legend;
pub mod plan;
pub mod run;
pub mod style;
pub mod text;

use std::path::{Path, PathBuf};

pub use canvas::{Canvas, PxRect};
pub use chart::{histogram_chart, interval_chart, RateBar};
pub use legend::{Legend, LegendRow, Swatch};
pub use plan::{
    draw_planner_grid, finish_scene, map_legend, plan_legend, render_plan, scene_canvas, RenderOptions,
};
pub use run::{render_run, StageTrace};
pub use style::{candidate_color, Style};

/// Why a picture could not be made or written.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The options (or the world rectangle) make no picture.
    #[error("invalid picture options: {message}")]
    InvalidOptions {
        /// What is wrong.
        message: String,
    },
    /// The picture would be too large.
    #[error("the picture would be {width} x {height} px, more than {max} px on a side")]
    TooLarge {
        /// Width it would have, pixels.
        width: u64,
        /// Height it would have, pixels.
        height: u64,
        /// The largest side allowed, pixels.
        max: u32,
    },
    /// PNG encoding failed.
    #[error("could not encode the picture for {}: {message}", path.display())]
    Encode {
        /// The file it was meant for.
        path: PathBuf,
        /// The encoder's message.
        message: String,
    },
    /// Writing the file failed.
    #[error("could not write {}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

/// Write `pixmap` to `path` as a PNG file.
pub fn save_png(pixmap: &tiny_skia::Pixmap, path: impl AsRef<Path>) -> Result<(), RenderError> {
    let path = path.as_ref();
    let bytes = pixmap.encode_png().map_err(|e| RenderError::Encode {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    std::fs::write(path, bytes).map_err(|source| RenderError::Write {
        path: path.to_path_buf(),
        source,
    })
}
