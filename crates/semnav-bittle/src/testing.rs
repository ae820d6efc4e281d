//! A simulated OpenCat device on a pseudo-terminal, for tests here and in other crates (the ROS driver
//! node's): behind the `sim-device` feature. It reads `\n`-ended tokens, records them with the time
//! they arrived, acknowledges each with its first letter after a configurable delay, can go silent or
//! vanish (close its end, as an unplugged adapter does) and be linked again, and integrates the
//! commanded gait with the shared gait model's exact kinematics ([`GaitModel::moved`]) so that [`DevicePoses`]
//! feeds its poses back for closed-loop tests.

use std::collections::VecDeque;
use std::io::{ErrorKind, Read, Write};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender};
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use serialport::{SerialPort, TTYPort};

use semnav_core::scene::Pose2;
use semnav_mission::motion::{Command, GaitModel};

use crate::error::BittleError;
use crate::link::duration;
use crate::pose::{PoseSource, StampedPose};
use crate::protocol::{ack_byte, command_of, REST_TOKEN};

/// How often the device looks at its port, and how long a control request waits at most.
const POLL: Duration = Duration::from_millis(1);

/// How long after the acknowledgement of its last token a vanishing device closes its end, so that the
/// host reads the acknowledgement first (a pseudo-terminal drops unread bytes when it hangs up).
const VANISH_GRACE: Duration = Duration::from_millis(20);

/// How the device's motion advances.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DeviceClock {
    /// With the wall clock: the gait runs between tokens as a robot's would.
    RealTime,
    /// By `dt_s` at every pose delivered (every [`DevicePoses::latest`], a body's `pose()` included),
    /// so that a closed loop that reads a pose, then sends and awaits its command, runs the same way
    /// whatever the machine's load.
    PerPose {
        /// Simulated seconds a delivered pose advances the device.
        dt_s: f64,
    },
}

/// How the device behaves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimDeviceConfig {
    /// Where the robot starts.
    pub start: Pose2,
    /// How fast its gaits move it.
    pub gait: GaitModel,
    /// How long after a token its acknowledgement is sent, seconds.
    pub ack_delay_s: f64,
    /// How its motion advances.
    pub clock: DeviceClock,
    /// Close its end (vanish) shortly after acknowledging the token with this count (the first is 1);
    /// once only, so a new link ([`SimDevice::relink`]) stays.
    pub vanish_after_tokens: Option<usize>,
}

impl Default for SimDeviceConfig {
    fn default() -> Self {
        SimDeviceConfig {
            start: Pose2 {
                position: semnav_core::geometry::Point2::new(0.1, 0.1),
                heading_rad: 0.0,
            },
            gait: GaitModel::default(),
            ack_delay_s: 0.0,
            clock: DeviceClock::RealTime,
            vanish_after_tokens: None,
        }
    }
}

/// A token the device read, and when.
#[derive(Debug, Clone, PartialEq)]
pub struct ReceivedToken {
    /// The token, without its `\n`.
    pub token: String,
    /// When the device read it.
    pub at: Instant,
}

/// The device's state, shared between its thread, its handle and its pose source.
struct State {
    pose: Pose2,
    gait: GaitModel,
    command: Command,
    integrated_at: Instant,
    clock: DeviceClock,
    received: Vec<ReceivedToken>,
    silent: bool,
    delivering: bool,
    last_delivered: Option<StampedPose>,
}

impl State {
    /// Run the current gait up to `now` (real time only).
    fn integrate(&mut self, now: Instant) {
        if self.clock == DeviceClock::RealTime {
            let dt_s = now.saturating_duration_since(self.integrated_at).as_secs_f64();
            self.advance(self.command, dt_s);
        }
        self.integrated_at = now;
    }

    /// Carry out `command` for `dt_s` seconds, exactly (no noise).
    fn advance(&mut self, command: Command, dt_s: f64) {
        self.pose = self.gait.moved(self.pose, command, dt_s, 1.0, 0.0);
    }
}

type Shared = Arc<Mutex<State>>;

fn lock(shared: &Shared) -> MutexGuard<'_, State> {
    shared.lock().unwrap_or_else(PoisonError::into_inner)
}

/// What the handle asks the device's thread.
enum Request {
    Vanish(Sender<()>),
    Attach(TTYPort, Sender<()>),
}

/// A simulated OpenCat device; dropping it ends its thread.
pub struct SimDevice {
    shared: Shared,
    requests: Option<Sender<Request>>,
    thread: Option<JoinHandle<()>>,
}

impl std::fmt::Debug for SimDevice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SimDevice")
            .field("tokens", &self.tokens())
            .finish()
    }
}

impl SimDevice {
    /// Start a device; returns it and the host's end of its pseudo-terminal (what a driver opens).
    pub fn start(config: SimDeviceConfig) -> Result<(SimDevice, TTYPort), BittleError> {
        let (device_end, host_end) = pty_pair()?;
        let shared = Arc::new(Mutex::new(State {
            pose: config.start,
            gait: config.gait,
            command: Command::Stop,
            integrated_at: Instant::now(),
            clock: config.clock,
            received: Vec::new(),
            silent: false,
            delivering: true,
            last_delivered: None,
        }));
        let (requests, inbox) = mpsc::channel();
        let thread_shared = Arc::clone(&shared);
        let thread = std::thread::Builder::new()
            .name("sim-opencat".into())
            .spawn(move || serve(device_end, thread_shared, inbox, config))
            .map_err(|e| BittleError::Open {
                port: "a simulated device (its thread did not start)".into(),
                source: e.into(),
            })?;
        let device = SimDevice {
            shared,
            requests: Some(requests),
            thread: Some(thread),
        };
        Ok((device, host_end))
    }

    /// The tokens read so far, in order.
    pub fn tokens(&self) -> Vec<String> {
        lock(&self.shared)
            .received
            .iter()
            .map(|r| r.token.clone())
            .collect()
    }

    /// The tokens read so far, with when each arrived.
    pub fn received(&self) -> Vec<ReceivedToken> {
        lock(&self.shared).received.clone()
    }

    /// Where the robot is now (without advancing a per-pose clock).
    pub fn pose(&self) -> Pose2 {
        let mut state = lock(&self.shared);
        state.integrate(Instant::now());
        state.pose
    }

    /// The gait it is running.
    pub fn command(&self) -> Command {
        lock(&self.shared).command
    }

    /// Stop (or resume) acknowledging tokens; they are still read and carried out.
    pub fn set_silent(&self, silent: bool) {
        lock(&self.shared).silent = silent;
    }

    /// A pose source that reads this device's pose.
    pub fn poses(&self) -> DevicePoses {
        DevicePoses {
            shared: Arc::clone(&self.shared),
        }
    }

    /// Close the device's end of the link, as an unplugged adapter; returns once it is closed.
    pub fn vanish(&self) {
        let (done, finished) = mpsc::channel();
        self.ask(Request::Vanish(done), &finished);
    }

    /// A new link to the device (its old one, if any, is closed): the host's end of a new
    /// pseudo-terminal. The robot goes on doing what it did.
    pub fn relink(&self) -> Result<TTYPort, BittleError> {
        let (device_end, host_end) = pty_pair()?;
        let (done, finished) = mpsc::channel();
        self.ask(Request::Attach(device_end, done), &finished);
        Ok(host_end)
    }

    fn ask(&self, request: Request, finished: &Receiver<()>) {
        if let Some(requests) = &self.requests {
            if requests.send(request).is_ok() {
                // The thread answers within a poll; the bound only guards against a dead thread.
                let _ = finished.recv_timeout(Duration::from_secs(5));
            }
        }
    }
}

impl Drop for SimDevice {
    fn drop(&mut self) {
        // Closing the channel ends the thread.
        self.requests = None;
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

/// The device's pose, as a [`PoseSource`]; it can stop delivering, as a camera losing the robot.
#[derive(Clone)]
pub struct DevicePoses {
    shared: Shared,
}

impl std::fmt::Debug for DevicePoses {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DevicePoses").finish_non_exhaustive()
    }
}

impl DevicePoses {
    /// Stop delivering new poses: [`PoseSource::latest`] keeps returning the last one delivered, with
    /// its old stamp.
    pub fn pause(&self) {
        lock(&self.shared).delivering = false;
    }

    /// Deliver poses again.
    pub fn resume(&self) {
        lock(&self.shared).delivering = true;
    }

    /// The last pose delivered.
    pub fn last_delivered(&self) -> Option<StampedPose> {
        lock(&self.shared).last_delivered
    }
}

impl PoseSource for DevicePoses {
    fn latest(&self) -> Option<StampedPose> {
        let mut state = lock(&self.shared);
        if !state.delivering {
            return state.last_delivered;
        }
        let now = Instant::now();
        state.integrate(now);
        if let DeviceClock::PerPose { dt_s } = state.clock {
            let command = state.command;
            state.advance(command, dt_s);
        }
        let delivered = StampedPose {
            pose: state.pose,
            measured_at: now,
        };
        state.last_delivered = Some(delivered);
        Some(delivered)
    }
}

/// A pseudo-terminal: (the device's end, the host's end).
fn pty_pair() -> Result<(TTYPort, TTYPort), BittleError> {
    TTYPort::pair().map_err(|source| BittleError::Open {
        port: "a new pseudo-terminal pair".into(),
        source,
    })
}

/// One link of the device: its port and what is in flight on it. Dropping it closes the port and
/// forgets the rest.
struct Attached {
    port: TTYPort,
    line: Vec<u8>,
    acks: VecDeque<(Instant, u8)>,
    vanish_at: Option<Instant>,
}

impl Attached {
    fn new(port: TTYPort) -> Self {
        Attached {
            port,
            line: Vec::new(),
            acks: VecDeque::new(),
            vanish_at: None,
        }
    }

    /// Read what came, carry it out, send the acknowledgements due; `false` once it is time to vanish.
    fn serve(&mut self, shared: &Shared, config: &SimDeviceConfig) -> bool {
        let timeout = self.acks.front().map_or(POLL, |(due, _)| {
            due.saturating_duration_since(Instant::now()).min(POLL)
        });
        if self.port.set_timeout(timeout).is_err() {
            return true;
        }
        let mut buf = [0u8; 64];
        match self.port.read(&mut buf) {
            Ok(n) => {
                for &b in &buf[..n] {
                    if b != b'\n' {
                        self.line.push(b);
                        continue;
                    }
                    let token = String::from_utf8_lossy(&self.line).trim().to_string();
                    self.line.clear();
                    let now = Instant::now();
                    let (ack, count) = take_token(shared, token);
                    let due = now + duration(config.ack_delay_s);
                    if let Some(ack) = ack {
                        self.acks.push_back((due, ack));
                    }
                    if config.vanish_after_tokens == Some(count) {
                        self.vanish_at = Some(due + VANISH_GRACE);
                    }
                }
            }
            Err(e) if e.kind() == ErrorKind::TimedOut => {}
            // The host closed its end: wait for it to come back or for a request.
            Err(_) => std::thread::sleep(POLL),
        }
        let now = Instant::now();
        while let Some((_, ack)) = self.acks.front().copied().filter(|(due, _)| *due <= now) {
            self.acks.pop_front();
            let _ = self.port.write_all(&[ack]);
        }
        self.vanish_at.is_none_or(|at| now < at)
    }
}

/// The device's thread: answer requests, serve the link it has.
fn serve(port: TTYPort, shared: Shared, inbox: Receiver<Request>, config: SimDeviceConfig) {
    let mut attached = Some(Attached::new(port));
    loop {
        match inbox.recv_timeout(if attached.is_some() { Duration::ZERO } else { POLL }) {
            Ok(Request::Vanish(done)) => {
                attached = None;
                let _ = done.send(());
            }
            Ok(Request::Attach(fresh, done)) => {
                attached = Some(Attached::new(fresh));
                let _ = done.send(());
            }
            Err(RecvTimeoutError::Timeout) => {}
            Err(RecvTimeoutError::Disconnected) => return,
        }
        if let Some(link) = attached.as_mut() {
            if !link.serve(&shared, &config) {
                attached = None;
            }
        }
    }
}

/// Record `token` and carry it out; the acknowledgement to send unless silent, and the count of tokens
/// read so far.
fn take_token(shared: &Shared, token: String) -> (Option<u8>, usize) {
    let now = Instant::now();
    let mut state = lock(shared);
    state.integrate(now);
    if let Some(command) = command_of(&token) {
        state.command = command;
    } else if token == REST_TOKEN {
        state.command = Command::Stop;
    }
    let ack = ack_byte(&token).filter(|_| !state.silent);
    state.received.push(ReceivedToken { token, at: now });
    (ack, state.received.len())
}
