//! Durations a user gives in seconds (flags, environment variables, settings files), checked once where
//! they are read: a finite number, not negative (or above zero where zero would mean "give up at
//! once"), at most [`MAX_SECONDS`]. Flags ([`std::str::FromStr`]), variables and files (serde) share this
//! one parser, so `--timeout-s nan`, `SEMNAV_TIMEOUT_S=nan` and `timeout_s: .nan` are refused alike and
//! every later conversion to a [`Duration`] is safe.

use std::time::Duration;

use serde::{Deserialize, Serialize};

/// The longest duration any setting accepts, seconds: one day.
pub const MAX_SECONDS: f64 = 86_400.0;

/// Why a number of seconds was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SecondsError {
    /// The text is not a number.
    #[error("`{text}` is not a number of seconds")]
    NotANumber {
        /// The text given.
        text: String,
    },
    /// NaN or infinite.
    #[error("{value} is not a finite number of seconds")]
    NotFinite {
        /// The value given.
        value: f64,
    },
    /// Below zero.
    #[error("{value} s is negative")]
    Negative {
        /// The value given.
        value: f64,
    },
    /// Zero where a wait must be above zero.
    #[error("{value} s must be above zero")]
    NotPositive {
        /// The value given.
        value: f64,
    },
    /// Longer than [`MAX_SECONDS`].
    #[error("{value} s is longer than the maximum of {MAX_SECONDS} s (one day)")]
    TooLong {
        /// The value given.
        value: f64,
    },
}

/// A checked number of seconds, from 0 (if `ZERO_ALLOWED`, else from just above 0) to [`MAX_SECONDS`].
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, Serialize, Deserialize)]
#[serde(try_from = "f64", into = "f64")]
pub struct Seconds<const ZERO_ALLOWED: bool>(f64);

/// A timeout or deadline: above zero.
pub type PositiveSeconds = Seconds<false>;
/// A wait that may be zero (a backoff).
pub type NonNegativeSeconds = Seconds<true>;

impl<const ZERO_ALLOWED: bool> Seconds<ZERO_ALLOWED> {
    /// `value` seconds, if it is in range.
    pub fn new(value: f64) -> Result<Self, SecondsError> {
        if !value.is_finite() {
            Err(SecondsError::NotFinite { value })
        } else if value < 0.0 {
            Err(SecondsError::Negative { value })
        } else if value == 0.0 && !ZERO_ALLOWED {
            Err(SecondsError::NotPositive { value })
        } else if value > MAX_SECONDS {
            Err(SecondsError::TooLong { value })
        } else {
            Ok(Seconds(value))
        }
    }

    /// A constant: use it in a `const` item or block, where a value out of range fails the build.
    pub const fn constant(value: f64) -> Self {
        assert!(value.is_finite() && value >= 0.0);
        assert!(value <= MAX_SECONDS);
        assert!(ZERO_ALLOWED || value > 0.0);
        Seconds(value)
    }

    /// The number of seconds.
    pub fn get(self) -> f64 {
        self.0
    }

    /// As a [`Duration`].
    pub fn duration(self) -> Duration {
        Duration::from_secs_f64(self.0)
    }
}

impl<const ZERO_ALLOWED: bool> TryFrom<f64> for Seconds<ZERO_ALLOWED> {
    type Error = SecondsError;

    fn try_from(value: f64) -> Result<Self, Self::Error> {
        Seconds::new(value)
    }
}

impl<const ZERO_ALLOWED: bool> From<Seconds<ZERO_ALLOWED>> for f64 {
    fn from(s: Seconds<ZERO_ALLOWED>) -> f64 {
        s.0
    }
}

impl<const ZERO_ALLOWED: bool> std::str::FromStr for Seconds<ZERO_ALLOWED> {
    type Err = SecondsError;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let value = text.trim().parse::<f64>().map_err(|_| SecondsError::NotANumber {
            text: text.to_string(),
        })?;
        Seconds::new(value)
    }
}

impl<const ZERO_ALLOWED: bool> std::fmt::Display for Seconds<ZERO_ALLOWED> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn out_of_range_values_are_refused_by_name() {
        for text in ["nan", "NaN", "inf", "-inf", "1e300"] {
            assert!(text.parse::<PositiveSeconds>().is_err(), "{text}");
            assert!(text.parse::<NonNegativeSeconds>().is_err(), "{text}");
        }
        assert_eq!(
            "-1".parse::<NonNegativeSeconds>(),
            Err(SecondsError::Negative { value: -1.0 })
        );
        assert_eq!(
            "0".parse::<PositiveSeconds>(),
            Err(SecondsError::NotPositive { value: 0.0 })
        );
        assert_eq!(
            "ten".parse::<PositiveSeconds>(),
            Err(SecondsError::NotANumber { text: "ten".into() })
        );
        assert_eq!(
            "86400.5".parse::<PositiveSeconds>(),
            Err(SecondsError::TooLong { value: 86400.5 })
        );
    }

    #[test]
    fn in_range_values_convert_to_durations() {
        assert_eq!(
            "0".parse::<NonNegativeSeconds>().map(|s| s.duration()),
            Ok(Duration::ZERO)
        );
        assert_eq!(
            " 0.25 ".parse::<PositiveSeconds>().map(|s| s.duration()),
            Ok(Duration::from_millis(250))
        );
        assert_eq!(
            PositiveSeconds::new(MAX_SECONDS).map(|s| s.duration()),
            Ok(Duration::from_secs(86_400))
        );
    }

    #[test]
    fn settings_files_are_checked_by_the_same_rule() {
        let nan: Result<PositiveSeconds, _> = serde_norway::from_str(".nan");
        assert!(nan.unwrap_err().to_string().contains("not a finite number"));
        let negative: Result<NonNegativeSeconds, _> = serde_norway::from_str("-1");
        assert!(negative.unwrap_err().to_string().contains("negative"));
        let ok: PositiveSeconds = serde_norway::from_str("2").unwrap();
        assert_eq!(ok.get(), 2.0);
    }
}
