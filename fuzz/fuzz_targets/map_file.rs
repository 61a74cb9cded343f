//! Any bytes as a normal or bump map file: never a panic; what loads samples to unit normals
//! above the surface, and what is refused says so in one line.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;
use terminator_core::{MapKind, NormalMap, Vec3, YConvention};

fuzz_target!(|data: &[u8]| {
    let kind = if data.first().is_some_and(|b| b & 1 == 1) {
        MapKind::Height
    } else {
        MapKind::Normal(YConvention::Gl)
    };
    match NormalMap::from_bytes(data, kind, Path::new("fuzz.png")) {
        Ok(m) => {
            for (s, t) in [(0.0, 0.0), (0.37, 0.91), (-2.5, 7.25)] {
                let n: Vec3 = m.sample(glam::Vec2::new(s, t), 2.0);
                assert!(n.is_finite() && (n.length() - 1.0).abs() < 1e-4 && n.z > 0.0);
            }
        }
        Err(e) => assert_eq!(e.to_string().lines().count(), 1),
    }
});
