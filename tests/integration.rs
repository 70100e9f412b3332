//! Every integration test but the soak, in one test binary.
//!
//! Each test binary links the whole egui/wgpu stack (hundreds of MB with debug info); one binary
//! instead of eighteen saves CI most of its link time. The files stay one topic each; this root
//! only names them. The soak keeps a binary of its own so that its memory figures are its own.

mod common;

mod app;
mod app_brdf_fit_check;
mod app_brdf_models;
mod app_brdf_plots;
mod app_camera;
mod app_files;
mod app_glsl_models;
mod app_keys;
mod app_match;
mod app_models;
mod app_undo;
mod architecture;
mod brdf_lobe_3d;
mod brdf_slice;
mod brdf_windows;
mod cli;
mod cli_plot;
mod cli_report;
mod dialogs;
mod docs;
mod drag_bench;
mod first_minutes;
mod fuzz_corpus;
mod gpu_reference;
mod hostile_inputs;
mod inspector;
mod logging;
mod model_albedo;
mod model_brdf;
mod model_curves;
mod model_difference;
mod model_examples;
mod model_files;
mod model_fit_table;
mod model_floor;
mod model_glsl;
mod no_blocking;
mod panel;
mod plots;
mod preview;
mod report;
mod report_window;
mod resources;
mod scene_files;
mod shading_props;
mod shots;
mod shots_first_minutes;
mod stability;
mod stability_window;
mod timing;
mod view_modes;
mod viewport_path;
mod walkthrough;
