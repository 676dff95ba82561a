//! The stiff method's matrix `W = I − c·J` (`c = hγ`, [`rosenbrock`](super::rosenbrock)) as
//! a sparse LU factorisation on the kept Jacobian's own pattern.
//!
//! The plant's 25 × 25 Jacobian has 74–106 non-zero entries along the paper's maneuver
//! (docs/performance.md §5.1, `cargo run --release --bin spectrum -- --pattern`): a dense
//! factorisation of `I − c·J` and its triangular solves do several times the work they
//! need. [`Sparse`] keeps `J`'s exactly non-zero entries (`W` is `I − c·J` to rounding,
//! nothing is dropped) and an analysis of their pattern — an elimination order, the filled
//! pattern in it and the flat lists of the numeric operations (each slot's terms `l_rk u_kj`,
//! the solves' rows), redone only when a new Jacobian's pattern differs from the analysed
//! one and is not covered by the pattern the caller passes ([`Sparse::rebuild_within`]: the
//! stiff method passes its known pattern, so the analysis is made once per pattern) — and,
//! for each `c`,
//! the numeric factors (Doolittle, row by row: `L` unit lower, `U` upper, reciprocals of the
//! pivots), computed by loops over those lists (docs/performance.md §5.1).
//! The order is the Markowitz order on the diagonal ([`markowitz`]; Duff–Erisman–Reid,
//! "Direct Methods for Sparse Matrices", §7.2; ties to the lower index): on the maneuver's
//! Jacobian at t = 194.7 s it leaves 91 off-diagonal entries in `L` and `U` and needs 68
//! updates, where the symmetrised minimum-degree order leaves 101 and 132 and the state
//! order 129 and 288.
//!
//! **Pivoting.** Elimination in a fixed order is backward stable as long as the factors do
//! not grow: the solution computed with the factors `L`, `U` solves `(W + ΔW) x = b` with
//! `|ΔW| ≤ γ_3N |L||U|`, `γ_k = kε/(1 − kε)` (Higham, "Accuracy and Stability of Numerical
//! Algorithms", 2nd ed., Theorem 9.4). [`Sparse::factor`] bounds `max |L||U|` row by row
//! (`r_i + Σ_k |l_ik| r_k`, `r_k` the largest entry of `U`'s row `k`) and refuses (returns
//! `false`) when that bound exceeds [`MAX_GROWTH`] · `max |W|` or a pivot is zero or not
//! finite; the caller then factors the dense matrix with partial pivoting (nalgebra). At
//! the bound, `ΔW` is below 75 · ε · 10⁶ ≈ 2e-8 of `max |W|`, under the forward-difference
//! Jacobian's own relative error (≈ √ε ≈ 1.5e-8 per entry), and a W-method keeps its order
//! with any `W` (its stability needs `W` near `I − hγJ`, which a perturbation that small
//! does not disturb). The multipliers themselves may be large: the exciter's gain makes
//! `|l_43|` ≈ 10 at h = 0.1 s and ≈ 100 at h = 1 s on the paper's maneuver while the
//! growth stays below 3 (a threshold test |l_ik| ≤ 10, Duff–Erisman–Reid's customary
//! u = 0.1, would send those steps to the dense path for nothing).
//!
//! Nothing is allocated: every array has a fixed size (`N`, [`MAX_SLOTS`], [`MAX_UPDATES`]).
//! Patterns are kept as bit masks, so the sparse path needs `N ≤ 64` ([`Sparse::supported`]);
//! a larger system, and a pattern whose fill exceeds [`MAX_SLOTS`] entries or
//! [`MAX_UPDATES`] updates, takes the dense path.

#![allow(clippy::needless_range_loop)] // row and column indices, as the formulas write them

use super::worder::{fill, markowitz};
#[cfg(test)]
use super::worder::min_degree;

/// Largest growth `max |L||U| / max |W|` (as bounded by [`Sparse::factor`]) the
/// fixed-order elimination accepts.
pub const MAX_GROWTH: f64 = 1e6;

/// Length of the flat factors' arrays: a slot and a column index are one byte, so the hot
/// loops index fixed arrays of 256 with no bounds check. The filled pattern (`L`, `U` and
/// the pivots) may take `MAX_SLOTS − 1` = 255 slots (a row's end is then still a byte); a
/// pattern that fills beyond is left to the dense factorisation.
pub const MAX_SLOTS: usize = 256;

/// Updates of the elimination the flat list holds at most (a pattern needing more is left to
/// the dense factorisation; the paper's ship needs 132).
pub const MAX_UPDATES: usize = 2048;

/// A list of fixed capacity (no allocation).
#[derive(Clone, Debug)]
struct List<T: Copy, const CAP: usize> {
    items: [T; CAP],
    len: usize,
}

impl<T: Copy, const CAP: usize> List<T, CAP> {
    fn new(fill: T) -> Self {
        List { items: [fill; CAP], len: 0 }
    }

    fn clear(&mut self) {
        self.len = 0;
    }

    /// Appends `v`; `false` (and nothing appended) when full.
    #[must_use]
    fn push(&mut self, v: T) -> bool {
        match self.items.get_mut(self.len) {
            Some(slot) => {
                *slot = v;
                self.len += 1;
                true
            }
            None => false,
        }
    }

    fn as_slice(&self) -> &[T] {
        &self.items[..self.len]
    }
}

/// One row of a triangular solve: the system's row `p` and the slots `a .. b` of its `L`
/// (forward) or `U` (backward) entries; `r` its elimination position (for `1/u_rr`).
#[derive(Clone, Copy, Debug)]
struct SolveRow {
    p: u8,
    r: u8,
    a: u8,
    b: u8,
}

/// `J` by its non-zero entries, the symbolic LU of its pattern (the analysis: an elimination
/// order, the filled pattern and the flat list of the numeric operations) and the numeric
/// factors of `I − c·J`.
///
/// All rows and columns are in elimination positions (row `r` is the system's row
/// `order[r]`). The factors live in one flat array `lu`: row `r` holds its `L` entries
/// (slots `start[r] .. diag[r]`, columns ascending), its pivot (slot `diag[r]`) and its `U`
/// entries (`diag[r] + 1 .. start[r + 1]`). A numeric factorisation and a solve are loops
/// over these precomputed slots (the analyse / factorise / solve split of sparse direct
/// solvers), with no search of the pattern. The factorisation computes each slot as one
/// dot product, `w_rj − Σ_k l_rk u_kj` over `k` ascending, accumulated in a register and
/// stored once (docs/performance.md §5.1): for every entry the same subtractions in the same
/// order as the row-by-row elimination `w_rj −= l_rk u_kj`, so the factors are the same to
/// the bit.
#[derive(Clone, Debug)]
pub struct Sparse<const N: usize> {
    /// Elimination order: the row (and column) eliminated at step `r` is `order[r]`;
    /// `pos` its inverse.
    order: [u8; N],
    pos: [u8; N],
    /// The pattern the analysis was made for (row `i`'s non-zero columns as bits, the
    /// system's indices); `analysed` false before the first.
    mask: [u64; N],
    analysed: bool,
    /// The filled pattern has fewer than [`MAX_SLOTS`] entries and the elimination at most
    /// [`MAX_UPDATES`] updates (else [`Sparse::factor`] refuses).
    fits: bool,
    /// `J`'s non-zero entries' slots in `lu` (row-major in the system's order).
    j_slot: List<u8, MAX_SLOTS>,
    /// `J`'s value in each slot (0 in the slots of the fill) and `I`'s (1 at the pivots).
    j_w: [f64; MAX_SLOTS],
    i_w: [f64; MAX_SLOTS],
    /// The smallest and largest `J_ii` and the largest `|J_ij|`, `j ≠ i` (for `max |W|`).
    j_diag_min: f64,
    j_diag_max: f64,
    j_off_max: f64,
    /// Row starts in `lu` (`start[N]` = the number of slots) and the pivots' slots.
    start: [u8; 65],
    diag: [u8; N],
    /// Column of each slot: its elimination position and the system's index.
    col: [u8; MAX_SLOTS],
    col_sys: [u8; MAX_SLOTS],
    /// The numeric factors.
    lu: [f64; MAX_SLOTS],
    /// Each slot's number of terms `l_rk u_kj` (the next ones of `upd`).
    n_upd: [u8; MAX_SLOTS],
    /// The terms `(slot of l_rk, slot of u_kj)`, slot by slot.
    upd: List<(u8, u8), MAX_UPDATES>,
    /// `1/u_rr` and the largest `|u_rj|` (pivot included) by elimination position.
    inv_diag: [f64; MAX_SLOTS],
    r_max: [f64; MAX_SLOTS],
    /// The forward solve's rows with an `L` entry, in elimination order (row `r` is final
    /// before a later row reads it).
    fwd: List<SolveRow, N>,
    /// The backward solve's rows with a `U` entry in reverse elimination order, and those
    /// with none (`x_i = z_i / u_ii`), but the identity's (a row of `J` with no entry:
    /// `W`'s row is `I`'s, its `x_i = b_i`).
    bwd: List<SolveRow, N>,
    scale: List<SolveRow, N>,
    /// The solve's vector (the system's indices; 256 long, so a byte indexes it unchecked).
    z: [f64; MAX_SLOTS],
}

impl<const N: usize> Sparse<N> {
    /// Whether the pattern fits the bit masks (`N ≤ 64`).
    pub const fn supported() -> bool {
        N <= 64
    }

    /// Takes `J` (row-major, `jac[i][j] = ∂f_i/∂y_j`) and factors its pattern symbolically.
    /// Needs [`Sparse::supported`].
    pub fn new(jac: &[[f64; N]; N]) -> Self {
        let row = SolveRow { p: 0, r: 0, a: 0, b: 0 };
        let mut s = Sparse {
            order: [0; N],
            pos: [0; N],
            mask: [0; N],
            analysed: false,
            fits: false,
            j_slot: List::new(0),
            j_w: [0.0; MAX_SLOTS],
            i_w: [0.0; MAX_SLOTS],
            j_diag_min: 0.0,
            j_diag_max: 0.0,
            j_off_max: 0.0,
            start: [0; 65],
            diag: [0; N],
            col: [0; MAX_SLOTS],
            col_sys: [0; MAX_SLOTS],
            lu: [0.0; MAX_SLOTS],
            n_upd: [0; MAX_SLOTS],
            upd: List::new((0, 0)),
            inv_diag: [0.0; MAX_SLOTS],
            r_max: [0.0; MAX_SLOTS],
            fwd: List::new(row),
            bwd: List::new(row),
            scale: List::new(row),
            z: [0.0; MAX_SLOTS],
        };
        s.rebuild(jac);
        s
    }

    /// Takes a new `J`: its values, and a new analysis only if its pattern differs from the
    /// analysed one (the pattern changes rarely along a run). Allocates nothing.
    pub fn rebuild(&mut self, jac: &[[f64; N]; N]) {
        self.rebuild_within(jac, None);
    }

    /// [`Sparse::rebuild`] on the pattern `cover` when it covers `J`'s non-zero entries
    /// (row `i`'s columns as bits; the stiff method passes its known pattern, the union of
    /// its estimates' patterns): the analysis is then made once per cover, and a `J` with
    /// fewer entries refills the values only (its missing entries as zeros in their slots,
    /// which leaves every dot product's value unchanged). Without a cover, or one that
    /// misses an entry of `J`, the analysis is of `J`'s own pattern.
    pub fn rebuild_within(&mut self, jac: &[[f64; N]; N], cover: Option<&[u64; N]>) {
        let mask = nonzero_rows(jac);
        let target = match cover {
            Some(c) if c.iter().zip(&mask).all(|(&c, &m)| m & !c == 0) => c,
            _ => &mask,
        };
        if !self.analysed || *target != self.mask {
            self.analyse(target);
        }
        let (mut d_min, mut d_max, mut off) = (f64::INFINITY, f64::NEG_INFINITY, 0.0_f64);
        // (the analysed pattern's entries in the order of `j_slot`; it holds every non-zero)
        let mut slots = self.j_slot.as_slice().iter();
        for i in 0..N {
            d_min = d_min.min(jac[i][i]);
            d_max = d_max.max(jac[i][i]);
            let mut m = self.mask[i];
            while m != 0 {
                let j = m.trailing_zeros() as usize;
                let v = jac[i][j];
                // (a slot for every entry when the pattern fits; else none, unused)
                if let Some(&s) = slots.next() {
                    self.j_w[usize::from(s)] = v;
                }
                if i != j {
                    off = off.max(v.abs());
                }
                m &= m - 1;
            }
        }
        (self.j_diag_min, self.j_diag_max, self.j_off_max) = (d_min, d_max, off);
    }

    /// The analysis of the pattern `mask`: the Markowitz order, the fill (a row takes
    /// the upper pattern of every earlier-eliminated row it has an entry in, including
    /// entries filled in by an earlier such row), the slots and the operation lists.
    fn analyse(&mut self, mask: &[u64; N]) {
        self.mask = *mask;
        self.analysed = true;
        self.order = markowitz(mask);
        for (r, &p) in self.order.iter().enumerate() {
            self.pos[usize::from(p)] = r as u8;
        }
        let (filled, upper) = fill(mask, &self.pos, &self.order);
        let n_slots: u32 = filled.iter().map(|m| m.count_ones()).sum();
        self.fits = (n_slots as usize) < MAX_SLOTS;
        self.j_slot.clear();
        self.upd.clear();
        self.fwd.clear();
        self.bwd.clear();
        self.scale.clear();
        if !self.fits {
            return;
        }
        let slot = self.place(&filled);
        self.j_w = [0.0; MAX_SLOTS];
        self.i_w = [0.0; MAX_SLOTS];
        for r in 0..N {
            self.i_w[usize::from(self.diag[r])] = 1.0;
        }
        self.solve_rows(mask);
        // J's entries in the order `rebuild` lists them
        for i in 0..N {
            let mut m = mask[i];
            while m != 0 {
                let j = m.trailing_zeros() as usize;
                // (room for every slot: the pattern fits)
                let _ = self.j_slot.push(slot[usize::from(self.pos[i])][usize::from(self.pos[j])]);
                m &= m - 1;
            }
        }
        // each slot's terms l_rk u_kj: k ascending over L's columns of row r below the
        // slot's column j, where row k has u_kj
        for r in 0..N {
            let lower = filled[r] & ((1u64 << r) - 1);
            let mut m = filled[r];
            while m != 0 {
                let j = m.trailing_zeros() as usize;
                let mut km = lower & ((1u64 << j) - 1);
                let mut n = 0u8;
                while km != 0 {
                    let k = km.trailing_zeros() as usize;
                    if upper[k] & (1 << j) != 0 {
                        n += 1;
                        if !self.upd.push((slot[r][k], slot[k][j])) {
                            self.fits = false;
                            return;
                        }
                    }
                    km &= km - 1;
                }
                self.n_upd[usize::from(slot[r][j])] = n;
                m &= m - 1;
            }
        }
    }

    /// Slots of the filled pattern (row by row, columns ascending: L, pivot, U) into
    /// `start`, `diag`, `col`, `col_sys`; returns the slot of each (row, column) position.
    fn place(&mut self, filled: &[u64; N]) -> [[u8; N]; N] {
        let mut slot = [[0u8; N]; N];
        let mut n = 0usize;
        for r in 0..N {
            self.start[r] = n as u8;
            let mut m = filled[r];
            while m != 0 {
                let c = m.trailing_zeros() as usize;
                if c == r {
                    self.diag[r] = n as u8;
                }
                slot[r][c] = n as u8;
                self.col[n] = c as u8;
                self.col_sys[n] = self.order[c];
                n += 1;
                m &= m - 1;
            }
        }
        self.start[N] = n as u8;
        slot
    }

    /// The solves' row lists: forward the rows with `L` entries, backward all rows but the
    /// identity's (their `x_i = b_i`: no entry, pivot 1).
    fn solve_rows(&mut self, mask: &[u64; N]) {
        for r in 0..N {
            let (a, d) = (self.start[r], self.diag[r]);
            let p = self.order[r];
            if a < d {
                // (room for every row)
                let _ = self.fwd.push(SolveRow { p, r: r as u8, a, b: d });
            }
        }
        for r in (0..N).rev() {
            let (d, e) = (self.diag[r], self.start[r + 1]);
            let p = self.order[r];
            let row = SolveRow { p, r: r as u8, a: d + 1, b: e };
            // (room for every row)
            let _ = match (mask[usize::from(p)] != 0, d + 1 < e) {
                (false, _) => true,
                (true, false) => self.scale.push(row),
                (true, true) => self.bwd.push(row),
            };
        }
    }

    /// `w_rj − Σ_k l_rk u_kj` of slot `e`: its `n` terms are `ops[t ..]`, `t` then moves past
    /// them. (The index is masked to the array: the analysis keeps `t + n` ≤ the list's
    /// length ≤ [`MAX_UPDATES`], a power of two, so the mask changes nothing and no bounds
    /// check is needed; one term, the most common count after none, without a loop.)
    #[inline(always)]
    fn dot(lu: &[f64; MAX_SLOTS], e: usize, n: u8, ops: &[(u8, u8); MAX_UPDATES], t: &mut usize) -> f64 {
        let mut s = lu[e];
        match n {
            0 => {}
            1 => {
                let (l, u) = ops[*t & (MAX_UPDATES - 1)];
                s -= lu[usize::from(l)] * lu[usize::from(u)];
            }
            _ => {
                for i in *t..*t + usize::from(n) {
                    let (l, u) = ops[i & (MAX_UPDATES - 1)];
                    s -= lu[usize::from(l)] * lu[usize::from(u)];
                }
            }
        }
        *t += usize::from(n);
        s
    }

    /// Factors `I − c·J` in the elimination order; `false` if the growth bound exceeds
    /// [`MAX_GROWTH`], a pivot is zero or not finite (the factors are then not usable) or
    /// the filled pattern does not fit ([`MAX_SLOTS`], [`MAX_UPDATES`]).
    #[inline(never)] // (a function of its own in profiles)
    pub fn factor(&mut self, c: f64) -> bool {
        if !self.fits {
            return false;
        }
        let Sparse { lu, i_w, j_w, start, diag, col, n_upd, upd, inv_diag, r_max, .. } = self;
        // W's entries into their slots: `1 − c·J_ii`, `0 − c·J_ij`, 0 in the fill (the
        // operations of `I`'s entries, then `−= c·J_ij`, as before)
        let n_slots = usize::from(start[N]);
        for ((w, &i), &j) in lu[..n_slots].iter_mut().zip(&i_w[..n_slots]).zip(&j_w[..n_slots]) {
            *w = i - c * j;
        }
        // max |W| = max over rows of |1 − c·J_ii| and |c|·max |J_ij|: the former, |·| of a
        // function monotone in J_ii (so also after rounding), is largest at the smallest or
        // the largest J_ii
        let w_max = (1.0 - c * self.j_diag_min)
            .abs()
            .max((1.0 - c * self.j_diag_max).abs())
            .max(c.abs() * self.j_off_max);
        // lu_max: the bound of max |L||U| (row r: r_max[r] + Σ_k |l_rk| r_max[k])
        let mut lu_max = 0.0_f64;
        let (ops, mut t) = (&upd.items, 0usize);
        for r in 0..N {
            let (a, d, b) = (usize::from(start[r]), usize::from(diag[r]), usize::from(start[r + 1]));
            let mut bound = 0.0;
            for e in a..d {
                let k = usize::from(col[e]);
                let m = Self::dot(lu, e, n_upd[e], ops, &mut t) * inv_diag[k];
                bound += m.abs() * r_max[k];
                lu[e] = m;
            }
            let p = Self::dot(lu, d, n_upd[d], ops, &mut t);
            lu[d] = p;
            if p == 0.0 || !p.is_finite() {
                return false;
            }
            inv_diag[r] = 1.0 / p;
            // (`>` skips a NaN as `f64::max` does; `rm`, `lu_max` start finite)
            let mut rm = p.abs();
            for e in d + 1..b {
                let v = Self::dot(lu, e, n_upd[e], ops, &mut t);
                lu[e] = v;
                if v.abs() > rm {
                    rm = v.abs();
                }
            }
            r_max[r] = rm;
            if bound + rm > lu_max {
                lu_max = bound + rm;
            }
        }
        // also false for a NaN bound
        lu_max <= MAX_GROWTH * w_max
    }

    /// Solves `(I − c·J) x = b` in place with the factors of the last successful
    /// [`Sparse::factor`].
    #[inline(never)] // (a function of its own in profiles)
    pub fn solve(&mut self, x: &mut [f64; N]) {
        // (in the system's indices: the lists name rows and columns so)
        let Sparse { z, lu, fwd, bwd, scale, inv_diag, col_sys, .. } = self;
        // (element by element in 4-wide chunks: a 200-byte `copy_from_slice` became a call
        // of memcpy, dearer than the copy)
        for (zc, xc) in z[..N].chunks_mut(4).zip(x.chunks(4)) {
            for (zi, &xi) in zc.iter_mut().zip(xc) {
                *zi = xi;
            }
        }
        // each row's sum in a register, stored once (the same subtractions in the same order)
        for &SolveRow { p, a, b, .. } in fwd.as_slice() {
            let p = usize::from(p);
            z[p] = row_dot(z[p], lu, col_sys, z, a, b);
        }
        // the rows with no U entry first (they read no other row), then the others backward
        for &SolveRow { p, r, .. } in scale.as_slice() {
            z[usize::from(p)] *= inv_diag[usize::from(r)];
        }
        for &SolveRow { p, r, a, b } in bwd.as_slice() {
            let p = usize::from(p);
            z[p] = row_dot(z[p], lu, col_sys, z, a, b) * inv_diag[usize::from(r)];
        }
        for (xc, zc) in x.chunks_mut(4).zip(z[..N].chunks(4)) {
            for (xi, &zi) in xc.iter_mut().zip(zc) {
                *xi = zi;
            }
        }
    }

    /// Number of stored entries: `J`'s non-zeros, `L`'s and `U`'s off-diagonal ones (`L`
    /// and `U` 0 when the filled pattern does not fit).
    pub fn counts(&self) -> (usize, usize, usize) {
        let n_j = self.mask.iter().map(|m| m.count_ones() as usize).sum();
        if !self.fits {
            return (n_j, 0, 0);
        }
        let n_l: usize = (0..N).map(|r| usize::from(self.diag[r] - self.start[r])).sum();
        (n_j, n_l, usize::from(self.start[N]) - N - n_l)
    }

    /// `L`'s columns of the system's row `p` (system indices, in elimination order).
    #[cfg(test)]
    fn l_cols(&self, p: usize) -> Vec<u8> {
        let r = usize::from(self.pos[p]);
        let (a, b) = (usize::from(self.start[r]), usize::from(self.diag[r]));
        self.col[a..b].iter().map(|&k| self.order[usize::from(k)]).collect()
    }
}

/// The exactly non-zero entries of `jac` (row-major) by rows: row `i`'s columns as bits
/// (`N ≤ 64`).
pub(super) fn nonzero_rows<const N: usize>(jac: &[[f64; N]; N]) -> [u64; N] {
    let mut mask = [0u64; N];
    for i in 0..N {
        for j in 0..N {
            if jac[i][j] != 0.0 {
                mask[i] |= 1 << j;
            }
        }
    }
    mask
}

/// `s − Σ lu[e] · z[col[e]]` over the slots `a .. b`, `e` ascending (one to three terms
/// without a loop: most rows have so few, and a loop's set-up costs more than they do).
#[inline(always)]
fn row_dot(s: f64, lu: &[f64; MAX_SLOTS], col: &[u8; MAX_SLOTS], z: &[f64; MAX_SLOTS], a: u8, b: u8) -> f64 {
    let a = usize::from(a);
    // (masked to the arrays: `b` ≤ 255 keeps every `e` below it, so the mask changes nothing
    // and no bounds check is needed)
    let term = |e: usize| {
        let e = e & (MAX_SLOTS - 1);
        lu[e] * z[usize::from(col[e])]
    };
    match b.wrapping_sub(a as u8) {
        1 => s - term(a),
        2 => s - term(a) - term(a + 1),
        3 => s - term(a) - term(a + 1) - term(a + 2),
        _ => {
            let mut s = s;
            for e in a..usize::from(b) {
                s -= term(e);
            }
            s
        }
    }
}

#[cfg(test)]
#[path = "wmatrix_tests.rs"]
mod tests;
