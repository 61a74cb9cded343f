//! The one error type of the core. Each variant renders as a single line that names the bad value
//! and what is allowed, ready for the command line or the window's status bar.

use std::path::PathBuf;

/// Everything the core can refuse or fail at.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A technique id or alias that is not known.
    #[error("unknown technique '{given}': expected one of {expected}")]
    UnknownTechnique {
        /// The id given.
        given: String,
        /// The ids and aliases known.
        expected: String,
    },
    /// A colormap name that is not known.
    #[error("unknown colormap '{given}': expected one of {expected}")]
    UnknownColormap {
        /// The name given.
        given: String,
        /// The names known.
        expected: String,
    },
    /// A preset name that is not known.
    #[error("unknown preset '{given}': expected one of {expected}")]
    UnknownPreset {
        /// The name given.
        given: String,
        /// The presets' ids.
        expected: String,
    },
    /// A quantity name that is not known.
    #[error("unknown quantity '{0}': expected one of g, shaded")]
    UnknownQuantity(String),
    /// A grid size that cannot be parsed or is out of range.
    #[error(
        "invalid size '{given}': expected WxH (or N for a square) with each side from 1 to {max}"
    )]
    InvalidSize {
        /// The size given.
        given: String,
        /// The largest side allowed.
        max: u32,
    },
    /// An angle parameter that is negative or not finite.
    #[error("invalid {name} {value}: expected a finite angle in radians, at least 0")]
    InvalidAngle {
        /// Which parameter: "alpha" or "delta".
        name: &'static str,
        /// The value given.
        value: f32,
    },
    /// α + δ reaches the tangent plane, where the lerp threshold stops making sense.
    #[error("alpha + delta = {sum} rad is too large: it must stay below π/2 (1.5708 rad)")]
    AngleSumTooLarge {
        /// α + δ as the values were given (typed on the command line, or as stored).
        sum: String,
    },
    /// A light direction that cannot be parsed or is out of range.
    #[error(
        "invalid light '{0}': expected AZ,EL in degrees, azimuth from -180 to 180 and elevation from -90 to 90"
    )]
    InvalidLight(String),
    /// A surface name that is not known.
    #[error("unknown surface '{given}': expected one of {expected}")]
    UnknownSurface {
        /// The name given.
        given: String,
        /// The surfaces known.
        expected: String,
    },
    /// A snippet language that is not known.
    #[error("invalid language '{0}': expected one of cpp, glsl, hlsl, osl, rust")]
    UnknownLanguage(String),
    /// A user expression that does not compile.
    #[error(
        "invalid expression '{}' {error}; see `terminator-explorer export --help` for variables and functions",
        crate::text::excerpt_at(source_text, error.pos, 40)
    )]
    InvalidExpression {
        /// The expression as given.
        source_text: String,
        /// Where and why it does not compile.
        error: crate::expr_error::ParseError,
    },
    /// An option given where it cannot apply.
    #[error("invalid option {option}: expected {allowed}")]
    OptionNotAllowed {
        /// The option, e.g. "--param".
        option: &'static str,
        /// Where it is allowed, e.g. "only with --technique-file".
        allowed: &'static str,
    },
    /// An option given where it cannot apply, where the phrase is made for it (it names other
    /// options, e.g. from [`crate::given_maps::MapsGiven::refusal`]).
    #[error("invalid option {option}: expected {allowed}")]
    OptionRefused {
        /// The option, e.g. "--normal-y".
        option: &'static str,
        /// Where it is allowed, e.g. "only with --normal-map (…)".
        allowed: String,
    },
    /// The technique `user` picked while no user technique is given.
    #[error(
        "invalid technique '{0}': expected {allowed}",
        allowed = "only with --expr or --technique-file"
    )]
    NoUserTechnique(String),
    /// A parameter the user technique does not declare.
    #[error("invalid parameter '{name}': expected {allowed}")]
    UnknownParameter {
        /// The name given.
        name: String,
        /// What the technique declares.
        allowed: String,
    },
    /// A declared parameter of a user technique set twice.
    #[error("invalid parameter {name}: it is set twice; give each parameter once")]
    RepeatedParameter {
        /// The parameter.
        name: String,
    },
    /// A parameter value outside the range its technique declares.
    #[error("invalid parameter value {assignment}: expected within the declared min and max")]
    ParameterOutOfRange {
        /// `name=value` as given.
        assignment: String,
    },
    /// A declared parameter that cannot be used.
    #[error("{0}")]
    ParamDecl(#[from] crate::expr_error::ParamError),
    /// A choice among names that is none of them (where the list is not a fixed enum's).
    #[error("invalid {name} '{value}': expected {allowed}")]
    UnknownChoice {
        /// What was being chosen, e.g. "technique".
        name: &'static str,
        /// The value given.
        value: String,
        /// What is allowed.
        allowed: &'static str,
    },
    /// A technique a renderer profile does not ship.
    #[error("{renderer} does not ship {technique}: it ships {ships}")]
    NotShipped {
        /// The technique's id.
        technique: &'static str,
        /// The renderer's name.
        renderer: &'static str,
        /// The ids of what it ships, comma-separated.
        ships: String,
    },
    /// A window of the square that is malformed, outside the square or too narrow.
    #[error(
        "invalid window '{window}': {why} (expected X0:X1,Y0:Y1 in radians inside the square, each side at least 1e-5)"
    )]
    InvalidWindow {
        /// The window as given.
        window: String,
        /// Which rule it breaks.
        why: String,
    },
    /// An option that no technique asked for reads under a renderer profile.
    #[error("{option} has no effect under --renderer {renderer}: {why}")]
    IgnoredUnderRenderer {
        /// The option, e.g. "--alpha".
        option: &'static str,
        /// The renderer's id.
        renderer: &'static str,
        /// Why, and what would read it.
        why: &'static str,
    },
    /// A numeric setting outside its range.
    #[error("invalid {name} {value}: expected {allowed}")]
    OutOfRange {
        /// The setting, e.g. "strength".
        name: &'static str,
        /// The value given, as text.
        value: String,
        /// What is allowed, e.g. "0 to 89 degrees".
        allowed: &'static str,
    },
    /// A technique file that cannot be used.
    #[error("invalid technique file '{path}': {message}", path = path.display())]
    TechniqueFile {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        message: String,
    },
    /// A path to read that is a directory, a device, a FIFO or a socket.
    #[error("cannot read '{path}': it is not a regular file (a {what} must be one)", path = path.display())]
    NotARegularFile {
        /// The path.
        path: PathBuf,
        /// What kind of file was expected, e.g. "technique file".
        what: &'static str,
    },
    /// A file larger than its kind allows.
    #[error("cannot read '{path}': it is {size} bytes, and a {what} may be at most {max} bytes", path = path.display())]
    FileTooLarge {
        /// The path.
        path: PathBuf,
        /// What kind of file, e.g. "technique file".
        what: &'static str,
        /// Its size, or how much was read before stopping.
        size: u64,
        /// The limit.
        max: u64,
    },
    /// A map file that is not an image this tool reads, or too large an image.
    #[error("cannot read map '{path}': {message}", path = path.display())]
    MapFile {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        message: String,
    },
    /// A mesh file that is not a mesh this tool reads, or one with a bad value.
    #[error("cannot read mesh '{path}': {message}", path = path.display())]
    MeshFile {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        message: String,
    },
    /// A file that cannot be read.
    #[error("cannot read '{path}': {source}", path = path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// An output path whose extension names no format this command writes.
    #[error("unsupported output file '{path}': the extension must be one of {allowed}", path = path.display())]
    UnsupportedExtension {
        /// The path given.
        path: PathBuf,
        /// The extensions allowed, e.g. ".png, .csv or .exr".
        allowed: &'static str,
    },
    /// Reading or writing a file failed; the target was left as it was.
    #[error("cannot write '{path}': {source}", path = path.display())]
    Io {
        /// The file that was to be written.
        path: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// An encoder refused the data (should not happen for valid grids).
    #[error("cannot encode '{path}': {message}", path = path.display())]
    Encode {
        /// The file that was to be written.
        path: PathBuf,
        /// What the encoder said.
        message: String,
    },
    /// `eval`'s input is not the CSV it reads: a bad header, row or value (see
    /// [`crate::eval`]).
    #[error("invalid CSV in {input}: {message}")]
    InvalidCsv {
        /// The input: a quoted path, or "standard input".
        input: String,
        /// Where and what, e.g. "row 3, column ng_y: 'abc' is not a number".
        message: String,
    },
    /// Standard input cannot be read.
    #[error("cannot read standard input: {0}")]
    ReadStdin(std::io::Error),
    /// A row of spheres whose image would pass the export's pixel budget.
    #[error(
        "the row would be {width}×{height} pixels, and a row may be at most 256 megapixels (768 MB): use --size {fits} or less, --no-close-up, or fewer spheres (without --extras)"
    )]
    RowTooLarge {
        /// The row image's width.
        width: u32,
        /// Its height.
        height: u32,
        /// The largest sphere size that fits.
        fits: u32,
    },
    /// An option given that the chosen technique does not read.
    #[error(
        "{option} has no effect on {technique}: it does not read it (see `terminator-explorer techniques` for what each reads)"
    )]
    NotReadBy {
        /// The option, e.g. "--alpha".
        option: &'static str,
        /// The technique's id.
        technique: String,
    },
    /// Standard output cannot be written.
    #[error("cannot write to standard output: {0}")]
    WriteStdout(std::io::Error),
    /// Two of `eval`'s output columns would have the same name.
    #[error(
        "invalid technique '{name}': its column would appear twice; name each technique once (a user technique's name must differ from the techniques' ids and from the input columns)"
    )]
    RepeatedColumn {
        /// The column's name: a technique id or a user technique's name.
        name: String,
    },
    /// The system refused the memory a job's largest buffers need.
    #[error(
        "not enough memory: {what} needs {mb} MB, and the system would not give it (ask for less, or free memory)"
    )]
    OutOfMemory {
        /// What needed it ("a 8192 × 8192 EXR").
        what: String,
        /// How much, in megabytes (10⁶ bytes), rounded up.
        mb: u64,
    },
}

impl Error {
    /// True for mistakes in what the user asked for (exit code 2), false for failures of the
    /// file system or encoders (exit code 1).
    pub fn is_usage(&self) -> bool {
        !matches!(
            self,
            Error::Io { .. }
                | Error::Encode { .. }
                | Error::Read { .. }
                | Error::MapFile { .. }
                | Error::MeshFile { .. }
                | Error::NotARegularFile { .. }
                | Error::FileTooLarge { .. }
                | Error::ReadStdin(_)
                | Error::WriteStdout(_)
                | Error::OutOfMemory { .. }
        )
    }
}

/// The core's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
