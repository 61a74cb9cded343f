//! The keyword options every function shares — `alpha`, `delta`, `preset`, `smoothing`,
//! `clamp`, `offset`, `renderer` — read from `**options` into the core's [`GivenParams`], and
//! the technique argument: a technique's id or alias, or a [`crate::user::UserTechnique`].
//!
//! The checks are the core's ([`terminator_core::given`]), as the command line makes them; only
//! the names are Python's (`alpha=` where the command line says `--alpha`).

use crate::errors::{OrRaise, value_error};
use crate::user::UserTechnique;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use terminator_core::given::{Given, GivenParams};
use terminator_core::text::excerpt;
use terminator_core::{Error, Params, Technique, TechniqueRef};

/// The shared options' keywords.
pub const SHARED: [&str; 7] = [
    "alpha",
    "delta",
    "preset",
    "smoothing",
    "clamp",
    "offset",
    "renderer",
];

/// The shared options as given, and the parameters they make.
pub struct Options {
    /// What was given.
    pub given: GivenParams,
    /// The parameters, validated.
    pub params: Params,
}

/// Python's keyword for a shared setting.
pub fn keyword(g: Given) -> &'static str {
    match g {
        Given::Alpha => "alpha",
        Given::Delta => "delta",
        Given::Preset => "preset",
        Given::Smoothing => "smoothing",
        Given::Clamp => "clamp",
        Given::Offset => "offset",
    }
}

/// The keywords of `function`'s own, before its shared options (a test holds this to each
/// function's signature).
fn own_keywords(function: &str) -> &'static [&'static str] {
    match function {
        "render" => &[
            "size",
            "spp",
            "camera",
            "light",
            "scene",
            "geometry_offset",
            "normal_map",
            "bump_map",
            "normal_y",
            "map_strength",
            "map_tiles",
            "map_decode",
            "strength",
            "specular",
            "exposure",
        ],
        "field" => &["size", "window", "quantity"],
        "snippet" => &["lang"],
        "metrics" | "claims" => &["size", "guard"],
        _ => &[],
    }
}

/// Reads the shared options from `options` (a function's `**options`); any other keyword is a
/// `TypeError` naming it and the keywords `function` takes, as Python's own would be.
pub fn read(options: Option<&Bound<'_, PyDict>>, function: &str) -> PyResult<Options> {
    let mut given = GivenParams::default();
    if let Some(options) = options {
        for (key, value) in options.iter() {
            let key: String = key.extract()?;
            // None is "not given", as the stubs' defaults say.
            if value.is_none() && SHARED.contains(&key.as_str()) {
                continue;
            }
            match key.as_str() {
                "alpha" => given.alpha = Some(number(&value, "alpha")?),
                "delta" => given.delta = Some(number(&value, "delta")?),
                "offset" => given.offset = Some(number(&value, "offset")? as f32),
                "smoothing" => given.smoothing = Some(flag(&value, "smoothing")?),
                "clamp" => given.clamp_alpha2 = Some(flag(&value, "clamp")?),
                "preset" => given.preset = Some(text(&value, "preset")?.parse().or_raise()?),
                "renderer" => given.renderer = Some(text(&value, "renderer")?.parse().or_raise()?),
                other => {
                    let own = own_keywords(function);
                    let own = if own.is_empty() {
                        String::new()
                    } else {
                        format!("{}; and ", own.join(", "))
                    };
                    return Err(PyTypeError::new_err(format!(
                        "{function}() got an unexpected keyword argument '{}': its keywords are \
                         {own}the options {}",
                        excerpt(other, 40),
                        SHARED.join(", ")
                    )));
                }
            }
        }
    }
    let params = given.params().or_raise()?;
    Ok(Options { given, params })
}

impl Options {
    /// Refuses a built-in the renderer profile does not ship, and a setting given that
    /// `technique` does not read: G computed without it would mislead.
    pub fn check_read(&self, technique: &TechniqueRef) -> PyResult<()> {
        self.check_profile(&[technique])?;
        match self.given.unread_by(&self.params, technique) {
            Some(g) => Err(value_error(format!(
                "{}= is not read by {}: leave it out (see techniques() for what each reads)",
                keyword(g),
                technique.id()
            ))),
            None => Ok(()),
        }
    }

    /// Under a renderer profile: refuses a built-in of `picked` it does not ship, and a
    /// setting none of them reads there.
    pub fn check_profile(&self, picked: &[&TechniqueRef]) -> PyResult<()> {
        match self
            .given
            .unread_under_profile(&self.params, picked)
            .or_raise()?
        {
            Some((g, why)) => Err(value_error(format!(
                "{}= is not read under renderer={}: {why}",
                keyword(g),
                self.params.renderer.id()
            ))),
            None => Ok(()),
        }
    }
}

/// A finite number (a Python float or int, or a numpy scalar).
fn number(value: &Bound<'_, PyAny>, name: &str) -> PyResult<f64> {
    let v: f64 = value.extract().map_err(|_| {
        PyTypeError::new_err(format!("{name} must be a number, not {}", type_name(value)))
    })?;
    Ok(v)
}

/// `True` or `False`.
fn flag(value: &Bound<'_, PyAny>, name: &str) -> PyResult<bool> {
    value.extract().map_err(|_| {
        PyTypeError::new_err(format!(
            "{name} must be True or False, not {}",
            type_name(value)
        ))
    })
}

/// A string.
fn text(value: &Bound<'_, PyAny>, name: &str) -> PyResult<String> {
    value
        .cast::<PyString>()
        .map(|s| s.to_string())
        .map_err(|_| {
            PyTypeError::new_err(format!("{name} must be a string, not {}", type_name(value)))
        })
}

/// The name of a value's type, for messages.
pub fn type_name(value: &Bound<'_, PyAny>) -> String {
    value
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "an object".to_owned())
}

/// What a function of one technique reads first: the technique and the shared options, with
/// every option given read by it (see [`Options::check_read`]).
pub fn one(
    technique: &Bound<'_, PyAny>,
    options: Option<&Bound<'_, PyDict>>,
    function: &str,
) -> PyResult<(TechniqueRef, Options)> {
    let technique = self::technique(technique)?;
    let options = read(options, function)?;
    options.check_read(&technique)?;
    Ok((technique, options))
}

/// The technique argument: a built-in's id or alias (any case), or a user technique.
pub fn technique(value: &Bound<'_, PyAny>) -> PyResult<TechniqueRef> {
    if let Ok(user) = value.cast::<UserTechnique>() {
        return Ok(user.get().user.clone().into());
    }
    let Ok(name) = value.cast::<PyString>() else {
        return Err(PyTypeError::new_err(format!(
            "technique must be a technique's id (a str, see techniques()) or a UserTechnique \
             (from expr() or technique_file()), not {}",
            type_name(value)
        )));
    };
    let name = name.to_string();
    name.parse::<Technique>()
        .map(TechniqueRef::from)
        .map_err(|e: Error| value_error(e.to_string()))
}
