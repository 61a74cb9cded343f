//! What the tool knows as plain Python values: the techniques and renderer profiles, a
//! technique as code, the analysis metrics and the talk's claims checked.

use crate::errors::{OrRaise, value_error};
use crate::options;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use terminator_core::claims as talk;
use terminator_core::given::Given;
use terminator_core::metrics::{self as measure, Metric};
use terminator_core::renderer::Renderer;
use terminator_core::snippet::{self as code, Lang};
use terminator_core::{GridSize, Technique, TechniqueRef, Uses, panels_under};

/// The keywords a technique reads, as Python spells them.
fn reads(uses: Uses) -> Vec<&'static str> {
    Given::ALL
        .into_iter()
        .filter(|g| g.read_by(uses))
        .map(options::keyword)
        .collect()
}

/// Every built-in technique, in the order of the figures, as a dict: ``id``, ``name``,
/// ``letter`` (its panel), ``in_figure_1``, ``aliases``, ``formula``, ``reads`` (the options it
/// reads), ``citation``, ``moonray`` (MoonRay's name for it, or None) and ``colour`` (its
/// curves' RGB).
#[pyfunction]
pub fn techniques(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let list = PyList::empty(py);
    for t in Technique::ALL {
        let d = PyDict::new(py);
        d.set_item("id", t.id())?;
        d.set_item("name", t.name())?;
        d.set_item("letter", t.figure_letter().to_string())?;
        d.set_item("in_figure_1", t.in_figure_1())?;
        d.set_item("aliases", t.aliases().to_vec())?;
        d.set_item("formula", t.formula())?;
        d.set_item("reads", reads(t.uses()))?;
        d.set_item("citation", t.citation())?;
        d.set_item("moonray", t.moonray_name())?;
        d.set_item("colour", t.colour().to_vec())?;
        list.append(d)?;
    }
    Ok(list)
}

/// Every renderer profile as a dict: ``id``, ``name``, ``source`` (the files it mirrors),
/// ``ships`` (the ids of the techniques its code has), ``reads`` (per technique it ships, the
/// options that code reads), ``pipeline`` (its conventions around G in words) and ``checked``
/// (what the parity suite has shown a mesh render under it to match, or None).
#[pyfunction]
pub fn renderers(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let list = PyList::empty(py);
    for r in Renderer::ALL {
        let d = PyDict::new(py);
        d.set_item("id", r.id())?;
        d.set_item("name", r.name())?;
        d.set_item("source", r.source())?;
        let ships: Vec<Technique> = if r == Renderer::Paper {
            Technique::ALL.to_vec()
        } else {
            r.ships().to_vec()
        };
        d.set_item("ships", ships.iter().map(|t| t.id()).collect::<Vec<_>>())?;
        let read = PyDict::new(py);
        for t in &ships {
            read.set_item(t.id(), reads(r.uses(*t)))?;
        }
        d.set_item("reads", read)?;
        d.set_item("pipeline", r.pipeline().describe())?;
        d.set_item("checked", r.render_checked(false))?;
        list.append(d)?;
    }
    Ok(list)
}

/// A self-contained ``shadow_terminator(ng, ns, wi)`` of one technique with its parameters
/// baked in, as source code: ``lang`` one of ``cpp``, ``glsl``, ``hlsl``, ``osl``, ``rust``.
/// Under a renderer profile, the renderer's own code. Options as for ``g``.
#[pyfunction]
#[pyo3(signature = (technique, lang="cpp", **options))]
pub fn snippet(
    technique: &Bound<'_, PyAny>,
    lang: &str,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<String> {
    let (technique, options) = options::one(technique, options, "snippet")?;
    let lang: Lang = lang.parse().or_raise()?;
    Ok(code::snippet(&technique, &options.params, lang))
}

/// The grid's side for the metrics and claims, checked.
fn side(size: u32) -> PyResult<GridSize> {
    GridSize::square(size).map_err(|_| {
        value_error(format!(
            "size {size} is out of range: the grid is 1 to {} cells a side",
            GridSize::MAX_SIDE
        ))
    })
}

/// The memory the metrics or claims take at `size`: a grid per thread.
fn ensure_memory(size: u32) -> PyResult<()> {
    let cells = u64::from(size).pow(2);
    let grids = terminator_core::memory::threads() as u64 + 1;
    terminator_core::memory::ensure(
        cells * terminator_core::memory::per_cell::METRICS * grids,
        || format!("the metrics on a {size}x{size} grid"),
    )
    .or_raise()
}

/// The analysis metrics of one technique (or, with ``technique=None``, of every technique the
/// renderer profile ships), on a ``size`` × ``size`` grid of the square with the guard band
/// ``guard`` radians: a dict from each technique's id to a dict of ``loss_away_from_horizon``,
/// ``loss_ng_side``, ``loss_small_deviation``, ``band_width_deg``, ``max_slope_per_rad`` and
/// ``energy_kept``, the numbers of ``terminator-explorer metrics --json``. Options as for
/// ``g``.
#[pyfunction]
#[pyo3(signature = (technique=None, *, size=512, guard=measure::DEFAULT_GUARD, **options))]
pub fn metrics<'py>(
    py: Python<'py>,
    technique: Option<&Bound<'py, PyAny>>,
    size: i64,
    guard: f32,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let options = options::read(options, "metrics")?;
    let size = crate::args::count(size, "size")?;
    let picked: Vec<TechniqueRef> = match technique {
        Some(t) => {
            let t = options::technique(t)?;
            options.check_read(&t)?;
            vec![t]
        }
        None => {
            let all = panels_under(options.params.renderer, true, None::<TechniqueRef>);
            options.check_profile(&all.iter().collect::<Vec<_>>())?;
            all
        }
    };
    measure::validate_guard(guard).or_raise()?;
    let size = side(size)?;
    ensure_memory(size.width)?;
    let params = options.params;
    let rows: Vec<(String, measure::Metrics)> = py.detach(|| {
        picked
            .iter()
            .map(|t| (t.id().to_owned(), measure::compute(t, &params, size, guard)))
            .collect()
    });
    let out = PyDict::new(py);
    for (id, m) in rows {
        let d = PyDict::new(py);
        for metric in Metric::ALL {
            d.set_item(metric.name(), decimal(metric.of(&m)))?;
        }
        out.set_item(id, d)?;
    }
    Ok(out)
}

/// The talk's claims checked at the given parameters, on a ``size`` × ``size`` grid: a list of
/// dicts, one a claim, of ``id``, ``statement``, ``technique``, ``metric``, ``value``,
/// ``relation`` (``<`` or ``>``), ``threshold``, ``against`` (where the threshold is another
/// technique's), ``holds``, ``source`` (the talk's words) and ``check`` (the verdict in one line), as ``terminator-explorer metrics
/// --claims --json`` gives them. Options as for ``g``, each allowed where a judged technique
/// reads it.
#[pyfunction]
#[pyo3(signature = (*, size=512, guard=measure::DEFAULT_GUARD, **options))]
pub fn claims<'py>(
    py: Python<'py>,
    size: i64,
    guard: f32,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyList>> {
    let options = options::read(options, "claims")?;
    let size = crate::args::count(size, "size")?;
    let judged: Vec<TechniqueRef> = talk::TECHNIQUES.iter().map(|&t| t.into()).collect();
    if let Some(g) = options
        .given
        .unread_by_any(&options.params, &judged.iter().collect::<Vec<_>>())
    {
        return Err(value_error(format!(
            "{}= is allowed only where a technique the claims judge reads it, and none does \
             under renderer={} (it would change nothing)",
            options::keyword(g),
            options.params.renderer.id()
        )));
    }
    measure::validate_guard(guard).or_raise()?;
    let size = side(size)?;
    ensure_memory(size.width)?;
    let params = options.params;
    let verdicts = py.detach(|| talk::judge_all(&params, size, guard));
    let list = PyList::empty(py);
    for v in verdicts {
        let d = PyDict::new(py);
        d.set_item("id", v.id)?;
        d.set_item("statement", v.statement)?;
        d.set_item("technique", v.technique)?;
        d.set_item("metric", v.metric)?;
        d.set_item("value", decimal(v.value))?;
        d.set_item("relation", v.relation)?;
        d.set_item("threshold", decimal(v.threshold))?;
        d.set_item("against", v.against)?;
        d.set_item("holds", v.holds)?;
        d.set_item("source", v.source)?;
        d.set_item("check", v.check())?;
        list.append(d)?;
    }
    Ok(list)
}

/// A float32 as the Python float of its shortest decimal text: 0.01, not 0.009999999776.
fn decimal(v: f32) -> f64 {
    v.to_string().parse().unwrap_or(f64::from(v))
}
