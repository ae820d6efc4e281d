//! `semnav render-frame` (a synthetic overhead frame of a scenario) and `semnav perceive` (a frame to
//! the world part of a scenario): thin wrappers over `semnav-vision`, and the vision set-up they share
//! with `semnav ros camera`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;
use clap::Args;
use semnav_core::scenario::{self, ParseOptions};
use semnav_vision::camera::Intrinsics;
use semnav_vision::frames::read_image;
use semnav_vision::merge::scenario_of;
use semnav_vision::render::{render, Light, RenderOptions};
use semnav_vision::{Perceiver, VisionConfig, VisionError};

use crate::terminal::shown_line;
use crate::BadInput;

/// The synthetic camera's focal length, pixels.
const FOCAL_PX: f64 = 850.0;

/// Arguments of `semnav render-frame`.
#[derive(Args)]
pub struct RenderFrameArgs {
    /// The scenario file whose world is drawn.
    scenario: PathBuf,
    /// The PNG file to write.
    #[arg(short, long, value_name = "FRAME")]
    output: PathBuf,
    /// Lighting: clean, real (a gradient, vignetting, blur and noise) or hard (stronger, with a shadow).
    #[arg(long, default_value = "real", value_parser = parse_light)]
    light: Light,
    /// Seed of the camera's small offsets, the lighting and the noise.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Focal length, pixels.
    #[arg(long, default_value_t = FOCAL_PX)]
    focal_px: f64,
}

fn parse_light(s: &str) -> Result<Light, String> {
    Light::from_name(s).ok_or_else(|| format!("unknown lighting '{s}': clean, real or hard"))
}

/// Run `semnav render-frame`.
pub fn run_render(args: &RenderFrameArgs) -> anyhow::Result<ExitCode> {
    let scenario =
        scenario::load(&args.scenario, &ParseOptions::default()).map_err(|e| BadInput(e.into()))?;
    let config = VisionConfig::for_arena(scenario.scene.arena.size_m);
    let options = RenderOptions {
        light: args.light,
        seed: args.seed,
        focal_px: args.focal_px,
        ..RenderOptions::default()
    };
    let frame = render(&scenario.scene, &config, &options);
    frame
        .image
        .save(&args.output)
        .with_context(|| format!("writing {}", args.output.display()))?;
    println!(
        "{}: {}x{} frame, {} light, seed {}, camera {:.2} m up",
        shown_line(&scenario.name),
        options.width_px,
        options.height_px,
        args.light.name(),
        args.seed,
        frame.camera.center_m[2]
    );
    println!("wrote {}", args.output.display());
    Ok(ExitCode::SUCCESS)
}

/// Arguments of `semnav perceive`.
#[derive(Args)]
pub struct PerceiveArgs {
    /// The frame (PNG or JPEG).
    frame: PathBuf,
    /// The scenario file to write.
    #[arg(short, long, value_name = "SCENE")]
    output: PathBuf,
    /// A scenario whose mission, context, planner settings and footprint are kept; its goals' and
    /// obstacles' ids and labels carry over to what is seen at the same place. Without it the file gets
    /// a one-stage "go to the nearest goal" mission.
    #[arg(long, value_name = "SCENARIO")]
    scenario: Option<PathBuf>,
    #[command(flatten)]
    setup: VisionSetupArgs,
    /// Print what was seen as JSON.
    #[arg(long)]
    json: bool,
}

/// How frames are read: the vision set-up file and the camera's intrinsics.
#[derive(Args)]
pub struct VisionSetupArgs {
    /// The vision set-up (YAML: arena_m, corner_tags, robot, intrinsics, apriltag, segment); defaults
    /// match `render-frame`.
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Focal length, pixels (principal point at the image centre), used to read the robot's tag on its
    /// own height's plane. Ignored when the config gives intrinsics.
    #[arg(long, default_value_t = FOCAL_PX)]
    focal_px: f64,
    /// Read the robot's tag through the floor homography (no intrinsics): centimetres off for a raised tag.
    #[arg(long)]
    no_intrinsics: bool,
}

impl VisionSetupArgs {
    /// The perceiver for frames of `frame_px` (width, height) of an arena of `arena_m` (used when no
    /// config file is given). A bad set-up is the user's input error.
    pub fn perceiver(&self, arena_m: [f64; 2], frame_px: (u32, u32)) -> anyhow::Result<Perceiver> {
        let mut config = match &self.config {
            Some(path) => {
                let text =
                    std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
                serde_norway::from_str::<VisionConfig>(&text)
                    .map_err(|e| BadInput(anyhow::anyhow!("{}: {e}", path.display())))?
            }
            None => VisionConfig::for_arena(arena_m),
        };
        if self.no_intrinsics {
            config.intrinsics = None;
        } else if config.intrinsics.is_none() {
            config.intrinsics = Some(Intrinsics::centred(self.focal_px, frame_px.0, frame_px.1));
        }
        Perceiver::new(config).map_err(|e| match e {
            VisionError::Config(_) => anyhow::Error::new(BadInput(e.into())),
            other => other.into(),
        })
    }
}

/// Run `semnav perceive`.
pub fn run_perceive(args: &PerceiveArgs) -> anyhow::Result<ExitCode> {
    let base = args
        .scenario
        .as_ref()
        .map(|p| scenario::load(p, &ParseOptions::default()))
        .transpose()
        .map_err(|e| BadInput(e.into()))?;
    let image = read_image(&args.frame).map_err(|e| BadInput(e.into()))?;
    let arena_m = base.as_ref().map_or([1.0, 1.0], |b| b.scene.arena.size_m);
    let mut perceiver = args.setup.perceiver(arena_m, image.dimensions())?;
    let seen = perceiver.perceive(&image).map_err(|e| {
        let bad_input = matches!(e, VisionError::FrameTooSmall { .. });
        let e = anyhow::Error::new(e).context(format!("perceiving {}", args.frame.display()));
        if bad_input {
            BadInput(e).into()
        } else {
            e
        }
    })?;
    let name = args
        .output
        .file_stem()
        .map_or_else(|| "perceived".to_string(), |s| s.to_string_lossy().into_owned());
    let scenario = scenario_of(&seen.scene, base.as_ref(), &name);
    let text = scenario::to_yaml(&scenario)?;
    // The file must read back: a base mission may name a goal that was not seen.
    scenario::parse(
        &text,
        &args.output.display().to_string(),
        &name,
        &ParseOptions::default(),
    )
    .map_err(|e| anyhow::anyhow!("the perceived scenario is not valid: {e}"))?;
    std::fs::write(&args.output, text).with_context(|| format!("writing {}", args.output.display()))?;
    let pose = seen.robot.pose;
    if args.json {
        let obstacles: Vec<_> = seen
            .scene
            .obstacles
            .iter()
            .zip(&seen.obstacles)
            .map(|(o, d)| {
                serde_json::json!({
                    "id": scenario.scene.obstacles.iter().find(|s| s.shape == o.shape).map_or(o.id.clone(), |s| s.id.clone()),
                    "kind": o.shape.kind(),
                    "centroid_m": [d.centroid_m.x, d.centroid_m.y],
                    "area_m2": d.outline.area_m2,
                    "length_m": d.outline.length_m,
                    "width_m": d.outline.width_m,
                    "aspect": d.outline.aspect,
                })
            })
            .collect();
        let goals: Vec<_> = scenario
            .scene
            .goals
            .iter()
            .map(|g| serde_json::json!({"id": g.id, "position_m": [g.position.x, g.position.y]}))
            .collect();
        let out = serde_json::json!({
            "frame": args.frame.display().to_string(),
            "output": args.output.display().to_string(),
            "tags": seen.tags.iter().map(|t| t.id).collect::<Vec<_>>(),
            "reprojection_rms_px": seen.calibration.reprojection_rms_px,
            "reprojection_max_px": seen.calibration.reprojection_max_px,
            "robot": {"pose": [pose.position.x, pose.position.y, pose.heading_rad], "height_corrected": seen.robot.height_corrected},
            "obstacles": obstacles,
            "goals": goals,
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        println!(
            "{}: {} tags, floor reprojection error {:.2} px rms ({:.2} max)",
            shown_line(&args.frame.display().to_string()),
            seen.tags.len(),
            seen.calibration.reprojection_rms_px,
            seen.calibration.reprojection_max_px
        );
        println!(
            "robot at ({:.3}, {:.3}) m, heading {:.1} deg{}",
            pose.position.x,
            pose.position.y,
            pose.heading_rad.to_degrees(),
            if seen.robot.height_corrected {
                ""
            } else {
                " (tag read on the floor plane: no intrinsics)"
            }
        );
        for (o, d) in scenario.scene.obstacles.iter().zip(&seen.obstacles) {
            println!(
                "obstacle {}: {} at ({:.3}, {:.3}), {} x {} cm, aspect {:.1}",
                shown_line(&o.id),
                o.shape.kind(),
                d.centroid_m.x,
                d.centroid_m.y,
                format_cm(d.outline.length_m),
                format_cm(d.outline.width_m),
                d.outline.aspect
            );
        }
        for g in &scenario.scene.goals {
            println!(
                "goal {} at ({:.3}, {:.3})",
                shown_line(&g.id),
                g.position.x,
                g.position.y
            );
        }
        println!("wrote {}", args.output.display());
    }
    Ok(ExitCode::SUCCESS)
}

fn format_cm(m: f64) -> String {
    format!("{:.1}", m * 100.0)
}
