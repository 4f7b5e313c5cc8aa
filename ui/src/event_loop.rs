//! The one loop that merges input events, engine telemetry and a fixed tick.
//!
//! It waits on input for at most what is left of the tick (`poll(tick - elapsed)`), then
//! drains the telemetry channel without blocking and redraws, so the screen refreshes at
//! the tick rate whatever the engine does, and a key is answered at once.

use std::io;
use std::sync::mpsc::{Receiver, Sender, TryRecvError};
use std::time::{Duration, Instant};

use crossterm::event::{self, Event};
use ratatui::Terminal;
use ratatui::backend::Backend;

use crate::app::App;
use crate::command::Command;
use crate::error::UiError;
use crate::keys::handle_event;
use crate::screens::{draw, is_too_small};
use crate::telemetry::Telemetry;

/// Where input events come from: the real terminal, or a script in tests.
pub trait EventSource {
    /// Waits up to `timeout` for an event; true when `read` will not block.
    fn poll(&mut self, timeout: Duration) -> io::Result<bool>;
    fn read(&mut self) -> io::Result<Event>;
}

/// crossterm's global event queue.
#[derive(Debug, Default, Clone, Copy)]
pub struct CrosstermEvents;

impl EventSource for CrosstermEvents {
    fn poll(&mut self, timeout: Duration) -> io::Result<bool> {
        event::poll(timeout)
    }

    fn read(&mut self) -> io::Result<Event> {
        event::read()
    }
}

/// A 30 Hz tick: smooth enough for the charts, a small share of a core.
pub const DEFAULT_TICK: Duration = Duration::from_millis(33);

/// Runs the interface on the real terminal until a `Quit` command. See [`run_app_with`].
pub fn run_app<B: Backend>(
    terminal: &mut Terminal<B>,
    app: &mut App,
    telemetry_rx: &Receiver<Telemetry>,
    command_tx: &Sender<Command>,
    tick: Duration,
) -> Result<(), UiError> {
    run_app_with(
        terminal,
        app,
        telemetry_rx,
        command_tx,
        tick,
        &mut CrosstermEvents,
    )
}

/// Runs the interface with any event source. Every command is sent to `command_tx`
/// (`Quit` last, just before returning). A closed command channel is not an error: the
/// app notes it and keeps showing what it has, so the user still sees a crash message.
pub fn run_app_with<B: Backend, E: EventSource>(
    terminal: &mut Terminal<B>,
    app: &mut App,
    telemetry_rx: &Receiver<Telemetry>,
    command_tx: &Sender<Command>,
    tick: Duration,
    events: &mut E,
) -> Result<(), UiError> {
    let mut last_tick = Instant::now();
    let mut dirty = true;
    loop {
        if dirty {
            terminal
                .draw(|frame| {
                    app.too_small = is_too_small(frame.area());
                    draw(app, frame)
                })
                .map_err(|e| UiError::Draw(e.to_string()))?;
            dirty = false;
        }
        let timeout = tick.saturating_sub(last_tick.elapsed());
        if events.poll(timeout)? {
            let event = events.read()?;
            // A resize needs nothing but a redraw: ratatui resizes its buffers on draw.
            if let Some(command) = handle_event(app, &event) {
                send(app, command_tx, command);
            }
            dirty = true;
        }
        if app.should_quit {
            return Ok(());
        }
        if last_tick.elapsed() >= tick {
            drain_telemetry(app, telemetry_rx);
            last_tick = Instant::now();
            dirty = true;
        }
    }
}

/// Applies every waiting message; each is cheap (an append and a few numbers), so nothing
/// is skipped and the history stays whole.
pub fn drain_telemetry(app: &mut App, telemetry_rx: &Receiver<Telemetry>) {
    loop {
        match telemetry_rx.try_recv() {
            Ok(t) => app.apply_telemetry(t),
            Err(TryRecvError::Empty) => return,
            Err(TryRecvError::Disconnected) => {
                app.on_engine_gone();
                return;
            }
        }
    }
}

fn send(app: &mut App, command_tx: &Sender<Command>, command: Command) {
    let quitting = command == Command::Quit;
    if command_tx.send(command).is_err() && !quitting {
        app.notice = Some("the engine is not listening: its command channel is closed".into());
    }
}
