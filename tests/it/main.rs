//! The integration tests, one module per subject, in one binary: one link instead of forty,
//! which is most of a clean build's time. The fuzzer (its own allocator count and panic
//! hook) and the pseudo-terminal end-to-end tests are binaries of their own.

mod export_support;
mod hydro_common;
mod stability_common;
mod tui_support;

mod bad_inputs;
mod check_cli;
mod check_cuts;
mod check_freighter;
mod check_offsets;
mod cli;
mod cli_conventions;
mod cli_fit;
mod export_body_plan;
mod export_curves;
mod export_cuts;
mod export_docs;
mod export_dxf;
mod export_lines;
mod fair_sections;
mod fit_props;
mod hull_file;
mod hydro_barge;
mod hydro_cli;
mod hydro_perf;
mod hydro_props;
mod hydro_real;
mod hydro_wigley;
mod import;
mod import_formats;
mod import_layouts;
mod loft_manifold;
mod loft_mesh;
mod loft_table;
mod no_panic;
mod robustness;
mod spline_fit;
mod stability_box;
mod stability_cli;
mod stability_mesh;
mod stability_props;
mod stability_trim;
mod stability_units;
mod stability_wigley;
mod tui_docs;
mod tui_editor;
mod tui_panes;
mod tui_snapshots;
mod tui_update;
