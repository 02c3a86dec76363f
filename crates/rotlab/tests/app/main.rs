//! Every test that links the app, in one binary: linking egui, wgpu and kittest once instead of
//! once per file was most of the suite's build time (docs/decisions.md). Each module is one
//! subject; `cargo test -p rotlab --test app links::` runs one of them.

mod cli;
mod common;
mod contrast;
mod figures;
mod fonts;
mod keyboard;
mod layout;
mod lessons;
mod links;
mod parallel_dom;
mod practice;
mod practice_matrices;
mod practice_quaternions;
mod practice_shown;
mod random_input;
mod readme;
mod snapshots;
mod target_size;
mod ui;
mod worksheet;
