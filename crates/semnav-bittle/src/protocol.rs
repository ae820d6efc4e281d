//! The OpenCat serial protocol as far as semnav uses it: 115200 8N1, ASCII tokens ending in `\n` (the
//! commands' tokens are [`Command::token`]), and the acknowledgement, the token's first letter, that
//! the firmware sends back when a command completes.

use semnav_mission::motion::Command;

/// The NyBoard's baud rate (8 data bits, no parity, one stop bit).
pub const BAUD_RATE: u32 = 115_200;

/// The rest posture's token (not a [`Command`]: the follower never asks for it).
pub const REST_TOKEN: &str = "krest";

/// The bytes to send for `token`: the token and `\n`; `None` for an empty token or one with a line
/// break.
pub fn frame(token: &str) -> Option<Vec<u8>> {
    if token.is_empty() || token.contains(['\n', '\r']) {
        return None;
    }
    let mut bytes = Vec::with_capacity(token.len() + 1);
    bytes.extend_from_slice(token.as_bytes());
    bytes.push(b'\n');
    Some(bytes)
}

/// The byte the firmware answers `token` with: its first letter.
pub fn ack_byte(token: &str) -> Option<u8> {
    token.as_bytes().first().copied()
}

/// The command a token stands for, if it is one of [`Command`]'s.
pub fn command_of(token: &str) -> Option<Command> {
    [
        Command::WalkForward,
        Command::TurnLeft,
        Command::TurnRight,
        Command::Stop,
    ]
    .into_iter()
    .find(|c| c.token() == token)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_are_framed_with_a_newline_and_acked_with_their_first_letter() {
        assert_eq!(frame("kwkF").as_deref(), Some(&b"kwkF\n"[..]));
        assert_eq!(frame(""), None);
        assert_eq!(frame("kwkF\nkbalance"), None);
        assert_eq!(ack_byte("kbalance"), Some(b'k'));
        assert_eq!(ack_byte("d"), Some(b'd'));
        assert_eq!(command_of("kvtL"), Some(Command::TurnLeft));
        assert_eq!(command_of("kbalance"), Some(Command::Stop));
        assert_eq!(command_of(REST_TOKEN), None);
    }
}
