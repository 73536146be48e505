//! knitc: compiles `.knit` weft-knitting diagrams into yarn-level spring-mass models.
//!
//! The pipeline, each stage in its own module and depending only on the ones before it:
//! [`syntax`] → [`diagram`] → model → relax → geometry → export. See docs/ARCHITECTURE.md.

pub mod diagnostics;
pub mod syntax;
