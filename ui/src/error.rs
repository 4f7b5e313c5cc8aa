//! Errors of the event loop and terminal setup.

use thiserror::Error;

#[derive(Debug, Error)]
pub enum UiError {
    /// Reading input or setting the terminal up failed.
    #[error("terminal i/o: {0}")]
    Io(#[from] std::io::Error),
    /// The ratatui backend failed to draw.
    #[error("drawing failed: {0}")]
    Draw(String),
}
