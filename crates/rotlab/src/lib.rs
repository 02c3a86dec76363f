//! rotlab: an interactive textbook of 3D rotation, native and in the browser.
//!
//! Dependencies run one way: `rotmath` (the math) and `rotrender` (wgpu figures), neither of
//! which knows the other, ← this crate (the egui app and its lessons) ← the native `main` and
//! the web entry; `rotlab-bench` (crates/bench) measures it from outside.

pub mod address_bar;
pub mod app;
pub mod cli;
pub mod fonts;
pub mod lesson;
pub mod lessons;
pub mod link;
pub mod parallel_dom;
pub mod practice;
pub mod widgets;

#[cfg(not(target_arch = "wasm32"))]
pub mod headless;
#[cfg(target_arch = "wasm32")]
pub mod web;
pub mod worksheet;

pub use app::{RotlabApp, StartOptions};
