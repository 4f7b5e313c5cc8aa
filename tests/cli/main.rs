//! Tests of the `shearbox` binary as a user drives it: batch runs and their folders, bad
//! inputs, study files and cluster shards, the documented outputs, VTK export and the TUI
//! under tmux. They need the `cli` feature (the binary).

mod cli_bad_inputs;
mod cli_batch;
mod lab_resume;
mod outputs_documented;
mod study_cluster;
mod study_files;
mod tui_smoke;
mod vtk_export;
