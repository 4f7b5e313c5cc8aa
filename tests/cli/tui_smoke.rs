//! End to end: the real `shearbox` binary in a tmux pseudo-terminal. Keys go in with
//! `send-keys`, screens come out with `capture-pane`, and after the binary exits the shell
//! behind it reports the exit code and the terminal modes, so a terminal left raw or in
//! the alternate screen fails the test. Skipped, with a message, when tmux is missing.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::thread;
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_shearbox");

/// Genesis and every wait are bounded by this, so a hang fails instead of stalling CI.
const WAIT: Duration = Duration::from_secs(45);

/// Skips (with a message) where tmux is missing, except in CI (`CI` set, as .ci/run and
/// the usual CI services do), where a missing tmux fails the test instead of passing it
/// unchecked.
fn tmux_missing() -> bool {
    let found = Command::new("tmux")
        .arg("-V")
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        assert!(
            std::env::var_os("CI").is_none(),
            "tmux is not installed: the terminal smoke tests cannot run, and CI must not pass them unchecked (install tmux)"
        );
        eprintln!("skipping the terminal smoke test: tmux is not installed");
    }
    !found
}

/// One tmux server of our own (its own socket), killed when dropped.
struct Pane {
    socket: String,
}

impl Pane {
    /// Starts `shell` (a `sh -c` line) in a detached session of `cols` × `rows`.
    fn start(name: &str, cols: u16, rows: u16, dir: &Path, shell: &str) -> Pane {
        let pane = Pane {
            socket: format!("shearbox-{name}-{}", std::process::id()),
        };
        let (x, y) = (cols.to_string(), rows.to_string());
        let dir = dir.to_string_lossy().into_owned();
        let out = pane.tmux(&[
            "new-session",
            "-d",
            "-s",
            "smoke",
            "-x",
            &x,
            "-y",
            &y,
            "-c",
            &dir,
            shell,
        ]);
        assert!(out.status.success(), "tmux new-session: {out:?}");
        pane
    }

    fn tmux(&self, args: &[&str]) -> Output {
        Command::new("tmux")
            .arg("-L")
            .arg(&self.socket)
            .args(args)
            .output()
            .expect("tmux runs")
    }

    fn screen(&self) -> String {
        let out = self.tmux(&["capture-pane", "-p", "-t", "smoke"]);
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    fn format(&self, f: &str) -> String {
        let out = self.tmux(&["display-message", "-p", "-t", "smoke", f]);
        String::from_utf8_lossy(&out.stdout).trim().to_string()
    }

    fn keys(&self, keys: &[&str]) {
        let mut args = vec!["send-keys", "-t", "smoke"];
        args.extend_from_slice(keys);
        assert!(self.tmux(&args).status.success());
    }

    /// Waits until the screen satisfies `ok`; panics with the last screen after `WAIT`.
    fn wait(&self, what: &str, ok: impl Fn(&str) -> bool) -> String {
        let t0 = Instant::now();
        loop {
            let s = self.screen();
            if ok(&s) {
                return s;
            }
            assert!(
                t0.elapsed() < WAIT,
                "timed out waiting for {what}; the screen:\n{s}"
            );
            thread::sleep(Duration::from_millis(100));
        }
    }

    fn wait_for(&self, text: &str) -> String {
        self.wait(text, |s| s.contains(text))
    }

    /// Waits for one capture that holds every text: tmux can be captured halfway through
    /// a frame, so a capture that shows the first line may not yet show the rest.
    fn wait_for_all(&self, texts: &[&str]) -> String {
        let what = format!("all of {texts:?}");
        self.wait(&what, |s| texts.iter().all(|t| s.contains(t)))
    }

    /// After the binary exits: exit code 0, the main screen back, cooked mode with echo.
    fn assert_exited_cleanly(&self) {
        self.assert_exited_with(0);
    }

    fn assert_exited_with(&self, code: i32) {
        let s = self.wait("the exit code", |s| s.contains("EXIT="));
        assert!(
            s.contains(&format!("EXIT={code}")),
            "expected exit {code}:\n{s}"
        );
        let modes = self.wait("the terminal modes", |s| s.contains("MODES-END"));
        assert!(
            modes.lines().any(|l| l.trim() == "icanon")
                && modes.lines().any(|l| l.trim() == "echo"),
            "the terminal was left raw:\n{modes}"
        );
        assert_eq!(
            self.format("#{alternate_on}"),
            "0",
            "still in the alternate screen"
        );
        assert_eq!(
            self.format("#{cursor_flag}"),
            "1",
            "the cursor is still hidden"
        );
    }
}

impl Drop for Pane {
    fn drop(&mut self) {
        // tmux leaves its socket file behind when the server is killed.
        let socket = self.format("#{socket_path}");
        let _ = self.tmux(&["kill-server"]);
        if !socket.is_empty() {
            let _ = std::fs::remove_file(socket);
        }
    }
}

/// The tiny scene of the tests: about 430 particles, a genesis of a second or two.
fn write_tiny_scene(dir: &Path, max_shear_mm: f64) {
    std::fs::write(
        dir.join("tiny.toml"),
        format!(
            "name = \"tiny\"\nquality = \"draft\"\n\
             [specimen]\nlength_mm = 20.0\nheight_mm = 8.0\ndmin_mm = 0.5\ndmax_mm = 0.75\n\
             [joint]\nprofile = \"planar\"\nmethod = \"smooth-joint\"\n\
             [test]\nmax_shear_mm = {max_shear_mm}\n"
        ),
    )
    .unwrap();
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shearbox-tui-smoke-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `shearbox ARGS`, then the exit code and the terminal's canonical and echo modes, one a
/// line; the pane stays open a while so the test can read it.
fn shell_line(args: &str) -> String {
    format!(
        "{BIN} {args}; echo EXIT=$?; stty -a | tr ' ;' '\\n\\n' | grep -x -e icanon -e -icanon -e echo -e -echo; \
         echo MODES-END; sleep 60"
    )
}

/// Braille dots other than the blank pattern: a curve or a picture was drawn.
fn has_braille(s: &str) -> bool {
    s.chars().any(|c| ('\u{2801}'..='\u{28FF}').contains(&c))
}

#[test]
fn run_screen_pauses_shows_help_and_quits_after_asking() {
    if tmux_missing() {
        return;
    }
    let dir = temp_dir("keys");
    let pane = Pane::start(
        "keys",
        100,
        30,
        &dir,
        &shell_line("run planar-genesis --quality draft --max-shear-mm 0.05"),
    );
    // The run screen comes up at once; the specimen is prepared behind it.
    pane.wait_for_all(&[
        "planar-genesis · draft · CNL 1 MPa",
        "shear stress (MPa)",
        "normal displacement (mm)",
    ]);
    let s = pane.wait_for("preparing the specimen");
    assert!(s.lines().next().unwrap().ends_with("· preparing"), "{s}");

    // A pause while the specimen is made waits for it; the header says both.
    pane.keys(&["Space"]);
    pane.wait_for("· preparing, paused");
    pane.keys(&["?"]);
    pane.wait_for_all(&[" Keys ", "pause / resume"]);
    pane.keys(&["Escape"]);
    pane.wait("the help to close", |s| !s.contains(" Keys "));

    // A run in progress: q asks first, y quits.
    pane.keys(&["q"]);
    pane.wait_for("Quit?");
    pane.keys(&["y"]);
    pane.assert_exited_cleanly();
}

#[test]
fn a_short_run_draws_its_curves_finishes_and_writes_results() {
    if tmux_missing() {
        return;
    }
    let dir = temp_dir("finish");
    // Genesis and 0.3 mm of shear take a few seconds.
    write_tiny_scene(&dir, 0.3);
    let pane = Pane::start("finish", 80, 24, &dir, &shell_line("run tiny.toml"));
    // The curve (braille cells) is asked for in the same capture as the rest.
    pane.wait("the finished run with its curve", |s| {
        s.contains("· finished") && s.contains("peak τ") && has_braille(s)
    });
    for f in ["history.csv", "summary.json", "scene.toml"] {
        assert!(dir.join("out/tiny").join(f).exists(), "{f} not written");
    }
    // A finished run: q quits without asking.
    pane.keys(&["q"]);
    pane.assert_exited_cleanly();
}

#[test]
fn home_lists_presets_and_recent_runs() {
    if tmux_missing() {
        return;
    }
    let dir = temp_dir("home");
    let run = dir.join("out/earlier");
    std::fs::create_dir_all(&run).unwrap();
    std::fs::write(
        run.join("summary.json"),
        r#"{"peak_shear_stress_mpa": 2.75, "finished": true}"#,
    )
    .unwrap();
    let pane = Pane::start("home", 160, 48, &dir, &shell_line(""));
    pane.wait_for_all(&[
        "Direct shear presets",
        "sawtooth25-genesis",
        "Laboratory tests",
        "uniaxial-compression",
        "brazilian-disc",
        "biaxial-compression",
        "out/earlier",
        "peak τ 2.75 MPa",
    ]);
    pane.keys(&["q"]);
    pane.assert_exited_cleanly();
}

#[test]
fn ctrl_c_quits_at_once_and_restores_the_terminal() {
    if tmux_missing() {
        return;
    }
    let dir = temp_dir("ctrl-c");
    write_tiny_scene(&dir, 9.0);
    let pane = Pane::start("ctrl-c", 80, 24, &dir, &shell_line("run tiny.toml"));
    pane.wait("the shear to start", |s| s.contains("shearing at"));
    pane.keys(&["C-c"]);
    pane.assert_exited_cleanly();
}

#[test]
fn an_interrupt_from_outside_restores_the_terminal() {
    if tmux_missing() {
        return;
    }
    let dir = temp_dir("sigint");
    write_tiny_scene(&dir, 9.0);
    let pane = Pane::start("sigint", 80, 24, &dir, &shell_line("run tiny.toml"));
    pane.wait_for("tiny · draft");
    // The pane runs `sh -c`; the binary is its child.
    let shell = pane.format("#{pane_pid}");
    let child = Command::new("pgrep")
        .args(["-P", &shell])
        .output()
        .expect("pgrep runs");
    let pid = String::from_utf8_lossy(&child.stdout).trim().to_string();
    assert!(!pid.is_empty(), "no child of the pane's shell {shell}");
    let killed = Command::new("kill").args(["-INT", &pid]).status().unwrap();
    assert!(killed.success());
    pane.assert_exited_with(130);
}

/// Types into the focused form field after clearing it (tmux sends the text literally).
fn retype(pane: &Pane, text: &str) {
    pane.keys(&["DC"]);
    pane.keys(&["-l", text]);
}

#[test]
fn a_lab_test_from_home_runs_shows_its_result_and_joins_the_recent_runs() {
    if tmux_missing() {
        return;
    }
    let dir = temp_dir("lab");
    let pane = Pane::start("lab", 80, 24, &dir, &shell_line(""));
    pane.wait_for("Laboratory tests");
    // The lab group, its first test: uniaxial compression, on a tiny 6 × 12 mm sample.
    pane.keys(&["Tab"]);
    pane.keys(&["Enter"]);
    pane.wait_for("preset uniaxial-compression");
    retype(&pane, "6");
    pane.keys(&["Down"]);
    retype(&pane, "12");
    pane.keys(&["Down"]);
    retype(&pane, "0.4");
    pane.keys(&["Down"]);
    retype(&pane, "0.6");
    // Platen velocity, material, seed, then the start button.
    for _ in 0..4 {
        pane.keys(&["Down"]);
    }
    pane.keys(&["Enter"]);
    pane.wait_for_all(&["axial stress (MPa)", "axial strain (%)"]);
    let s = pane.wait_for_all(&["· finished", "UCS", "peak σ"]);
    assert!(!s.contains("shear stress"), "{s}");
    let out = dir.join("out/uniaxial-6x12mm-d0.4-seed1");
    for f in ["curve.csv", "summary.json", "spec.json"] {
        assert!(out.join(f).exists(), "{f} not written");
    }
    // Home again: the list was read anew and holds the test with its UCS.
    pane.keys(&["Escape"]);
    pane.wait_for_all(&["out/uniaxial-6x12mm-d0.4-seed1", "UCS "]);
    pane.keys(&["q"]);
    pane.assert_exited_cleanly();
}

/// `run --batch` on a terminal draws one progress bar redrawn in place (not a line every
/// two seconds, which is what a pipe or a log gets: tests/cli/cli_batch.rs), and clears it
/// before the result line.
#[test]
fn a_batch_run_on_a_terminal_shows_one_progress_bar_then_its_result() {
    if tmux_missing() {
        return;
    }
    let dir = temp_dir("bar");
    write_tiny_scene(&dir, 1.0);
    let pane = Pane::start(
        "bar",
        160,
        30,
        &dir,
        &shell_line("run tiny.toml --batch --out out"),
    );
    let s = pane.wait("the bar while shearing", |s| {
        s.contains('█') && s.contains("Shearing  shear")
    });
    assert_eq!(
        s.lines().filter(|l| l.contains("steps/s  ETA")).count(),
        1,
        "one bar, redrawn in place:\n{s}"
    );
    let s = pane.wait_for("peak τ");
    assert!(
        !s.lines().any(|l| l.contains("steps/s  ETA")),
        "the bar is cleared before the result:\n{s}"
    );
    pane.assert_exited_cleanly();
}
