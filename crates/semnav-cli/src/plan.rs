//! `semnav plan`: the candidates of a scenario's first stage, as a table, JSON and a picture.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;
use clap::Args;
use semnav_core::candidates::{plan_from_start, CandidateSet};
use semnav_core::descriptor::format_length;
use semnav_core::planner::Planner;
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::Scenario;

use crate::terminal::{shown, shown_line};
use crate::BadInput;

/// Arguments of `semnav plan`.
#[derive(Args)]
pub struct PlanArgs {
    /// The scenario file (YAML, see SCENARIO.md).
    scenario: PathBuf,
    /// Print the whole candidate set as JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Also draw the arena, inflated zones, candidates and goals to this PNG file.
    #[arg(long, value_name = "FILE")]
    png: Option<PathBuf>,
    /// Largest grid a scenario may ask for, in cells.
    #[arg(long, default_value_t = ParseOptions::default().max_grid_cells)]
    max_cells: usize,
}

/// Run `semnav plan`.
pub fn run(args: &PlanArgs) -> anyhow::Result<ExitCode> {
    let options = ParseOptions {
        max_grid_cells: args.max_cells,
        ..ParseOptions::default()
    };
    let scenario = scenario::load(&args.scenario, &options).map_err(|e| BadInput(e.into()))?;
    let mut planner = Planner::new(&scenario.scene);
    let set = plan_from_start(&mut planner, &scenario);
    if args.json {
        println!("{}", serde_json::to_string_pretty(&set)?);
    } else {
        print_table(&scenario, &args.scenario, &set);
    }
    if let Some(png) = &args.png {
        let options = semnav_viz::RenderOptions {
            title: Some(scenario.name.clone()),
            ..Default::default()
        };
        let pixmap = semnav_viz::render_plan(&scenario.scene, &planner, &set, &options)?;
        semnav_viz::save_png(&pixmap, png).with_context(|| format!("writing {}", png.display()))?;
        if args.json {
            eprintln!("wrote {}", png.display());
        } else {
            println!("wrote {}", png.display());
        }
    }
    Ok(ExitCode::SUCCESS)
}

fn opt_len(v: Option<f64>) -> String {
    v.map_or_else(|| "-".to_string(), format_length)
}

fn print_table(scenario: &Scenario, file: &std::path::Path, set: &CandidateSet) {
    let scene = &scenario.scene;
    println!(
        "{} ({}): {} goals, {} obstacles, buffers {:?} cells of {}, footprint radius {}",
        shown_line(&scenario.name),
        shown_line(&file.display().to_string()),
        scene.goals.len(),
        scene.obstacles.len(),
        set.settings.buffers_cells,
        format_length(set.resolution_m),
        format_length(set.footprint_radius_m),
    );
    if let Some(stage) = scenario.mission.first() {
        println!("stage 1: {}", shown(stage.instruction.trim()));
    }
    println!();
    println!(
        "{:>3}  {:<8} {:>6} {:>8} {:>5} {:>8} {:>8} {:>9} {:>7}  near path",
        "#", "goal", "buffer", "length", "turns", "min clr", "mean clr", "narrowest", "changed"
    );
    for c in &set.candidates {
        let m = &c.metrics;
        let near: Vec<&str> = m.obstacles_near_path.iter().map(|o| o.id.as_str()).collect();
        println!(
            "{:>3}  {:<8} {:>6} {:>8} {:>5} {:>8} {:>8} {:>9} {:>7}  {}",
            c.index,
            shown_line(&c.goal_id),
            format_length(c.buffer_m),
            format_length(m.length_m),
            m.turns,
            opt_len(m.min_clearance_m),
            opt_len(m.mean_clearance_m),
            opt_len(m.narrowest_passage.map(|p| p.width_m)),
            m.route_changed_by_buffer
                .map_or("-", |b| if b { "yes" } else { "no" }),
            if near.is_empty() {
                "-".to_string()
            } else {
                shown_line(&near.join(", ")).into_owned()
            },
        );
    }
    println!();
    let mut described = std::collections::BTreeSet::new();
    for c in &set.candidates {
        if described.insert(c.goal_id.as_str()) {
            println!("{}", shown(&c.descriptor));
        }
    }
    for u in &set.unplanned {
        println!(
            "goal {} with buffer {} cells: not planned: {}",
            shown_line(&u.goal_id),
            u.buffer_cells,
            shown_line(&u.message)
        );
    }
}
