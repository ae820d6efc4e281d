//! The live view: a run's channels served over the Foxglove WebSocket protocol (the `foxglove` crate's
//! server), so Foxglove or Lichtblick opened on `ws://ADDR` shows the map, the candidates, the plan, the
//! pose and each decision as the run goes. The messages are the recording's ([`Encoder`]), in CDR with
//! `ros2msg` schemas. A viewer that subscribes late gets each channel's latest message (the graph's
//! topics are latched). A simulated run can be paced to robot time, else it is over before a viewer sees
//! it.

use std::collections::{HashMap, HashSet};
use std::net::SocketAddr;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use foxglove::websocket::{ChannelView, Client, ServerListener};
use foxglove::{
    ChannelId, Context, PartialMetadata, RawChannel, Schema, WebSocketServer, WebSocketServerHandle,
};
use semnav_core::scene::Scenario;
use semnav_mission::{Event, EventSink};

use crate::channels::{scenario_message, Encoded, Encoder, MESSAGE_ENCODING, SCHEMA_ENCODING};
use crate::config::RosConfig;

/// The live view could not start.
#[derive(Debug, thiserror::Error)]
pub enum LiveError {
    /// The server could not listen there.
    #[error("serving the live view on {addr}: {message}")]
    Serve {
        /// Where.
        addr: SocketAddr,
        /// Why not.
        message: String,
    },
    /// A channel could not be made.
    #[error("the live view's channel {topic}: {message}")]
    Channel {
        /// Its topic.
        topic: String,
        /// Why not.
        message: String,
    },
    /// A message could not be encoded.
    #[error(transparent)]
    Cdr(#[from] crate::channels::CdrError),
}

/// How the view goes with the run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiveOptions {
    /// Robot seconds per wall second the run is held to (`None`: as fast as it goes). A run whose
    /// robot time is the wall clock's (a ROS graph) is never held.
    pub pace: Option<f64>,
}

/// Which channels were subscribed to since the sink last looked.
#[derive(Default)]
struct Subscriptions {
    pending: Mutex<HashSet<ChannelId>>,
    ever: Mutex<usize>,
}

impl ServerListener for Subscriptions {
    fn on_subscribe(&self, _client: Client, channel: ChannelView) {
        lock(&self.pending).insert(channel.id());
        *lock(&self.ever) += 1;
    }
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Serves a run's events as they come.
pub struct LiveView<'s> {
    encoder: Encoder<'s>,
    /// The Foxglove channels, by [`crate::channels::Channels::slot`].
    raw: Vec<Arc<RawChannel>>,
    /// Each channel's latest message and its stamp, for late subscribers.
    latest: HashMap<ChannelId, (u64, Vec<u8>)>,
    subscriptions: Arc<Subscriptions>,
    server: Option<WebSocketServerHandle>,
    addr: SocketAddr,
    options: LiveOptions,
    /// When the first event came, and its robot time.
    started: Option<(Instant, f64)>,
    _context: Arc<Context>,
}

impl<'s> LiveView<'s> {
    /// Serve the run of `scenario` on `addr` (port 0: any free port), with `config`'s topic names.
    pub fn start(
        addr: SocketAddr,
        scenario: &'s Scenario,
        config: &RosConfig,
        options: LiveOptions,
    ) -> Result<LiveView<'s>, LiveError> {
        let context = Context::new();
        let encoder = Encoder::new(&scenario.scene, config);
        let raw = encoder
            .channels()
            .all
            .iter()
            .map(|c| {
                context
                    .channel_builder(c.name.clone())
                    .message_encoding(MESSAGE_ENCODING)
                    .schema(Schema::new(
                        c.schema_name,
                        SCHEMA_ENCODING,
                        c.schema.clone().into_bytes(),
                    ))
                    .build_raw()
                    .map_err(|e| LiveError::Channel {
                        topic: c.name.clone(),
                        message: e.to_string(),
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let subscriptions = Arc::new(Subscriptions::default());
        let server = WebSocketServer::new()
            .name("semnav")
            .bind(addr.ip().to_string(), addr.port())
            .context(&context)
            .listener(subscriptions.clone())
            .start_blocking()
            .map_err(|e| LiveError::Serve {
                addr,
                message: e.to_string(),
            })?;
        let addr = SocketAddr::new(addr.ip(), server.port());
        let mut view = LiveView {
            encoder,
            raw,
            latest: HashMap::new(),
            subscriptions,
            server: Some(server),
            addr,
            options,
            started: None,
            _context: context,
        };
        view.send(&scenario_message(scenario)?, 0);
        Ok(view)
    }

    /// Where it listens.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// Wait until a viewer subscribed to a channel, at most `timeout`; whether one did.
    pub fn wait_for_viewer(&mut self, timeout: Duration) -> bool {
        let until = Instant::now() + timeout;
        while *lock(&self.subscriptions.ever) == 0 {
            if Instant::now() >= until {
                return false;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        // A viewer subscribes to its channels one after another: give it a moment for the rest.
        std::thread::sleep(Duration::from_millis(300));
        self.resend();
        true
    }

    /// Stop serving.
    pub fn stop(mut self) {
        if let Some(server) = self.server.take() {
            drop(server.stop());
        }
    }

    fn send(&mut self, message: &Encoded, stamp_ns: u64) {
        let Some(channel) = self
            .encoder
            .channels()
            .slot(message.topic)
            .and_then(|k| self.raw.get(k))
        else {
            return;
        };
        channel.log_with_meta(
            &message.data,
            PartialMetadata {
                log_time: Some(stamp_ns),
            },
        );
        self.latest.insert(channel.id(), (stamp_ns, message.data.clone()));
    }

    /// Send each newly subscribed channel's latest message again.
    fn resend(&mut self) {
        let pending: Vec<ChannelId> = lock(&self.subscriptions.pending).drain().collect();
        for id in pending {
            if let (Some((stamp_ns, data)), Some(channel)) =
                (self.latest.get(&id), self.raw.iter().find(|c| c.id() == id))
            {
                channel.log_with_meta(
                    data,
                    PartialMetadata {
                        log_time: Some(*stamp_ns),
                    },
                );
            }
        }
    }

    /// Hold the run until the wall clock catches up with robot time `t_s` at the pace asked.
    fn pace(&mut self, t_s: f64) {
        let Some(pace) = self.options.pace.filter(|p| p.is_finite() && *p > 0.0) else {
            return;
        };
        let (wall, robot_s) = *self.started.get_or_insert((Instant::now(), t_s));
        let due = Duration::from_secs_f64(((t_s - robot_s) / pace).max(0.0));
        if let Some(wait) = due.checked_sub(wall.elapsed()) {
            std::thread::sleep(wait);
        }
    }
}

impl EventSink for LiveView<'_> {
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
        let (stamp_ns, messages) = self.encoder.event(event)?;
        self.pace(stamp_ns as f64 / 1e9);
        self.resend();
        for m in &messages {
            self.send(m, stamp_ns);
        }
        Ok(())
    }
}

impl Drop for LiveView<'_> {
    fn drop(&mut self) {
        if let Some(server) = self.server.take() {
            drop(server.stop());
        }
    }
}
