//! Locating a smooth extreme between samples (docs/model.md §16b, "Located, not only
//! sampled").
//!
//! The extremes trackers (`extremes.rs`, `quality.rs`) see their signals only at the samples
//! the plant takes: every accepted integrator step, every located event and every
//! communication point. A smooth peak between two samples is read low by about
//! ½·|x''|·Δ², Δ ≤ h/2 its distance to the nearest sample. [`Window`] keeps each signal's last
//! two samples; at every new sample, when the middle one of the last three is a strict local
//! extreme, the vertex of the parabola through the three (non-uniform times) is the located
//! candidate, which the tracker takes like one more sample (its max/min with it). No plant
//! evaluation is added: the three samples are the ones taken anyway.
//!
//! Guards, each because a parabola through samples that are not of one smooth arc invents a
//! peak:
//! * **no break between the samples**: a tracker calls [`Window::cut`] where the plant's
//!   discrete state changes (a breaker, a trip, a relay that operates, the PMS, an interlock, a
//!   new input, the zig-zag's switch, the start of tracking): the sample there ends one arc and
//!   begins the next. A second sample at the same instant with other values (a jump: a breaker
//!   opened) restarts the signal from it; one with the same values is a repeat and ignored; a
//!   non-finite value, or an undefined one (NaN: the frequency of a dead bus), restarts it at
//!   the next finite sample;
//! * **a strict local extreme**: v₁ > v₀ and v₁ > v₂ (or both <). A plateau (a clamp held at
//!   its limit, a signal that stays 0) is never fitted;
//! * **the vertex between the outer samples** (for a strict extreme it lies between the two
//!   midpoints; checked anyway, against rounding);
//! * **well conditioned**: the Lebesgue sum Λ = Σ|ℓₖ(t*)| of the three Lagrange weights at the
//!   vertex t* at most [`MAX_LEBESGUE`], so that the samples' own errors (the integrator's, of
//!   order rtol) reach the located value amplified at most twice. Equal spacing gives Λ ≤ 1.25;
//!   a tiny step next to a long one (an event just after a step start) gives Λ ≈ h_long/(2 h_short)
//!   and the candidate is dropped (the sampled value stands);
//! * **a sane rise**: the vertex beyond the middle sample by at most the three samples' own
//!   spread |v₁ − v_far| (v_far the outer sample farther from v₁ in value; equal spacing gives at
//!   most 1/8 of it).
//!
//! Error of a candidate that passes: the parabola p interpolates the signal x with
//! |p − x| ≤ max|x'''|/6 · max over [t₀, t₂] of |(t − t₀)(t − t₁)(t − t₂)| (≈ 0.385 Δ³/6 for equal
//! spacing Δ), and the maxima of two functions over one interval differ by at most their
//! largest difference: the located peak is within that bound (plus Λ × the samples' errors) of
//! the signal's, a third-order error against the sampled value's second-order one.

use crate::model::error::ModelError;

/// Largest Lebesgue sum of the three-point fit at the vertex (see the module doc).
pub const MAX_LEBESGUE: f64 = 2.0;

/// The vertex value of the parabola through `(t[k], v[k])`, `t[0] < t[1] < t[2]`, when
/// `v[1]` is a strict local extreme and the fit passes the guards of the module doc; `None`
/// otherwise.
pub fn vertex(t: [f64; 3], v: [f64; 3]) -> Option<f64> {
    let (h0, h1) = (t[1] - t[0], t[2] - t[1]);
    let strict = (v[1] > v[0] && v[1] > v[2]) || (v[1] < v[0] && v[1] < v[2]);
    if !(strict && h0 > 0.0 && h1 > 0.0) {
        return None;
    }
    let big = h0 + h1;
    let (d0, d1) = ((v[1] - v[0]) / h0, (v[2] - v[1]) / h1);
    // p(t) = v1 + s·(t − t1) + c·(t − t1)²: s the slope at t1, c the second divided difference
    let c = (d1 - d0) / big;
    let s = (d0 * h1 + d1 * h0) / big;
    let tau = -s / (2.0 * c);
    if !(tau.is_finite() && tau > -h0 && tau < h1) {
        return None;
    }
    let lebesgue = (tau * (tau - h1) / (h0 * big)).abs()
        + ((tau + h0) * (tau - h1) / (h0 * h1)).abs()
        + ((tau + h0) * tau / (big * h1)).abs();
    let value = v[1] - s * s / (4.0 * c);
    let spread = (v[1] - v[0]).abs().max((v[1] - v[2]).abs());
    (lebesgue <= MAX_LEBESGUE && (value - v[1]).abs() <= spread && value.is_finite()).then_some(value)
}

/// Whether [`Window::push`] located a candidate for any signal (one not NaN).
#[inline]
pub fn any_located<const M: usize>(out: &[f64; M]) -> bool {
    out.iter().fold(false, |acc, v| acc | !v.is_nan())
}

/// A tracker's extremes so far, per signal: the highest (`hi`) and lowest (`lo`) value it
/// tracks, −∞ / +∞ (or NaN) for a side it does not track.
#[derive(Clone, Copy, Debug)]
pub struct Bounds<const M: usize> {
    /// The tracked maxima.
    pub hi: [f64; M],
    /// The tracked minima.
    pub lo: [f64; M],
}

/// The last two samples of `M` signals taken at the same instants (see the module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window<const M: usize> {
    /// Times of the last two samples (s), older first.
    t: [f64; 2],
    /// The signals' values at those times, `v[1]` the newer (0 where undefined).
    v: [[f64; M]; 2],
    /// How many of those two samples belong to each signal's present arc (0, 1 or 2; `n ≥ 1`
    /// means it has a value at `t[1]`, 2 also at `t[0]`).
    n: [u8; M],
}

impl<const M: usize> Default for Window<M> {
    fn default() -> Self {
        Window { t: [0.0; 2], v: [[0.0; M]; 2], n: [0; M] }
    }
}

impl<const M: usize> Window<M> {
    /// Number of values in [`Window::to_array`].
    pub const LEN: usize = 2 + 3 * M;

    /// Takes the sample `x` (NaN where a signal is undefined now) at time `t` (s) and returns
    /// each signal's located candidate (the vertex of its last three samples, NaN if none).
    /// `reach`: the tracker's extremes so far, with this sample ([`Bounds`]): a fit is made
    /// only where it could pass them (the vertex lies within the samples' spread of the middle
    /// one, the sane-rise guard), so skipping the others changes no result; `None` keeps the
    /// samples alike but locates nothing.
    pub fn push(&mut self, t: f64, x: &[f64; M], reach: Option<&Bounds<M>>) -> [f64; M] {
        let mut out = [f64::NAN; M];
        if !t.is_finite() {
            self.n = [0; M];
            return out;
        }
        let any = self.n.iter().any(|&k| k > 0);
        if any && t == self.t[1] {
            for (i, &xi) in x.iter().enumerate() {
                if self.n[i] == 0 || xi.to_bits() != self.v[1][i].to_bits() {
                    // a new value at the same instant: a jump, the arc starts again from it
                    let fin = xi.is_finite();
                    self.v[1][i] = if fin { xi } else { 0.0 };
                    self.n[i] = u8::from(fin);
                }
            }
            return out;
        }
        if any && t < self.t[1] {
            // time went back: none of the samples kept belongs to this arc
            self.n = [0; M];
        }
        for (i, &xi) in x.iter().enumerate() {
            let fin = xi.is_finite();
            let (v0, v1) = (self.v[0][i], self.v[1][i]);
            if let Some(b) = reach.filter(|_| self.n[i] == 2 && fin) {
                // the cheap tests first: most samples are no local extreme, or one far inside
                // (finite operands ≥ +0: a compare-and-select gives `f64::max`'s bits)
                let (d0, d2) = ((v1 - v0).abs(), (v1 - xi).abs());
                let spread = if d0 > d2 { d0 } else { d2 };
                let up = v1 > v0 && v1 > xi && v1 + spread > b.hi[i];
                let down = v1 < v0 && v1 < xi && v1 - spread < b.lo[i];
                if up || down {
                    out[i] = vertex([self.t[0], self.t[1], t], [v0, v1, xi]).unwrap_or(f64::NAN);
                }
            }
            self.v[0][i] = self.v[1][i];
            self.v[1][i] = if fin { xi } else { 0.0 };
            self.n[i] = if fin { (self.n[i] + 1).min(2) } else { 0 };
        }
        self.t = [self.t[1], t];
        out
    }

    /// A break after the last sample (the plant's discrete state changed there): the next fit
    /// starts from it.
    pub fn cut(&mut self) {
        for k in self.n.iter_mut() {
            *k = (*k).min(1);
        }
    }

    /// The window as numbers (for the FMU state): the two times, the older values, the newer
    /// values, the counts.
    pub fn to_array(&self, a: &mut [f64]) {
        let counts = self.n.iter().map(|&k| f64::from(k));
        let all = self.t.iter().copied().chain(self.v[0].iter().copied()).chain(self.v[1].iter().copied()).chain(counts);
        for (o, v) in a.iter_mut().zip(all) {
            *o = v;
        }
    }

    /// Inverse of [`Window::to_array`] (`a` of [`Window::LEN`] values, all finite: an
    /// undefined signal's value is kept as 0 with its count 0).
    pub fn from_array(a: &[f64], what: &'static str) -> Result<Window<M>, ModelError> {
        let bad = |detail: String| ModelError::BadState { what, detail };
        if a.len() != Self::LEN {
            return Err(bad(format!("{} values, expected {}", a.len(), Self::LEN)));
        }
        if a.iter().any(|v| !v.is_finite()) {
            return Err(bad("a value is not finite".into()));
        }
        let mut w = Window { t: [a[0], a[1]], ..Window::default() };
        w.v[0].copy_from_slice(&a[2..2 + M]);
        w.v[1].copy_from_slice(&a[2 + M..2 + 2 * M]);
        for (k, &c) in w.n.iter_mut().zip(&a[2 + 2 * M..]) {
            if !(c == 0.0 || c == 1.0 || c == 2.0) {
                return Err(bad(format!("invalid sample count {c}")));
            }
            *k = c as u8;
        }
        if w.n.contains(&2) && w.t[0] >= w.t[1] {
            return Err(bad(format!("invalid sample times {} and {}", w.t[0], w.t[1])));
        }
        Ok(w)
    }
}

#[cfg(test)]
mod tests;
