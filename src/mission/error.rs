//! What can be wrong with a mission: every problem with its place (file, line, column, key).

use std::fmt;
use std::path::PathBuf;

/// One problem in a mission file.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// 1-based line, when it could be located.
    pub line: Option<usize>,
    /// 1-based column, when it could be located.
    pub column: Option<usize>,
    /// Dotted key path (`vehicle.sized.specific_impulse_s`), empty for syntax errors.
    pub key: String,
    /// What is wrong and what is allowed.
    pub message: String,
}

/// A mission file that cannot be used, with every problem found.
#[derive(Debug, Clone, PartialEq)]
pub struct MissionError {
    /// The file.
    pub path: PathBuf,
    /// The problems, in file order where known.
    pub problems: Vec<Problem>,
}

impl MissionError {
    /// The problems of `path`, sorted into file order (unplaced ones last).
    pub fn new(path: PathBuf, mut problems: Vec<Problem>) -> Self {
        problems.sort_by_key(|p| (p.line.unwrap_or(usize::MAX), p.column));
        Self { path, problems }
    }
}

impl fmt::Display for MissionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = self.problems.len();
        writeln!(
            f,
            "{} has {n} problem{}:",
            self.path.display(),
            if n == 1 { "" } else { "s" }
        )?;
        for p in &self.problems {
            write!(f, "  {}", self.path.display())?;
            if let Some(line) = p.line {
                write!(f, ":{line}")?;
                if let Some(col) = p.column {
                    write!(f, ":{col}")?;
                }
            }
            if p.key.is_empty() {
                writeln!(f, ": {}", p.message)?;
            } else {
                writeln!(f, ": `{}`: {}", p.key, p.message)?;
            }
        }
        Ok(())
    }
}

impl std::error::Error for MissionError {}

/// Failure to load a mission.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file cannot be read (missing, not a regular file, too large, not UTF-8).
    #[error(transparent)]
    Read(#[from] crate::input::InputError),
    /// The file is not a valid mission.
    #[error("{0}")]
    Invalid(MissionError),
}
