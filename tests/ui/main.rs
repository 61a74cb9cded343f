//! The window's tests: the real app driven headless through its accessibility tree with
//! egui_kittest, one module per part of the window, and the snapshots of the main views. One
//! test binary, since each would link wgpu and the whole app: run one part with its module's
//! name, e.g. `cargo test --test ui tour`.

mod harness;

mod claims;
mod guide;
mod layout;
mod legend_figure2_export;
mod mesh;
mod panels_and_status;
mod snapshots;
mod tour;
mod window;
mod zoom;
