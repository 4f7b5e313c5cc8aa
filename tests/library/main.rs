//! Tests of the engine library alone (no terminal, no pictures: they build and run with
//! `--no-default-features`): contact laws and integration against closed forms, bonded rock
//! against Table 2, the direct shear rig against Patton, criteria, profiles, scenes,
//! studies and run folders. One test binary, so `cargo test` links it once and its tests
//! share the cores instead of running file after file.

mod bonded_rock;
mod common;
mod criteria_barton_choubey;
mod criteria_fit;
mod criteria_ladanyi_archambault;
mod criteria_patton;
mod determinism;
mod direct_shear;
mod engine_core;
mod engine_precision;
mod graded_resolution;
mod joint_calibration_resume;
mod lab_interface;
mod profiles_builtin;
mod profiles_geometry;
mod profiles_load;
mod profiles_parse_fuzz;
mod rolling_resistance;
mod run_folder_integrity;
mod scene_files;
mod scenes;
mod smooth_joint_defaults;
mod smooth_joint_stiffness;
mod stability;
mod study_ci;
mod study_frontier;
mod study_resume;
mod study_specimens;
mod study_time_limit;
