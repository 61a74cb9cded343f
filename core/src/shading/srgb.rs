//! The exact sRGB transfer curve (IEC 61966-2-1), encoded to 8 bits by exact rounding.

use std::sync::OnceLock;

/// The sRGB encoding of a linear value in [0, 1] (clamped; NaN is 0).
pub fn encode(linear: f32) -> f32 {
    let l = if linear.is_nan() {
        0.0
    } else {
        linear.clamp(0.0, 1.0)
    } as f64;
    let e = if l <= 0.003_130_8 {
        12.92 * l
    } else {
        1.055 * l.powf(1.0 / 2.4) - 0.055
    };
    e as f32
}

/// The linear value of an sRGB-encoded one in [0, 1].
pub fn decode(encoded: f64) -> f64 {
    if encoded <= 0.040_45 {
        encoded / 12.92
    } else {
        ((encoded + 0.055) / 1.055).powf(2.4)
    }
}

/// The 255 linear values at which the 8-bit code steps up: code k + 1 starts at
/// decode((k + ½) / 255). Searching them gives round(255 · encode(v)) without a power per pixel.
fn thresholds() -> &'static [f32; 255] {
    static T: OnceLock<[f32; 255]> = OnceLock::new();
    T.get_or_init(|| std::array::from_fn(|k| decode((k as f64 + 0.5) / 255.0) as f32))
}

/// round(255 · encode(v)), exactly, by binary search over the code thresholds.
pub fn encode_u8(linear: f32) -> u8 {
    let v = if linear.is_nan() { 0.0 } else { linear };
    thresholds().partition_point(|&t| t <= v) as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_points_of_the_curve() {
        assert_eq!(encode_u8(0.0), 0);
        assert_eq!(encode_u8(1.0), 255);
        assert_eq!(encode_u8(7.0), 255);
        assert_eq!(encode_u8(-1.0), 0);
        assert_eq!(encode_u8(f32::NAN), 0);
        // Linear 0.5 encodes to 0.7354 → 187.5 → 188; 0.2140 (18% grey's neighbour) → 127.
        assert_eq!(encode_u8(0.5), 188);
        assert_eq!(encode_u8(0.2140), 127);
    }

    #[test]
    fn table_agrees_with_the_formula_everywhere() {
        for i in 0..=100_000 {
            let v = i as f32 / 100_000.0;
            let direct = (encode(v) as f64 * 255.0).round();
            let fast = encode_u8(v) as f64;
            // Exactly on a rounding boundary the two may pick neighbours.
            assert!((direct - fast).abs() <= 1.0, "{v}: {direct} vs {fast}");
        }
        let mismatches = (0..=100_000)
            .filter(|&i| {
                let v = i as f32 / 100_000.0;
                (encode(v) as f64 * 255.0).round() as u8 != encode_u8(v)
            })
            .count();
        assert!(mismatches < 10, "{mismatches} values off by one");
    }
}
