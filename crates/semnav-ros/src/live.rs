//! The live view: a run's channels served over the Foxglove WebSocket protocol (subprotocol
//! `foxglove.websocket.v1`, the one Foxglove and Lichtblick open `ws://ADDR` with), so the map, the
//! candidates, the plan, the pose and each decision show as the run goes. The messages are the
//! recording's ([`Encoder`]): CDR with `ros2msg` schemas. A viewer that subscribes late gets each
//! channel's latest message first (the graph's topics are latched). A simulated run can be paced to robot
//! time, else it is over before anyone sees it.
//!
//! The server is small and synchronous (tungstenite on std threads: one accepting, one per viewer) and
//! speaks the part of the protocol a viewer needs: `serverInfo` and `advertise` on connection,
//! `subscribe` and `unsubscribe` from the viewer, message data frames to it. (The `foxglove` crate's
//! server that builds here accepts only its newer subprotocol, `foxglove.sdk.v1`, and turns
//! `foxglove.websocket.v1` clients away.)

use std::collections::HashMap;
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{self, Receiver, Sender};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use semnav_core::scene::Scenario;
use semnav_mission::{Event, EventSink};
use serde_json::json;
use tungstenite::handshake::server::{ErrorResponse, Request, Response};
use tungstenite::http::{HeaderValue, StatusCode};
use tungstenite::Message;

use crate::channels::{Encoder, Topic, MESSAGE_ENCODING, SCHEMA_ENCODING};
use crate::config::RosConfig;

/// The subprotocol of the Foxglove WebSocket protocol.
pub const SUBPROTOCOL: &str = "foxglove.websocket.v1";
/// The opcode of a message data frame (server to viewer).
const MESSAGE_DATA: u8 = 0x01;
/// How often an idle connection looks for work.
const POLL: Duration = Duration::from_millis(10);

/// The live view could not start.
#[derive(Debug, thiserror::Error)]
pub enum LiveError {
    /// The server could not listen there.
    #[error("serving the live view on {addr}: {source}")]
    Serve {
        /// Where.
        addr: SocketAddr,
        /// Why not.
        source: std::io::Error,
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

/// One message to viewers: channel id, log time (ns) and CDR bytes.
type Outgoing = (u32, u64, Arc<[u8]>);
/// A channel's latest message: log time (ns) and CDR bytes.
type Latest = (u64, Arc<[u8]>);

/// What the server's threads share with the sink.
struct Shared {
    /// `serverInfo` and `advertise`, sent to each viewer on connection.
    greeting: [String; 2],
    /// Each channel's latest message.
    latest: Mutex<HashMap<u32, Latest>>,
    /// Each connected viewer's queue.
    viewers: Mutex<Vec<Sender<Outgoing>>>,
    /// Subscriptions made so far, by every viewer.
    subscriptions: AtomicUsize,
    stop: AtomicBool,
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Serves a run's events as they come.
pub struct LiveView<'s> {
    encoder: Encoder<'s>,
    shared: Arc<Shared>,
    addr: SocketAddr,
    options: LiveOptions,
    /// When the first paced event came, and its robot time.
    started: Option<(Instant, f64)>,
    listener: Option<JoinHandle<()>>,
}

impl<'s> LiveView<'s> {
    /// Serve the run of `scenario` on `addr` (port 0: any free port), with `config`'s topic names.
    pub fn start(
        addr: SocketAddr,
        scenario: &'s Scenario,
        config: &RosConfig,
        options: LiveOptions,
    ) -> Result<LiveView<'s>, LiveError> {
        let serve = |source| LiveError::Serve { addr, source };
        let listener = TcpListener::bind(addr).map_err(serve)?;
        listener.set_nonblocking(true).map_err(serve)?;
        let addr = listener.local_addr().map_err(serve)?;
        let encoder = Encoder::new(&scenario.scene, config);
        let shared = Arc::new(Shared {
            greeting: greeting(&encoder),
            latest: Mutex::new(HashMap::new()),
            viewers: Mutex::new(Vec::new()),
            subscriptions: AtomicUsize::new(0),
            stop: AtomicBool::new(false),
        });
        let accepting = shared.clone();
        let listener = std::thread::spawn(move || accept(&listener, &accepting));
        let mut view = LiveView {
            encoder,
            shared,
            addr,
            options,
            started: None,
            listener: Some(listener),
        };
        view.encoder.scenario(scenario)?;
        view.send_all(0);
        Ok(view)
    }

    /// Where it listens.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// Wait until a viewer subscribed to a channel, at most `timeout`; whether one did.
    pub fn wait_for_viewer(&self, timeout: Duration) -> bool {
        let until = Instant::now() + timeout;
        while self.shared.subscriptions.load(Ordering::Relaxed) == 0 {
            if Instant::now() >= until {
                return false;
            }
            std::thread::sleep(POLL);
        }
        true
    }

    /// Send what is queued, close every connection and stop listening.
    pub fn stop(mut self) {
        self.shut_down();
    }

    fn shut_down(&mut self) {
        self.shared.stop.store(true, Ordering::Relaxed);
        if let Some(listener) = self.listener.take() {
            let _ = listener.join();
        }
    }

    /// Send the encoder's latest messages, at `stamp_ns`.
    fn send_all(&self, stamp_ns: u64) {
        for (topic, data) in self.encoder.messages() {
            self.send(topic, data, stamp_ns);
        }
    }

    fn send(&self, topic: Topic, data: &[u8], stamp_ns: u64) {
        let Some(slot) = self.encoder.channels().slot(topic) else {
            return;
        };
        let id = channel_id(slot);
        let data: Arc<[u8]> = data.into();
        lock(&self.shared.latest).insert(id, (stamp_ns, data.clone()));
        lock(&self.shared.viewers).retain(|viewer| viewer.send((id, stamp_ns, data.clone())).is_ok());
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
        let stamp_ns = self.encoder.event(event)?;
        self.pace(stamp_ns as f64 / 1e9);
        self.send_all(stamp_ns);
        Ok(())
    }
}

impl Drop for LiveView<'_> {
    fn drop(&mut self) {
        self.shut_down();
    }
}

/// The protocol's channel id of the channel in `slot` (ids start at 1).
fn channel_id(slot: usize) -> u32 {
    u32::try_from(slot + 1).unwrap_or(u32::MAX)
}

/// `serverInfo` and `advertise` of `encoder`'s channels.
fn greeting(encoder: &Encoder<'_>) -> [String; 2] {
    let info = json!({
        "op": "serverInfo",
        "name": "semnav",
        "capabilities": [],
        "supportedEncodings": [],
        "metadata": {},
        "sessionId": format!("{}", std::process::id()),
    });
    let channels: Vec<serde_json::Value> = encoder
        .channels()
        .all
        .iter()
        .enumerate()
        .map(|(slot, c)| {
            json!({
                "id": channel_id(slot),
                "topic": c.name,
                "encoding": MESSAGE_ENCODING,
                "schemaName": c.schema_name,
                "schema": c.schema,
                "schemaEncoding": SCHEMA_ENCODING,
            })
        })
        .collect();
    [
        info.to_string(),
        json!({"op": "advertise", "channels": channels}).to_string(),
    ]
}

/// Accept viewers until told to stop, then wait for their connections to close.
fn accept(listener: &TcpListener, shared: &Arc<Shared>) {
    let mut viewers: Vec<JoinHandle<()>> = Vec::new();
    while !shared.stop.load(Ordering::Relaxed) {
        match listener.accept() {
            Ok((stream, _)) => {
                let shared = shared.clone();
                viewers.push(std::thread::spawn(move || {
                    let _ = serve(stream, &shared);
                }));
            }
            Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => std::thread::sleep(POLL),
            Err(_) => std::thread::sleep(POLL),
        }
        viewers.retain(|v| !v.is_finished());
    }
    for viewer in viewers {
        let _ = viewer.join();
    }
}

/// The handshake's answer: the subprotocol if the viewer asked for it, else 400.
#[allow(clippy::result_large_err)]
fn choose_subprotocol(request: &Request, mut response: Response) -> Result<Response, ErrorResponse> {
    let asked = request
        .headers()
        .get_all("sec-websocket-protocol")
        .iter()
        .filter_map(|h| h.to_str().ok())
        .flat_map(|h| h.split(','))
        .any(|p| p.trim() == SUBPROTOCOL);
    if asked {
        response
            .headers_mut()
            .insert("sec-websocket-protocol", HeaderValue::from_static(SUBPROTOCOL));
        return Ok(response);
    }
    let mut refused = ErrorResponse::new(Some(format!("this server speaks the subprotocol {SUBPROTOCOL}")));
    *refused.status_mut() = StatusCode::BAD_REQUEST;
    Err(refused)
}

/// One viewer's connection: the greeting, then its subscriptions' messages until either side closes.
fn serve(stream: TcpStream, shared: &Shared) -> Result<(), tungstenite::Error> {
    stream.set_nonblocking(false)?;
    let mut ws = tungstenite::accept_hdr(stream, choose_subprotocol).map_err(|e| match e {
        tungstenite::HandshakeError::Failure(e) => e,
        tungstenite::HandshakeError::Interrupted(_) => tungstenite::Error::ConnectionClosed,
    })?;
    ws.get_ref().set_read_timeout(Some(POLL))?;
    let (queue, queued): (Sender<Outgoing>, Receiver<Outgoing>) = mpsc::channel();
    for text in &shared.greeting {
        ws.send(Message::text(text.clone()))?;
    }
    lock(&shared.viewers).push(queue);
    // Subscription id by channel id.
    let mut subscribed: HashMap<u32, u32> = HashMap::new();
    loop {
        while let Ok((channel, stamp_ns, data)) = queued.try_recv() {
            if let Some(&subscription) = subscribed.get(&channel) {
                ws.write(data_frame(subscription, stamp_ns, &data))?;
            }
        }
        ws.flush()?;
        if shared.stop.load(Ordering::Relaxed) {
            let _ = ws.close(None);
            let _ = ws.flush();
            return Ok(());
        }
        match ws.read() {
            Ok(Message::Text(text)) => {
                for (subscription, channel) in requests(&text, &mut subscribed) {
                    shared.subscriptions.fetch_add(1, Ordering::Relaxed);
                    if let Some((stamp_ns, data)) = lock(&shared.latest).get(&channel).cloned() {
                        ws.write(data_frame(subscription, stamp_ns, &data))?;
                    }
                }
            }
            Ok(Message::Close(_)) => return Ok(()),
            Ok(_) => {}
            Err(tungstenite::Error::Io(e))
                if matches!(
                    e.kind(),
                    std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                ) => {}
            Err(e) => return Err(e),
        }
    }
}

/// Apply a viewer's `subscribe` or `unsubscribe` to `subscribed`; the new (subscription, channel)
/// pairs. Anything else, or anything malformed, changes nothing.
fn requests(text: &str, subscribed: &mut HashMap<u32, u32>) -> Vec<(u32, u32)> {
    let Ok(op) = serde_json::from_str::<serde_json::Value>(text) else {
        return Vec::new();
    };
    let id = |v: &serde_json::Value| v.as_u64().and_then(|n| u32::try_from(n).ok());
    match op["op"].as_str() {
        Some("subscribe") => {
            let new: Vec<(u32, u32)> = op["subscriptions"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(|s| Some((id(&s["id"])?, id(&s["channelId"])?)))
                .collect();
            for (subscription, channel) in &new {
                subscribed.insert(*channel, *subscription);
            }
            new
        }
        Some("unsubscribe") => {
            let gone: Vec<u32> = op["subscriptionIds"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(id)
                .collect();
            subscribed.retain(|_, s| !gone.contains(s));
            Vec::new()
        }
        _ => Vec::new(),
    }
}

/// A message data frame: opcode, subscription id, log time, payload.
fn data_frame(subscription: u32, stamp_ns: u64, data: &[u8]) -> Message {
    let mut frame = Vec::with_capacity(13 + data.len());
    frame.push(MESSAGE_DATA);
    frame.extend_from_slice(&subscription.to_le_bytes());
    frame.extend_from_slice(&stamp_ns.to_le_bytes());
    frame.extend_from_slice(data);
    Message::binary(frame)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::panic)]
    use super::*;
    use semnav_core::scenario::{load, ParseOptions};
    use tungstenite::WebSocket;

    /// A viewer's connection, asking for `subprotocol`.
    fn connect(
        addr: SocketAddr,
        subprotocol: Option<&str>,
    ) -> Result<WebSocket<tungstenite::stream::MaybeTlsStream<TcpStream>>, tungstenite::Error> {
        use tungstenite::client::IntoClientRequest;
        let mut request = format!("ws://{addr}").into_client_request()?;
        if let Some(p) = subprotocol {
            request.headers_mut().insert(
                "sec-websocket-protocol",
                HeaderValue::from_str(p).map_err(|e| tungstenite::Error::Io(std::io::Error::other(e)))?,
            );
        }
        tungstenite::connect(request).map(|(ws, _)| ws)
    }

    fn example() -> Scenario {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/two-stage.yaml");
        load(&path, &ParseOptions::default()).unwrap()
    }

    fn text(ws: &mut WebSocket<tungstenite::stream::MaybeTlsStream<TcpStream>>) -> serde_json::Value {
        match ws.read().unwrap() {
            Message::Text(t) => serde_json::from_str(&t).unwrap(),
            other => panic!("not text: {other:?}"),
        }
    }

    #[test]
    fn a_viewer_without_the_subprotocol_is_turned_away() {
        let s = example();
        let view = LiveView::start(
            "127.0.0.1:0".parse().unwrap(),
            &s,
            &RosConfig::default(),
            LiveOptions { pace: None },
        )
        .unwrap();
        let refused = connect(view.addr(), None).map(|_| ()).unwrap_err().to_string();
        assert!(refused.contains("400"), "{refused}");
        assert!(connect(view.addr(), Some("foxglove.sdk.v1")).is_err());
        view.stop();
    }

    #[test]
    fn a_late_subscriber_gets_the_latest_message_then_each_new_one_until_unsubscribed() {
        let s = example();
        let mut view = LiveView::start(
            "127.0.0.1:0".parse().unwrap(),
            &s,
            &RosConfig::default(),
            LiveOptions { pace: None },
        )
        .unwrap();
        let start = Event::RunStart {
            scenario: "two-stage",
            mode: "hybrid",
            decider: "x",
            stages: 2,
        };
        view.event(&start).unwrap();
        let mut ws = connect(view.addr(), Some(&format!("other, {SUBPROTOCOL}"))).unwrap();
        assert_eq!(text(&mut ws)["op"], "serverInfo");
        let advertise = text(&mut ws);
        assert_eq!(advertise["op"], "advertise");
        let channels = advertise["channels"].as_array().unwrap();
        let find = |topic: &str| channels.iter().find(|c| c["topic"] == topic).unwrap().clone();
        let (map, plan) = (find("/map"), find("/plan"));
        assert_eq!(
            (map["encoding"].as_str(), map["schemaEncoding"].as_str()),
            (Some("cdr"), Some("ros2msg"))
        );
        assert_eq!(plan["schemaName"], "nav_msgs/msg/Path");
        let sub = json!({"op": "subscribe", "subscriptions": [{"id": 7, "channelId": map["id"]}, {"id": 8, "channelId": plan["id"]}]});
        ws.send(Message::text(sub.to_string())).unwrap();
        // The map was sent before the subscription: it comes now.
        let Message::Binary(frame) = ws.read().unwrap() else {
            panic!("no data")
        };
        assert_eq!(
            (frame[0], u32::from_le_bytes(frame[1..5].try_into().unwrap())),
            (MESSAGE_DATA, 7)
        );
        let grid: crate::msg::OccupancyGrid = crate::channels::from_cdr(&frame[13..], "map").unwrap();
        assert_eq!(
            grid.data.len(),
            semnav_core::raster::rasterize(&s.scene).cells().len()
        );
        assert!(view.wait_for_viewer(Duration::from_secs(1)));
        // A plan as it is executed.
        let path = [
            semnav_core::geometry::Point2::new(0.1, 0.1),
            semnav_core::geometry::Point2::new(0.3, 0.1),
        ];
        view.event(&Event::Execute {
            stage: 1,
            goal: "R",
            buffer_cells: Some(0),
            t_s: 2.5,
            path_m: &path,
        })
        .unwrap();
        let Message::Binary(frame) = ws.read().unwrap() else {
            panic!("no data")
        };
        assert_eq!(u32::from_le_bytes(frame[1..5].try_into().unwrap()), 8);
        assert_eq!(
            u64::from_le_bytes(frame[5..13].try_into().unwrap()),
            2_500_000_000
        );
        let sent: crate::msg::Path = crate::channels::from_cdr(&frame[13..], "path").unwrap();
        assert_eq!(crate::convert::path_points_m(&sent), path.to_vec());
        // Unsubscribed and stopped: no more data, then the close.
        ws.send(Message::text(
            json!({"op": "unsubscribe", "subscriptionIds": [8]}).to_string(),
        ))
        .unwrap();
        std::thread::sleep(Duration::from_millis(100));
        view.event(&Event::Execute {
            stage: 1,
            goal: "R",
            buffer_cells: Some(0),
            t_s: 3.0,
            path_m: &path,
        })
        .unwrap();
        view.stop();
        loop {
            match ws.read() {
                Ok(Message::Binary(_)) => panic!("data after unsubscribing"),
                Ok(Message::Close(_)) | Err(_) => break,
                Ok(_) => {}
            }
        }
    }

    #[test]
    fn requests_that_are_not_subscriptions_change_nothing() {
        let mut subscribed = HashMap::new();
        for text in [
            "",
            "{",
            "[]",
            r#"{"op": "subscribe"}"#,
            r#"{"op": "subscribe", "subscriptions": [{"id": -1, "channelId": 2}]}"#,
            r#"{"op": "advertise"}"#,
        ] {
            assert!(requests(text, &mut subscribed).is_empty(), "{text}");
        }
        assert!(subscribed.is_empty());
        assert_eq!(
            requests(
                r#"{"op": "subscribe", "subscriptions": [{"id": 1, "channelId": 2}]}"#,
                &mut subscribed
            ),
            vec![(1, 2)]
        );
        requests(
            r#"{"op": "unsubscribe", "subscriptionIds": [1]}"#,
            &mut subscribed,
        );
        assert!(subscribed.is_empty());
    }
}
