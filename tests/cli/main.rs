//! Runs the real binary: every command, every kind of bad input, and the files it writes,
//! decoded and checked against the core. One module per command, plus the failures shared by
//! all of them, the user-defined techniques every command takes, the README's samples, signals,
//! output paths, and the snippets compiled by g++ and rustc. One test binary, one link: run one
//! part with its module's name, e.g. `cargo test --test cli readme`.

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
mod output_paths;
mod readme;
mod renderers;
mod signals;
mod snippets;
mod sphere;
mod streams;
mod techniques;
mod user;
mod vector;
