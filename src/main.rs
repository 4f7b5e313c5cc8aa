//! The `shearbox` binary: command-line front end, batch runs and the terminal workbench.
//! It joins the engine library, the `render` crate and the `ui` crate, and is the only
//! user of `ui`. The library uses `render` too (`figures`, `snapshot`, `study::figures`,
//! behind the `figures` feature); neither `render` nor `ui` depends on the engine.

mod app;

fn main() -> std::process::ExitCode {
    match app::main() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            // One clear line (the chain of causes joined) and a non-zero exit.
            let mut msg = e.to_string();
            for cause in e.chain().skip(1) {
                // An error that prints its source already (thiserror's `{0}`) would
                // otherwise show the same words twice.
                let cause = cause.to_string();
                if !msg.contains(&cause) {
                    msg.push_str(": ");
                    msg.push_str(&cause);
                }
            }
            eprintln!("error: {msg}");
            std::process::ExitCode::from(2)
        }
    }
}
