//! `eval`: G for (Ng, Ns, ωi) rows of a CSV file or standard input, one column per technique,
//! as CSV or JSON on standard output, streamed (see [`terminator_core::eval`]).

use super::{ParamArgs, Pick, UserArgs, check_used, parse_pick};
use clap::Args;
use std::io::{BufReader, ErrorKind};
use std::path::{Path, PathBuf};
use terminator_core::eval::{EvalError, EvalFormat, check_columns, eval_csv};
use terminator_core::{Error, Params, TechniqueRef, UserRef};

/// `eval`.
#[derive(Debug, Args)]
pub struct EvalArgs {
    /// Techniques, comma-separated (ids or aliases, `user` for --expr/--technique-file), or
    /// `all`: every technique the renderer ships, then the user technique if one is given
    /// [default: user when one is given].
    #[arg(long, short, value_name = "T[,T…]|all", required_unless_present_any = ["expr", "technique_file"])]
    pub technique: Option<String>,
    /// A user-defined technique (--expr or --technique-file) and its parameter values.
    #[command(flatten)]
    pub user: UserArgs,
    /// The CSV to read, with the header ng_x,ng_y,ng_z,ns_x,ns_y,ns_z,wi_x,wi_y,wi_z (vectors
    /// of any length; each is normalised); `-` (the default) reads standard input.
    #[arg(long = "in", value_name = "FILE|-", default_value = "-")]
    pub input: PathBuf,
    /// Write a JSON array of objects instead of CSV.
    #[arg(long)]
    pub json: bool,
    /// α, δ, presets, the published options and the renderer profile.
    #[command(flatten)]
    pub params: ParamArgs,
}

/// The size of the buffer the input is read through.
const READ_BUFFER: usize = 1 << 20;

/// The techniques asked for: a comma-separated list of picks, or `all` (what the renderer
/// ships, then the user technique); only the user technique when `--technique` is not given.
fn techniques(
    list: Option<&str>,
    user: Option<&UserRef>,
    params: &Params,
) -> Result<Vec<TechniqueRef>, Error> {
    let Some(list) = list else {
        return Ok(vec![Pick::User.resolve(user)?]);
    };
    if list.trim().eq_ignore_ascii_case("all") {
        let user = user.cloned().map(Into::into);
        return Ok(terminator_core::panels_under(params.renderer, true, user));
    }
    if list
        .split(',')
        .any(|t| t.trim().eq_ignore_ascii_case("all"))
    {
        return Err(Error::OptionNotAllowed {
            option: "--technique all",
            allowed: "`all` alone (every technique the renderer ships; --expr or --technique-file adds a user technique)",
        });
    }
    list.split(',')
        .map(|name| {
            let pick = parse_pick(name).map_err(|_| Error::UnknownChoice {
                name: "technique",
                value: terminator_core::text::excerpt(name.trim(), 40),
                allowed: "all, or technique ids or aliases separated by commas (see `techniques`), or user",
            })?;
            pick.resolve(user)
        })
        .collect()
}

/// `eval`: checks everything it can before reading, then streams the rows to stdout. A closed
/// stdout (a broken pipe, e.g. `| head`) ends it quietly, as it does other Unix tools.
pub(super) fn eval(a: EvalArgs) -> Result<(), Error> {
    let checked = (|| {
        let params = a.params.params()?;
        let user = a.user.user()?;
        let techniques = techniques(a.technique.as_deref(), user.as_ref(), &params)?;
        check_used(&user, &techniques.iter().collect::<Vec<_>>())?;
        a.params
            .check_profile(&params, &techniques.iter().collect::<Vec<_>>())?;
        check_columns(&techniques)?;
        let input = if a.input == Path::new("-") {
            None
        } else {
            let file = std::fs::File::open(&a.input).map_err(|source| Error::Read {
                path: a.input.clone(),
                source,
            })?;
            Some(file)
        };
        Ok((params, techniques, input))
    })();
    // JSON output is a document whatever went wrong: the empty array, the error on stderr.
    let (params, techniques, file) = match checked {
        Ok(checked) => checked,
        Err(e) if a.json => {
            super::output::say("[]\n")?;
            return Err(e);
        }
        Err(e) => return Err(e),
    };
    let format = if a.json {
        EvalFormat::Json
    } else {
        EvalFormat::Csv
    };
    let stdout = std::io::stdout().lock();
    let stdin = file.is_none();
    let result = match file {
        None => {
            let input = BufReader::with_capacity(READ_BUFFER, std::io::stdin().lock());
            eval_csv(input, stdout, &techniques, &params, format)
        }
        Some(file) => {
            let input = BufReader::with_capacity(READ_BUFFER, file);
            eval_csv(input, stdout, &techniques, &params, format)
        }
    };
    match result {
        Ok(_) => Ok(()),
        Err(EvalError::Write(e)) if e.kind() == ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(e.into_error((!stdin).then_some(a.input.as_path()))),
    }
}
