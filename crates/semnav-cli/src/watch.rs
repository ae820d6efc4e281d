//! Recording and watching a run: the `--record FILE.mcap` and `--live [ADDR]` flags of `semnav run` and
//! `semnav ros run`, which add a recorder and a live view as sinks of the run's events, and `semnav eval
//! --record DIR`, a recording per trial. The live view listens on loopback unless told otherwise (it has
//! no authentication), and needs the build feature `live` (on by default).

use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::Context as _;
use clap::Args;
use semnav_core::scene::Scenario;
use semnav_eval::{TrialLog, TrialLogs};
use semnav_mission::{Event, EventSink};
use semnav_ros::channels::Channels;
use semnav_ros::{McapRecorder, RosConfig};

use crate::terminal::shown_line;
use crate::BadInput;

/// Where `--live` listens when given no address (the Foxglove WebSocket protocol's usual port).
pub const DEFAULT_LIVE_PORT: u16 = 8765;

/// The recording and live view flags.
#[derive(Args)]
pub struct WatchArgs {
    /// Record the run as a ROS2 bag (MCAP) to this file (replaced): the map, candidates, plan, pose,
    /// decisions and keepout layer on the ROS graph's topics, and every event of the run log; `semnav
    /// replay` reads it back, Foxglove and Lichtblick open it.
    #[arg(long, value_name = "FILE.mcap")]
    record: Option<PathBuf>,
    /// Serve the run live over the Foxglove WebSocket protocol on ADDR (PORT or HOST:PORT; default
    /// 127.0.0.1:8765): open ws://ADDR in Foxglove or Lichtblick.
    #[arg(long, value_name = "ADDR", num_args = 0..=1, default_missing_value = "")]
    live: Option<String>,
    /// Let --live listen on an address other than loopback, so other machines can watch (the view has
    /// no authentication: anyone who reaches the port sees the run).
    #[arg(long, requires = "live")]
    live_allow_remote: bool,
    /// With --live, hold a simulated run to this many robot seconds per wall second (0: as fast as it
    /// goes); a ROS graph's run is never held.
    #[arg(long, value_name = "X", default_value_t = 1.0, requires = "live")]
    live_pace: f64,
    /// With --live, wait up to this many seconds for a viewer to subscribe before the run starts.
    #[arg(long, value_name = "SECONDS", default_value_t = 0.0, requires = "live")]
    live_wait_s: f64,
}

/// The sinks the flags ask for.
pub struct Watchers<'s> {
    /// The recorder and the file it writes.
    pub record: Option<(McapRecorder<'s, std::io::BufWriter<std::fs::File>>, PathBuf)>,
    /// The live view.
    pub live: Option<live::View<'s>>,
}

impl WatchArgs {
    /// Start what the flags ask for on the run of `s`, with `config`'s topic names.
    pub fn start<'s>(&self, s: &'s Scenario, config: &RosConfig) -> anyhow::Result<Watchers<'s>> {
        let live = match &self.live {
            Some(addr) => Some(self.live_view(addr, s, config)?),
            None => None,
        };
        let record = match &self.record {
            Some(path) => Some((McapRecorder::create(path, s, config)?, path.clone())),
            None => None,
        };
        Ok(Watchers { record, live })
    }

    fn live_view<'s>(
        &self,
        addr: &str,
        s: &'s Scenario,
        config: &RosConfig,
    ) -> anyhow::Result<live::View<'s>> {
        let addr = live_addr(addr)?;
        if !addr.ip().is_loopback() && !self.live_allow_remote {
            return Err(BadInput(anyhow::anyhow!(
                "--live {addr} is not a loopback address: add --live-allow-remote to let other machines watch"
            ))
            .into());
        }
        for (flag, value) in [
            ("--live-pace", self.live_pace),
            ("--live-wait-s", self.live_wait_s),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(BadInput(anyhow::anyhow!("{flag} must be 0 or more, not {value}")).into());
            }
        }
        live::start(addr, s, config, self.live_pace, self.live_wait_s)
    }
}

impl Watchers<'_> {
    /// Finish the recording (its file is complete) and stop the live view; the lines to print.
    pub fn finish(self) -> anyhow::Result<Vec<String>> {
        let mut lines = Vec::new();
        if let Some((recorder, path)) = self.record {
            recorder.finish()?;
            lines.push(format!("recording: {}", shown_line(&path.display().to_string())));
        }
        if let Some(view) = self.live {
            live::stop(view);
        }
        Ok(lines)
    }
}

/// `semnav eval --record DIR`: each trial recorded to a file of its own in a directory.
pub struct TrialRecordings {
    dir: PathBuf,
    /// The default topics' channels and frame.
    channels: Channels,
    frame_id: String,
    /// The size of the largest recording so far, bytes: the next ones' buffers start that large.
    largest: AtomicUsize,
}

impl TrialRecordings {
    /// Recordings in `dir` (created), with the default topic names.
    pub fn new(dir: &std::path::Path) -> anyhow::Result<TrialRecordings> {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        let config = RosConfig::default();
        Ok(TrialRecordings {
            dir: dir.to_path_buf(),
            channels: Channels::new(&config),
            frame_id: config.frame_id,
            largest: AtomicUsize::new(0),
        })
    }
}

/// One trial's recording, kept in memory until the trial ends (a trial is short, and one write of the
/// whole file is cheaper than a buffered file that the MCAP writer seeks in), then written to `path`.
/// Its buffer starts as large as the largest recording so far (`largest`), so it is seldom grown, and
/// the allocator gives each job the memory its last trial freed, still in that core's caches.
struct TrialRecording<'s> {
    recorder: McapRecorder<'s, std::io::Cursor<Vec<u8>>>,
    path: PathBuf,
    largest: &'s AtomicUsize,
}

impl EventSink for TrialRecording<'_> {
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
        self.recorder.event(event)
    }
}

impl TrialLog for TrialRecording<'_> {
    fn close(self: Box<Self>) -> std::io::Result<()> {
        let bytes = self
            .recorder
            .finish()
            .map_err(std::io::Error::other)?
            .into_inner();
        self.largest.fetch_max(bytes.len(), Ordering::Relaxed);
        std::fs::write(&self.path, &bytes)
            .map_err(|e| std::io::Error::new(e.kind(), format!("{}: {e}", self.path.display())))
    }
}

impl TrialLogs for TrialRecordings {
    fn open<'a>(
        &'a self,
        suite: &str,
        scenario: &'a Scenario,
        contender: &str,
        trial: usize,
    ) -> std::io::Result<Box<dyn TrialLog + 'a>> {
        let name: String = format!("{suite}-{}-{contender}-{trial:03}.mcap", scenario.name)
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || "._-".contains(c) {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        let buffer = Vec::with_capacity(self.largest.load(Ordering::Relaxed));
        let recorder = McapRecorder::sharing(
            std::io::Cursor::new(buffer),
            scenario,
            &self.channels,
            &self.frame_id,
        )
        .map_err(std::io::Error::other)?;
        Ok(Box::new(TrialRecording {
            recorder,
            path: self.dir.join(name),
            largest: &self.largest,
        }))
    }
}

/// `PORT`, `HOST:PORT`, or empty (the default) as a socket address.
fn live_addr(text: &str) -> anyhow::Result<SocketAddr> {
    let text = text.trim();
    if text.is_empty() {
        return Ok(SocketAddr::new(
            IpAddr::V4(Ipv4Addr::LOCALHOST),
            DEFAULT_LIVE_PORT,
        ));
    }
    if let Ok(port) = text.parse::<u16>() {
        return Ok(SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), port));
    }
    if let Some(port) = text
        .strip_prefix("localhost:")
        .and_then(|p| p.parse::<u16>().ok())
    {
        return Ok(SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), port));
    }
    text.parse::<SocketAddr>().map_err(|_| {
        BadInput(anyhow::anyhow!(
            "--live {}: not PORT or HOST:PORT (an IP address, or localhost)",
            shown_line(text)
        ))
        .into()
    })
}

#[cfg(feature = "live")]
mod live {
    use std::net::SocketAddr;
    use std::time::Duration;

    use semnav_core::scene::Scenario;
    use semnav_ros::live::{LiveOptions, LiveView};
    use semnav_ros::RosConfig;

    pub type View<'s> = LiveView<'s>;

    pub fn start<'s>(
        addr: SocketAddr,
        s: &'s Scenario,
        config: &RosConfig,
        pace: f64,
        wait_s: f64,
    ) -> anyhow::Result<View<'s>> {
        let options = LiveOptions {
            pace: (pace > 0.0).then_some(pace),
        };
        let view = LiveView::start(addr, s, config, options)?;
        eprintln!(
            "live view on ws://{} (open it in Foxglove or Lichtblick)",
            view.addr()
        );
        if wait_s > 0.0 {
            eprintln!("waiting up to {wait_s} s for a viewer");
            if !view.wait_for_viewer(Duration::from_secs_f64(wait_s)) {
                eprintln!("no viewer subscribed within {wait_s} s; running");
            }
        }
        Ok(view)
    }

    pub fn stop(view: View<'_>) {
        view.stop();
    }
}

#[cfg(not(feature = "live"))]
mod live {
    use std::net::SocketAddr;

    use semnav_core::scene::Scenario;
    use semnav_mission::{Event, EventSink};
    use semnav_ros::RosConfig;

    use crate::BadInput;

    /// No live view in this build.
    pub struct View<'s>(std::marker::PhantomData<&'s ()>);

    impl EventSink for View<'_> {
        fn event(&mut self, _event: &Event<'_>) -> std::io::Result<()> {
            Ok(())
        }
    }

    pub fn start<'s>(
        addr: SocketAddr,
        _s: &'s Scenario,
        _config: &RosConfig,
        _pace: f64,
        _wait_s: f64,
    ) -> anyhow::Result<View<'s>> {
        Err(BadInput(anyhow::anyhow!(
            "--live {addr}: this semnav was built without the feature `live`: cargo build --release -p semnav --features live"
        ))
        .into())
    }

    pub fn stop(_view: View<'_>) {}
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn live_addresses_default_to_loopback() {
        let loopback = |port| SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), port);
        assert_eq!(live_addr("").ok(), Some(loopback(DEFAULT_LIVE_PORT)));
        assert_eq!(live_addr("9000").ok(), Some(loopback(9000)));
        assert_eq!(live_addr("localhost:9001").ok(), Some(loopback(9001)));
        assert_eq!(live_addr("0.0.0.0:9002").ok().map(|a| a.port()), Some(9002));
        assert!(live_addr("[::1]:9003").is_ok_and(|a| a.ip().is_loopback()));
        assert!(live_addr("example:80").is_err());
        assert!(live_addr("99999").is_err());
    }
}
