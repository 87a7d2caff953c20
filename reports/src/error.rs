//! The report's one error type. Each variant prints as one line that names the file, the line
//! or the field at fault, so that the binary can show it to the user as it is.

use std::fmt;

/// What stopped a report.
#[derive(Debug)]
pub enum ReportError {
    /// The command line is wrong.
    Usage(String),
    /// The scenario file could not be read, parsed or analysed.
    Scenario {
        path: String,
        error: truckride::Error,
    },
    /// A computation behind one section failed.
    Analysis {
        section: String,
        error: truckride::Error,
    },
    /// The measured-PSD CSV file is malformed; `line` counts from 1 (0: the file as a whole).
    Measured {
        path: String,
        line: usize,
        message: String,
    },
    /// Reading or writing a file failed.
    Io { path: String, message: String },
    /// Drawing a figure failed.
    Render(String),
}

impl ReportError {
    /// Process exit code: 2 for command-line errors, 1 for everything else.
    pub fn exit_code(&self) -> u8 {
        match self {
            ReportError::Usage(_) => 2,
            _ => 1,
        }
    }

    /// Wraps a core error of the computation behind `section`.
    pub fn analysis(section: &str) -> impl FnOnce(truckride::Error) -> ReportError + '_ {
        move |error| ReportError::Analysis {
            section: section.into(),
            error,
        }
    }

    /// An I/O error on `path`.
    pub fn io(path: &std::path::Path, e: std::io::Error) -> ReportError {
        ReportError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        }
    }
}

impl fmt::Display for ReportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReportError::Usage(m) => write!(f, "{m} (see --help)"),
            ReportError::Scenario { path, error } => write!(f, "scenario {path}: {error}"),
            ReportError::Analysis { section, error } => write!(f, "{section}: {error}"),
            ReportError::Measured {
                path,
                line: 0,
                message,
            } => write!(f, "measured PSD {path}: {message}"),
            ReportError::Measured {
                path,
                line,
                message,
            } => write!(f, "measured PSD {path} line {line}: {message}"),
            ReportError::Io { path, message } => write!(f, "{path}: {message}"),
            ReportError::Render(m) => write!(f, "drawing failed: {m}"),
        }
    }
}

impl std::error::Error for ReportError {}

impl<E: std::error::Error + Send + Sync> From<plotters::drawing::DrawingAreaErrorKind<E>>
    for ReportError
{
    fn from(e: plotters::drawing::DrawingAreaErrorKind<E>) -> Self {
        ReportError::Render(e.to_string())
    }
}
