//! The serial link to a Bittle's OpenCat firmware: sends a command only when it changes (re-sending a
//! gait does not restart it, so there is no point), waits for each token's acknowledgement with a
//! timeout, notices a port that went away, and, once a lost or silent link is back, tells the robot to
//! stop before anything else.

use std::io::{ErrorKind, Read, Write};
use std::time::{Duration, Instant};

use serialport::{ClearBuffer, DataBits, FlowControl, Parity, SerialPort, StopBits};
use tracing::{debug, warn};

use semnav_mission::motion::Command;

use crate::error::BittleError;
use crate::protocol::{ack_byte, command_of, frame, BAUD_RATE};

/// A name for a port that has none (a pseudo-terminal's master end, say).
const UNNAMED_PORT: &str = "<unnamed serial port>";

/// The link to one Bittle.
pub struct OpenCatLink {
    port: Option<Box<dyn SerialPort>>,
    port_name: String,
    ack_timeout_s: f64,
    last: Option<Command>,
    stop_first: bool,
}

impl std::fmt::Debug for OpenCatLink {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("OpenCatLink")
            .field("port_name", &self.port_name)
            .field("connected", &self.port.is_some())
            .field("ack_timeout_s", &self.ack_timeout_s)
            .field("last", &self.last)
            .field("stop_first", &self.stop_first)
            .finish()
    }
}

impl OpenCatLink {
    /// Open the port at `path` at 115200 8N1; each token's acknowledgement is awaited `ack_timeout_s`.
    /// Opening a NyBoard's USB adapter may reset the board, and the firmware then boots for a moment:
    /// a first command that times out is worth one retry.
    pub fn open(path: &str, ack_timeout_s: f64) -> Result<Self, BittleError> {
        let port = serialport::new(path, BAUD_RATE)
            .data_bits(DataBits::Eight)
            .parity(Parity::None)
            .stop_bits(StopBits::One)
            .flow_control(FlowControl::None)
            .timeout(duration(ack_timeout_s))
            .open()
            .map_err(|source| BittleError::Open {
                port: path.to_string(),
                source,
            })?;
        let mut link = OpenCatLink::new(port, ack_timeout_s);
        link.port_name = path.to_string();
        Ok(link)
    }

    /// A link over a port that is already open and set up (a pseudo-terminal in tests, say).
    pub fn new(port: Box<dyn SerialPort>, ack_timeout_s: f64) -> Self {
        OpenCatLink {
            port_name: port.name().unwrap_or_else(|| UNNAMED_PORT.to_string()),
            port: Some(port),
            ack_timeout_s,
            last: None,
            stop_first: false,
        }
    }

    /// The port's path.
    pub fn port_name(&self) -> &str {
        &self.port_name
    }

    /// Whether the link has a port (it loses it when the port goes away).
    pub fn is_connected(&self) -> bool {
        self.port.is_some()
    }

    /// The last command the firmware acknowledged, if its state is known.
    pub fn last_command(&self) -> Option<Command> {
        self.last
    }

    /// Have the robot do `command`, sending it only if it is not what the robot is already doing;
    /// `Ok(true)` if anything was sent. After an error on this link the stop token goes first. The
    /// acknowledgement is the first byte equal to the token's first letter that the firmware sends
    /// after the token (other output is passed over).
    pub fn command(&mut self, command: Command) -> Result<bool, BittleError> {
        if self.port.is_none() {
            return Err(self.not_connected());
        }
        let mut sent = false;
        if self.stop_first {
            self.transmit(Command::Stop.token())?;
            self.last = Some(Command::Stop);
            self.stop_first = false;
            sent = true;
        }
        if self.last != Some(command) {
            self.transmit(command.token())?;
            self.last = Some(command);
            sent = true;
        }
        Ok(sent)
    }

    /// Send any token (`krest`, say) and wait for its acknowledgement, whatever was sent before.
    pub fn send_token(&mut self, token: &str) -> Result<(), BittleError> {
        if self.port.is_none() {
            return Err(self.not_connected());
        }
        self.transmit(token)?;
        self.last = command_of(token);
        Ok(())
    }

    /// Read and drop whatever the firmware printed, and find out whether the port is still there.
    pub fn poll(&mut self) -> Result<(), BittleError> {
        let doing = "polling the port";
        let Some(port) = self.port.as_mut() else {
            return Err(self.not_connected());
        };
        if let Err(source) = port.set_timeout(Duration::ZERO) {
            return Err(self.configure_failed(doing, source));
        }
        let mut buf = [0u8; 256];
        // A bounded drain: a chatty firmware cannot keep the caller here.
        for _ in 0..16 {
            match port.read(&mut buf) {
                Ok(0) => return Err(self.lost(doing, ErrorKind::UnexpectedEof.into())),
                Ok(n) => debug!(port = %self.port_name, bytes = n, "dropped unsolicited output"),
                Err(e) if e.kind() == ErrorKind::TimedOut || e.kind() == ErrorKind::Interrupted => {
                    return Ok(())
                }
                Err(e) => return Err(self.lost(doing, e)),
            }
        }
        Ok(())
    }

    /// Use `port` from now on (the old one is gone) and tell the robot to stop before anything else.
    pub fn reconnect(&mut self, port: Box<dyn SerialPort>) -> Result<(), BittleError> {
        if let Some(name) = port.name() {
            self.port_name = name;
        }
        self.port = Some(port);
        self.last = None;
        self.stop_first = true;
        self.command(Command::Stop).map(|_| ())
    }

    /// Open the same path again (the adapter came back) and tell the robot to stop.
    pub fn reopen(&mut self) -> Result<(), BittleError> {
        let fresh = OpenCatLink::open(&self.port_name, self.ack_timeout_s)?;
        let port = fresh.port.ok_or_else(|| self.not_connected())?;
        self.reconnect(port)
    }

    /// Write `token` framed and wait for its acknowledgement; any failure forgets what the robot is
    /// doing and makes the next command a stop first.
    fn transmit(&mut self, token: &str) -> Result<(), BittleError> {
        let result = self.try_transmit(token);
        if let Err(e) = &result {
            warn!(port = %self.port_name, token, error = %e, "OpenCat link failed");
            self.last = None;
            self.stop_first = true;
        }
        result
    }

    fn try_transmit(&mut self, token: &str) -> Result<(), BittleError> {
        let (Some(bytes), Some(ack)) = (frame(token), ack_byte(token)) else {
            return Err(BittleError::BadToken {
                token: token.to_string(),
            });
        };
        let Some(port) = self.port.as_mut() else {
            return Err(self.not_connected());
        };
        // A late acknowledgement of an earlier token must not pass for this one's.
        if let Err(source) = port.clear(ClearBuffer::Input) {
            return Err(self.configure_failed(&format!("clearing the input before `{token}`"), source));
        }
        if let Err(e) = port.write_all(&bytes) {
            return Err(self.lost(&format!("writing `{token}`"), e));
        }
        debug!(port = %self.port_name, token, "sent");
        self.await_ack(token, ack)
    }

    fn await_ack(&mut self, token: &str, ack: u8) -> Result<(), BittleError> {
        let doing = format!("reading the acknowledgement of `{token}`");
        let deadline = Instant::now() + duration(self.ack_timeout_s);
        let mut buf = [0u8; 64];
        loop {
            let Some(port) = self.port.as_mut() else {
                return Err(self.not_connected());
            };
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Err(self.ack_timeout(token, ack));
            }
            if let Err(source) = port.set_timeout(left) {
                return Err(self.configure_failed(&doing, source));
            }
            match port.read(&mut buf) {
                Ok(0) => return Err(self.lost(&doing, ErrorKind::UnexpectedEof.into())),
                Ok(n) if buf[..n].contains(&ack) => return Ok(()),
                Ok(_) => {}
                Err(e) if e.kind() == ErrorKind::TimedOut => return Err(self.ack_timeout(token, ack)),
                Err(e) if e.kind() == ErrorKind::Interrupted => {}
                Err(e) => return Err(self.lost(&doing, e)),
            }
        }
    }

    /// The port is gone: drop it, and say so.
    fn lost(&mut self, doing: &str, source: std::io::Error) -> BittleError {
        self.port = None;
        BittleError::LinkLost {
            port: self.port_name.clone(),
            doing: doing.to_string(),
            source,
        }
    }

    fn configure_failed(&self, doing: &str, source: serialport::Error) -> BittleError {
        BittleError::Configure {
            port: self.port_name.clone(),
            doing: doing.to_string(),
            source,
        }
    }

    fn ack_timeout(&self, token: &str, ack: u8) -> BittleError {
        BittleError::AckTimeout {
            port: self.port_name.clone(),
            token: token.to_string(),
            ack: char::from(ack),
            timeout_s: self.ack_timeout_s,
        }
    }

    fn not_connected(&self) -> BittleError {
        BittleError::NotConnected {
            port: self.port_name.clone(),
        }
    }
}

/// `seconds` as a duration, negative and non-finite values as zero.
pub(crate) fn duration(seconds: f64) -> Duration {
    Duration::try_from_secs_f64(seconds).unwrap_or(Duration::ZERO)
}
