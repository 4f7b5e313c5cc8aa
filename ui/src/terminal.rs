//! Raw mode and the alternate screen, restored on every way out.
//!
//! The guard's `Drop` covers normal returns, `?` errors and unwinding panics; the panic
//! hook restores the terminal *before* the message is printed, or it would be lost in the
//! alternate screen. Ctrl-C in raw mode is a key event, handled in `keys`.

use std::io::{self, Stdout, stdout};
use std::sync::Once;

use crossterm::cursor::{Hide, Show};
use crossterm::execute;
use crossterm::terminal::{
    EnterAlternateScreen, LeaveAlternateScreen, disable_raw_mode, enable_raw_mode,
};
use ratatui::Terminal;
use ratatui::backend::CrosstermBackend;

/// The terminal the interface draws to.
pub type CrosstermTerminal = Terminal<CrosstermBackend<Stdout>>;

/// Owns the set-up terminal; dropping it restores the user's shell.
pub struct TerminalGuard {
    terminal: CrosstermTerminal,
}

static PANIC_HOOK: Once = Once::new();

/// Leaves the alternate screen, shows the cursor, ends raw mode. Safe to call twice.
pub fn restore_terminal() -> io::Result<()> {
    let screen = execute!(stdout(), LeaveAlternateScreen, Show);
    let raw = disable_raw_mode();
    screen.and(raw)
}

/// Installs (once per process) a panic hook that restores the terminal, then runs the
/// previous hook so the panic message and backtrace print as usual.
pub fn install_panic_hook() {
    PANIC_HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            let _ = restore_terminal();
            previous(info);
        }));
    });
}

impl TerminalGuard {
    /// Enters raw mode and the alternate screen. If a step fails, what was done is undone.
    pub fn new() -> io::Result<Self> {
        install_panic_hook();
        enable_raw_mode()?;
        let set_up = (|| {
            execute!(stdout(), EnterAlternateScreen, Hide)?;
            let mut terminal = Terminal::new(CrosstermBackend::new(stdout()))?;
            terminal.clear()?;
            Ok(terminal)
        })();
        match set_up {
            Ok(terminal) => Ok(TerminalGuard { terminal }),
            Err(e) => {
                let _ = restore_terminal();
                Err(e)
            }
        }
    }

    pub fn terminal(&mut self) -> &mut CrosstermTerminal {
        &mut self.terminal
    }
}

impl Drop for TerminalGuard {
    fn drop(&mut self) {
        let _ = restore_terminal();
    }
}
