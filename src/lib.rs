//! The srocket application: mission files, the design search and the commands.
//!
//! `src/` is thin glue (STYLE.md): parse the CLI, load and validate the mission, run the library
//! crates, write through the output sinks.

pub mod cli;
pub mod commands;
pub mod guidance_glue;
pub mod mission;
pub mod outputs;
pub mod report;
pub mod run;
pub mod search;
