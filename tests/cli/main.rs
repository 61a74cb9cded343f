//! Runs the real binary: every command, every kind of bad input, and the files it writes,
//! decoded and checked against the core. One module per command, plus the failures shared by
//! all of them and the user-defined techniques every command takes.

#[path = "../common/mod.rs"]
#[allow(dead_code)] // the shared helpers; not every one is used here
mod common;

mod errors;
mod eval;
mod export;
mod extras;
mod figure;
mod handout;
mod hardening;
mod help;
mod hostile;
mod maps;
mod mesh;
mod metrics;
mod renderers;
mod sphere;
mod streams;
mod techniques;
mod user;
mod vector;
