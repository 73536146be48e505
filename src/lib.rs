//! knitc: compiles `.knit` weft-knitting diagrams into yarn-level spring-mass models.
//!
//! The pipeline, each stage in its own module and depending only on the ones before it:
//! [`syntax`] → [`diagram`] → model → relax → geometry → export, with [`cli`] on top. See
//! docs/ARCHITECTURE.md for the map and the rules.

pub mod cli;
pub mod compile;
pub mod diagnostics;
pub mod diagram;
pub mod export;
pub mod geometry;
pub mod knitout;
pub mod model;
pub mod relax;
pub mod syntax;
pub mod tui;

pub use compile::{Compiled, compile};
