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
                msg.push_str(": ");
                msg.push_str(&cause.to_string());
            }
            eprintln!("error: {msg}");
            std::process::ExitCode::from(2)
        }
    }
}
