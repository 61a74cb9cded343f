//! One technique per file. Each file documents its paper and equation and gives:
//! `g(Cosines, &Params)`, the scalar formula shared by the planar and vector forms;
//! `column(cos x, sin x, &Params)`, the factor it hoists out of the grid's inner loop; and
//! `fill_row`, the grid's inner loop over one row.

pub mod chiang;
pub mod dreamworks;
pub mod estevez;
pub mod estevez_smooth;
pub mod harsh;
pub mod none;
pub mod schussler;
pub mod shading_offset;
pub mod sine;
