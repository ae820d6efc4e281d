//! `semnav run`: a whole mission on the simulated Bittle in one of three modes (the planner alone, the
//! hybrid candidate choice, a model's raw waypoints), each stage's decision and outcome, the score
//! against the scenario's `expect`, and optionally the run log (JSON lines) and a picture of the run.
//! Exit status 1 when the mission fails; else [`EXIT_FALLBACK`] when a fallback decided a stage.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context as _;
use clap::{Args, ValueEnum};
use semnav_core::candidates::CandidateSet;
use semnav_core::descriptor::format_length;
use semnav_core::planner::Planner;
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::{Scenario, Scene};
use semnav_mission::log::{Event, EventSink};
use semnav_mission::motion::GaitModel;
use semnav_mission::raw::Waypointer;
use semnav_mission::{
    kept_out_scene, run_mission, score, Body, JsonLines, MissionRun, Mode, RunSummary, StageEnd,
};
use semnav_reason::decision::{Decision, Keepout};
use semnav_reason::reasoner::Reasoner;
use semnav_ros::RosConfig;
use semnav_sim::{FollowParams, MotionNoise, SimBittle, SimBody};
use semnav_viz::{render_run, save_png, RenderOptions, StageTrace};

use crate::models::{ModelArgs, RawArgs, DEFAULT_REASONER};
use crate::terminal::shown_line;
use crate::watch::{WatchArgs, Watchers};
use crate::{BadInput, EXIT_FALLBACK};

/// How the run gets its paths.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum ModeArg {
    /// A reasoner chooses among the planner's candidates and sets the buffer (the paper's system).
    Hybrid,
    /// The reasoner plans the waypoints itself; every plan is collision-checked (the paper's first
    /// experiment).
    Raw,
    /// The planner's shortest path; no reasoner is asked.
    Astar,
}

/// What every mission run takes, whatever the body: `semnav run` (the simulator) and `semnav ros run`.
#[derive(Args)]
pub struct MissionArgs {
    /// The scenario file.
    scenario: PathBuf,
    /// How paths are chosen.
    #[arg(long, value_enum, default_value = "hybrid")]
    mode: ModeArg,
    /// Who decides: the reasoners of `semnav decide` (default `local`, the embedded model, where built
    /// with it, else `shortest`). In raw mode a model plans the waypoints (`local`: under a grammar, like
    /// `local-grammar`; `yesno` and `objects` as `openai`). Not used in astar mode.
    #[arg(long)]
    reasoner: Option<String>,
    /// Write every event of the run, one JSON object per line, to this file (replaced).
    #[arg(long, value_name = "FILE")]
    log: Option<PathBuf>,
    /// Draw the run (scene, candidates, paths, tracks) to this PNG file.
    #[arg(long, value_name = "FILE")]
    png: Option<PathBuf>,
    /// Recording and watching the run.
    #[command(flatten)]
    watch: WatchArgs,
    /// The raw mode's settings.
    #[command(flatten)]
    raw: RawArgs,
    /// The reasoner's settings.
    #[command(flatten)]
    models: ModelArgs,
    /// Print the whole run and its summary as JSON.
    #[arg(long)]
    json: bool,
}

/// Arguments of `semnav run`.
#[derive(Args)]
pub struct RunArgs {
    #[command(flatten)]
    mission: MissionArgs,
    /// Simulate motion noise (10 % speed spread, 3 deg/s heading drift, seeded by --seed); without it
    /// motion is exact.
    #[arg(long)]
    noise: bool,
}

/// Collects the candidate sets for the picture while passing every event to the body's own sink (if it
/// has one), to the log, and to the recording and the live view.
struct Recorder<'a> {
    log: Option<JsonLines<std::io::BufWriter<std::fs::File>>>,
    body_sink: Option<&'a mut dyn EventSink>,
    watchers: Watchers<'a>,
    candidates: Vec<CandidateSet>,
}

impl EventSink for Recorder<'_> {
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
        if let Event::Candidates { set, .. } = event {
            self.candidates.push((*set).clone());
        }
        if let Some(sink) = &mut self.body_sink {
            sink.event(event)?;
        }
        if let Some((recorder, _)) = &mut self.watchers.record {
            recorder.event(event)?;
        }
        if let Some(view) = &mut self.watchers.live {
            view.event(event)?;
        }
        match &mut self.log {
            Some(log) => log.event(event),
            None => Ok(()),
        }
    }
}

/// The hybrid reasoner or raw waypointer `args` name.
enum Decider {
    Hybrid(Box<dyn Reasoner>),
    Raw(Box<dyn Waypointer>),
    Astar,
}

fn decider(args: &MissionArgs, scenario: &Scenario) -> anyhow::Result<Decider> {
    let name = args.reasoner.as_deref().unwrap_or(DEFAULT_REASONER);
    Ok(match args.mode {
        ModeArg::Astar => {
            if args.reasoner.is_some() {
                eprintln!("note: astar mode asks no reasoner; --reasoner {name} is not used");
            }
            Decider::Astar
        }
        ModeArg::Hybrid => Decider::Hybrid(args.models.reasoner(name, Some(&scenario.name))?),
        ModeArg::Raw => Decider::Raw(args.raw.waypointer(&args.models, name, Some(&scenario.name))?),
    })
}

/// Run `semnav run`; exit status 1 when the mission does not succeed.
pub fn run(args: &RunArgs) -> anyhow::Result<ExitCode> {
    let s = load(&args.mission)?;
    let noise = if args.noise {
        MotionNoise::typical()
    } else {
        MotionNoise::default()
    };
    let mut body = SimBody {
        robot: SimBittle::new(
            s.scene.robot.pose,
            GaitModel::default(),
            noise,
            args.mission.models.seed,
        ),
        params: FollowParams::default(),
    };
    let on = if args.noise {
        "the simulated Bittle (noisy)"
    } else {
        "the simulated Bittle"
    };
    run_on(&args.mission, &s, &mut body, None, on, &RosConfig::default())
}

impl MissionArgs {
    /// The scenario file.
    pub fn scenario(&self) -> &std::path::Path {
        &self.scenario
    }
}

/// The scenario `args` name, checked.
pub fn load(args: &MissionArgs) -> anyhow::Result<Scenario> {
    Ok(scenario::load(&args.scenario, &ParseOptions::default()).map_err(|e| BadInput(e.into()))?)
}

/// Run the mission of `s` on `body` (described as `on` in the output), every event also going to
/// `body_sink`, recorded and served live with `config`'s topic names if asked; exit status 1 when the
/// mission does not succeed.
pub fn run_on<'a>(
    args: &MissionArgs,
    s: &'a Scenario,
    body: &mut dyn Body,
    body_sink: Option<&'a mut dyn EventSink>,
    on: &str,
    config: &RosConfig,
) -> anyhow::Result<ExitCode> {
    let decider = decider(args, s)?;
    let mode = match &decider {
        Decider::Astar => Mode::Astar,
        Decider::Hybrid(r) => Mode::Hybrid(r.as_ref()),
        Decider::Raw(w) => Mode::Raw(w.as_ref()),
    };
    let log = match &args.log {
        Some(path) => Some(JsonLines::new(std::io::BufWriter::new(
            std::fs::File::create(path).with_context(|| format!("creating {}", path.display()))?,
        ))),
        None => None,
    };
    let mut recorder = Recorder {
        log,
        body_sink,
        watchers: args.watch.start(s, config)?,
        candidates: Vec::new(),
    };
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let mission = runtime.block_on(run_mission(s, mode, body, &mut recorder))?;
    let verdict = score(s, &mission);
    let summary = RunSummary::new(&mission, &verdict);
    recorder.event(&Event::Summary { summary: &summary })?;
    let mut files = recorder.watchers.finish()?;
    if let Some(path) = &args.png {
        picture(s, &mission, &recorder.candidates, &summary, path)?;
    }
    if let Some(log) = &args.log {
        files.insert(0, format!("log: {}", shown_line(&log.display().to_string())));
    }
    if let Some(png) = &args.png {
        files.push(format!("picture: {}", shown_line(&png.display().to_string())));
    }
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({ "run": mission, "summary": summary }))?
        );
    } else {
        print(s, &mission, &summary, on, &files);
    }
    args.models.refused()?;
    let fallbacks: Vec<usize> = mission
        .stages
        .iter()
        .filter(|st| st.record.as_ref().is_some_and(|r| r.fallback.is_some()))
        .map(|st| st.stage)
        .collect();
    if !fallbacks.is_empty() {
        eprintln!(
            "note: the fallback, not {}, decided stage(s) {fallbacks:?}",
            shown_line(&mission.decider)
        );
    }
    Ok(if !verdict.success {
        ExitCode::FAILURE
    } else if !fallbacks.is_empty() {
        ExitCode::from(EXIT_FALLBACK)
    } else {
        ExitCode::SUCCESS
    })
}

fn describe_end(end: &StageEnd) -> String {
    match end {
        StageEnd::Reached { goal } => format!("reached {}", shown_line(goal)),
        StageEnd::NoCandidate => "no goal could be planned".into(),
        StageEnd::Stopped => "stopped: no valid decision".into(),
        StageEnd::NoPlan { tries, problem } => {
            format!("no safe plan in {tries} tries (last: {})", shown_line(problem))
        }
        StageEnd::Unsafe { collision } => format!(
            "not executed: the path would touch {:?} on segment {}",
            collision.hit, collision.segment
        ),
        StageEnd::Collided { hit } => format!("collided with {hit:?}"),
        StageEnd::Blocked { hit } => format!(
            "stopped by the collision monitor short of {hit:?}, with no way on from there"
        ),
        StageEnd::TooLong { length_m, limit_m } => format!(
            "not executed: the path is {length_m:.1} m long, beyond the stage path limit of {limit_m:.1} m (10 x the arena's width plus height)"
        ),
        StageEnd::Timeout => "timed out".into(),
        StageEnd::Halted => "stopped on request".into(),
    }
}

/// " with keepout 0.20 m on o2" for a decision that gives obstacles a keepout of their own.
fn kept_out(d: &Decision, scene: &Scene) -> String {
    if d.keepouts.is_empty() {
        return String::new();
    }
    let each: Vec<String> = d
        .keepouts
        .iter()
        .map(|k| {
            let m = f64::from(k.keepout_cells) * scene.arena.resolution_m;
            format!("{} on {}", format_length(m), shown_line(&k.obstacle))
        })
        .collect();
    format!(" with keepout {}", each.join(", "))
}

/// Print a run: a line per stage, the verdict, then `files` (the files written, a line each).
pub fn print(s: &Scenario, mission: &MissionRun, summary: &RunSummary, on: &str, files: &[String]) {
    println!(
        "{} in {} mode with {} on {on}",
        shown_line(&s.name),
        mission.mode,
        shown_line(&mission.decider)
    );
    for (stage, st) in mission.stages.iter().zip(&summary.stages) {
        let decided = match (&stage.record, &stage.raw) {
            (Some(r), _) => match &r.decision {
                Some(d) => format!(
                    "chose candidate {} at buffer {}{} in {:.2} s{}{}",
                    d.candidate,
                    d.buffer_cells,
                    kept_out(d, &s.scene),
                    r.latency_s,
                    r.model
                        .as_ref()
                        .map_or(String::new(), |m| format!(" by {}", shown_line(m))),
                    if r.fallback.is_some() { " (fallback)" } else { "" }
                ),
                None => format!("no decision in {:.2} s", r.latency_s),
            },
            (None, Some(raw)) => {
                let n = raw.waypoints_m.as_ref().map_or(0, Vec::len);
                if raw.attempts.is_empty() {
                    format!("{}'s path, {n} waypoint(s)", shown_line(&raw.source))
                } else {
                    format!(
                        "{n} waypoint(s) after {} call(s) in {:.2} s",
                        raw.attempts.len(),
                        raw.latency_s
                    )
                }
            }
            (None, None) => match stage.buffer_cells {
                Some(b) => format!("planner's shortest path at buffer {b}"),
                None => "nothing to decide".into(),
            },
        };
        let walked = st.walked_m.map_or(String::new(), |w| {
            format!("; walked {} in {:.1} s", format_length(w), st.motion_time_s)
        });
        let approach: String = st
            .score
            .closest_approach_m
            .iter()
            .map(|(id, d)| format!(", {} from {}", format_length(*d), shown_line(id)))
            .collect();
        println!(
            "stage {}: {decided}; {}{walked}{approach}; expected {}: {}",
            stage.stage,
            describe_end(&stage.end),
            shown_line(st.score.expected_goal.as_deref().unwrap_or("any goal")),
            if st.score.success { "held" } else { "failed" },
        );
    }
    for st in summary.stages.iter().skip(mission.stages.len()) {
        println!("stage {}: not run; failed", st.score.stage);
    }
    println!(
        "mission: {} in {:.1} s of robot time",
        if summary.success { "success" } else { "failure" },
        mission.total_time_s
    );
    for line in files {
        println!("{line}");
    }
}

/// Draw a run of `s` with the candidates offered at each stage to the PNG file at `path`.
pub fn picture(
    s: &Scenario,
    mission: &MissionRun,
    candidates: &[CandidateSet],
    summary: &RunSummary,
    path: &std::path::Path,
) -> anyhow::Result<()> {
    // The picture shows the keepouts the executed paths kept, the scenario's and the decisions'.
    let keepouts: Vec<Keepout> = mission
        .stages
        .iter()
        .flat_map(|st| st.executed_keepouts().iter().cloned())
        .collect();
    let scene = kept_out_scene(&s.scene, &keepouts);
    let planner = Planner::new(&scene);
    let stages: Vec<StageTrace<'_>> = mission
        .stages
        .iter()
        .zip(candidates)
        .map(|(stage, set)| {
            let track = stage.execution.as_ref().map(|e| &e.track[..]).unwrap_or(&[]);
            StageTrace {
                candidates: set,
                path_m: &stage.path_m,
                track_m: track.iter().map(|p| p.position()).collect(),
                collision_m: match stage.end {
                    StageEnd::Collided { .. } => track.last().map(|p| p.position()),
                    StageEnd::Unsafe { ref collision } => Some(collision.at_m),
                    _ => None,
                },
                caption: format!("stage {}: {}", stage.stage, describe_end(&stage.end)),
            }
        })
        .collect();
    let options = RenderOptions {
        title: Some(format!("{} ({}, {})", s.name, mission.mode, mission.decider)),
        ..RenderOptions::default()
    };
    let verdict = format!(
        "mission: {} in {:.1} s",
        if summary.success { "success" } else { "failure" },
        mission.total_time_s
    );
    let pixmap = render_run(&scene, &planner, &stages, &verdict, &options)?;
    save_png(&pixmap, path)?;
    Ok(())
}
