//! `eval` speed: 1 M generated (Ng, Ns, ωi) rows in memory, as a renderer would dump them
//! (non-unit vectors, nine significant digits), through [`eval_csv`] to a sink, reported in
//! rows per second: one technique as CSV and as JSON, and every built-in at once.
//!
//! `cargo bench -p terminator-core --bench eval`

// Test and benchmark helpers unwrap: a panic here is the failure report.
#![allow(clippy::unwrap_used)]

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::f32::consts::FRAC_PI_2;
use std::fmt::Write;
use terminator_core::eval::{EvalFormat, HEADER, eval_csv};
use terminator_core::{Params, Technique, TechniqueRef};

/// The rows bench'd.
const ROWS: usize = 1_000_000;

/// `rows` rows after the header: coplanar triples from points (x, y) spread over the
/// framework square, tilted out of the plane a little and scaled to lengths 0.5 to 2.
fn input(rows: usize) -> Vec<u8> {
    let mut s = String::with_capacity(rows * 100);
    s.push_str(HEADER);
    s.push('\n');
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 24) as f32
    };
    for _ in 0..rows {
        let (x, y) = (next() * FRAC_PI_2, (next() * 2.0 - 1.0) * FRAC_PI_2);
        let (tilt, len) = (next() * 0.2 - 0.1, 0.5 + 1.5 * next());
        let v = [
            0.0,
            len,
            tilt,
            x.sin() * len,
            x.cos() * len,
            tilt,
            (x + y).sin(),
            (x + y).cos(),
            tilt * len,
        ];
        for (k, v) in v.iter().enumerate() {
            let sep = if k == 8 { '\n' } else { ',' };
            write!(s, "{v}{sep}").unwrap();
        }
    }
    s.into_bytes()
}

fn eval(c: &mut Criterion) {
    let data = input(ROWS);
    let p = Params::default();
    let one = [TechniqueRef::from(Technique::DreamWorks)];
    let all: Vec<TechniqueRef> = Technique::ALL.map(TechniqueRef::from).to_vec();
    let mut group = c.benchmark_group("eval_1m_rows");
    group.throughput(Throughput::Elements(ROWS as u64));
    group.sample_size(10);
    for (name, techniques, format) in [
        ("dreamworks", &one[..], EvalFormat::Csv),
        ("dreamworks", &one[..], EvalFormat::Json),
        ("all", &all[..], EvalFormat::Csv),
    ] {
        let id = BenchmarkId::new(format!("{format:?}").to_lowercase(), name);
        group.bench_function(id, |b| {
            b.iter(|| eval_csv(&data[..], std::io::sink(), techniques, &p, format).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, eval);
criterion_main!(benches);
