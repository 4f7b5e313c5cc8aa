//! The threads the workbench starts, and what their panics say.

/// Names of the threads this module starts; the panic filter in `tui.rs` keeps their
/// panics off the screen (they become a Failed status instead).
pub const THREAD_PREFIX: &str = "shearbox-";

pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}
