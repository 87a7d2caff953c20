//! The one error type of the library: every failure names what is wrong and, for input, the
//! field and its allowed range, so that a caller can show it to a user as it is.

use std::fmt;

/// What went wrong.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// An input value is outside its allowed range or malformed. `field` is a dotted path such as
    /// `vehicle.axles[2].tire_stiffness_n_per_m`.
    Invalid { field: String, reason: String },
    /// The system is not asymptotically stable: no steady-state covariance or PSD exists.
    Unstable { reason: String },
    /// A numerical method did not reach the accuracy it promises (residual too large, no
    /// convergence, ill-conditioned data).
    Numerical { method: String, reason: String },
}

impl Error {
    /// An invalid-input error for `field`.
    pub fn invalid(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::Invalid {
            field: field.into(),
            reason: reason.into(),
        }
    }

    /// A numerical failure of `method`.
    pub fn numerical(method: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::Numerical {
            method: method.into(),
            reason: reason.into(),
        }
    }

    /// Prefixes the field path of an invalid-input error with `parent` (`axles[0]` becomes
    /// `vehicle.axles[0]`); other errors pass through unchanged.
    pub fn within(self, parent: &str) -> Self {
        match self {
            Error::Invalid { field, reason } => Error::Invalid {
                field: format!("{parent}.{field}"),
                reason,
            },
            other => other,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Invalid { field, reason } => write!(f, "invalid {field}: {reason}"),
            Error::Unstable { reason } => write!(f, "system not asymptotically stable: {reason}"),
            Error::Numerical { method, reason } => write!(f, "{method} failed: {reason}"),
        }
    }
}

impl std::error::Error for Error {}

/// Result with the library's error.
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that `value` is finite and within `[min, max]`; `unit` is shown in the message.
pub fn check_range(field: &str, value: f64, min: f64, max: f64, unit: &str) -> Result<()> {
    if value.is_finite() && value >= min && value <= max {
        Ok(())
    } else {
        Err(Error::invalid(
            field,
            format!("{value} {unit} is outside the allowed range {min} to {max} {unit}"),
        ))
    }
}

/// Checks that `value` is finite, strictly above `min` and at most `max`.
pub fn check_above(field: &str, value: f64, min: f64, max: f64, unit: &str) -> Result<()> {
    if value.is_finite() && value > min && value <= max {
        Ok(())
    } else {
        Err(Error::invalid(
            field,
            format!("{value} {unit} must be greater than {min} and at most {max} {unit}"),
        ))
    }
}

/// Checks that the text `value` has at most `max_chars` characters (names and descriptions are
/// shown and shared; a bound keeps a file, a link or a page from carrying megabytes of text).
pub fn check_text(field: &str, value: &str, max_chars: usize) -> Result<()> {
    let n = value.chars().count();
    if n <= max_chars {
        Ok(())
    } else {
        Err(Error::invalid(
            field,
            format!("is {n} characters long; at most {max_chars} are allowed"),
        ))
    }
}
