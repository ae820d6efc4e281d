//! The median wall time of a few runs, for the summaries the benches print after criterion's report
//! (shared by the planner and the perception benches).

use std::time::{Duration, Instant};

/// The median of `runs` timed calls of `f`.
pub fn median_of<F: FnMut()>(runs: usize, mut f: F) -> Duration {
    let mut times: Vec<Duration> = (0..runs)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed()
        })
        .collect();
    times.sort();
    times[runs / 2]
}
