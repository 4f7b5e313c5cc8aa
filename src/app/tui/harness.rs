//! The engine thread driven by a test: commands in, telemetry folded into a run view.

use std::path::PathBuf;
use std::sync::mpsc::{self, Receiver, Sender};
use std::thread::{self, JoinHandle};
use std::time::{Duration, Instant};

use shearbox_ui::{Command, RunLayout, RunView, Telemetry};

use super::controller::{Launch, spawn};

/// A fresh folder under the system's temporary one (not created).
pub fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shearbox-engine-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

pub struct Harness {
    pub commands: Sender<Command>,
    pub telemetry: Receiver<Telemetry>,
    pub engine: JoinHandle<Option<String>>,
    pub view: RunView,
    pub notices: Vec<String>,
}

impl Harness {
    /// The engine on one thread, its form runs going to a folder of their own.
    pub fn start(first: Option<Launch>) -> Self {
        Harness::start_in(first, temp_dir("out"))
    }

    pub fn start_in(first: Option<Launch>, out_root: PathBuf) -> Self {
        let (ttx, trx) = mpsc::channel();
        let (ctx, crx) = mpsc::channel();
        let engine = spawn(1, first, out_root, ttx, crx, Duration::from_millis(20)).unwrap();
        Harness {
            commands: ctx,
            telemetry: trx,
            engine,
            view: RunView::new("test", RunLayout::default()),
            notices: Vec::new(),
        }
    }

    pub fn send(&self, c: Command) {
        self.commands.send(c).unwrap();
    }

    /// Applies messages until one satisfies `done`; returns that one.
    pub fn until(&mut self, what: &str, done: impl Fn(&Telemetry) -> bool) -> Telemetry {
        let deadline = Instant::now() + Duration::from_secs(120);
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            let t = self.telemetry.recv_timeout(left).unwrap_or_else(|e| {
                panic!("no message for {what}: {e}; notices {:?}", self.notices)
            });
            if let Some(n) = &t.notice {
                self.notices.push(n.clone());
            }
            self.view.apply(t.clone());
            if done(&t) {
                return t;
            }
        }
    }

    pub fn quit(self) {
        self.send(Command::Quit);
        let t0 = Instant::now();
        while !self.engine.is_finished() {
            assert!(
                t0.elapsed() < Duration::from_secs(2),
                "the engine ignored Quit"
            );
            thread::sleep(Duration::from_millis(5));
        }
        assert_eq!(self.engine.join().unwrap(), None);
    }
}

pub fn noticed(h: &Harness, part: &str) -> bool {
    h.notices.iter().any(|n| n.contains(part))
}
