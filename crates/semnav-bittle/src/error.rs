//! The typed errors of the Bittle link and body: each names the serial port and what was being done.

use std::io;

/// What went wrong talking to a Bittle.
#[derive(Debug, thiserror::Error)]
pub enum BittleError {
    /// The port could not be opened (or a pseudo-terminal pair could not be made).
    #[error("cannot open the serial port {port}: {source}")]
    Open {
        /// The port's path.
        port: String,
        /// Why.
        #[source]
        source: serialport::Error,
    },
    /// The port could not be set up (its read timeout, clearing its input).
    #[error("cannot configure the serial port {port} while {doing}: {source}")]
    Configure {
        /// The port's path.
        port: String,
        /// What the link was doing.
        doing: String,
        /// Why.
        #[source]
        source: serialport::Error,
    },
    /// The port went away: a write or read failed, or the other end hung up.
    #[error("lost the serial port {port} while {doing}: {source}")]
    LinkLost {
        /// The port's path.
        port: String,
        /// What the link was doing, e.g. "writing `kwkF`".
        doing: String,
        /// The I/O error.
        #[source]
        source: io::Error,
    },
    /// The firmware did not acknowledge a token in time: the port is there but silent.
    #[error("no acknowledgement `{ack}` of `{token}` from {port} within {timeout_s} s")]
    AckTimeout {
        /// The port's path.
        port: String,
        /// The token sent.
        token: String,
        /// The byte expected back, as a character.
        ack: char,
        /// How long the link waited, seconds.
        timeout_s: f64,
    },
    /// A command was asked for after the link was lost and before it was reconnected.
    #[error("no link to the Bittle on {port}: it was lost and has not been reconnected")]
    NotConnected {
        /// The port's path.
        port: String,
    },
    /// A token that cannot be framed: empty, or holding a line break.
    #[error("`{token:?}` is not an OpenCat token (empty, or with a line break)")]
    BadToken {
        /// The token.
        token: String,
    },
}
