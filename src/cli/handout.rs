//! `handout`: the classroom lesson page and its figures, written into a folder (see
//! [`terminator_core::handout`]).

use super::{ParamArgs, output};
use clap::Args;
use std::path::PathBuf;
use terminator_core::handout::Handout;
use terminator_core::memory::{self, per_cell};
use terminator_core::{Error, Scene, TechniqueRef};

/// `handout`.
#[derive(Debug, Args)]
pub struct HandoutArgs {
    /// The folder to write into (made if missing): index.html and the figures beside it. An
    /// earlier handout there is replaced.
    #[arg(long, short, value_name = "DIR")]
    pub out: PathBuf,
    /// Side of each Figure 1 panel in pixels, 32 to 2048.
    #[arg(long, value_name = "N", default_value_t = 256, value_parser = super::parse_panel_side)]
    pub panel_size: u32,
    /// Side of each sphere in pixels.
    #[arg(long, value_name = "N", default_value_t = 192, value_parser = super::parse_image_side)]
    pub size: u32,
    /// Samples per pixel of the spheres (64 for print).
    #[arg(long, value_name = "N", default_value_t = 16, value_parser = super::parse_spp)]
    pub spp: u32,
    /// α, δ, presets, the published options and the renderer.
    #[command(flatten)]
    pub params: ParamArgs,
}

/// Writes the handout at the parameters asked for.
pub fn handout(a: HandoutArgs) -> Result<(), Error> {
    // The handout shows the talk's panels, none of which reads the shading offset.
    if a.params.offset.is_some() {
        return Err(Error::OptionNotAllowed {
            option: "--offset",
            allowed: "not in a handout: it shows no shading-offset panel",
        });
    }
    let params = a.params.params()?;
    let base = Handout::new(params);
    let h = Handout {
        software: format!("terminator-explorer {}", env!("CARGO_PKG_VERSION")),
        panel_size: a.panel_size,
        scene: Scene {
            size: a.size,
            spp: a.spp,
            ..base.scene
        },
        ..base
    };
    let panels: Vec<TechniqueRef> = h.panels();
    a.params
        .check_profile(&params, &panels.iter().collect::<Vec<_>>())?;
    // Figure 1 twice and the difference map, and a row of spheres with their close-ups.
    let bytes = u64::from(a.panel_size).pow(2) * 12 * per_cell::FIGURE
        + u64::from(a.size).pow(2) * 10 * per_cell::SPHERE_PNG;
    memory::ensure(bytes, || {
        format!(
            "a handout of {}-pixel panels and {}-pixel spheres",
            a.panel_size, a.size
        )
    })?;
    // Said before the handout is swapped in, so that a line that cannot be written leaves
    // the folder as it was.
    let staged = h.stage(&a.out)?;
    output::say_line(&format!(
        "wrote {} ({} files: the lesson page and its figures; open index.html in a browser)",
        a.out.display(),
        staged.paths().len()
    ))?;
    staged.commit()?;
    Ok(())
}
