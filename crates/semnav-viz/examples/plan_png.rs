//! Render the candidate paths of a scenario file: `cargo run -p semnav-viz --example plan_png -- IN.yaml OUT.png`.

use semnav_core::candidates::plan_candidates;
use semnav_core::planner::Planner;
use semnav_core::scenario::{parse, ParseOptions};
use semnav_viz::{render_plan, save_png, RenderOptions};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let (Some(input), Some(output)) = (args.get(1), args.get(2)) else {
        return Err("usage: plan_png SCENARIO.yaml OUT.png".into());
    };
    let text = std::fs::read_to_string(input)?;
    let scenario = parse(&text, input, "scenario", &ParseOptions::default())?;
    let scene = &scenario.scene;
    let mut planner = Planner::new(scene);
    let set = plan_candidates(
        &mut planner,
        scene,
        &scenario.planner,
        scene.robot.pose.position,
        &scene.goals,
    );
    let options = RenderOptions {
        title: Some(scenario.name.clone()),
        ..RenderOptions::default()
    };
    let pixmap = render_plan(scene, &planner, &set, &options)?;
    save_png(&pixmap, output)?;
    println!(
        "{} candidates, {} x {} px, wrote {output}",
        set.candidates.len(),
        pixmap.width(),
        pixmap.height()
    );
    Ok(())
}
