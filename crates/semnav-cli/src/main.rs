//! The `semnav` command: argument parsing and printing only; the work is in the library crates.
//!
//! Exit statuses: 0 done; 1 the mission failed (or the command could not finish: a file it cannot
//! write); 2 bad input (a malformed file, flag, variable or setting, or a model server that refuses
//! the configuration); [`EXIT_FALLBACK`] (3) done, but a fallback decided at least one stage.

mod decide;
mod eval;
mod model;
mod models;
mod movingai;
mod plan;
mod refusal;
mod replay;
mod ros;
mod run;
mod terminal;
mod vision;
mod watch;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Semantic navigation for low-cost robots: A* candidates, a language model's choice, safe execution.
#[derive(Parser)]
#[command(name = "semnav", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Plan the candidate paths of a scenario's first stage and print their metrics.
    Plan(plan::PlanArgs),
    /// Decide one stage of a scenario with a named reasoner (a baseline or a model) and print the choice.
    Decide(Box<decide::DecideArgs>),
    /// Run every query of a Moving AI scenario file and compare with the optimal lengths.
    Movingai(movingai::MovingAiArgs),
    /// Run a whole mission on the simulated Bittle (astar, hybrid or raw mode) and score it against the
    /// scenario's expectations.
    Run(Box<run::RunArgs>),
    /// Print a recorded run (`--record FILE.mcap`) again, stage by stage with its decisions, and draw it.
    Replay(replay::ReplayArgs),
    /// Evaluate reasoners on suites of scenarios, many seeded trials each, and print the paper's tables.
    Eval(Box<eval::EvalArgs>),
    /// Write seeded scenarios of one family (courses, toxic, battery, crowded, sequential).
    Generate(eval::GenerateArgs),
    /// The embedded model's files: list the known ones, fetch one from the Hugging Face Hub.
    #[command(subcommand)]
    Model(model::ModelCommand),
    /// semnav as ROS2 (Humble) nodes, no ROS installation needed: the mission node, a simulated robot.
    #[command(subcommand)]
    Ros(ros::RosCommand),
    /// Draw a synthetic overhead camera frame of a scenario's world (corner tags, robot tag, lighting).
    RenderFrame(vision::RenderFrameArgs),
    /// Read an overhead frame into a scenario: robot pose from its tag, obstacles and goals.
    Perceive(Box<vision::PerceiveArgs>),
}

/// Exit status for bad input (a malformed scenario or map), as for usage errors.
const EXIT_BAD_INPUT: u8 = 2;

/// Exit status when the command did its work but a fallback, not the reasoner, decided a stage (no
/// valid answer came: the server failed, every answer was invalid, a replay log ran out).
pub const EXIT_FALLBACK: u8 = 3;

/// An error caused by the user's input rather than by the program or the system.
#[derive(Debug)]
struct BadInput(anyhow::Error);

impl std::fmt::Display for BadInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&chain_text(&self.0))
    }
}

/// An error and its causes, `: `-separated, leaving out a cause whose words the message already holds
/// (errors here name their cause in their own message, as `file: cause`).
fn chain_text(e: &anyhow::Error) -> String {
    let mut text = e.to_string();
    for cause in e.chain().skip(1) {
        let words = cause.to_string();
        if !text.contains(&words) {
            text.push_str(": ");
            text.push_str(&words);
        }
    }
    text
}

impl std::error::Error for BadInput {}

/// Let a write to a closed pipe end the process by SIGPIPE, as it does other Unix tools (`semnav plan
/// ... | head`): Rust ignores the signal, and `println!` then panics (exit 101).
#[cfg(unix)]
fn die_quietly_on_closed_pipes() {
    // SAFETY: called first in main, before any thread is started; SIG_DFL is a valid disposition
    // for SIGPIPE.
    #[allow(unsafe_code)]
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

#[cfg(not(unix))]
fn die_quietly_on_closed_pipes() {}

fn main() -> ExitCode {
    die_quietly_on_closed_pipes();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Plan(args) => plan::run(&args),
        Command::Decide(args) => decide::run(&args),
        Command::Movingai(args) => movingai::run(&args),
        Command::Run(args) => run::run(&args),
        Command::Replay(args) => replay::run(&args),
        Command::Eval(args) => eval::run(&args),
        Command::Generate(args) => eval::run_generate(&args),
        Command::Model(command) => model::run(&command),
        Command::Ros(command) => ros::run(&command),
        Command::RenderFrame(args) => vision::run_render(&args),
        Command::Perceive(args) => vision::run_perceive(&args),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {}", terminal::shown(&chain_text(&e)));
            if e.downcast_ref::<BadInput>().is_some() {
                ExitCode::from(EXIT_BAD_INPUT)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}
