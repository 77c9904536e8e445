//! Transcendental functions from `libm` on every target.
//!
//! The platform's `sin` (glibc natively, a port of musl's under WebAssembly) may differ in the
//! last bit; Newton's method and event location can amplify such a bit into the 12th digit of a
//! result. With one implementation everywhere, native and wasm runs take the same path and the
//! golden tests can pin them to 1e-12.

/// sin x.
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// (sin x, cos x).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// The natural logarithm.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// eˣ.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}
