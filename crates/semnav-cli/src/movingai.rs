//! `semnav movingai`: run a Moving AI benchmark scenario file and compare with the optimal lengths.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use semnav_core::movingai::{load_map, load_scen, run_queries, tolerance};

use crate::BadInput;

/// Arguments of `semnav movingai`.
#[derive(Args)]
pub struct MovingAiArgs {
    /// The map (`.map`).
    map: PathBuf,
    /// Its scenario file (`.map.scen`).
    scen: PathBuf,
    /// Print per-query lengths, expansions and times as JSON.
    #[arg(long)]
    json: bool,
    /// Largest map, in cells (width x height), that may be loaded.
    #[arg(long, default_value_t = semnav_core::limits::MAX_GRID_CELLS)]
    max_cells: usize,
}

/// Run `semnav movingai`; exit status 1 if any query's length is off the optimal one.
pub fn run(args: &MovingAiArgs) -> anyhow::Result<ExitCode> {
    let grid = load_map(&args.map, args.max_cells).map_err(|e| BadInput(e.into()))?;
    let queries = load_scen(&args.scen, &grid).map_err(|e| BadInput(e.into()))?;
    let results = run_queries(&grid, &queries);
    let mismatches: Vec<_> = results.iter().filter(|r| !r.matches).collect();
    let mut times: Vec<f64> = results.iter().map(|r| r.time_s).collect();
    times.sort_by(f64::total_cmp);
    let median_s = times.get(times.len() / 2).copied().unwrap_or(0.0);
    let total_expansions: usize = results.iter().map(|r| r.expansions).sum();
    if args.json {
        let doc = serde_json::json!({
            "map": args.map.display().to_string(),
            "queries": results.len(),
            "mismatches": mismatches.len(),
            "median_time_s": median_s,
            "total_expansions": total_expansions,
            "results": results,
        });
        println!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        println!(
            "{}: {} x {}, {} queries: {} off the optimal length (tolerance 1e-4 + 5e-6 x optimal), median {:.1} us per query, {:.0} expansions per query",
            args.map.display(),
            grid.width(),
            grid.height(),
            results.len(),
            mismatches.len(),
            median_s * 1e6,
            total_expansions as f64 / results.len().max(1) as f64,
        );
        for r in mismatches.iter().take(10) {
            let found = r
                .length
                .map_or_else(|| "no path".to_string(), |l| format!("{l:.6}"));
            println!(
                "  query {}: optimal {:.6}, found {found} (tolerance {:.2e})",
                r.query,
                r.optimal_length,
                tolerance(r.optimal_length)
            );
        }
        if mismatches.len() > 10 {
            println!("  ... and {} more", mismatches.len() - 10);
        }
    }
    Ok(if mismatches.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
