//! Colour maps for the design maps, perceptually uniform: equal steps of the value look like
//! equal steps of colour, so a map reads without false edges. Sequential values use viridis;
//! values that change sign use a diverging map centred on zero, light at zero and darkening
//! evenly towards blue (negative) and red (positive), built in CIELAB so that its lightness
//! falls linearly on both sides.

/// viridis at t ∈ [0, 1], by the degree-6 polynomial fit of its table (max error about 1/255).
pub fn viridis(t: f64) -> [u8; 3] {
    const C: [[f64; 3]; 7] = [
        [
            0.277_727_327_223_417_7,
            0.005_407_344_544_966_578,
            0.334_099_805_335_306_1,
        ],
        [
            0.105_093_043_108_577_4,
            1.404_613_529_898_575,
            1.384_590_162_594_685,
        ],
        [
            -0.330_861_828_725_556_3,
            0.214_847_559_468_213,
            0.095_095_163_028_236_59,
        ],
        [
            -4.634_230_498_983_486,
            -5.799_100_973_351_585,
            -19.332_440_956_279_87,
        ],
        [
            6.228_269_936_347_081,
            14.179_933_366_805_09,
            56.690_552_600_681_05,
        ],
        [
            4.776_384_997_670_288,
            -13.745_145_377_746_01,
            -65.353_032_633_372_34,
        ],
        [
            -5.435_455_855_934_631,
            4.645_852_612_178_535,
            26.312_435_249_583_2,
        ],
    ];
    let t = t.clamp(0.0, 1.0);
    std::array::from_fn(|k| {
        let v = C.iter().rev().fold(0.0, |acc, c| acc * t + c[k]);
        (v.clamp(0.0, 1.0) * 255.0).round() as u8
    })
}

/// The diverging map at t ∈ [−1, 1]: blue at −1, a light grey at 0, red at 1.
///
/// The table is Moreland's cool-warm end points, RGB (59, 76, 192) and (180, 4, 38), both of
/// CIELAB lightness 37.7, joined to a neutral of lightness 90 by straight lines in CIELAB (33
/// samples, converted to sRGB offline, so that no transcendental function runs here), so that
/// lightness falls evenly on both sides of zero; between samples the colours are interpolated.
pub fn diverging(t: f64) -> [u8; 3] {
    const TABLE: [[u8; 3]; 33] = [
        [59, 76, 192],
        [75, 85, 194],
        [89, 93, 197],
        [101, 102, 199],
        [113, 111, 202],
        [124, 120, 204],
        [134, 129, 206],
        [144, 138, 208],
        [154, 148, 211],
        [163, 157, 213],
        [173, 167, 215],
        [182, 176, 217],
        [191, 186, 219],
        [200, 196, 221],
        [209, 206, 223],
        [218, 216, 225],
        [226, 226, 226],
        [227, 215, 213],
        [226, 203, 200],
        [225, 191, 188],
        [224, 179, 175],
        [223, 168, 162],
        [220, 156, 150],
        [218, 144, 138],
        [215, 133, 126],
        [212, 121, 114],
        [208, 108, 103],
        [204, 96, 91],
        [200, 83, 80],
        [195, 69, 69],
        [191, 54, 59],
        [185, 36, 48],
        [180, 4, 38],
    ];
    let f = (t.clamp(-1.0, 1.0) + 1.0) * 16.0;
    let i = (f.floor() as usize).min(31);
    let frac = f - i as f64;
    std::array::from_fn(|k| {
        let (a, b) = (f64::from(TABLE[i][k]), f64::from(TABLE[i + 1][k]));
        (a + frac * (b - a)).round() as u8
    })
}

/// How a map's values become colours: viridis over [min, max], or, where the values change
/// sign, the diverging map over [−m, m] with m the largest magnitude, so zero is the midpoint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    /// The value at the low end of the colour bar.
    pub lo: f64,
    /// The value at the high end.
    pub hi: f64,
    /// Whether the diverging map is used.
    pub diverging: bool,
}

impl Scale {
    /// The scale for the finite values among `values` (a constant or empty map gets a unit
    /// span around its value).
    pub fn for_values(values: &[f64]) -> Self {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &v in values.iter().filter(|v| v.is_finite()) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
        if !lo.is_finite() {
            return Self {
                lo: 0.0,
                hi: 1.0,
                diverging: false,
            };
        }
        if lo < 0.0 && hi > 0.0 {
            let m = (-lo).max(hi);
            return Self {
                lo: -m,
                hi: m,
                diverging: true,
            };
        }
        if hi <= lo {
            let pad = lo.abs().max(1e-12) * 0.5;
            return Self {
                lo: lo - pad,
                hi: hi + pad,
                diverging: false,
            };
        }
        Self {
            lo,
            hi,
            diverging: false,
        }
    }

    /// The colour of a value (a grey for no value).
    pub fn colour(&self, v: f64) -> [u8; 3] {
        if !v.is_finite() {
            return [210, 210, 210];
        }
        let f = (v - self.lo) / (self.hi - self.lo);
        if self.diverging {
            diverging(2.0 * f - 1.0)
        } else {
            viridis(f)
        }
    }
}
